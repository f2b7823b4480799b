//! The work of a run, estimated before anything is allocated or integrated.
//!
//! A run takes ⌈T/h⌉ RK4 steps a revolution over its revolutions (with the automatic step, the
//! next [FFT-friendly](fft_friendly_count) count), each step costing in
//! proportion to the states, and holds the history of one revolution at a time (seven
//! arrays of f64). A very slow speed, a very short step or a very stiff part makes these
//! counts astronomically large; they are counted in f64, so that none overflows, and refused
//! above [`SimulationOptions::max_steps`](crate::interaction::SimulationOptions::max_steps)
//! before any of them becomes a `usize`.

use crate::error::{Allowed, Error, Result};
use crate::units::Unit;

/// Default most RK4 steps of one run (each point of a sweep alone).
///
/// 20 million steps take about 1.3 s of CPU for the reference case (8 states, about 63 ns a
/// step measured, history included) and some seconds for the largest systems, and a history
/// kept of that many steps holds 20 × 10⁶ × 56 B = 1.12 GB: as much as a run on an ordinary
/// machine should take without being asked. The reference run takes 29 400 steps, and one
/// revolution at the lowest plausible speed (1 km/h) with its automatic step about 2 million.
pub const DEFAULT_MAX_STEPS: u64 = 20_000_000;

/// Largest accepted [`SimulationOptions::max_steps`](crate::interaction::SimulationOptions::max_steps):
/// the most f64 samples one array can hold (`isize::MAX` bytes); a larger limit could not be
/// honoured by a history anyway.
pub const MAX_STEPS_CEILING: u64 = isize::MAX as u64 / 8;

/// Fewest RK4 steps of a revolution, however fast the wheel: a revolution shorter than a few
/// automatic steps (only at speeds far beyond any train's) still gets a history with a shape
/// and a spectrum with lines, at a step shortened to fit.
pub const MIN_STEPS_PER_REVOLUTION: f64 = 64.0;

/// Bytes of history a recorded step holds: seven arrays of f64.
const HISTORY_BYTES_PER_STEP: f64 = 7.0 * 8.0;

/// The work of a run, counted in f64.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkEstimate {
    /// One revolution \[s\].
    pub period: f64,
    /// RK4 steps a revolution, ⌈T/h⌉ (at least [`MIN_STEPS_PER_REVOLUTION`]).
    pub steps_per_revolution: f64,
    /// Revolutions integrated at most.
    pub revolutions: usize,
    /// States advanced at each step.
    pub states: usize,
    /// Whether a history is kept.
    pub record_history: bool,
}

impl WorkEstimate {
    /// The work of `revolutions` revolutions of `period` \[s\] at a step of `step` \[s\].
    pub fn new(
        period: f64,
        step: f64,
        revolutions: usize,
        states: usize,
        record_history: bool,
    ) -> Self {
        WorkEstimate {
            period,
            steps_per_revolution: (period / step).ceil().max(MIN_STEPS_PER_REVOLUTION),
            revolutions,
            states,
            record_history,
        }
    }

    /// RK4 steps of the whole run.
    pub fn steps(&self) -> f64 {
        self.steps_per_revolution * self.revolutions as f64
    }

    /// Bytes of the history held (one revolution at a time); 0 without a history.
    pub fn history_bytes(&self) -> f64 {
        if self.record_history {
            self.steps_per_revolution * HISTORY_BYTES_PER_STEP
        } else {
            0.0
        }
    }

    /// The steps of a revolution as a count, if the whole run is within `limit` steps.
    ///
    /// # Errors
    /// [`Error::TooMuchWork`] above the limit; `speed` [m/s], `step` \[s\] and `automatic` (the
    /// step was not the user's) say what drives it.
    pub fn within(&self, limit: u64, speed: f64, step: f64, automatic: bool) -> Result<usize> {
        let steps = self.steps();
        // A NaN count is refused as well as a large one.
        if steps.is_nan() || steps > limit as f64 {
            // The run's step is its revolution over its count, which the automatic step rounds
            // up to an FFT-friendly one; the step asked for where the count is beyond numbers.
            let run_step = self.period / self.steps_per_revolution;
            let run_step = if run_step > 0.0 && run_step.is_finite() {
                run_step
            } else {
                step
            };
            return Err(Error::TooMuchWork {
                steps,
                limit,
                speed_kmh: speed * 3.6,
                step_us: run_step * 1e6,
                automatic_step: automatic,
                revolution_ms: self.period * 1e3,
                revolutions: self.revolutions,
                states: self.states,
                history_mb: self.history_bytes() / 1e6,
            });
        }
        // Within a limit that is at most MAX_STEPS_CEILING, so the count fits.
        Ok(self.steps_per_revolution as usize)
    }
}

/// The least even count ≥ ⌊`n`⌋ with no prime factor above 7, for counts a history may hold
/// (larger or non-finite counts are returned as they are, for the limit to refuse).
///
/// The spectra of a revolution are a discrete Fourier transform of its N samples. Of an N with
/// a large prime factor, the transform (Bluestein's) and its planning cost several times that
/// of a 7-smooth N, and more than the integration itself: so a revolution at the automatic
/// step is cut into the next such count of steps (a step the user gave is kept as asked).
/// They lie within about 1 % of each other at the counts of a revolution (10⁴–10⁶), so the
/// step shrinks by about that much, and a run's error with it.
pub fn fft_friendly_count(n: f64) -> f64 {
    if !(n.is_finite() && n >= 1.0 && n <= MAX_STEPS_CEILING as f64) {
        return n;
    }
    least_even_seven_smooth(n as u64) as f64
}

/// The least 2^a 3^b 5^c 7^d ≥ `n` with a ≥ 1, found over the products of 3, 5 and 7 (each
/// times its least power of two that reaches `n`): O(log³ n) candidates, where a scan of
/// the even numbers would take the gap between smooth numbers, billions of steps near 10¹².
fn least_even_seven_smooth(n: u64) -> u64 {
    let n = u128::from(n.max(2));
    let mut best = u128::MAX;
    let mut odd_7 = 1u128;
    while odd_7 < 2 * n {
        let mut odd_5 = odd_7;
        while odd_5 < 2 * n {
            let mut odd_3 = odd_5;
            while odd_3 < 2 * n {
                let mut count = 2 * odd_3;
                while count < n {
                    count *= 2;
                }
                best = best.min(count);
                odd_3 *= 3;
            }
            odd_5 *= 5;
        }
        odd_7 *= 7;
    }
    // best ≤ the least power of two ≥ 2n, which fits as n ≤ MAX_STEPS_CEILING.
    best as u64
}

/// Checks a limit of steps: at least one, and one a history could hold.
///
/// # Errors
/// [`Error::OutOfRange`] for `max_steps`.
pub(crate) fn check_limit(limit: u64) -> Result<()> {
    if (1..=MAX_STEPS_CEILING).contains(&limit) {
        return Ok(());
    }
    Err(Error::OutOfRange {
        parameter: "max_steps".to_string(),
        value: limit as f64,
        unit: Unit::NONE,
        allowed: Allowed::Text(format!(
            "between 1 and {MAX_STEPS_CEILING} (the most samples one array can hold)"
        )),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn is_seven_smooth(mut n: u64) -> bool {
        for p in [2, 3, 5, 7] {
            while n.is_multiple_of(p) {
                n /= p;
            }
        }
        n == 1
    }

    #[test]
    fn counts_are_even_seven_smooth_and_close() {
        assert_eq!(fft_friendly_count(64.0), 64.0);
        assert_eq!(fft_friendly_count(24_307.0), 24_500.0);
        assert_eq!(fft_friendly_count(f64::INFINITY), f64::INFINITY);
        for n in (1_000..1_000_000).step_by(997) {
            let count = fft_friendly_count(n as f64);
            assert!(
                is_seven_smooth(count as u64) && (count as u64).is_multiple_of(2),
                "{n}"
            );
            // The widest gap between even 7-smooth counts in this range is 2.0 % (at the
            // smallest counts): a rounding up by more would be a wrong search.
            assert!(
                count >= n as f64 && count <= 1.021 * n as f64,
                "{n} -> {count}"
            );
        }
    }

    #[test]
    fn the_count_is_the_least_even_seven_smooth_one_up_to_the_ceiling() {
        let by_scan = |n: u64| (n.max(2)..).find(|&c| c % 2 == 0 && is_seven_smooth(c));
        for n in (1..20_000).chain((1_000_000..1_001_000).map(|n| n * 37)) {
            assert_eq!(Some(least_even_seven_smooth(n)), by_scan(n), "{n}");
        }
        // Where smooth numbers are far apart, and at the largest count allowed.
        for n in [2_340_000_000_000, MAX_STEPS_CEILING] {
            let count = least_even_seven_smooth(n);
            assert!(
                count >= n && count.is_multiple_of(2) && is_seven_smooth(count),
                "{n}"
            );
            assert!((count as f64) < 1.01 * n as f64, "{n} -> {count}");
        }
    }

    #[test]
    fn a_one_second_revolution_at_five_microseconds_is_200_000_steps() {
        let work = WorkEstimate::new(1.0, 5e-6, 1, 8, true);
        assert_eq!(work.steps(), 200_000.0);
        assert_eq!(work.history_bytes(), 200_000.0 * 56.0);
        assert_eq!(
            work.within(DEFAULT_MAX_STEPS, 1.0, 5e-6, true).unwrap(),
            200_000
        );
        let three = WorkEstimate::new(1.0, 5e-6, 3, 8, false);
        assert_eq!(three.steps(), 600_000.0);
        assert_eq!(three.history_bytes(), 0.0);
    }

    /// A refusal states the revolution as it is and the step the run would take, not the
    /// count rounded up times the step asked for (which gave 1047 ms for this 1040.5 ms).
    #[test]
    fn a_refusal_gives_the_revolution_and_the_runs_step() {
        let (period, asked) = (1.0405, 4.456e-6);
        let mut work = WorkEstimate::new(period, asked, 1, 8, true);
        work.steps_per_revolution = fft_friendly_count(work.steps_per_revolution);
        assert!(work.steps_per_revolution > (period / asked).ceil());
        let Err(Error::TooMuchWork {
            step_us,
            revolution_ms,
            ..
        }) = work.within(10_000, 2.78, asked, true)
        else {
            panic!("refused");
        };
        assert_eq!(revolution_ms, period * 1e3);
        assert_eq!(step_us, period / work.steps_per_revolution * 1e6);
        assert!(step_us < asked * 1e6);
    }

    #[test]
    fn counts_beyond_any_integer_are_refused_with_their_numbers() {
        // 1e-320 m/s: the period overflows to infinity, and the count with it.
        let period = 2.89 / 1e-320;
        let work = WorkEstimate::new(period, 5e-6, usize::MAX, 8, true);
        let error = work
            .within(DEFAULT_MAX_STEPS, 1e-320, 5e-6, true)
            .unwrap_err();
        match error {
            Error::TooMuchWork { steps, limit, .. } => {
                assert!(steps.is_infinite());
                assert_eq!(limit, DEFAULT_MAX_STEPS);
            }
            other => panic!("expected TooMuchWork, got {other}"),
        }
        let just_over = WorkEstimate::new(1.0, 5e-6, 101, 8, true);
        assert!(just_over
            .within(DEFAULT_MAX_STEPS, 1.0, 5e-6, false)
            .is_err());
        assert!(just_over.within(21_000_000, 1.0, 5e-6, false).is_ok());
    }

    #[test]
    fn a_limit_is_at_least_one_and_one_a_history_can_hold() {
        assert!(check_limit(0).is_err());
        assert!(check_limit(1).is_ok());
        assert!(check_limit(MAX_STEPS_CEILING).is_ok());
        assert!(check_limit(u64::MAX).is_err());
    }
}
