//! Relaxed vector fitting (Gustavsen & Semlyen 1999; Gustavsen 2006) of a strictly proper
//! rational function Σ rₙ/(s − pₙ) to frequency samples, with stable poles.
//!
//! Used by [`crate::track::fit`] to find the poles of eq. (7) before the fit is refined in
//! log-magnitude and phase. Everything here works in a scaled Laplace variable s̃ = s/ω_ref so
//! that poles and basis functions are of order one; the caller scales back.
//!
//! Each iteration solves one linear least-squares problem, σ(s) H(s) ≈ Σ cₙφₙ(s) with
//! σ(s) = d̃ + Σ c̃ₙφₙ(s), for the basis φₙ of partial fractions on the current poles; the zeros
//! of σ become the new poles. Poles that land in the right half-plane are reflected into the
//! left ("pole flipping"), which leaves |H| unchanged and keeps every iterate stable.

use faer::linalg::solvers::SolveLstsq;
use faer::Mat;
use num_complex::Complex64;

use crate::error::{Error, Result};

/// One real pole or one complex-conjugate pair of a real rational function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Pole {
    /// A real pole p < 0.
    Real(f64),
    /// The pair p, conj p, stored with Im p > 0.
    Pair(Complex64),
}

impl Pole {
    /// Number of real parameters (and of states) the pole carries.
    pub(crate) fn size(self) -> usize {
        match self {
            Pole::Real(_) => 1,
            Pole::Pair(_) => 2,
        }
    }
}

/// Real basis functions of the partial fractions at `s`: 1/(s − p) for a real pole,
/// 1/(s − p) + 1/(s − p̄) and i/(s − p) − i/(s − p̄) for a pair, so that real coefficients
/// (c₁, c₂) stand for the residue c₁ + i c₂ at p and its conjugate at p̄.
pub(crate) fn basis(s: Complex64, poles: &[Pole], out: &mut Vec<Complex64>) {
    out.clear();
    let i = Complex64::new(0.0, 1.0);
    for pole in poles {
        match *pole {
            Pole::Real(p) => out.push(1.0 / (s - p)),
            Pole::Pair(p) => {
                let a = 1.0 / (s - p);
                let b = 1.0 / (s - p.conj());
                out.push(a + b);
                out.push(i * a - i * b);
            }
        }
    }
}

/// Starting poles: lightly damped pairs (ζ = 1 %) log-spaced over the band [low, high] of s̃,
/// plus one real pole at the band's geometric centre when the order is odd.
pub(crate) fn starting_poles(order: usize, low: f64, high: f64) -> Vec<Pole> {
    let pairs = order / 2;
    let mut poles: Vec<Pole> = (0..pairs)
        .map(|j| {
            let t = if pairs == 1 {
                0.5
            } else {
                j as f64 / (pairs - 1) as f64
            };
            let omega = low * (high / low).powf(t);
            Pole::Pair(Complex64::new(-0.01 * omega, omega))
        })
        .collect();
    if order % 2 == 1 {
        poles.push(Pole::Real(-(low * high).sqrt()));
    }
    poles
}

/// Weighted samples of the function to fit: H(s̃ₖ) with weight wₖ on its error.
pub(crate) struct Samples<'a> {
    /// Scaled Laplace variable i ω/ω_ref at each sample.
    pub s: &'a [Complex64],
    /// The function at each sample.
    pub h: &'a [Complex64],
    /// Weight of each sample's error (1/|H| for a relative fit).
    pub weight: &'a [f64],
}

/// How the weighting function σ of vector fitting is normalised.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Normalisation {
    /// Relaxed (Gustavsen 2006): Re Σₖ σ(s̃ₖ) = K, with σ's constant term free.
    Relaxed,
    /// σ's constant term fixed at 1: each step is then one iteration of Sanathanan and
    /// Koerner (1963) written in partial fractions, B/A_prev − H·A/A_prev, with weights
    /// 1/|H|; its fixed point is the classic SK fit.
    Fixed,
}

/// Relocates `poles` by `iterations` steps of vector fitting, stopping early once the poles
/// no longer move (relative change below 1e-12).
///
/// # Errors
/// [`Error::Numerical`] if an eigenvalue problem fails.
pub(crate) fn relocate(
    samples: &Samples,
    mut poles: Vec<Pole>,
    iterations: usize,
    normalisation: Normalisation,
) -> Result<Vec<Pole>> {
    for _ in 0..iterations {
        let next = relocation_step(samples, &poles, normalisation)?;
        let settled = next.len() == poles.len()
            && next.iter().zip(&poles).all(|(a, b)| match (a, b) {
                (Pole::Real(x), Pole::Real(y)) => (x - y).abs() <= 1e-12 * x.abs(),
                (Pole::Pair(x), Pole::Pair(y)) => (x - y).norm() <= 1e-12 * x.norm(),
                _ => false,
            });
        poles = next;
        if settled {
            break;
        }
    }
    Ok(poles)
}

fn relocation_step(
    samples: &Samples,
    poles: &[Pole],
    normalisation: Normalisation,
) -> Result<Vec<Pole>> {
    let n: usize = poles.iter().map(|p| p.size()).sum();
    let k = samples.s.len();
    if normalisation == Normalisation::Fixed {
        return fixed_relocation_step(samples, poles, n, k);
    }
    let unknowns = 2 * n + 1;
    let mut matrix = Mat::<f64>::zeros(2 * k + 1, unknowns);
    let mut rhs = Mat::<f64>::zeros(2 * k + 1, 1);
    let mut phi = Vec::with_capacity(n);
    let mut sigma_sum = vec![0.0; n];
    let mut scale = 0.0;
    for (row, ((&s, &h), &w)) in samples
        .s
        .iter()
        .zip(samples.h)
        .zip(samples.weight)
        .enumerate()
    {
        basis(s, poles, &mut phi);
        for (col, &f) in phi.iter().enumerate() {
            let fitted = w * f;
            let sigma = -w * h * f;
            put(&mut matrix, row, k, col, fitted);
            put(&mut matrix, row, k, n + col, sigma);
            sigma_sum[col] += f.re;
        }
        put(&mut matrix, row, k, 2 * n, -w * h);
        scale += (w * h).norm_sqr();
    }
    // Relaxation (Gustavsen 2006): instead of fixing d̃ = 1, ask Re Σₖ σ(s̃ₖ) = K, which
    // excludes the trivial solution and lets d̃ float; weighted like an average sample.
    let scale = scale.sqrt() / k as f64;
    for (col, value) in sigma_sum.iter().enumerate() {
        matrix[(2 * k, n + col)] = scale * value;
    }
    matrix[(2 * k, 2 * n)] = scale * k as f64;
    rhs[(2 * k, 0)] = scale * k as f64;
    let x = solve_scaled(&matrix, &rhs);
    let d_tilde = x[2 * n];
    let c_tilde = &x[n..2 * n];
    // Zeros of σ: eigenvalues of A − b c̃ᵀ/d̃ for a real realisation (A, b) of the poles.
    let zeros = sigma_zeros(poles, c_tilde, d_tilde)?;
    Ok(classify(&zeros))
}

/// One Sanathanan–Koerner step: Σcφ − H Σc̃φ = H with weights w, σ = 1 + Σc̃φ.
fn fixed_relocation_step(
    samples: &Samples,
    poles: &[Pole],
    n: usize,
    k: usize,
) -> Result<Vec<Pole>> {
    let (matrix, rhs) = fitting_system(samples, poles, n, k, true);
    let x = solve_scaled(&matrix, &rhs);
    let zeros = sigma_zeros(poles, &x[n..2 * n], 1.0)?;
    Ok(classify(&zeros))
}

/// The weighted least-squares system w Σcφ ≈ w H on the basis of `poles` (real and imaginary
/// parts stacked), with, if `with_sigma`, the columns −w H φ of σ's coefficients after them.
fn fitting_system(
    samples: &Samples,
    poles: &[Pole],
    n: usize,
    k: usize,
    with_sigma: bool,
) -> (Mat<f64>, Mat<f64>) {
    let columns = if with_sigma { 2 * n } else { n };
    let mut matrix = Mat::<f64>::zeros(2 * k, columns);
    let mut rhs = Mat::<f64>::zeros(2 * k, 1);
    let mut phi = Vec::with_capacity(n);
    for (row, ((&s, &h), &w)) in samples
        .s
        .iter()
        .zip(samples.h)
        .zip(samples.weight)
        .enumerate()
    {
        basis(s, poles, &mut phi);
        for (col, &f) in phi.iter().enumerate() {
            put(&mut matrix, row, k, col, w * f);
            if with_sigma {
                put(&mut matrix, row, k, n + col, -w * h * f);
            }
        }
        rhs[(row, 0)] = (w * h).re;
        rhs[(k + row, 0)] = (w * h).im;
    }
    (matrix, rhs)
}

/// Writes the real and imaginary parts of a complex equation coefficient.
fn put(matrix: &mut Mat<f64>, row: usize, rows: usize, col: usize, value: Complex64) {
    matrix[(row, col)] = value.re;
    matrix[(rows + row, col)] = value.im;
}

/// Least squares with columns scaled to unit norm (the basis columns differ by orders of
/// magnitude between poles near and far from the band), via column-pivoted QR.
pub(crate) fn solve_scaled(matrix: &Mat<f64>, rhs: &Mat<f64>) -> Vec<f64> {
    let cols = matrix.ncols();
    let norms: Vec<f64> = (0..cols)
        .map(|j| {
            let norm = (0..matrix.nrows())
                .map(|i| matrix[(i, j)] * matrix[(i, j)])
                .sum::<f64>()
                .sqrt();
            if norm > 0.0 {
                norm
            } else {
                1.0
            }
        })
        .collect();
    let scaled = Mat::<f64>::from_fn(matrix.nrows(), cols, |i, j| matrix[(i, j)] / norms[j]);
    let solution = scaled.col_piv_qr().solve_lstsq(rhs);
    (0..cols).map(|j| solution[(j, 0)] / norms[j]).collect()
}

fn sigma_zeros(poles: &[Pole], c_tilde: &[f64], d_tilde: f64) -> Result<Vec<Complex64>> {
    let n = c_tilde.len();
    let mut a = Mat::<f64>::zeros(n, n);
    let mut b = vec![0.0; n];
    let mut at = 0;
    for pole in poles {
        match *pole {
            Pole::Real(p) => {
                a[(at, at)] = p;
                b[at] = 1.0;
            }
            Pole::Pair(p) => {
                a[(at, at)] = p.re;
                a[(at, at + 1)] = p.im;
                a[(at + 1, at)] = -p.im;
                a[(at + 1, at + 1)] = p.re;
                b[at] = 2.0;
            }
        }
        at += pole.size();
    }
    let shifted = Mat::<f64>::from_fn(n, n, |i, j| a[(i, j)] - b[i] * c_tilde[j] / d_tilde);
    shifted
        .eigenvalues()
        .map_err(|e| Error::Numerical(format!("vector fitting pole relocation: {e:?}")))
}

/// Sorts eigenvalues into real poles and conjugate pairs, reflecting unstable ones into the
/// left half-plane. A root whose imaginary part is below 1e-9 of its modulus is taken as real.
pub(crate) fn classify(roots: &[Complex64]) -> Vec<Pole> {
    let mut poles = Vec::new();
    for &root in roots {
        let flipped = Complex64::new(-root.re.abs(), root.im);
        if flipped.im.abs() <= 1e-9 * flipped.norm() {
            poles.push(Pole::Real(flipped.re.min(-f64::MIN_POSITIVE)));
        } else if flipped.im > 0.0 {
            poles.push(Pole::Pair(flipped));
        }
    }
    poles
}

/// Residues of the strictly proper fit Σ cₙφₙ on fixed poles, by weighted least squares:
/// the real coefficients in the order of [`basis`].
pub(crate) fn residues(samples: &Samples, poles: &[Pole]) -> Vec<f64> {
    let n: usize = poles.iter().map(|p| p.size()).sum();
    let (matrix, rhs) = fitting_system(samples, poles, n, samples.s.len(), false);
    solve_scaled(&matrix, &rhs)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Σ cₙφₙ(s) for the coefficients of [`residues`].
    fn evaluate(s: Complex64, poles: &[Pole], coefficients: &[f64]) -> Complex64 {
        let mut phi = Vec::with_capacity(coefficients.len());
        basis(s, poles, &mut phi);
        phi.iter().zip(coefficients).map(|(f, c)| f * c).sum()
    }

    #[test]
    fn recovers_an_exactly_rational_function() {
        // H = 2/(s + 0.5) + (1 + 3i)/(s − p) + conj, p = −0.1 + 2i: the fit must find the
        // poles to rounding, from starting poles that are nowhere near them.
        let p = Complex64::new(-0.1, 2.0);
        let r = Complex64::new(1.0, 3.0);
        let truth = |s: Complex64| 2.0 / (s + 0.5) + r / (s - p) + r.conj() / (s - p.conj());
        let s: Vec<Complex64> = (0..100)
            .map(|j| Complex64::new(0.0, 0.1 * 100f64.powf(j as f64 / 99.0)))
            .collect();
        let h: Vec<Complex64> = s.iter().map(|&s| truth(s)).collect();
        let weight: Vec<f64> = h.iter().map(|h| 1.0 / h.norm()).collect();
        let samples = Samples {
            s: &s,
            h: &h,
            weight: &weight,
        };
        let poles = relocate(
            &samples,
            starting_poles(3, 0.1, 10.0),
            10,
            Normalisation::Relaxed,
        )
        .unwrap();
        let coefficients = residues(&samples, &poles);
        for &si in &s {
            let error = (evaluate(si, &poles, &coefficients) - truth(si)).norm() / truth(si).norm();
            assert!(error < 1e-9, "at s = {si}: {error:e}");
        }
    }

    #[test]
    fn unstable_roots_are_reflected() {
        let poles = classify(&[
            Complex64::new(0.3, 1.0),
            Complex64::new(0.3, -1.0),
            Complex64::new(2.0, 0.0),
        ]);
        assert_eq!(
            poles,
            vec![Pole::Pair(Complex64::new(-0.3, 1.0)), Pole::Real(-2.0)]
        );
    }
}
