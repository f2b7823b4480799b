//! Scenario files: the serde root that people write, converted once into SI model objects.
//!
//! Keys carry their unit (`speed_kmh`, `depth_mm`, `static_load_kn`); unknown keys are errors.
//! A scenario lists one or more `[[defect]]` cases; each becomes a [`Case`] ready to run at
//! any speed and load.

mod contact;
mod defect;
mod modal_wheel;
mod ranges;
mod simulation;
mod spectra;
mod track;
mod wheel;

pub use contact::ContactSpec;
pub use defect::{kebab, DefectKind, DefectSpec, ReadFile};
pub use modal_wheel::{
    FiniteElementWheel, HubName, ModalWheelSpec, SectionName, DEFAULT_AXLE_MASS_KG,
    DEFAULT_ELEMENT_SIZE_MM,
};
pub use ranges::{keyed, range_of, Checker, Domain, KeyRange, RANGES};
pub use simulation::{
    RevolutionsSpec, SimulationSpec, UntilPeriodic, DEFAULT_MAX_REVOLUTIONS,
    DEFAULT_PERIODIC_TOLERANCE,
};
pub use spectra::{SpectraSpec, DEFAULT_MAX_BAND_HZ};
pub use track::{
    ContinuousTrack, PreparedTrack, Table1Track, TrackModelName, TrackSpec, DEFAULT_FIT_BAND_HZ,
    DEFAULT_FIT_ORDER, DEFAULT_FIT_TOLERANCE_DB,
};
pub use wheel::{WheelModelName, WheelSpec};

use serde::{Deserialize, Serialize};

use crate::contact::HertzContact;
use crate::error::{Error, Result};
use crate::geometry::{Defect, WheelTrajectory};
use crate::interaction::{simulate, CoupledSystem, ImpactResponse, SimulationOptions};
use crate::units::{require_positive, Unit, KMH, KN, MM};

/// The built-in reference scenario (also shipped as `scenarios/reference.toml`).
pub const REFERENCE_SCENARIO: &str = include_str!("reference.toml");

/// The `[vehicle]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Static wheel load W [kN]; the paper uses 100 (also 25 and 50 in Fig. 23).
    pub static_load_kn: f64,
}

/// A scenario file. Every table is optional when parsing; each command asks for the tables it
/// needs ([`Scenario::cases`] for a run, [`Scenario::track`] for the track alone).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Train speed [km/h]; a sweep may give its speeds instead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    /// The vehicle above the wheel.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vehicle: Option<VehicleSpec>,
    /// The wheel.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel: Option<WheelSpec>,
    /// The contact spring.
    #[serde(default, skip_serializing_if = "is_default")]
    pub contact: ContactSpec,
    /// The track.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub track: Option<TrackSpec>,
    /// The wheel's modes for the frequency-domain stages.
    #[serde(default, skip_serializing_if = "is_default")]
    pub modal_wheel: ModalWheelSpec,
    /// Integration settings.
    #[serde(default, skip_serializing_if = "is_default")]
    pub simulation: SimulationSpec,
    /// The bands of the spectra.
    #[serde(default, skip_serializing_if = "is_default")]
    pub spectra: SpectraSpec,
    /// The defect cases.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub defect: Vec<DefectSpec>,
}

/// Whether a table holds nothing but its defaults (and so need not be written out).
fn is_default<T: Default + PartialEq>(value: &T) -> bool {
    *value == T::default()
}

/// The paper's wheel radius [m], for commands run on a scenario without a `[wheel]`.
pub const DEFAULT_WHEEL_RADIUS_M: f64 = 0.46;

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
    /// What is doubtful about the case but does not stop it: values let through by
    /// `allow_out_of_range`, flats shorter than the contact patch.
    pub warnings: Vec<String>,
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

    /// Checks every value against its domain and plausible range (see [`RANGES`]).
    ///
    /// # Errors
    /// The first value outside its domain, or outside its plausible range unless
    /// `[simulation] allow_out_of_range = true`, with its table.
    ///
    /// Returns the notes of implausible values that were let through.
    pub fn check(&self) -> Result<Vec<String>> {
        let mut checker = Checker {
            allow_out_of_range: self.simulation.allow_out_of_range,
            warnings: Vec::new(),
        };
        checker.optional("", "speed_kmh", self.speed_kmh)?;
        if let Some(vehicle) = &self.vehicle {
            checker
                .check("[vehicle]", "static_load_kn", None, vehicle.static_load_kn)
                .map_err(|e| e.within("[vehicle]"))?;
        }
        if let Some(wheel) = &self.wheel {
            wheel.check(&mut checker).map_err(|e| e.within("[wheel]"))?;
        }
        self.contact
            .check(&mut checker)
            .map_err(|e| e.within("[contact]"))?;
        if let Some(track) = &self.track {
            track.check(&mut checker).map_err(|e| e.within("[track]"))?;
        }
        self.modal_wheel
            .check(&mut checker)
            .map_err(|e| e.within("[modal_wheel]"))?;
        self.simulation
            .check(&mut checker)
            .map_err(|e| e.within("[simulation]"))?;
        self.spectra
            .check(&mut checker)
            .map_err(|e| e.within("[spectra]"))?;
        for (i, spec) in self.defect.iter().enumerate() {
            spec.check(&mut checker)
                .map_err(|e| e.within(defect_context(i, spec)))?;
        }
        Ok(checker.warnings)
    }

    /// The `[vehicle]` table.
    ///
    /// # Errors
    /// [`Error::MissingTable`] without one.
    pub fn vehicle(&self) -> Result<&VehicleSpec> {
        self.vehicle
            .as_ref()
            .ok_or_else(|| missing("[vehicle]", "a run"))
    }

    /// The `[wheel]` table.
    ///
    /// # Errors
    /// [`Error::MissingTable`] without one.
    pub fn wheel(&self) -> Result<&WheelSpec> {
        self.wheel
            .as_ref()
            .ok_or_else(|| missing("[wheel]", "a run"))
    }

    /// The `[track]` table.
    ///
    /// # Errors
    /// [`Error::MissingTable`] without one.
    pub fn track(&self) -> Result<&TrackSpec> {
        self.track
            .as_ref()
            .ok_or_else(|| missing("[track]", "this command"))
    }

    /// The wheel radius [m]: `[wheel] radius_m`, or the paper's 0.46 m without a `[wheel]`.
    pub fn wheel_radius_or_default(&self) -> f64 {
        self.wheel
            .as_ref()
            .map_or(DEFAULT_WHEEL_RADIUS_M, WheelSpec::radius_m)
    }

    /// Every `[[defect]]` as a runnable case.
    ///
    /// `read_file` fetches files the scenario names (measured profiles).
    ///
    /// # Errors
    /// A missing table; the first invalid value, with the table it is in.
    pub fn cases(&self, read_file: ReadFile) -> Result<Vec<Case>> {
        let notes = self.check()?;
        if self.defect.is_empty() {
            return Err(missing("[[defect]]", "a run"));
        }
        let wheel = self.wheel()?;
        let load = self.vehicle()?.static_load_kn * KN;
        let speed = self.speed_kmh.map(|v| v * KMH);
        let radius = wheel.radius_m();
        let lumped = wheel.lumped_wheel()?;
        let contact = self
            .contact
            .hertz_contact(radius)
            .map_err(|e| e.within("[contact]"))?;
        let track = self.track()?.track_model()?;
        let options = self
            .simulation
            .options()
            .map_err(|e| e.within("[simulation]"))?;
        let system = CoupledSystem::new(lumped, track.state_space.clone(), contact, load)?;
        let patch = self.patch_length(&contact, load);
        self.defect
            .iter()
            .enumerate()
            .map(|(i, spec)| {
                let context = defect_context(i, spec);
                let trajectory = spec
                    .trajectory(radius, read_file)
                    .map_err(|e| e.within(&context))?;
                let mut warnings = notes.clone();
                warnings.extend(short_flats(&context, &trajectory, patch));
                Ok(Case {
                    label: spec.label(&trajectory),
                    track: track.clone(),
                    wheel_radius: radius,
                    system: system.clone(),
                    trajectory,
                    speed,
                    options: options.clone(),
                    warnings,
                })
            })
            .collect()
    }

    /// Length of the Hertz contact patch along the rail under the static load [m].
    fn patch_length(&self, contact: &HertzContact, load: f64) -> f64 {
        let (youngs_modulus, poisson_ratio) = self.contact.elastic_constants();
        contact.patch_length(load, youngs_modulus, poisson_ratio)
    }
}

/// The context of a `[[defect]]` (one-based, with its kind).
fn defect_context(i: usize, spec: &DefectSpec) -> String {
    format!("[[defect]] {} ({})", i + 1, defect::kebab(spec.kind()))
}

fn missing(table: &str, needed_by: &str) -> Error {
    Error::MissingTable {
        table: table.to_string(),
        needed_by: needed_by.to_string(),
    }
}

/// Warnings for flats shorter than the contact patch: the point-contact model of eq. (8c)
/// treats the patch as a point, which overstates the effect of such a short flat.
fn short_flats(context: &str, trajectory: &WheelTrajectory, patch: f64) -> Vec<String> {
    trajectory
        .defects()
        .iter()
        .filter(|p| {
            matches!(
                p.defect,
                Defect::NewFlat(_) | Defect::NewFlatExact(_) | Defect::RoundedFlat(_)
            )
        })
        .filter_map(|p| {
            let (start, end) = p.defect.extent();
            let length = end - start;
            (length < patch).then(|| {
                format!(
                    "{context}: the flat {} is shorter than the {:.1} mm Hertz contact patch at \
                     the static load; a point contact overstates its effect",
                    p.defect.label(),
                    patch / MM
                )
            })
        })
        .collect()
}

impl Case {
    /// The same case under another static load [N].
    ///
    /// # Errors
    /// A non-positive load.
    pub fn with_load(&self, load: f64) -> Result<Case> {
        let mut case = self.clone();
        require_positive("static_load", load, Unit::N)?;
        case.system.static_load = load;
        Ok(case)
    }

    /// Runs the case at a speed [m/s] with its own options.
    ///
    /// # Errors
    /// As for [`simulate`].
    pub fn run(&self, speed: f64) -> Result<ImpactResponse> {
        simulate(&self.system, &self.trajectory, speed, &self.options)
            .map_err(|e| ranges::keyed("[simulation]", ranges::keyed("", e)))
    }

    /// Runs the case at its scenario speed.
    ///
    /// # Errors
    /// No `speed_kmh` in the scenario; as for [`simulate`].
    pub fn run_at_scenario_speed(&self) -> Result<ImpactResponse> {
        let speed = self.speed.ok_or_else(|| Error::MissingKey {
            key: "speed_kmh".to_string(),
            table: "the top level of the scenario".to_string(),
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

    fn reference_with(from: &str, to: &str) -> Scenario {
        assert!(REFERENCE_SCENARIO.contains(from), "{from}");
        Scenario::from_toml(&REFERENCE_SCENARIO.replace(from, to)).unwrap()
    }

    #[test]
    fn every_shipped_scenario_round_trips() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios");
        let mut count = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                let text = std::fs::read_to_string(&path).unwrap();
                let scenario = Scenario::from_toml(&text).unwrap();
                let written = toml::to_string(&scenario).unwrap();
                let again = Scenario::from_toml(&written)
                    .unwrap_or_else(|e| panic!("{}: {e}\n{written}", path.display()));
                assert_eq!(again, scenario, "{}", path.display());
                count += 1;
            }
        }
        assert!(count >= 10, "{count} scenarios");
    }

    #[test]
    fn a_key_of_another_kind_is_refused_by_name() {
        let text = "[[defect]]\nkind = \"profile\"\nfile = \"p.csv\"\nlength_mm = 10.0\n";
        let err = Scenario::from_toml(text).unwrap_err().to_string();
        assert!(err.contains("unknown field `length_mm`"), "{err}");
        assert!(err.contains("`file`"), "{err}");
        let text = "[wheel]\nmodel = \"two-mass\"\nradius_m = 0.46\nmasses_kg = [1.0]\n";
        let err = Scenario::from_toml(text).unwrap_err().to_string();
        assert!(err.contains("unknown field `masses_kg`"), "{err}");
        let text = "[track]\nmodel = \"wu-thompson-2002\"\npad_loss_factor = 0.2\n";
        let err = Scenario::from_toml(text).unwrap_err().to_string();
        assert!(err.contains("unknown field `pad_loss_factor`"), "{err}");
    }

    #[test]
    fn an_unknown_kind_lists_the_known_ones() {
        let err = Scenario::from_toml("[[defect]]\nkind = \"flat\"\n")
            .unwrap_err()
            .to_string();
        for kind in ["new-flat", "rounded-flat", "rail-dip", "profile"] {
            assert!(err.contains(kind), "{err}");
        }
        let err = Scenario::from_toml("[wheel]\nmodel = \"one-mass\"\nradius_m = 0.46\n")
            .unwrap_err()
            .to_string();
        assert!(err.contains("two-mass") && err.contains("chain"), "{err}");
    }

    #[test]
    fn required_keys_of_a_kind_are_named() {
        let text = "[[defect]]\nkind = \"rounded-flat\"\ndepth_mm = 1.0\n";
        let err = Scenario::from_toml(text).unwrap_err().to_string();
        assert!(err.contains("missing field `length_mm`"), "{err}");
        let text = "[wheel]\nmodel = \"chain\"\nradius_m = 0.46\nmasses_kg = [1.0]\n";
        let err = Scenario::from_toml(text).unwrap_err().to_string();
        assert!(
            err.contains("missing field `stiffnesses_gn_per_m`"),
            "{err}"
        );
    }

    #[test]
    fn revolutions_is_a_count_or_until_periodic() {
        for (value, expected) in [
            ("3", RevolutionsSpec::Count(3)),
            (
                "\"until-periodic\"",
                RevolutionsSpec::Named(UntilPeriodic::UntilPeriodic),
            ),
        ] {
            let s = Scenario::from_toml(&format!("[simulation]\nrevolutions = {value}\n")).unwrap();
            assert_eq!(s.simulation.revolutions, Some(expected));
        }
        let err = Scenario::from_toml("[simulation]\nrevolutions = \"forever\"\n")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("a positive integer or \"until-periodic\""),
            "{err}"
        );
    }

    #[test]
    fn tables_are_required_only_where_used() {
        let track_only = Scenario::from_toml("[track]\nmodel = \"table-1\"\n").unwrap();
        assert!(track_only.track().is_ok());
        let err = track_only.cases(&no_files).unwrap_err();
        assert!(
            matches!(err.root(), Error::MissingTable { table, .. } if table == "[[defect]]"),
            "{err}"
        );
        let no_wheel = Scenario {
            wheel: None,
            ..Scenario::reference()
        };
        let err = no_wheel.cases(&no_files).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the scenario has no [wheel], which a run needs"
        );
    }

    #[test]
    fn implausible_values_are_refused_unless_allowed() {
        let radius = reference_with("radius_m = 0.46", "radius_m = 460");
        let err = radius.cases(&no_files).unwrap_err();
        assert!(
            matches!(
                err.root(),
                Error::Implausible { key, value, hint: Some(hint), .. }
                    if key == "radius_m" && *value == 460.0 && (hint - 0.46).abs() < 1e-12
            ),
            "{err}"
        );
        assert!(
            err.to_string().starts_with(
                "[wheel]: radius_m = 460 m is outside 0.2–0.8 m; did you mean 0.46 m?"
            ),
            "{err}"
        );
        let shallow = reference_with("depth_mm = 2.0", "depth_mm = 0.002");
        let err = shallow.cases(&no_files).unwrap_err();
        assert!(
            matches!(err.root(), Error::Implausible { key, .. } if key == "depth_mm"),
            "{err}"
        );
        let mut allowed = shallow.clone();
        allowed.simulation.allow_out_of_range = true;
        let cases = allowed.cases(&no_files).unwrap();
        assert_eq!(cases[0].warnings.len(), 1, "{:?}", cases[0].warnings);
        assert!(cases[0].warnings[0].contains("depth_mm = 0.002 mm is outside"));
    }

    #[test]
    fn a_value_the_model_cannot_take_is_refused_even_when_allowed() {
        let mut negative = reference_with("depth_mm = 2.0", "depth_mm = -2.0");
        negative.simulation.allow_out_of_range = true;
        let err = negative.cases(&no_files).unwrap_err();
        assert!(
            matches!(
                err.root(),
                Error::OutOfRange { parameter, value, unit, .. }
                    if parameter == "depth_mm" && *value == -2.0 && unit.symbol == "mm"
            ),
            "{err}"
        );
    }

    #[test]
    fn library_limits_are_shown_in_the_keys_unit() {
        let deep = reference_with("depth_mm = 2.0", "depth_mm = 5.0");
        let err = deep.cases(&no_files).unwrap_err();
        assert!(
            err.to_string().starts_with(
                "[[defect]] 1 (rounded-flat): depth_mm = 5 mm: must be <= l²/8r = 3.9785 mm"
            ),
            "{err}"
        );
    }

    #[test]
    fn a_flat_shorter_than_the_contact_patch_is_warned_of() {
        // A new flat 0.05 mm deep is 13.6 mm long; under 250 kN the patch is 16.9 mm long.
        let text = REFERENCE_SCENARIO
            .replace("static_load_kn = 100.0", "static_load_kn = 250.0")
            .replace(
                "kind = \"rounded-flat\"\ndepth_mm = 2.0\nlength_mm = 121.0",
                "kind = \"new-flat\"\ndepth_mm = 0.05",
            );
        let short = Scenario::from_toml(&text).unwrap();
        let cases = short.cases(&no_files).unwrap();
        assert_eq!(cases[0].warnings.len(), 1, "{:?}", cases[0].warnings);
        assert!(
            cases[0].warnings[0].ends_with(
                "the flat new-flat 0.05 mm / 13.6 mm is shorter than the 16.9 mm \
                            Hertz contact patch at the static load; a point contact overstates \
                            its effect"
            ),
            "{}",
            cases[0].warnings[0]
        );
        assert!(Scenario::reference().cases(&no_files).unwrap()[0]
            .warnings
            .is_empty());
    }

    #[test]
    fn overlapping_defects_carry_their_positions() {
        let text = format!(
            "{REFERENCE_SCENARIO}\n[[defect.also]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nposition_mm = 50.0\n"
        );
        let err = Scenario::from_toml(&text)
            .unwrap()
            .cases(&no_files)
            .unwrap_err();
        assert!(
            matches!(
                err.root(),
                Error::Overlap { first_end, second_start, .. }
                    if (first_end - 0.121).abs() < 1e-9 && (second_start - 0.05).abs() < 1e-9
            ),
            "{err}"
        );
    }
}
