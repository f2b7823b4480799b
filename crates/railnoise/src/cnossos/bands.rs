//! The band grids of the CNOSSOS-EU railway source: 24 one-third-octave frequency bands from
//! 50 Hz to 10 kHz, the 8 octave bands from 63 Hz to 8 kHz, energy sums in dB, and the
//! resampling of a wavelength table onto the frequency bands at a speed.

use std::sync::Arc;

use serde::Serialize;

use crate::roughness::RoughnessSpectrum;
use crate::spectrum::a_weighting_db;
use crate::units::MM;

/// Number of one-third-octave bands of the railway source, 50 Hz … 10 kHz (Annex II 2.3.1;
/// the rows of Tables G-3 to G-7).
pub const BANDS: usize = 24;

/// Number of octave bands handed to propagation, 63 Hz … 8 kHz (Annex II 2.3.1).
pub const OCTAVES: usize = 8;

/// A level per one-third-octave band, 50 Hz … 10 kHz \[dB\].
pub type BandLevels = [f64; BANDS];

/// The nominal mid-band frequencies of the 24 bands \[Hz\], as the directive labels its rows.
/// The wavelength read for band i at speed V is V / f_i with these nominal values, and the
/// vertical directivity (eq. 2.3.16) is evaluated at them: with the exact base-10 centres
/// (10^{k/10} Hz) the reference program's workbook is missed by up to 0.04 dB.
pub const FREQUENCIES_HZ: BandLevels = [
    50.0, 63.0, 80.0, 100.0, 125.0, 160.0, 200.0, 250.0, 315.0, 400.0, 500.0, 630.0, 800.0, 1000.0,
    1250.0, 1600.0, 2000.0, 2500.0, 3150.0, 4000.0, 5000.0, 6300.0, 8000.0, 10_000.0,
];

/// The nominal octave mid-band frequencies \[Hz\]; octave k holds the one-third-octave bands
/// 3k, 3k + 1 and 3k + 2.
pub const OCTAVE_FREQUENCIES_HZ: [f64; OCTAVES] =
    [63.0, 125.0, 250.0, 500.0, 1000.0, 2000.0, 4000.0, 8000.0];

/// 10^{L/10}: the energy of a level [dB]; −∞ dB is zero energy.
#[inline]
pub(crate) fn energy(level_db: f64) -> f64 {
    // exp(L ln10/10) is the same number as 10^{L/10} and about twice as fast.
    (level_db * (std::f64::consts::LN_10 / 10.0)).exp()
}

/// 10 log₁₀ of an energy: the level [dB]; zero energy is −∞ dB.
#[inline]
pub(crate) fn level(energy: f64) -> f64 {
    10.0 * energy.log10()
}

/// The energy sum 10 log₁₀ Σ 10^{L_i/10} of levels \[dB\]; −∞ for none.
pub fn energy_sum(levels_db: &[f64]) -> f64 {
    level(levels_db.iter().map(|&l| energy(l)).sum())
}

/// The A-weighted energy sum of a one-third-octave spectrum [dB(A)]: each band weighted by
/// IEC 61672-1 at its nominal frequency ([`crate::spectrum::a_weighting_db`]).
pub fn a_weighted_total(third_octaves: &BandLevels) -> f64 {
    level(
        third_octaves
            .iter()
            .zip(&FREQUENCIES_HZ)
            .map(|(&l, &f)| energy(l + a_weighting_db(f)))
            .sum(),
    )
}

/// The band-by-band energy sum of two spectra [dB].
pub(crate) fn band_sum(a: &BandLevels, b: &BandLevels) -> BandLevels {
    std::array::from_fn(|i| level(energy(a[i]) + energy(b[i])))
}

/// The octave levels of a one-third-octave spectrum: each octave the energy sum of its three
/// bands (Annex II 2.3.1, "energetically adding each pertaining 1/3 octave band") \[dB\].
pub fn octave_levels(third_octaves: &BandLevels) -> [f64; OCTAVES] {
    std::array::from_fn(|k| energy_sum(&third_octaves[3 * k..3 * k + 3]))
}

/// A spectrum given per one-third-octave wavelength band, as the directive tabulates wheel,
/// rail and impact roughness and the contact filter A3 (Tables G-1, G-2, G-4), ready to be
/// read at the wavelengths λ_i = V / f_i of the frequency bands.
///
/// The directive says only that the levels of the two wavelength bands around λ_i are
/// combined "proportionally" (Annex II 2.3.2). This follows the Commission's reference
/// program, whose workbook it reproduces: the **level** is interpolated linearly in λ between
/// the two tabulated wavelengths around λ_i, the tabulated wavelengths being the tables'
/// **nominal** labels (1000, 800, 630 … 1.25, 1, 0.8 mm), and beyond the ends of the table
/// the end value is held (docs/cnossos.md).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WavelengthTable {
    /// Nominal band wavelengths [m], decreasing. Shared: a table is cloned into every case
    /// that names it, and a clone is then a reference count, not a copy.
    #[serde(serialize_with = "shared_slice")]
    wavelengths: Arc<[f64]>,
    /// The level of each band [dB].
    #[serde(serialize_with = "shared_slice")]
    levels_db: Arc<[f64]>,
}

impl WavelengthTable {
    /// The table of a roughness spectrum (or of a contact filter held as one): its bands'
    /// nominal labels and levels. A spectrum has at least one band, so the table is never
    /// empty.
    pub fn from_spectrum(spectrum: &RoughnessSpectrum) -> Self {
        WavelengthTable {
            wavelengths: spectrum
                .wavelengths()
                .iter()
                .map(|&exact| nominal_wavelength(exact))
                .collect(),
            levels_db: spectrum.levels_db().into(),
        }
    }

    /// The nominal wavelengths \[m\], decreasing.
    pub fn wavelengths(&self) -> &[f64] {
        &self.wavelengths
    }

    /// The levels \[dB\], in the order of [`WavelengthTable::wavelengths`].
    pub fn levels_db(&self) -> &[f64] {
        &self.levels_db
    }

    /// The level at the wavelength V / f_i of each frequency band at a speed V [m/s] (the
    /// directive's λ = V/f with V in m/s, as corrected in 2018): linear in λ between the
    /// table's nominal wavelengths, the end values held beyond them \[dB\].
    pub fn at_speed(&self, speed: f64) -> BandLevels {
        let n = self.wavelengths.len();
        let mut out = [0.0; BANDS];
        // λ_i falls as i rises and the table's wavelengths fall with their index, so one
        // forward walk finds every bracket: O(bands + table) rather than a search per band.
        let mut j = 0;
        for (slot, &f) in out.iter_mut().zip(&FREQUENCIES_HZ) {
            let wavelength = speed / f;
            while j < n && self.wavelengths[j] > wavelength {
                j += 1;
            }
            *slot = if j == 0 {
                self.levels_db[0]
            } else if j == n {
                self.levels_db[n - 1]
            } else {
                // wavelengths[j − 1] > λ ≥ wavelengths[j].
                let (long, short) = (self.wavelengths[j - 1], self.wavelengths[j]);
                let t = (wavelength - short) / (long - short);
                self.levels_db[j] + t * (self.levels_db[j - 1] - self.levels_db[j])
            };
        }
        out
    }
}

/// A shared slice written as the sequence it holds.
fn shared_slice<S: serde::Serializer>(
    values: &Arc<[f64]>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    serializer.collect_seq(values.iter())
}

/// The nominal label of the one-third-octave wavelength band whose exact centre is `exact`
/// \[m\]: the R10 preferred number (1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8) × 10ⁿ mm of band
/// j = 10 log₁₀(λ / 1 mm).
pub fn nominal_wavelength(exact: f64) -> f64 {
    const MANTISSAS: [f64; 10] = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0];
    let band = (10.0 * (exact / MM).log10()).round() as i32;
    MANTISSAS[band.rem_euclid(10) as usize] * 10f64.powi(band.div_euclid(10)) * MM
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_labels_of_the_directives_grid() {
        // Exact centres 10^{j/10} mm of 2000 mm … 0.8 mm map to the tables' labels, to
        // the rounding of the powers of ten (1e-12 relative).
        let labels = [
            (33, 2000.0),
            (31, 1250.0),
            (30, 1000.0),
            (21, 125.0),
            (15, 31.5),
            (10, 10.0),
            (5, 3.15),
            (1, 1.25),
            (0, 1.0),
            (-1, 0.8),
        ];
        for (j, mm) in labels {
            let exact = 10f64.powf(j as f64 / 10.0) * MM;
            assert!(
                (nominal_wavelength(exact) / (mm * MM) - 1.0).abs() < 1e-12,
                "{j}"
            );
        }
    }

    #[test]
    fn interpolation_is_linear_in_wavelength_and_holds_the_ends() {
        let spectrum = RoughnessSpectrum::new(&[10.0 * MM, 8.0 * MM], &[0.0, -10.0]).unwrap();
        let table = WavelengthTable::from_spectrum(&spectrum);
        // At V = 9 m/s the 1 kHz band reads λ = 9 mm, half way from 8 to 10 mm: −5 dB;
        // the 50 Hz band (180 mm) holds the 10 mm value, the 10 kHz band (0.9 mm) the 8 mm
        // one. Exact to rounding.
        let levels = table.at_speed(9.0);
        assert!((levels[13] + 5.0).abs() < 1e-12, "{levels:?}");
        assert_eq!((levels[0], levels[23]), (0.0, -10.0));
    }

    #[test]
    fn octaves_sum_their_three_bands() {
        let mut third = [-f64::INFINITY; BANDS];
        third[3] = 60.0;
        third[4] = 60.0;
        third[5] = 60.0;
        let octaves = octave_levels(&third);
        // 60 + 10 log₁₀ 3 = 64.771 dB in the 125 Hz octave, nothing elsewhere.
        assert!((octaves[1] - 64.771_212_547).abs() < 1e-8);
        assert_eq!(octaves[0], f64::NEG_INFINITY);
    }
}
