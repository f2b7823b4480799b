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

const fn key(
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

use Domain::{Finite, NonNegative, Positive};

/// Every physical key, its domain and plausible range (also in the README).
pub const RANGES: &[KeyRange] = &[
    key(
        "",
        "speed_kmh",
        Some("speed"),
        Unit::KMH,
        Positive,
        [1.0, 500.0],
    ),
    key(
        "[vehicle]",
        "static_load_kn",
        Some("static_load"),
        Unit::KN,
        Positive,
        [1.0, 500.0],
    ),
    key(
        "[wheel]",
        "radius_m",
        Some("radius"),
        Unit::M,
        Positive,
        [0.2, 0.8],
    ),
    key(
        "[wheel]",
        "masses_kg",
        Some("masses"),
        Unit::KG,
        Positive,
        [0.1, 5000.0],
    ),
    key(
        "[wheel]",
        "stiffnesses_gn_per_m",
        Some("stiffnesses"),
        Unit::GN_PER_M,
        Positive,
        [1e-3, 1e3],
    ),
    key(
        "[wheel]",
        "dampings_kns_per_m",
        Some("dampings"),
        Unit::KNS_PER_M,
        NonNegative,
        [0.0, 1e4],
    ),
    key(
        "[contact]",
        "hertz_constant_gn_per_m1_5",
        Some("hertz_constant"),
        Unit::GN_PER_M1_5,
        Positive,
        [20.0, 300.0],
    ),
    key(
        "[contact]",
        "rail_head_transverse_radius_m",
        Some("rail_head_transverse_radius"),
        Unit::M,
        Positive,
        [0.05, 2.0],
    ),
    key(
        "[contact]",
        "wheel_transverse_radius_m",
        Some("wheel_transverse_radius"),
        Unit::M,
        Positive,
        [0.05, 100.0],
    ),
    key(
        "[contact]",
        "youngs_modulus_gpa",
        Some("youngs_modulus"),
        Unit::GPA,
        Positive,
        [150.0, 250.0],
    ),
    key(
        "[contact]",
        "poisson_ratio",
        Some("poisson_ratio"),
        Unit::NONE,
        Finite,
        [0.2, 0.4],
    ),
    key(
        "[track]",
        "rail_youngs_modulus_gpa",
        Some("rail_youngs_modulus"),
        Unit::GPA,
        Positive,
        [150.0, 250.0],
    ),
    key(
        "[track]",
        "rail_shear_modulus_gpa",
        Some("rail_shear_modulus"),
        Unit::GPA,
        Positive,
        [50.0, 100.0],
    ),
    key(
        "[track]",
        "rail_density_kg_per_m3",
        Some("rail_density"),
        Unit::KG_PER_M3,
        Positive,
        [7000.0, 8500.0],
    ),
    key(
        "[track]",
        "rail_loss_factor",
        Some("rail_loss_factor"),
        Unit::NONE,
        NonNegative,
        [0.0, 0.5],
    ),
    key(
        "[track]",
        "rail_area_cm2",
        Some("rail_area"),
        Unit::CM2,
        Positive,
        [30.0, 120.0],
    ),
    key(
        "[track]",
        "rail_second_moment_cm4",
        Some("rail_second_moment_of_area"),
        Unit::CM4,
        Positive,
        [500.0, 5000.0],
    ),
    key(
        "[track]",
        "rail_shear_coefficient",
        Some("rail_shear_coefficient"),
        Unit::NONE,
        Positive,
        [0.2, 0.9],
    ),
    key(
        "[track]",
        "pad_stiffness_mn_per_m2",
        Some("pad_stiffness"),
        Unit::MN_PER_M2,
        Positive,
        [10.0, 5000.0],
    ),
    key(
        "[track]",
        "pad_loss_factor",
        Some("pad_loss_factor"),
        Unit::NONE,
        NonNegative,
        [0.0, 1.0],
    ),
    key(
        "[track]",
        "sleeper_mass_kg_per_m",
        Some("sleeper_mass"),
        Unit::KG_PER_M,
        Positive,
        [20.0, 1000.0],
    ),
    key(
        "[track]",
        "ballast_stiffness_mn_per_m2",
        Some("ballast_stiffness"),
        Unit::MN_PER_M2,
        Positive,
        [5.0, 1000.0],
    ),
    key(
        "[track]",
        "ballast_loss_factor",
        Some("ballast_loss_factor"),
        Unit::NONE,
        NonNegative,
        [0.0, 3.0],
    ),
    key(
        "[track]",
        "sleeper_spacing_m",
        Some("sleeper_spacing"),
        Unit::M,
        Positive,
        [0.3, 1.0],
    ),
    key(
        "[track]",
        "fit_band_hz",
        None,
        Unit::HZ,
        Positive,
        [1.0, 20000.0],
    ),
    key(
        "[track]",
        "fit_tolerance_db",
        None,
        Unit::DB,
        Positive,
        [0.01, 20.0],
    ),
    key(
        "[simulation]",
        "time_step_us",
        Some("time_step"),
        Unit::US,
        Positive,
        [0.01, 100.0],
    ),
    key(
        "[simulation]",
        "max_steps",
        Some("max_steps"),
        Unit::NONE,
        Positive,
        [1e4, 1e9],
    ),
    key(
        "[spectra]",
        "max_band_hz",
        None,
        Unit::HZ,
        Positive,
        [20.0, 10_000.0],
    ),
    key(
        "[simulation]",
        "periodic_tolerance",
        None,
        Unit::NONE,
        Positive,
        [1e-12, 0.1],
    ),
    key(
        "[modal_wheel]",
        "tread_radius_mm",
        Some("tread_radius"),
        Unit::MM,
        Positive,
        [200.0, 800.0],
    ),
    key(
        "[modal_wheel]",
        "rim_width_mm",
        Some("rim_width"),
        Unit::MM,
        Positive,
        [50.0, 200.0],
    ),
    key(
        "[modal_wheel]",
        "rim_depth_mm",
        Some("rim_depth"),
        Unit::MM,
        Positive,
        [10.0, 150.0],
    ),
    key(
        "[modal_wheel]",
        "web_thickness_mm",
        Some("web_thickness"),
        Unit::MM,
        Positive,
        [5.0, 80.0],
    ),
    key(
        "[modal_wheel]",
        "web_offset_mm",
        Some("web_offset"),
        Unit::MM,
        Finite,
        [-150.0, 150.0],
    ),
    key(
        "[modal_wheel]",
        "hub_bore_radius_mm",
        Some("hub_bore_radius"),
        Unit::MM,
        Positive,
        [30.0, 200.0],
    ),
    key(
        "[modal_wheel]",
        "hub_outer_radius_mm",
        Some("hub_outer_radius"),
        Unit::MM,
        Positive,
        [50.0, 300.0],
    ),
    key(
        "[modal_wheel]",
        "hub_width_mm",
        Some("hub_width"),
        Unit::MM,
        Positive,
        [50.0, 300.0],
    ),
    key(
        "[modal_wheel]",
        "element_size_mm",
        Some("element_size"),
        Unit::MM,
        Positive,
        [1.0, 50.0],
    ),
    key(
        "[modal_wheel]",
        "frequency_limit_hz",
        Some("frequency_limit"),
        Unit::HZ,
        Positive,
        [10.0, 20000.0],
    ),
    key(
        "[modal_wheel]",
        "hub_mass_kg",
        Some("hub_mass"),
        Unit::KG,
        NonNegative,
        [0.0, 5000.0],
    ),
    key(
        "[modal_wheel]",
        "axle_mass_kg",
        None,
        Unit::KG,
        NonNegative,
        [0.0, 5000.0],
    ),
    key(
        "[modal_wheel]",
        "loss_factor",
        Some("loss_factor"),
        Unit::NONE,
        NonNegative,
        [0.0, 0.5],
    ),
    key(
        "[modal_wheel]",
        "loss_factor_n0",
        Some("loss_factor_n0"),
        Unit::NONE,
        NonNegative,
        [0.0, 0.5],
    ),
    key(
        "[modal_wheel]",
        "loss_factor_n1",
        Some("loss_factor_n1"),
        Unit::NONE,
        NonNegative,
        [0.0, 0.5],
    ),
    key(
        "[modal_wheel]",
        "youngs_modulus_gpa",
        Some("youngs_modulus"),
        Unit::GPA,
        Positive,
        [150.0, 250.0],
    ),
    key(
        "[modal_wheel]",
        "poisson_ratio",
        Some("poisson_ratio"),
        Unit::NONE,
        Finite,
        [0.2, 0.4],
    ),
    key(
        "[modal_wheel]",
        "density_kg_per_m3",
        Some("density"),
        Unit::KG_PER_M3,
        Positive,
        [7000.0, 8500.0],
    ),
    key(
        "[[defect]]",
        "depth_mm",
        Some("depth"),
        Unit::MM,
        Positive,
        [0.05, 10.0],
    ),
    key(
        "[[defect]]",
        "length_mm",
        Some("length"),
        Unit::MM,
        Positive,
        [1.0, 500.0],
    ),
    key(
        "[[defect]]",
        "position_mm",
        Some("position"),
        Unit::MM,
        NonNegative,
        [0.0, 5000.0],
    ),
];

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
        let error = Error::Implausible {
            key: name,
            value,
            unit: range.unit,
            low: range.low,
            high: range.high,
            hint: unit_slip(range, value),
        };
        if self.allow_out_of_range {
            let place = if table.is_empty() {
                String::new()
            } else {
                format!("{table} ")
            };
            self.warnings.push(format!(
                "{place}{key} = {} is outside its plausible range {}–{}; running it as asked \
                 (allow_out_of_range = true)",
                range.unit.show_value(value),
                range.unit.number(range.low),
                range.unit.show_value(range.high)
            ));
            Ok(())
        } else {
            Err(error)
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_range_is_ordered_and_keys_are_unique() {
        for (i, r) in RANGES.iter().enumerate() {
            assert!(r.low < r.high, "{} {}", r.table, r.key);
            assert!(
                RANGES[..i]
                    .iter()
                    .all(|o| (o.table, o.key) != (r.table, r.key)),
                "{} {} twice",
                r.table,
                r.key
            );
        }
    }

    #[test]
    fn the_readme_lists_every_range() {
        let readme = include_str!("../../../../README.md");
        for r in RANGES {
            let table = if r.table.is_empty() {
                "(top level)".to_string()
            } else {
                format!("`{}`", r.table)
            };
            let unit = if r.unit.symbol.is_empty() {
                String::new()
            } else {
                format!(" {}", r.unit.symbol)
            };
            let row = format!(
                "| {table} | `{}` | {} | {}–{}{unit} |",
                r.key,
                match r.domain {
                    Domain::Positive => "> 0",
                    Domain::NonNegative => "≥ 0",
                    Domain::Finite => "finite",
                },
                r.unit.number(r.low),
                r.unit.number(r.high)
            );
            assert!(readme.contains(&row), "README lacks {row}");
        }
    }

    #[test]
    fn a_value_in_the_wrong_unit_gets_a_hint() {
        let err = Checker::default()
            .check("[wheel]", "radius_m", None, 460.0)
            .unwrap_err();
        assert!(matches!(
            err,
            Error::Implausible { ref key, value, hint: Some(h), .. }
                if key == "radius_m" && value == 460.0 && (h - 0.46).abs() < 1e-12
        ));
        assert_eq!(
            err.to_string(),
            "radius_m = 460 m is outside 0.2–0.8 m; did you mean 0.46 m?; set [simulation] \
             allow_out_of_range = true to run it anyway"
        );
    }

    #[test]
    fn allowed_values_pass_with_a_note() {
        let mut checker = Checker {
            allow_out_of_range: true,
            ..Checker::default()
        };
        checker.check("[wheel]", "radius_m", None, 460.0).unwrap();
        assert_eq!(checker.warnings.len(), 1);
        // The domain holds even so.
        assert!(checker.check("[wheel]", "radius_m", None, -1.0).is_err());
    }

    #[test]
    fn library_parameters_become_keys_in_their_unit() {
        let err = crate::units::require_positive("depth", -0.002, Unit::M).unwrap_err();
        let mapped = keyed("[[defect]]", err);
        assert!(matches!(
            mapped,
            Error::OutOfRange { ref parameter, value, .. }
                if parameter == "depth_mm" && (value + 2.0).abs() < 1e-12
        ));
        let err = crate::units::require_positive("masses[1]", 0.0, Unit::KG).unwrap_err();
        assert_eq!(
            keyed("[wheel]", err).to_string(),
            "masses_kg[1] = 0 kg: must be finite and > 0 kg"
        );
    }
}
