//! Radiation, rolling noise and the CNOSSOS-EU vehicle.

use crate::scenario::ranges::Domain::{NonNegative, Positive};
use crate::scenario::ranges::{key, KeyRange};
use crate::units::Unit;

/// Radiation, rolling noise and the CNOSSOS-EU vehicle: each key, its domain and plausible range.
pub(super) const KEYS: &[KeyRange] = &[
    key(
        "[radiation]",
        "air_density_kg_per_m3",
        Some("density"),
        Unit::KG_PER_M3,
        Positive,
        [0.5, 2.0],
    ),
    key(
        "[radiation]",
        "sound_speed_m_per_s",
        Some("sound_speed"),
        Unit::M_PER_S,
        Positive,
        [300.0, 400.0],
    ),
    key(
        "[radiation]",
        "elements_per_wavelength",
        None,
        Unit::NONE,
        Positive,
        [4.0, 60.0],
    ),
    key(
        "[radiation]",
        "ground_distance_m",
        None,
        Unit::M,
        Positive,
        [0.001, 1.0],
    ),
    key(
        "[radiation]",
        "sleeper_length_m",
        None,
        Unit::M,
        Positive,
        [1.0, 4.0],
    ),
    key(
        "[radiation]",
        "sleeper_width_m",
        None,
        Unit::M,
        Positive,
        [0.1, 0.6],
    ),
    key(
        "[contact_filter]",
        "load_kn",
        None,
        Unit::KN,
        Positive,
        [1.0, 500.0],
    ),
    key(
        "[noise]",
        "band_tolerance",
        None,
        Unit::NONE,
        Positive,
        [1e-8, 1e-2],
    ),
    key(
        "[cnossos]",
        "joint_density_per_m",
        None,
        Unit::PER_M,
        NonNegative,
        [0.0, 1.0],
    ),
    key(
        "[cnossos]",
        "flats_per_vehicle",
        None,
        Unit::NONE,
        Positive,
        [0.1, 24.0],
    ),
    key(
        "[cnossos]",
        "axles",
        None,
        Unit::NONE,
        Positive,
        [1.0, 12.0],
    ),
    key(
        "[noise]",
        "speeds_kmh",
        None,
        Unit::KMH,
        Positive,
        [1.0, 500.0],
    ),
    key(
        "[noise]",
        "loads_kn",
        None,
        Unit::KN,
        Positive,
        [1.0, 500.0],
    ),
];
