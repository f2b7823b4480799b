//! The noise stage (section 6.2): each source of a scenario — its rolling roughness and its
//! defects — at each speed and load, through the noise model of [`crate::noise`] to sound
//! power per band and A-weighted levels.
//!
//! * A rolling roughness (`[roughness]`) is filtered by the contact (`[contact_filter]`) in
//!   its wavelength bands, mapped onto the frequency bands at the speed (energy-exact, see
//!   [`crate::roughness`]), and the wheel's and the rail's added as energy.
//! * A defect is run in the time domain (section 4) with the scenario's wheel, contact and
//!   track; its equivalent roughness (eq. 10) per band over one revolution excites the noise
//!   model without a contact filter, since eq. (10) already holds the contact. With
//!   [`DefectInput::X0`] the defect's own relative displacement x₀ does instead (Fig. 22).
//!
//! The band of a line spectrum is its mean square, spread over the band as the noise model
//! spreads every roughness (TWINS takes one-third-octave roughness spectra too).

use serde::Serialize;

use crate::contact::{
    lateral_contact_stiffness, ContactFilter, ContactGeometry, ContactPatch, HertzContact,
};
use crate::error::{Error, Result};
use crate::noise::{BandPower, BandResponse, NoiseModel, SoundPowerLevels};
use crate::radiation::{Medium, RailRadiationRow, Section, SleeperRadiationRow};
use crate::scenario::{
    Case, ContactFilterSpec, DefectInput, RollingRoughness, Scenario, DEFAULT_BAND_TOLERANCE,
};
use crate::spectrum::{level_db, Band, Reference};
use crate::study::{rail_radiation, sleeper_radiation, sweep, RadiationSettings, SweepPoint};
use crate::track::{ContactPoint, CoupledTrack};
use crate::units::{KMH, KN};
use crate::vibration::{WheelRadiationTable, WheelRadiator};
use crate::wheel::ModalWheel;

/// The wheel, track, radiators and contact of a scenario's noise model, prepared once for
/// every source, speed and load.
#[derive(Debug, Clone)]
pub struct NoiseSetup {
    /// The finite-element wheel's modes.
    pub wheel: ModalWheel,
    /// Its modal radiation on [`NoiseSetup::bands`].
    pub radiator: WheelRadiator,
    /// The track in three directions.
    pub track: CoupledTrack,
    /// Where the contact sits on the head.
    pub contact_point: ContactPoint,
    /// σ of the rail per band.
    pub rail_radiation: Vec<RailRadiationRow>,
    /// The rail section's perimeter [m].
    pub rail_perimeter: f64,
    /// σ of the sleeper per band.
    pub sleeper_radiation: Vec<SleeperRadiationRow>,
    /// Sleeper area radiating per metre of one rail: half a sleeper per spacing [m²/m].
    pub sleeper_area_per_length: f64,
    /// The air.
    pub medium: Medium,
    /// The bands, those of the radiation tables.
    pub bands: Vec<Band>,
    /// The contact geometry: the patch of the contact filter and the lateral stiffness.
    pub geometry: ContactGeometry,
    /// The vertical contact law, linearised at each static load.
    pub hertz: HertzContact,
    /// The contact filter of rolling roughness.
    pub filter: ContactFilterSpec,
    /// Relative accuracy of each band mean.
    pub tolerance: f64,
}

impl NoiseSetup {
    /// The setup of `scenario` for the wheel `wheel` with its radiation `table` (computed
    /// for it on `bands`, checked here) and the rail section `rail_outline` [m].
    ///
    /// # Errors
    /// A table that does not belong to the wheel; invalid `[track]`, `[track.lateral]`,
    /// `[contact]` or `[radiation]` values named by their key; a rail outline that is not a
    /// simple polygon.
    pub fn new(
        scenario: &Scenario,
        wheel: ModalWheel,
        table: &WheelRadiationTable,
        rail_outline: &[[f64; 2]],
        bands: &[Band],
    ) -> Result<NoiseSetup> {
        let settings: RadiationSettings = scenario.radiation.settings()?;
        table.check_matches(&wheel, &settings, bands)?;
        let radiator = WheelRadiator::new(table)?;
        let track_spec = scenario
            .track
            .clone()
            .unwrap_or_else(crate::scenario::TrackSpec::table_1);
        let track = track_spec.coupled_track()?;
        let radius = scenario.wheel_radius_or_default();
        let hertz = scenario
            .contact
            .hertz_contact(radius)
            .map_err(|e| e.within("[contact]"))?;
        let [length, width] = settings.sleeper;
        Ok(NoiseSetup {
            rail_radiation: rail_radiation(rail_outline, &settings, bands)?,
            rail_perimeter: Section::new(rail_outline)?.perimeter(),
            sleeper_radiation: sleeper_radiation(&settings, bands),
            sleeper_area_per_length: 0.5 * length * width / track.vertical.sleeper_spacing,
            medium: settings.medium,
            bands: bands.to_vec(),
            geometry: scenario.contact.geometry(radius),
            hertz,
            filter: scenario.contact_filter.clone(),
            tolerance: scenario
                .noise
                .band_tolerance
                .unwrap_or(DEFAULT_BAND_TOLERANCE),
            contact_point: track_spec.contact_point(),
            track,
            radiator,
            wheel,
        })
    }

    /// The setup of `scenario` with nothing but the scenario: its `[modal_wheel]` solved
    /// (the preset without one), the wheel's radiation from `[radiation] radiation_file`, else
    /// the shipped preset table when it belongs to the wheel, else computed (seconds of
    /// boundary elements); the rail outline of `rail_outline_file`, else the UIC 60's. Files
    /// are read through `read_file`. The command-line tool does the same with progress bars.
    ///
    /// # Errors
    /// Those of [`NoiseSetup::new`], of the wheel's modes and radiation, and of the files.
    pub fn of_scenario(
        scenario: &Scenario,
        read_file: crate::scenario::ReadFile,
    ) -> Result<NoiseSetup> {
        let wheel = scenario
            .modal_wheel
            .modal_wheel(scenario.wheel_radius_or_default(), read_file, &mut |_| {})
            .map_err(|e| e.within("[modal_wheel]"))?;
        let settings = scenario.radiation.settings()?;
        let bands = crate::study::radiation_bands();
        let unreadable = |key: &str, name: &str, message: String| Error::Inconsistent {
            message: format!("[radiation] {key} = \"{name}\": {message}"),
        };
        let table = match &scenario.radiation.radiation_file {
            Some(name) => {
                let text = read_file(name).map_err(|m| unreadable("radiation_file", name, m))?;
                WheelRadiationTable::from_json(&text)?
            }
            None => match WheelRadiationTable::preset_for(&wheel, &settings, &bands) {
                Some(table) => table,
                None => {
                    let rows = crate::study::wheel_radiation(&wheel, &settings, &bands, &|| {})?;
                    WheelRadiationTable::new(&wheel, &settings, rows)
                }
            },
        };
        let outline = match &scenario.radiation.rail_outline_file {
            Some(name) => {
                let text = read_file(name).map_err(|m| unreadable("rail_outline_file", name, m))?;
                crate::radiation::outline_from_csv(&text)?
            }
            None => crate::radiation::uic60_outline(),
        };
        NoiseSetup::new(scenario, wheel, &table, &outline, &bands)
    }

    /// Vertical (linearised Hertz) and lateral (Mindlin) contact stiffness at a static load
    /// W [N] [N/m].
    ///
    /// # Errors
    /// A non-positive load.
    pub fn contact_stiffness(&self, load: f64) -> Result<[f64; 2]> {
        Ok([
            self.hertz.linearised_stiffness(load)?,
            lateral_contact_stiffness(&self.geometry, load)?,
        ])
    }

    /// The noise model at a static load W [N].
    ///
    /// # Errors
    /// A non-positive load.
    pub fn model(&self, load: f64) -> Result<NoiseModel<'_>> {
        Ok(NoiseModel {
            wheel: &self.wheel,
            wheel_radiation: &self.radiator,
            track: &self.track,
            contact_point: self.contact_point,
            contact_stiffness: self.contact_stiffness(load)?,
            rail_radiation: &self.rail_radiation,
            rail_perimeter: self.rail_perimeter,
            sleeper_radiation: &self.sleeper_radiation,
            sleeper_area_per_length: self.sleeper_area_per_length,
            medium: self.medium,
        })
    }

    /// Power, force and velocities per band at load W [N] for the roughness band mean squares
    /// `roughness` [m²] on [`NoiseSetup::bands`].
    ///
    /// # Errors
    /// As [`NoiseModel::band_responses`].
    pub fn responses(&self, load: f64, roughness: &[f64]) -> Result<Vec<BandResponse>> {
        self.model(load)?
            .band_responses(&self.bands, roughness, self.tolerance)
    }

    /// The rolling roughness per frequency band at speed V [m/s] and load W [N]: band mean
    /// squares before and after the contact filter [m²].
    ///
    /// # Errors
    /// A non-positive speed or load.
    pub fn rolling_input(
        &self,
        roughness: &RollingRoughness,
        speed: f64,
        load: f64,
    ) -> Result<(Vec<f64>, Vec<f64>)> {
        let patch = ContactPatch::new(self.filter.load(load), &self.geometry)?;
        let filter = self.filter.filter();
        let mut raw = vec![0.0; self.bands.len()];
        let mut filtered = vec![0.0; self.bands.len()];
        for spectrum in &roughness.spectra {
            let add = |sum: &mut [f64], squares: Vec<f64>| {
                sum.iter_mut().zip(squares).for_each(|(s, x)| *s += x);
            };
            add(
                &mut raw,
                spectrum.frequency_mean_squares(speed, &self.bands)?,
            );
            add(
                &mut filtered,
                spectrum
                    .filtered(filter, &patch)
                    .frequency_mean_squares(speed, &self.bands)?,
            );
        }
        Ok((raw, filtered))
    }
}

/// A source of noise: a rolling roughness, or a defect run in the time domain.
#[derive(Debug, Clone, PartialEq)]
pub enum NoiseSource {
    /// `[roughness]`, with the contact filter.
    Roughness(RollingRoughness),
    /// A `[[defect]]`: its equivalent roughness (or x₀) without a filter.
    Defect(Box<Case>),
}

impl NoiseSource {
    /// The label in outputs: the roughness's, or the defect's as in `sweep.csv`.
    pub fn label(&self) -> &str {
        match self {
            NoiseSource::Roughness(r) => &r.label,
            NoiseSource::Defect(case) => &case.label,
        }
    }
}

/// The sources of `scenario`: its `[roughness]` (or each `[[roughness]]`) first (unless `[noise] include_roughness =
/// false`), then each `[[defect]]` (unless `include_defects = false`).
///
/// # Errors
/// A roughness file that cannot be read; invalid cases; no source at all.
pub fn noise_sources(
    scenario: &Scenario,
    read_file: crate::scenario::ReadFile,
) -> Result<Vec<NoiseSource>> {
    let mut sources = Vec::new();
    if scenario.noise.include_roughness.unwrap_or(true) {
        sources.extend(
            scenario
                .roughness
                .sources(read_file)?
                .into_iter()
                .map(NoiseSource::Roughness),
        );
    }
    if scenario.noise.include_defects.unwrap_or(true) && !scenario.defect.is_empty() {
        sources.extend(
            scenario
                .cases(read_file)?
                .into_iter()
                .map(|case| NoiseSource::Defect(Box::new(case))),
        );
    }
    if sources.is_empty() {
        return Err(Error::Inconsistent {
            message: "[noise]: no source: include_roughness = false and no [[defect]] \
                      (or include_defects = false)"
                .to_string(),
        });
    }
    Ok(sources)
}

/// What a defect source was run with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DefectRun {
    /// Which input excited the noise model.
    pub input: DefectInput,
    /// Peak contact force [kN].
    pub peak_force_kn: f64,
    /// Losses of contact per revolution.
    pub loss_of_contact_count: usize,
}

/// One band of a [`NoiseOutcome`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NoiseBand {
    /// The band.
    pub band: Band,
    /// Mean square of the input before the contact filter [m²]: the rolling roughness, or
    /// the defect's equivalent roughness (or x₀).
    pub roughness: f64,
    /// The contact filter over the band [dB]: 10 lg(filtered/unfiltered); 0 for a defect.
    pub contact_filter_db: f64,
    /// Power, force and velocities.
    pub response: BandResponse,
}

impl NoiseBand {
    /// Input level before the filter [dB re 1 µm].
    pub fn roughness_db(&self) -> f64 {
        level_db(self.roughness, Reference::Displacement)
    }
}

/// One source at one speed and load: its noise per band and A-weighted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NoiseOutcome {
    /// The source's label.
    pub source: String,
    /// Speed [km/h], as asked.
    pub speed_kmh: f64,
    /// Static wheel load [kN], as asked.
    pub load_kn: f64,
    /// For a defect: its run; `None` for a rolling roughness.
    pub defect: Option<DefectRun>,
    /// What excited the model, in words: the rolling roughness with its contact filter, or a
    /// defect's equivalent roughness or x₀ (never filtered: eq. 10 holds the contact).
    pub input: String,
    /// Per band.
    pub bands: Vec<NoiseBand>,
    /// A-weighted levels [dB(A) re 1 pW].
    pub levels: SoundPowerLevels,
}

impl NoiseOutcome {
    /// What excited the model ([`NoiseOutcome::input`]).
    pub fn input_name(&self) -> &str {
        &self.input
    }

    /// The sound power per band.
    pub fn powers(&self) -> Vec<BandPower> {
        self.bands.iter().map(|b| b.response.power).collect()
    }

    /// The input mean squares after the contact filter [m²], as the model took them.
    pub fn filtered_input(&self) -> Vec<f64> {
        self.bands
            .iter()
            .map(|b| b.roughness * 10f64.powf(b.contact_filter_db / 10.0))
            .collect()
    }
}

/// Every source at every load [kN] and speed [km/h], in the order source × load × speed,
/// `progress` called once per time-domain run and once per spectrum. Defects run through
/// [`sweep`] (in parallel), then every spectrum is computed in parallel.
///
/// # Errors
/// Invalid speeds or loads; a failing run; a singular interaction.
pub fn noise_sweep(
    setup: &NoiseSetup,
    sources: &[NoiseSource],
    speeds_kmh: &[f64],
    loads_kn: &[f64],
    input: DefectInput,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<NoiseOutcome>> {
    let cases: Vec<Case> = sources
        .iter()
        .filter_map(|s| match s {
            NoiseSource::Defect(case) => Some(case.as_ref().clone()),
            NoiseSource::Roughness(_) => None,
        })
        .collect();
    let runs = sweep(&cases, speeds_kmh, loads_kn, &setup.bands, progress)?;
    let mut runs = runs.into_iter();
    let mut points = Vec::new();
    for source in sources {
        for &load_kn in loads_kn {
            for &speed_kmh in speeds_kmh {
                let run = match source {
                    NoiseSource::Defect(_) => Some(runs.next().expect("one run per point")),
                    NoiseSource::Roughness(_) => None,
                };
                points.push((source, load_kn, speed_kmh, run));
            }
        }
    }
    super::map_in_order(&points, |(source, load_kn, speed_kmh, run)| {
        let outcome = noise_point(setup, source, *load_kn, *speed_kmh, run.as_ref(), input);
        progress();
        outcome
    })
}

/// How many progress calls [`noise_sweep`] makes.
pub fn noise_sweep_steps(sources: &[NoiseSource], speeds: usize, loads: usize) -> usize {
    let defects = sources
        .iter()
        .filter(|s| matches!(s, NoiseSource::Defect(_)))
        .count();
    (defects + sources.len()) * speeds * loads
}

fn noise_point(
    setup: &NoiseSetup,
    source: &NoiseSource,
    load_kn: f64,
    speed_kmh: f64,
    run: Option<&SweepPoint>,
    input: DefectInput,
) -> Result<NoiseOutcome> {
    let load = load_kn * KN;
    let (raw, filtered, defect) = match (source, run) {
        (NoiseSource::Roughness(roughness), _) => {
            let (raw, filtered) = setup.rolling_input(roughness, speed_kmh * KMH, load)?;
            (raw, filtered, None)
        }
        (NoiseSource::Defect(_), Some(run)) => {
            let squares: Vec<f64> = run
                .spectra
                .bands
                .iter()
                .map(|b| match input {
                    DefectInput::EquivalentRoughness => b.equivalent_roughness.mean_square,
                    DefectInput::X0 => b.trajectory.mean_square,
                })
                .collect();
            let defect = DefectRun {
                input,
                peak_force_kn: run.summary.peak_force / KN,
                loss_of_contact_count: run.summary.loss_of_contact_count(),
            };
            (squares.clone(), squares, Some(defect))
        }
        (NoiseSource::Defect(_), None) => unreachable!("every defect point has its run"),
    };
    let responses = setup.responses(load, &filtered)?;
    let mut outcome = outcome(
        setup,
        source.label(),
        speed_kmh,
        load_kn,
        defect,
        &raw,
        &filtered,
        responses,
    );
    outcome.input = match defect.map(|d| d.input) {
        None => format!(
            "roughness with the {} contact filter",
            filter_name(setup.filter.filter())
        ),
        Some(DefectInput::EquivalentRoughness) => {
            "equivalent roughness (eq. 10), no contact filter".to_string()
        }
        Some(DefectInput::X0) => "x0 input, no contact filter".to_string(),
    };
    Ok(outcome)
}

#[allow(clippy::too_many_arguments)]
fn outcome(
    setup: &NoiseSetup,
    source: &str,
    speed_kmh: f64,
    load_kn: f64,
    defect: Option<DefectRun>,
    raw: &[f64],
    filtered: &[f64],
    responses: Vec<BandResponse>,
) -> NoiseOutcome {
    let bands: Vec<NoiseBand> = setup
        .bands
        .iter()
        .zip(raw.iter().zip(filtered))
        .zip(responses)
        .map(|((&band, (&raw, &filtered)), response)| NoiseBand {
            band,
            roughness: raw,
            contact_filter_db: if raw > 0.0 {
                10.0 * (filtered / raw).log10()
            } else {
                0.0
            },
            response,
        })
        .collect();
    let powers: Vec<BandPower> = bands.iter().map(|b| b.response.power).collect();
    NoiseOutcome {
        source: source.to_string(),
        speed_kmh,
        load_kn,
        defect,
        input: String::new(),
        levels: SoundPowerLevels::a_weighted(&setup.bands, &powers),
        bands,
    }
}

/// A contact filter as outputs name it.
pub fn filter_name(filter: ContactFilter) -> &'static str {
    match filter {
        ContactFilter::Cnossos => "CNOSSOS-EU A3 (scaled by k a)",
        ContactFilter::Analytic => "analytic [2 J1(ka)/(ka)]^2",
        _ => "no",
    }
}

/// One row of the sensitivity to the lateral parameters the paper does not give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityRow {
    /// The source's label.
    pub source: String,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// Static wheel load [kN].
    pub load_kn: f64,
    /// `contact_offset_mm` or `lateral_pad_factor`.
    pub parameter: &'static str,
    /// Its value (mm, or the factor on the lateral pad stiffness).
    pub value: f64,
    /// A-weighted levels [dB(A) re 1 pW].
    pub levels: SoundPowerLevels,
}

/// Contact offsets of the sensitivity output [mm].
pub const SENSITIVITY_OFFSETS_MM: [f64; 5] = [0.0, 5.0, 10.0, 15.0, 20.0];

/// Factors on the lateral pad stiffness of the sensitivity output: ×0.5 … ×2, √2 apart.
pub const SENSITIVITY_PAD_FACTORS: [f64; 5] = [
    0.5,
    std::f64::consts::FRAC_1_SQRT_2,
    1.0,
    std::f64::consts::SQRT_2,
    2.0,
];

/// The outcome's levels with the contact offset over [`SENSITIVITY_OFFSETS_MM`] and the
/// lateral pad stiffness over [`SENSITIVITY_PAD_FACTORS`], the input held (a defect's
/// equivalent roughness does not depend on the lateral track: the time-domain model is
/// vertical).
///
/// # Errors
/// As [`NoiseSetup::responses`].
pub fn sensitivity(setup: &NoiseSetup, outcome: &NoiseOutcome) -> Result<Vec<SensitivityRow>> {
    let input = outcome.filtered_input();
    let load = outcome.load_kn * KN;
    let levels = |setup: &NoiseSetup| -> Result<SoundPowerLevels> {
        let powers: Vec<BandPower> = setup
            .responses(load, &input)?
            .iter()
            .map(|r| r.power)
            .collect();
        Ok(SoundPowerLevels::a_weighted(&setup.bands, &powers))
    };
    let row = |parameter, value, levels| SensitivityRow {
        source: outcome.source.clone(),
        speed_kmh: outcome.speed_kmh,
        load_kn: outcome.load_kn,
        parameter,
        value,
        levels,
    };
    let mut varied = setup.clone();
    let mut rows = Vec::new();
    for offset in SENSITIVITY_OFFSETS_MM {
        varied.contact_point.lateral_offset = offset * crate::units::MM;
        rows.push(row("contact_offset_mm", offset, levels(&varied)?));
    }
    varied.contact_point = setup.contact_point;
    for factor in SENSITIVITY_PAD_FACTORS {
        varied.track.lateral.lateral_pad_stiffness =
            factor * setup.track.lateral.lateral_pad_stiffness;
        rows.push(row("lateral_pad_factor", factor, levels(&varied)?));
    }
    Ok(rows)
}

/// The least-squares slope of levels [dB] against log₁₀ of speed [dB per decade of speed]:
/// 30 for a level rising as 30 lg V. `None` for fewer than two distinct speeds.
pub fn slope_per_decade(speeds_kmh: &[f64], levels_db: &[f64]) -> Option<f64> {
    let x: Vec<f64> = speeds_kmh.iter().map(|v| v.log10()).collect();
    let n = x.len().min(levels_db.len()) as f64;
    let mean_x = x.iter().sum::<f64>() / n;
    let mean_y = levels_db.iter().take(x.len()).sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (xi, yi) in x.iter().zip(levels_db) {
        sxy += (xi - mean_x) * (yi - mean_y);
        sxx += (xi - mean_x) * (xi - mean_x);
    }
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_level_rising_as_30_lg_v_has_a_slope_of_30() {
        let speeds = [30.0, 60.0, 120.0];
        let levels: Vec<f64> = speeds
            .iter()
            .map(|v: &f64| 90.0 + 30.0 * v.log10())
            .collect();
        let slope = slope_per_decade(&speeds, &levels).unwrap();
        assert!((slope - 30.0).abs() < 1e-12, "{slope}");
        assert_eq!(slope_per_decade(&[80.0, 80.0], &[1.0, 2.0]), None);
    }
}
