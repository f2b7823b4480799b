//! Section 5 of the report: the noise of flats and of roughness (paper section 6.2, Figs.
//! 20–23), and one axle against CNOSSOS-EU (`docs/noise.md`).
//!
//! The computations are those of `crates/railnoise/tests/noise_paper.rs` and
//! `crates/railnoise/tests/noise.rs`: the Fig. 21 scenario, the preset finite-element wheel
//! with its shipped radiation table, the Table 1 track, the flats run in the time domain.
//! The paper computed the noise with TWINS, whose contact filter follows the
//! distributed-contact theory (Remington 1987) and falls as (ka)⁻³: the analytic filter
//! [2J₁(ka)/ka]² stands for it; the CNOSSOS-EU A3 filter (the scenarios' default) is reported
//! beside it.

use anyhow::{Context, Result};
use railnoise::contact::ContactFilter;
use railnoise::scenario::{DefectInput, Scenario, NOISE_FIG21_SCENARIO};
use railnoise::study::{
    lwa_slope, noise_sources, noise_sweep, speed_curve as curve, NoiseOutcome, NoiseSetup,
    NoiseSource,
};
use railnoise_plot::{noise_sweep_plot, SpeedCurve};

use crate::claim::{Claim, Criterion};
use crate::markdown::Table;
use crate::Section;

const ROUNDED_1MM: &str = "rounded-flat 1 mm / 85.8 mm";
const ROUNDED_2MM: &str = "rounded-flat 2 mm / 121 mm";
const NEW_1MM: &str = "new-flat 1 mm / 60.7 mm";
const NEW_2MM: &str = "new-flat 2 mm / 86 mm";

/// The command that prints the same numbers.
const COMMAND: &str = "cargo test --release -p railnoise --test noise_paper -- --nocapture";

/// Fig. 21's speeds [km/h].
fn speeds() -> Vec<f64> {
    (3..=20).map(|i| 10.0 * f64::from(i)).collect()
}

/// The scenario's noise setup and sources, and every sweep the section reads.
struct Runs {
    setup: NoiseSetup,
    /// Every source at 100 kN, the flats by their equivalent roughness, the roughness with
    /// the scenario's CNOSSOS filter sized for the load.
    fig21: Vec<NoiseOutcome>,
    /// The 2 mm rounded flat at 50 and 25 kN.
    rounded_light: Vec<NoiseOutcome>,
    /// The two 2 mm flats at 100 kN excited by x₀.
    x0: Vec<NoiseOutcome>,
}

fn runs() -> Result<Runs> {
    let read = |_: &str| Err("no files".to_string());
    let scenario = Scenario::from_toml(NOISE_FIG21_SCENARIO)?;
    let setup = NoiseSetup::of_scenario(&scenario, &read)?;
    let sources = noise_sources(&scenario, &read)?;
    let only = |labels: &[&str]| -> Vec<NoiseSource> {
        sources
            .iter()
            .filter(|s| labels.contains(&s.label()))
            .cloned()
            .collect()
    };
    let er = DefectInput::EquivalentRoughness;
    let fig21 = noise_sweep(&setup, &sources, &speeds(), &[100.0], er, &|| {})?;
    let rounded_light = noise_sweep(
        &setup,
        &only(&[ROUNDED_2MM]),
        &speeds(),
        &[50.0, 25.0],
        er,
        &|| {},
    )?;
    let x0 = noise_sweep(
        &setup,
        &only(&[ROUNDED_2MM, NEW_2MM]),
        &speeds(),
        &[100.0],
        DefectInput::X0,
        &|| {},
    )?;
    Ok(Runs {
        setup,
        fig21,
        rounded_light,
        x0,
    })
}

impl Runs {
    /// The roughness at 100 and 50 kN with the filter `kind` sized for each load (`fixed_kn`
    /// None) or for `fixed_kn`: no time-domain run.
    fn roughness(&self, kind: ContactFilter, fixed_kn: Option<f64>) -> Result<Vec<NoiseOutcome>> {
        let mut setup = self.setup.clone();
        setup.filter.kind = Some(kind);
        setup.filter.load_kn = fixed_kn;
        let scenario = Scenario::from_toml(NOISE_FIG21_SCENARIO)?;
        let source = NoiseSource::Roughness(
            scenario
                .roughness
                .sources(&|_| Err("no files".to_string()))?
                .remove(0),
        );
        Ok(noise_sweep(
            &setup,
            &[source],
            &speeds(),
            &[100.0, 50.0],
            DefectInput::EquivalentRoughness,
            &|| {},
        )?)
    }
}

/// Least-squares slope over speeds in [low, high] [dB per decade].
fn slope(curve: &[&NoiseOutcome], low: f64, high: f64) -> f64 {
    lwa_slope(curve, low, high).unwrap_or(f64::NAN)
}

/// The levels of a curve, for a figure.
fn speed_curve(label: &str, curve: &[&NoiseOutcome], dashed: bool) -> SpeedCurve {
    SpeedCurve {
        label: label.to_string(),
        speeds_kmh: curve.iter().map(|o| o.speed_kmh).collect(),
        lwa_db: curve.iter().map(|o| o.levels.total).collect(),
        dashed,
        colour: None,
    }
}

/// L(b) − L(a) per speed [dB].
fn differences(a: &[&NoiseOutcome], b: &[&NoiseOutcome]) -> Vec<f64> {
    a.iter()
        .zip(b)
        .map(|(a, b)| b.levels.total - a.levels.total)
        .collect()
}

fn range(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        })
}

/// Section 5: the noise of flats and roughness, and the CNOSSOS-EU plausibility check.
pub fn section() -> Result<Section> {
    let mut s = Section::new("## 5. Noise (section 6.2)");
    s.push(&format!(
        "One wheel and its track, A-weighted sound power L_WA [dB(A) re 1 pW]: the Fig. 21 \
         scenario (`scenarios/noise-fig21.toml`), the preset finite-element wheel with its \
         shipped radiation table, the Table 1 track, contact 10 mm off the crown; the flats \
         run in the time domain on the scenarios' `wu-thompson-2002` track and excite the \
         noise model by their equivalent roughness (eq. 10). The roughness is the CNOSSOS-EU \
         cast-iron tread on EN ISO 3095 rail (the paper's \"typical tread-braked\" roughness \
         is not tabulated). The paper used TWINS, whose contact filter falls as (ka)⁻³ like \
         the distributed-contact theory: the analytic filter [2J₁(ka)/ka]² stands for the \
         paper's model, the CNOSSOS A3 filter is reported beside it. `{COMMAND}` prints the \
         same numbers; `docs/noise.md` explains them.\n\n"
    ));
    let runs = runs()?;
    speed_claims(&mut s, &runs)?;
    load_claims(&mut s, &runs)?;
    x0_claims(&mut s, &runs)?;
    cnossos_claims(&mut s, &runs)?;
    Ok(s)
}

fn speed_claims(s: &mut Section, runs: &Runs) -> Result<()> {
    s.push("### 5.1 Speed (Figs. 20, 21)\n\n");
    let analytic_out = runs.roughness(ContactFilter::Analytic, None)?;
    let analytic = curve(&analytic_out, None, 100.0);
    let cnossos = curve(&runs.fig21, None, 100.0);
    let flat = curve(&runs.fig21, Some(NEW_2MM), 100.0);
    let (sa, sc) = (slope(&analytic, 30.0, 120.0), slope(&cnossos, 30.0, 120.0));
    let sc_full = slope(&cnossos, 30.0, 200.0);
    let (sa_low, sa_high) = (slope(&analytic, 30.0, 60.0), slope(&analytic, 60.0, 120.0));
    let s_flat = slope(&flat, 40.0, 200.0);
    let margin = |r: &[&NoiseOutcome]| {
        flat.iter()
            .zip(r)
            .map(|(f, r)| f.levels.total - r.levels.total)
            .fold(f64::INFINITY, f64::min)
    };
    // Bands above 100 Hz, 30–120 km/h, where the flat is not louder than the roughness.
    let quieter = |r: &[&NoiseOutcome]| -> Vec<(f64, f64)> {
        flat.iter()
            .zip(r)
            .filter(|(f, _)| f.speed_kmh <= 120.0)
            .flat_map(|(f, r)| {
                f.bands
                    .iter()
                    .zip(&r.bands)
                    .filter(|(fb, rb)| {
                        fb.band.nominal > 100.0
                            && fb.response.power.total() <= rb.response.power.total()
                    })
                    .map(|(fb, _)| (f.speed_kmh, fb.band.nominal))
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let (q_analytic, q_cnossos) = (quieter(&analytic), quieter(&cnossos));
    let listed = |q: &[(f64, f64)]| {
        if q.is_empty() {
            "in every band".to_string()
        } else {
            let cells: Vec<String> = q.iter().map(|(v, f)| format!("{v} km/h {f} Hz")).collect();
            format!("not louder at {}", cells.join(", "))
        }
    };
    let range_why = "the paper's \"approximately\" taken as ±5 dB/decade";
    s.claims(vec![
        Claim::new(
            "5.1-roughness-slope",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V (30–120 km/h, analytic filter)",
        )
        .judged(
            sa,
            format!("{sa:.1} dB/decade (30–60 km/h {sa_low:.1}, 60–120 km/h {sa_high:.1})"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        )
        .known_disagreement(
            "the paper's roughness is not tabulated; with the CNOSSOS cast-iron tread the slope \
             steepens above 60 km/h (30–60 km/h within the range): the rail's 800–2000 Hz \
             bands, which carry L_WA, then have wavelengths of 8–42 mm, where the roughness \
             rises 12 dB from 6.3 to 50 mm and the filter leaves its main fall (1250 Hz band, \
             60 → 120 km/h: roughness +2.3 → +8.4 dB, filter −15.3 → −3.2 dB)",
        ),
        Claim::new(
            "5.1-roughness-slope-30-60",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V, 30–60 km/h (analytic filter)",
        )
        .judged(
            sa_low,
            format!("{sa_low:.1} dB/decade"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        ),
        Claim::new(
            "5.1-roughness-slope-cnossos",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V (30–120 km/h, CNOSSOS A3 filter)",
        )
        .judged(
            sc,
            format!("{sc:.1} dB/decade"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        )
        .known_disagreement(
            "A3 levels off near −30 dB while the cast-iron roughness rises from −1.2 dB at 6.3 \
             mm to +3.1 dB at ≤ 2 mm: at 30 km/h the 2–5 kHz bands (1.7–4 mm) keep much \
             roughness and the wheel dominates there, raising the low-speed level; a filter \
             falling as (ka)⁻³ (the distributed-contact theory TWINS builds on) does not",
        ),
        Claim::new(
            "5.1-roughness-slope-cnossos-30-200",
            "section 6.2, Fig. 21",
            "rolling noise rises approximately as 30 lg V over Fig. 21's speeds, 30–200 km/h \
             (CNOSSOS A3 filter)",
        )
        .judged(
            sc_full,
            format!("{sc_full:.1} dB/decade"),
            Criterion::Interval {
                low: 25.0,
                high: 35.0,
            },
            " dB/decade",
            range_why,
        ),
        Claim::new(
            "5.1-new-flat-slope",
            "section 6.2, Fig. 21",
            "the noise of flats rises at an average of only around 20 lg V (new 2 mm flat, \
             40–200 km/h, beyond the first loss of contact)",
        )
        .judged(
            s_flat,
            format!("{s_flat:.1} dB/decade"),
            Criterion::Interval {
                low: 15.0,
                high: 25.0,
            },
            " dB/decade",
            range_why,
        ),
        Claim::new(
            "5.1-flat-less-steep",
            "section 6.2, Fig. 21",
            "the noise of the flat rises less steeply than that of roughness (analytic filter)",
        )
        .judged(
            sa - s_flat,
            format!("{:.1} dB/decade less steep", sa - s_flat),
            Criterion::AtLeast(5.0),
            " dB/decade",
            "half the paper's 30 − 20",
        ),
        Claim::new(
            "5.1-flat-less-steep-cnossos",
            "section 6.2, Fig. 21",
            "the noise of the flat rises less steeply than that of roughness (CNOSSOS filter)",
        )
        .judged(
            sc - s_flat,
            format!("{:.1} dB/decade less steep", sc - s_flat),
            Criterion::AtLeast(5.0),
            " dB/decade",
            "half the paper's 30 − 20",
        ),
        Claim::new(
            "5.1-flat-louder-speeds",
            "section 6.2, Figs. 20, 21",
            "the new 2 mm flat is louder than the roughness at every speed 30–200 km/h (both \
             filters)",
        )
        .judged(
            margin(&analytic).min(margin(&cnossos)),
            format!(
                "louder by at least {:.1} dB (analytic), {:.1} dB (CNOSSOS)",
                margin(&analytic),
                margin(&cnossos)
            ),
            Criterion::Above(0.0),
            " dB",
            "\"exceeds\": any margin",
        ),
        Claim::new(
            "5.1-flat-louder-bands",
            "section 6.2, Fig. 20",
            "the new 2 mm flat is louder than the roughness in all frequency bands (above 100 \
             Hz, 30–120 km/h, analytic filter)",
        )
        .holds(
            q_analytic.is_empty(),
            listed(&q_analytic),
            "\"exceeds\": any margin, band total power",
        ),
        Claim::new(
            "5.1-flat-louder-bands-cnossos",
            "section 6.2, Fig. 20",
            "the new 2 mm flat is louder than the roughness in all frequency bands (above 100 \
             Hz, 30–120 km/h, CNOSSOS filter)",
        )
        .holds(
            q_cnossos.is_empty(),
            listed(&q_cnossos),
            "\"exceeds\": any margin, band total power",
        )
        .known_disagreement(
            "only in the 8 and 10 kHz bands at the lowest speeds: wavelengths of 1–3 mm, where \
             A3 levels off near −30 dB while the cast-iron roughness stays at +3.1 dB, above \
             the wheel's 6 kHz modal basis; with the analytic filter the flat is louder in every \
             band",
        ),
    ]);
    let fig21: Vec<SpeedCurve> = [
        (ROUNDED_1MM, "1 mm rounded flat"),
        (ROUNDED_2MM, "2 mm rounded flat"),
        (NEW_1MM, "1 mm new flat"),
        (NEW_2MM, "2 mm new flat"),
    ]
    .iter()
    .map(|(source, label)| speed_curve(label, &curve(&runs.fig21, Some(source), 100.0), false))
    .chain([
        speed_curve("roughness, analytic filter", &analytic, true),
        speed_curve("roughness, CNOSSOS A3 filter", &cnossos, true),
    ])
    .collect();
    s.push("\n![Fig. 21](validation/noise_fig21.svg)\n\n");
    s.figure(
        "noise_fig21.svg",
        noise_sweep_plot(
            "Flats and roughness, one wheel and its track (Fig. 21), W = 100 kN",
            &fig21,
        )?
        .svg,
    );
    Ok(())
}

fn load_claims(s: &mut Section, runs: &Runs) -> Result<()> {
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
        Claim::new(
            "5.2-roughness-half-load",
            "section 6.2",
            "rolling noise changes by only 0.7 dB between 50 and 100 kN, due to the contact \
             stiffness (analytic filter held)",
        )
        .holds(within(&ca), text(&ca), roughness_why),
        Claim::new(
            "5.2-roughness-half-load-cnossos",
            "section 6.2",
            "rolling noise changes by only 0.7 dB between 50 and 100 kN, due to the contact \
             stiffness (CNOSSOS filter held)",
        )
        .holds(within(&cc), text(&cc), roughness_why),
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

fn x0_claims(s: &mut Section, runs: &Runs) -> Result<()> {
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

/// The CNOSSOS-EU transfer-function column of `text` per nominal band [dB].
fn cnossos_column(text: &str, column: &str) -> Result<Vec<(f64, f64)>> {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().context("empty table")?.split(',').collect();
    let at = header
        .iter()
        .position(|h| *h == column)
        .with_context(|| format!("no column {column}"))?;
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            Ok((cells[0].parse()?, cells[at].parse()?))
        })
        .collect()
}

/// The bands of the CNOSSOS-EU comparison with their claims' ids (track, wheel).
const CNOSSOS_BANDS: [(f64, &str, &str); 14] = [
    (250.0, "5.4-track-250", "5.4-wheel-250"),
    (315.0, "5.4-track-315", "5.4-wheel-315"),
    (400.0, "5.4-track-400", "5.4-wheel-400"),
    (500.0, "5.4-track-500", "5.4-wheel-500"),
    (630.0, "5.4-track-630", "5.4-wheel-630"),
    (800.0, "5.4-track-800", "5.4-wheel-800"),
    (1000.0, "5.4-track-1000", "5.4-wheel-1000"),
    (1250.0, "5.4-track-1250", "5.4-wheel-1250"),
    (1600.0, "5.4-track-1600", "5.4-wheel-1600"),
    (2000.0, "5.4-track-2000", "5.4-wheel-2000"),
    (2500.0, "5.4-track-2500", "5.4-wheel-2500"),
    (3150.0, "5.4-track-3150", "5.4-wheel-3150"),
    (4000.0, "5.4-track-4000", "5.4-wheel-4000"),
    (5000.0, "5.4-track-5000", "5.4-wheel-5000"),
];

/// The bands where the track is known to be more than 5 dB below CNOSSOS's medium pad.
const TRACK_BELOW: [f64; 2] = [400.0, 500.0];
const TRACK_BELOW_WHY: &str =
    "the Table 1 track decays at 11–19 dB/m from 250 to 500 Hz (15.7 dB/m at 400 Hz, 1.7 dB/m \
     at 1 kHz): a stiff, well-damped support on which the rail radiates over a short length; \
     halving the pad stiffness lifts the track at 500 Hz by 5.5 dB, to within 1 dB of \
     CNOSSOS's generic medium pad (docs/noise.md)";
/// The bands where the wheel is known to be more than 5 dB below CNOSSOS's 920 mm wheel.
const WHEEL_BELOW: [f64; 5] = [315.0, 400.0, 500.0, 630.0, 800.0];
const WHEEL_BELOW_WHY: &str =
    "not explained yet: not the wheelset's rigid-body motion (with σ = 1 over the whole wheel \
     still 14–15 dB below at 500–630 Hz); part is the low contact force where the Table 1 \
     track's receptance peaks near 500 Hz, but a softer pad lifts the wheel by only 1.8–6 dB; \
     the rest is open (docs/noise.md)";

fn cnossos_claims(s: &mut Section, runs: &Runs) -> Result<()> {
    s.push(
        "### 5.4 Plausibility against CNOSSOS-EU\n\nAn independent method, not an oracle: one \
         axle (two wheels and two rails: +3 dB on one wheel and its track) for 0 dB re 1 µm of \
         roughness in every band, 100 kN, against L_H,TR (monoblock sleepers, medium pad) and \
         L_H,VEH (920 mm wheel), dB re 1 pW; each band within ±5 dB, the spread between \
         generic transfer functions and one track and wheel.\n\n",
    );
    let bands = &runs.setup.bands;
    let responses = runs.setup.responses(100e3, &vec![1e-12; bands.len()])?;
    let track = cnossos_column(
        include_str!("../../railnoise/data/cnossos_track_transfer_LH_TR.csv"),
        "LH_TR_monoblock_medium_pad_dB",
    )?;
    let vehicle = cnossos_column(
        include_str!("../../railnoise/data/cnossos_vehicle_transfer_LH_VEH.csv"),
        "LH_VEH_wheel_D920mm_dB",
    )?;
    let axle_db = |w: f64| 10.0 * (2.0 * w / 1e-12).log10();
    let at = |table: &[(f64, f64)], f: f64| {
        table
            .iter()
            .find(|(b, _)| *b == f)
            .map_or(f64::NAN, |(_, v)| *v)
    };
    let mut claims = Vec::new();
    let mut ours = Vec::new();
    for (f, track_id, wheel_id) in CNOSSOS_BANDS {
        let p = bands
            .iter()
            .zip(&responses)
            .find(|(b, _)| b.nominal == f)
            .map(|(_, r)| r.power)
            .with_context(|| format!("no {f} Hz band"))?;
        let ours_track = axle_db(p.rail_vertical + p.rail_lateral + p.sleeper);
        let ours_wheel = axle_db(p.wheel);
        ours.push((f, ours_track, ours_wheel));
        let (dt, dw) = (ours_track - at(&track, f), ours_wheel - at(&vehicle, f));
        let within = Criterion::Interval {
            low: -5.0,
            high: 5.0,
        };
        let why = "CNOSSOS's transfer functions are generic: ±5 dB";
        let mut t = Claim::new(
            track_id,
            "CNOSSOS-EU L_H,TR",
            format!("{f} Hz: track within 5 dB of CNOSSOS (monoblock, medium pad)"),
        )
        .judged(
            dt,
            format!("{ours_track:.1} dB, {dt:+.1} dB"),
            within,
            " dB",
            why,
        );
        if TRACK_BELOW.contains(&f) {
            t = t.known_disagreement(TRACK_BELOW_WHY);
        }
        let mut w = Claim::new(
            wheel_id,
            "CNOSSOS-EU L_H,VEH",
            format!("{f} Hz: wheel within 5 dB of CNOSSOS (920 mm)"),
        )
        .judged(
            dw,
            format!("{ours_wheel:.1} dB, {dw:+.1} dB"),
            within,
            " dB",
            why,
        );
        if WHEEL_BELOW.contains(&f) {
            w = w.known_disagreement(WHEEL_BELOW_WHY);
        }
        claims.push(t);
        claims.push(w);
    }
    let dominant = |low: f64, high: f64, track_louder: bool| -> (bool, String) {
        let cells: Vec<String> = ours
            .iter()
            .filter(|(f, _, _)| (low..=high).contains(f))
            .map(|(f, t, w)| format!("{f}: {:+.1}", t - w))
            .collect();
        let holds = ours
            .iter()
            .filter(|(f, _, _)| (low..=high).contains(f))
            .all(|(_, t, w)| (t > w) == track_louder);
        (holds, format!("track − wheel [dB] {}", cells.join(", ")))
    };
    let (rail_holds, rail_text) = dominant(400.0, 1600.0, true);
    let (wheel_holds, wheel_text) = dominant(2500.0, 5000.0, false);
    claims.push(
        Claim::new(
            "5.4-rail-dominates",
            "CNOSSOS-EU L_H,TR, L_H,VEH",
            "the track dominates from 400 to 1600 Hz",
        )
        .holds(rail_holds, rail_text, "in every band"),
    );
    claims.push(
        Claim::new(
            "5.4-wheel-dominates",
            "CNOSSOS-EU L_H,TR, L_H,VEH",
            "the wheel dominates above 2 kHz (2.5–5 kHz)",
        )
        .holds(wheel_holds, wheel_text, "in every band"),
    );
    s.claims(claims);
    s.push(
        "\nAbove 5 kHz the wheel falls far below CNOSSOS (its modal basis stops at 6 kHz, as \
         the paper's); those bands are not compared.\n",
    );
    Ok(())
}
