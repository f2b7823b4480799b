//! Every source at every speed and load: the time-domain runs of the defects, the rolling
//! roughness through the contact filter, and the noise model on each.

use serde::Serialize;

use super::NoiseSetup;
use crate::contact::ContactFilter;
use crate::error::{Error, Result};
use crate::noise::{BandPower, BandResponse, SoundPowerLevels};
use crate::scenario::{Case, DefectInput, RollingRoughness, Scenario};
use crate::spectrum::{level_db, Band, Reference};
use crate::study::{sweep_levels, SweepPoint};
use crate::units::{KMH, KN};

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
    /// Peak contact force \[kN\].
    pub peak_force_kn: f64,
    /// Losses of contact per revolution.
    pub loss_of_contact_count: usize,
}

/// One band of a [`NoiseOutcome`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct NoiseBand {
    /// The band.
    pub band: Band,
    /// Mean square of the input before the contact filter \[m²\]: the rolling roughness, or
    /// the defect's equivalent roughness (or x₀).
    pub roughness: f64,
    /// The same after the contact filter, as the model took it \[m²\]; for a defect the same.
    pub filtered: f64,
    /// Power, force and velocities.
    pub response: BandResponse,
}

impl NoiseBand {
    /// Input level before the filter [dB re 1 µm].
    pub fn roughness_db(&self) -> f64 {
        level_db(self.roughness, Reference::Displacement)
    }

    /// The contact filter over the band \[dB\]: 10 lg(filtered/unfiltered); 0 for a defect and
    /// where there is no input.
    pub fn contact_filter_db(&self) -> f64 {
        if self.roughness > 0.0 {
            10.0 * (self.filtered / self.roughness).log10()
        } else {
            0.0
        }
    }
}

/// One source at one speed and load: its noise per band and A-weighted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NoiseOutcome {
    /// The source's label.
    pub source: String,
    /// Speed [km/h], as asked.
    pub speed_kmh: f64,
    /// Static wheel load \[kN\], as asked.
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
    /// The sound power per band.
    pub fn powers(&self) -> Vec<BandPower> {
        self.bands.iter().map(|b| b.response.power).collect()
    }

    /// The input mean squares after the contact filter \[m²\], as the model took them.
    pub fn filtered_input(&self) -> Vec<f64> {
        self.bands.iter().map(|b| b.filtered).collect()
    }
}

/// Every source at every load \[kN\] and speed [km/h], in the order source × load × speed,
/// `progress` called once per time-domain run and once per spectrum. Defects run through
/// [`sweep`](crate::study::sweep) (in parallel), then every spectrum is computed in parallel.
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
    let runs = sweep_levels(&cases, speeds_kmh, loads_kn, &setup.bands, progress)?;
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
    crate::study::map_in_order(&points, |(source, load_kn, speed_kmh, run)| {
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
    let bands: Vec<NoiseBand> = setup
        .bands
        .iter()
        .zip(raw.into_iter().zip(filtered))
        .zip(responses)
        .map(|((&band, (roughness, filtered)), response)| NoiseBand {
            band,
            roughness,
            filtered,
            response,
        })
        .collect();
    let powers: Vec<BandPower> = bands.iter().map(|b| b.response.power).collect();
    Ok(NoiseOutcome {
        source: source.label().to_string(),
        speed_kmh,
        load_kn,
        input: input_name(setup, defect.map(|d| d.input)),
        defect,
        levels: SoundPowerLevels::a_weighted(&setup.bands, &powers),
        bands,
    })
}

/// What excited the model, in words.
fn input_name(setup: &NoiseSetup, defect: Option<DefectInput>) -> String {
    match defect {
        None => format!(
            "roughness with the {} contact filter",
            filter_name(setup.filter.filter())
        ),
        Some(DefectInput::EquivalentRoughness) => {
            "equivalent roughness (eq. 10), no contact filter".to_string()
        }
        Some(DefectInput::X0) => "x0 input, no contact filter".to_string(),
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
