//! One case run at one speed: its response, the spectra of its revolution and its overall
//! levels (sections 4 and 6.1).

use crate::error::{Error, Result};
use crate::interaction::{stability_limit, ImpactResponse, LinearInteraction};
use crate::roughness::{ImpactSpectra, OverallLevels, RoughnessBand};
use crate::scenario::Case;
use crate::spectrum::Band;

/// The band range of the overall levels \[Hz\]: section 6.1 compares 20–5000 Hz.
pub const OVERALL_BAND_RANGE_HZ: [f64; 2] = [20.0, 5000.0];

/// The spectra of one case over one revolution.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseSpectra {
    /// The line spectra of force, input x₀ and equivalent roughness.
    pub spectra: ImpactSpectra,
    /// Their one-third-octave levels in the bands asked for.
    pub bands: Vec<RoughnessBand>,
    /// Overall levels over the bands within [`OVERALL_BAND_RANGE_HZ`].
    pub overall: OverallLevels,
}

impl CaseSpectra {
    /// The spectra of a response with its time history at speed V [m/s], R_eq through the
    /// case's own receptances (eq. 10).
    ///
    /// # Errors
    /// A response without a history; a band the history's step does not resolve.
    pub fn of(case: &Case, speed: f64, response: &ImpactResponse, bands: &[Band]) -> Result<Self> {
        let history = response
            .history
            .as_ref()
            .ok_or_else(|| Error::Inconsistent {
                message: "the spectra need the time history of the run".to_string(),
            })?;
        let interaction = LinearInteraction::of_system(&case.system)?;
        let tail = response.tail.as_ref();
        let radius = case.wheel_radius;
        let spectra = ImpactSpectra::with_tail(history, tail, speed, radius, &interaction, bands)?;
        let bands = spectra.band_levels();
        let in_range: Vec<RoughnessBand> = bands
            .iter()
            .copied()
            .filter(|b| {
                b.band.nominal >= OVERALL_BAND_RANGE_HZ[0]
                    && b.band.nominal <= OVERALL_BAND_RANGE_HZ[1]
            })
            .collect();
        Ok(CaseSpectra {
            overall: OverallLevels::of(&in_range),
            spectra,
            bands,
        })
    }
}

/// A case and what came out of running it at one speed.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseOutcome {
    /// The case that was run (at the load it was run with).
    pub case: Case,
    /// Its speed V [m/s].
    pub speed: f64,
    /// The response of the last revolution.
    pub response: ImpactResponse,
    /// The RK4 stability limit with the contact linearised at the peak force \[s\].
    pub stability_limit: f64,
    /// The spectra of the revolution.
    pub spectra: CaseSpectra,
}

/// Runs a case at a speed [m/s] with its own options and computes its spectra in `bands`;
/// the automatic step is capped for their levels ([`resolving`]).
///
/// # Errors
/// As for [`resolving`], [`Case::run`] and [`CaseSpectra::of`].
pub fn run_case(case: &Case, speed: f64, bands: &[Band]) -> Result<CaseOutcome> {
    let case = &resolving(case, bands)?;
    let response = case.run(speed)?;
    let peak = response.summary.peak_force.max(case.system.static_load);
    let stability_limit = stability_limit(&case.system, peak)?.limit;
    let spectra = CaseSpectra::of(case, speed, &response, bands)?;
    Ok(CaseOutcome {
        case: case.clone(),
        speed,
        response,
        stability_limit,
        spectra,
    })
}

/// Runs every case at its scenario speed (in parallel with the `parallel` feature), in order.
///
/// # Errors
/// A case without a speed (`speed_kmh` missing); the first failing case.
pub fn run_cases(cases: &[Case], bands: &[Band]) -> Result<Vec<CaseOutcome>> {
    let one = |case: &Case| {
        let speed = case.speed.ok_or_else(|| Error::Inconsistent {
            message: "speed_kmh is required to run a scenario's cases".to_string(),
        })?;
        run_case(case, speed, bands)
    };
    super::map_in_order(cases, one)
}

/// The largest step \[s\] whose history resolves every band: 1/(2 f_upper) of the highest.
pub fn largest_step_for(bands: &[Band]) -> Option<f64> {
    highest_edge(bands).map(|upper| 0.5 / upper)
}

/// The product f_upper h of the highest band's upper edge and the step at which an automatic
/// step gives band levels to [`BAND_TOLERANCE_DB`].
///
/// The levels' error comes from where contact is lost: there the Hertz force f ∝ δ^{3/2} has
/// lines falling as ω^{−5/2}, and both RK4 across the event and the transform of its samples
/// err by O((ωh)^{5/2}) (the kinks of x₀ are exact, [`crate::spectrum::SlopeJump`]; without
/// loss of contact the error at the automatic step is below 1e-4 dB). By step halving over
/// the 240 paper cases (Fig. 13's flats, 10–200 km/h, 25–100 kN; `tests/step_accuracy.rs`),
/// the worst band error is 0.013 dB at f_upper h = 0.058 (the 10 kHz band, 5.2 µs), so at 0.05
/// it is 0.013 × (0.05/0.058)^{5/2} ≈ 0.009 dB.
pub const BAND_STEP_PRODUCT: f64 = 0.05;

/// The tolerance of the band levels of a run at the automatic step \[dB\].
pub const BAND_TOLERANCE_DB: f64 = 0.01;

/// The largest automatic step \[s\] for band levels to [`BAND_TOLERANCE_DB`] up to the highest
/// band: [`BAND_STEP_PRODUCT`]/f_upper.
pub fn accurate_step_for(bands: &[Band]) -> Option<f64> {
    highest_edge(bands).map(|upper| BAND_STEP_PRODUCT / upper)
}

fn highest_edge(bands: &[Band]) -> Option<f64> {
    let upper = bands.iter().map(|b| b.upper).fold(0.0, f64::max);
    (upper > 0.0).then_some(upper)
}

/// The case with its automatic step capped so that its history resolves `bands`, with their
/// levels to [`BAND_TOLERANCE_DB`] ([`accurate_step_for`]); a step the user gave must resolve
/// them ([`largest_step_for`]), and is otherwise kept.
///
/// # Errors
/// [`Error::TimeStepTooCoarseForBands`] for a stable user step too coarse for them; a system
/// whose eigenvalues cannot be computed.
pub fn resolving(case: &Case, bands: &[Band]) -> Result<Case> {
    let Some(largest) = largest_step_for(bands) else {
        return Ok(case.clone());
    };
    if let Some(step) = case.options.time_step {
        // The run divides a revolution into whole steps no longer than the one asked for. An
        // unstable step is the run's to refuse, with the stability limit: that is the first
        // thing to fix.
        let stable = stability_limit(&case.system, case.system.static_load)?.limit;
        if step > largest && step <= stable {
            let band = bands.iter().max_by(|a, b| a.upper.total_cmp(&b.upper));
            let band = band.expect("bands are not empty when a largest step exists");
            return Err(Error::TimeStepTooCoarseForBands {
                // Rounded to a billionth of a µs: the number as the user typed it, not its
                // binary round trip through seconds.
                time_step_us: (step * 1e15).round() / 1e9,
                band_hz: band.nominal,
                upper_edge_hz: band.upper,
                largest_step_us: largest * 1e6,
            });
        }
    }
    let mut case = case.clone();
    case.options.max_automatic_step = accurate_step_for(bands);
    Ok(case)
}
