//! The case being run: its speed, load, defects, steps and bands.

use crate::scenario::ranges::Domain::{NonNegative, Positive};
use crate::scenario::ranges::{key, KeyRange};
use crate::units::Unit;

/// The case being run: its speed, load, defects, steps and bands: each key, its domain and plausible range.
pub(super) const KEYS: &[KeyRange] = &[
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
