//! Integrating eq. (8) over wheel revolutions with RK4 at a constant step (section 4.1).
//!
//! The run starts at the exact static equilibrium with the first defect about to arrive
//! (t = 0), steps through one revolution T = 2πr/V, and repeats for further revolutions if
//! asked. The output grid is uniform, h = T/N; a step that would straddle a point where the
//! input x₀ has a kink (the ends and middle of a flat) is split there, so that the method keeps
//! its fourth order.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::geometry::WheelTrajectory;
use crate::interaction::revolution::{revolution_count, with_shape, Grid};
use crate::interaction::settle::SettleBound;
use crate::interaction::tail::SettledTail;
use crate::interaction::work::check_limit;
use crate::interaction::CoupledSystem;
use crate::interaction::ImpactSummary;
use crate::interaction::TimeHistory;
use crate::interaction::{
    automatic_time_step, fft_friendly_count, stability_limit, WorkEstimate, DEFAULT_MAX_STEPS,
};
use crate::units::{require_positive, Unit};

/// How many revolutions to integrate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Revolutions {
    /// Exactly this many; the last is reported.
    Count(usize),
    /// Until the state at the end of a revolution matches its start within a relative
    /// tolerance of the response's range, at most `max` revolutions.
    UntilPeriodic {
        /// Relative change of the state over a revolution that counts as periodic.
        tolerance: f64,
        /// Most revolutions to try before giving up with
        /// [`Error::NotPeriodic`](crate::Error::NotPeriodic).
        max: usize,
    },
}

/// Options of a time-domain run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationOptions {
    /// Integration step \[s\]; `None` for the automatic choice
    /// ([`automatic_time_step`](crate::interaction::automatic_time_step)).
    pub time_step: Option<f64>,
    /// Revolutions to integrate.
    pub revolutions: Revolutions,
    /// Keep the time history (otherwise only the summary is built).
    pub record_history: bool,
    /// Without a history and for a single revolution, stop once the response has died away
    /// after the last defect (see `interaction::settle`); the summary is unchanged.
    pub stop_when_settled: bool,
    /// With a history and for a single revolution, stop once the response has died down to
    /// a linear free decay after the last defect, and give the rest of the revolution's
    /// contact force in closed form ([`ImpactResponse::tail`]): the history then ends where
    /// the tail starts. For the spectra of a sweep, which need no more than the force and x₀:
    /// the history holds its time, contact force and x₀, and its other columns are empty.
    #[serde(default)]
    pub closed_form_tail: bool,
    /// With `closed_form_tail` and the automatic step, step through the free decay after the
    /// last defect at the largest multiple of the step within the peak-force rule
    /// ([`STEP_PER_INVERSE_OMEGA`](crate::interaction::STEP_PER_INVERSE_OMEGA)), while the
    /// force stays above [`LONG_STEP_FORCE_FLOOR`](crate::interaction::LONG_STEP_FORCE_FLOOR)
    /// of W; the force at the steps passed over is the cubic interpolant of the long step's
    /// ends, so the history keeps its grid.
    #[serde(default)]
    pub long_decay_steps: bool,
    /// Largest automatic step \[s\]: the spectra of a history resolve frequencies up to half
    /// its sampling rate, so a run whose spectra are wanted up to f needs h ≤ 1/(2f) however
    /// soft the system. `None`: the automatic step alone. A user step is not changed.
    pub max_automatic_step: Option<f64>,
    /// Most RK4 steps of a run, over all its revolutions (for
    /// [`Revolutions::UntilPeriodic`], over the most it may take); a run that would take
    /// more is refused before it starts with
    /// [`Error::TooMuchWork`](crate::Error::TooMuchWork). Default
    /// [`DEFAULT_MAX_STEPS`](crate::interaction::DEFAULT_MAX_STEPS).
    pub max_steps: u64,
}

impl Default for SimulationOptions {
    /// One revolution, automatic step, with history.
    fn default() -> Self {
        SimulationOptions {
            time_step: None,
            revolutions: Revolutions::Count(1),
            record_history: true,
            stop_when_settled: false,
            closed_form_tail: false,
            long_decay_steps: false,
            max_automatic_step: None,
            max_steps: DEFAULT_MAX_STEPS,
        }
    }
}

impl SimulationOptions {
    /// Options for a sweep: summary only, stopping when settled.
    pub fn summary_only() -> Self {
        SimulationOptions {
            record_history: false,
            stop_when_settled: true,
            ..Self::default()
        }
    }

    /// These options for a run whose history is only for its spectra, as a sweep runs it:
    /// one revolution recorded up to its settled tail
    /// ([`closed_form_tail`](SimulationOptions::closed_form_tail)), with long steps through
    /// the decay ([`long_decay_steps`](SimulationOptions::long_decay_steps)).
    pub fn for_spectra(self) -> Self {
        SimulationOptions {
            record_history: true,
            stop_when_settled: false,
            closed_form_tail: true,
            long_decay_steps: true,
            ..self
        }
    }
}

/// The outcome of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct ImpactResponse {
    /// Summary of the last revolution.
    pub summary: ImpactSummary,
    /// Time history of the last revolution, if recorded.
    pub history: Option<TimeHistory>,
    /// The step used \[s\].
    pub time_step: f64,
    /// Revolutions integrated.
    pub revolutions: usize,
    /// Relative change of the state over the last revolution (see [`Revolutions`]): the
    /// largest change of a state from the revolution's start to its end over that state's
    /// range of motion during it. None for a single revolution, which has no range tracked
    /// (so that a response equals its copy: a NaN would not).
    pub periodic_change: Option<f64>,
    /// RK4 steps taken in all.
    pub steps: usize,
    /// The closed-form rest of the revolution's contact force after the recorded history,
    /// with [`SimulationOptions::closed_form_tail`] once the response has settled; the
    /// history's x₀ is zero from there on.
    pub tail: Option<SettledTail>,
}

/// A coupled system prepared for runs at any speed and over any defects.
///
/// What does not depend on the speed or the defects (the automatic step, the stability limit
/// at the static load, the modal bound of `interaction::settle`) is computed once,
/// so that a sweep pays for it once.
#[derive(Debug, Clone)]
pub struct Simulator {
    pub(super) system: CoupledSystem,
    pub(super) options: SimulationOptions,
    target_step: f64,
    /// The automatic step before any cap \[s\], when the step is automatic.
    automatic_step: Option<f64>,
    pub(super) equilibrium: Vec<f64>,
    pub(super) settle: Option<SettleBound>,
}

impl Simulator {
    /// Prepares a system for runs with the given options.
    ///
    /// # Errors
    /// A non-positive step, or one beyond the stability limit at the static load; a system
    /// whose eigenvalues cannot be computed; a `max_steps` of 0 or beyond
    /// [`MAX_STEPS_CEILING`](crate::interaction::MAX_STEPS_CEILING).
    pub fn new(system: CoupledSystem, options: SimulationOptions) -> Result<Self> {
        check_limit(options.max_steps)?;
        let automatic_step = match options.time_step {
            Some(step) => {
                require_positive("time_step", step, Unit::S)?;
                stability_limit(&system, system.static_load)?.check(step)?;
                None
            }
            None => Some(automatic_time_step(&system)?),
        };
        let target_step = capped(
            options.time_step,
            automatic_step,
            options.max_automatic_step,
        );
        let equilibrium = system.static_state()?;
        let settle = ((options.stop_when_settled && !options.record_history)
            || (options.closed_form_tail && options.record_history))
            .then(|| SettleBound::new(&system, &equilibrium))
            .flatten();
        Ok(Simulator {
            system,
            options,
            target_step,
            automatic_step,
            equilibrium,
            settle,
        })
    }

    /// The work of a run whose revolution lasts `period` \[s\]; with the automatic step, a
    /// revolution takes the next [FFT-friendly](crate::interaction::fft_friendly_count) count
    /// of steps.
    pub fn work(&self, period: f64) -> WorkEstimate {
        let mut work = WorkEstimate::new(
            period,
            self.target_step,
            revolution_count(&self.options.revolutions),
            self.system.state_len(),
            self.options.record_history,
        );
        if self.options.time_step.is_none() {
            work.steps_per_revolution = fft_friendly_count(work.steps_per_revolution);
        }
        work
    }

    /// The step asked of a run \[s\]: the user's, or the automatic step with its cap. A run
    /// divides its revolution into whole steps no longer than this.
    pub fn target_step(&self) -> f64 {
        self.target_step
    }

    /// This simulator with its automatic step capped at `cap` \[s\] instead, everything else
    /// as prepared; `None` for a simulator with a user step.
    pub fn with_automatic_cap(&self, cap: f64) -> Option<Simulator> {
        self.automatic_step?;
        let options = SimulationOptions {
            max_automatic_step: Some(cap),
            ..self.options.clone()
        };
        Some(Simulator {
            target_step: capped(None, self.automatic_step, Some(cap)),
            options,
            ..self.clone()
        })
    }

    /// The system being run.
    pub fn system(&self) -> &CoupledSystem {
        &self.system
    }

    /// Runs the wheel over its defects at a speed [m/s].
    ///
    /// # Errors
    /// A non-positive speed; more steps than [`SimulationOptions::max_steps`] (checked before
    /// anything is allocated); a user step beyond the stability limit at the run's peak force;
    /// divergence; no periodic state within the allowed revolutions.
    pub fn run(&self, trajectory: &WheelTrajectory, speed: f64) -> Result<ImpactResponse> {
        self.run_above(trajectory, speed, f64::NEG_INFINITY)?
            .ok_or_else(|| Error::Numerical("a run without a force floor was abandoned".into()))
    }

    /// As [`Simulator::run`], for a run that is wanted only while the contact force stays at
    /// or above `floor` \[N\]: `None` once it falls below, at a step (the run is abandoned
    /// there) or between steps (the summary's minimum, located by cubic interpolation).
    ///
    /// # Errors
    /// As for [`Simulator::run`].
    pub fn run_above(
        &self,
        trajectory: &WheelTrajectory,
        speed: f64,
        floor: f64,
    ) -> Result<Option<ImpactResponse>> {
        let grid = self.grid(trajectory, speed)?;
        let Some(response) = with_shape(self, trajectory, grid, floor)? else {
            return Ok(None);
        };
        if response.summary.min_force < floor {
            return Ok(None);
        }
        self.checked(response, grid).map(Some)
    }

    /// Whether a run at a speed [m/s] is within [`SimulationOptions::max_steps`], without
    /// running it.
    ///
    /// # Errors
    /// A non-positive speed; more steps than [`SimulationOptions::max_steps`], as
    /// [`Simulator::run`] would report them.
    pub fn check_work(&self, trajectory: &WheelTrajectory, speed: f64) -> Result<()> {
        self.grid(trajectory, speed).map(|_| ())
    }

    /// The grid of a run at a speed [m/s].
    ///
    /// # Errors
    /// A non-positive speed; more steps than [`SimulationOptions::max_steps`].
    fn grid(&self, trajectory: &WheelTrajectory, speed: f64) -> Result<Grid> {
        require_positive("speed", speed, Unit::M_PER_S)?;
        let period = trajectory.circumference() / speed;
        let steps_per_revolution = self.work(period).within(
            self.options.max_steps,
            speed,
            self.target_step,
            self.options.time_step.is_none(),
        )?;
        Ok(Grid {
            speed,
            step: period / steps_per_revolution as f64,
            steps_per_revolution,
        })
    }

    /// A response whose user step was stable at its peak force.
    ///
    /// # Errors
    /// A user step beyond the stability limit at the run's peak force.
    fn checked(&self, response: ImpactResponse, grid: Grid) -> Result<ImpactResponse> {
        if self.options.time_step.is_some() {
            let peak = response.summary.peak_force.max(self.system.static_load);
            stability_limit(&self.system, peak)?.check(grid.step)?;
        }
        Ok(response)
    }
}

/// The step a run asks for \[s\]: the user's, else the automatic step within its cap.
fn capped(user: Option<f64>, automatic: Option<f64>, cap: Option<f64>) -> f64 {
    let automatic = automatic.unwrap_or(f64::INFINITY);
    user.unwrap_or_else(|| cap.map_or(automatic, |cap| automatic.min(cap)))
}

/// Runs the wheel over its defects at a speed [m/s]: [`Simulator::new`] then
/// [`Simulator::run`].
///
/// # Errors
/// As for those two.
pub fn simulate(
    system: &CoupledSystem,
    trajectory: &WheelTrajectory,
    speed: f64,
    options: &SimulationOptions,
) -> Result<ImpactResponse> {
    Simulator::new(system.clone(), options.clone())?.run(trajectory, speed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::HertzContact;
    use crate::geometry::{Defect, ParabolicFlat};
    use crate::track::RationalReceptance;
    use crate::wheel::LumpedWheel;

    fn reference_simulator(max_steps: u64) -> Simulator {
        let system = CoupledSystem::new(
            LumpedWheel::two_mass(),
            RationalReceptance::wu_thompson_2002().state_space(),
            HertzContact::default(),
            100e3,
        )
        .unwrap();
        let options = SimulationOptions {
            revolutions: Revolutions::Count(2),
            record_history: false,
            max_steps,
            ..SimulationOptions::default()
        };
        Simulator::new(system, options).unwrap()
    }

    /// The reference 2 mm rounded flat of 121 mm on a wheel of 0.46 m radius.
    fn reference_flat() -> WheelTrajectory {
        let flat = ParabolicFlat::rounded_flat(2e-3, 0.121, 0.46).unwrap();
        WheelTrajectory::single(Defect::RoundedFlat(flat), 0.46).unwrap()
    }

    /// A run above a floor is the run itself, or nothing once the force goes below the floor,
    /// whether at a step or between steps.
    #[test]
    fn a_run_above_a_floor_is_the_run_or_nothing() {
        let trajectory = reference_flat();
        let simulator = reference_simulator(DEFAULT_MAX_STEPS);
        let speed = 10.0 / 3.6;
        let whole = simulator.run(&trajectory, speed).unwrap();
        let least = whole.summary.min_force;
        // At 10 km/h the force dips to some 0.7 W without losing contact.
        assert!((50e3..90e3).contains(&least), "{least}");
        let above = simulator.run_above(&trajectory, speed, least - 1.0);
        assert_eq!(above.unwrap(), Some(whole));
        // Just above the minimum, which lies between two steps: found in the summary.
        let just = simulator.run_above(&trajectory, speed, least + 1e-6 * least);
        assert_eq!(just.unwrap(), None);
        // Well above it: abandoned at a step.
        assert_eq!(
            simulator
                .run_above(&trajectory, speed, 0.9 * 100e3)
                .unwrap(),
            None
        );
    }

    /// One revolution has no change over a revolution to report, and its response equals
    /// its copy (a NaN in it would make it unequal to itself); two report a finite change.
    #[test]
    fn a_single_revolution_reports_no_change_and_equals_its_copy() {
        let trajectory = reference_flat();
        let two = reference_simulator(DEFAULT_MAX_STEPS);
        let one = Simulator::new(
            two.system.clone(),
            SimulationOptions {
                revolutions: Revolutions::Count(1),
                ..two.options.clone()
            },
        )
        .unwrap();
        let single = one.run(&trajectory, 80.0 / 3.6).unwrap();
        assert_eq!(single.revolutions, 1);
        assert_eq!(single.periodic_change, None);
        assert_eq!(single, single.clone());
        let change = two.run(&trajectory, 80.0 / 3.6).unwrap().periodic_change;
        assert!(change.is_some_and(f64::is_finite), "{change:?}");
    }

    #[test]
    fn a_raised_max_steps_lets_a_refused_run_through() {
        let trajectory = reference_flat();
        let speed = 80.0 / 3.6;
        // Two revolutions of about 12 200 steps each (0.13 s at 10.7 µs).
        let steps = reference_simulator(1)
            .work(trajectory.circumference() / speed)
            .steps();
        assert!((20_000.0..30_000.0).contains(&steps), "{steps}");
        let error = reference_simulator(15_000)
            .run(&trajectory, speed)
            .unwrap_err();
        assert!(
            matches!(
                error,
                Error::TooMuchWork {
                    limit: 15_000,
                    revolutions: 2,
                    ..
                }
            ),
            "{error}"
        );
        let response = reference_simulator(30_000).run(&trajectory, speed).unwrap();
        assert_eq!(response.steps as f64, steps);
    }
}
