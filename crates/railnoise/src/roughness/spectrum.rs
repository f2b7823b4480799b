//! Roughness spectra in one-third-octave wavelength bands and their re-binning into frequency
//! bands at a speed (conventions in the [module doc](crate::roughness)).

use serde::Serialize;

use crate::contact::{ContactFilter, ContactPatch};
use crate::error::{Error, Result};
use crate::spectrum::{level_db, Band, LineSpectrum, Reference, OCTAVE_RATIO};
use crate::units::{require_positive, Unit, MM};

/// How far a wavelength may lie from the exact centre of the band it names, in bands: a
/// quarter band (±6 %) takes the nominal labels of the directive's tables (120 mm for the band
/// of 125.9 mm is 0.21 band off) and refuses anything on a grid offset by half a band.
const SNAP_TOLERANCE_BANDS: f64 = 0.25;

/// A roughness spectrum: the level of each of a set of one-third-octave wavelength bands.
///
/// Band j has the exact centre λ_j = 10^{j/10} mm and edges λ_j G^{±1/6}, G = 10^{3/10}
/// ([`OCTAVE_RATIO`]); the bands are held from the longest wavelength to the shortest, each at
/// most once. Built only through [`RoughnessSpectrum::new`] and
/// [`RoughnessSpectrum::from_csv`], which check that (serialisable for outputs, not read back).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RoughnessSpectrum {
    /// Band numbers j, decreasing (wavelength decreasing).
    bands: Vec<i32>,
    /// Level of each band [dB re 1 µm].
    levels_db: Vec<f64>,
}

impl RoughnessSpectrum {
    /// A spectrum from band-centre wavelengths \[m\] and levels [dB re 1 µm], in any order.
    /// Each wavelength is read as the band whose exact centre is nearest, so nominal labels
    /// (31.5 mm, 12 mm) are accepted.
    ///
    /// # Errors
    /// [`Error::Inconsistent`]: lengths that differ, no band, a wavelength that is not positive
    /// and finite or more than a quarter band from a band centre, two wavelengths in one band,
    /// a level that is NaN or +∞ (−∞, no roughness, is allowed).
    pub fn new(wavelengths: &[f64], levels_db: &[f64]) -> Result<Self> {
        if wavelengths.len() != levels_db.len() {
            return Err(Error::Inconsistent {
                message: format!(
                    "a roughness spectrum of {} wavelengths and {} levels; give one level a band",
                    wavelengths.len(),
                    levels_db.len()
                ),
            });
        }
        let rows: Vec<_> = wavelengths
            .iter()
            .zip(levels_db)
            .map(|(&w, &l)| (w, l))
            .collect();
        Self::from_rows(&rows).map_err(|(index, message)| Error::Inconsistent {
            message: format!("roughness spectrum, band {}: {message}", index + 1),
        })
    }

    /// Reads a spectrum from CSV text: `#` comment lines, a header `wavelength_m,level_db` or
    /// `wavelength_mm,level_db`, then one band a line (band-centre wavelength, level in
    /// dB re 1 µm), in any order. `source_name` (a file name) is quoted in errors.
    ///
    /// # Errors
    /// [`Error::Profile`] naming the line: an unknown header, a field that is not a number, and
    /// everything [`RoughnessSpectrum::new`] refuses.
    pub fn from_csv(text: &str, source_name: &str) -> Result<Self> {
        let fail = |line: usize, message: String| Error::Profile {
            source_name: source_name.to_string(),
            line,
            message,
        };
        let mut reader = crate::spectrum::commented_csv(text);
        let headers = reader
            .headers()
            .map_err(|e| fail(1, e.to_string()))?
            .clone();
        let scale = match headers.iter().collect::<Vec<_>>().as_slice() {
            ["wavelength_m", "level_db"] => 1.0,
            ["wavelength_mm", "level_db"] => MM,
            other => {
                return Err(fail(
                    headers.position().map_or(1, |p| p.line() as usize),
                    format!(
                    "header {other:?}: expected wavelength_m,level_db or wavelength_mm,level_db"
                ),
                ))
            }
        };
        let mut rows = Vec::new();
        let mut lines = Vec::new();
        for record in reader.records() {
            let record = record
                .map_err(|e| fail(e.position().map_or(0, |p| p.line() as usize), e.to_string()))?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            let number = |i: usize, name: &str| -> Result<f64> {
                let field = record.get(i).unwrap_or("");
                field
                    .parse::<f64>()
                    .map_err(|_| fail(line, format!("{name} {field:?} is not a number")))
            };
            rows.push((number(0, "wavelength")? * scale, number(1, "level")?));
            lines.push(line);
        }
        Self::from_rows(&rows)
            .map_err(|(index, message)| fail(lines.get(index).copied().unwrap_or(0), message))
    }

    /// The spectrum of (wavelength [m], level [dB]) rows, or the index of the first bad row
    /// and what is wrong with it (the index of the list as a whole when it is empty).
    fn from_rows(rows: &[(f64, f64)]) -> std::result::Result<Self, (usize, String)> {
        if rows.is_empty() {
            return Err((0, "no bands; a spectrum needs at least one".to_string()));
        }
        let mut banded = Vec::with_capacity(rows.len());
        for (index, &(wavelength, level)) in rows.iter().enumerate() {
            if !(wavelength.is_finite() && wavelength > 0.0) {
                return Err((
                    index,
                    format!("wavelength {wavelength} m must be finite and > 0"),
                ));
            }
            if level.is_nan() || level == f64::INFINITY {
                return Err((index, format!("level {level} dB must be a number or −∞")));
            }
            let exact = 10.0 * (wavelength / MM).log10();
            let band = exact.round();
            if (exact - band).abs() > SNAP_TOLERANCE_BANDS {
                return Err((
                    index,
                    format!(
                        "wavelength {} mm is {:.2} band from the nearest one-third-octave centre \
                         {} mm; give band centres 10^(j/10) mm or their nominal labels",
                        wavelength / MM,
                        (exact - band).abs(),
                        band_centre(band as i32) / MM
                    ),
                ));
            }
            banded.push((band as i32, level, index));
        }
        banded.sort_by_key(|b| std::cmp::Reverse(b.0));
        if let Some(pair) = banded.windows(2).find(|w| w[0].0 == w[1].0) {
            let (first, second) = (pair[0].2.min(pair[1].2), pair[0].2.max(pair[1].2));
            return Err((
                second,
                format!(
                    "wavelength {} mm falls in the band of {} mm, as the wavelength of band {} \
                     does; each band once",
                    rows[second].0 / MM,
                    band_centre(pair[0].0) / MM,
                    first + 1
                ),
            ));
        }
        Ok(RoughnessSpectrum {
            bands: banded.iter().map(|b| b.0).collect(),
            levels_db: banded.iter().map(|b| b.1).collect(),
        })
    }

    /// The exact band-centre wavelengths λ_j = 10^{j/10} mm \[m\], decreasing.
    pub fn wavelengths(&self) -> Vec<f64> {
        self.bands.iter().map(|&j| band_centre(j)).collect()
    }

    /// The level of each band [dB re 1 µm], in the order of [`RoughnessSpectrum::wavelengths`].
    pub fn levels_db(&self) -> &[f64] {
        &self.levels_db
    }

    /// The mean-square roughness of each band \[m²\].
    pub fn mean_squares(&self) -> Vec<f64> {
        let reference = Reference::Displacement.value();
        self.levels_db
            .iter()
            .map(|&level| reference * reference * 10f64.powf(level / 10.0))
            .collect()
    }

    /// The incoherent (energy) sum of spectra on the same bands, for example a wheel's and a
    /// rail's roughness: L = 10 log₁₀ Σ 10^{L_i/10} in each band.
    ///
    /// # Errors
    /// [`Error::Inconsistent`]: no spectra, or spectra whose bands differ.
    pub fn incoherent_sum(spectra: &[RoughnessSpectrum]) -> Result<Self> {
        let first = spectra.first().ok_or_else(|| Error::Inconsistent {
            message: "an incoherent sum of no roughness spectra".to_string(),
        })?;
        if let Some(other) = spectra.iter().position(|s| s.bands != first.bands) {
            return Err(Error::Inconsistent {
                message: format!(
                    "roughness spectra 1 and {} cover different bands ({} and {} bands from \
                     {} mm); sum spectra on the same bands",
                    other + 1,
                    first.bands.len(),
                    spectra[other].bands.len(),
                    band_centre(spectra[other].bands[0]) / MM
                ),
            });
        }
        let mut total = vec![0.0; first.bands.len()];
        for spectrum in spectra {
            for (sum, square) in total.iter_mut().zip(spectrum.mean_squares()) {
                *sum += square;
            }
        }
        Ok(RoughnessSpectrum {
            bands: first.bands.clone(),
            levels_db: total
                .into_iter()
                .map(|s| level_db(s, Reference::Displacement))
                .collect(),
        })
    }

    /// The spectrum with a contact filter added to each band's level, the filter taken over
    /// each wavelength band ([`ContactFilter::band_db`]).
    pub fn filtered(&self, filter: ContactFilter, patch: &ContactPatch) -> Self {
        let levels_db = self
            .bands
            .iter()
            .zip(&self.levels_db)
            .map(|(&j, &level)| {
                let (lowest, highest) = spatial_frequency_edges(j);
                level + filter.band_db(patch, lowest, highest)
            })
            .collect();
        RoughnessSpectrum {
            bands: self.bands.clone(),
            levels_db,
        }
    }

    /// The mean-square roughness in each frequency band at a speed V [m/s] \[m²\]: a frequency
    /// f is the wavelength V/f, and each band receives the energy of every wavelength band in
    /// proportion to the part of its spatial-frequency range 1/λ that falls in [f_l/V, f_u/V]
    /// (the module's piecewise-constant spectral density).
    ///
    /// # Errors
    /// A non-positive or non-finite speed.
    pub fn frequency_mean_squares(&self, speed: f64, bands: &[Band]) -> Result<Vec<f64>> {
        require_positive("speed", speed, Unit::M_PER_S)?;
        let sources: Vec<(f64, f64)> = self
            .bands
            .iter()
            .map(|&j| spatial_frequency_edges(j))
            .collect();
        let squares = self.mean_squares();
        Ok(bands
            .iter()
            .map(|band| {
                let (lowest, highest) = (band.lower / speed, band.upper / speed);
                sources
                    .iter()
                    .zip(&squares)
                    .map(|(&(low, high), &square)| {
                        let overlap = (high.min(highest) - low.max(lowest)).max(0.0);
                        square * overlap / (high - low)
                    })
                    .sum()
            })
            .collect())
    }

    /// The level in each frequency band at a speed V [m/s] [dB re 1 µm]
    /// ([`RoughnessSpectrum::frequency_mean_squares`]); −∞ where no wavelength band reaches.
    ///
    /// # Errors
    /// As for [`RoughnessSpectrum::frequency_mean_squares`].
    pub fn frequency_levels_db(&self, speed: f64, bands: &[Band]) -> Result<Vec<f64>> {
        Ok(self
            .frequency_mean_squares(speed, bands)?
            .into_iter()
            .map(|square| level_db(square, Reference::Displacement))
            .collect())
    }
}

impl RoughnessSpectrum {
    /// The wavelength bands `longest` ≥ j ≥ `shortest` (band numbers, 30 and −1 for the
    /// CNOSSOS-EU grid 1000 … 0.8 mm) of a periodic signal's line spectrum at speed V [m/s]:
    /// line m at f_m = m f₁ lies at λ = V/f_m, and band j holds the mean square of the lines
    /// whose spatial frequency f_m/V falls in its range (lower edge included), like the
    /// frequency bands of [`LineSpectrum::band_levels`]. A band reaching beyond what the
    /// spectrum resolves (f above its `upper_limit`) is −∞ (no roughness known there; at this
    /// speed such wavelengths lie above every frequency band the spectrum was made for).
    ///
    /// # Errors
    /// A non-positive speed; `longest` below `shortest`.
    pub fn of_lines(lines: &LineSpectrum, speed: f64, longest: i32, shortest: i32) -> Result<Self> {
        require_positive("speed", speed, Unit::M_PER_S)?;
        if longest < shortest {
            return Err(Error::Inconsistent {
                message: format!(
                    "wavelength bands from {longest} down to {shortest}: the longest must come first"
                ),
            });
        }
        let bands: Vec<i32> = (shortest..=longest).rev().collect();
        let levels_db = bands
            .iter()
            .map(|&j| {
                let (lowest, highest) = spatial_frequency_edges(j);
                if highest * speed > lines.upper_limit {
                    return f64::NEG_INFINITY;
                }
                let square: f64 = (1..lines.lines.len())
                    .filter(|&m| {
                        let spatial = lines.frequency(m) / speed;
                        spatial >= lowest && spatial < highest
                    })
                    .map(|m| lines.lines[m].norm_sqr())
                    .sum();
                level_db(square, Reference::Displacement)
            })
            .collect();
        Ok(RoughnessSpectrum { bands, levels_db })
    }
}

/// The exact centre of wavelength band j, 10^{j/10} mm [m].
fn band_centre(band: i32) -> f64 {
    MM * OCTAVE_RATIO.powf(band as f64 / 3.0)
}

/// The band's range of spatial frequency 1/λ [1/m], (lowest, highest): the reciprocals of its
/// edges λ_j G^{±1/6}, each from one expression so that neighbours share them to the last bit.
fn spatial_frequency_edges(band: i32) -> (f64, f64) {
    let edge = |sixths: i32| 1.0 / (MM * OCTAVE_RATIO.powf(sixths as f64 / 6.0));
    (edge(2 * band + 1), edge(2 * band - 1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum::bands_between;

    /// A flat spectrum of `level` dB from 1000 mm to 0.8 mm (bands 30 … −1).
    fn flat(level: f64) -> RoughnessSpectrum {
        let wavelengths: Vec<f64> = (-1..=30).rev().map(band_centre).collect();
        RoughnessSpectrum::new(&wavelengths, &vec![level; 32]).unwrap()
    }

    #[test]
    fn energy_is_conserved_when_the_frequency_bands_cover_the_wavelengths() {
        // At 23.7 m/s the bands 1000 … 0.8 mm (edges 1122 … 0.708 mm) span 21.1 Hz … 33.5 kHz,
        // inside the 20 Hz … 40 kHz bands. Relative 1e-12: sums of 32 overlaps, each exact to
        // rounding.
        let spectrum = RoughnessSpectrum::new(
            &flat(0.0).wavelengths(),
            &(0..32)
                .map(|i| (i as f64 * 0.37).sin() * 10.0)
                .collect::<Vec<_>>(),
        )
        .unwrap();
        let total: f64 = spectrum.mean_squares().iter().sum();
        let mapped: f64 = spectrum
            .frequency_mean_squares(23.7, &bands_between(20.0, 40_000.0))
            .unwrap()
            .iter()
            .sum();
        assert!((mapped / total - 1.0).abs() < 1e-12, "{mapped} vs {total}");
    }

    #[test]
    fn aligned_bands_keep_a_flat_level_and_gains_pass_through() {
        // At 10 m/s the f = 1 kHz band is the 10 mm band exactly (V/f_m = 10 mm, same edges),
        // so each frequency band holds one wavelength band: the level is the input's to
        // rounding. 50 Hz … 10 kHz ↔ 200 mm … 1 mm, all inside the spectrum.
        let bands = bands_between(50.0, 10_000.0);
        let level = flat(3.0).frequency_levels_db(10.0, &bands).unwrap();
        assert!(level.iter().all(|l| (l - 3.0).abs() < 1e-9), "{level:?}");
        // Linearity: +6 dB in every band is +6 dB in every frequency band, at any speed.
        let spectrum = crate::roughness::RailRoughness::AverageNetwork.spectrum();
        let raised = RoughnessSpectrum::new(
            &spectrum.wavelengths(),
            &spectrum
                .levels_db()
                .iter()
                .map(|l| l + 6.0)
                .collect::<Vec<_>>(),
        )
        .unwrap();
        let (before, after) = (
            spectrum.frequency_levels_db(27.3, &bands).unwrap(),
            raised.frequency_levels_db(27.3, &bands).unwrap(),
        );
        for (b, a) in before.iter().zip(&after) {
            assert!((a - b - 6.0).abs() < 1e-9, "{b} → {a}");
        }
    }

    #[test]
    fn a_band_shifted_by_half_a_band_splits_by_its_wavenumber_range() {
        // One band, 10 mm (1/λ from 89.1 to 112.2 per metre). At V = 10 · 10^{−0.05} m/s the
        // 1 kHz band's lower edge, f_l/V = 100 per metre, is this band's centre, so the 800 Hz
        // and 1 kHz bands split it in two: the parts 89.1 … 100 and 100 … 112.2 per metre, in
        // proportion to their lengths (1 − 10^{−0.05}) : (10^{0.05} − 1) = 0.4712 : 0.5288
        // (not one half each: the measure is linear in 1/λ). Exact to rounding.
        let single = RoughnessSpectrum::new(&[10.0 * MM], &[0.0]).unwrap();
        let speed = 10.0 * 10f64.powf(-0.05);
        let bands = bands_between(630.0, 1250.0);
        let parts = single.frequency_mean_squares(speed, &bands).unwrap();
        let total = single.mean_squares()[0];
        let (up, down) = (10f64.powf(0.05) - 1.0, 1.0 - 10f64.powf(-0.05));
        let expected = [
            0.0,
            down / (up + down) * total,
            up / (up + down) * total,
            0.0,
        ];
        for (p, e) in parts.iter().zip(expected) {
            assert!((p - e).abs() < 1e-12 * total, "{parts:?} vs {expected:?}");
        }
    }

    #[test]
    fn the_incoherent_sum_adds_energies_on_the_same_bands_only() {
        let sum = RoughnessSpectrum::incoherent_sum(&[flat(0.0), flat(0.0)]).unwrap();
        // 10 log₁₀ 2 = 3.0103 dB.
        assert!(sum
            .levels_db()
            .iter()
            .all(|l| (l - 10.0 * 2f64.log10()).abs() < 1e-12));
        let short = RoughnessSpectrum::new(&[10.0 * MM], &[0.0]).unwrap();
        assert!(RoughnessSpectrum::incoherent_sum(&[flat(0.0), short]).is_err());
        assert!(RoughnessSpectrum::incoherent_sum(&[]).is_err());
    }

    #[test]
    fn csv_spectra_are_read_and_bad_lines_named() {
        let text = "# measured\nwavelength_mm,level_db\n10,1.5\n31.5,2\n12,0\n";
        let spectrum = RoughnessSpectrum::from_csv(text, "r.csv").unwrap();
        // Sorted long to short and snapped to the exact centres 31.62, 12.59, 10 mm.
        assert_eq!(spectrum.levels_db(), &[2.0, 0.0, 1.5]);
        assert!((spectrum.wavelengths()[0] - 31.622_776_6e-3).abs() < 1e-10);
        let metres =
            RoughnessSpectrum::from_csv("wavelength_m,level_db\n0.01,1.5\n", "r.csv").unwrap();
        assert_eq!(metres.wavelengths(), vec![band_centre(10)]);
        for (bad, line, what) in [
            ("wavelength_mm,level_db\n10,1\n11.2,2\n", 3, "band from"),
            (
                "wavelength_mm,level_db\n10,1\n10.1,2\n",
                3,
                "each band once",
            ),
            ("wavelength_mm,level_db\n10,x\n", 2, "not a number"),
            ("wavelength_mm,level_db\n-1,0\n", 2, "> 0"),
            ("wavelength_mm,level_db\n10,NaN\n", 2, "−∞"),
            ("wavelength,level\n10,0\n", 1, "expected"),
            ("wavelength_mm,level_db\n", 0, "no bands"),
        ] {
            let err = RoughnessSpectrum::from_csv(bad, "r.csv")
                .unwrap_err()
                .to_string();
            assert!(
                err.starts_with(&format!("r.csv, line {line}:")) && err.contains(what),
                "{err}"
            );
        }
    }

    #[test]
    fn the_analytic_filter_lowers_short_wavelengths_only() {
        let patch =
            ContactPatch::new(50e3, &crate::contact::ContactGeometry::wu_thompson_2002()).unwrap();
        let filtered = flat(0.0).filtered(ContactFilter::Analytic, &patch);
        // 1000 mm: ka = 0.036, −0.0014 dB; 0.8 mm: ka ≈ 45, far below.
        assert!(
            filtered.levels_db()[0] > -0.01 && filtered.levels_db()[31] < -15.0,
            "{:?}",
            filtered.levels_db()
        );
        assert_eq!(flat(1.0).filtered(ContactFilter::None, &patch), flat(1.0));
    }
}
