//! Unit conversions at the boundary and the display units of error messages.
//!
//! The library works in SI throughout (m, s, kg, N, Hz). Scenario files name their unit in each
//! key (`speed_kmh`, `depth_mm`, `load_kn`); the factors here convert them, once, on loading.

use crate::error::{Allowed, Error, Result};

/// Metres per millimetre.
pub const MM: f64 = 1e-3;
/// Metres per second per km/h.
pub const KMH: f64 = 1.0 / 3.6;
/// Newtons per kilonewton.
pub const KN: f64 = 1e3;
/// Newtons per metre per GN/m.
pub const GN_PER_M: f64 = 1e9;
/// N/m^1.5 per GN/m^1.5.
pub const GN_PER_M1_5: f64 = 1e9;
/// Pascals per gigapascal.
pub const GPA: f64 = 1e9;
/// Seconds per millisecond.
pub const MS: f64 = 1e-3;
/// Seconds per microsecond.
pub const US: f64 = 1e-6;
/// N·s/m per kN·s/m.
pub const KNS_PER_M: f64 = 1e3;
/// m⁴ per cm⁴.
pub const CM4: f64 = 1e-8;

/// A unit in which a quantity is shown to people, with its size in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Symbol printed after the number.
    pub symbol: &'static str,
    /// Size of one of these units in SI.
    pub si: f64,
}

impl Unit {
    /// A unit with its symbol and its size in SI.
    pub const fn new(symbol: &'static str, si: f64) -> Unit {
        Unit { symbol, si }
    }

    /// Millimetre.
    pub const MM: Unit = Unit::new("mm", MM);
    /// Metre.
    pub const M: Unit = Unit::new("m", 1.0);
    /// Kilometre per hour.
    pub const KMH: Unit = Unit::new("km/h", KMH);
    /// Kilonewton.
    pub const KN: Unit = Unit::new("kN", KN);
    /// Kilogram.
    pub const KG: Unit = Unit::new("kg", 1.0);
    /// Giganewton per metre.
    pub const GN_PER_M: Unit = Unit::new("GN/m", GN_PER_M);
    /// Kilonewton-second per metre.
    pub const KNS_PER_M: Unit = Unit::new("kN·s/m", KNS_PER_M);
    /// Gigapascal.
    pub const GPA: Unit = Unit::new("GPa", GPA);
    /// Pascal.
    pub const PA: Unit = Unit::new("Pa", 1.0);
    /// GN/m^1.5 (Hertz constant).
    pub const GN_PER_M1_5: Unit = Unit::new("GN/m^1.5", GN_PER_M1_5);
    /// Second.
    pub const S: Unit = Unit::new("s", 1.0);
    /// Newton-second per metre.
    pub const N_S_PER_M: Unit = Unit::new("N·s/m", 1.0);
    /// Newton.
    pub const N: Unit = Unit::new("N", 1.0);
    /// Metre per second.
    pub const M_PER_S: Unit = Unit::new("m/s", 1.0);
    /// Newton per metre.
    pub const N_PER_M: Unit = Unit::new("N/m", 1.0);
    /// Microsecond.
    pub const US: Unit = Unit::new("µs", US);
    /// Hertz.
    pub const HZ: Unit = Unit::new("Hz", 1.0);
    /// Decibel (a level difference).
    pub const DB: Unit = Unit::new("dB", 1.0);
    /// Kilogram per metre.
    pub const KG_PER_M: Unit = Unit::new("kg/m", 1.0);
    /// Kilogram per cubic metre.
    pub const KG_PER_M3: Unit = Unit::new("kg/m³", 1.0);
    /// Newton per square metre (stiffness per unit length).
    pub const N_PER_M2: Unit = Unit::new("N/m²", 1.0);
    /// Meganewton per square metre (stiffness per unit length).
    pub const MN_PER_M2: Unit = Unit::new("MN/m²", 1e6);
    /// Square metre.
    pub const M2: Unit = Unit::new("m²", 1.0);
    /// Per metre (joints per metre of track).
    pub const PER_M: Unit = Unit::new("1/m", 1.0);
    /// Square centimetre.
    pub const CM2: Unit = Unit::new("cm²", 1e-4);
    /// Metre to the fourth.
    pub const M4: Unit = Unit::new("m⁴", 1.0);
    /// Centimetre to the fourth.
    pub const CM4: Unit = Unit::new("cm⁴", 1e-8);
    /// Metre per newton (receptance).
    pub const M_PER_N: Unit = Unit::new("m/N", 1.0);
    /// A dimensionless number.
    pub const NONE: Unit = Unit::new("", 1.0);

    /// Formats an SI value in this unit.
    pub fn show(self, si_value: f64) -> String {
        self.show_value(si_value / self.si)
    }

    /// Formats a value already in this unit, with the symbol.
    pub fn show_value(self, value: f64) -> String {
        if self.symbol.is_empty() {
            self.number(value)
        } else {
            format!("{} {}", self.number(value), self.symbol)
        }
    }

    /// Formats a value already in this unit, without the symbol. Twelve significant digits
    /// hide the round-off of a unit conversion (2 mm → 0.002 m → 2.0000000000000004 mm).
    pub fn number(self, value: f64) -> String {
        let v = significant(value, 12);
        // Very small and very large numbers read better with an exponent (1e-12, not
        // 0.000000000001).
        if v != 0.0 && !(1e-4..1e9).contains(&v.abs()) {
            format!("{v:e}")
        } else {
            format!("{v}")
        }
    }
}

/// `value` rounded to `digits` significant digits.
pub(crate) fn significant(value: f64, digits: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    // Through decimal text, so that the result is the double nearest the rounded decimal.
    let digits = (digits - 1).max(0) as usize;
    format!("{value:.digits$e}").parse().unwrap_or(value)
}

fn out_of_range(parameter: &str, value: f64, unit: Unit, allowed: Allowed) -> Error {
    Error::OutOfRange {
        parameter: parameter.to_string(),
        value: value / unit.si,
        unit,
        allowed,
    }
}

/// Requires a finite value strictly greater than zero. `value` is SI; `unit` is the unit the
/// error shows it in.
pub fn require_positive(parameter: &str, value: f64, unit: Unit) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(out_of_range(parameter, value, unit, Allowed::Positive))
    }
}

/// Requires a finite value greater than or equal to zero.
pub fn require_non_negative(parameter: &str, value: f64, unit: Unit) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(out_of_range(parameter, value, unit, Allowed::NonNegative))
    }
}

/// Requires a finite value.
pub fn require_finite(parameter: &str, value: f64, unit: Unit) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(out_of_range(parameter, value, unit, Allowed::Finite))
    }
}

/// Requires `low < value < high` (open interval), all three in SI.
pub fn require_between(parameter: &str, value: f64, low: f64, high: f64, unit: Unit) -> Result<()> {
    if value.is_finite() && value > low && value < high {
        Ok(())
    } else {
        let allowed = Allowed::Between {
            low: low / unit.si,
            high: high / unit.si,
        };
        Err(out_of_range(parameter, value, unit, allowed))
    }
}

/// An [`Error::OutOfRange`] for an SI `value` shown in `unit`, against a named limit (SI).
pub fn limit_error(
    parameter: &str,
    value: f64,
    unit: Unit,
    relation: &'static str,
    name: impl Into<String>,
    limit: f64,
) -> Error {
    let allowed = Allowed::Limit {
        relation,
        name: name.into(),
        limit: limit / unit.si,
    };
    out_of_range(parameter, value, unit, allowed)
}

/// An [`Error::OutOfRange`] for a count or an order, whose rule needs no unit.
pub fn count_error(parameter: &str, value: usize, allowed: impl Into<String>) -> Error {
    out_of_range(
        parameter,
        value as f64,
        Unit::NONE,
        Allowed::Text(allowed.into()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_field_value_and_range() {
        let err = require_positive("depth", -1e-3, Unit::M).unwrap_err();
        assert_eq!(
            err.to_string(),
            "depth = -0.001 m: must be finite and > 0 m"
        );
        let err = err.in_unit("depth_mm", Unit::MM);
        assert_eq!(
            err.to_string(),
            "depth_mm = -1 mm: must be finite and > 0 mm"
        );
        let between = require_between("nu", 0.7, 0.0, 0.5, Unit::NONE).unwrap_err();
        assert_eq!(
            between.to_string(),
            "nu = 0.7: must be between 0 and 0.5 (exclusive)"
        );
        assert!(require_positive("x", f64::NAN, Unit::M).is_err());
        assert!(require_non_negative("x", 0.0, Unit::M).is_ok());
        assert!(require_between("nu", 0.5, 0.0, 0.5, Unit::NONE).is_err());
    }
}
