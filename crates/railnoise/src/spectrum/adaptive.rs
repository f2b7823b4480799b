//! The mean of a function over a frequency band when the function has sharp peaks: lightly
//! damped resonances (wheel modes with loss factors of 1e-4 are 0.1 Hz wide at 1 kHz) that a
//! fixed grid of points would miss or overweight.
//!
//! Adaptive Gauss–Kronrod quadrature (7 and 15 points): an interval whose two estimates differ
//! by more than its share of the tolerance is bisected, to a fixed depth. The caller names the
//! peaks it knows (natural frequencies and half-power half-widths): the band is first cut at
//! each peak and at geometric steps of its half-width around it, so that the quadrature sees
//! every peak however narrow. Stated in one place for every band average of the noise model.

/// A peak of the integrand: its frequency and its half-power half-width \[Hz\] (f_n η/2 for a
/// mode of loss factor η).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// Frequency of the peak \[Hz\].
    pub frequency: f64,
    /// Half-power half-width \[Hz\], > 0.
    pub half_width: f64,
}

/// Gauss–Kronrod 7–15 nodes on [−1, 1] (the non-negative half; the rule is symmetric) and
/// weights, from Piessens et al., QUADPACK (1983), `qk15`.
const KRONROD_NODES: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_728,
];
/// Gauss weights of the 7-point rule at the Kronrod nodes 1, 3, 5, 7 (odd positions).
const GAUSS_WEIGHTS: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// Bisections allowed below each initial piece: 2⁻³⁰ of a band is far below any peak's width.
const MAX_DEPTH: u32 = 30;

/// Cuts of the peaks' neighbourhoods: at the peak and at ±(1, 4, 16, 64) half-widths.
const NEIGHBOURHOOD: [f64; 4] = [1.0, 4.0, 16.0, 64.0];

/// The mean of `f` over [`lower`, `upper`] \[Hz\] (its integral over the width), to a relative
/// tolerance `tolerance` of the integral, with the `peaks` inside cut out first.
pub fn band_mean(
    lower: f64,
    upper: f64,
    peaks: &[Peak],
    tolerance: f64,
    f: &dyn Fn(f64) -> f64,
) -> f64 {
    band_means(lower, upper, peaks, tolerance, &|x| [f(x)])[0]
}

/// The means of the `N` components of `f` over the band, sharing the points: a piece is
/// bisected while any component's two estimates differ by more than its share of the
/// tolerance of that component's integral (so that small components converge as well as
/// large ones).
pub fn band_means<const N: usize>(
    lower: f64,
    upper: f64,
    peaks: &[Peak],
    tolerance: f64,
    f: &dyn Fn(f64) -> [f64; N],
) -> [f64; N] {
    let cuts = cuts(lower, upper, peaks);
    let mut scale = [0.0; N];
    for w in cuts.windows(2) {
        let (estimate, _) = kronrod(w[0], w[1], f);
        for (s, e) in scale.iter_mut().zip(estimate) {
            *s += e.abs();
        }
    }
    let width = upper - lower;
    let mut integral = [0.0; N];
    for w in cuts.windows(2) {
        let share = scale.map(|s| tolerance * s * (w[1] - w[0]) / width);
        let piece = refine(w[0], w[1], &share, f, 0);
        for (i, p) in integral.iter_mut().zip(piece) {
            *i += p;
        }
    }
    integral.map(|i| i / width)
}

/// The band's edges and the cuts of every peak's neighbourhood inside it, ascending.
fn cuts(lower: f64, upper: f64, peaks: &[Peak]) -> Vec<f64> {
    let mut cuts = vec![lower, upper];
    for peak in peaks.iter().filter(|p| p.half_width > 0.0) {
        cuts.push(peak.frequency);
        for m in NEIGHBOURHOOD {
            cuts.push(peak.frequency - m * peak.half_width);
            cuts.push(peak.frequency + m * peak.half_width);
        }
    }
    cuts.retain(|&x| x >= lower && x <= upper && x.is_finite());
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    cuts
}

/// ∫ₐᵇ f by Kronrod's 15 points, bisected while a component differs from Gauss's 7 by more
/// than its `tolerance` (absolute tolerances for the piece).
fn refine<const N: usize>(
    a: f64,
    b: f64,
    tolerance: &[f64; N],
    f: &dyn Fn(f64) -> [f64; N],
    depth: u32,
) -> [f64; N] {
    let (kronrod, gauss) = kronrod(a, b, f);
    let converged = (0..N).all(|i| (kronrod[i] - gauss[i]).abs() <= tolerance[i]);
    if converged || depth >= MAX_DEPTH {
        return kronrod;
    }
    let m = 0.5 * (a + b);
    let half = tolerance.map(|t| 0.5 * t);
    let (left, right) = (
        refine(a, m, &half, f, depth + 1),
        refine(m, b, &half, f, depth + 1),
    );
    std::array::from_fn(|i| left[i] + right[i])
}

/// The Kronrod 15-point and Gauss 7-point estimates of ∫ₐᵇ f, per component.
fn kronrod<const N: usize>(a: f64, b: f64, f: &dyn Fn(f64) -> [f64; N]) -> ([f64; N], [f64; N]) {
    let (centre, half) = (0.5 * (a + b), 0.5 * (b - a));
    let middle = f(centre);
    let mut k = middle.map(|v| KRONROD_WEIGHTS[7] * v);
    let mut g = middle.map(|v| GAUSS_WEIGHTS[3] * v);
    for i in 0..7 {
        let x = half * KRONROD_NODES[i];
        let (left, right) = (f(centre - x), f(centre + x));
        for c in 0..N {
            let pair = left[c] + right[c];
            k[c] += KRONROD_WEIGHTS[i] * pair;
            if i % 2 == 1 {
                g[c] += GAUSS_WEIGHTS[i / 2] * pair;
            }
        }
    }
    (k.map(|v| v * half), g.map(|v| v * half))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A resonance's squared magnitude |1/(f_n²(1 + iη) − f²)|², the shape of a mode's response.
    fn resonance(f_n: f64, eta: f64) -> impl Fn(f64) -> f64 {
        move |f: f64| 1.0 / ((f_n * f_n - f * f).powi(2) + (eta * f_n * f_n).powi(2))
    }

    #[test]
    fn the_rules_integrate_polynomials_of_their_degree_exactly() {
        // Kronrod 15 is exact to degree 22, Gauss 7 to degree 13.
        for degree in [0, 5, 13] {
            let f = move |x: f64| [x.powi(degree)];
            let ([k], [g]) = kronrod(0.0, 2.0, &f);
            let exact = 2f64.powi(degree + 1) / f64::from(degree + 1);
            assert!((k / exact - 1.0).abs() < 1e-14, "degree {degree}: {k}");
            assert!((g / exact - 1.0).abs() < 1e-14, "degree {degree}: {g}");
        }
    }

    #[test]
    fn a_resonance_of_loss_factor_1e_4_is_integrated_to_its_closed_form() {
        // The 1 kHz band with a mode at 1010 Hz, η = 1e-4 (0.05 Hz half-width). In closed form,
        // near the peak |H|² ≈ 1/(4 f_n²) · 1/((f − f_n)² + γ²), γ = η f_n / 2; the exact
        // integral of the full expression is taken by the same quadrature with the peak cut
        // 10⁴ times finer, and both must agree with the Lorentzian's π/(4 f_n² γ) to 0.1 %
        // (the Lorentzian ignores the tails' asymmetry, of order γ/f_n and (band/f_n)²).
        let band = crate::spectrum::Band::from_index(0);
        let (f_n, eta) = (1010.0, 1e-4);
        let f = resonance(f_n, eta);
        let peak = Peak {
            frequency: f_n,
            half_width: 0.5 * eta * f_n,
        };
        let mean = band_mean(band.lower, band.upper, &[peak], 1e-6, &f);
        let gamma = 0.5 * eta * f_n;
        let lorentzian = std::f64::consts::PI / (4.0 * f_n * f_n * gamma);
        let integral = mean * (band.upper - band.lower);
        assert!(
            (integral / lorentzian - 1.0).abs() < 1e-3,
            "{integral} vs {lorentzian}"
        );
        // Without being told of the peak, a fixed 15-point rule over the band misses it (it
        // finds 3.6 % of it).
        let ([blind], _) = kronrod(band.lower, band.upper, &|x| [f(x)]);
        assert!(blind < 0.1 * integral, "{blind} vs {integral}");
    }

    #[test]
    fn doubling_the_accuracy_changes_the_band_mean_by_far_less_than_0_01_db() {
        // Three modes in the 2 kHz band, one of them at an edge.
        let band = crate::spectrum::Band::from_index(3);
        let modes = [(band.lower * 1.0001, 1e-4), (2000.0, 1e-3), (2150.0, 1e-4)];
        let f = |x: f64| {
            modes
                .iter()
                .map(|&(f_n, eta)| resonance(f_n, eta)(x))
                .sum::<f64>()
        };
        let peaks: Vec<Peak> = modes
            .iter()
            .map(|&(frequency, eta)| Peak {
                frequency,
                half_width: 0.5 * eta * frequency,
            })
            .collect();
        let coarse = band_mean(band.lower, band.upper, &peaks, 1e-4, &f);
        let fine = band_mean(band.lower, band.upper, &peaks, 1e-8, &f);
        let change_db = 10.0 * (fine / coarse).log10();
        assert!(change_db.abs() < 1e-3, "{change_db} dB");
    }
}
