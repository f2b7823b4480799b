//! Acceptance checks of the exact track receptance: the Timoshenko rail on a continuous
//! pad–sleeper–ballast foundation of section 3.2 (Table 1, the solid line of Fig. 6).

mod common;

use std::f64::consts::PI;

use common::track::{band, mismatch, omega, relative_error};
use num_complex::Complex64;
use railnoise::track::{
    fit_track, BeamTheory, FitBand, FitOptions, Foundation, RationalReceptance, TrackParameters,
};

// ---------------------------------------------------------------------------------------------
// Oracle: the wavenumber integral α(x) = (1/π) ∫₀^∞ W(k) cos(kx) dk, W from the beam equations.
// ---------------------------------------------------------------------------------------------

/// W(k) of the rail under a unit force, solved from the 2×2 system of the transformed beam
/// equations (Timoshenko) or the single equation (Euler–Bernoulli); K(ω) built from Table 1's
/// layers directly. Independent of the library's dispersion roots.
fn spectrum(track: &TrackParameters, frequency_hz: f64, k: f64) -> Complex64 {
    let w = omega(frequency_hz);
    let c = |s: f64, eta: f64| Complex64::new(s, s * eta);
    let pad = c(track.pad_stiffness, track.pad_loss_factor);
    let ballast = c(track.ballast_stiffness, track.ballast_loss_factor);
    let sleeper = match track.foundation {
        Foundation::PadSleeperBallast => track.sleeper_mass * w * w,
        Foundation::Winkler => 0.0,
        other => panic!("no independent receptance for {other:?}"),
    };
    let foundation = 1.0 / (1.0 / pad + 1.0 / (ballast - sleeper));
    let ei = c(
        track.rail_youngs_modulus * track.rail_second_moment_of_area,
        track.rail_loss_factor,
    );
    let mass = track.rail_density * track.rail_area;
    match track.beam_theory {
        BeamTheory::EulerBernoulli => 1.0 / (ei * k.powi(4) + foundation - mass * w * w),
        BeamTheory::Timoshenko => {
            let kga = c(
                track.rail_shear_coefficient * track.rail_shear_modulus * track.rail_area,
                track.rail_loss_factor,
            );
            let rotary = track.rail_density * track.rail_second_moment_of_area * w * w;
            let i = Complex64::new(0.0, 1.0);
            // [κGA k² + K − ρAω²,  −ik κGA; ik κGA,  EI k² + κGA − ρIω²] [W, Ψ] = [1, 0]
            let m11 = kga * k * k + foundation - mass * w * w;
            let m12 = -i * k * kga;
            let m21 = i * k * kga;
            let m22 = ei * k * k + kga - rotary;
            m22 / (m11 * m22 - m12 * m21)
        }
        other => panic!("no independent receptance for {other:?}"),
    }
}

/// Coefficients (a₁, a₂) of W(k) ≈ a₁/k² + a₂/k⁴ at large k, from the large-k expansion of
/// the same 2×2 system.
fn asymptote(track: &TrackParameters, frequency_hz: f64) -> (Complex64, Complex64) {
    let w = omega(frequency_hz);
    let c = |s: f64, eta: f64| Complex64::new(s, s * eta);
    let pad = c(track.pad_stiffness, track.pad_loss_factor);
    let ballast = c(track.ballast_stiffness, track.ballast_loss_factor);
    let sleeper = match track.foundation {
        Foundation::PadSleeperBallast => track.sleeper_mass * w * w,
        Foundation::Winkler => 0.0,
        other => panic!("no independent receptance for {other:?}"),
    };
    let net = 1.0 / (1.0 / pad + 1.0 / (ballast - sleeper))
        - track.rail_density * track.rail_area * w * w;
    let ei = c(
        track.rail_youngs_modulus * track.rail_second_moment_of_area,
        track.rail_loss_factor,
    );
    match track.beam_theory {
        BeamTheory::EulerBernoulli => (Complex64::new(0.0, 0.0), 1.0 / ei),
        BeamTheory::Timoshenko => {
            let kga = c(
                track.rail_shear_coefficient * track.rail_shear_modulus * track.rail_area,
                track.rail_loss_factor,
            );
            let q = kga - track.rail_density * track.rail_second_moment_of_area * w * w;
            // W = (EI k² + q) / (κGA EI k⁴ + (EI net − κGA ρIω²) k² + …)
            let c4 = kga * ei;
            let c2 = ei * net - kga * (kga - q);
            (ei / c4, q / c4 - ei * c2 / (c4 * c4))
        }
        other => panic!("no independent receptance for {other:?}"),
    }
}

/// 15-point Gauss–Kronrod rule on [a, b]: (Kronrod estimate, |Kronrod − Gauss|).
fn gauss_kronrod(f: &dyn Fn(f64) -> Complex64, a: f64, b: f64) -> (Complex64, f64) {
    const XK: [f64; 8] = [
        0.991_455_371_120_812_6,
        0.949_107_912_342_758_5,
        0.864_864_423_359_769_1,
        0.741_531_185_599_394_4,
        0.586_087_235_467_691_1,
        0.405_845_151_377_397_2,
        0.207_784_955_007_898_5,
        0.0,
    ];
    const WK: [f64; 8] = [
        0.022_935_322_010_529_22,
        0.063_092_092_629_978_55,
        0.104_790_010_322_250_2,
        0.140_653_259_715_525_9,
        0.169_004_726_639_267_9,
        0.190_350_578_064_785_4,
        0.204_432_940_075_298_9,
        0.209_482_141_084_727_8,
    ];
    const WG: [f64; 4] = [
        0.129_484_966_168_869_7,
        0.279_705_391_489_276_7,
        0.381_830_050_505_118_9,
        0.417_959_183_673_469_4,
    ];
    let centre = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let mut kronrod = Complex64::new(0.0, 0.0);
    let mut gauss = Complex64::new(0.0, 0.0);
    for (j, (&x, &wk)) in XK.iter().zip(&WK).enumerate() {
        let values = if x == 0.0 {
            let v = f(centre);
            [v, Complex64::new(0.0, 0.0)]
        } else {
            [f(centre - half * x), f(centre + half * x)]
        };
        let pair = values[0] + values[1];
        kronrod += wk * pair;
        if j % 2 == 1 {
            gauss += WG[j / 2] * pair;
        }
    }
    (kronrod * half, ((kronrod - gauss) * half).norm())
}

fn adaptive(
    f: &dyn Fn(f64) -> Complex64,
    a: f64,
    b: f64,
    tolerance: f64,
    depth: usize,
) -> Complex64 {
    let (value, error) = gauss_kronrod(f, a, b);
    if error <= tolerance || depth == 0 {
        return value;
    }
    let middle = 0.5 * (a + b);
    adaptive(f, a, middle, tolerance / 2.0, depth - 1)
        + adaptive(f, middle, b, tolerance / 2.0, depth - 1)
}

/// α(x) by quadrature: the large-k asymptote a₁/(k² + c²) + b₂/(k² + c²)² (b₂ = a₂ + a₁c²) is
/// subtracted and integrated in closed form, ∫₀^∞ cos kx/(k² + c²) dk = π e^{−cx}/(2c) and
/// ∫₀^∞ cos kx/(k² + c²)² dk = π(1 + cx)e^{−cx}/(4c³); the remainder decays as k⁻⁶ and is
/// integrated to k = 2000 rad/m (its tail beyond is below 1e-10 of α) on unit panels with
/// adaptive 15-point Gauss–Kronrod.
fn wavenumber_integral(track: &TrackParameters, frequency_hz: f64, x: f64) -> Complex64 {
    let (a1, a2) = asymptote(track, frequency_hz);
    let c = 1.0;
    let b2 = a2 + a1 * c * c;
    let remainder = |k: f64| {
        let d = k * k + c * c;
        (spectrum(track, frequency_hz, k) - a1 / d - b2 / (d * d)) * (k * x).cos()
    };
    let scale = spectrum(track, frequency_hz, 0.0).norm().max(a1.norm());
    let mut integral = Complex64::new(0.0, 0.0);
    for panel in 0..2000 {
        let a = panel as f64;
        integral += adaptive(&remainder, a, a + 1.0, 1e-13 * scale, 30);
    }
    let closed = a1 * PI * (-c * x).exp() / (2.0 * c)
        + b2 * PI * (1.0 + c * x) * (-c * x).exp() / (4.0 * c.powi(3));
    (integral + closed) / PI
}

#[test]
fn exact_receptance_matches_the_wavenumber_integral() {
    // 1e-6 (acceptance): the closed form is exact, so any difference is the oracle's
    // quadrature error (~1e-9 here) or a wrong root or residue (an error of order one).
    let variants = [
        ("Timoshenko", TrackParameters::table_1()),
        (
            "Euler-Bernoulli",
            TrackParameters {
                beam_theory: BeamTheory::EulerBernoulli,
                ..TrackParameters::table_1()
            },
        ),
        (
            "Timoshenko/Winkler",
            TrackParameters {
                foundation: Foundation::Winkler,
                ..TrackParameters::table_1()
            },
        ),
    ];
    let mut worst = (0.0, String::new());
    for (name, track) in &variants {
        for f in [10.0, 100.0, 1000.0, 5000.0] {
            for x in [0.0, 0.6, 3.0] {
                let exact = track.transfer_receptance(f, x);
                let oracle = wavenumber_integral(track, f, x);
                let error = relative_error(exact, oracle);
                if error > worst.0 {
                    worst = (
                        error,
                        format!("{name}, {f} Hz, x = {x} m: {exact} vs {oracle}"),
                    );
                }
            }
        }
    }
    println!("worst relative error {:.3e} ({})", worst.0, worst.1);
    assert!(
        worst.0 <= 1e-6,
        "worst relative error {:.3e} at {}",
        worst.0,
        worst.1
    );
}

// ---------------------------------------------------------------------------------------------
// Static limit
// ---------------------------------------------------------------------------------------------

fn euler_bernoulli() -> TrackParameters {
    TrackParameters {
        beam_theory: BeamTheory::EulerBernoulli,
        ..TrackParameters::table_1()
    }
}

/// β/(2k), β⁴ = k/(4EI), with the complex static foundation and bending stiffnesses.
fn winkler_closed_form(track: &TrackParameters) -> Complex64 {
    let k = track.foundation_stiffness(0.0);
    let ei = Complex64::new(
        track.rail_youngs_modulus * track.rail_second_moment_of_area,
        track.rail_youngs_modulus * track.rail_second_moment_of_area * track.rail_loss_factor,
    );
    let beta = (k / (4.0 * ei)).powf(0.25);
    beta / (2.0 * k)
}

#[test]
fn euler_bernoulli_static_limit_is_the_winkler_beam() {
    let track = euler_bernoulli();
    let closed = winkler_closed_form(&track);
    // At 0 Hz: the same formula by another route; rounding only (1e-13).
    let at_zero = relative_error(track.point_receptance(0.0), closed);
    // Approaching 0 Hz the receptance converges at the rate of the neglected inertia,
    // (m_s + ρA) ω²/k ≈ 1.5e-5 at 0.1 Hz: the error must shrink 100-fold per decade.
    let at_01 = relative_error(track.point_receptance(0.1), closed);
    let at_001 = relative_error(track.point_receptance(0.01), closed);
    println!("EB static: {at_zero:.2e} at 0 Hz, {at_01:.2e} at 0.1 Hz, {at_001:.2e} at 0.01 Hz");
    assert!(at_zero < 1e-13, "{at_zero:e}");
    assert!(
        at_01 < 1e-4 && at_001 < at_01 / 50.0,
        "{at_01:e}, {at_001:e}"
    );
}

/// The static receptance of a Timoshenko beam on a Winkler foundation k, in closed form.
///
/// The transformed static equations give W(ξ) = (1 + aξ²)/(EIξ⁴ + kaξ² + k) with a = EI/κGA,
/// and ∫₀^∞ dξ/(Pξ⁴ + Qξ² + R) = π/(2√R √(Q + 2√(PR))), ∫₀^∞ ξ² dξ/(…) = π/(2√P √(Q + 2√(PR))),
/// so α(0) = (1/√k + a/√EI) / (2 √(ka + 2√(EI k))). For a → 0 it is β/(2k).
fn timoshenko_static_closed_form(track: &TrackParameters) -> Complex64 {
    let k = track.foundation_stiffness(0.0);
    let bending = Complex64::new(
        track.rail_youngs_modulus * track.rail_second_moment_of_area,
        0.0,
    ) * Complex64::new(1.0, track.rail_loss_factor);
    let shear = Complex64::new(
        track.rail_shear_coefficient * track.rail_shear_modulus * track.rail_area,
        0.0,
    ) * Complex64::new(1.0, track.rail_loss_factor);
    let a = bending / shear;
    (1.0 / k.sqrt() + a / bending.sqrt()) / (2.0 * (k * a + 2.0 * (bending * k).sqrt()).sqrt())
}

#[test]
fn timoshenko_static_limit_is_the_shear_corrected_winkler_beam() {
    // As f → 0 the Timoshenko receptance tends to the closed form above, not to β/(2k): the
    // rail's shear deflection adds to the bending one. Table 1's κ = 0.4 makes the rail soft
    // in shear, and the excess over β/(2k) is 7 % (docs/validation.md, §2); only for a
    // shear-stiff rail (κGA → ∞) does the Timoshenko value tend to β/(2k).
    for track in [
        TrackParameters::table_1(),
        TrackParameters::table_1().undamped(),
    ] {
        let at_zero = track.point_receptance(0.0);
        let error = relative_error(at_zero, timoshenko_static_closed_form(&track));
        // Closed forms on both sides: rounding only.
        assert!(error < 1e-12, "{error:e}");
        let excess =
            at_zero.norm() / winkler_closed_form(&euler_bernoulli_like(&track)).norm() - 1.0;
        println!(
            "Timoshenko static excess over beta/(2k): {:.2} %",
            100.0 * excess
        );
        // And the static limit is approached smoothly (inertia terms ∝ ω²).
        let near = relative_error(track.point_receptance(0.01), at_zero);
        assert!(near < 1e-7, "{near:e}");
    }
    let stiff = TrackParameters {
        rail_shear_modulus: 0.77e11 * 1e6,
        ..TrackParameters::table_1()
    };
    let error = relative_error(
        stiff.point_receptance(0.0),
        winkler_closed_form(&euler_bernoulli()),
    );
    assert!(error < 1e-5, "shear-stiff rail: {error:e}");
}

/// The same track with an Euler–Bernoulli rail.
fn euler_bernoulli_like(track: &TrackParameters) -> TrackParameters {
    TrackParameters {
        beam_theory: BeamTheory::EulerBernoulli,
        ..track.clone()
    }
}

// ---------------------------------------------------------------------------------------------
// Table 1 track against Fig. 6
// ---------------------------------------------------------------------------------------------

#[test]
fn table_1_track_matches_fig_6() {
    // Acceptance: 2.5 dB and 10°, the accuracy of the paper's own fit (the dashed line of
    // Fig. 6 is drawn "in good agreement" with the solid line over 50–5000 Hz).
    let track = TrackParameters::table_1();
    let paper = RationalReceptance::wu_thompson_2002();
    let frequencies = band(50.0, 5000.0, 400);
    let m = mismatch(
        &frequencies,
        |f| track.point_receptance(f),
        |f| paper.receptance(omega(f)),
    );
    println!(
        "Table 1 vs Fig. 6: {:.2} dB at {:.0} Hz, {:.2} deg at {:.0} Hz",
        m.db, m.db_at_hz, m.deg, m.deg_at_hz
    );
    assert!(
        m.db <= 2.5 && m.deg <= 10.0,
        "{:.2} dB at {:.0} Hz, {:.2} deg at {:.0} Hz",
        m.db,
        m.db_at_hz,
        m.deg,
        m.deg_at_hz
    );
}

#[test]
fn bad_track_parameters_are_rejected_naming_the_field() {
    let track = TrackParameters::table_1();
    let cases: [(&str, TrackParameters); 7] = [
        (
            "pad_stiffness",
            TrackParameters {
                pad_stiffness: 0.0,
                ..track.clone()
            },
        ),
        (
            "sleeper_mass",
            TrackParameters {
                sleeper_mass: -270.0,
                ..track.clone()
            },
        ),
        (
            "rail_youngs_modulus",
            TrackParameters {
                rail_youngs_modulus: 0.0,
                ..track.clone()
            },
        ),
        (
            "rail_area",
            TrackParameters {
                rail_area: -1.0,
                ..track.clone()
            },
        ),
        (
            "rail_second_moment_of_area",
            TrackParameters {
                rail_second_moment_of_area: 0.0,
                ..track.clone()
            },
        ),
        (
            "rail_shear_coefficient",
            TrackParameters {
                rail_shear_coefficient: 0.0,
                ..track.clone()
            },
        ),
        (
            "pad_loss_factor",
            TrackParameters {
                pad_loss_factor: -0.25,
                ..track.clone()
            },
        ),
    ];
    for (field, bad) in cases {
        let message = fit_track(&bad, &FitBand::paper(), &FitOptions::default())
            .unwrap_err()
            .to_string();
        assert!(message.starts_with(field), "{field}: {message}");
    }
}
