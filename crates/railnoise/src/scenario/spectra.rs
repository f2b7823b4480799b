//! `[spectra]`: the one-third-octave bands of a run's spectra.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::scenario::Checker;
use crate::spectrum::{third_octave_bands, Band};

/// Default highest band \[Hz\]: the 10 kHz band, the top of section 6.1's range.
pub const DEFAULT_MAX_BAND_HZ: f64 = 10_000.0;

/// The `[spectra]` table; every key is optional.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpectraSpec {
    /// Highest one-third-octave band \[Hz\] (its nominal frequency); default 10 000. A coarser
    /// step resolves fewer bands: h ≤ 1/(2 f_upper) of the highest.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_band_hz: Option<f64>,
}

impl SpectraSpec {
    /// Checks every value against its range.
    ///
    /// # Errors
    /// A value outside its domain, or implausible unless allowed.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.optional("[spectra]", "max_band_hz", self.max_band_hz)
    }

    /// The bands of the spectra: 10 Hz up to the highest whose nominal frequency is at most
    /// `max_band_hz`.
    ///
    /// # Errors
    /// A `max_band_hz` below the 20 Hz band (the overall levels start there).
    pub fn bands(&self) -> Result<Vec<Band>> {
        let highest = self.max_band_hz.unwrap_or(DEFAULT_MAX_BAND_HZ);
        let bands: Vec<Band> = third_octave_bands()
            .into_iter()
            .filter(|b| b.nominal <= highest * (1.0 + 1e-9))
            .collect();
        if bands.last().is_none_or(|b| b.nominal < 20.0) {
            return Err(Error::Inconsistent {
                message: format!(
                    "[spectra] max_band_hz = {highest} Hz: the spectra need at least the bands \
                     up to 20 Hz, where the overall levels start"
                ),
            });
        }
        Ok(bands)
    }
}
