//! Scenario files: the serde root that people write, converted once into SI model objects.
//!
//! Keys carry their unit (`speed_kmh`, `depth_mm`, `static_load_kn`); unknown keys are errors.
//! A scenario lists one or more `[[defect]]` cases; each becomes a [`Case`] ready to run at
//! any speed and load.

pub mod contact;
pub mod defect;
pub mod modal_wheel;
pub mod simulation;
pub mod track;
pub mod wheel;

use serde::{Deserialize, Serialize};

pub use contact::ContactSpec;
pub use defect::{DefectKind, DefectSpec, ReadFile};
pub use modal_wheel::{FiniteElementWheel, ModalWheelSpec};
pub use simulation::SimulationSpec;
pub use track::{PreparedTrack, TrackModelName, TrackSpec};
pub use wheel::{WheelModelName, WheelSpec};

use crate::error::{Error, Result};
use crate::geometry::WheelTrajectory;
use crate::interaction::{simulate, CoupledSystem, ImpactResponse, SimulationOptions};
use crate::units::{require_positive, Unit, KMH, KN};

/// The built-in reference scenario (also shipped as `scenarios/reference.toml`).
pub const REFERENCE_SCENARIO: &str = include_str!("reference.toml");

/// The `[vehicle]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Static wheel load W [kN]; the paper uses 100 (also 25 and 50 in Fig. 23).
    pub static_load_kn: f64,
}

/// A scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Train speed [km/h]; a sweep may give its speeds instead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    /// The vehicle above the wheel.
    pub vehicle: VehicleSpec,
    /// The wheel.
    pub wheel: WheelSpec,
    /// The contact spring.
    #[serde(default)]
    pub contact: ContactSpec,
    /// The track.
    pub track: TrackSpec,
    /// The wheel's modes for the frequency-domain stages.
    #[serde(default)]
    pub modal_wheel: ModalWheelSpec,
    /// Integration settings.
    #[serde(default)]
    pub simulation: SimulationSpec,
    /// The defect cases.
    pub defect: Vec<DefectSpec>,
}

/// One runnable case: a wheel with its defects on a track under a load.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Label of the defects, for tables and plots.
    pub label: String,
    /// The track: its receptance, state space and, if fitted, the fit.
    pub track: PreparedTrack,
    /// Wheel radius [m].
    pub wheel_radius: f64,
    /// The coupled wheel–contact–track system under its static load.
    pub system: CoupledSystem,
    /// The defects around the wheel.
    pub trajectory: WheelTrajectory,
    /// The scenario's speed [m/s], if it has one.
    pub speed: Option<f64>,
    /// Integration settings.
    pub options: SimulationOptions,
}

impl Scenario {
    /// Parses a scenario.
    ///
    /// # Errors
    /// [`Error::Scenario`] with the TOML parser's message (line, column, the offending key).
    pub fn from_toml(text: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| Error::Scenario(e.to_string().trim_end().to_string()))
    }

    /// The built-in reference scenario.
    pub fn reference() -> Self {
        Self::from_toml(REFERENCE_SCENARIO).expect("the built-in scenario parses")
    }

    /// Every `[[defect]]` as a runnable case.
    ///
    /// `read_file` fetches files the scenario names (measured profiles).
    ///
    /// # Errors
    /// The first invalid value, with the table it is in.
    pub fn cases(&self, read_file: ReadFile) -> Result<Vec<Case>> {
        if self.defect.is_empty() {
            return Err(Error::Inconsistent {
                message: "a scenario needs at least one [[defect]]".to_string(),
            });
        }
        let speed = match self.speed_kmh {
            Some(v) => {
                require_positive("speed_kmh", v * KMH, Unit::KMH)?;
                Some(v * KMH)
            }
            None => None,
        };
        let radius = self.wheel.radius().map_err(|e| e.within("[wheel]"))?;
        let wheel = self.wheel.lumped_wheel().map_err(|e| e.within("[wheel]"))?;
        let contact = self
            .contact
            .hertz_contact(radius)
            .map_err(|e| e.within("[contact]"))?;
        let track = self.track.track_model().map_err(|e| e.within("[track]"))?;
        let load = self.vehicle.static_load_kn * KN;
        require_positive("static_load_kn", load, Unit::KN).map_err(|e| e.within("[vehicle]"))?;
        let options = self
            .simulation
            .options()
            .map_err(|e| e.within("[simulation]"))?;
        let system = CoupledSystem::new(wheel, track.state_space.clone(), contact, load)?;
        self.defect
            .iter()
            .enumerate()
            .map(|(i, spec)| {
                let context = format!("[[defect]] {} ({})", i + 1, defect::kebab(spec.kind));
                let trajectory = spec
                    .trajectory(radius, read_file)
                    .map_err(|e| e.within(&context))?;
                Ok(Case {
                    label: spec.label(&trajectory),
                    track: track.clone(),
                    wheel_radius: radius,
                    system: system.clone(),
                    trajectory,
                    speed,
                    options: options.clone(),
                })
            })
            .collect()
    }
}

impl Case {
    /// The same case under another static load [N].
    ///
    /// # Errors
    /// A non-positive load.
    pub fn with_load(&self, load: f64) -> Result<Case> {
        let mut case = self.clone();
        require_positive("static_load_kn", load, Unit::KN)?;
        case.system.static_load = load;
        Ok(case)
    }

    /// Runs the case at a speed [m/s] with its own options.
    ///
    /// # Errors
    /// As for [`simulate`].
    pub fn run(&self, speed: f64) -> Result<ImpactResponse> {
        simulate(&self.system, &self.trajectory, speed, &self.options)
    }

    /// Runs the case at its scenario speed.
    ///
    /// # Errors
    /// No `speed_kmh` in the scenario; as for [`simulate`].
    pub fn run_at_scenario_speed(&self) -> Result<ImpactResponse> {
        let speed = self.speed.ok_or_else(|| Error::Inconsistent {
            message: "speed_kmh is required (the scenario has no speed)".to_string(),
        })?;
        self.run(speed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_files(_: &str) -> std::result::Result<String, String> {
        Err("no files here".to_string())
    }

    #[test]
    fn the_reference_scenario_builds_the_paper_case() {
        let cases = Scenario::reference().cases(&no_files).unwrap();
        assert_eq!(cases.len(), 1);
        let case = &cases[0];
        assert_eq!(case.label, "rounded-flat 2 mm / 121 mm");
        assert!((case.speed.unwrap() - 80.0 / 3.6).abs() < 1e-12);
        assert_eq!(case.system.static_load, 100e3);
        assert_eq!(case.system.contact.hertz().unwrap().constant, 93.7e9);
    }

    #[test]
    fn unknown_keys_are_named() {
        let text = REFERENCE_SCENARIO.replace("depth_mm = 2.0", "depht_mm = 2.0");
        let err = Scenario::from_toml(&text).unwrap_err().to_string();
        assert!(err.contains("depht_mm"), "{err}");
    }

    #[test]
    fn bad_values_name_their_table() {
        let text = REFERENCE_SCENARIO.replace("depth_mm = 2.0", "depth_mm = -2.0");
        let err = Scenario::from_toml(&text)
            .unwrap()
            .cases(&no_files)
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("[[defect]] 1 (rounded-flat): depth_mm = -2 mm"),
            "{err}"
        );
    }
}
