//! The step of a run whose band levels are wanted: the band step where contact is lost, a
//! longer one while it stays firm (model.md §5).
//!
//! Where contact is lost the Hertz force f ∝ δ^{3/2} errs at order 5/2 in h, which sets the
//! band step ([`accurate_step_for`], 4.46 µs for the 10 kHz band). A run whose force stays
//! above [`FIRM_CONTACT_FLOOR`] of W keeps RK4's fourth order, and its bands meet the same
//! tolerance at [`firm_step_for`] (10.7 µs): [`BandRuns`] tries that first and falls back to
//! the band step, from the start, once the force falls below the floor.

use crate::error::{Error, Result};
use crate::geometry::WheelTrajectory;
use crate::interaction::{stability_limit, ImpactResponse, SimulationOptions, Simulator};
use crate::scenario::Case;
use crate::spectrum::Band;

/// The largest step \[s\] whose history resolves every band: 1/(2 f_upper) of the highest.
pub fn largest_step_for(bands: &[Band]) -> Option<f64> {
    highest_edge(bands).map(|upper| 0.5 / upper)
}

/// The product f_upper h of the highest band's upper edge and the step at which an automatic
/// step gives band levels to [`BAND_TOLERANCE_DB`].
///
/// The levels' error comes from where contact is lost: there the Hertz force f ∝ δ^{3/2} has
/// lines falling as ω^{−5/2}, and both RK4 across the event and the transform of its samples
/// err by O((ωh)^{5/2}) (the kinks of x₀ are exact, [`crate::spectrum::SlopeJump`]; a run
/// whose force stays well above zero takes the longer [`firm_step_for`]). By step halving over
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

/// The product f_upper h of the highest band's upper edge and the longest step at which a run
/// whose force stays at or above [`FIRM_CONTACT_FLOOR`] of W gives band levels to
/// [`BAND_TOLERANCE_DB`].
///
/// Without loss of contact the force is smooth and RK4 keeps its fourth order; its error is
/// largest in the top bands, about (ωh)⁴/120 of the response there. The paper's system takes
/// its peak-force step, 10.70 µs at 100 kN (f_upper h = 0.120 for the 10 kHz band); by step
/// halving over the 240 paper cases (`tests/step_accuracy.rs`), the 17 points that keep their
/// force above the floor have band errors of at most 0.0070 dB (2 mm rounded flat, 30 km/h,
/// 100 kN, 8 kHz band). A softer system, whose peak-force step is longer, is held to the same
/// product.
pub const FIRM_BAND_STEP_PRODUCT: f64 = 0.12;

/// The least contact force, as a fraction of the static load W, of a run that may take the
/// step of firm contact ([`firm_step_for`]).
///
/// As the force falls towards zero, f ∝ δ^{3/2} has ever larger derivatives and RK4 loses its
/// order before contact is lost. At 10.7 µs against half of it, the paper's cases that keep
/// contact have band errors of 0.012 dB where the force falls to 0.022 W (2 mm rounded flat,
/// 40 km/h, 100 kN) and 0.011 dB at 0.028 W (1 mm new flat, 20 km/h, 50 kN), over the 0.01 dB
/// tolerance; 0.0066 dB at most for those whose force stays above 0.15 W.
pub const FIRM_CONTACT_FLOOR: f64 = 0.15;

/// The largest automatic step \[s\] for band levels to [`BAND_TOLERANCE_DB`] up to the highest
/// band in a run whose force stays at or above [`FIRM_CONTACT_FLOOR`] of W:
/// [`FIRM_BAND_STEP_PRODUCT`]/f_upper.
pub fn firm_step_for(bands: &[Band]) -> Option<f64> {
    highest_edge(bands).map(|upper| FIRM_BAND_STEP_PRODUCT / upper)
}

/// A case's runs for its band levels at any speed: at the step of firm contact
/// ([`firm_step_for`]) while the force stays at or above [`FIRM_CONTACT_FLOOR`] of W, else at
/// the band step of [`resolving`].
///
/// A run that falls below the floor is abandoned there and run again from the start at the
/// band step, so its response is the band step's to the bit; the run at the firm step is
/// kept whole or not at all. A user step is always kept.
#[derive(Debug, Clone)]
pub(crate) struct BandRuns {
    /// At the step of firm contact, where it is automatic and longer than the band step.
    firm: Option<Simulator>,
    /// At the band step.
    banded: Simulator,
    /// [`FIRM_CONTACT_FLOOR`] of W \[N\].
    floor: f64,
}

impl BandRuns {
    /// Prepares a case already [`resolving`] `bands` for runs with `options`.
    ///
    /// # Errors
    /// As for [`Simulator::new`].
    pub(crate) fn new(case: &Case, bands: &[Band], options: SimulationOptions) -> Result<Self> {
        let banded = Simulator::new(case.system.clone(), options)?;
        let firm = firm_step_for(bands)
            .and_then(|cap| banded.with_automatic_cap(cap))
            .filter(|firm| firm.target_step() > banded.target_step());
        Ok(BandRuns {
            firm,
            banded,
            floor: FIRM_CONTACT_FLOOR * case.system.static_load,
        })
    }

    /// Runs the wheel over its defects at a speed [m/s].
    ///
    /// # Errors
    /// As for [`Simulator::run`].
    pub(crate) fn run(&self, trajectory: &WheelTrajectory, speed: f64) -> Result<ImpactResponse> {
        // The work allowed is that of the band step, which any run may fall back to: a run
        // too long for it is refused with its count, whether or not its contact stays firm.
        self.banded.check_work(trajectory, speed)?;
        if let Some(firm) = &self.firm {
            if let Some(response) = firm.run_above(trajectory, speed, self.floor)? {
                return Ok(response);
            }
        }
        self.banded.run(trajectory, speed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum::third_octave_bands;

    fn reference_runs(options: impl FnOnce(&mut SimulationOptions)) -> (Case, BandRuns) {
        let bands = third_octave_bands();
        let mut case = resolving(&Case::reference(), &bands).unwrap();
        options(&mut case.options);
        let runs = BandRuns::new(&case, &bands, case.options.clone()).unwrap();
        (case, runs)
    }

    /// The reference flat keeps contact at 10 km/h (force above 0.7 W), and loses it at
    /// 80 km/h: the first takes the step of firm contact, the second is the run at the band
    /// step to the bit.
    #[test]
    fn firm_contact_takes_the_longer_step_and_loss_the_band_step() {
        let (case, runs) = reference_runs(|_| {});
        let firm = runs.firm.as_ref().expect("a longer step for firm contact");
        let band_step = runs.banded.target_step();
        assert!(firm.target_step() > 2.0 * band_step);
        let slow = runs.run(&case.trajectory, 10.0 / 3.6).unwrap();
        assert!(slow.time_step > 2.0 * band_step, "{}", slow.time_step);
        assert!(slow.summary.min_force >= runs.floor);
        let fast = runs.run(&case.trajectory, 80.0 / 3.6).unwrap();
        assert!(fast.summary.loss_of_contact_count() > 0);
        let banded = runs.banded.run(&case.trajectory, 80.0 / 3.6).unwrap();
        // Not assert_eq: a history's difference would print tens of thousands of samples.
        assert!(
            fast == banded,
            "the run that lost contact is not the band step's"
        );
    }

    #[test]
    fn a_user_step_is_kept() {
        let (case, runs) = reference_runs(|options| options.time_step = Some(4e-6));
        assert!(runs.firm.is_none());
        let response = runs.run(&case.trajectory, 10.0 / 3.6).unwrap();
        assert!(response.time_step <= 4e-6);
    }

    /// At 10 km/h the firm step would take some 98 000 steps and the band step some 235 000:
    /// a limit between them refuses the run with the band step's count, though contact stays
    /// firm, since any run may fall back to it.
    #[test]
    fn the_work_allowed_is_the_band_steps() {
        let (case, runs) = reference_runs(|options| options.max_steps = 150_000);
        let error = runs.run(&case.trajectory, 10.0 / 3.6).unwrap_err();
        let Error::TooMuchWork { steps, step_us, .. } = error else {
            panic!("{error}");
        };
        assert!(steps > 200_000.0, "{steps} steps");
        // The band step, shortened by the revolution's FFT-friendly count (by under 1 %).
        let band_us = runs.banded.target_step() * 1e6;
        assert!(
            (0.99 * band_us..=band_us).contains(&step_us),
            "{step_us} µs"
        );
    }
}
