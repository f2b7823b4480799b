//! One case run at one speed: its response, the spectra of its revolution and its overall
//! levels (sections 4 and 6.1).

use crate::error::{Error, Result};
use crate::interaction::{stability_limit, ImpactResponse, LinearInteraction};
use crate::roughness::{ImpactSpectra, OverallLevels, RoughnessBand};
use crate::scenario::{naming_the_run, Case};
use crate::spectrum::Band;
use crate::study::band_step::{resolving, BandRuns};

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
        let trajectory = Some(&case.trajectory);
        let spectra = ImpactSpectra::with_tail(
            history,
            tail,
            trajectory,
            speed,
            radius,
            &interaction,
            bands,
        )?;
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
/// the automatic step is capped for their levels ([`resolving`]), and longer while the
/// contact stays firm ([`firm_step_for`](crate::study::firm_step_for)).
///
/// # Errors
/// As for [`resolving`], [`Case::run`] and [`CaseSpectra::of`].
pub fn run_case(case: &Case, speed: f64, bands: &[Band]) -> Result<CaseOutcome> {
    let case = &resolving(case, bands)?;
    let response = BandRuns::new(case, bands, case.options.clone())
        .and_then(|runs| runs.run(&case.trajectory, speed))
        .map_err(naming_the_run)?;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper;
    use crate::spectrum::third_octave_bands;

    /// The x₀ lines of a flat of eq. (4) are its Fourier series in closed form; the transform
    /// of its samples approaches them to its aliases, some (m/N)³ of a line: 1.25·10⁻⁴ at the
    /// band step's highest line (m/N = 0.05), 5·10⁻⁴ dB. The force and R_eq do not depend on
    /// which gives x₀.
    #[test]
    fn a_flats_input_lines_are_those_its_samples_approach() {
        let bands = third_octave_bands();
        for (flat, speed_kmh) in [(0, 30.0), (3, 120.0)] {
            let case = Case::reference()
                .with_defect(paper::fig13_flats()[flat].clone())
                .unwrap();
            let speed = speed_kmh / 3.6;
            let outcome = run_case(&case, speed, &bands).unwrap();
            let response = &outcome.response;
            let interaction = LinearInteraction::of_system(&outcome.case.system).unwrap();
            let sampled = ImpactSpectra::with_tail(
                response.history.as_ref().unwrap(),
                response.tail.as_ref(),
                None,
                speed,
                case.wheel_radius,
                &interaction,
                &bands,
            )
            .unwrap();
            let closed = &outcome.spectra.spectra;
            assert_ne!(closed.trajectory, sampled.trajectory, "the same path twice");
            // The lines themselves, phases too (the record's first sample is at s = 0; one
            // step's offset would turn line 200 by 0.06 rad at 120 km/h): the aliases and the
            // rounding are below 10⁻⁸ of the largest line (the mean) for the first 200.
            let largest = (closed.trajectory.lines.iter().take(200))
                .map(|a| a.norm())
                .fold(0.0, f64::max);
            for (m, (a, b)) in (closed.trajectory.lines.iter())
                .zip(&sampled.trajectory.lines)
                .enumerate()
                .take(200)
            {
                assert!(
                    (a - b).norm() < 1e-8 * largest,
                    "{speed_kmh} km/h, line {m}: {a} {b}"
                );
            }
            assert_eq!(closed.force, sampled.force);
            assert_eq!(closed.equivalent_roughness, sampled.equivalent_roughness);
            for (a, b) in outcome.spectra.bands.iter().zip(sampled.band_levels()) {
                let (a, b) = (a.trajectory_db(), b.trajectory_db());
                let close = (a - b).abs() < 5e-4 || (a == b);
                assert!(
                    close,
                    "{speed_kmh} km/h: {a} dB against {b} dB from the samples"
                );
            }
        }
    }
}
