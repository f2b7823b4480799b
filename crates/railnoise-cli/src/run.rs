//! `railnoise run`: one scenario, every case at the scenario speed.

use std::path::Path;

use anyhow::Result;
use railnoise::study::{run_cases, CaseOutcome, HistoryRows};
use railnoise_plot::{force_spectrum_plot, roughness_plot, time_history_plot};
use serde_json::json;

use crate::load::{load, located, Loaded};
use crate::output::Outputs;
use crate::report::{summary_json, summary_table, time_history_csv};
use crate::spectra::{equivalent_roughness_csv, force_spectrum_csv};
use crate::InputError;

/// Runs the scenario (or the reference case) and writes its outputs to `out`; `history` says
/// which steps `time_history.csv` keeps (none: the file is not written).
pub fn run(scenario: Option<&Path>, out: &Path, history: HistoryRows) -> Result<()> {
    let loaded = load(scenario)?;
    let outcomes = run_outcomes(&loaded)?;
    let outputs = run_outputs(&loaded, &outcomes, history, true)?;
    outputs.write_and_report(out, [summary_table(&outcomes).trim_end().to_string()])
}

/// Every case of a loaded scenario at its speed, with spectra.
///
/// # Errors
/// An [`InputError`] without `speed_kmh`; the first failing case, naming the scenario.
pub fn run_outcomes(loaded: &Loaded) -> Result<Vec<CaseOutcome>> {
    if loaded.scenario.speed_kmh.is_none() {
        return Err(InputError(format!(
            "{}: speed_kmh is required for `railnoise run`",
            loaded.source
        ))
        .into());
    }
    let bands = located(&loaded.source, loaded.scenario.spectra.bands())?;
    located(&loaded.source, run_cases(&loaded.cases, &bands))
}

/// The files of `railnoise run` for its outcomes: `summary.json`, `time_history.csv` (unless
/// `history` is none), `force_spectrum.csv`, `equivalent_roughness.csv`, and with `figures`
/// their plots.
///
/// # Errors
/// A table or plot that cannot be built.
pub fn run_outputs(
    loaded: &Loaded,
    outcomes: &[CaseOutcome],
    history: HistoryRows,
    figures: bool,
) -> Result<Outputs> {
    let summary = json!({
        "scenario": loaded.source,
        "cases": outcomes.iter().map(summary_json).collect::<Result<Vec<_>>>()?,
    });
    let mut outputs = Outputs::new(figures);
    outputs.add(
        "summary.json",
        serde_json::to_string_pretty(&summary)? + "\n",
    );
    if history != HistoryRows::None {
        outputs.add("time_history.csv", time_history_csv(outcomes, history)?);
    }
    outputs.add_figure_with("time_history", || time_history_plot(outcomes))?;
    outputs.add("force_spectrum.csv", force_spectrum_csv(outcomes)?);
    outputs.add_figure_with("force_spectrum", || force_spectrum_plot(outcomes))?;
    outputs.add(
        "equivalent_roughness.csv",
        equivalent_roughness_csv(outcomes)?,
    );
    outputs.add_figure_with("equivalent_roughness", || roughness_plot(outcomes))?;
    Ok(outputs)
}
