//! Hankel functions of the second kind (outgoing waves under e^{iωt}).
//!
//! The cylindrical ones come from the Bessel functions J₀, J₁, Jₙ, Y₀, Y₁ of `libm` (the
//! fdlibm algorithms, accurate to a few ulp); the spherical ones are the closed finite series,
//! which no maintained crate provides for complex output.

use num_complex::Complex64;

/// H₀⁽²⁾(x) = J₀(x) − i Y₀(x), x > 0.
pub(crate) fn hankel2_0(x: f64) -> Complex64 {
    Complex64::new(libm::j0(x), -libm::y0(x))
}

/// H₁⁽²⁾(x) = J₁(x) − i Y₁(x), x > 0.
pub(crate) fn hankel2_1(x: f64) -> Complex64 {
    Complex64::new(libm::j1(x), -libm::y1(x))
}

/// J_n(x) of integer order n ≥ 0.
pub(crate) fn bessel_j(n: usize, x: f64) -> f64 {
    libm::jn(n as i32, x)
}

/// Spherical Hankel function of the second kind h_n⁽²⁾(x) = j_n(x) − i y_n(x), x > 0, by
/// its closed series h_n⁽²⁾(x) = i^{n+1} (e^{−ix}/x) Σ_{m=0}^{n} (n+m)! / (m! (n−m)!) (−i/(2x))^m
/// (the complex conjugate of DLMF 10.49.6 for real x).
pub(crate) fn spherical_hankel2(n: usize, x: f64) -> Complex64 {
    let mut term = Complex64::new(1.0, 0.0);
    let mut sum = term;
    let step = Complex64::new(0.0, -1.0 / (2.0 * x));
    for m in 0..n {
        // a_{m+1}/a_m = (n+m+1)(n−m) / (m+1).
        let ratio = ((n + m + 1) * (n - m)) as f64 / (m + 1) as f64;
        term *= step * ratio;
        sum += term;
    }
    Complex64::i().powu(n as u32 + 1) * Complex64::from_polar(1.0 / x, -x) * sum
}

/// The derivative h_n⁽²⁾′(x): −h₁ for n = 0, h_{n−1} − (n+1) h_n / x otherwise (DLMF 10.51.2).
pub(crate) fn spherical_hankel2_derivative(n: usize, x: f64) -> Complex64 {
    if n == 0 {
        -spherical_hankel2(1, x)
    } else {
        spherical_hankel2(n - 1, x) - spherical_hankel2(n, x) * ((n + 1) as f64 / x)
    }
}

#[cfg(test)]
mod tests {
    // mpmath's digits as printed, beyond f64's.
    #![allow(clippy::excessive_precision)]

    use super::*;

    // Reference values from mpmath (20 digits), Python `besselj`, `bessely` and, for the
    // spherical ones, √(π/2x) J_{n+½}, √(π/2x) Y_{n+½}. Tolerance 1e-10 absolute: the values
    // are of order one and the algorithms are accurate to ~1e-15.
    const TOLERANCE: f64 = 1e-10;

    #[test]
    fn cylindrical_hankel_functions_match_tabulated_values() {
        // (x, J₀, J₁, Y₀, Y₁)
        let table = [
            (
                0.5,
                0.938_469_807_240_812_9,
                0.242_268_457_674_873_89,
                -0.444_518_733_506_706_56,
                -1.471_472_392_670_243_1,
            ),
            (
                1.0,
                0.765_197_686_557_966_55,
                0.440_050_585_744_933_52,
                0.088_256_964_215_676_958,
                -0.781_212_821_300_288_72,
            ),
            (
                5.0,
                -0.177_596_771_314_338_30,
                -0.327_579_137_591_465_22,
                -0.308_517_625_249_033_78,
                0.147_863_143_391_226_84,
            ),
            (
                30.0,
                -0.086_367_983_581_040_211,
                -0.118_751_062_616_622_94,
                -0.117_295_731_686_664_03,
                0.084_425_570_661_747_235,
            ),
        ];
        for (x, j0, j1, y0, y1) in table {
            let (h0, h1) = (hankel2_0(x), hankel2_1(x));
            let worst = [h0.re - j0, h0.im + y0, h1.re - j1, h1.im + y1]
                .iter()
                .fold(0.0_f64, |w, e| w.max(e.abs()));
            assert!(worst < TOLERANCE, "x = {x}: worst error {worst:e}");
            assert!((bessel_j(1, x) - j1).abs() < TOLERANCE);
        }
        // J₂(5) = 0.046565116277752215 (mpmath).
        assert!((bessel_j(2, 5.0) - 0.046_565_116_277_752_215).abs() < TOLERANCE);
    }

    #[test]
    fn spherical_hankel_functions_match_their_elementary_forms() {
        // j₀ = sin x / x, y₀ = −cos x / x, j₁ = sin x/x² − cos x/x, y₁ = −cos x/x² − sin x/x.
        for x in [0.3, 1.0, 2.0, std::f64::consts::PI, 7.5] {
            let (s, c) = x.sin_cos();
            let h0 = Complex64::new(s / x, c / x);
            let h1 = Complex64::new(s / (x * x) - c / x, c / (x * x) + s / x);
            assert!((spherical_hankel2(0, x) - h0).norm() < TOLERANCE);
            assert!((spherical_hankel2(1, x) - h1).norm() < TOLERANCE);
        }
        // h₂⁽²⁾(2) and h₂⁽²⁾′(2) from mpmath: j₂(2) = 0.19844794905714658,
        // y₂(2) = −0.73399142468765407, j₂′(2) = 0.13772585139427175, y₂′(2) = 0.75037513275542585.
        let h2 = spherical_hankel2(2, 2.0);
        assert!((h2.re - 0.198_447_949_057_146_58).abs() < TOLERANCE);
        assert!((h2.im - 0.733_991_424_687_654_07).abs() < TOLERANCE);
        let d2 = spherical_hankel2_derivative(2, 2.0);
        assert!((d2.re - 0.137_725_851_394_271_75).abs() < TOLERANCE);
        assert!((d2.im + 0.750_375_132_755_425_85).abs() < TOLERANCE);
    }
}
