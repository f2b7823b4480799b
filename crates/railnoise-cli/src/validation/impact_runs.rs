//! Section 1 of the report, continued: the time-domain runs against section 4.3.

use anyhow::Result;
use railnoise::interaction::{
    automatic_time_step, time_step::STEP_PER_INVERSE_OMEGA, ImpactSummary, SimulationOptions,
    Simulator,
};
use railnoise::scenario::Case;

use super::impact::{case_with, summary, FLATS};
use super::markdown::{verdict, Table};
use railnoise::spectrum::third_octave_bands;
use railnoise::study::run_case;
use railnoise_plot::chart::{render_svg, Panel, Series};
use railnoise_plot::time_history_plot;

pub(super) fn statements(text: &mut String) -> Result<()> {
    text.push_str(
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
    let losses = |s: &ImpactSummary| {
        s.losses_of_contact
            .iter()
            .map(|l| format!("{:.2}–{:.2} ms", l.start * 1e3, l.end * 1e3))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut table = Table::new(&["statement (paper)", "railnoise", "agrees"]);
    table.row(vec![
        "rounded 2 mm / 121 mm, 30 km/h: partial unloading, no loss of contact, peak ≈ 3.5 W"
            .into(),
        format!(
            "min {:.1} kN, {} losses, peak {:.3} W",
            r30.min_force / 1e3,
            r30.loss_of_contact_count(),
            r30.peak_ratio()
        ),
        verdict(r30.loss_of_contact_count() == 0 && (r30.peak_ratio() / 3.5 - 1.0).abs() <= 0.02),
    ]);
    table.row(vec![
        "rounded, 80 km/h: contact lost twice, peak > 4 W".into(),
        format!(
            "{} losses ({}), peak {:.3} W",
            r80.loss_of_contact_count(),
            losses(&r80),
            r80.peak_ratio()
        ),
        verdict(r80.loss_of_contact_count() == 2 && r80.peak_ratio() > 4.0),
    ]);
    let impact = |s: &ImpactSummary, i: usize| s.impacts.get(i).map_or(f64::NAN, |x| x.time * 1e3);
    let impact_force =
        |s: &ImpactSummary, i: usize| s.impacts.get(i).map_or(f64::NAN, |x| x.peak_force / 1e3);
    table.row(vec![
        "rounded, 80 km/h: first impact ≈ 3.5 ms, second loss ≈ 6 ms, second impact ≈ 7.5 ms, much smaller (Fig. 10(b), read by eye)".into(),
        format!(
            "impacts at {:.2} ms ({:.0} kN) and {:.2} ms ({:.0} kN); second loss at {:.2} ms",
            impact(&r80, 0),
            impact_force(&r80, 0),
            impact(&r80, 1),
            impact_force(&r80, 1),
            r80.losses_of_contact.get(1).map_or(f64::NAN, |l| l.start * 1e3)
        ),
        verdict((impact(&r80, 0) - 3.5).abs() < 0.5 && (impact(&r80, 1) - 7.5).abs() < 0.5 && impact_force(&r80, 1) < impact_force(&r80, 0)),
    ]);
    table.row(vec![
        "new 2 mm / 86 mm, 30 km/h: slight loss of contact, peak above the rounded flat's".into(),
        format!(
            "{} loss of {:.3} ms, peak {:.3} W vs {:.3} W",
            n30.loss_of_contact_count(),
            n30.time_out_of_contact() * 1e3,
            n30.peak_ratio(),
            r30.peak_ratio()
        ),
        verdict(n30.loss_of_contact_count() > 0 && n30.peak_force > r30.peak_force),
    ]);
    table.row(vec![
        "new, 80 km/h: peak below the rounded flat's".into(),
        format!("{:.3} W vs {:.3} W", n80.peak_ratio(), r80.peak_ratio()),
        verdict(n80.peak_force < r80.peak_force),
    ]);
    text.push_str(&table.render());
    text.push_str(
        "\nFig. 10(b) puts the first impact at about 3.5 ms; the model has it at 3.2 ms, within what \
         a reading of the figure allows (the flat takes 5.4 ms to pass at 80 km/h).\n\n",
    );
    Ok(())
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

pub(super) fn onset(text: &mut String) -> Result<()> {
    text.push_str("### 1.5 Where contact is first lost\n\n");
    let mut table = Table::new(&["flat", "load", "paper", "railnoise (to 0.1 km/h)", "agrees"]);
    let rounded = case_with("rounded", 2e-3, 0.121)?;
    let new = case_with("new", 2e-3, 0.086)?;
    let new_onset = onset_speed(&new, 100.0)?.unwrap_or(f64::NAN);
    let rounded_onset = onset_speed(&rounded, 100.0)?.unwrap_or(f64::NAN);
    table.row(vec![
        "2 mm new".into(),
        "100 kN".into(),
        "between 20 and 30 km/h (Fig. 11(a): slight loss at 30)".into(),
        format!("{new_onset:.1} km/h"),
        verdict(new_onset > 20.0 && new_onset <= 30.0),
    ]);
    table.row(vec![
        "2 mm rounded".into(),
        "100 kN".into(),
        "between 40 and 50 km/h (section 6.2: from 50 km/h)".into(),
        format!("{rounded_onset:.1} km/h"),
        verdict(rounded_onset > 40.0 && rounded_onset <= 50.0),
    ]);
    for load in [25.0, 50.0] {
        let kept: Vec<f64> = (2..=20)
            .map(|k| 10.0 * k as f64)
            .filter(|&v| {
                summary(&rounded, v, load)
                    .map(|s| s.loss_of_contact_count() == 0)
                    .unwrap_or(true)
            })
            .collect();
        table.row(vec![
            "2 mm rounded".into(),
            format!("{load} kN"),
            "contact lost at every speed (section 6.2, Fig. 23)".into(),
            if kept.is_empty() {
                "lost at every speed 20–200 km/h".into()
            } else {
                format!("kept at {kept:?} km/h")
            },
            verdict(kept.is_empty()),
        ]);
    }
    text.push_str(&table.render());
    text.push('\n');
    Ok(())
}

pub(super) fn convergence(text: &mut String) -> Result<()> {
    text.push_str(&format!(
        "### 1.6 Time step\n\nThe automatic step is h = {STEP_PER_INVERSE_OMEGA}/ω_max, ω_max the \
         largest |λ| of the system linearised at the static load ({:.3} µs for the paper's system \
         at 100 kN). Worst relative error of the peak force over the four flats of Fig. 13 at \
         10–200 km/h and 25, 50 and 100 kN, against h/64:\n\n",
        automatic_time_step(&case_with("r", 2e-3, 0.121)?.system)? * 1e6
    ));
    // Steps as multiples of the automatic one: h ω_max = 2, 1, 0.5 and 0.25 (the default).
    let multiples = [8.0, 4.0, 2.0, 1.0];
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
                let reference = peak(auto / 64.0)?;
                for (i, m) in multiples.iter().enumerate() {
                    let error = ((peak(auto * m)? - reference) / reference).abs();
                    if error > worst[i].0 {
                        worst[i] = (error, format!("{label}, {speed} km/h, {load} kN"));
                    }
                }
            }
        }
    }
    let mut table = Table::new(&["h ω_max", "worst peak-force error", "case"]);
    for (m, (e, case)) in multiples.iter().zip(&worst) {
        table.row(vec![
            format!("{}", STEP_PER_INVERSE_OMEGA * m),
            format!("{e:.1e}"),
            case.clone(),
        ]);
    }
    text.push_str(&table.render());
    text.push_str(
        "\nThe default sits where the worst case is 20 times inside the 1e-4 the tests demand; \
         halving the step from h ω_max = 1 shrinks the error of a case without loss of contact at \
         the fourth order of RK4 (tested).\n\n",
    );
    Ok(())
}

pub(super) fn histories(text: &mut String, figures: &mut Vec<(String, String)>) -> Result<()> {
    text.push_str("### 1.7 Time histories (Figs. 10 and 11)\n\n");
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
        figures.push((file.into(), time_history_plot(&outcomes)?.svg));
        text.push_str(&format!("{figure}: ![{label}](validation/{file})\n\n"));
    }
    Ok(())
}

pub(super) fn peak_ratios(text: &mut String, figures: &mut Vec<(String, String)>) -> Result<()> {
    text.push_str("### 1.8 Peak force against speed (Fig. 13)\n\n");
    let speeds: Vec<f64> = (2..=40).map(|k| 5.0 * k as f64).collect();
    let mut series = Vec::new();
    let mut table = Table::new(&["flat", "largest peak", "at", "peak at 200 km/h"]);
    for (label, depth, length) in FLATS {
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
        let (at, largest) =
            speeds
                .iter()
                .zip(&ratios)
                .fold((0.0, 0.0), |b, (&v, &r)| if r > b.1 { (v, r) } else { b });
        table.row(vec![
            label.into(),
            format!("{largest:.2} W"),
            format!("{at} km/h"),
            format!("{:.2} W", ratios[ratios.len() - 1]),
        ]);
        series.push(Series::solid(label, speeds.clone(), ratios));
    }
    text.push_str(&table.render());
    text.push_str(
        "\nAs in Fig. 13, the peak rises with speed, is reached at a lower speed by the new flats \
         and is about the same for both flats of one depth, since both follow eq. (4). At high \
         speed the 2 mm new flat stays below the 2 mm rounded flat, as the paper says; the 1 mm new \
         flat, however, climbs above the 1 mm rounded flat from about 140 km/h. The paper's \
         statement is general and its figure cannot be read precisely enough to tell whether it \
         shows the same crossing.\n\n![Peak ratio](validation/fig13_peak_ratio.svg)\n\n",
    );
    let panel = Panel {
        title: "Peak contact force over static load, W = 100 kN (Fig. 13)".into(),
        x_label: "train speed [km/h]".into(),
        y_label: "peak force / static load".into(),
        log_x: false,
        series,
    };
    figures.push((
        "fig13_peak_ratio.svg".into(),
        render_svg(&[panel], 800, 460)?,
    ));
    Ok(())
}
