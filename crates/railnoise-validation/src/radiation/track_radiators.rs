//! The track's radiators in section 4: the baffled pistons (and the sleeper), and the UIC 60
//! rail against its plane-wave limits.

use super::*;

pub(super) fn pistons(s: &mut Section) -> Result<()> {
    s.push(
        "### 4.3 Baffled pistons\n\nA rigid circular piston in a rigid baffle, \
         σ = 1 − J₁(2ka)/(ka) (Kinsler et al. eq. 7.5.12), and the sleeper as a rigid \
         2.5 m × 0.25 m rectangular piston (the scenario's default `[radiation]`), whose \
         Rayleigh double integral is integrated by Gauss–Legendre panels of a quarter \
         wavelength; both referred to one face's area and the piston's velocity. The \
         sleeper is computed at the bands' exact centres (50.12, 100, 251.2, 501.2, 1000 Hz), \
         where the quoted values hold.\n\n",
    );
    let mut claims = Vec::new();
    for (id, ka, quoted) in [
        ("4.3-circular-piston-ka0.5", 0.5, 0.1199),
        ("4.3-circular-piston-ka1", 1.0, 0.4233),
        ("4.3-circular-piston-ka2", 2.0, 1.0330),
        ("4.3-circular-piston-ka5", 5.0, 0.9913),
    ] {
        let sigma = circular_piston_efficiency(1.0, ka);
        claims.push(
            Claim::new(
                id,
                "spec, Kinsler et al. eq. 7.5.12",
                format!("baffled circular piston, σ at ka = {ka} is {quoted:.4}"),
            )
            .judged(
                sigma,
                format!("{sigma:.5}"),
                Criterion::Relative {
                    target: quoted,
                    tolerance: 5e-3,
                },
                "",
                "a closed form evaluated by the library's Bessel function: only the quoted \
                 rounding and J₁'s own accuracy separate them, 0.5 % is the spec's tolerance",
            ),
        );
    }
    let settings = RadiationSpec::default().settings()?;
    for (id, nominal, quoted) in [
        ("4.3-sleeper-50-hz", 50.0, 0.0727),
        ("4.3-sleeper-100-hz", 100.0, 0.2011),
        ("4.3-sleeper-250-hz", 250.0, 0.5185),
        ("4.3-sleeper-500-hz", 500.0, 0.9074),
        ("4.3-sleeper-1000-hz", 1000.0, 1.0646),
    ] {
        let band = bands_between(nominal, nominal);
        let row = sleeper_radiation(&settings, &band)[0];
        claims.push(
            Claim::new(
                id,
                "spec, Rayleigh integral",
                format!(
                    "sleeper 2.5 × 0.25 m in a baffle, σ in the {nominal} Hz band is {quoted:.4}"
                ),
            )
            .judged(
                row.sigma,
                format!("{:.5} at {:.2} Hz", row.sigma, band[0].centre),
                Criterion::Relative {
                    target: quoted,
                    tolerance: 0.01,
                },
                "",
                "1 % is the accuracy asked of the radiation model; the quadrature itself is \
                 good to about 1e-7 (checked against an adaptive quadrature in the tests)",
            ),
        );
    }
    s.claims(claims);
    s.push("\n");
    Ok(())
}

pub(super) fn uic60(s: &mut Section, rail: &RailSection, rows: &[RailRadiationRow]) {
    let (vertical, lateral) = (
        rail.plane_wave_limit([0.0, 1.0]),
        rail.plane_wave_limit([1.0, 0.0]),
    );
    let high: Vec<&RailRadiationRow> = rows.iter().filter(|r| r.band_hz > 3000.0).collect();
    let mean = |f: &dyn Fn(&RailRadiationRow) -> f64| {
        high.iter().map(|r| f(r)).sum::<f64>() / high.len() as f64
    };
    let (m_v, m_l) = (
        mean(&|r| r.vertical_free_field),
        mean(&|r| r.lateral_free_field),
    );
    s.push(
        "### 4.4 The UIC 60 rail\n\nThe rail's rigid-body motions, referred to the perimeter \
         and the mean square of the rigid-body velocity (not of its normal component), so \
         that σ tends at high frequency to the plane-wave limit ∫(n·e)² ds / P, not to 1. \
         The table behind the figure is `rail_radiation` with the default settings, in free \
         field, at each band's exact centre.\n\n",
    );
    let quoted_why = "quoted to four (area: three) digits: half a unit of the last";
    let mean_why = "above 3 kHz σ still swings by up to a factor of two from band to band \
                    (the wavelength is still comparable with the head, web and foot): the mean \
                    of the six bands approaches the geometric limit only to within the 10 % the \
                    library's test asserts";
    s.claims(vec![
        Claim::new(
            "4.4-uic60-perimeter",
            "spec, UIC 60 outline",
            "the UIC 60 outline has a perimeter of 0.6765 m",
        )
        .judged(
            rail.perimeter(),
            format!("{:.5} m", rail.perimeter()),
            Criterion::Near {
                target: 0.6765,
                tolerance: 5e-5,
            },
            " m",
            quoted_why,
        ),
        Claim::new(
            "4.4-uic60-area",
            "spec, UIC 60 outline",
            "the UIC 60 outline has a cross-section area of 7.67e-3 m²",
        )
        .judged(
            rail.area(),
            format!("{:.5e} m²", rail.area()),
            Criterion::Near {
                target: 7.67e-3,
                tolerance: 5e-6,
            },
            " m²",
            quoted_why,
        ),
        Claim::new(
            "4.4-uic60-limit-vertical",
            "spec, UIC 60 outline",
            "the vertical plane-wave limit ∫n_z² ds / P of the UIC 60 is 0.5605",
        )
        .judged(
            vertical,
            format!("{vertical:.5}"),
            Criterion::Near {
                target: 0.5605,
                tolerance: 5e-5,
            },
            "",
            quoted_why,
        ),
        Claim::new(
            "4.4-uic60-limit-lateral",
            "spec, UIC 60 outline",
            "the lateral plane-wave limit ∫n_y² ds / P of the UIC 60 is 0.4395",
        )
        .judged(
            lateral,
            format!("{lateral:.5}"),
            Criterion::Near {
                target: 0.4395,
                tolerance: 5e-5,
            },
            "",
            quoted_why,
        ),
        Claim::new(
            "4.4-uic60-high-vertical",
            "spec, geometric acoustics",
            "the UIC 60's mean vertical σ over the 3.15–10 kHz bands is near its plane-wave limit",
        )
        .judged(
            m_v,
            format!("{m_v:.4} ({:+.1} %)", 100.0 * relative(m_v, vertical)),
            Criterion::Relative {
                target: 0.5605,
                tolerance: 0.1,
            },
            "",
            mean_why,
        ),
        Claim::new(
            "4.4-uic60-high-lateral",
            "spec, geometric acoustics",
            "the UIC 60's mean lateral σ over the 3.15–10 kHz bands is near its plane-wave limit",
        )
        .judged(
            m_l,
            format!("{m_l:.4} ({:+.1} %)", 100.0 * relative(m_l, lateral)),
            Criterion::Relative {
                target: 0.4395,
                tolerance: 0.1,
            },
            "",
            mean_why,
        ),
    ]);
    s.push("\n");
}

pub(super) fn uic60_panel(rail: &RailSection, rows: &[RailRadiationRow]) -> Panel {
    let bands: Vec<f64> = rows.iter().map(|r| r.band_hz).collect();
    let db = |v: f64| 10.0 * v.log10();
    let ends = vec![bands[0], bands[bands.len() - 1]];
    let limit = |direction: [f64; 2]| vec![db(rail.plane_wave_limit(direction)); 2];
    Panel {
        title: "UIC 60 rail, rigid-body motion in free field: radiation efficiency".into(),
        x_label: "one-third-octave band [Hz]".into(),
        y_label: "10 lg σ [dB]".into(),
        log_x: true,
        series: vec![
            Series::solid(
                "vertical",
                bands.clone(),
                rows.iter().map(|r| db(r.vertical_free_field)).collect(),
            ),
            Series::solid(
                "lateral",
                bands.clone(),
                rows.iter().map(|r| db(r.lateral_free_field)).collect(),
            ),
            Series::dashed("vertical plane-wave limit", ends.clone(), limit([0.0, 1.0])),
            Series::dashed("lateral plane-wave limit", ends, limit([1.0, 0.0])),
        ],
    }
}
