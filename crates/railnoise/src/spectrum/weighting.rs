//! The A frequency weighting of IEC 61672-1:2013, Annex E.

/// Pole frequencies f₁, f₂, f₃, f₄ of the A-weighting [Hz], from their exact expressions.
///
/// Annex E.4: f_r = 1000 Hz, f_L = 10^1.5 Hz, f_H = 10^3.9 Hz, D = √½,
/// b = [f_r² + f_L² f_H²/f_r² − D (f_L² + f_H²)]/(1 − D), c = f_L² f_H²,
/// f₁,₄ = √[(−b ∓ √(b² − 4c))/2] (20.60 and 12 194 Hz); f_A = 10^2.45 Hz,
/// f₂,₃ = f_A (3 ∓ √5)/2 (107.7 and 737.9 Hz).
fn poles() -> [f64; 4] {
    let (fr, fl, fh) = (1000.0f64, 10f64.powf(1.5), 10f64.powf(3.9));
    let d = 0.5f64.sqrt();
    let b = (fr * fr + fl * fl * fh * fh / (fr * fr) - d * (fl * fl + fh * fh)) / (1.0 - d);
    let c = fl * fl * fh * fh;
    let root = (b * b - 4.0 * c).sqrt();
    let fa = 10f64.powf(2.45);
    let sqrt5 = 5f64.sqrt();
    [
        ((-b - root) / 2.0).sqrt(),
        fa * (3.0 - sqrt5) / 2.0,
        fa * (3.0 + sqrt5) / 2.0,
        ((-b + root) / 2.0).sqrt(),
    ]
}

/// The A-weighting without its normalisation [dB], eq. (E.6) with A₁₀₀₀ = 0.
fn unnormalised(frequency: f64, [f1, f2, f3, f4]: [f64; 4]) -> f64 {
    let f2_ = frequency * frequency;
    let gain = f4 * f4 * f2_ * f2_
        / ((f2_ + f1 * f1) * (f2_ + f2 * f2).sqrt() * (f2_ + f3 * f3).sqrt() * (f2_ + f4 * f4));
    20.0 * gain.log10()
}

/// The A-weighting A(f) \[dB\] at a frequency \[Hz\], IEC 61672-1:2013 eq. (E.6).
///
/// Normalised so that A(1000 Hz) = 0 exactly (the standard's A₁₀₀₀ = −2.000 dB is this
/// normalisation rounded). The weighting of a one-third-octave band is taken at its exact
/// mid-band frequency, as the standard's Table 3 is.
pub fn a_weighting_db(frequency_hz: f64) -> f64 {
    let poles = poles();
    unnormalised(frequency_hz, poles) - unnormalised(1000.0, poles)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poles_and_normalisation() {
        let [f1, f2, f3, f4] = poles();
        assert!((f1 - 20.598_997).abs() < 1e-5, "{f1}");
        assert!((f2 - 107.652_65).abs() < 1e-4, "{f2}");
        assert!((f3 - 737.862_23).abs() < 1e-4, "{f3}");
        assert!((f4 - 12_194.217).abs() < 1e-3, "{f4}");
        assert!((unnormalised(1000.0, poles()) + 2.0).abs() < 1e-3);
        assert_eq!(a_weighting_db(1000.0), 0.0);
    }
}
