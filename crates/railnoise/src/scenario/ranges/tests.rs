//! Tests of the ranges and their checks.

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
    let readme = include_str!("../../../../../README.md");
    let mut missing = Vec::new();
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
        if !readme.contains(&row) {
            missing.push(row);
        }
    }
    assert!(missing.is_empty(), "README lacks\n{}", missing.join("\n"));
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
fn allowed_values_stop_a_million_times_beyond_their_range() {
    let mut checker = Checker {
        allow_out_of_range: true,
        ..Checker::default()
    };
    // radius_m is plausible over 0.2–0.8 m: allowed from 2e-7 m to 8e5 m.
    for inside in [2.1e-7, 7.9e5] {
        checker.check("[wheel]", "radius_m", None, inside).unwrap();
    }
    for beyond in [1.9e-7, 8.1e5, 1e308] {
        let err = checker
            .check("[wheel]", "radius_m", None, beyond)
            .unwrap_err();
        assert!(
            err.to_string()
                .contains("the widest that allow_out_of_range = true runs"),
            "{err}"
        );
    }
    // A key that may be negative widens both ways from its largest magnitude.
    let web = range_of("[modal_wheel]", "web_offset_mm");
    let span = web.low.abs().max(web.high.abs()) * HARD_LIMIT_FACTOR;
    assert_eq!(hard_limits(web), -span..=span);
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
