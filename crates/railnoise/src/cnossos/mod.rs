//! The railway emission of CNOSSOS-EU (Directive 2002/49/EC Annex II section 2.3 with the
//! tables of Appendix G, as replaced by Directive (EU) 2015/996 and amended by Delegated
//! Directive (EU) 2021/1226), beside the physical model: the method noise maps use.
//!
//! * [`bands`]: the 24 one-third-octave bands 50 Hz … 10 kHz, octave sums, and the reading of
//!   a wavelength table at λ = V/f ([`WavelengthTable`]).
//! * [`Vehicle`], [`Track`], [`Operation`] and [`vehicle_power`]: the sound power per vehicle
//!   L_W,0 of rolling noise (total effective roughness from rail and wheel roughness and the
//!   contact filter A3, eq. 2.3.7; track, vehicle and superstructure transfer, eqs. 2.3.8–
//!   2.3.10; axles), impact noise (eqs. 2.3.11, 2.3.12, added after A3), curve squeal, bridge
//!   noise, traction noise (constant speed and idling) and aerodynamic noise (eqs. 2.3.13,
//!   2.3.14, above 200 km/h), at source heights A and B.
//! * [`directivity`]: eqs. 2.3.15–2.3.17; [`line_emission`]: the line source of a traffic from
//!   each vehicle type's flow and speed or idling time (eqs. 2.3.1–2.3.5).
//! * [`tables`]: the coefficient tables, compiled in: the text in force, and the 2015
//!   catalogues of the Commission's reference program ([`Catalogue2015`]).
//! * [`cases`]: the reference program's test-case format (one case a CSV row) and its run.
//! * [`FlatImpact`] and [`vehicle_with_flats`]: a wheel flat's equivalent roughness as an
//!   impact roughness of Table G-4's form, and a vehicle's rolling noise with it.
//!
//! [`Coefficients`] selects the rules that differ between the two coefficient sets. Every
//! interpretation is stated in `docs/cnossos.md`. SI inside (speeds in m/s, times in s), dB at
//! the edges.

pub mod bands;
pub mod cases;
pub mod directivity;
mod flat;
mod line;
mod rolling;
mod sources;
pub mod tables;

use serde::{Deserialize, Serialize};

pub use bands::{WavelengthTable, BANDS, FREQUENCIES_HZ, OCTAVES, OCTAVE_FREQUENCIES_HZ};
pub use directivity::{Angles, VerticalDirectivity};
pub use flat::{vehicle_with_flats, FlatImpact, FlatVehicle, LONGEST_BAND, SHORTEST_BAND};
pub use line::{directional_power, line_emission, Flow, LineEmission};
pub use rolling::{rolling_emission, RollingEmission};
pub use sources::{
    squeal_excess_db, vehicle_power, Aerodynamic, Bridge, Impact, Operation, Track, Traction,
    Vehicle, VehiclePower, AERODYNAMIC_THRESHOLD_SPEED, REFERENCE_JOINT_DENSITY,
    ROUGHNESS_SPEED_FLOOR, TRAM_ROUGHNESS_SPEED_FLOOR,
};
pub use tables::{Catalogue2015, SourceHeight};

/// The coefficient set, and with it the rules that changed between the directive's two
/// texts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Coefficients {
    /// Directive (EU) 2015/996 as published and the Commission's reference program of 2014:
    /// its catalogue tables ([`Catalogue2015`]), the 2015 vertical directivity (absolute
    /// value, [`VerticalDirectivity::Directive2015`]) and no speed floor on the roughness.
    /// Bridges are a constant C_bridge added to rolling noise ([`Bridge::Constant`]).
    Directive2015,
    /// The text in force, as amended by (EU) 2021/1226: the tables of [`tables`] (Table G-1b,
    /// G-2, G-3 track part, G-4, G-7 as replaced), the amended vertical directivity, the
    /// roughness read at no less than 50 km/h (30 km/h for trams), bridges as a source of
    /// their own ([`Bridge::Transfer`]).
    InForce,
}

impl Coefficients {
    /// The edition of the vertical directivity of source A (eq. 2.3.16).
    pub fn vertical_directivity(self) -> VerticalDirectivity {
        match self {
            Coefficients::Directive2015 => VerticalDirectivity::Directive2015,
            Coefficients::InForce => VerticalDirectivity::InForce,
        }
    }
}
