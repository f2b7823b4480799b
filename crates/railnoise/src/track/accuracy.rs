//! How far one receptance is from another over a set of frequencies: the error measures of a
//! rational fit (section 3.2), in the terms the paper judges Fig. 6 by.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Magnitude and phase differences of a receptance against a reference.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Mismatch {
    /// Largest |20 lg|a/b|| \[dB\].
    pub max_error_db: f64,
    /// Root mean square of 20 lg|a/b| over the frequencies \[dB\].
    pub rms_error_db: f64,
    /// Largest |arg(a/b)| \[degrees\].
    pub max_phase_error_deg: f64,
    /// Frequency of the largest magnitude error \[Hz\].
    pub worst_frequency_hz: f64,
}

/// The mismatch of `a` against the reference `b`, both functions of frequency \[Hz\], over
/// `frequencies_hz` (at least one).
pub fn mismatch(
    frequencies_hz: &[f64],
    a: impl Fn(f64) -> Complex64,
    b: impl Fn(f64) -> Complex64,
) -> Mismatch {
    let mut m = Mismatch {
        max_error_db: 0.0,
        rms_error_db: 0.0,
        max_phase_error_deg: 0.0,
        worst_frequency_hz: frequencies_hz[0],
    };
    let mut sum_db2 = 0.0;
    for &f in frequencies_hz {
        let ratio = a(f) / b(f);
        let db = 20.0 * ratio.norm().log10();
        if db.abs() > m.max_error_db {
            m.max_error_db = db.abs();
            m.worst_frequency_hz = f;
        }
        sum_db2 += db * db;
        m.max_phase_error_deg = m.max_phase_error_deg.max(ratio.arg().to_degrees().abs());
    }
    m.rms_error_db = (sum_db2 / frequencies_hz.len() as f64).sqrt();
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_ratio_gives_its_level_and_phase() {
        let f = [10.0, 100.0, 1000.0];
        let m = mismatch(
            &f,
            |_| Complex64::from_polar(10.0, 0.5),
            |_| Complex64::new(1.0, 0.0),
        );
        assert!((m.max_error_db - 20.0).abs() < 1e-12 && (m.rms_error_db - 20.0).abs() < 1e-12);
        assert!((m.max_phase_error_deg - 0.5f64.to_degrees()).abs() < 1e-12);
    }
}
