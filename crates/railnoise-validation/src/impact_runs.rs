//! Section 1 of the report, continued: the time-domain runs against section 4.3.

use anyhow::Result;
use railnoise::interaction::{
    automatic_time_step, ImpactSummary, SimulationOptions, Simulator, PEAK_ERROR_CONSTANT,
    PEAK_FORCE_TOLERANCE, STEP_PER_INVERSE_OMEGA,
};
use railnoise::scenario::Case;

use railnoise::spectrum::third_octave_bands;
use railnoise::study::{run_case, BAND_STEP_PRODUCT, BAND_TOLERANCE_DB};
use railnoise_plot::chart::{render_svg, Panel, Series};
use railnoise_plot::time_history_plot;

use crate::claim::{Claim, Criterion};
use crate::impact::{case_with, summary, FLATS};
use crate::markdown::Table;
use crate::Section;

/// Why the times read from Fig. 10(b) may be off by 0.5 ms.
const READ_BY_EYE_MS: &str =
    "read by eye from Fig. 10(b): ± 0.5 ms, a tenth of the 5.4 ms the flat takes to pass";

/// Section 1.4: the statements of section 4.3 on the 2 mm flats at 30 and 80 km/h.
pub(crate) fn statements(s: &mut Section) -> Result<()> {
    s.push(
        "### 1.4 Statements of section 4.3\n\n\
         W = 100 kN, r = 0.46 m, C_H = 93.7 GN/m^1.5, the Fig. 6 track and the two-mass wheel. \
         Times are from the start of the flat.\n\n",
    );
    let rounded = case_with("rounded", 2e-3, 0.121)?;
    let new = case_with("new", 2e-3, 0.086)?;
    let (r30, r80) = (
        summary(&rounded, 30.0, 100.0)?,
        summary(&rounded, 80.0, 100.0)?,
    );
    let (n30, n80) = (summary(&new, 30.0, 100.0)?, summary(&new, 80.0, 100.0)?);
    let mut claims = rounded_claims(&r30, &r80);
    claims.extend(new_flat_claims(&r30, &r80, &n30, &n80));
    s.claims(claims);
    let passage = 0.121 / (80.0 / 3.6);
    s.push(&format!(
        "\nFig. 10(b) puts the first impact at about 3.5 ms; the model has it at {:.1} ms, within \
         what a reading of the figure allows (the flat takes {:.1} ms to pass at 80 km/h).\n\n",
        impact_ms(&r80, 0),
        passage * 1e3
    ));
    Ok(())
}

/// Time of the `i`-th impact [ms], NaN if there is none.
fn impact_ms(s: &ImpactSummary, i: usize) -> f64 {
    s.impacts.get(i).map_or(f64::NAN, |x| x.time * 1e3)
}

/// Peak force of the `i`-th impact [kN], NaN if there is none.
fn impact_kn(s: &ImpactSummary, i: usize) -> f64 {
    s.impacts.get(i).map_or(f64::NAN, |x| x.peak_force / 1e3)
}

fn losses(s: &ImpactSummary) -> String {
    s.losses_of_contact
        .iter()
        .map(|l| format!("{:.2}–{:.2} ms", l.start * 1e3, l.end * 1e3))
        .collect::<Vec<_>>()
        .join(", ")
}

fn rounded_claims(r30: &ImpactSummary, r80: &ImpactSummary) -> Vec<Claim> {
    let second_loss = r80
        .losses_of_contact
        .get(1)
        .map_or(f64::NAN, |l| l.start * 1e3);
    let count = |s: &ImpactSummary| s.loss_of_contact_count() as f64;
    vec![
        Claim::new(
            "1.4-rounded-30-no-loss",
            "section 4.3",
            "rounded 2 mm / 121 mm flat, 30 km/h: partial unloading, no loss of contact",
        )
        .judged(
            count(r30),
            format!("min {:.1} kN, {} losses", r30.min_force / 1e3, count(r30)),
            Criterion::Equals(0.0),
            " losses",
            "a count",
        ),
        Claim::new(
            "1.4-rounded-30-peak",
            "section 4.3",
            "rounded flat, 30 km/h: peak ≈ 3.5 W",
        )
        .judged(
            r30.peak_ratio(),
            format!("{:.3} W", r30.peak_ratio()),
            Criterion::Relative {
                target: 3.5,
                tolerance: 0.02,
            },
            " W",
            "\"≈ 3.5\" quotes two figures: 2 % covers its rounding",
        ),
        Claim::new(
            "1.4-rounded-80-two-losses",
            "section 4.3",
            "rounded flat, 80 km/h: contact is lost twice",
        )
        .judged(
            count(r80),
            format!("{} losses ({})", count(r80), losses(r80)),
            Criterion::Equals(2.0),
            " losses",
            "a count",
        ),
        Claim::new(
            "1.4-rounded-80-peak",
            "section 4.3",
            "rounded flat, 80 km/h: peak > 4 W",
        )
        .judged(
            r80.peak_ratio(),
            format!("{:.3} W", r80.peak_ratio()),
            Criterion::Above(4.0),
            " W",
            "the paper's own bound",
        ),
        Claim::new(
            "1.4-rounded-80-first-impact",
            "Fig. 10(b)",
            "rounded flat, 80 km/h: first impact ≈ 3.5 ms",
        )
        .judged(
            impact_ms(r80, 0),
            format!("{:.2} ms ({:.0} kN)", impact_ms(r80, 0), impact_kn(r80, 0)),
            Criterion::Near {
                target: 3.5,
                tolerance: 0.5,
            },
            " ms",
            READ_BY_EYE_MS,
        ),
        Claim::new(
            "1.4-rounded-80-second-loss",
            "Fig. 10(b)",
            "rounded flat, 80 km/h: second loss of contact ≈ 6 ms",
        )
        .judged(
            second_loss,
            format!("{second_loss:.2} ms"),
            Criterion::Near {
                target: 6.0,
                tolerance: 0.5,
            },
            " ms",
            READ_BY_EYE_MS,
        ),
        Claim::new(
            "1.4-rounded-80-second-impact",
            "Fig. 10(b)",
            "rounded flat, 80 km/h: second impact ≈ 7.5 ms",
        )
        .judged(
            impact_ms(r80, 1),
            format!("{:.2} ms ({:.0} kN)", impact_ms(r80, 1), impact_kn(r80, 1)),
            Criterion::Near {
                target: 7.5,
                tolerance: 0.5,
            },
            " ms",
            READ_BY_EYE_MS,
        ),
        Claim::new(
            "1.4-rounded-80-second-smaller",
            "Fig. 10(b)",
            "rounded flat, 80 km/h: the second impact is much smaller than the first",
        )
        .holds(
            impact_kn(r80, 1) < impact_kn(r80, 0),
            format!(
                "{:.0} kN after {:.0} kN",
                impact_kn(r80, 1),
                impact_kn(r80, 0)
            ),
            "a comparison",
        ),
    ]
}

fn new_flat_claims(
    r30: &ImpactSummary,
    r80: &ImpactSummary,
    n30: &ImpactSummary,
    n80: &ImpactSummary,
) -> Vec<Claim> {
    vec![
        Claim::new(
            "1.4-new-30-slight-loss",
            "section 4.3",
            "new 2 mm / 86 mm flat, 30 km/h: slight loss of contact",
        )
        .judged(
            n30.time_out_of_contact() * 1e3,
            format!(
                "{} loss of {:.3} ms",
                n30.loss_of_contact_count(),
                n30.time_out_of_contact() * 1e3
            ),
            Criterion::Between { low: 0.0, high: 0.5 },
            " ms",
            "\"slight\": some time out of contact, shorter than the millisecond-long losses at 80 km/h",
        ),
        Claim::new(
            "1.4-new-30-peak-above-rounded",
            "section 4.3",
            "new flat, 30 km/h: peak above the rounded flat's",
        )
        .holds(
            n30.peak_force > r30.peak_force,
            format!("{:.3} W vs {:.3} W", n30.peak_ratio(), r30.peak_ratio()),
            "a comparison",
        ),
        Claim::new(
            "1.4-new-80-peak-below-rounded",
            "section 4.3",
            "new flat, 80 km/h: peak below the rounded flat's",
        )
        .holds(
            n80.peak_force < r80.peak_force,
            format!("{:.3} W vs {:.3} W", n80.peak_ratio(), r80.peak_ratio()),
            "a comparison",
        ),
    ]
}

/// The lowest speed [km/h] at which contact is lost, to 0.1 km/h, for speeds up to 200 km/h.
fn onset_speed(case: &Case, load_kn: f64) -> Result<Option<f64>> {
    let loses =
        |v: f64| -> Result<bool> { Ok(summary(case, v, load_kn)?.loss_of_contact_count() > 0) };
    let Some(first) = (1..=20)
        .map(|k| 10.0 * k as f64)
        .find(|&v| loses(v).unwrap_or(false))
    else {
        return Ok(None);
    };
    let (mut low, mut high) = (first - 10.0, first);
    if low <= 0.0 {
        return Ok(Some(first));
    }
    while high - low > 0.1 {
        let mid = 0.5 * (low + high);
        if loses(mid)? {
            high = mid
        } else {
            low = mid
        }
    }
    Ok(Some(high))
}

/// Section 1.5: the speeds at which contact is first lost.
pub(crate) fn onset(s: &mut Section) -> Result<()> {
    s.push("### 1.5 Where contact is first lost\n\nSpeeds found to 0.1 km/h.\n\n");
    let rounded = case_with("rounded", 2e-3, 0.121)?;
    let new = case_with("new", 2e-3, 0.086)?;
    let new_onset = onset_speed(&new, 100.0)?.unwrap_or(f64::NAN);
    let rounded_onset = onset_speed(&rounded, 100.0)?.unwrap_or(f64::NAN);
    let mut claims = vec![
        Claim::new(
            "1.5-new-onset",
            "Fig. 11(a)",
            "new 2 mm flat, 100 kN: contact is first lost between 20 and 30 km/h (slight loss at 30)",
        )
        .judged(
            new_onset,
            format!("{new_onset:.1} km/h"),
            Criterion::Between { low: 20.0, high: 30.0 },
            " km/h",
            "the paper's bracket: no loss at 20 km/h, a slight one at 30",
        ),
        Claim::new(
            "1.5-rounded-onset",
            "section 6.2",
            "rounded 2 mm flat, 100 kN: contact is lost from 50 km/h (first between 40 and 50)",
        )
        .judged(
            rounded_onset,
            format!("{rounded_onset:.1} km/h"),
            Criterion::Between { low: 40.0, high: 50.0 },
            " km/h",
            "the paper's speeds are 10 km/h apart: the onset lies in the step below 50",
        ),
    ];
    for (id, load) in [
        ("1.5-rounded-25kn-always-lost", 25.0),
        ("1.5-rounded-50kn-always-lost", 50.0),
    ] {
        let kept: Vec<f64> = (2..=20)
            .map(|k| 10.0 * k as f64)
            .filter(|&v| {
                summary(&rounded, v, load)
                    .map(|s| s.loss_of_contact_count() == 0)
                    .unwrap_or(true)
            })
            .collect();
        claims.push(
            Claim::new(
                id,
                "section 6.2, Fig. 23",
                format!("rounded 2 mm flat, {load} kN: contact lost at every speed"),
            )
            .holds(
                kept.is_empty(),
                if kept.is_empty() {
                    "lost at every speed 20–200 km/h".to_string()
                } else {
                    format!("kept at {kept:?} km/h")
                },
                "checked every 10 km/h from 20 to 200 km/h",
            ),
        );
    }
    s.claims(claims);
    s.push("\n");
    Ok(())
}

/// Section 1.6: the automatic time step and the peak force's error.
pub(crate) fn convergence(s: &mut Section) -> Result<()> {
    s.push(&format!(
        "### 1.6 Time step\n\nThe automatic step is h = {STEP_PER_INVERSE_OMEGA}/ω_max, ω_max the \
         largest |λ| of the system linearised at the static load ({:.3} µs for the paper's system \
         at 100 kN). Worst relative error of the peak force over the four flats of Fig. 13 at \
         10–200 km/h and 25, 50 and 100 kN, against h/64:\n\n",
        automatic_time_step(&case_with("r", 2e-3, 0.121)?.system)? * 1e6
    ));
    // Steps h ω_max = 2, 1, 0.5 (the default) and 0.25, as multiples of the automatic one.
    let products = [2.0, 1.0, 0.5, 0.25];
    let multiples = products.map(|p| p / STEP_PER_INVERSE_OMEGA);
    let mut worst = vec![(0.0f64, String::new()); multiples.len()];
    for load in [25.0, 50.0, 100.0] {
        for (label, depth, length) in FLATS {
            let case = case_with(label, depth, length)?;
            let system = case.with_load(load * 1e3)?.system;
            let auto = automatic_time_step(&system)?;
            for speed in (1..=20).map(|k| 10.0 * k as f64) {
                let peak = |h: f64| -> Result<f64> {
                    let options = SimulationOptions {
                        time_step: Some(h),
                        ..SimulationOptions::summary_only()
                    };
                    Ok(Simulator::new(system.clone(), options)?
                        .run(&case.trajectory, speed / 3.6)?
                        .summary
                        .peak_force)
                };
                // 1/64 of the finest step of the table.
                let reference = peak(auto * multiples[multiples.len() - 1] / 64.0)?;
                for (i, m) in multiples.iter().enumerate() {
                    let error = ((peak(auto * m)? - reference) / reference).abs();
                    if error > worst[i].0 {
                        worst[i] = (error, format!("{label}, {speed} km/h, {load} kN"));
                    }
                }
            }
        }
    }
    let mut table = Table::new(&[
        "h ω_max",
        "worst peak-force error",
        "C = error/(h ω_max)⁴",
        "case",
    ]);
    for (p, (e, case)) in products.iter().zip(&worst) {
        table.row(vec![
            format!("{p}"),
            format!("{e:.1e}"),
            format!("{:.1e}", e / p.powi(4)),
            case.clone(),
        ]);
    }
    s.push(&table.render());
    let at_default = products.iter().position(|&p| p == STEP_PER_INVERSE_OMEGA);
    let default = worst[at_default.expect("the default step is a row of the table")].0;
    s.push("\n");
    s.claims(vec![Claim::new(
        "1.6-default-step",
        "numerics (the paper states no step)",
        "the default step resolves the peak force of every Fig. 13 case",
    )
    .judged(
        default,
        format!("{default:.1e} relative, worst case"),
        Criterion::AtMost(PEAK_FORCE_TOLERANCE),
        "",
        "relative; far below any difference read from the paper's figures",
    )]);
    s.push(&format!(
        "\nThe default is sized from the tolerance: h ω_max = (1e-4/C)^{{1/4}} with the largest C \
         of the table, {PEAK_ERROR_CONSTANT:.1e} (`PEAK_ERROR_CONSTANT`), gives 0.52, taken to one \
         figure. Its worst case is {:.1} times inside the tolerance. Halving the step from \
         h ω_max = 1 shrinks the error of a case without loss of contact at the fourth order of \
         RK4 (tested). Band levels up to a band of upper edge f_u ask for h ≤ {BAND_STEP_PRODUCT}/f_u \
         as well (4.46 µs for the 10 kHz band), sized by step halving over the same cases to \
         {BAND_TOLERANCE_DB} dB (`tests/step_accuracy.rs`).\n\n",
        PEAK_FORCE_TOLERANCE / default
    ));
    Ok(())
}

/// Section 1.7: the time histories of Figs. 10 and 11.
pub(crate) fn histories(s: &mut Section) -> Result<()> {
    s.push("### 1.7 Time histories (Figs. 10 and 11)\n\n");
    for (file, label, depth, length, figure) in [
        (
            "fig10_rounded_flat.svg",
            "2 mm rounded flat",
            2e-3,
            0.121,
            "Fig. 10",
        ),
        (
            "fig11_new_flat.svg",
            "2 mm new flat",
            2e-3,
            0.086,
            "Fig. 11",
        ),
    ] {
        let case = case_with(label, depth, length)?;
        let outcomes = [30.0, 80.0]
            .iter()
            .map(|&v| run_case(&case, v / 3.6, &third_octave_bands()))
            .collect::<Result<Vec<_>, _>>()?;
        s.figure(file, time_history_plot(&outcomes)?.svg);
        s.push(&format!("{figure}: ![{label}](validation/{file})\n\n"));
    }
    Ok(())
}

/// Peak ratios of one flat over the speeds of Fig. 13.
struct PeakCurve {
    label: &'static str,
    ratios: Vec<f64>,
}

impl PeakCurve {
    /// The largest peak ratio and the speed of it.
    fn largest(&self, speeds: &[f64]) -> (f64, f64) {
        speeds
            .iter()
            .zip(&self.ratios)
            .fold((0.0, 0.0), |b, (&v, &r)| if r > b.1 { (v, r) } else { b })
    }
}

fn peak_curves(speeds: &[f64]) -> Result<Vec<PeakCurve>> {
    FLATS
        .iter()
        .map(|&(label, depth, length)| {
            let case = case_with(label, depth, length)?;
            let simulator = Simulator::new(case.system.clone(), SimulationOptions::summary_only())?;
            let ratios = speeds
                .iter()
                .map(|&v| {
                    Ok(simulator
                        .run(&case.trajectory, v / 3.6)?
                        .summary
                        .peak_ratio())
                })
                .collect::<Result<Vec<f64>>>()?;
            Ok(PeakCurve { label, ratios })
        })
        .collect()
}

/// The lowest speed from which `above` stays above `below` to the end [km/h].
fn crossing(speeds: &[f64], above: &PeakCurve, below: &PeakCurve) -> f64 {
    let mut from = f64::NAN;
    for (i, &v) in speeds.iter().enumerate() {
        if above.ratios[i] > below.ratios[i] {
            if from.is_nan() {
                from = v;
            }
        } else {
            from = f64::NAN;
        }
    }
    from
}

/// Section 1.8: peak force against speed, Fig. 13.
pub(crate) fn peak_ratios(s: &mut Section) -> Result<()> {
    s.push("### 1.8 Peak force against speed (Fig. 13)\n\n");
    let speeds: Vec<f64> = (2..=40).map(|k| 5.0 * k as f64).collect();
    let curves = peak_curves(&speeds)?;
    let mut table = Table::new(&["flat", "largest peak", "at", "peak at 200 km/h"]);
    for c in &curves {
        let (at, largest) = c.largest(&speeds);
        table.row(vec![
            c.label.into(),
            format!("{largest:.2} W"),
            format!("{at} km/h"),
            format!("{:.2} W", c.ratios[c.ratios.len() - 1]),
        ]);
    }
    s.push(&table.render());
    s.push("\n");
    s.claims(peak_claims(&speeds, &curves));
    let crossing_1mm = crossing(&speeds, &curves[3], &curves[1]);
    s.push(&format!(
        "\nAs in Fig. 13, the peak rises with speed, is reached at a lower speed by the new flats \
         and is about the same for both flats of one depth, since both follow eq. (4). At high \
         speed the 2 mm new flat stays below the 2 mm rounded flat, as the paper says; the 1 mm new \
         flat, however, climbs above the 1 mm rounded flat from {crossing_1mm} km/h. The paper's \
         statement is general and its figure cannot be read precisely enough to tell whether it \
         shows the same crossing.\n\n![Peak ratio](validation/fig13_peak_ratio.svg)\n\n",
    ));
    let panel = Panel {
        title: "Peak contact force over static load, W = 100 kN (Fig. 13)".into(),
        x_label: "train speed [km/h]".into(),
        y_label: "peak force / static load".into(),
        log_x: false,
        series: curves
            .into_iter()
            .map(|c| Series::solid(c.label, speeds.clone(), c.ratios))
            .collect(),
    };
    s.figure("fig13_peak_ratio.svg", render_svg(&[panel], 800, 460)?);
    Ok(())
}

/// The claims of Fig. 13; `curves` are in the order of [`FLATS`]: 2 mm and 1 mm rounded,
/// then 2 mm and 1 mm new.
fn peak_claims(speeds: &[f64], curves: &[PeakCurve]) -> Vec<Claim> {
    let mut claims = Vec::new();
    for (depth, rounded, new) in [("2 mm", 0, 2), ("1 mm", 1, 3)] {
        let (at_r, peak_r) = curves[rounded].largest(speeds);
        let (at_n, peak_n) = curves[new].largest(speeds);
        claims.push(
            Claim::new(
                if depth == "2 mm" { "1.8-2mm-same-largest-peak" } else { "1.8-1mm-same-largest-peak" },
                "Fig. 13, section 4.3",
                format!("{depth} flats: the largest peak is about the same for the new and the rounded flat"),
            )
            .judged(
                100.0 * (peak_n / peak_r - 1.0),
                format!("{peak_n:.2} W (new) vs {peak_r:.2} W (rounded)"),
                Criterion::Near { target: 0.0, tolerance: 2.0 },
                " %",
                "about what Fig. 13 can show at its scale",
            ),
        );
        claims.push(
            Claim::new(
                if depth == "2 mm" {
                    "1.8-2mm-new-peaks-first"
                } else {
                    "1.8-1mm-new-peaks-first"
                },
                "Fig. 13",
                format!("{depth} flats: the new flat reaches its largest peak at a lower speed"),
            )
            .holds(
                at_n < at_r,
                format!("{at_n} km/h vs {at_r} km/h"),
                "a comparison",
            ),
        );
        let last = speeds.len() - 1;
        let (high_n, high_r) = (curves[new].ratios[last], curves[rounded].ratios[last]);
        let claim = Claim::new(
            if depth == "2 mm" { "1.8-2mm-new-below-at-speed" } else { "1.8-1mm-new-below-at-speed" },
            "section 4.3, Fig. 13",
            format!("{depth} flats: at high speed (200 km/h) the new flat's peak is below the rounded flat's"),
        )
        .holds(
            high_n < high_r,
            format!("{high_n:.2} W (new) vs {high_r:.2} W (rounded)"),
            "a comparison",
        );
        claims.push(if depth == "1 mm" {
            claim.known_disagreement(
                "the paper's statement is general and Fig. 13 cannot be read precisely enough to \
                 tell whether it shows the same crossing",
            )
        } else {
            claim
        });
    }
    claims
}
