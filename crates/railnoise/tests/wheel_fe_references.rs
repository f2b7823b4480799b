//! The finite-element wheel against analytical references and under mesh refinement.

mod common;

use std::f64::consts::PI;

use common::wheel_fe::{frequencies, options, preset_mesh};
use faer::Mat;
use railnoise::wheel::fe::{mesh, modal_analysis, HubBoundary, Material, SectionPolygon};
use railnoise::wheel::{ModalWheel, ModeFamily};

// ---------------------------------------------------------------------------------------
// Mesh convergence.

#[test]
fn frequencies_converge_under_mesh_refinement() {
    let sizes = [0.02, 0.01, 0.005];
    let runs: Vec<ModalWheel> = sizes
        .iter()
        .map(|&h| {
            modal_analysis(
                &preset_mesh(h),
                &Material::steel(),
                &options(2, 3500.0, HubBoundary::Fixed),
            )
            .unwrap()
        })
        .collect();
    let count = runs[2].modes.len();
    assert!(count >= 12, "{count} modes");
    for r in &runs {
        assert_eq!(
            r.modes.len(),
            count,
            "the same modes below 3.5 kHz on every mesh"
        );
    }
    let mut worst = (f64::INFINITY, 0);
    for i in 0..count {
        let f = [0, 1, 2].map(|k| runs[k].modes[i].natural_frequency);
        // Displacement elements approach from above (Rayleigh–Ritz).
        assert!(
            f[0] >= f[1] && f[1] >= f[2],
            "mode {i}: {f:?} not decreasing"
        );
        // Each halving of the element size must at least halve the change (rate > 1). The
        // asymptotic rate is about 1.4, set by corner singularities: where the clamped bore
        // meets the free hub faces (Williams' λ = 0.71, rate 2λ = 1.42) and at the flange
        // root (λ = 0.68); between these meshes it is still about 3 (docs/wheel-modes.md).
        let ratio = (f[0] - f[1]) / (f[1] - f[2]);
        if ratio < worst.0 {
            worst = (ratio, i);
        }
    }
    assert!(
        worst.0 > 2.0,
        "mode {}: change ratio {:.2} per halving",
        worst.1,
        worst.0
    );
}

// ---------------------------------------------------------------------------------------
// Analytical references.

/// Bessel functions of integer order from their integral representations.
mod bessel {
    use std::f64::consts::PI;

    /// Periodic trapezoid rule on [0, 2π) (exponentially accurate for smooth periodic f).
    fn periodic(f: impl Fn(f64) -> f64) -> f64 {
        let n = 256;
        (0..n)
            .map(|k| f(2.0 * PI * k as f64 / n as f64))
            .sum::<f64>()
            / n as f64
    }

    /// Composite Simpson rule on [a, b] with `n` (even) intervals.
    fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let h = (b - a) / n as f64;
        let inner: f64 = (1..n)
            .map(|k| f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (f(a) + f(b) + inner) * h / 3.0
    }

    /// J_n(x) = (1/2π) ∫ cos(nτ − x sin τ) dτ.
    pub fn j(n: i32, x: f64) -> f64 {
        periodic(|t| (n as f64 * t - x * t.sin()).cos())
    }

    /// I_n(x) = (1/2π) ∫ e^{x cos τ} cos nτ dτ.
    pub fn i(n: i32, x: f64) -> f64 {
        periodic(|t| (x * t.cos()).exp() * (n as f64 * t).cos())
    }

    /// K_n(x) = ∫₀^∞ e^{−x cosh t} cosh nt dt (even integrand: trapezoid on the whole line).
    pub fn k(n: i32, x: f64) -> f64 {
        let h = 0.01;
        let f = |t: f64| (-x * t.cosh()).exp() * (n as f64 * t).cosh();
        let tail: f64 = (1..)
            .map(|m| f(m as f64 * h))
            .take_while(|v| *v > 1e-300)
            .sum();
        h * (0.5 * f(0.0) + tail)
    }

    /// Y_n(x) = (1/π) ∫₀^π sin(x sin τ − nτ) dτ − (1/π) ∫₀^∞ (e^{nt} + (−1)ⁿ e^{−nt}) e^{−x sinh t} dt.
    pub fn y(n: i32, x: f64) -> f64 {
        let nf = n as f64;
        let first = simpson(|t| (x * t.sin() - nf * t).sin(), 0.0, PI, 2000);
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        // Beyond T the integrand is below e^{-40} of its size at 0.
        let upper = ((40.0 + nf.abs() * 10.0) / x).asinh() + 1.0;
        let second = simpson(
            |t| ((nf * t).exp() + sign * (-nf * t).exp()) * (-x * t.sinh()).exp(),
            0.0,
            upper,
            20000,
        );
        (first - second) / PI
    }

    /// Z_n and its first three derivatives for Z = J (kind 0), Y (1), I (2), K (3).
    pub fn with_derivatives(kind: usize, n: i32, x: f64) -> [f64; 4] {
        let z = |m: i32| match kind {
            0 => j(m, x),
            1 => y(m, x),
            2 => i(m, x),
            _ => k(m, x),
        };
        let (below, at, above) = (z(n - 1), z(n), z(n + 1));
        let nn = (n * n) as f64;
        // Recurrences for Z′ and the Bessel equation (ordinary or modified) for Z″, Z‴.
        let (d1, modified) = match kind {
            0 | 1 => ((below - above) / 2.0, false),
            2 => ((below + above) / 2.0, true),
            _ => (-(below + above) / 2.0, true),
        };
        let s = if modified { 1.0 } else { -1.0 };
        let d2 = -d1 / x + s * (1.0 + s * nn / (x * x)) * at;
        let d3 =
            -d2 / x + d1 / (x * x) + s * (1.0 + s * nn / (x * x)) * d1 - 2.0 * nn / x.powi(3) * at;
        [at, d1, d2, d3]
    }
}

#[test]
fn bessel_functions_match_tabulated_values() {
    // Reference values from SciPy 1.17 (scipy.special.jv, yv, iv, kv).
    let cases = [
        (bessel::j(0, 1.0), 0.7651976865579666),
        (bessel::j(1, 2.5), 0.4970941024642741),
        (bessel::y(0, 1.0), 0.088256964215677),
        (bessel::y(1, 2.5), 0.1459181379667858),
        (bessel::y(2, 0.45), -6.632104817896547),
        (bessel::i(0, 1.0), 1.2660658777520084),
        (bessel::i(1, 2.5), 2.5167162452887006),
        (bessel::k(0, 1.0), 0.42102443824070834),
        (bessel::k(1, 2.5), 0.07389081634774708),
        (bessel::k(2, 0.45), 9.419677397578104),
    ];
    for (i, (value, reference)) in cases.into_iter().enumerate() {
        assert!(
            (value - reference).abs() < 1e-10 * reference.abs(),
            "case {i}: {value} vs {reference}"
        );
    }
}

/// Lowest root k [1/m] of the Kirchhoff frequency equation of an annular plate clamped at
/// r = a and free at r = b, for n nodal diameters: the 4 × 4 determinant of the conditions
/// W = W′ = 0 at a and M_r = V_r = 0 at b on W = A J_n + B Y_n + C I_n + D K_n (kr).
fn clamped_free_plate_root(n: i32, a: f64, b: f64, nu: f64) -> f64 {
    let det = |k: f64| {
        let mut m = Mat::<f64>::zeros(4, 4);
        let nn = (n * n) as f64;
        for kind in 0..4 {
            let inner = bessel::with_derivatives(kind, n, k * a);
            let outer = bessel::with_derivatives(kind, n, k * b);
            // d/dr = k d/dx.
            let [w, w1, w2, w3] = [
                outer[0],
                k * outer[1],
                k * k * outer[2],
                k.powi(3) * outer[3],
            ];
            m[(0, kind)] = inner[0];
            m[(1, kind)] = k * inner[1];
            m[(2, kind)] = w2 + nu * (w1 / b - nn * w / (b * b));
            m[(3, kind)] = w3 + w2 / b - (1.0 + (2.0 - nu) * nn) * w1 / (b * b)
                + (3.0 - nu) * nn * w / b.powi(3);
        }
        m.determinant()
    };
    let (mut lo, mut f_lo) = (0.5, det(0.5));
    let step = 0.02;
    loop {
        let hi = lo + step;
        let f_hi = det(hi);
        if f_lo * f_hi < 0.0 {
            let (mut a_, mut b_) = (lo, hi);
            for _ in 0..60 {
                let mid = 0.5 * (a_ + b_);
                if det(mid) * det(a_) <= 0.0 {
                    b_ = mid;
                } else {
                    a_ = mid;
                }
            }
            return 0.5 * (a_ + b_);
        }
        (lo, f_lo) = (hi, f_hi);
        assert!(lo < 50.0, "no root found");
    }
}

#[test]
fn annular_plate_matches_kirchhoff_theory() {
    // Steel plate 10 mm thick from r = 0.1 m (clamped) to 0.5 m (free): thickness / width
    // 1/40, so shear deformation and rotary inertia, absent from Kirchhoff theory, change the
    // frequencies of these long-wavelength modes by well under 1 %.
    let (a, b, thickness) = (0.1, 0.5, 0.01);
    let steel = Material::steel();
    let plate = SectionPolygon {
        vertices: vec![[a, 0.0], [b, 0.0], [b, thickness], [a, thickness]],
        contact_point: [b, thickness / 2.0],
    };
    let wheel = modal_analysis(
        &mesh(&plate, 0.005).unwrap(),
        &steel,
        &options(2, 300.0, HubBoundary::Fixed),
    )
    .unwrap();
    let bending =
        steel.young_modulus * thickness.powi(3) / (12.0 * (1.0 - steel.poisson_ratio.powi(2)));
    let mut report = Vec::new();
    for n in 0..=2 {
        let k = clamped_free_plate_root(n, a, b, steel.poisson_ratio);
        let theory = k * k * (bending / (steel.density * thickness)).sqrt() / (2.0 * PI);
        let fe = frequencies(&wheel, n as u32, ModeFamily::Axial)[0];
        report.push((n, fe, theory, 100.0 * (fe / theory - 1.0)));
    }
    let worst = report.iter().fold(0.0f64, |m, r| m.max(r.3.abs()));
    assert!(
        worst < 2.0,
        "FE vs Kirchhoff (n, FE Hz, theory Hz, error %): {report:?}"
    );
}

#[test]
fn thin_ring_in_plane_modes_match_beam_theory() {
    // Square 10 mm section at mean radius 0.5 m: R/t = 50, so shear, rotary inertia and
    // curvature of the section, absent from the thin-ring formula, are O((nt/R)²) < 1 %.
    let (radius, t) = (0.5, 0.01);
    let steel = Material::steel();
    let ring = SectionPolygon {
        vertices: vec![
            [radius - t / 2.0, -t / 2.0],
            [radius + t / 2.0, -t / 2.0],
            [radius + t / 2.0, t / 2.0],
            [radius - t / 2.0, t / 2.0],
        ],
        contact_point: [radius + t / 2.0, 0.0],
    };
    let wheel = modal_analysis(
        &mesh(&ring, 0.0025).unwrap(),
        &steel,
        &options(4, 300.0, HubBoundary::Free),
    )
    .unwrap();
    let (area, second_moment) = (t * t, t.powi(4) / 12.0);
    let base = (steel.young_modulus * second_moment / (steel.density * area * radius.powi(4)))
        .sqrt()
        / (2.0 * PI);
    let mut report = Vec::new();
    for n in 2..=4u32 {
        let nf = n as f64;
        let theory = base * nf * (nf * nf - 1.0) / (nf * nf + 1.0).sqrt();
        let fe = frequencies(&wheel, n, ModeFamily::Radial)[0];
        report.push((n, fe, theory, 100.0 * (fe / theory - 1.0)));
    }
    let worst = report.iter().fold(0.0f64, |m, r| m.max(r.3.abs()));
    assert!(
        worst < 2.0,
        "FE vs thin ring (n, FE Hz, theory Hz, error %): {report:?}"
    );
}
