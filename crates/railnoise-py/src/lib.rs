//! The native part of the Python package `railnoise` (`railnoise._railnoise`).
//!
//! A thin layer over the command-line tool's tables ([`railnoise_cli::tables`]): each function
//! runs the pipeline of one command without the interpreter lock and returns the files that
//! command writes, byte for byte, as `(name, bytes)` pairs; the Python side turns the CSV into
//! DataFrames and the JSON into dictionaries. A scenario comes as `(toml, source, directory)`:
//! its text, where it came from (a path, for messages and `ScenarioError.file`) and the
//! directory the files it names are read from.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use pyo3::import_exception;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use railnoise::scenario::{DefectInput, Scenario, REFERENCE_SCENARIO};
use railnoise_cli::tables::{self, Files, ScenarioText};

// Defined in Python (`railnoise/_errors.py`), with their documentation and attributes.
import_exception!(railnoise._errors, ScenarioError);
import_exception!(railnoise._errors, ComputationError);

/// A scenario as the Python side passes it: (TOML, source, directory, read from a file).
type ScenarioArg = Option<(String, String, String, bool)>;

/// A scenario's text for the tables, and the file it was read from (for
/// [`ScenarioError`]'s `.file`).
fn scenario_input(
    (text, source, directory, from_file): (String, String, String, bool),
) -> (ScenarioText, Option<String>) {
    let file = from_file.then(|| source.clone());
    let input = ScenarioText {
        source,
        text,
        directory: PathBuf::from(directory),
    };
    (input, file)
}

/// Runs `work` without the interpreter lock; an error becomes [`ScenarioError`] or
/// [`ComputationError`] as the command line's exit code would be 1 or 2, and a panic (which
/// the library promises never to raise) a [`ComputationError`] rather than an abort.
fn compute<T: Send>(
    py: Python<'_>,
    file: Option<&str>,
    work: impl FnOnce() -> anyhow::Result<T> + Send,
) -> PyResult<T> {
    match py.detach(|| catch_unwind(AssertUnwindSafe(work))) {
        Ok(Ok(value)) => Ok(value),
        Ok(Err(error)) => Err(python_error(&error, file)),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(ToString::to_string)
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            Err(ComputationError::new_err(format!("internal error: {what}")))
        }
    }
}

/// The Python exception for an error, with the command line's message.
fn python_error(error: &anyhow::Error, file: Option<&str>) -> PyErr {
    let message = format!("{error:#}");
    if railnoise_cli::exit_code(error) != 1 {
        return ComputationError::new_err(message);
    }
    let details = Details::of(error);
    ScenarioError::new_err((
        message,
        details.key,
        details.value,
        details.allowed,
        file.map(str::to_string),
    ))
}

/// What a [`ScenarioError`] says besides its message.
#[derive(Default)]
struct Details {
    key: Option<String>,
    value: Option<f64>,
    allowed: Option<String>,
}

impl Details {
    /// The key, value and allowed range of the first library error along the chain.
    fn of(error: &anyhow::Error) -> Self {
        use railnoise::Error as E;
        let Some(library) = error
            .chain()
            .find_map(|c| c.downcast_ref::<railnoise::Error>())
        else {
            return Details::default();
        };
        match library.root() {
            E::OutOfRange {
                parameter,
                value,
                unit,
                allowed,
            } => Details {
                key: Some(parameter.clone()),
                value: Some(*value),
                allowed: Some(allowed.show(*unit)),
            },
            E::Implausible {
                key,
                value,
                unit,
                low,
                high,
                ..
            } => Details {
                key: Some(key.clone()),
                value: Some(*value),
                allowed: Some(format!("{}–{}", unit.number(*low), unit.show_value(*high))),
            },
            E::MissingKey { key, .. } => Details {
                key: Some(key.clone()),
                ..Details::default()
            },
            E::KeyNotForKind { key, allowed, .. } => Details {
                key: Some(key.clone()),
                allowed: Some(allowed.join(", ")),
                ..Details::default()
            },
            E::Scenario(message) => Details {
                key: parse_error_key(message),
                ..Details::default()
            },
            _ => Details::default(),
        }
    }
}

/// The key a TOML parse error is about: the field it names (`unknown field `x``, `missing
/// field `x``), else the key of the line it quotes (`3 | model = "lumped"`).
fn parse_error_key(message: &str) -> Option<String> {
    for pattern in ["unknown field `", "missing field `"] {
        if let Some(start) = message.find(pattern) {
            let rest = &message[start + pattern.len()..];
            return rest.split('`').next().map(str::to_string);
        }
    }
    message.lines().find_map(|line| {
        let (number, text) = line.split_once('|')?;
        number.trim().parse::<usize>().ok()?;
        let (key, _) = text.split_once('=')?;
        let key = key.trim();
        let plain = !key.is_empty()
            && key
                .chars()
                .all(|c| c.is_alphanumeric() || c == '_' || c == '-');
        plain.then(|| key.to_string())
    })
}

/// Runs a command on a scenario without the interpreter lock ([`compute`]): its files.
fn command(
    py: Python<'_>,
    scenario: ScenarioArg,
    work: impl FnOnce(Option<&ScenarioText>) -> anyhow::Result<Files> + Send,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    let (input, file) = scenario.map(scenario_input).unzip();
    let file = file.flatten();
    let out = compute(py, file.as_deref(), || work(input.as_ref()))?;
    Ok(files(py, out))
}

/// The files as (name, bytes) pairs.
fn files(py: Python<'_>, files: Files) -> Vec<(String, Py<PyBytes>)> {
    files
        .into_iter()
        .map(|(name, bytes)| (name, PyBytes::new(py, &bytes).unbind()))
        .collect()
}

/// The built-in reference scenario's TOML.
#[pyfunction]
fn reference_toml() -> &'static str {
    REFERENCE_SCENARIO
}

/// Reads a scenario file as the command line does: (TOML, source, directory).
#[pyfunction]
fn read_scenario(py: Python<'_>, path: PathBuf) -> PyResult<(String, String, String)> {
    let file = path.display().to_string();
    let read = compute(py, Some(&file), || ScenarioText::read(&path))?;
    let directory = read.directory.display().to_string();
    Ok((read.text, read.source, directory))
}

/// Parses and checks a scenario; returns the notes of implausible values let through.
#[pyfunction]
fn check_scenario(
    py: Python<'_>,
    scenario: (String, String, String, bool),
) -> PyResult<Vec<String>> {
    let (input, file) = scenario_input(scenario);
    compute(py, file.as_deref(), || tables::check(&input))
}

/// A scenario's TOML as JSON (the same keys), for `Scenario.to_dict`.
#[pyfunction]
fn scenario_json(py: Python<'_>, toml_text: String) -> PyResult<String> {
    compute(py, None, || {
        let scenario = Scenario::from_toml(&toml_text)?;
        Ok(serde_json::to_string(&scenario)?)
    })
}

/// A scenario given as JSON (the keys of the TOML), written as TOML, for `Scenario.from_dict`.
/// `null` means a key left out.
#[pyfunction]
fn scenario_toml(py: Python<'_>, json_text: String) -> PyResult<String> {
    compute(py, None, || {
        let mut value: serde_json::Value = serde_json::from_str(&json_text)?;
        drop_nulls(&mut value);
        if !value.is_object() {
            return Err(railnoise_cli::InputError(
                "a scenario is a dictionary of its tables and keys".to_string(),
            )
            .into());
        }
        toml::to_string(&value).map_err(|e| {
            railnoise_cli::InputError(format!("the scenario cannot be written as TOML: {e}")).into()
        })
    })
}

fn drop_nulls(value: &mut serde_json::Value) {
    match value {
        serde_json::Value::Object(map) => {
            map.retain(|_, v| !v.is_null());
            map.values_mut().for_each(drop_nulls);
        }
        serde_json::Value::Array(items) => items.iter_mut().for_each(drop_nulls),
        _ => {}
    }
}

/// Whether two scenarios' TOML parse to the same scenario.
#[pyfunction]
fn scenarios_equal(py: Python<'_>, a: String, b: String) -> PyResult<bool> {
    compute(py, None, || {
        Ok(Scenario::from_toml(&a)? == Scenario::from_toml(&b)?)
    })
}

/// `railnoise run`: `history` is "full", "decimated" or "none".
#[pyfunction]
#[pyo3(signature = (scenario, history = "full"))]
fn run(
    py: Python<'_>,
    scenario: ScenarioArg,
    history: &str,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    let rows = tables::history_rows(history).map_err(ScenarioError::new_err)?;
    command(py, scenario, |scenario| tables::run(scenario, rows))
}

/// `railnoise sweep` over speeds [km/h] and loads [kN] (the scenario's for None).
#[pyfunction]
#[pyo3(signature = (scenario, speeds_kmh, loads_kn = None, progress = true))]
fn sweep(
    py: Python<'_>,
    scenario: ScenarioArg,
    speeds_kmh: Vec<f64>,
    loads_kn: Option<Vec<f64>>,
    progress: bool,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    command(py, scenario, |scenario| {
        tables::sweep(scenario, &speeds_kmh, loads_kn.as_deref(), progress)
    })
}

/// `railnoise track`.
#[pyfunction]
fn track(py: Python<'_>, scenario: ScenarioArg) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    command(py, scenario, tables::track)
}

/// `railnoise wheel-modes`.
#[pyfunction]
fn wheel_modes(py: Python<'_>, scenario: ScenarioArg) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    command(py, scenario, tables::wheel_modes)
}

/// `railnoise hybrid-check`, with `grid` the Fig. 17 grid.
#[pyfunction]
#[pyo3(signature = (scenario, grid = false, progress = true))]
fn hybrid_check(
    py: Python<'_>,
    scenario: ScenarioArg,
    grid: bool,
    progress: bool,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    command(py, scenario, |scenario| {
        tables::hybrid_check(scenario, grid, progress)
    })
}

/// `railnoise wheel`.
#[pyfunction]
fn wheel(py: Python<'_>, scenario: ScenarioArg) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    command(py, scenario, tables::wheel)
}

/// `railnoise cnossos-flat` over grids (`--speeds-kmh` and `--loads-kn`'s text).
#[pyfunction]
#[pyo3(signature = (scenario, speeds_kmh = None, loads_kn = None))]
fn cnossos_flat(
    py: Python<'_>,
    scenario: ScenarioArg,
    speeds_kmh: Option<String>,
    loads_kn: Option<String>,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    command(py, scenario, |scenario| {
        tables::cnossos_flat(scenario, speeds_kmh.as_deref(), loads_kn.as_deref())
    })
}

/// The defect input of the noise stage, as `--input` reads it.
fn defect_input(input: Option<&str>) -> PyResult<Option<DefectInput>> {
    input
        .map(|name| tables::defect_input(name).map_err(|e| ScenarioError::new_err((e, "input"))))
        .transpose()
}

/// `railnoise noise` at the speeds of a grid (`--speeds-kmh`'s text; the scenario's speed
/// for None).
#[pyfunction]
#[pyo3(signature = (scenario, speeds_kmh = None, input = None, progress = true))]
fn noise(
    py: Python<'_>,
    scenario: ScenarioArg,
    speeds_kmh: Option<String>,
    input: Option<&str>,
    progress: bool,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    let input = defect_input(input)?;
    command(py, scenario, |scenario| {
        tables::noise(scenario, speeds_kmh.as_deref(), input, progress)
    })
}

/// `railnoise noise-sweep` over grids (`--speeds-kmh` and `--loads-kn`'s text).
#[pyfunction]
#[pyo3(signature = (scenario, speeds_kmh = None, loads_kn = None, input = None, progress = true))]
fn noise_sweep(
    py: Python<'_>,
    scenario: ScenarioArg,
    speeds_kmh: Option<String>,
    loads_kn: Option<String>,
    input: Option<&str>,
    progress: bool,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    let input = defect_input(input)?;
    command(py, scenario, |scenario| {
        let (speeds, loads) = (speeds_kmh.as_deref(), loads_kn.as_deref());
        tables::noise_sweep(scenario, speeds, loads, input, progress)
    })
}

/// `railnoise radiation [--skip-wheel]`.
#[pyfunction]
#[pyo3(signature = (scenario, skip_wheel = false))]
fn radiation(
    py: Python<'_>,
    scenario: ScenarioArg,
    skip_wheel: bool,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    command(py, scenario, |scenario| {
        tables::radiation(scenario, skip_wheel)
    })
}

/// `railnoise cnossos` for a case table's text, named `name` in messages.
#[pyfunction]
fn cnossos_cases(
    py: Python<'_>,
    text: String,
    name: String,
) -> PyResult<Vec<(String, Py<PyBytes>)>> {
    let out = compute(py, None, || tables::cnossos_cases(&text, &name))?;
    Ok(files(py, out))
}

/// Reads a CNOSSOS-EU case table as `railnoise cnossos --cases` does: its text and name.
#[pyfunction]
fn read_cases(py: Python<'_>, path: PathBuf) -> PyResult<(String, String)> {
    let file = path.display().to_string();
    compute(py, Some(&file), || tables::read_cases(&path))
}

/// The module.
#[pymodule]
fn _railnoise(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_function(wrap_pyfunction!(reference_toml, module)?)?;
    module.add_function(wrap_pyfunction!(read_scenario, module)?)?;
    module.add_function(wrap_pyfunction!(check_scenario, module)?)?;
    module.add_function(wrap_pyfunction!(scenario_json, module)?)?;
    module.add_function(wrap_pyfunction!(scenario_toml, module)?)?;
    module.add_function(wrap_pyfunction!(scenarios_equal, module)?)?;
    module.add_function(wrap_pyfunction!(run, module)?)?;
    module.add_function(wrap_pyfunction!(sweep, module)?)?;
    module.add_function(wrap_pyfunction!(track, module)?)?;
    module.add_function(wrap_pyfunction!(wheel_modes, module)?)?;
    module.add_function(wrap_pyfunction!(hybrid_check, module)?)?;
    module.add_function(wrap_pyfunction!(wheel, module)?)?;
    module.add_function(wrap_pyfunction!(cnossos_flat, module)?)?;
    module.add_function(wrap_pyfunction!(noise, module)?)?;
    module.add_function(wrap_pyfunction!(noise_sweep, module)?)?;
    module.add_function(wrap_pyfunction!(radiation, module)?)?;
    module.add_function(wrap_pyfunction!(cnossos_cases, module)?)?;
    module.add_function(wrap_pyfunction!(read_cases, module)?)?;
    Ok(())
}
