//! What each scenario key may be: its physical domain, refused always, and its plausible range,
//! refused unless `[simulation] allow_out_of_range = true`.
//!
//! The plausible ranges are those a railway engineer would accept for a wheel–rail impact
//! model; a value outside is far more often a wrong unit or a typo than a real case, so the
//! message suggests the value read in a neighbouring unit when that would be plausible. The
//! table also maps the library's parameter names to the keys, so that an error the library
//! raises names the key the user wrote, in the key's unit.

use crate::error::{Allowed, Error, Result};
use crate::units::Unit;

/// What a key must be whatever the range (the model cannot run otherwise).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Domain {
    /// Finite and > 0.
    Positive,
    /// Finite and >= 0.
    NonNegative,
    /// Finite.
    Finite,
}

/// One key of a scenario table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeyRange {
    /// The table, as written (`[wheel]`, `[[defect]]`; empty for top-level keys).
    pub table: &'static str,
    /// The key.
    pub key: &'static str,
    /// The library's name for the quantity, when a library constructor checks it.
    pub parameter: Option<&'static str>,
    /// The unit the key is written in (values and limits here are numbers in this unit).
    pub unit: Unit,
    /// What it must be.
    pub domain: Domain,
    /// Lowest plausible value, in `unit`.
    pub low: f64,
    /// Highest plausible value, in `unit`.
    pub high: f64,
}

/// A [`KeyRange`] (for [`Checker::derived`] and the table).
pub const fn key(
    table: &'static str,
    key: &'static str,
    parameter: Option<&'static str>,
    unit: Unit,
    domain: Domain,
    range: [f64; 2],
) -> KeyRange {
    KeyRange {
        table,
        key,
        parameter,
        unit,
        domain,
        low: range[0],
        high: range[1],
    }
}

mod table;
#[cfg(test)]
mod tests;

pub use table::RANGES;

/// Factors that turn a value typed in a neighbouring unit (mm for m, N for kN, Pa for GPa)
/// into the key's unit, most likely first.
const UNIT_SLIPS: [f64; 8] = [1e-3, 1e3, 1e-2, 1e2, 1e-6, 1e6, 1e-9, 1e9];

/// The entry of a key in a table.
///
/// # Panics
/// A key missing from [`RANGES`] (a programming error caught by the tests).
pub fn range_of(table: &str, key: &str) -> &'static KeyRange {
    RANGES
        .iter()
        .find(|r| r.table == table && r.key == key)
        .unwrap_or_else(|| panic!("{table} {key} has no entry in RANGES"))
}

/// Checks scenario keys against [`RANGES`], collecting the notes of values let through.
#[derive(Debug, Clone, Default)]
pub struct Checker {
    /// Whether implausible values run (`[simulation] allow_out_of_range`).
    pub allow_out_of_range: bool,
    /// Notes of implausible values that were let through.
    pub warnings: Vec<String>,
}

impl Checker {
    /// Checks one value of `table` as written; `index` names an element of a list key.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside the domain; [`Error::Implausible`] outside the plausible
    /// range unless allowed.
    pub fn check(
        &mut self,
        table: &str,
        key: &str,
        index: Option<usize>,
        value: f64,
    ) -> Result<()> {
        let range = range_of(table, key);
        let name = match index {
            Some(i) => format!("{key}[{i}]"),
            None => key.to_string(),
        };
        self.check_range(range, name, value, true)
    }

    /// Checks a quantity the model derives from keys (`what` names it and the keys), such as
    /// the static receptance of a rational track, against a plausible range, as a key.
    ///
    /// # Errors
    /// As for [`Checker::check`].
    pub fn derived(&mut self, range: &KeyRange, what: &str, value: f64) -> Result<()> {
        self.check_range(range, what.to_string(), value, false)
    }

    /// Checks a value implied by another key (the depth of a new flat given by its length)
    /// against the domain and the hard limits of `range` only: a value the user did not write
    /// is not held to the plausible range, but it must stay representable.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] outside the domain or beyond the hard limits.
    pub fn implied(&mut self, range: &KeyRange, what: &str, value: f64) -> Result<()> {
        let mut strict = Checker {
            allow_out_of_range: true,
            warnings: Vec::new(),
        };
        strict.check_range(range, what.to_string(), value, false)
    }

    /// `hints`: whether to suggest the value read in a neighbouring unit (for keys as typed).
    fn check_range(
        &mut self,
        range: &KeyRange,
        name: String,
        value: f64,
        hints: bool,
    ) -> Result<()> {
        let valid = match range.domain {
            Domain::Positive => value.is_finite() && value > 0.0,
            Domain::NonNegative => value.is_finite() && value >= 0.0,
            Domain::Finite => value.is_finite(),
        };
        if !valid {
            let allowed = match range.domain {
                Domain::Positive => Allowed::Positive,
                Domain::NonNegative => Allowed::NonNegative,
                Domain::Finite => Allowed::Finite,
            };
            return Err(Error::OutOfRange {
                parameter: name,
                value,
                unit: range.unit,
                allowed,
            });
        }
        if (range.low..=range.high).contains(&value) {
            return Ok(());
        }
        if !self.allow_out_of_range {
            return Err(Error::Implausible {
                key: name,
                value,
                unit: range.unit,
                low: range.low,
                high: range.high,
                hint: unit_slip(range, value).filter(|_| hints),
            });
        }
        let hard = hard_limits(range);
        if !hard.contains(&value) {
            // Even when allowed, a value beyond these bounds is not a study but a slip: the
            // model's numbers (steps, stiffnesses, SI conversions) stop being representable.
            return Err(Error::OutOfRange {
                parameter: name,
                value,
                unit: range.unit,
                allowed: Allowed::Text(format!(
                    "{} to {}, the widest that allow_out_of_range = true runs ({}× the \
                     plausible range {} to {})",
                    range.unit.show_value(*hard.start()),
                    range.unit.show_value(*hard.end()),
                    range.unit.number(HARD_LIMIT_FACTOR),
                    range.unit.number(range.low),
                    range.unit.show_value(range.high),
                )),
            });
        }
        let place = if range.table.is_empty() {
            String::new()
        } else {
            format!("{} ", range.table)
        };
        self.warnings.push(format!(
            "{place}{name} = {} is outside its plausible range {}–{}; running it as asked \
             (allow_out_of_range = true)",
            range.unit.show_value(value),
            range.unit.number(range.low),
            range.unit.show_value(range.high)
        ));
        Ok(())
    }

    /// Checks an optional value.
    ///
    /// # Errors
    /// As for [`Checker::check`].
    pub fn optional(&mut self, table: &str, key: &str, value: Option<f64>) -> Result<()> {
        value.map_or(Ok(()), |v| self.check(table, key, None, v))
    }

    /// Checks every element of a list.
    ///
    /// # Errors
    /// As for [`Checker::check`], naming the element.
    pub fn list(&mut self, table: &str, key: &str, values: &[f64]) -> Result<()> {
        values
            .iter()
            .enumerate()
            .try_for_each(|(i, &v)| self.check(table, key, Some(i), v))
    }
}

/// How far beyond its plausible range `allow_out_of_range = true` lets a key go, as a factor.
pub const HARD_LIMIT_FACTOR: f64 = 1e6;

/// The values `allow_out_of_range = true` runs: the plausible range widened by
/// [`HARD_LIMIT_FACTOR`] each way (on a ratio scale for positive keys).
fn hard_limits(range: &KeyRange) -> std::ops::RangeInclusive<f64> {
    let span = range.low.abs().max(range.high.abs()) * HARD_LIMIT_FACTOR;
    let low = match range.domain {
        Domain::Positive if range.low > 0.0 => range.low / HARD_LIMIT_FACTOR,
        Domain::Positive | Domain::NonNegative => 0.0,
        Domain::Finite => -span,
    };
    low..=span
}

/// The value read in a neighbouring unit, when that lands in the plausible range.
fn unit_slip(range: &KeyRange, value: f64) -> Option<f64> {
    UNIT_SLIPS
        .iter()
        .map(|f| crate::units::significant(value * f, 12))
        .find(|v| (range.low..=range.high).contains(v) && *v != 0.0)
}

/// An error the library raised about one of its parameters, renamed to the key of `table`
/// that feeds it and shown in that key's unit; any other error unchanged.
pub fn keyed(table: &str, error: Error) -> Error {
    let Error::OutOfRange { parameter, .. } = &error else {
        return error;
    };
    let (base, index) = match parameter.split_once('[') {
        Some((base, rest)) => (base.to_string(), Some(format!("[{rest}"))),
        None => (parameter.clone(), None),
    };
    let Some(range) = RANGES
        .iter()
        .find(|r| r.table == table && r.parameter == Some(base.as_str()))
    else {
        return error;
    };
    let name = format!("{}{}", range.key, index.unwrap_or_default());
    error.in_unit(&name, range.unit)
}
