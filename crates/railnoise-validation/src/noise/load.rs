//! Sections 5.2 and 5.3: the wheel load (Fig. 23) and the x₀ input against the equivalent
//! roughness (Fig. 22).

use anyhow::Result;
use railnoise::contact::ContactFilter;
use railnoise::study::{speed_curve as curve, NoiseOutcome};
use railnoise_plot::noise_sweep_plot;

use super::*;
use crate::claim::{Claim, Criterion};
use crate::Section;

pub(super) fn load_claims(s: &mut Section, runs: &Runs) -> Result<()> {
    s.push("### 5.2 Wheel load (Fig. 23)\n\n");
    let full = curve(&runs.fig21, Some(ROUNDED_2MM), 100.0);
    let half = curve(&runs.rounded_light, Some(ROUNDED_2MM), 50.0);
    let quarter = curve(&runs.rounded_light, Some(ROUNDED_2MM), 25.0);
    let drops: Vec<f64> = differences(&half, &full);
    let mean = drops.iter().sum::<f64>() / drops.len() as f64;
    let fixed_analytic = runs.roughness(ContactFilter::Analytic, Some(100.0))?;
    let fixed_cnossos = runs.roughness(ContactFilter::Cnossos, Some(100.0))?;
    let scaled_analytic = runs.roughness(ContactFilter::Analytic, None)?;
    let scaled_cnossos = runs.roughness(ContactFilter::Cnossos, None)?;
    let change =
        |out: &[NoiseOutcome]| differences(&curve(out, None, 100.0), &curve(out, None, 50.0));
    let within = |c: &[f64]| c.iter().all(|d| (0.2..=1.2).contains(&d.abs()));
    let text = |c: &[f64]| {
        let (lo, hi) = range(c);
        format!("{lo:+.2} to {hi:+.2} dB over 30–200 km/h")
    };
    let (ca, cc) = (change(&fixed_analytic), change(&fixed_cnossos));
    let (sa, sc) = (change(&scaled_analytic), change(&scaled_cnossos));
    let roughness_why =
        "the paper's 0.7 dB ± 0.5 dB at every speed, its figure read by eye; the filter held at \
         100 kN, so that only the contact stiffness changes, as the paper says";
    let half_load = |id: &'static str, filter: &str, changes: &[f64]| {
        Claim::new(
            id,
            "section 6.2",
            format!(
                "rolling noise changes by only 0.7 dB between 50 and 100 kN, due to the contact \
                 stiffness ({filter} filter held)"
            ),
        )
        .holds(within(changes), text(changes), roughness_why)
    };
    s.claims(vec![
        Claim::new(
            "5.2-rounded-flat-half-load",
            "section 6.2, Fig. 23",
            "for a halving of the wheel load the noise of the 2 mm rounded flat is reduced by \
             about 3 dB (mean over 30–200 km/h)",
        )
        .judged(
            mean,
            format!("{mean:.2} dB (per speed: {})", {
                let (lo, hi) = range(&drops);
                format!("{lo:.1}–{hi:.1} dB")
            }),
            Criterion::Interval {
                low: 2.0,
                high: 4.0,
            },
            " dB",
            "\"about 3 dB\" taken as ±1 dB, the spread of the paper's curves read by eye",
        ),
        half_load("5.2-roughness-half-load", "analytic", &ca),
        half_load("5.2-roughness-half-load-cnossos", "CNOSSOS", &cc),
    ]);
    let smallest = {
        let i = (0..drops.len())
            .min_by(|&a, &b| drops[a].total_cmp(&drops[b]))
            .context("no speeds")?;
        let losses = |o: &NoiseOutcome| o.defect.map_or(0, |d| d.loss_of_contact_count);
        format!(
            "{} km/h ({:.2} dB; losses of contact per revolution: {} at 100 kN, {} at 50 kN)",
            full[i].speed_kmh,
            drops[i],
            losses(full[i]),
            losses(half[i])
        )
    };
    let mut table = Table::new(&["speed", "2 mm rounded flat, L(100 kN) − L(50 kN)"]);
    for (o, d) in full.iter().zip(&drops) {
        table.row(vec![format!("{} km/h", o.speed_kmh), format!("{d:.2} dB")]);
    }
    s.push(&format!(
        "\nPer speed, the mean being the paper's \"about 3 dB\". The change is smallest at \
         {smallest}; the paper expects the loads to give similar levels at low speeds, where \
         contact is not lost:\n\n{}\n\
         Roughness, L_WA(50 kN) − L_WA(100 kN): filter held at 100 kN, analytic {}, CNOSSOS {}; \
         filter sized for each load, analytic {}, CNOSSOS {}. The paper's figure is the held \
         filter: its 0.7 dB is \"due to a change in contact stiffness\", and 50 kN is quieter. \
         Sizing the patch for the load (a smaller patch filters less) makes 50 kN louder \
         instead.\n\n![Fig. 23](validation/noise_fig23.svg)\n\n",
        table.render(),
        text(&ca),
        text(&cc),
        text(&sa),
        text(&sc),
    ));
    let fixed = curve(&fixed_analytic, None, 50.0);
    let curves = vec![
        speed_curve("2 mm rounded flat, 100 kN", &full, false),
        speed_curve("2 mm rounded flat, 50 kN", &half, false),
        speed_curve("2 mm rounded flat, 25 kN", &quarter, false),
        speed_curve(
            "roughness, 100 kN, analytic filter",
            &curve(&fixed_analytic, None, 100.0),
            true,
        ),
        speed_curve(
            "roughness, 50 kN, analytic filter held at 100 kN",
            &fixed,
            true,
        ),
    ];
    s.figure(
        "noise_fig23.svg",
        noise_sweep_plot(
            "2 mm rounded flat at W = 25, 50 and 100 kN (Fig. 23)",
            &curves,
        )?
        .svg,
    );
    Ok(())
}

pub(super) fn x0_claims(s: &mut Section, runs: &Runs) -> Result<()> {
    s.push("### 5.3 The displacement input against the equivalent roughness (Fig. 22)\n\n");
    let mut claims = Vec::new();
    let mut curves = Vec::new();
    for (flat, label, id, slope_id) in [
        (
            ROUNDED_2MM,
            "2 mm rounded flat",
            "5.3-x0-louder-rounded",
            "5.3-x0-slope-rounded",
        ),
        (
            NEW_2MM,
            "2 mm new flat",
            "5.3-x0-louder-new",
            "5.3-x0-slope-new",
        ),
    ] {
        let er = curve(&runs.fig21, Some(flat), 100.0);
        let x0 = curve(&runs.x0, Some(flat), 100.0);
        let lost: Vec<(f64, f64)> = er
            .iter()
            .zip(&x0)
            .filter(|(_, b)| b.defect.is_some_and(|d| d.loss_of_contact_count > 0))
            .map(|(a, b)| (a.speed_kmh, b.levels.total - a.levels.total))
            .collect();
        let least = lost.iter().map(|l| l.1).fold(f64::INFINITY, f64::min);
        let first = lost.first().map_or(f64::NAN, |l| l.0);
        claims.push(
            Claim::new(
                id,
                "section 6.2, Fig. 22",
                format!(
                    "{label}, 100 kN: the x₀ input gives more noise than the equivalent roughness \
                     once contact is lost"
                ),
            )
            .judged(
                least,
                format!(
                    "louder by at least {least:.2} dB at the {} speeds with loss of contact \
                     (from {first} km/h)",
                    lost.len()
                ),
                Criterion::Above(0.0),
                " dB",
                "\"a higher noise level\": any margin",
            ),
        );
        curves.push(speed_curve(
            &format!("{label}, equivalent roughness"),
            &er,
            false,
        ));
        curves.push(speed_curve(&format!("{label}, x0 input"), &x0, true));
        let x0_slope = slope(&x0, 30.0, 200.0);
        claims.push(
            Claim::new(
                slope_id,
                "section 6.2, Fig. 22",
                format!("{label}, 100 kN: from the x₀ input the slope is close to 30 lg V"),
            )
            .judged(
                x0_slope,
                format!("{x0_slope:.1} dB/decade over 30–200 km/h"),
                Criterion::Interval {
                    low: 25.0,
                    high: 35.0,
                },
                " dB/decade",
                "the paper's \"close to\" taken as ±5 dB/decade",
            ),
        );
    }
    s.claims(claims);
    // A flat's two curves in one colour, as the paper's thick and thin lines.
    for (k, c) in curves.iter_mut().enumerate() {
        c.colour = Some(k / 2);
    }
    s.push("\n![Fig. 22](validation/noise_fig22.svg)\n\n");
    s.figure(
        "noise_fig22.svg",
        noise_sweep_plot(
            "Equivalent roughness against the x0 input (Fig. 22), W = 100 kN",
            &curves,
        )?
        .svg,
    );
    Ok(())
}
