//! `railnoise hybrid-check`: the hybrid method against direct integration (section 5.3,
//! Figs. 16 and 17).

use std::path::Path;

use anyhow::Result;
use railnoise::hybrid::{HybridCase, HybridComparison};
use railnoise::paper;
use railnoise::study::{hybrid_case_of, hybrid_models_of, hybrid_study, HybridStudy};
use railnoise_plot::{grid_plot, hybrid_plot};

use crate::load::{load_from, located, ScenarioText};
use crate::output::Outputs;
use crate::say;
use crate::spectra::cell;
use crate::InputError;

/// The paper's range for judging the method [Hz], section 5.3.
const JUDGED_RANGE_HZ: [f64; 2] = [25.0, 5000.0];

/// Runs the command: the Fig. 16 case (or the scenario's cases), or with `grid` the Fig. 17
/// grid (with the scenario's models when a scenario is given), and writes the outputs to `out`.
pub fn hybrid(scenario: Option<&Path>, grid: bool, out: &Path) -> Result<()> {
    let input = ScenarioText::read_optional(scenario)?;
    if let (Some(input), true) = (&input, grid) {
        say(format!(
            "--grid: the 18 cases of Fig. 17 with the wheel, contact and track of {}; \
             its own [[defect]] cases are not run",
            input.source
        ));
    }
    let (study, outputs) = hybrid_outputs(input.as_ref(), grid, true, true)?;
    let header = format!(
        "{} against {} (direct integration)",
        study.models.simple_wheel.name(),
        study.models.modal_wheel.name()
    );
    let lines = std::iter::once(header).chain(study.comparisons.iter().map(report));
    outputs.write_and_report(out, lines)
}

/// The study of `railnoise hybrid-check` and its files: `hybrid.csv` (`hybrid_grid.csv` with
/// `grid`), and with `figures` the plot; `progress` shows a bar on standard error.
///
/// # Errors
/// A scenario without a `[[defect]]`, or whose models or cases cannot be built; the first
/// failing case.
pub fn hybrid_outputs(
    scenario: Option<&ScenarioText>,
    grid: bool,
    figures: bool,
    progress: bool,
) -> Result<(HybridStudy, Outputs)> {
    let source = scenario.map_or_else(|| "the paper's cases".to_string(), |s| s.source.clone());
    let (models, cases) = match scenario {
        Some(input) => {
            let loaded = load_from(Some(input))?;
            let first = loaded
                .cases
                .first()
                .ok_or_else(|| InputError("the scenario has no [[defect]]".to_string()))?;
            let models = hybrid_models_of(first)?;
            // The scenario's [simulation] revolutions, when it sets them, run every case.
            let explicit = loaded.scenario.simulation.revolutions.is_some();
            let mut cases = if grid {
                paper::fig17_grid()
            } else {
                loaded
                    .cases
                    .iter()
                    .map(|case| hybrid_case_of(case, explicit))
                    .collect::<Result<Vec<HybridCase>, _>>()?
            };
            // Its step and work bound run every case too, the Fig. 17 grid included.
            for case in &mut cases {
                if explicit {
                    case.revolutions = first.options.revolutions;
                }
                case.time_step = first.options.time_step;
                case.max_steps = first.options.max_steps;
            }
            (models, cases)
        }
        None if grid => (paper::hybrid_models(), paper::fig17_grid()),
        None => (paper::hybrid_models(), vec![paper::fig16_case()]),
    };
    let template = "{bar:40} {pos}/{len} cases, {elapsed} elapsed";
    let bar = crate::progress::bar(cases.len(), template, progress);
    let study = located(&source, hybrid_study(models, &cases, &|| bar.inc(1)))?;
    bar.finish_and_clear();
    let mut outputs = Outputs::new(figures);
    let stem = if grid { "hybrid_grid" } else { "hybrid" };
    outputs.add(&format!("{stem}.csv"), hybrid_csv(&study.comparisons)?);
    if grid {
        outputs.add_figure_with(stem, || grid_plot(&study))?;
    } else {
        outputs.add_figure_with(stem, || hybrid_plot(&study))?;
    }
    Ok((study, outputs))
}

/// Worst |direct − hybrid| and the largest correction, over the paper's 25–5000 Hz.
fn report(c: &HybridComparison) -> String {
    match c.worst_bands(JUDGED_RANGE_HZ[0], JUDGED_RANGE_HZ[1]) {
        Some(w) => format!(
            "{}: direct − hybrid at most {:.2} dB ({} Hz band); correction up to {:.1} dB ({} Hz band); {} revolutions",
            c.label,
            w.largest_error_db,
            w.largest_error_band_hz,
            w.largest_correction_db,
            w.largest_correction_band_hz,
            w.revolutions
        ),
        None => format!("{}: no band holds a harmonic", c.label),
    }
}

fn hybrid_csv(comparisons: &[HybridComparison]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "band_hz",
        "direct_db",
        "hybrid_db",
        "two_mass_db",
        "difference_db",
        "correction_db",
        "case",
    ])?;
    for c in comparisons {
        for b in &c.bands {
            writer.write_record([
                b.band.nominal.to_string(),
                cell(b.direct_db()),
                cell(b.hybrid_db()),
                cell(b.two_mass_db()),
                cell(b.error_db()),
                cell(b.correction_db()),
                c.label.clone(),
            ])?;
        }
    }
    Ok(writer.into_inner()?)
}
