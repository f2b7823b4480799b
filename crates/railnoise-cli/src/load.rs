//! Reading a scenario file, or taking the built-in one.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use railnoise::scenario::{Case, Scenario, REFERENCE_SCENARIO};

use crate::InputError;

/// A scenario and its cases.
pub struct Loaded {
    /// Where it came from, for messages and outputs.
    pub source: String,
    /// The parsed file.
    pub scenario: Scenario,
    /// Its cases, ready to run.
    pub cases: Vec<Case>,
}

/// Reads, parses and checks a scenario file, without building its cases; prints the warnings
/// of values let through by `allow_out_of_range`.
pub fn load_scenario(path: &Path) -> Result<(String, Scenario)> {
    let text = fs::read_to_string(path)
        .map_err(|e| InputError(format!("cannot read the scenario {}: {e}", path.display())))?;
    let source = path.display().to_string();
    let scenario = located(&source, Scenario::from_toml(&text))?;
    warn(&located(&source, scenario.check())?);
    Ok((source, scenario))
}

/// Names the scenario an error came from, so that every message starts with the file.
pub fn located<T>(source: &str, result: railnoise::Result<T>) -> Result<T> {
    result.with_context(|| format!("in {source}"))
}

/// Prints warnings to standard error, each once.
fn warn(warnings: &[String]) {
    let mut seen = std::collections::HashSet::new();
    for warning in warnings {
        if seen.insert(warning) {
            eprintln!("warning: {warning}");
        }
    }
}

/// Loads a scenario file, or the built-in reference scenario for `None`. Files the scenario
/// names (profiles) are read relative to its directory.
pub fn load(path: Option<&Path>) -> Result<Loaded> {
    let (source, text, directory) = match path {
        Some(path) => {
            let text = fs::read_to_string(path).map_err(|e| {
                InputError(format!("cannot read the scenario {}: {e}", path.display()))
            })?;
            let directory = path.parent().map(Path::to_path_buf).unwrap_or_default();
            (path.display().to_string(), text, directory)
        }
        None => (
            "built-in reference scenario".to_string(),
            REFERENCE_SCENARIO.to_string(),
            PathBuf::new(),
        ),
    };
    let scenario = located(&source, Scenario::from_toml(&text))?;
    let read_file = |name: &str| -> Result<String, String> {
        let full = directory.join(name);
        fs::read_to_string(&full).map_err(|e| format!("cannot read {}: {e}", full.display()))
    };
    let cases = located(&source, scenario.cases(&read_file))?;
    let warnings: Vec<String> = cases.iter().flat_map(|c| c.warnings.clone()).collect();
    warn(&warnings);
    Ok(Loaded {
        source,
        scenario,
        cases,
    })
}
