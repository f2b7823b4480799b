//! The right-hand side of eq. (8) and the classical RK4 step, on fixed-size arrays.
//!
//! Everything the inner loop touches lives on the stack: no allocation per step. The state
//! layout is that of [`CoupledSystem`](crate::interaction::CoupledSystem). The code is written
//! once over a [`Shape`]: for the common wheel/track sizes the numbers of masses and track
//! states are compile-time constants, so that the loops unroll; any other size runs through
//! the same code with run-time bounds.
//!
//! Products that are added are `f64::mul_add`, rounded once: a fused instruction in the run's
//! dispatch to AVX2 and FMA (`interaction::revolution`), the same bits elsewhere. Each takes
//! an instruction and a rounding out of a product and a sum, and shortens the chain of
//! dependent operations through a step's four stages.

mod law;
mod shape;

pub(crate) use law::{HertzLaw, Law, LinearLaw};
pub(crate) use shape::{Dynamic, Fixed, Shape, MAX_STATES};

use crate::interaction::{CoupledSystem, MAX_TRACK_ORDER};
use crate::wheel::MAX_MASSES;

/// What one evaluation of the right-hand side tells about the contact.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ContactState {
    /// Compression δ of the contact spring [m] (negative: the gap).
    pub compression: f64,
    /// Contact force f [N].
    pub force: f64,
    /// Tangent stiffness df/dδ [N/m] (zero out of contact), for df/dt.
    pub stiffness: f64,
    /// Displacement of the contact mass [m].
    pub wheel_displacement: f64,
    /// Velocity of the contact mass [m/s].
    pub wheel_velocity: f64,
    /// Rail displacement C q [m].
    pub rail_displacement: f64,
}

/// The coupled system's coefficients in the form the inner loop reads.
#[derive(Debug, Clone)]
pub(crate) struct Kernel<S: Shape, L: Law> {
    shape: S,
    law: L,
    inverse_mass: [f64; MAX_MASSES],
    stiffness: [f64; MAX_MASSES],
    damping: [f64; MAX_MASSES],
    load: f64,
    track_a: [[f64; MAX_TRACK_ORDER]; MAX_TRACK_ORDER],
    track_b: [f64; MAX_TRACK_ORDER],
    track_c: [f64; MAX_TRACK_ORDER],
    /// The track is in the observer companion form of eq. (8b): A is zero but for its first
    /// column and a superdiagonal of ones, and C = [1 0 … 0]. The inner loop then reads
    /// only the first column, a third of the work of a dense product at N = 4.
    companion: bool,
}

impl<S: Shape, L: Law> Kernel<S, L> {
    /// # Panics
    /// If the shape does not match the system (a programming error in the dispatch).
    pub(crate) fn new(system: &CoupledSystem, shape: S, law: L) -> Self {
        let n = system.mass_count();
        let order = system.track.order();
        assert!(
            shape.masses() == n && shape.order() == order,
            "kernel shape mismatch"
        );
        let mut kernel = Kernel {
            shape,
            law,
            inverse_mass: [0.0; MAX_MASSES],
            stiffness: [0.0; MAX_MASSES],
            damping: [0.0; MAX_MASSES],
            load: system.static_load,
            track_a: [[0.0; MAX_TRACK_ORDER]; MAX_TRACK_ORDER],
            track_b: [0.0; MAX_TRACK_ORDER],
            track_c: [0.0; MAX_TRACK_ORDER],
            companion: is_companion(system),
        };
        for (i, m) in system.wheel.masses.iter().enumerate() {
            kernel.inverse_mass[i] = 1.0 / m;
        }
        kernel.stiffness[..n - 1].copy_from_slice(&system.wheel.stiffnesses);
        kernel.damping[..n - 1].copy_from_slice(&system.wheel.dampings);
        for i in 0..order {
            for j in 0..order {
                kernel.track_a[i][j] = system.track.a(i, j);
            }
        }
        kernel.track_b[..order].copy_from_slice(system.track.b());
        kernel.track_c[..order].copy_from_slice(system.track.c());
        kernel
    }

    /// Length of the state vector.
    #[inline(always)]
    pub(crate) fn len(&self) -> usize {
        self.shape.len()
    }

    /// Loads a state from a slice.
    pub(crate) fn state_from(&self, values: &[f64]) -> S::State {
        let mut y = self.shape.zero();
        y.as_mut()[..self.len()].copy_from_slice(values);
        y
    }

    /// A zero state.
    #[inline(always)]
    pub(crate) fn zero(&self) -> S::State {
        self.shape.zero()
    }

    /// The contact quantities in state y under the input x₀.
    #[inline(always)]
    pub(crate) fn contact(&self, y: &S::State, x0: f64) -> ContactState {
        let n = self.shape.masses();
        let compression = y.as_ref()[n - 1] - self.rail(y.as_ref(), n) - x0;
        self.contact_at(y, compression)
    }

    /// The contact quantities in state y whose compression is known.
    #[inline(always)]
    fn contact_at(&self, y: &S::State, compression: f64) -> ContactState {
        let y = y.as_ref();
        let n = self.shape.masses();
        let (force, stiffness) = self.law.force(compression);
        ContactState {
            compression,
            force,
            stiffness,
            wheel_displacement: y[n - 1],
            wheel_velocity: y[2 * n - 1],
            rail_displacement: self.rail(y, n),
        }
    }

    /// Writes ẏ = F(y, x₀) into `rate` (eqs. 8a–c) and returns the contact state.
    #[inline(always)]
    pub(crate) fn derivative(&self, y: &S::State, x0: f64, rate: &mut S::State) -> ContactState {
        let contact = self.contact(y, x0);
        self.rates(y, contact, rate);
        contact
    }

    /// Writes ẏ into `rate` for the contact in state y (eqs. 8a–c).
    #[inline(always)]
    fn rates(&self, y: &S::State, contact: ContactState, rate: &mut S::State) {
        let (y, rate) = (y.as_ref(), rate.as_mut());
        let n = self.shape.masses();
        let order = self.shape.order();
        rate[..n].copy_from_slice(&y[n..2 * n]);
        // Force carried by each joint, positive in compression of the chain.
        let mut above = self.load;
        for i in 0..n {
            let below = if i + 1 < n {
                self.stiffness[i]
                    .mul_add(y[i] - y[i + 1], self.damping[i] * (y[n + i] - y[n + i + 1]))
            } else {
                contact.force
            };
            rate[n + i] = (above - below) * self.inverse_mass[i];
            above = below;
        }
        let track = &y[2 * n..2 * n + order];
        let track_rate = &mut rate[2 * n..2 * n + order];
        if self.companion {
            // Eq. (8b): ẋ_j = −a_j x₅ + x_{j+1} + b_j f, the last row without the shift.
            let rail = track[0];
            for j in 0..order - 1 {
                track_rate[j] = self.track_b[j].mul_add(
                    contact.force,
                    self.track_a[j][0].mul_add(rail, track[j + 1]),
                );
            }
            track_rate[order - 1] =
                self.track_b[order - 1].mul_add(contact.force, self.track_a[order - 1][0] * rail);
        } else {
            for (j, rate_j) in track_rate.iter_mut().enumerate() {
                let row = &self.track_a[j][..order];
                let product: f64 = row.iter().zip(track).map(|(a, q)| a * q).sum();
                *rate_j = self.track_b[j].mul_add(contact.force, product);
            }
        }
    }

    /// Rail displacement C q of a state (or its rate, from a state rate).
    #[inline(always)]
    fn rail(&self, y: &[f64], n: usize) -> f64 {
        if self.companion {
            return y[2 * n];
        }
        let mut rail = 0.0;
        for j in 0..self.shape.order() {
            rail += self.track_c[j] * y[2 * n + j];
        }
        rail
    }

    /// Rate of change of the compression, dδ/dt, from a state rate and the input's rate ẋ₀.
    #[inline(always)]
    pub(crate) fn compression_rate(&self, rate: &S::State, input_rate: f64) -> f64 {
        let rate = rate.as_ref();
        let n = self.shape.masses();
        rate[n - 1] - self.rail(rate, n) - input_rate
    }

    /// Rate of change of the contact force, df/dt = (df/dδ) dδ/dt (zero out of contact).
    #[inline(always)]
    pub(crate) fn force_rate(&self, contact: &ContactState, compression_rate: f64) -> f64 {
        contact.stiffness * compression_rate
    }

    /// One classical RK4 step of size h from y, whose rate k1 at the step start is known.
    ///
    /// `x0_mid` and `x0_end` are the inputs at t + h/2 and t + h.
    ///
    /// The step is bound by the latency of its four stages in series, each the contact force
    /// from the compression through a square root. With the track in companion form each
    /// stage's compression is formed ahead ([`Kernel::stage_contact`]): the force of the
    /// stage before enters it through one multiply-add, not through its rates and the stage.
    #[inline(always)]
    pub(crate) fn step(&self, y: &mut S::State, k1: &S::State, h: f64, x0_mid: f64, x0_end: f64) {
        let len = self.len();
        let mut stage = self.zero();
        let mut k2 = self.zero();
        let mut k3 = self.zero();
        let mut k4 = self.zero();
        let half = 0.5 * h;
        let n = self.shape.masses();
        let gap = y.as_ref()[n - 1] - y.as_ref()[2 * n];
        combine(&mut stage, y, k1, half, len);
        let contact = self.stage_contact(&stage, (gap, x0_mid), half, k1, None);
        self.rates(&stage, contact, &mut k2);
        let last = (self.free_rail_rate(&stage), contact.force);
        combine(&mut stage, y, &k2, half, len);
        let contact = self.stage_contact(&stage, (gap, x0_mid), half, &k2, Some(last));
        self.rates(&stage, contact, &mut k3);
        let last = (self.free_rail_rate(&stage), contact.force);
        combine(&mut stage, y, &k3, h, len);
        let contact = self.stage_contact(&stage, (gap, x0_end), h, &k3, Some(last));
        self.rates(&stage, contact, &mut k4);
        let sixth = h / 6.0;
        let (y, k1, k2, k3, k4) = (
            y.as_mut(),
            k1.as_ref(),
            k2.as_ref(),
            k3.as_ref(),
            k4.as_ref(),
        );
        for i in 0..len {
            y[i] = sixth.mul_add(2.0f64.mul_add(k2[i] + k3[i], k1[i]) + k4[i], y[i]);
        }
    }

    /// The contact in stage y₀ + c k of a step from y₀, where `gap` is u − r of y₀ and
    /// x₀ the input at the stage; `last`, the free rail rate and the force of the stage that
    /// gave k (`None` for the step's start, whose k is known whole).
    ///
    /// In companion form δ = (u − r)(y₀) − x₀ + c (u̇ − ṙ) with ṙ = free + b₁ f from k, so the
    /// force enters through one multiply-add, ahead of the stage's other rates.
    #[inline(always)]
    fn stage_contact(
        &self,
        stage: &S::State,
        (gap, x0): (f64, f64),
        c: f64,
        k: &S::State,
        last: Option<(f64, f64)>,
    ) -> ContactState {
        if !self.forms_ahead() {
            return self.contact(stage, x0);
        }
        let n = self.shape.masses();
        let k = k.as_ref();
        let compression = match last {
            Some((free, force)) => {
                (-c * self.track_b[0]).mul_add(force, c.mul_add(k[n - 1] - free, gap - x0))
            }
            None => c.mul_add(k[n - 1] - k[2 * n], gap - x0),
        };
        self.contact_at(stage, compression)
    }

    /// The rail's rate in companion form less its force term, −a₁ x₅ + x₆ (eq. 8b's first row
    /// without b₁ f), of a state.
    #[inline(always)]
    fn free_rail_rate(&self, y: &S::State) -> f64 {
        let track = &y.as_ref()[2 * self.shape.masses()..];
        if self.forms_ahead() {
            self.track_a[0][0].mul_add(track[0], track[1])
        } else {
            0.0
        }
    }

    /// Whether a stage's compression is formed ahead ([`Kernel::stage_contact`]): the track in
    /// companion form, with a second state for the rail's rate to shift in.
    #[inline(always)]
    fn forms_ahead(&self) -> bool {
        self.companion && self.shape.order() >= 2
    }
}

/// Whether the system's track is in the companion form of eq. (8b).
fn is_companion(system: &CoupledSystem) -> bool {
    let track = &system.track;
    let order = track.order();
    let c_is_first = track
        .c()
        .iter()
        .enumerate()
        .all(|(j, &c)| c == if j == 0 { 1.0 } else { 0.0 });
    let a_is_companion =
        (0..order).all(|i| (1..order).all(|j| track.a(i, j) == if j == i + 1 { 1.0 } else { 0.0 }));
    c_is_first && a_is_companion
}

/// stage = y + h k over the first `len` entries.
#[inline(always)]
fn combine<T: AsRef<[f64]> + AsMut<[f64]>>(stage: &mut T, y: &T, k: &T, h: f64, len: usize) {
    let (stage, y, k) = (stage.as_mut(), y.as_ref(), k.as_ref());
    for i in 0..len {
        stage[i] = h.mul_add(k[i], y[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::HertzContact;
    use crate::track::RationalReceptance;
    use crate::wheel::LumpedWheel;

    fn hertz(system: &CoupledSystem) -> HertzLaw {
        HertzLaw {
            constant: system.contact.hertz().expect("a Hertz contact").constant,
        }
    }

    fn system() -> CoupledSystem {
        CoupledSystem::new(
            LumpedWheel::three_mass(),
            RationalReceptance::wu_thompson_2002().state_space(),
            HertzContact::default(),
            50e3,
        )
        .unwrap()
    }

    #[test]
    fn the_static_state_does_not_move() {
        let system = system();
        let kernel = Kernel::new(
            &system,
            Dynamic {
                masses: 3,
                order: 4,
            },
            hertz(&system),
        );
        let y = kernel.state_from(&system.static_state().unwrap());
        let mut rate = kernel.zero();
        let contact = kernel.derivative(&y, 0.0, &mut rate);
        assert!((contact.force - 50e3).abs() < 1e-9 * 50e3);
        // Accelerations: 1e-9 of W over a 3 kg mass at most; track rates: rounding of terms
        // of size a₄ x₅ ≈ 4e9.
        for (i, r) in rate[..kernel.len()].iter().enumerate() {
            assert!(r.abs() < 2e-5, "rate[{i}] = {r}");
        }
    }

    #[test]
    fn fixed_and_dynamic_shapes_agree() {
        let system = system();
        let fixed = Kernel::new(&system, Fixed::<3, 4, 10>, hertz(&system));
        let dynamic = Kernel::new(
            &system,
            Dynamic {
                masses: 3,
                order: 4,
            },
            hertz(&system),
        );
        let start = system.static_state().unwrap();
        let (mut a, mut b) = (fixed.state_from(&start), dynamic.state_from(&start));
        let (mut ka, mut kb) = (fixed.zero(), dynamic.zero());
        fixed.derivative(&a, 1e-5, &mut ka);
        dynamic.derivative(&b, 1e-5, &mut kb);
        fixed.step(&mut a, &ka, 1e-6, 2e-5, 3e-5);
        dynamic.step(&mut b, &kb, 1e-6, 2e-5, 3e-5);
        assert_eq!(&a[..], &b[..10]);
    }

    #[test]
    fn companion_and_dense_paths_agree() {
        let system = system();
        let companion = Kernel::new(&system, Fixed::<3, 4, 10>, hertz(&system));
        assert!(companion.companion);
        let mut dense = companion.clone();
        dense.companion = false;
        let mut y = companion.state_from(&system.static_state().unwrap());
        y[6] += 1e-7;
        let (mut ka, mut kb) = (companion.zero(), dense.zero());
        let a = companion.derivative(&y, 1e-5, &mut ka);
        let b = dense.derivative(&y, 1e-5, &mut kb);
        assert_eq!(a.force, b.force);
        assert_eq!(&ka[..6], &kb[..6]);
        // The track's rates: the companion form takes −a_j x₅ + x_{j+1} in one rounding, the
        // dense product in two; each path rounds twice at most, by ε of the terms' size.
        for j in 0..4 {
            let next = if j < 3 { y[7 + j] } else { 0.0 };
            let size = (companion.track_a[j][0] * y[6]).abs()
                + next.abs()
                + (companion.track_b[j] * a.force).abs();
            let difference = (ka[6 + j] - kb[6 + j]).abs();
            assert!(
                difference <= 4.0 * f64::EPSILON * size,
                "row {j}: {difference}"
            );
        }
    }

    /// x₀ [m] at time t of a dip of 150 µm over the first 100 steps h, twice the static
    /// compression (66 µm at 50 kN): contact is lost and regained.
    fn dip(t: f64, h: f64) -> f64 {
        150e-6 * (std::f64::consts::PI * t / (100.0 * h)).sin().max(0.0)
    }

    /// The compression formed ahead of each stage (companion form) against the stage's own,
    /// over steps through an impact-like transient: the same step to the rounding of the
    /// state, where a wrong coefficient would move the step's increment by its own order.
    #[test]
    fn compressions_formed_ahead_give_the_stages_own() {
        let system = system();
        let ahead = Kernel::new(&system, Fixed::<3, 4, 10>, hertz(&system));
        let mut direct = ahead.clone();
        direct.companion = false;
        let start = ahead.state_from(&system.static_state().unwrap());
        let (mut a, mut b) = (start, start);
        let h = 5e-6;
        let mut lost = false;
        for k in 0..200 {
            let x0 = |t: f64| dip(t, h);
            let t = k as f64 * h;
            let (mut ka, mut kb) = (ahead.zero(), direct.zero());
            ahead.derivative(&a, x0(t), &mut ka);
            direct.derivative(&b, x0(t), &mut kb);
            let before = a;
            lost |= ahead.contact(&a, x0(t)).force == 0.0;
            ahead.step(&mut a, &ka, h, x0(t + 0.5 * h), x0(t + h));
            direct.step(&mut b, &kb, h, x0(t + 0.5 * h), x0(t + h));
            for i in 0..10 {
                let increment = (a[i] - before[i]).abs();
                let allowed = 1e-9 * increment + 8.0 * f64::EPSILON * before[i].abs();
                assert!((a[i] - b[i]).abs() <= allowed, "step {k}, state {i}");
                // Keep the two runs on one trajectory: compared step by step, not over drift.
                b[i] = a[i];
            }
        }
        assert!(lost, "the transient should lose contact");
    }

    /// Steps of a transient, to be taken plainly or inside a dispatch to AVX2 and FMA.
    struct Transient<'a> {
        kernel: &'a Kernel<Fixed<3, 4, 10>, HertzLaw>,
        start: [f64; 10],
    }

    impl Transient<'_> {
        #[inline(always)]
        fn run(self) -> [f64; 10] {
            let mut y = self.start;
            let h = 5e-6;
            for k in 0..300 {
                let x0 = |t: f64| dip(t, h);
                let t = k as f64 * h;
                let mut rate = self.kernel.zero();
                self.kernel.derivative(&y, x0(t), &mut rate);
                self.kernel
                    .step(&mut y, &rate, h, x0(t + 0.5 * h), x0(t + h));
            }
            y
        }
    }

    impl pulp::WithSimd for Transient<'_> {
        type Output = [f64; 10];
        #[inline(always)]
        fn with_simd<V: pulp::Simd>(self, _: V) -> [f64; 10] {
            self.run()
        }
    }

    /// The kernel inside the run's dispatch (fused multiply-adds where the processor has
    /// FMA) and outside it (the correctly rounded `fma` of the library): the same bits.
    #[test]
    fn dispatched_and_plain_steps_agree_to_the_bit() {
        let system = system();
        let kernel = Kernel::new(&system, Fixed::<3, 4, 10>, hertz(&system));
        let start = kernel.state_from(&system.static_state().unwrap());
        let dispatched = pulp::Arch::new().dispatch(Transient {
            kernel: &kernel,
            start,
        });
        let plain = std::hint::black_box(Transient {
            kernel: &kernel,
            start,
        })
        .run();
        assert_ne!(dispatched, start);
        assert_eq!(dispatched, plain);
    }

    #[test]
    fn no_contact_force_when_the_gap_opens() {
        let system = system();
        let kernel = Kernel::new(&system, Fixed::<3, 4, 10>, hertz(&system));
        let y = kernel.state_from(&system.static_state().unwrap());
        let contact = kernel.contact(&y, 1e-3);
        assert!(contact.compression < 0.0);
        assert_eq!(contact.force, 0.0);
        let linear = Kernel::new(&system, Fixed::<3, 4, 10>, LinearLaw { stiffness: 1e9 });
        let contact = linear.contact(&y, 1e-3);
        assert_eq!((contact.force, contact.stiffness), (0.0, 0.0));
    }
}
