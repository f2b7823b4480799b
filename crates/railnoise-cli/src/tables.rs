//! Every command's tables in memory, for other front ends (the Python package): the files the
//! command writes, byte for byte, without its plots.

use anyhow::Result;
use railnoise::scenario::DefectInput;
use railnoise::study::HistoryRows;

use crate::load::load_from;
pub use crate::load::ScenarioText;

/// Files by name, in the order the command writes them.
pub type Files = Vec<(String, Vec<u8>)>;

/// The rows of `time_history.csv` that `run --history NAME` writes ("full", "decimated",
/// "none").
///
/// # Errors
/// Another name: `history = "…": must be …`, listing the names.
pub fn history_rows(name: &str) -> Result<HistoryRows, String> {
    named::<crate::History>("history", name).map(crate::History::rows)
}

/// The defect input of the noise stage that `--input NAME` chooses ("equivalent-roughness",
/// "x0").
///
/// # Errors
/// Another name: `input = "…": must be …`, listing the names.
pub fn defect_input(name: &str) -> Result<DefectInput, String> {
    named::<crate::NoiseInput>("input", name).map(crate::NoiseInput::library)
}

/// The value of a command-line choice by its name, as the option reads it.
fn named<T: clap::ValueEnum>(key: &str, name: &str) -> Result<T, String> {
    T::from_str(name, false).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(T::to_possible_value)
            .map(|value| format!("{:?}", value.get_name()))
            .collect();
        let allowed = match names.split_last() {
            Some((last, [])) => last.clone(),
            Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
            None => String::new(),
        };
        format!("{key} = {name:?}: must be {allowed}")
    })
}

/// `railnoise run`: `summary.json`, `time_history.csv` (unless `history` is none),
/// `force_spectrum.csv`, `equivalent_roughness.csv`; the reference case for `None`.
///
/// # Errors
/// As the command's.
pub fn run(scenario: Option<&ScenarioText>, history: HistoryRows) -> Result<Files> {
    let loaded = load_from(scenario)?;
    let outcomes = crate::run::run_outcomes(&loaded)?;
    Ok(crate::run::run_outputs(&loaded, &outcomes, history, false)?.into_files())
}

/// `railnoise sweep`: `sweep.csv` and `sweep_bands.csv`, over speeds [km/h] and loads \[kN\]
/// (the scenario's load for `None`), with a progress bar on standard error if `progress`.
///
/// # Errors
/// As the command's.
pub fn sweep(
    scenario: Option<&ScenarioText>,
    speeds_kmh: &[f64],
    loads_kn: Option<&[f64]>,
    progress: bool,
) -> Result<Files> {
    let loaded = load_from(scenario)?;
    let points = crate::sweep::sweep_with_progress(&loaded, speeds_kmh, loads_kn, progress)?;
    Ok(crate::sweep::sweep_outputs(&points, false)?.into_files())
}

/// A scenario parsed and checked against the ranges of its values, as every command does
/// first; returns the notes of implausible values let through by `allow_out_of_range`.
///
/// # Errors
/// A scenario that does not parse, or a value out of its range.
pub fn check(scenario: &ScenarioText) -> Result<Vec<String>> {
    Ok(crate::load::parse_and_check(scenario)?.1)
}

/// `railnoise track`: `track_receptance.csv` and `track_fit.json`.
///
/// # Errors
/// As the command's.
pub fn track(scenario: Option<&ScenarioText>) -> Result<Files> {
    Ok(crate::track::track_outputs(scenario, false)?.into_files())
}

/// `railnoise wheel-modes`: `modes.csv`, `modes.json` and `modal_wheel_receptance.csv`.
///
/// # Errors
/// As the command's.
pub fn wheel_modes(scenario: Option<&ScenarioText>) -> Result<Files> {
    Ok(crate::wheel_modes::wheel_modes_outputs(scenario, false)?.into_files())
}

/// `railnoise hybrid-check`: `hybrid.csv`, or `hybrid_grid.csv` with `grid`; `progress` shows a
/// bar on standard error.
///
/// # Errors
/// As the command's.
pub fn hybrid_check(scenario: Option<&ScenarioText>, grid: bool, progress: bool) -> Result<Files> {
    let (_, outputs) = crate::hybrid_check::hybrid_outputs(scenario, grid, false, progress)?;
    Ok(outputs.into_files())
}

/// `railnoise noise`: `noise.csv`, `noise_components.csv`, `noise_sensitivity.csv`,
/// `noise_summary.json` (and `cnossos.csv` with a `[cnossos]` table), at `speeds_kmh` (a grid
/// as `--speeds-kmh` reads it; the scenario's speed for `None`); the Fig. 20 case for no
/// scenario.
///
/// # Errors
/// As the command's.
pub fn noise(
    scenario: Option<&ScenarioText>,
    speeds_kmh: Option<&str>,
    input: Option<DefectInput>,
    progress: bool,
) -> Result<Files> {
    let (outputs, _) = crate::noise::noise_outputs(scenario, speeds_kmh, input, false, progress)?;
    Ok(outputs.into_files())
}

/// `railnoise noise-sweep`: `noise_sweep.csv` and `noise_slopes.csv` over the grids (as
/// `--speeds-kmh` and `--loads-kn` read them; the scenario's or Fig. 21's for `None`).
///
/// # Errors
/// As the command's.
pub fn noise_sweep(
    scenario: Option<&ScenarioText>,
    speeds_kmh: Option<&str>,
    loads_kn: Option<&str>,
    input: Option<DefectInput>,
    progress: bool,
) -> Result<Files> {
    let grid = (speeds_kmh, loads_kn);
    let outputs = crate::noise::noise_sweep_outputs(scenario, grid, input, false, progress)?.0;
    Ok(outputs.into_files())
}

/// `railnoise radiation`: `rail_radiation.csv`, `sleeper_radiation.csv` and, unless
/// `skip_wheel`, `wheel_radiation.csv` and `radiation.json`.
///
/// # Errors
/// As the command's.
pub fn radiation(scenario: Option<&ScenarioText>, skip_wheel: bool) -> Result<Files> {
    let (outputs, _) = crate::radiation::radiation_outputs(scenario, skip_wheel, false)?;
    Ok(outputs.into_files())
}

/// `railnoise cnossos`: `cnossos_cases.csv` for the text of a case table (named `name` in
/// messages).
///
/// # Errors
/// As the command's.
pub fn cnossos_cases(text: &str, name: &str) -> Result<Files> {
    Ok(crate::cnossos::cnossos_outputs(text, name)?.0.into_files())
}

/// Reads a case table as `railnoise cnossos --cases` does: its text and the name its messages
/// use.
///
/// # Errors
/// An [`InputError`](crate::InputError) if it cannot be read.
pub fn read_cases(path: &std::path::Path) -> Result<(String, String)> {
    Ok((
        crate::cnossos::read_cases(path)?,
        crate::cnossos::cases_name(path),
    ))
}

/// `railnoise wheel`: `wheel_receptance.csv`.
///
/// # Errors
/// As the command's.
pub fn wheel(scenario: Option<&ScenarioText>) -> Result<Files> {
    Ok(crate::wheel::wheel_outputs(scenario, false)?.0.into_files())
}

/// `railnoise cnossos-flat`: `cnossos_flat_roughness.csv` and `cnossos_flat.csv` over the
/// grids (as `--speeds-kmh` and `--loads-kn` read them; the scenario's for `None`).
///
/// # Errors
/// As the command's.
pub fn cnossos_flat(
    scenario: Option<&ScenarioText>,
    speeds_kmh: Option<&str>,
    loads_kn: Option<&str>,
) -> Result<Files> {
    let (outputs, _) = crate::cnossos_flat::cnossos_flat_outputs(scenario, speeds_kmh, loads_kn)?;
    Ok(outputs.into_files())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn choices_are_read_by_their_option_names() {
        assert_eq!(history_rows("full"), Ok(HistoryRows::Full));
        assert_eq!(history_rows("decimated"), Ok(HistoryRows::default()));
        assert_eq!(defect_input("x0"), Ok(DefectInput::X0));
        assert_eq!(
            history_rows("some").unwrap_err(),
            "history = \"some\": must be \"full\", \"decimated\" or \"none\""
        );
        assert_eq!(
            defect_input("loud").unwrap_err(),
            "input = \"loud\": must be \"equivalent-roughness\" or \"x0\""
        );
    }
}
