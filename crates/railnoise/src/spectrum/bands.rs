//! One-third-octave bands of IEC 61260-1:2014, base 10, and the mean square of a line spectrum
//! in them.
//!
//! Band x has the exact mid-band frequency f_m = 1000 Hz · G^{x/3} with the octave ratio
//! G = 10^{3/10}, and edges f_m · G^{±1/6}; adjacent bands share their edges. Nominal labels
//! (10, 12.5, 16, … Hz) are the standard's rounded names of the exact frequencies. A line on an
//! edge belongs to the band above it (see the [module conventions](crate::spectrum)).

use serde::{Deserialize, Serialize};

use crate::spectrum::{level_db, Reference};

/// The octave frequency ratio G = 10^{3/10} (IEC 61260-1, eq. 1).
pub const OCTAVE_RATIO: f64 = 1.995_262_314_968_879_5;

/// Nominal mid-band frequencies of one decade, 10 Hz to 80 Hz (IEC 61260-1, Annex E).
const NOMINAL_DECADE: [f64; 10] = [10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0];

/// One one-third-octave band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Band {
    /// Band number x: 0 is the 1 kHz band.
    pub index: i32,
    /// Nominal mid-band frequency \[Hz\], the label.
    pub nominal: f64,
    /// Exact mid-band frequency f_m \[Hz\].
    pub centre: f64,
    /// Lower edge \[Hz\].
    pub lower: f64,
    /// Upper edge \[Hz\].
    pub upper: f64,
}

impl Band {
    /// The band with number x.
    pub fn from_index(index: i32) -> Band {
        // Edges from the same expression, so that neighbours share them to the last bit.
        let at_sixths = |sixths: i32| 1000.0 * OCTAVE_RATIO.powf(sixths as f64 / 6.0);
        let decade = (index + 20).div_euclid(10);
        let mantissa = NOMINAL_DECADE[(index + 20).rem_euclid(10) as usize];
        // Divide for negative decades, so that 3.15 Hz is the double nearest 3.15.
        let nominal = if decade >= 0 {
            mantissa * 10f64.powi(decade)
        } else {
            mantissa / 10f64.powi(-decade)
        };
        Band {
            index,
            nominal,
            centre: at_sixths(2 * index),
            lower: at_sixths(2 * index - 1),
            upper: at_sixths(2 * index + 1),
        }
    }

    /// Whether a frequency \[Hz\] belongs to the band, lower edge included, upper excluded.
    pub fn contains(&self, frequency: f64) -> bool {
        frequency >= self.lower && frequency < self.upper
    }

    /// The mean of a continuous spectrum `value(f)` over the band, on `points` log-spaced
    /// frequencies at the centres of equal log intervals (for band levels of a receptance).
    pub fn log_mean(&self, points: usize, value: impl Fn(f64) -> f64) -> f64 {
        let ratio = self.upper / self.lower;
        (0..points)
            .map(|i| value(self.lower * ratio.powf((i as f64 + 0.5) / points as f64)))
            .sum::<f64>()
            / points as f64
    }
}

/// Lowest and highest band numbers whose labels [`bands_between`] knows: 1 Hz and 200 kHz.
const LABELLED: [i32; 2] = [-30, 23];

/// The bands whose nominal frequencies run from `from` to `to` \[Hz\], inclusive.
///
/// # Panics
/// If a nominal frequency is not a one-third-octave label from 1 Hz to 200 kHz (a programming
/// error).
pub fn bands_between(from: f64, to: f64) -> Vec<Band> {
    let index = |nominal: f64| {
        (LABELLED[0]..=LABELLED[1])
            .find(|&x| (Band::from_index(x).nominal - nominal).abs() < 1e-9 * nominal)
            .unwrap_or_else(|| panic!("{nominal} Hz is not a nominal one-third-octave frequency"))
    };
    (index(from)..=index(to)).map(Band::from_index).collect()
}

/// The one-third-octave bands of the standard's labels from 10 Hz to 10 kHz.
pub fn third_octave_bands() -> Vec<Band> {
    bands_between(10.0, 10_000.0)
}

/// The mean square of a line spectrum in one band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BandLevel {
    /// The band.
    pub band: Band,
    /// Sum of the mean squares |a_m|² of the lines in the band [signal unit²].
    pub mean_square: f64,
    /// Number of lines in the band (zero: the band is empty and its level −∞ dB).
    pub lines: usize,
}

impl BandLevel {
    /// The band's level [dB re `reference`].
    pub fn level_db(&self, reference: Reference) -> f64 {
        level_db(self.mean_square, reference)
    }

    /// The rms value in the band, √(mean square) [signal unit].
    pub fn rms(&self) -> f64 {
        self.mean_square.sqrt()
    }

    /// The overall mean square of a set of bands (their sum) [signal unit²].
    pub fn total(levels: &[BandLevel]) -> f64 {
        levels.iter().map(|l| l.mean_square).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_log_mean_of_a_power_law_is_its_integral_mean() {
        // The mean of 1/f over log-spaced points is ∫ (1/f) d(ln f)/Δ ln f = (1/f_l − 1/f_u)/ln(f_u/f_l)
        // to the midpoint rule's error, O(1/points²).
        let band = Band::from_index(0);
        let exact = (1.0 / band.lower - 1.0 / band.upper) / (band.upper / band.lower).ln();
        assert!((band.log_mean(200, |f| 1.0 / f) / exact - 1.0).abs() < 1e-5);
        assert_eq!(band.log_mean(10, |_| 2.5), 2.5);
    }

    #[test]
    fn the_1khz_band_and_its_neighbours() {
        let band = Band::from_index(0);
        assert_eq!(band.nominal, 1000.0);
        assert!(
            (band.lower - 891.250_938).abs() < 1e-5 && (band.upper - 1_122.018_454).abs() < 1e-5
        );
        assert_eq!(Band::from_index(-1).upper, band.lower);
        assert_eq!(Band::from_index(-20).nominal, 10.0);
        assert_eq!(Band::from_index(7).nominal, 5000.0);
        assert_eq!(bands_between(20.0, 800.0).len(), 17);
        let bands = third_octave_bands();
        assert_eq!(bands.len(), 31);
        assert_eq!(bands[0].nominal, 10.0);
        assert_eq!(bands[30].nominal, 10_000.0);
        assert_eq!(bands_between(1.0, 1.0)[0].nominal, 1.0);
        assert_eq!(Band::from_index(-25).nominal, 3.15);
    }
}
