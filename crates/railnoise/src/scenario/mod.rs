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

/// Most `[[defect]]` tables a scenario may list. Each is its own time integration of several
/// wheel revolutions (seconds of work, megabytes of history), so a thousand is already hours of
/// running and far more than a study needs, while a million would exhaust memory in parsing.
pub const MAX_DEFECTS: usize = 1000;

/// Most `[[defect.also]]` entries one `[[defect]]` may list. A wheel carries a handful of flats;
/// a hundred leaves room for a densely measured tread, and every entry is evaluated at every
/// integration step.
pub const MAX_ALSO: usize = 100;

/// Longest `name` of a defect [characters]. The name labels every row of the time history and
/// every legend entry: 200 characters holds any descriptive label (a site, a date, a wheel
/// number) while bounding what it adds to a history of a hundred thousand rows to 20 MB.
pub const MAX_NAME_CHARS: usize = 200;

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
    /// [`Error::TooManyEntries`] beyond [`MAX_DEFECTS`] or [`MAX_ALSO`]; [`Error::NameTooLong`]
    /// beyond [`MAX_NAME_CHARS`].
    pub fn from_toml(text: &str) -> Result<Self> {
        let scenario: Self = toml::from_str(text)
            .map_err(|e| Error::Scenario(e.to_string().trim_end().to_string()))?;
        scenario.check_sizes()?;
        Ok(scenario)
    }

    /// Checks the number of cases and the length of names, before anything is built from them.
    ///
    /// # Errors
    /// [`Error::TooManyEntries`] or [`Error::NameTooLong`].
    pub fn check_sizes(&self) -> Result<()> {
        at_most("[[defect]]", self.defect.len(), MAX_DEFECTS)?;
        for (i, spec) in self.defect.iter().enumerate() {
            let table = format!("the [[defect.also]] of [[defect]] {}", i + 1);
            at_most(&table, spec.also().len(), MAX_ALSO)?;
            name_length(spec, i + 1, None)?;
            for (j, other) in spec.also().iter().enumerate() {
                name_length(other, i + 1, Some(j + 1))?;
            }
        }
        Ok(())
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
        self.check_sizes()?;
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
    /// A missing table; the first invalid value, with the table it is in; a measured profile
    /// whose depth or length is implausible (unless allowed); two cases with the same label.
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
        let allow = self.simulation.allow_out_of_range;
        let cases = self
            .defect
            .iter()
            .enumerate()
            .map(|(i, spec)| {
                let context = defect_context(i, spec);
                let trajectory = spec
                    .trajectory(radius, read_file)
                    .map_err(|e| e.within(&context))?;
                let mut warnings = notes.clone();
                warnings
                    .extend(profile_ranges(&trajectory, allow).map_err(|e| e.within(&context))?);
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
            .collect::<Result<Vec<Case>>>()?;
        distinct_labels(&cases)?;
        Ok(cases)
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

/// Refuses more than `limit` entries of `table`.
fn at_most(table: &str, count: usize, limit: usize) -> Result<()> {
    if count > limit {
        return Err(Error::TooManyEntries {
            table: table.to_string(),
            count,
            limit,
        });
    }
    Ok(())
}

/// Refuses a `name` longer than [`MAX_NAME_CHARS`] (counted in characters, as a reader sees it).
fn name_length(spec: &DefectSpec, defect: usize, also: Option<usize>) -> Result<()> {
    let length = spec.name().map_or(0, |n| n.chars().count());
    if length > MAX_NAME_CHARS {
        return Err(Error::NameTooLong {
            defect,
            also,
            length,
            limit: MAX_NAME_CHARS,
        });
    }
    Ok(())
}

/// Refuses two cases with one label: their rows in the outputs would be indistinguishable.
/// Unnamed identical defects are refused too, rather than renamed, so that every label in the
/// outputs is one the scenario (or its defects' dimensions) gives.
fn distinct_labels(cases: &[Case]) -> Result<()> {
    let mut seen = std::collections::HashMap::new();
    for (i, case) in cases.iter().enumerate() {
        if let Some(first) = seen.insert(case.label.as_str(), i) {
            return Err(Error::DuplicateLabel {
                first: first + 1,
                second: i + 1,
                label: case.label.clone(),
            });
        }
    }
    Ok(())
}

/// Checks the largest |depth| and the length of every measured profile of a trajectory
/// against the `[[defect]]` ranges of `depth_mm` and `length_mm`, as for the other kinds: a
/// profile in the wrong unit would otherwise run and give absurd forces.
///
/// Returns the notes of implausible profiles let through by `allow_out_of_range`.
fn profile_ranges(trajectory: &WheelTrajectory, allow: bool) -> Result<Vec<String>> {
    let mut notes = Vec::new();
    for placed in trajectory.defects() {
        if let Defect::Measured(profile) = &placed.defect {
            let mut checker = Checker {
                allow_out_of_range: allow,
                warnings: Vec::new(),
            };
            let context = format!("profile {}", profile.source_name);
            checker
                .check("[[defect]]", "depth_mm", None, profile.largest_depth() / MM)
                .map_err(|e| e.within(format!("{context} (its largest |depth|)")))?;
            checker
                .check("[[defect]]", "length_mm", None, profile.length() / MM)
                .map_err(|e| e.within(format!("{context} (first to last sample)")))?;
            notes.extend(checker.warnings.iter().map(|w| format!("{context}: {w}")));
        }
    }
    Ok(notes)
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

    /// The reference scenario with `extra` defects appended.
    fn with_defects(extra: &str) -> String {
        format!("{REFERENCE_SCENARIO}\n{extra}")
    }

    #[test]
    fn a_long_name_is_refused_with_its_index_and_length() {
        let long = "x".repeat(MAX_NAME_CHARS + 1);
        let text = with_defects(&format!(
            "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nname = \"{long}\"\n"
        ));
        let err = Scenario::from_toml(&text).unwrap_err();
        assert_eq!(
            err,
            Error::NameTooLong {
                defect: 2,
                also: None,
                length: 201,
                limit: 200
            }
        );
        assert!(
            err.to_string().starts_with("[[defect]] 2: name is 201"),
            "{err}"
        );
        let fits = "y".repeat(MAX_NAME_CHARS);
        let text = REFERENCE_SCENARIO.replace(
            "depth_mm = 2.0",
            &format!("name = \"{fits}\"\ndepth_mm = 2.0"),
        );
        assert!(Scenario::from_toml(&text).is_ok());
    }

    #[test]
    fn too_many_defects_are_refused_after_parsing() {
        let one = "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\n";
        let err = Scenario::from_toml(&one.repeat(MAX_DEFECTS + 1)).unwrap_err();
        assert!(
            matches!(&err, Error::TooManyEntries { table, count: 1001, limit: 1000 } if table == "[[defect]]"),
            "{err}"
        );
        let also = "[[defect.also]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nposition_mm = 1.0\n";
        let err = Scenario::from_toml(&with_defects(&also.repeat(MAX_ALSO + 1))).unwrap_err();
        assert!(
            matches!(
                &err,
                Error::TooManyEntries {
                    count: 101,
                    limit: 100,
                    ..
                }
            ),
            "{err}"
        );
        assert!(err.to_string().contains("[[defect]] 1"), "{err}");
    }

    #[test]
    fn two_cases_with_one_label_are_refused() {
        let named = "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nname = \"A\"\n";
        let text = format!("{}{named}{named}", with_defects(""));
        let err = Scenario::from_toml(&text)
            .unwrap()
            .cases(&no_files)
            .unwrap_err();
        assert_eq!(
            err,
            Error::DuplicateLabel {
                first: 2,
                second: 3,
                label: "A".to_string()
            }
        );
        let unnamed = "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\n";
        let text = format!("{}{unnamed}{unnamed}", with_defects(""));
        let err = Scenario::from_toml(&text)
            .unwrap()
            .cases(&no_files)
            .unwrap_err();
        assert!(
            err.to_string().contains("give each a distinct `name`"),
            "{err}"
        );
    }

    #[test]
    fn a_measured_profile_is_checked_against_the_defect_ranges() {
        let text = REFERENCE_SCENARIO.replace(
            "kind = \"rounded-flat\"\ndepth_mm = 2.0\nlength_mm = 121.0",
            "kind = \"profile\"\nfile = \"p.csv\"",
        );
        let bump = |_: &str| -> std::result::Result<String, String> {
            Ok("position_mm,depth_mm\n0,0\n50,-1000000\n100,0\n".to_string())
        };
        let scenario = Scenario::from_toml(&text).unwrap();
        let err = scenario.cases(&bump).unwrap_err();
        assert!(
            matches!(err.root(), Error::Implausible { key, value, .. } if key == "depth_mm" && *value == 1e6),
            "{err}"
        );
        assert!(
            err.to_string()
                .contains("profile p.csv (its largest |depth|)"),
            "{err}"
        );
        let mut allowed = scenario.clone();
        allowed.simulation.allow_out_of_range = true;
        let cases = allowed.cases(&bump).unwrap();
        assert!(
            cases[0]
                .warnings
                .iter()
                .any(|w| w.starts_with("profile p.csv: ")),
            "{:?}",
            cases[0].warnings
        );
        let short = |_: &str| -> std::result::Result<String, String> {
            Ok("position_mm,depth_mm\n0,0\n0.25,0.5\n0.5,0\n".to_string())
        };
        let err = scenario.cases(&short).unwrap_err();
        assert!(
            matches!(err.root(), Error::Implausible { key, .. } if key == "length_mm"),
            "{err}"
        );
        let good = |_: &str| -> std::result::Result<String, String> {
            Ok("position_mm,depth_mm\n0,0\n50,1\n100,0\n".to_string())
        };
        assert!(scenario.cases(&good).is_ok());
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
