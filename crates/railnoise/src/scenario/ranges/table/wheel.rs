//! The lumped wheels and the contact.

use crate::scenario::ranges::Domain::{Finite, NonNegative, Positive};
use crate::scenario::ranges::{key, KeyRange};
use crate::units::Unit;

/// The lumped wheels and the contact: each key, its domain and plausible range.
pub(super) const KEYS: &[KeyRange] = &[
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
];
