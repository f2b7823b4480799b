//! One run's integration: eq. (8) stepped by RK4 over the revolutions of a run (section 4.1),
//! a step at a time.

use crate::contact::ContactLaw;
use crate::error::{Error, Result};
use crate::geometry::WheelTrajectory;
use crate::interaction::decay_step::{DecayStep, LONG_STEP_FORCE_FLOOR};
use crate::interaction::kernel::{
    ContactState, Dynamic, Fixed, HertzLaw, Kernel, Law, LinearLaw, Shape,
};
use crate::interaction::monitor::{ContactSample, ImpactMonitor};
use crate::interaction::simulate::{ImpactResponse, Revolutions, Simulator};
use crate::interaction::tail::SettledTail;
use crate::interaction::{ImpactSummary, InputKink, TimeHistory};

/// Steps between two checks of whether the response has settled.
const SETTLE_CHECK_INTERVAL: usize = 64;

/// Runs with the kernel specialised to the system's sizes where one is compiled in, for the
/// Hertz law; the linear contact spring (a check of the frequency-domain model) runs with
/// run-time sizes.
///
/// `None` if a contact force reached falls below `floor` \[N\] (the run is then abandoned
/// where it does).
pub(super) fn with_shape(
    simulator: &Simulator,
    trajectory: &WheelTrajectory,
    grid: Grid,
    floor: f64,
) -> Result<Option<ImpactResponse>> {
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
            return integrate(Run::new(simulator, trajectory, grid, floor, dynamic, law));
        }
    };
    macro_rules! shapes {
        ($(($m:literal, $t:literal)),*) => {
            match (system.mass_count(), system.track.order()) {
                $(($m, $t) => integrate(Run::new(simulator, trajectory, grid, floor, Fixed::<$m, $t, { 2 * $m + $t }>, hertz)),)*
                _ => integrate(Run::new(simulator, trajectory, grid, floor, dynamic, hertz)),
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

/// Integrates a run, compiled for the instruction set dispatched to ([`Integration`]).
fn integrate<S: Shape, L: Law>(run: Run<'_, S, L>) -> Result<Option<ImpactResponse>> {
    pulp::Arch::new().dispatch(Integration { run })
}

/// A run's revolutions as a `pulp` dispatch: with AVX2 and FMA where the processor has them.
///
/// The kernel's multiply-adds are `f64::mul_add`, one rounding each: a fused instruction where
/// the dispatch found FMA, the library's correctly rounded `fma` elsewhere, so that the
/// results are the same to the bit on any processor. Everything the loop calls is inlined
/// into [`Integration::with_simd`] (`#[inline(always)]`): a function left out of line would
/// not be compiled for the instruction set, and its multiply-adds would be calls.
struct Integration<'a, S: Shape, L: Law> {
    run: Run<'a, S, L>,
}

impl<S: Shape, L: Law> pulp::WithSimd for Integration<'_, S, L> {
    type Output = Result<Option<ImpactResponse>>;

    #[inline(always)]
    fn with_simd<V: pulp::Simd>(self, _: V) -> Result<Option<ImpactResponse>> {
        self.run.revolutions()
    }
}

/// The uniform output grid of a run.
#[derive(Debug, Clone, Copy)]
pub(super) struct Grid {
    pub(super) speed: f64,
    pub(super) step: f64,
    pub(super) steps_per_revolution: usize,
}

/// The state of one run.
pub(super) struct Run<'a, S: Shape, L: Law> {
    kernel: Kernel<S, L>,
    simulator: &'a Simulator,
    trajectory: &'a WheelTrajectory,
    grid: Grid,
    /// The run is abandoned once a contact force falls below this \[N\] (−∞: never).
    floor: f64,
    /// Rolled distances of the input's kinks within a revolution, sorted.
    breakpoints: Vec<f64>,
    /// The long step of the free decay, for a run that may take it.
    decay: Option<DecayStep>,
    steps: usize,
}

/// A revolution in progress: what the loop over its steps carries from one to the next.
struct Turning<S: Shape> {
    /// The step reached.
    k: usize,
    y: S::State,
    rate: S::State,
    /// x₀ and ẋ₀ at step k.
    input: (f64, f64),
    /// The next kink of x₀ to reach.
    next_break: usize,
    monitor: ImpactMonitor,
    history: Option<TimeHistory>,
    /// Largest deviation of each state from equilibrium so far, if tracked.
    range: Option<S::State>,
    tail: Option<SettledTail>,
    /// The history stops where the rest of the revolution follows in closed form.
    closed_form: bool,
    /// The run may stop once the response has settled after the last defect.
    may_settle: bool,
    /// The end of the last defect [s].
    settle_after: f64,
    /// The step at which the next check of whether the response has settled falls due.
    next_check: usize,
    /// A contact force fell below the run's floor: the run is abandoned.
    abandoned: bool,
}

impl<S: Shape> Turning<S> {
    fn finish(self) -> Revolution<S> {
        Revolution {
            summary: self.monitor.finish(),
            history: self.history,
            range: self.range,
            tail: self.tail,
        }
    }
}

/// What one revolution produced.
struct Revolution<S: Shape> {
    summary: ImpactSummary,
    history: Option<TimeHistory>,
    /// Largest deviation of each state from equilibrium during the revolution, if tracked.
    range: Option<S::State>,
    /// The closed-form rest of the revolution, if the run stopped for it.
    tail: Option<SettledTail>,
}

impl<'a, S: Shape, L: Law> Run<'a, S, L> {
    fn new(
        simulator: &'a Simulator,
        trajectory: &'a WheelTrajectory,
        grid: Grid,
        floor: f64,
        shape: S,
        law: L,
    ) -> Self {
        // Only a closed-form-tail run that may settle takes them ([`Run::long_step`]).
        let options = &simulator.options;
        let long = options.long_decay_steps && options.time_step.is_none();
        let decay = simulator
            .settle
            .as_ref()
            .filter(|_| long)
            .and_then(|bound| DecayStep::new(bound.rates(), grid.step));
        Run {
            kernel: Kernel::new(&simulator.system, shape, law),
            simulator,
            trajectory,
            grid,
            floor,
            breakpoints: trajectory.breakpoints(),
            decay,
            steps: 0,
        }
    }

    #[inline(always)]
    fn revolutions(mut self) -> Result<Option<ImpactResponse>> {
        let options = &self.simulator.options;
        let count = revolution_count(&options.revolutions);
        let tolerance = match options.revolutions {
            Revolutions::Count(_) => None,
            Revolutions::UntilPeriodic { tolerance, .. } => Some(tolerance),
        };
        // The change over a revolution needs the range of each state; a single revolution
        // does without (and reports none).
        let track_range = tolerance.is_some() || count > 1;
        let mut y = self.kernel.state_from(&self.simulator.equilibrium);
        for revolution in 0..count {
            let last = revolution + 1 == count;
            let record = options.record_history && (last || tolerance.is_some());
            let start = y;
            let mut state = self.begin(y, record, track_range, count == 1);
            while !self.turn(&mut state)? {}
            if state.abandoned {
                return Ok(None);
            }
            y = state.y;
            let outcome = state.finish();
            let len = self.kernel.len();
            let change = outcome
                .range
                .as_ref()
                .map(|range| relative_change(start.as_ref(), y.as_ref(), range.as_ref(), len));
            let periodic = match (tolerance, change) {
                (Some(tol), Some(change)) => revolution > 0 && change <= tol,
                _ => false,
            };
            if let (Some(tol), Some(change), true, false) = (tolerance, change, last, periodic) {
                return Err(Error::NotPeriodic {
                    revolutions: count,
                    change,
                    tolerance: tol,
                });
            }
            if last || periodic {
                return Ok(Some(self.response(outcome, revolution + 1, change)));
            }
        }
        unreachable!("the loop returns on its last revolution")
    }

    fn response(
        &self,
        outcome: Revolution<S>,
        revolutions: usize,
        change: Option<f64>,
    ) -> ImpactResponse {
        ImpactResponse {
            summary: outcome.summary,
            history: outcome.history,
            time_step: self.grid.step,
            revolutions,
            periodic_change: change,
            steps: self.steps,
            tail: outcome.tail,
        }
    }

    /// The state at the start of a revolution from y: the first sample is taken by the first
    /// [`Run::turn`]. `single`: the run is one revolution, which may stop once settled.
    fn begin(&self, y: S::State, record: bool, track_range: bool, single: bool) -> Turning<S> {
        let n = self.grid.steps_per_revolution;
        let closed_form = record && self.simulator.options.closed_form_tail;
        // A run that stops at its settled tail records a fraction of the revolution: room for
        // the first 2¹⁵ samples, then the history grows as it needs.
        let capacity = if closed_form { n.min(1 << 15) } else { n };
        // A defect that wraps round to the end of the revolution leaves no quiet end to stop in.
        let may_settle = single && self.trajectory.quiet_after_defects();
        let settle_after = self.trajectory.end_of_defects() / self.grid.speed;
        Turning {
            k: 0,
            y,
            rate: self.kernel.zero(),
            input: self.input(0.0),
            next_break: 0,
            monitor: ImpactMonitor::new(self.simulator.system.static_load),
            history: record.then(|| TimeHistory::with_capacity(capacity, !closed_form)),
            range: track_range.then(|| self.kernel.zero()),
            tail: None,
            closed_form,
            may_settle,
            settle_after,
            next_check: 0,
            abandoned: false,
        }
    }

    /// Takes the sample at step k of a revolution and, unless the revolution ends there, the
    /// step to k + 1. Returns whether the revolution has ended.
    #[inline(always)]
    fn turn(&mut self, state: &mut Turning<S>) -> Result<bool> {
        match self.sample_step(state)? {
            None => Ok(true),
            Some((stiffness, sample)) => {
                if !self.long_step(state, sample)? {
                    self.step(state, stiffness)?;
                }
                Ok(false)
            }
        }
    }

    /// Takes the sample at step k: the monitor, the checks, the history. Returns the contact's
    /// tangent stiffness and the sample if a step from k follows, `None` if the revolution
    /// ends at k.
    #[inline(always)]
    fn sample_step(&mut self, state: &mut Turning<S>) -> Result<Option<(f64, ContactSample)>> {
        let n = self.grid.steps_per_revolution;
        let h = self.grid.step;
        let k = state.k;
        let t = k as f64 * h;
        let contact = self
            .kernel
            .derivative(&state.y, state.input.0, &mut state.rate);
        let sample = self.sample(t, &contact, &state.rate, state.input.1);
        state.monitor.push(sample);
        if !(contact.force.is_finite() && sample.compression_rate.is_finite()) {
            return Err(diverged(t));
        }
        if contact.force < self.floor {
            state.abandoned = true;
            return Ok(None);
        }
        if k == n {
            return Ok(None);
        }
        let settle = self.simulator.settle.as_ref().filter(|_| state.may_settle);
        // Long steps may pass over a multiple of the interval: the check falls due at the first
        // step on or after it.
        let due = k >= state.next_check;
        if due {
            state.next_check = (k / SETTLE_CHECK_INTERVAL + 1) * SETTLE_CHECK_INTERVAL;
        }
        let checked = t > state.settle_after && due && contact.compression > 0.0;
        if let (Some(bound), true, true) = (settle, state.closed_form, checked) {
            let (peak, minimum) = state.monitor.extremes();
            let y = &state.y.as_ref()[..self.kernel.len()];
            state.tail = bound.tail(y, peak, minimum, k, n, h);
            if state.tail.is_some() {
                return Ok(None);
            }
        }
        if let Some(history) = state.history.as_mut() {
            record_sample(history, t, &contact, state.input.0, !state.closed_form);
        }
        if let Some(range) = state.range.as_mut() {
            self.widen(range, &state.y);
        }
        if let (Some(bound), false, true) = (settle, state.closed_form, checked) {
            let (peak, minimum) = state.monitor.extremes();
            if bound.settled(&state.y.as_ref()[..self.kernel.len()], peak, minimum) {
                return Ok(None);
            }
        }
        Ok(Some((contact.stiffness, sample)))
    }

    /// The long step of the free decay from step k, from the sample there, if the run may
    /// take it now ([`DecayStep`]): the force at the steps it passes over comes from the cubic
    /// between its ends. Returns whether it was taken.
    ///
    /// Only after the last defect of a run that stops at its settled tail: within a defect,
    /// long steps moved the 8 kHz band by up to 3.2e-3 dB (the four flats at 10–200 km/h, 25
    /// and 100 kN, against the whole revolution at the short step), and a measured profile's
    /// table is not smooth between its ends.
    #[inline(always)]
    fn long_step(&mut self, state: &mut Turning<S>, start: ContactSample) -> Result<bool> {
        let Some(decay) = self.decay else {
            return Ok(false);
        };
        let h = self.grid.step;
        let (k, m) = (state.k, decay.multiple);
        let t = k as f64 * h;
        // Called at every step: the cheap refusals first.
        if !(state.closed_form && state.may_settle) || t < state.settle_after {
            return Ok(false);
        }
        let load = self.simulator.system.static_load;
        let long = m as f64 * h;
        // After the last defect (of a revolution it does not wrap round), a kink not yet
        // stepped onto is the defect's end, at t.
        let kink_ahead = state.next_break < self.breakpoints.len();
        let near_loss = start.force < LONG_STEP_FORCE_FLOOR * load;
        if k + m > self.grid.steps_per_revolution || kink_ahead || near_loss {
            return Ok(false);
        }
        let mut y = state.y;
        let input = self.rk4(&mut y, &state.rate, t, long);
        let mut rate = self.kernel.zero();
        let contact = self.kernel.derivative(&y, input.0, &mut rate);
        let end = self.sample(t + long, &contact, &rate, input.1);
        if !(contact.force.is_finite() && end.compression_rate.is_finite()) {
            return Err(diverged(t + long));
        }
        let Some(cubic) = DecayStep::cubic_above_floor(start.force_knot(), end.force_knot(), load)
        else {
            return Ok(false);
        };
        if let Some(history) = state.history.as_mut() {
            for j in k + 1..k + m {
                let time = j as f64 * h;
                history.time.push(time);
                history.contact_force.push(cubic.at(time));
                // After the last defect of a run that may settle, x₀ is zero to the end.
                history.trajectory.push(0.0);
            }
        }
        state.y = y;
        state.input = input;
        state.k += m;
        self.steps += 1;
        Ok(true)
    }

    /// The step from k to k + 1, split at any kink of x₀ inside it.
    #[inline(always)]
    fn step(&mut self, state: &mut Turning<S>, stiffness: f64) -> Result<()> {
        let t = state.k as f64 * self.grid.step;
        let kinks = state.history.as_mut().map(|h| &mut h.kinks);
        let (y, rate, next_break) = (&mut state.y, &state.rate, &mut state.next_break);
        let start = (stiffness, t);
        state.input = self.advance(y, rate, start, next_break, &mut state.monitor, kinks)?;
        self.steps += 1;
        state.k += 1;
        Ok(())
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
        let (slope_before, slope_after) = self.trajectory.slopes_around(distance);
        let side = |slope: f64| self.sample(time, contact, rate, slope * self.grid.speed);
        let (before, after) = (side(slope_before), side(slope_after));
        if !(contact.force.is_finite() && before.compression_rate.is_finite()) {
            return Err(diverged(time));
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

/// A contact force that is no longer finite at time t [s].
fn diverged(time: f64) -> Error {
    Error::Diverged {
        time_ms: time * 1e3,
        what: "the contact force".to_string(),
    }
}

/// Records step k's sample: time, force and x₀, and with `responses` the wheel's and rail's
/// motion and the gap (a run with a closed-form tail is for spectra, which need none of them).
fn record_sample(
    history: &mut TimeHistory,
    time: f64,
    contact: &ContactState,
    x0: f64,
    responses: bool,
) {
    history.time.push(time);
    history.contact_force.push(contact.force);
    history.trajectory.push(x0);
    if responses {
        history.wheel_displacement.push(contact.wheel_displacement);
        history.wheel_velocity.push(contact.wheel_velocity);
        history.rail_displacement.push(contact.rail_displacement);
        history.gap.push(-contact.compression);
    }
}

/// Revolutions a run integrates at most: a count is at least one, and periodicity compares
/// at least two.
pub(super) fn revolution_count(revolutions: &Revolutions) -> usize {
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
