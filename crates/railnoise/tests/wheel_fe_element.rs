//! The finite-element wheel (section 6.2): the element's patch test and the rigid-body modes.

mod common;

use std::f64::consts::PI;

use common::wheel_fe::{distorted_patch, options, preset_mesh};
use faer::linalg::solvers::Solve;
use faer::Mat;
use railnoise::wheel::fe::{assemble, modal_analysis, HubBoundary, Material};
use railnoise::wheel::ContactDirection;

// ---------------------------------------------------------------------------------------
// Element: the patch test.

/// A displacement field (U, W, V) as a function of (r, z).
type Field = fn(f64, f64) -> [f64; 3];

#[test]
fn patch_test_reproduces_uniform_strain_exactly() {
    // Displacement fields (U, W, V)(r, z) of uniform Cartesian strain, one per order that
    // carries it: n = 0 (radial and axial stretch plus a rigid rotation), n = 1 (the shear
    // u_x = c z, u_z = c x plus a translation), n = 2 (the stretch u_x = ε x).
    let fields: [(u32, Field); 3] = [
        (0, |r, z| [1e-3 * r, -2e-3 * z + 1e-4, 5e-4 * r]),
        (1, |r, z| [1e-3 * z + 2e-4, 1e-3 * r, -1e-3 * z - 2e-4]),
        (2, |r, _| [0.5e-3 * r, 0.0, -0.5e-3 * r]),
    ];
    let patch = distorted_patch();
    let on_boundary = |p: [f64; 2]| {
        (p[0] - 0.3).abs() < 1e-12
            || (p[0] - 0.5).abs() < 1e-12
            || p[1].abs() < 1e-12
            || (p[1] - 0.2).abs() < 1e-12
    };
    let n = 3 * patch.nodes.len();
    for (order, field) in fields {
        let k = assemble(&patch, &Material::steel(), order)
            .unwrap()
            .stiffness
            .to_dense();
        let exact: Vec<f64> = (0..n)
            .map(|d| field(patch.nodes[d / 3][0], patch.nodes[d / 3][1])[d % 3])
            .collect();
        let (inner, outer): (Vec<usize>, Vec<usize>) =
            (0..n).partition(|&d| !on_boundary(patch.nodes[d / 3]));
        assert_eq!(
            inner.len(),
            3 * 9,
            "interior nodes: 1 corner, 4 mid-sides, 4 centres"
        );
        // K_ii u_i = −K_io u_o with the boundary held at the exact field.
        let k_ii = Mat::from_fn(inner.len(), inner.len(), |a, b| k[(inner[a], inner[b])]);
        let rhs = Mat::from_fn(inner.len(), 1, |a, _| {
            -outer
                .iter()
                .map(|&o| k[(inner[a], o)] * exact[o])
                .sum::<f64>()
        });
        let solved = k_ii.partial_piv_lu().solve(&rhs);
        let scale = exact.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let (worst, at) = inner
            .iter()
            .enumerate()
            .map(|(a, &d)| ((solved[(a, 0)] - exact[d]).abs(), d))
            .fold((0.0, 0), |m, x| if x.0 > m.0 { x } else { m });
        // Round-off only: the element must contain linear fields and integrate their
        // stresses exactly on straight-sided elements.
        assert!(
            worst < 1e-10 * scale,
            "n = {order}: error {worst:e} at DOF {at} (scale {scale:e})"
        );
    }
}

// ---------------------------------------------------------------------------------------
// Rigid-body modes of a free wheel.

#[test]
fn free_wheel_has_its_rigid_body_modes_at_zero_frequency() {
    let m = preset_mesh(0.02);
    let wheel = modal_analysis(
        &m,
        &Material::steel(),
        &options(2, 1000.0, HubBoundary::Free),
    )
    .unwrap();
    let by_order = |n: u32| -> Vec<&railnoise::wheel::WheelMode> {
        wheel.modes.iter().filter(|md| md.order == n).collect()
    };
    let first_flexible = wheel
        .modes
        .iter()
        .map(|md| md.natural_frequency)
        .filter(|&f| f > 1.0)
        .fold(f64::INFINITY, f64::min);
    for n in 0..=2u32 {
        let modes = by_order(n);
        let rigid = if n <= 1 { 2 } else { 0 };
        let f: Vec<f64> = modes.iter().map(|md| md.natural_frequency).collect();
        // Rigid: zero up to the solver's rounding, far below the first flexible mode.
        assert!(
            f[..rigid].iter().all(|&x| x < 1e-3 * first_flexible),
            "n = {n}: {f:?}"
        );
        assert!(
            f[rigid] > 0.1 * first_flexible,
            "n = {n}: only {rigid} rigid modes expected: {f:?}"
        );
    }
    // Mass normalisation of the rigid pair. Whatever basis of the zero eigenspace the solver
    // picks, Σ φ φᵀ over it is g G⁻¹ gᵀ, with g the rigid fields at the contact point and G
    // their Gram (mass) matrix. n = 0: translation W = 1 and rotation V = r are M-orthogonal
    // and the rotation has no axial motion, so Σ W² = 1/m. n = 1: translation (U, V) = (1, −1)
    // and tilt (U, W, V) = (z, −r, −z) are coupled by the wheel's axial centre of mass,
    // m z̄ = tᵀM ρ; the tilt has U = 0 at the contact point (z = 0), so
    // Σ U² = 1/(m − (tᵀMρ)²/ρᵀMρ): the wheel looks lighter when pushed off its centre of mass.
    let mass_n1 = assemble(&m, &Material::steel(), 1).unwrap().mass.to_dense();
    let field = |f: Field| -> Vec<f64> {
        (0..3 * m.nodes.len())
            .map(|d| f(m.nodes[d / 3][0], m.nodes[d / 3][1])[d % 3])
            .collect()
    };
    let translation = field(|_, _| [1.0, 0.0, -1.0]);
    let tilt = field(|r, z| [z, -r, -z]);
    let product = |a: &[f64], b: &[f64]| -> f64 {
        (0..a.len())
            .map(|i| a[i] * (0..b.len()).map(|j| mass_n1[(i, j)] * b[j]).sum::<f64>())
            .sum()
    };
    let (mt, coupling, jt) = (
        product(&translation, &translation),
        product(&translation, &tilt),
        product(&tilt, &tilt),
    );
    let effective = mt - coupling * coupling / jt;
    let mass = m.volume() * Material::steel().density;
    assert!(
        (mt / mass - 1.0).abs() < 1e-12,
        "translation mass {mt} vs {mass}"
    );
    let axial: f64 = by_order(0)[..2]
        .iter()
        .map(|md| md.contact_shape.axial.powi(2))
        .sum();
    let radial: f64 = by_order(1)[..2]
        .iter()
        .map(|md| md.contact_shape.radial.powi(2))
        .sum();
    // Tolerance: eigenvectors of the rigid pair are accurate to the solver's 1e-10 residual.
    for (what, value, expected) in [
        ("axial, n = 0", axial, 1.0 / mass),
        ("radial, n = 1", radial, 1.0 / effective),
    ] {
        assert!(
            (value / expected - 1.0).abs() < 1e-8,
            "{what}: Σφ² = {value:e}, expected {expected:e}"
        );
    }
}

#[test]
fn axle_mass_adds_a_rigid_mode_with_the_combined_mass() {
    let m = preset_mesh(0.02);
    let axle = 250.0;
    let wheel = modal_analysis(
        &m,
        &Material::steel(),
        &options(2, 1000.0, HubBoundary::Mass { mass: axle }),
    )
    .unwrap();
    let total = wheel.wheel_mass + axle;
    // Exactly one zero mode per order 0 and 1 (translation along and across the axle).
    for (n, direction) in [(0, ContactDirection::Axial), (1, ContactDirection::Radial)] {
        let zero: Vec<_> = wheel
            .modes
            .iter()
            .filter(|md| md.order == n && md.natural_frequency < 1.0)
            .collect();
        assert_eq!(zero.len(), 1, "n = {n}");
        let phi = match direction {
            ContactDirection::Axial => zero[0].contact_shape.axial,
            _ => zero[0].contact_shape.radial,
        };
        assert!(
            (phi * phi * total - 1.0).abs() < 1e-6,
            "n = {n}: φ² (m + M) = {}",
            phi * phi * total
        );
        // Far below the first wheel mode the receptance is the mass line −1/((m + M) ω²). The
        // flexible modes add their static compliance Σφ²/ω_n², a fraction ~(m + M) φ² (ω/ω_1)²
        // ≈ 600 · 0.01 · (1/150)² ≈ 3e-4 of it at 1 Hz (the n = 1 rocking mode near 150 Hz
        // with φ ≈ 0.1 kg^-1/2 axially is the largest).
        let omega = 2.0 * PI * 1.0;
        let h = wheel.receptance(omega, direction, direction);
        let mass_line = -1.0 / (total * omega * omega);
        assert!(
            (h.re / mass_line - 1.0).abs() < 1e-3,
            "n = {n}: {h} vs {mass_line}"
        );
    }
}
