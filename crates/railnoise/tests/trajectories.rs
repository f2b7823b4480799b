//! Section 2 and Appendix A: every closed-form trajectory against the rolling-circle envelope
//! of its own profile.

mod common;

use common::RADIUS;
use proptest::prelude::*;
use railnoise::geometry::{rolling_circle, SampledProfile};
use railnoise::geometry::{ChordFlat, ParabolicFlat, RailDip};

/// The envelope of a profile sampled at 0.01 mm over [start, end], at `points` wheel-centre
/// positions; returns the worst |envelope − expected| and where.
fn worst_difference(
    profile: impl Fn(f64) -> f64,
    expected: impl Fn(f64) -> f64,
    start: f64,
    end: f64,
) -> (f64, f64) {
    let samples = ((end - start) / 1e-5).round() as usize + 1;
    let sampled = SampledProfile::from_function(start, end, samples, profile);
    (0..=2000)
        .map(|i| start - 0.005 + (end - start + 0.01) * i as f64 / 2000.0)
        .map(|z0| {
            (
                (rolling_circle(&sampled, RADIUS, z0).0 - expected(z0)).abs(),
                z0,
            )
        })
        .fold((0.0, 0.0), |worst, d| if d.0 > worst.0 { d } else { worst })
}

#[test]
fn eq2_equals_eq4_with_the_new_flat_depth() {
    for depth in [0.5e-3, 1e-3, 2e-3, 3e-3] {
        let length = (8.0 * RADIUS * depth).sqrt();
        let rounded =
            ParabolicFlat::rounded_flat(length * length / (8.0 * RADIUS), length, RADIUS).unwrap();
        for i in 0..=200 {
            let z0 = length * i as f64 / 200.0;
            // Eq. (2) written out.
            let eq2 = if z0 <= length / 2.0 {
                z0 * z0
            } else {
                (length - z0).powi(2)
            } / (2.0 * RADIUS);
            assert!(
                (rounded.trajectory(z0) - eq2).abs() < 1e-15,
                "d = {depth}, z0 = {z0}"
            );
        }
    }
}

#[test]
fn envelope_of_the_appendix_a_profile_is_eq4() {
    // The approximations of Appendix A (θ ≈ tan θ ≈ sin θ, the circle as a parabola) cost at
    // most about r θ⁴ with θ ≈ 0.07 rad here: the 2 µm bound.
    for (depth, length) in [(2e-3, 0.121), (1e-3, 0.0858), (2e-3, 0.150), (1e-3, 0.120)] {
        let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS).unwrap();
        let (worst, at) = worst_difference(
            |z| flat.profile(z),
            |z0| flat.trajectory(z0),
            -0.01,
            length + 0.01,
        );
        assert!(
            worst < 2e-6,
            "d = {depth}, l = {length}: {:.3} µm at z0 = {at}",
            worst * 1e6
        );
    }
}

#[test]
fn envelope_of_the_eq3_profile_is_eq1() {
    // Eq. (1) is written in the rotation angle θ with z0 = rθ; the envelope is in the wheel
    // centre's position. They differ by terms of order (d/r) d, at most 2d²/3r + the parabola's
    // own error: bounded by d²/r (8.7 µm at 2 mm, 0.4 % of the depth).
    for depth in [1e-3, 2e-3] {
        let exact = ChordFlat::new(depth, RADIUS).unwrap();
        let new = ParabolicFlat::new_flat(Some(depth), None, RADIUS).unwrap();
        let (worst, at) = worst_difference(
            |z| new.profile(z),
            |z0| exact.trajectory(z0),
            -0.01,
            new.length + 0.01,
        );
        let bound = depth * depth / RADIUS;
        assert!(
            worst < bound,
            "d = {depth}: {:.3} µm at {at} (bound {:.3} µm)",
            worst * 1e6,
            bound * 1e6
        );
    }
}

#[test]
fn envelope_of_the_exact_chord_is_the_pivoting_wheel() {
    // A rigid wheel with a chord flat pivots about its corners: its centre is at
    // r − √(r² − u²), u the distance to the nearer corner. With the corners among the samples
    // (every 10 µm between them), the envelope must reproduce this to the sag of a 10 µm
    // chord of the wheel, 3e-11 m.
    let depth = 2e-3;
    let half_chord = (2.0 * RADIUS * depth - depth * depth).sqrt();
    let inside = 8001;
    let mut positions = vec![-half_chord - 1e-3];
    positions.extend(
        (0..inside).map(|i| -half_chord + 2.0 * half_chord * i as f64 / (inside - 1) as f64),
    );
    positions.push(half_chord + 1e-3);
    let depths = positions
        .iter()
        .map(|&u: &f64| {
            if u.abs() >= half_chord {
                0.0
            } else {
                (RADIUS * RADIUS - u * u).sqrt() - (RADIUS - depth)
            }
        })
        .collect();
    let sampled = SampledProfile::new(positions, depths);
    let worst = (0..=2000)
        .map(|i| -half_chord - 1e-3 + (2.0 * half_chord + 2e-3) * i as f64 / 2000.0)
        .map(|z0: f64| {
            let u = half_chord - z0.abs();
            let expected = if u <= 0.0 {
                0.0
            } else {
                RADIUS - (RADIUS * RADIUS - u * u).sqrt()
            };
            (rolling_circle(&sampled, RADIUS, z0).0 - expected).abs()
        })
        .fold(0.0, f64::max);
    assert!(worst < 1e-10, "{worst:.3e} m");
}

#[test]
fn envelope_of_the_eq5_dip_is_eqs6() {
    // Eqs. (6) take θ = x_p'(z) for the normal's angle atan x_p'(z): an error of θ³/3 ≈ 3e-5
    // rad. It swings the centre about the contact point on the wheel's own circle, which is
    // tangent to the envelope there, so the height errs only by r (θ³/3)²/2 ≈ 2e-10 m; the
    // sampled profile (10 µm, sag of the dip's curvature 2e-11 m) adds less.
    let (depth, length) = RailDip::NEWTON_CLARK;
    let dip = RailDip::new(depth, length, RADIUS).unwrap();
    let (worst, at) = worst_difference(
        |z| dip.profile(z),
        |z0| dip.trajectory_and_slope(z0).0,
        -0.01,
        length + 0.01,
    );
    assert!(worst < 1e-9, "{:.3e} m at {at}", worst);
}

proptest! {
    #[test]
    fn trajectories_never_exceed_the_depth(depth in 0.1e-3..5e-3f64, stretch in 1.0..3.0f64, at in 0.0..1.0f64) {
        let length = stretch * (8.0 * RADIUS * depth).sqrt();
        let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS).unwrap();
        let z = at * length;
        prop_assert!(flat.trajectory(z) <= depth * (1.0 + 1e-12));
        prop_assert!(flat.trajectory(z) >= 0.0);
        prop_assert!(flat.profile(z) <= depth * (1.0 + 1e-12));
    }

    #[test]
    fn the_envelope_stays_above_the_profile(depth in 0.1e-3..5e-3f64, stretch in 1.0..3.0f64, at in 0.0..1.0f64) {
        let length = stretch * (8.0 * RADIUS * depth).sqrt();
        let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS).unwrap();
        let sampled = SampledProfile::from_function(0.0, length, 2001, |z| flat.profile(z));
        let z0 = at * length;
        prop_assert!(rolling_circle(&sampled, RADIUS, z0).0 <= sampled.depth(z0) + 1e-15);
    }
}
