//! Reading a scenario file, or taking the built-in one.

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use railnoise::scenario::{Case, Scenario, REFERENCE_SCENARIO};

use crate::InputError;

/// Largest scenario file read [bytes]. The shipped scenarios are a few kB; parsing holds the
/// document several times over in memory, and 10 MB is thousands of times any real scenario.
pub const MAX_SCENARIO_BYTES: u64 = 10 * 1024 * 1024;

/// Largest file a scenario names (a measured profile) [bytes]. 50 MB is about two million
/// samples, far finer than any profilometer records over one wheel circumference.
pub const MAX_NAMED_FILE_BYTES: u64 = 50 * 1024 * 1024;

/// Reads at most `limit` bytes of a file as text, through `take` so that an endless stream
/// (a device, a pipe) cannot exhaust memory; `Err` with the reason, without the file name.
fn read_bounded(path: &Path, limit: u64) -> Result<String, String> {
    let file = fs::File::open(path).map_err(|e| e.to_string())?;
    let mut bytes = Vec::new();
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "larger than the limit of {} MB",
            limit / (1024 * 1024)
        ));
    }
    String::from_utf8(bytes).map_err(|e| format!("not UTF-8 text ({e})"))
}

/// Reads the scenario file. A pipe is allowed here (`railnoise run <(generate)`), since the
/// size bound ends an endless one.
pub(crate) fn read_scenario(path: &Path) -> Result<String> {
    read_bounded(path, MAX_SCENARIO_BYTES)
        .map_err(|e| InputError(format!("cannot read the scenario {}: {e}", path.display())).into())
}

/// Reads a file a scenario names under `key` (a profile's `file`, a `modes_file`), relative to
/// the scenario's directory: regular files only, checked before opening, because opening a
/// FIFO for reading blocks until a writer comes; at most [`MAX_NAMED_FILE_BYTES`].
pub fn read_named(directory: &Path, key: &str, name: &str) -> Result<String, String> {
    let full = directory.join(name);
    let fail = |reason: String| {
        format!(
            "cannot read {} (named by `{key}`): {reason}",
            full.display()
        )
    };
    let metadata = fs::metadata(&full).map_err(|e| fail(e.to_string()))?;
    if !metadata.is_file() {
        return Err(fail(
            "not a regular file (a FIFO, device or directory); name a regular file".to_string(),
        ));
    }
    read_bounded(&full, MAX_NAMED_FILE_BYTES).map_err(fail)
}

/// A scenario's text, where it came from, and the directory the files it names are read from:
/// a file read from disk, or text from elsewhere (the Python package's dictionaries).
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioText {
    /// Where it came from, for messages and outputs (the path, for a file).
    pub source: String,
    /// The TOML.
    pub text: String,
    /// Where the files it names (profiles, modal data, roughness) are read from.
    pub directory: PathBuf,
}

impl ScenarioText {
    /// Reads a scenario file.
    ///
    /// # Errors
    /// An [`InputError`] if it cannot be read.
    pub fn read(path: &Path) -> Result<Self> {
        Ok(ScenarioText {
            source: path.display().to_string(),
            text: read_scenario(path)?,
            directory: path.parent().map(Path::to_path_buf).unwrap_or_default(),
        })
    }

    /// Reads the scenario file at `path`, if one is given.
    ///
    /// # Errors
    /// As [`ScenarioText::read`].
    pub fn read_optional(path: Option<&Path>) -> Result<Option<Self>> {
        path.map(Self::read).transpose()
    }

    /// `input`, or for `None` the built-in scenario `default`, named `default_name` in
    /// messages (its named files are read from the working directory).
    pub fn or_built_in<'a>(
        input: Option<&'a ScenarioText>,
        default: &str,
        default_name: &str,
    ) -> std::borrow::Cow<'a, ScenarioText> {
        match input {
            Some(input) => std::borrow::Cow::Borrowed(input),
            None => std::borrow::Cow::Owned(ScenarioText {
                source: default_name.to_string(),
                text: default.to_string(),
                directory: PathBuf::new(),
            }),
        }
    }

    /// Reads a file this scenario names under `key`, relative to its directory.
    pub fn read_named(&self, key: &str, name: &str) -> Result<String, String> {
        read_named(&self.directory, key, name)
    }
}

/// A scenario and its cases.
pub struct Loaded {
    /// Where it came from, for messages and outputs.
    pub source: String,
    /// The parsed file.
    pub scenario: Scenario,
    /// Its cases, ready to run.
    pub cases: Vec<Case>,
}

/// Parses and checks a scenario, without building its cases; prints the warnings of values
/// let through by `allow_out_of_range`.
pub fn parse_scenario(input: &ScenarioText) -> Result<(String, Scenario)> {
    let (scenario, warnings) = parse_and_check(input)?;
    warn(&warnings);
    Ok((input.source.clone(), scenario))
}

/// A scenario parsed and checked against the ranges of its values, with the notes of
/// implausible values let through by `allow_out_of_range`.
pub fn parse_and_check(input: &ScenarioText) -> Result<(Scenario, Vec<String>)> {
    let scenario = located(&input.source, Scenario::from_toml(&input.text))?;
    let warnings = located(&input.source, scenario.check())?;
    Ok((scenario, warnings))
}

/// Names the scenario an error came from, so that every message starts with the file.
pub fn located<T>(source: &str, result: railnoise::Result<T>) -> Result<T> {
    result.with_context(|| format!("in {source}"))
}

/// Prints warnings to standard error, each once.
pub(crate) fn warn(warnings: &[String]) {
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
    load_text(path, REFERENCE_SCENARIO, "built-in reference scenario")
}

/// As [`load`], from a scenario's text.
pub fn load_from(input: Option<&ScenarioText>) -> Result<Loaded> {
    load_input(input, REFERENCE_SCENARIO, "built-in reference scenario")
}

/// As [`load`], with `default` (named `default_name` in messages) for `None`.
pub fn load_text(path: Option<&Path>, default: &str, default_name: &str) -> Result<Loaded> {
    let input = ScenarioText::read_optional(path)?;
    load_input(input.as_ref(), default, default_name)
}

/// As [`load_text`], from a scenario's text.
pub fn load_input(
    input: Option<&ScenarioText>,
    default: &str,
    default_name: &str,
) -> Result<Loaded> {
    let input = ScenarioText::or_built_in(input, default, default_name);
    let source = input.source.clone();
    let scenario = located(&source, Scenario::from_toml(&input.text))?;
    let read_file = |name: &str| input.read_named("file", name);
    let cases = located(&source, scenario.cases(&read_file))?;
    let warnings: Vec<String> = cases.iter().flat_map(|c| c.warnings.clone()).collect();
    warn(&warnings);
    Ok(Loaded {
        source,
        scenario,
        cases,
    })
}
