//! Scenario files: the serde root that people write, converted once into SI model objects.
//!
//! Keys carry their unit (`speed_kmh`, `depth_mm`, `static_load_kn`); unknown keys are errors.
//! A scenario lists one or more `[[defect]]` cases; each becomes a [`Case`] ready to run at
//! any speed and load.

mod cnossos;
mod contact;
mod defect;
mod lateral;
mod locate;
mod modal_wheel;
mod noise;
mod radiation;
mod ranges;
mod receptance_checks;
mod simulation;
mod spectra;
mod track;
mod wheel;

pub use cnossos::{BridgeName, CnossosSpec};
pub use contact::ContactSpec;
pub use defect::{kebab, DefectKind, DefectSpec, ReadFile};
pub use lateral::{LateralTrackSpec, DEFAULT_CONTACT_OFFSET_MM};
pub use modal_wheel::{
    FiniteElementWheel, HubName, ModalWheelSpec, SectionName, DEFAULT_AXLE_MASS_KG,
    DEFAULT_ELEMENT_SIZE_MM, DEFAULT_MAX_ELEMENTS,
};
pub use noise::{
    ContactFilterSpec, DefectInput, NoiseSpec, RailRoughnessName, RollingRoughness, RoughnessList,
    RoughnessSpec, WheelRoughnessName, DEFAULT_BAND_TOLERANCE,
};
pub use radiation::{
    RadiationSpec, DEFAULT_ELEMENTS_PER_WAVELENGTH, DEFAULT_GROUND_DISTANCE_M, DEFAULT_SLEEPER_M,
};
pub use ranges::{keyed, range_of, Checker, Domain, KeyRange, HARD_LIMIT_FACTOR, RANGES};
pub use simulation::{
    naming_the_step, RevolutionsSpec, SimulationSpec, UntilPeriodic, DEFAULT_MAX_REVOLUTIONS,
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

/// The built-in noise case of `railnoise noise` (also shipped as `scenarios/noise-fig20.toml`):
/// the new 2 mm flat of Fig. 20(a) at 80 km/h and 100 kN, and the tread-braked roughness
/// beside it.
pub const NOISE_FIG20_SCENARIO: &str = include_str!("noise-fig20.toml");

/// The built-in sweep of `railnoise noise-sweep` (also shipped as `scenarios/noise-fig21.toml`):
/// Fig. 21, the four flats of Fig. 13 and the tread-braked roughness, 100 kN, 30–200 km/h.
pub const NOISE_FIG21_SCENARIO: &str = include_str!("noise-fig21.toml");

/// The `[vehicle]` table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    /// Static wheel load W \[kN\]; the paper uses 100 (also 25 and 50 in Fig. 23).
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
    /// The air and the track's radiators.
    #[serde(default, skip_serializing_if = "is_default")]
    pub radiation: RadiationSpec,
    /// The rolling-noise roughness: `[roughness]`, or several `[[roughness]]`.
    #[serde(default, skip_serializing_if = "is_default")]
    pub roughness: RoughnessList,
    /// The contact filter of the rolling-noise roughness.
    #[serde(default, skip_serializing_if = "is_default")]
    pub contact_filter: ContactFilterSpec,
    /// The noise stage's sources and accuracy.
    #[serde(default, skip_serializing_if = "is_default")]
    pub noise: NoiseSpec,
    /// A CNOSSOS-EU vehicle and track beside the physical model.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cnossos: Option<CnossosSpec>,
    /// The defect cases.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub defect: Vec<DefectSpec>,
}

/// Whether a table holds nothing but its defaults (and so need not be written out).
fn is_default<T: Default + PartialEq>(value: &T) -> bool {
    *value == T::default()
}

/// The paper's wheel radius \[m\], for commands run on a scenario without a `[wheel]`.
pub const DEFAULT_WHEEL_RADIUS_M: f64 = crate::paper::WHEEL_RADIUS;

/// Most `[[defect]]` tables a scenario may list. Each is its own time integration of several
/// wheel revolutions (seconds of work, megabytes of history), so a thousand is already hours of
/// running and far more than a study needs, while a million would exhaust memory in parsing.
pub const MAX_DEFECTS: usize = 1000;

/// Most `[[defect.also]]` entries one `[[defect]]` may list. A wheel carries a handful of flats;
/// a hundred leaves room for a densely measured tread, and every entry is evaluated at every
/// integration step.
pub const MAX_ALSO: usize = 100;

/// Longest `name` of a defect \[characters\]. The name labels every row of the time history and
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
    /// Wheel radius \[m\].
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
        let scenario: Self = toml::from_str(text).map_err(|e| {
            locate::blamed_key(text)
                .unwrap_or_else(|| Error::Scenario(e.to_string().trim_end().to_string()))
        })?;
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
            if let Some(lateral) = track.lateral() {
                lateral
                    .check(&mut checker)
                    .map_err(|e| e.within("[track.lateral]"))?;
            }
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
        self.radiation
            .check(&mut checker)
            .map_err(|e| e.within("[radiation]"))?;
        self.contact_filter
            .check(&mut checker)
            .map_err(|e| e.within("[contact_filter]"))?;
        self.noise
            .check(&mut checker)
            .map_err(|e| e.within("[noise]"))?;
        if let Some(cnossos) = &self.cnossos {
            cnossos
                .check(&mut checker)
                .map_err(|e| e.within("[cnossos]"))?;
        }
        for (i, spec) in self.defect.iter().enumerate() {
            spec.check(&mut checker, self.wheel_radius_or_default())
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

    /// The wheel radius \[m\]: `[wheel] radius_m`, or the paper's 0.46 m without a `[wheel]`.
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
    /// The same case under another static load \[N\].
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
        simulate(&self.system, &self.trajectory, speed, &self.options).map_err(naming_the_run)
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

/// An error of a case's run named after the scenario's keys (`[simulation] time_step_us` for
/// a step beyond the stability limit).
pub(crate) fn naming_the_run(error: Error) -> Error {
    simulation::naming_the_step(ranges::keyed("[simulation]", ranges::keyed("", error)))
}

#[cfg(test)]
mod tests;
