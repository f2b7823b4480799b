//! The one error type of the library.
//!
//! Every variant carries the values that make it actionable: the offending field, its value in
//! the unit a user writes it in, and the allowed range. Kernels that run after validation do
//! not return errors; everything is checked once when a model is constructed.

use std::fmt;

use crate::units::Unit;

/// Result alias used throughout the library.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong in `railnoise`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter lies outside its physically meaningful range.
    #[error("{parameter} = {}: must be {}", unit.show_value(*value), allowed.show(*unit))]
    OutOfRange {
        /// Name of the parameter: the library's own name (`radius`, `depth`), or the scenario
        /// key (`radius_m`) once the scenario layer has mapped it.
        parameter: String,
        /// The value as given, in `unit`.
        value: f64,
        /// The unit of `value` and of the limits in `allowed`.
        unit: Unit,
        /// What the value must be.
        allowed: Allowed,
    },
    /// A value is valid to the model but outside the range a railway engineer would expect,
    /// which usually means a wrong unit or a typo.
    #[error(
        "{key} = {} is outside {}–{}{}; set [simulation] allow_out_of_range = true to run it anyway",
        unit.show_value(*value),
        unit.number(*low),
        unit.show_value(*high),
        hint.map(|h| format!("; did you mean {}?", unit.show_value(h))).unwrap_or_default()
    )]
    Implausible {
        /// The scenario key, with an index for lists (`masses_kg[1]`).
        key: String,
        /// The value as written, in `unit`.
        value: f64,
        /// The unit of the key.
        unit: Unit,
        /// Lowest plausible value, in `unit`.
        low: f64,
        /// Highest plausible value, in `unit`.
        high: f64,
        /// The value read in a neighbouring unit, when that would be plausible.
        hint: Option<f64>,
    },
    /// A required key is missing from a table.
    #[error("{table} needs {key}")]
    MissingKey {
        /// The key.
        key: String,
        /// The table, as written in the file (`[wheel]`, `[[defect]]`).
        table: String,
    },
    /// A command needs a table the scenario does not have.
    #[error("the scenario has no {table}, which {needed_by} needs")]
    MissingTable {
        /// The table (`[track]`, `[[defect]]`).
        table: String,
        /// What needs it (a command, or "a run").
        needed_by: String,
    },
    /// A key that the chosen kind or model does not read.
    #[error("{key} does not apply to {kind} (it reads {})", allowed.join(", "))]
    KeyNotForKind {
        /// The key given.
        key: String,
        /// The kind or model, as written (`kind = "profile"`).
        kind: String,
        /// The keys that kind reads.
        allowed: Vec<String>,
    },
    /// Two defects on the same wheel overlap on the tread.
    #[error(
        "defects overlap on the tread: {first} runs from {} to {} mm and {second} starts at \
         {} mm; move one further around the tread",
        tread_mm(*first_start),
        tread_mm(*first_end),
        tread_mm(*second_start)
    )]
    Overlap {
        /// Label of the defect that starts first.
        first: String,
        /// Where it starts around the tread \[m\].
        first_start: f64,
        /// Where it ends around the tread \[m\] (beyond the circumference when it wraps).
        first_end: f64,
        /// Label of the defect it runs into.
        second: String,
        /// Where that one starts \[m\] (plus the circumference when it wraps).
        second_start: f64,
    },
    /// Two parameters that must agree do not (free-form: no caller matches on these).
    #[error("{message}")]
    Inconsistent {
        /// What disagrees, with the numbers.
        message: String,
    },
    /// A sampled profile or a roughness spectrum (CSV) cannot be used.
    #[error("{source_name}, line {line}: {message}")]
    Profile {
        /// Where the profile came from (a file name).
        source_name: String,
        /// One-based line number in the file (0 when the whole file is at fault).
        line: usize,
        /// What is wrong with it.
        message: String,
    },
    /// A field of a CNOSSOS-EU test-case table (CSV) cannot be used
    /// ([`crate::cnossos::cases::parse_cases`]).
    #[error(
        "{source_name}, {}, column {column}: {message}",
        if *row == 0 { format!("header (line {line})") } else { format!("row {row} (line {line})") }
    )]
    CaseField {
        /// Where the table came from (a file name).
        source_name: String,
        /// One-based data row, the header not counted (0 for the header itself).
        row: usize,
        /// One-based line in the file.
        line: usize,
        /// The column, as named in the header (empty when the whole row is at fault).
        column: String,
        /// What is wrong with the field.
        message: String,
    },
    /// The requested integration step would make the explicit integrator unstable.
    #[error(
        "time step {dt_us:.4} µs exceeds the RK4 stability limit {limit_us:.4} µs of this \
         system ({reason}); use a step below the limit or leave it to the automatic choice"
    )]
    TimeStepTooLarge {
        /// The requested step \[µs\].
        dt_us: f64,
        /// The largest stable step \[µs\].
        limit_us: f64,
        /// Which state of the system sets the limit.
        reason: String,
    },
    /// The time integration produced a non-finite value.
    #[error("the time integration diverged at t = {time_ms:.4} ms ({what} is not finite)")]
    Diverged {
        /// Time since the start of the defect \[ms\].
        time_ms: f64,
        /// Which quantity became non-finite.
        what: String,
    },
    /// The response did not become periodic within the allowed number of revolutions.
    #[error(
        "the response is not periodic after {revolutions} wheel revolutions (relative change \
         {change:.3e} over the last revolution, tolerance {tolerance:.1e})"
    )]
    NotPeriodic {
        /// Revolutions integrated.
        revolutions: usize,
        /// Relative change of the state over the last revolution.
        change: f64,
        /// The tolerance that was asked for.
        tolerance: f64,
    },
    /// A scenario file could not be read as a scenario.
    #[error("{0}")]
    Scenario(String),
    /// An error inside a named part of a scenario (for example `[[defect]] 2`).
    #[error("{context}: {error}")]
    In {
        /// Where in the scenario the error was found.
        context: String,
        /// The error itself. Part of this error's message, so deliberately not its `source()`:
        /// a chain printer (`{:#}`) would print it a second time.
        error: Box<Error>,
    },
    /// A rational fit of this order cannot be determined from the samples given.
    #[error(
        "a rational fit of order {order} needs at least {needed} frequency samples, got \
         {samples}; lower the order or sample the band more densely"
    )]
    FitOrderUnsupported {
        /// The order asked for.
        order: usize,
        /// Samples available.
        samples: usize,
        /// Samples needed for this order.
        needed: usize,
    },
    /// The best rational fit found misses the receptance by more than the tolerance.
    #[error(
        "the order-{order} rational fit misses the receptance by {max_error_db:.2} dB at \
         {frequency_hz:.1} Hz, more than the tolerance of {tolerance_db} dB; raise the order or \
         narrow the band"
    )]
    FitInaccurate {
        /// Order of the fit.
        order: usize,
        /// Largest magnitude error over the band \[dB\].
        max_error_db: f64,
        /// Where it occurs \[Hz\].
        frequency_hz: f64,
        /// The tolerance \[dB\].
        tolerance_db: f64,
    },
    /// A wheel cross-section outline is not a usable polygon (too few vertices, a zero-length
    /// edge, zero area, a vertex on or inside the axle, a contact point off the outline).
    #[error("wheel cross-section: {reason}")]
    DegenerateSection {
        /// What is wrong, with the numbers.
        reason: String,
    },
    /// Two edges of a wheel cross-section outline cross or touch.
    #[error(
        "wheel cross-section: edges {first_edge} and {second_edge} intersect near (r, z) = \
         ({r_mm:.3}, {z_mm:.3}) mm; the outline must be a simple polygon"
    )]
    SelfIntersectingSection {
        /// Index of the first edge (edge i runs from vertex i to vertex i + 1).
        first_edge: usize,
        /// Index of the second edge.
        second_edge: usize,
        /// Radius of the intersection \[mm\].
        r_mm: f64,
        /// Axial position of the intersection \[mm\].
        z_mm: f64,
    },
    /// A finite element is inverted or degenerate.
    #[error(
        "finite element {element} has Jacobian determinant {jacobian:.3e} m² at (r, z) = \
         ({r_mm:.3}, {z_mm:.3}) mm; it must be > 0 at every integration point (corner nodes \
         anticlockwise in the (r, z) plane, element not folded)"
    )]
    NonPositiveJacobian {
        /// Index of the element in the mesh.
        element: usize,
        /// Determinant of the (r, z) Jacobian at the integration point \[m²\].
        jacobian: f64,
        /// Radius of the integration point \[mm\].
        r_mm: f64,
        /// Axial position of the integration point \[mm\].
        z_mm: f64,
    },
    /// No wheel mode lies below the requested frequency limit.
    #[error(
        "frequency_limit_hz = {limit_hz} Hz is below the first wheel mode ({first_mode_hz:.1} Hz); \
         the modal basis would be empty"
    )]
    FrequencyLimitBelowFirstMode {
        /// The requested limit \[Hz\].
        limit_hz: f64,
        /// Natural frequency of the lowest mode over all computed orders \[Hz\].
        first_mode_hz: f64,
    },
    /// Wheel modal data (JSON) cannot be used.
    #[error("wheel modal data: {message}")]
    ModalData {
        /// What is wrong with it.
        message: String,
    },
    /// A wheel radiation table (`radiation.json`) cannot be used.
    #[error("wheel radiation table: {message}")]
    RadiationTable {
        /// What is wrong with it.
        message: String,
    },
    /// A record is shorter than the period whose line spectrum is asked for.
    #[error(
        "a record of {record_ms:.3} ms ({samples} samples) is shorter than the period of \
         {period_ms:.3} ms (one wheel revolution); a line spectrum needs a whole period"
    )]
    RecordTooShort {
        /// Length of the record \[ms\].
        record_ms: f64,
        /// Samples in the record.
        samples: usize,
        /// The period \[ms\].
        period_ms: f64,
    },
    /// A frequency band reaches above the frequency up to which a spectrum is complete.
    #[error(
        "the {band_hz} Hz band reaches {upper_edge_hz:.1} Hz, above the {limit_hz:.1} Hz up to \
         which the spectrum is complete (half the sampling rate 1/h of the time history, or the \
         limit a derived spectrum was computed to); use a shorter time step or lower bands"
    )]
    BandNotResolved {
        /// Nominal mid-band frequency of the band \[Hz\].
        band_hz: f64,
        /// Its upper edge \[Hz\].
        upper_edge_hz: f64,
        /// The frequency up to which the spectrum is complete \[Hz\].
        limit_hz: f64,
    },
    /// A user time step too coarse for the spectra asked: a history sampled at 1/h holds
    /// frequencies up to 1/(2h) only.
    #[error(
        "[simulation] time_step_us = {time_step_us} µs cannot resolve the {band_hz} Hz band \
         (its upper edge {upper_edge_hz:.1} Hz needs a step of at most {largest_step_us:.3} µs); \
         set time_step_us to {largest_step_us:.3} µs or less, leave it out (automatic), or set \
         [spectra] max_band_hz below {band_hz} Hz"
    )]
    TimeStepTooCoarseForBands {
        /// The step asked for \[µs\].
        time_step_us: f64,
        /// Nominal frequency of the highest band \[Hz\].
        band_hz: f64,
        /// Its upper edge \[Hz\].
        upper_edge_hz: f64,
        /// The largest step that resolves it, 1/(2 f_upper) \[µs\].
        largest_step_us: f64,
    },
    /// A numerical kernel from a dependency failed (an eigenvalue solver that did not converge).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// A defect's `name` is longer than a label may be; the label is repeated on every row of
    /// a time history, so a long one multiplies the size of the outputs.
    #[error(
        "{}: name is {length} characters long, more than the {limit} allowed for a label",
        defect_place(*defect, *also)
    )]
    NameTooLong {
        /// One-based index of the `[[defect]]`.
        defect: usize,
        /// One-based index of the `[[defect.also]]` entry, when the name is on one.
        also: Option<usize>,
        /// Length of the name \[characters\].
        length: usize,
        /// The largest length allowed \[characters\].
        limit: usize,
    },
    /// A scenario lists more entries of a table than it may.
    #[error("{table}: {count} entries, more than the {limit} a scenario may list")]
    TooManyEntries {
        /// The table (`[[defect]]`, or the `[[defect.also]]` of one `[[defect]]`).
        table: String,
        /// Entries given.
        count: usize,
        /// The largest number allowed.
        limit: usize,
    },
    /// Two cases of a scenario would carry the same label, so their rows could not be told
    /// apart.
    #[error(
        "[[defect]] {first} and [[defect]] {second} are both labelled {label:?}; their rows \
         could not be told apart: give each a distinct `name`"
    )]
    DuplicateLabel {
        /// One-based index of the first defect with the label.
        first: usize,
        /// One-based index of the second.
        second: usize,
        /// The label they share.
        label: String,
    },
    /// A run would take more RK4 steps than its limit: steps a revolution (its period over
    /// the step) times the revolutions.
    #[error(
        "this run would take {} RK4 steps ({} of {} ms at a step of {} µs, {states} states, \
         {}), more than [simulation] max_steps = {limit}; raise speed_kmh (now {}), {}, ask \
         for fewer [simulation] revolutions (or max_revolutions), or raise [simulation] \
         max_steps",
        Unit::NONE.number(crate::units::significant(*steps, 3)),
        count(*revolutions, "revolution"),
        Unit::NONE.number(crate::units::significant(*revolution_ms, 4)),
        Unit::NONE.number(crate::units::significant(*step_us, 4)),
        history(*history_mb),
        Unit::NONE.number(*speed_kmh),
        step_hint(*automatic_step)
    )]
    TooMuchWork {
        /// RK4 steps the run would take (a count in f64: it may exceed every integer type).
        steps: f64,
        /// The most steps allowed (`[simulation] max_steps`).
        limit: u64,
        /// The speed [km/h].
        speed_kmh: f64,
        /// The step the run would take \[µs\]: the revolution over its count of steps.
        step_us: f64,
        /// Whether the step is the automatic one (set by the stiffest part of the system).
        automatic_step: bool,
        /// One wheel revolution \[ms\].
        revolution_ms: f64,
        /// Revolutions integrated at most.
        revolutions: usize,
        /// States advanced at each step.
        states: usize,
        /// Memory of the history kept, one revolution at a time \[MB\]; 0 without one.
        history_mb: f64,
    },
    /// A radiating boundary (the outline of a section, the meridian of a body of revolution)
    /// is not usable: too few vertices, a zero-length edge, zero area, a meridian that does
    /// not start and end on the axis.
    #[error("radiating boundary: {reason}")]
    RadiatingBoundary {
        /// What is wrong, with the numbers.
        reason: String,
    },
    /// A boundary-element system could not be solved (a non-finite solution).
    #[error(
        "boundary elements at {frequency_hz} Hz ({elements} elements): the solution is not finite"
    )]
    BoundaryElementSolve {
        /// The frequency \[Hz\].
        frequency_hz: f64,
        /// Elements in the mesh.
        elements: usize,
    },
}

/// Where a defect's key sits: `[[defect]] 2` or `[[defect]] 2, [[defect.also]] 1`.
fn defect_place(defect: usize, also: Option<usize>) -> String {
    match also {
        Some(also) => format!("[[defect]] {defect}, [[defect.also]] {also}"),
        None => format!("[[defect]] {defect}"),
    }
}

impl Error {
    /// Wraps the error with the part of the scenario it came from.
    pub fn within(self, context: impl fmt::Display) -> Error {
        Error::In {
            context: context.to_string(),
            error: Box::new(self),
        }
    }

    /// An [`Error::OutOfRange`] renamed to `parameter` and shown in `unit` (value and limits
    /// rescaled); any other error unchanged. The scenario layer uses it to name its own keys.
    pub fn in_unit(self, parameter: &str, unit: Unit) -> Error {
        match self {
            Error::OutOfRange {
                value,
                unit: from,
                allowed,
                ..
            } => {
                let factor = from.si / unit.si;
                Error::OutOfRange {
                    parameter: parameter.to_string(),
                    value: value * factor,
                    unit,
                    allowed: allowed.scaled(factor),
                }
            }
            other => other,
        }
    }

    /// The innermost error, without the scenario context.
    pub fn root(&self) -> &Error {
        match self {
            Error::In { error, .. } => error.root(),
            other => other,
        }
    }
}

/// "1 revolution", "3 revolutions".
fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// The memory of a history in words.
fn history(megabytes: f64) -> String {
    let (size, unit) = if megabytes < 1e3 {
        (megabytes, "MB")
    } else {
        (megabytes / 1e3, "GB")
    };
    if megabytes > 0.0 {
        format!(
            "a history of {} {unit}",
            Unit::NONE.number(crate::units::significant(size, 3))
        )
    } else {
        "no history".to_string()
    }
}

/// How to lengthen the step: the user's own, or what sets the automatic one.
fn step_hint(automatic: bool) -> &'static str {
    if automatic {
        "soften or weigh down the stiffest part of the system (it sets the automatic step, \
         see [simulation] time_step_us)"
    } else {
        "use a longer [simulation] time_step_us"
    }
}

/// A position around the tread [m] in millimetres, to 0.1 mm.
fn tread_mm(position: f64) -> String {
    format!("{:.1}", position / crate::units::MM)
}

/// What a parameter must be. Limits are in the unit of the error's value, so that a change of
/// unit ([`Error::in_unit`]) rescales them with it.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Allowed {
    /// Finite and > 0.
    Positive,
    /// Finite and >= 0.
    NonNegative,
    /// Any finite number.
    Finite,
    /// Strictly between two limits.
    Between {
        /// Lower limit (excluded).
        low: f64,
        /// Upper limit (excluded).
        high: f64,
    },
    /// A comparison with a named limit, for example `<= l²/8r = 3.9785 mm`.
    Limit {
        /// `"<"`, `"<="`, `">"` or `">="`.
        relation: &'static str,
        /// What the limit is (`"l²/8r"`, `"the wheel circumference 2πr"`).
        name: String,
        /// The limit itself.
        limit: f64,
    },
    /// A description that needs no unit (counts, orders).
    Text(String),
}

impl Allowed {
    /// The description, with limits shown in `unit`.
    pub fn show(&self, unit: Unit) -> String {
        let suffix = if unit.symbol.is_empty() {
            String::new()
        } else {
            format!(" {}", unit.symbol)
        };
        match self {
            Allowed::Positive => format!("finite and > 0{suffix}"),
            Allowed::NonNegative => format!("finite and >= 0{suffix}"),
            Allowed::Finite => "a finite number".to_string(),
            Allowed::Between { low, high } => format!(
                "between {} and {} (exclusive)",
                unit.show_value(*low),
                unit.show_value(*high)
            ),
            Allowed::Limit {
                relation,
                name,
                limit,
            } => format!(
                "{relation} {name} = {}",
                unit.show_value(crate::units::significant(*limit, 5))
            ),
            Allowed::Text(text) => text.clone(),
        }
    }

    /// The same limits multiplied by `factor`.
    fn scaled(self, factor: f64) -> Allowed {
        match self {
            Allowed::Between { low, high } => Allowed::Between {
                low: low * factor,
                high: high * factor,
            },
            Allowed::Limit {
                relation,
                name,
                limit,
            } => Allowed::Limit {
                relation,
                name,
                limit: limit * factor,
            },
            other => other,
        }
    }
}
