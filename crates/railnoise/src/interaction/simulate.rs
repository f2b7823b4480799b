//! Integrating eq. (8) over wheel revolutions with RK4 at a constant step (section 4.1).
//!
//! The run starts at the exact static equilibrium with the first defect about to arrive
//! (t = 0), steps through one revolution T = 2πr/V, and repeats for further revolutions if
//! asked. The output grid is uniform, h = T/N; a step that would straddle a point where the
//! input x₀ has a kink (the ends and middle of a flat) is split there, so that the method keeps
//! its fourth order.

use serde::{Deserialize, Serialize};

use crate::contact::ContactLaw;
use crate::error::{Error, Result};
use crate::geometry::WheelTrajectory;
use crate::interaction::kernel::{
    ContactState, Dynamic, Fixed, HertzLaw, Kernel, Law, LinearLaw, Shape,
};
use crate::interaction::monitor::{ContactSample, ImpactMonitor};
use crate::interaction::settle::SettleBound;
use crate::interaction::tail::SettledTail;
use crate::interaction::work::check_limit;
use crate::interaction::CoupledSystem;
use crate::interaction::ImpactSummary;
use crate::interaction::{
    automatic_time_step, fft_friendly_count, stability_limit, WorkEstimate, DEFAULT_MAX_STEPS,
};
use crate::interaction::{InputKink, TimeHistory};
use crate::units::{require_positive, Unit};

/// Steps between two checks of whether the response has settled.
const SETTLE_CHECK_INTERVAL: usize = 64;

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
        /// Most revolutions to try before giving up with [`Error::NotPeriodic`].
        max: usize,
    },
}

/// Options of a time-domain run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationOptions {
    /// Integration step [s]; `None` for the automatic choice
    /// ([`automatic_time_step`](crate::interaction::automatic_time_step)).
    pub time_step: Option<f64>,
    /// Revolutions to integrate.
    pub revolutions: Revolutions,
    /// Keep the time history (otherwise only the summary is built).
    pub record_history: bool,
    /// Without a history and for a single revolution, stop once the response has died away
    /// after the last defect (see [`crate::interaction::settle`]); the summary is unchanged.
    pub stop_when_settled: bool,
    /// With a history and for a single revolution, stop once the response has died down to
    /// a linear free decay after the last defect, and give the rest of the revolution's
    /// contact force in closed form ([`ImpactResponse::tail`]): the history then ends where
    /// the tail starts. For the spectra of a sweep, which need no more than the force and x₀.
    #[serde(default)]
    pub closed_form_tail: bool,
    /// Largest automatic step [s]: the spectra of a history resolve frequencies up to half
    /// its sampling rate, so a run whose spectra are wanted up to f needs h ≤ 1/(2f) however
    /// soft the system. `None`: the automatic step alone. A user step is not changed.
    pub max_automatic_step: Option<f64>,
    /// Most RK4 steps of a run, over all its revolutions (for
    /// [`Revolutions::UntilPeriodic`], over the most it may take); a run that would take
    /// more is refused before it starts with [`Error::TooMuchWork`]. Default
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
}

/// The outcome of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct ImpactResponse {
    /// Summary of the last revolution.
    pub summary: ImpactSummary,
    /// Time history of the last revolution, if recorded.
    pub history: Option<TimeHistory>,
    /// The step used [s].
    pub time_step: f64,
    /// Revolutions integrated.
    pub revolutions: usize,
    /// Relative change of the state over the last revolution (see [`Revolutions`]): the
    /// largest change of a state from the revolution's start to its end over that state's
    /// range of motion during it. NaN for a single revolution.
    pub periodic_change: f64,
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
/// at the static load, the modal bound of [`crate::interaction::settle`]) is computed once,
/// so that a sweep pays for it once.
#[derive(Debug, Clone)]
pub struct Simulator {
    system: CoupledSystem,
    options: SimulationOptions,
    target_step: f64,
    equilibrium: Vec<f64>,
    settle: Option<SettleBound>,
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
        let target_step = match options.time_step {
            Some(step) => {
                require_positive("time_step", step, Unit::S)?;
                stability_limit(&system, system.static_load)?.check(step)?;
                step
            }
            None => {
                let automatic = automatic_time_step(&system)?;
                options
                    .max_automatic_step
                    .map_or(automatic, |cap| automatic.min(cap))
            }
        };
        let equilibrium = system.static_state()?;
        let settle = ((options.stop_when_settled && !options.record_history)
            || (options.closed_form_tail && options.record_history))
            .then(|| SettleBound::new(&system, &equilibrium))
            .flatten();
        Ok(Simulator {
            system,
            options,
            target_step,
            equilibrium,
            settle,
        })
    }

    /// The work of a run whose revolution lasts `period` [s]; with the automatic step, a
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
        require_positive("speed", speed, Unit::M_PER_S)?;
        let period = trajectory.circumference() / speed;
        let steps_per_revolution = self.work(period).within(
            self.options.max_steps,
            speed,
            self.target_step,
            self.options.time_step.is_none(),
        )?;
        let grid = Grid {
            speed,
            step: period / steps_per_revolution as f64,
            steps_per_revolution,
        };
        let response = with_shape(self, trajectory, grid)?;
        if self.options.time_step.is_some() {
            let peak = response.summary.peak_force.max(self.system.static_load);
            stability_limit(&self.system, peak)?.check(grid.step)?;
        }
        Ok(response)
    }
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

/// Runs with the kernel specialised to the system's sizes where one is compiled in, for the
/// Hertz law; the linear contact spring (a check of the frequency-domain model) runs with
/// run-time sizes.
fn with_shape(
    simulator: &Simulator,
    trajectory: &WheelTrajectory,
    grid: Grid,
) -> Result<ImpactResponse> {
    let system = &simulator.system;
    let dynamic = Dynamic {
        masses: system.mass_count(),
        order: system.track.order(),
    };
    let hertz = match system.contact {
        ContactLaw::Hertz(hertz) => HertzLaw {
            constant: hertz.constant,
        },
        ContactLaw::Linear { stiffness } => {
            let law = LinearLaw { stiffness };
            return Run::new(simulator, trajectory, grid, dynamic, law).revolutions();
        }
    };
    macro_rules! shapes {
        ($(($m:literal, $t:literal)),*) => {
            match (system.mass_count(), system.track.order()) {
                $(($m, $t) => Run::new(simulator, trajectory, grid, Fixed::<$m, $t, { 2 * $m + $t }>, hertz).revolutions(),)*
                _ => Run::new(simulator, trajectory, grid, dynamic, hertz).revolutions(),
            }
        };
    }
    shapes!(
        (2, 4),
        (3, 4),
        (1, 4),
        (2, 6),
        (2, 8),
        (2, 10),
        (3, 6),
        (3, 8),
        (3, 10)
    )
}

/// The uniform output grid of a run.
#[derive(Debug, Clone, Copy)]
struct Grid {
    speed: f64,
    step: f64,
    steps_per_revolution: usize,
}

/// The state of one run.
struct Run<'a, S: Shape, L: Law> {
    kernel: Kernel<S, L>,
    simulator: &'a Simulator,
    trajectory: &'a WheelTrajectory,
    grid: Grid,
    /// Rolled distances of the input's kinks within a revolution, sorted.
    breakpoints: Vec<f64>,
    steps: usize,
}

/// What one revolution produced.
struct Revolution<S: Shape> {
    summary: ImpactSummary,
    history: Option<TimeHistory>,
    /// Largest deviation of each state from equilibrium during the revolution.
    range: S::State,
    /// The closed-form rest of the revolution, if the run stopped for it.
    tail: Option<SettledTail>,
}

impl<'a, S: Shape, L: Law> Run<'a, S, L> {
    fn new(
        simulator: &'a Simulator,
        trajectory: &'a WheelTrajectory,
        grid: Grid,
        shape: S,
        law: L,
    ) -> Self {
        Run {
            kernel: Kernel::new(&simulator.system, shape, law),
            simulator,
            trajectory,
            grid,
            breakpoints: trajectory.breakpoints(),
            steps: 0,
        }
    }

    fn revolutions(mut self) -> Result<ImpactResponse> {
        let options = &self.simulator.options;
        let count = revolution_count(&options.revolutions);
        let tolerance = match options.revolutions {
            Revolutions::Count(_) => None,
            Revolutions::UntilPeriodic { tolerance, .. } => Some(tolerance),
        };
        // A defect that wraps round to the end of the revolution leaves no quiet end to stop in.
        let settle = if count == 1 && self.trajectory.quiet_after_defects() {
            self.simulator.settle.as_ref()
        } else {
            None
        };
        // The change over a revolution needs the range of each state; a single revolution
        // does without (and reports NaN).
        let track_range = tolerance.is_some() || count > 1;
        let mut y = self.kernel.state_from(&self.simulator.equilibrium);
        for revolution in 0..count {
            let last = revolution + 1 == count;
            let record = options.record_history && (last || tolerance.is_some());
            let start = y;
            let outcome = self.revolution(&mut y, record, track_range, settle)?;
            let tail = outcome.tail;
            let change = relative_change(
                start.as_ref(),
                y.as_ref(),
                outcome.range.as_ref(),
                self.kernel.len(),
            );
            let periodic = tolerance.is_some_and(|tol| revolution > 0 && change <= tol);
            if let (Some(tol), true, false) = (tolerance, last, periodic) {
                return Err(Error::NotPeriodic {
                    revolutions: count,
                    change,
                    tolerance: tol,
                });
            }
            if last || periodic {
                return Ok(ImpactResponse {
                    summary: outcome.summary,
                    history: outcome.history,
                    time_step: self.grid.step,
                    revolutions: revolution + 1,
                    periodic_change: if track_range { change } else { f64::NAN },
                    steps: self.steps,
                    tail,
                });
            }
        }
        unreachable!("the loop returns on its last revolution")
    }

    /// Integrates one revolution from y (updated in place).
    fn revolution(
        &mut self,
        y: &mut S::State,
        record: bool,
        track_range: bool,
        settle: Option<&SettleBound>,
    ) -> Result<Revolution<S>> {
        let n = self.grid.steps_per_revolution;
        let h = self.grid.step;
        let mut monitor = ImpactMonitor::new(self.simulator.system.static_load);
        let closed_form = record && self.simulator.options.closed_form_tail;
        // A run that stops at its settled tail records a fraction of the revolution: room for
        // the first 2¹⁵ samples, then the history grows as it needs.
        let capacity = if closed_form { n.min(1 << 15) } else { n };
        let mut history = record.then(|| TimeHistory::with_capacity(capacity));
        let mut range = self.kernel.zero();
        let mut rate = self.kernel.zero();
        let settle_after = self.trajectory.end_of_defects() / self.grid.speed;
        let mut tail = None;
        let mut next_break = 0;
        let mut input = self.input(0.0);
        for k in 0..=n {
            let t = k as f64 * h;
            let contact = self.kernel.derivative(y, input.0, &mut rate);
            let sample = self.sample(t, &contact, &rate, input.1);
            monitor.push(sample);
            if !(contact.force.is_finite() && sample.compression_rate.is_finite()) {
                return Err(Error::Diverged {
                    time_ms: t * 1e3,
                    what: "the contact force".to_string(),
                });
            }
            if k == n {
                break;
            }
            let checked =
                t > settle_after && k % SETTLE_CHECK_INTERVAL == 0 && contact.compression > 0.0;
            if let (Some(bound), true, true) = (settle, closed_form, checked) {
                let (peak, minimum) = monitor.extremes();
                tail = bound.tail(&y.as_ref()[..self.kernel.len()], peak, minimum, k, n, h);
                if tail.is_some() {
                    break;
                }
            }
            if let Some(history) = history.as_mut() {
                record_sample(history, t, &contact, input.0);
            }
            if track_range {
                self.widen(&mut range, y);
            }
            if let (Some(bound), false, true) = (settle, closed_form, checked) {
                let (peak, minimum) = monitor.extremes();
                if bound.settled(&y.as_ref()[..self.kernel.len()], peak, minimum) {
                    break;
                }
            }
            let kinks = history.as_mut().map(|h| &mut h.kinks);
            let start = (contact.stiffness, t);
            input = self.advance(y, &rate, start, &mut next_break, &mut monitor, kinks)?;
            self.steps += 1;
        }
        Ok(Revolution {
            summary: monitor.finish(),
            history,
            range,
            tail,
        })
    }

    fn widen(&self, range: &mut S::State, y: &S::State) {
        let (range, y) = (range.as_mut(), y.as_ref());
        for (i, equilibrium) in self.simulator.equilibrium.iter().enumerate() {
            range[i] = range[i].max((y[i] - equilibrium).abs());
        }
    }

    /// Input x₀ and its rate ẋ₀ at time t within the revolution.
    #[inline(always)]
    fn input(&self, t: f64) -> (f64, f64) {
        let (value, slope) = self.trajectory.at_within_revolution(self.grid.speed * t);
        (value, slope * self.grid.speed)
    }

    #[inline(always)]
    fn sample(
        &self,
        time: f64,
        contact: &ContactState,
        rate: &S::State,
        input_rate: f64,
    ) -> ContactSample {
        let compression_rate = self.kernel.compression_rate(rate, input_rate);
        ContactSample {
            time,
            force: contact.force,
            force_rate: self.kernel.force_rate(contact, compression_rate),
            compression: contact.compression,
            compression_rate,
        }
    }

    /// One output step from t, split at any kink of the input inside it. The monitor sees the
    /// contact at each kink crossed, and each (or one met at t, where the contact's tangent
    /// stiffness is `stiffness`) is noted in `kinks`. Returns the input at the end of the step.
    ///
    /// # Errors
    /// [`Error::Diverged`] for a non-finite contact force at a kink.
    #[inline(always)]
    fn advance(
        &self,
        y: &mut S::State,
        rate: &S::State,
        (stiffness, t): (f64, f64),
        next_break: &mut usize,
        monitor: &mut ImpactMonitor,
        mut kinks: Option<&mut Vec<InputKink>>,
    ) -> Result<(f64, f64)> {
        let h = self.grid.step;
        let end = t + h;
        let mut from = t;
        let mut split_rate: Option<S::State> = None;
        while let Some(&distance) = self.breakpoints.get(*next_break) {
            let kink = distance / self.grid.speed;
            if kink <= from + 1e-9 * h {
                if let (Some(kinks), true) = (kinks.as_deref_mut(), kink >= from - 1e-9 * h) {
                    kinks.push(self.kink(distance, from, stiffness));
                }
                *next_break += 1;
                continue;
            }
            if kink >= end - 1e-9 * h {
                break;
            }
            self.rk4(y, split_rate.as_ref().unwrap_or(rate), from, kink - from);
            from = kink;
            let mut fresh = self.kernel.zero();
            let contact = self.kernel.derivative(y, self.input(from).0, &mut fresh);
            let kink = self.kink(distance, from, contact.stiffness);
            self.monitor_kink(monitor, &contact, &fresh, distance, from)?;
            if let Some(kinks) = kinks.as_deref_mut() {
                kinks.push(kink);
            }
            split_rate = Some(fresh);
            *next_break += 1;
        }
        Ok(self.rk4(y, split_rate.as_ref().unwrap_or(rate), from, end - from))
    }

    /// Shows the monitor the contact at a kink of x₀ at rolled distance s, time t, with x₀'s
    /// rate on either side of it.
    fn monitor_kink(
        &self,
        monitor: &mut ImpactMonitor,
        contact: &ContactState,
        rate: &S::State,
        distance: f64,
        time: f64,
    ) -> Result<()> {
        let hair = 1e-9 * self.trajectory.circumference();
        let side = |s: f64| {
            let input_rate = self.trajectory.at_within_revolution(s).1 * self.grid.speed;
            self.sample(time, contact, rate, input_rate)
        };
        let (before, after) = (side(distance - hair), side(distance + hair));
        if !(contact.force.is_finite() && before.compression_rate.is_finite()) {
            return Err(Error::Diverged {
                time_ms: time * 1e3,
                what: "the contact force".to_string(),
            });
        }
        monitor.push_kink(before, after);
        Ok(())
    }

    /// The kink of x₀ at rolled distance s, met at time t with the contact's tangent stiffness
    /// there: the jump of ẋ₀ makes one of −k_t ẋ₀ in the force's rate (the state's rates are
    /// continuous).
    fn kink(&self, distance: f64, time: f64, stiffness: f64) -> InputKink {
        let trajectory_jump = self.trajectory.slope_jump_at(distance) * self.grid.speed;
        InputKink {
            time,
            trajectory_jump,
            force_jump: -stiffness * trajectory_jump,
        }
    }

    #[inline(always)]
    fn rk4(&self, y: &mut S::State, k1: &S::State, t: f64, h: f64) -> (f64, f64) {
        let mid = self.input(t + 0.5 * h).0;
        let end = self.input(t + h);
        self.kernel.step(y, k1, h, mid, end.0);
        end
    }
}

fn record_sample(history: &mut TimeHistory, time: f64, contact: &ContactState, x0: f64) {
    history.time.push(time);
    history.contact_force.push(contact.force);
    history.wheel_displacement.push(contact.wheel_displacement);
    history.wheel_velocity.push(contact.wheel_velocity);
    history.rail_displacement.push(contact.rail_displacement);
    history.trajectory.push(x0);
    history.gap.push(-contact.compression);
}

/// Revolutions a run integrates at most: a count is at least one, and periodicity compares
/// at least two.
fn revolution_count(revolutions: &Revolutions) -> usize {
    match *revolutions {
        Revolutions::Count(n) => n.max(1),
        Revolutions::UntilPeriodic { max, .. } => max.max(2),
    }
}

/// Largest change of any state over a revolution relative to that state's range of motion.
fn relative_change(start: &[f64], end: &[f64], range: &[f64], len: usize) -> f64 {
    (0..len)
        .map(|i| (end[i] - start[i]).abs() / range[i].max(f64::MIN_POSITIVE))
        .fold(0.0, f64::max)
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

    #[test]
    fn a_raised_max_steps_lets_a_refused_run_through() {
        let flat = ParabolicFlat::rounded_flat(2e-3, 0.121, 0.46).unwrap();
        let trajectory = WheelTrajectory::single(Defect::RoundedFlat(flat), 0.46).unwrap();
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
