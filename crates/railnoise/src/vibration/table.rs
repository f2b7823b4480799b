//! The wheel's modal radiation table: per mode and band, σ and the power at unit modal
//! velocity, with what it was computed for; the file `radiation.json`.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::radiation::RadiationSettings;
use crate::spectrum::Band;
use crate::wheel::{ModalWheel, ModeFamily};

/// One mode in one band of `wheel_radiation.csv`.
///
/// The mode moves as u_r = U cos nθ, u_z = W cos nθ (one orientation of a pair for n ≥ 1,
/// `crate::wheel`); its surface velocity is its mass-normalised shape times a modal velocity
/// q̇. σ is referred to the whole wheel surface S (both faces, tread, bore) and the mean-square
/// normal velocity over it, ⟨v_n²⟩ = (1/S) ∫ ½|v_n|² cos² nθ dS. The powers are those of one
/// orientation at a modal velocity amplitude |q̇| = 1 √kg·m/s, in W; the power of a response
/// is theirs times |q̇|².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelRadiationRow {
    /// Circumferential order n (nodal diameters).
    pub n: u32,
    /// The mode's family.
    pub family: ModeFamily,
    /// Nodal circles.
    pub nodal_circles: u32,
    /// The mode's natural frequency \[Hz\].
    pub frequency_hz: f64,
    /// Nominal band frequency \[Hz\]; the radiation is computed at its exact centre.
    pub band_hz: f64,
    /// σ of the whole surface motion.
    pub sigma: f64,
    /// σ of the axial surface motion alone.
    pub sigma_axial: f64,
    /// σ of the radial surface motion alone.
    pub sigma_radial: f64,
    /// Index of the mode in the wheel's list (`modes.json`).
    pub mode: usize,
    /// Power at unit modal velocity [W per (√kg·m/s)²].
    pub power_w: f64,
    /// Power of the axial motion alone at unit modal velocity [W per (√kg·m/s)²].
    pub power_axial_w: f64,
    /// Power of the radial motion alone at unit modal velocity [W per (√kg·m/s)²].
    pub power_radial_w: f64,
}

/// The natural frequency and order that identify a mode in a [`WheelRadiationTable`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeKey {
    /// Circumferential order n.
    pub n: u32,
    /// Natural frequency \[Hz\].
    pub frequency_hz: f64,
}

/// The wheel's modal radiation with what it was computed for: the file `radiation.json`,
/// read back with `[radiation] radiation_file`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelRadiationTable {
    /// Air density [kg/m³].
    pub air_density_kg_per_m3: f64,
    /// Speed of sound [m/s].
    pub sound_speed_m_per_s: f64,
    /// Boundary elements per wavelength.
    pub elements_per_wavelength: f64,
    /// The modes, in the wheel's order.
    pub modes: Vec<ModeKey>,
    /// One row per mode and band.
    pub rows: Vec<WheelRadiationRow>,
}

/// Relative difference of natural frequencies within which a table's mode is the wheel's: the
/// six significant digits a modes file written by hand may keep.
const SAME_FREQUENCY: f64 = 1e-6;

/// The radiation table of the UIC 920 mm preset wheel (the default `[modal_wheel]`) in air at
/// the default `[radiation]` settings on the 24 bands 50 Hz–10 kHz, as `railnoise radiation`
/// writes it (`radiation.json`): 12 s of boundary elements on two cores, so shipped. The test
/// `the_shipped_preset_table_is_the_computed_one` recomputes it.
pub const PRESET_RADIATION_JSON: &str = include_str!("../../data/uic920_preset_radiation.json");

impl WheelRadiationTable {
    /// The shipped table of the preset wheel ([`PRESET_RADIATION_JSON`]) if it belongs to
    /// `wheel`, `settings` and `bands` ([`WheelRadiationTable::check_matches`]), else `None`
    /// (the table must be computed).
    pub fn preset_for(
        wheel: &ModalWheel,
        settings: &RadiationSettings,
        bands: &[Band],
    ) -> Option<WheelRadiationTable> {
        let table = WheelRadiationTable::from_json(PRESET_RADIATION_JSON)
            .expect("the shipped preset table parses");
        table
            .check_matches(wheel, settings, bands)
            .is_ok()
            .then_some(table)
    }

    /// The table of `rows` computed for `wheel` with `settings`.
    pub fn new(
        wheel: &ModalWheel,
        settings: &RadiationSettings,
        rows: Vec<WheelRadiationRow>,
    ) -> WheelRadiationTable {
        WheelRadiationTable {
            air_density_kg_per_m3: settings.medium.density,
            sound_speed_m_per_s: settings.medium.sound_speed,
            elements_per_wavelength: settings.elements_per_wavelength,
            modes: wheel
                .modes
                .iter()
                .map(|m| ModeKey {
                    n: m.order,
                    frequency_hz: m.natural_frequency,
                })
                .collect(),
            rows,
        }
    }

    /// The table as JSON.
    ///
    /// # Errors
    /// [`Error::RadiationTable`] if serialisation fails (a non-finite value).
    pub fn to_json(&self) -> Result<String> {
        serde_json::to_string_pretty(self).map_err(|e| Error::ModalData {
            message: format!("cannot write the radiation table: {e}"),
        })
    }

    /// A table from JSON, checked for shape: one row per mode and band, finite σ ≥ 0.
    ///
    /// # Errors
    /// [`Error::RadiationTable`] naming what is wrong.
    pub fn from_json(text: &str) -> Result<WheelRadiationTable> {
        let table: WheelRadiationTable =
            serde_json::from_str(text).map_err(|e| Error::RadiationTable {
                message: e.to_string(),
            })?;
        table.validate()?;
        Ok(table)
    }

    fn validate(&self) -> Result<()> {
        let fail = |message: String| Err(Error::RadiationTable { message });
        if let Some(row) = self.rows.iter().find(|r| r.mode >= self.modes.len()) {
            return fail(format!(
                "a row names mode {} of {} modes",
                row.mode,
                self.modes.len()
            ));
        }
        let values = |r: &WheelRadiationRow| {
            [
                r.sigma,
                r.sigma_axial,
                r.sigma_radial,
                r.power_w,
                r.power_axial_w,
                r.power_radial_w,
            ]
        };
        if let Some(row) = self
            .rows
            .iter()
            .find(|r| values(r).iter().any(|v| !v.is_finite() || *v < 0.0))
        {
            return fail(format!(
                "mode {} at {} Hz: σ and power must be finite and ≥ 0",
                row.mode, row.band_hz
            ));
        }
        Ok(())
    }

    /// Checks that the table was computed for `wheel`'s modes, `settings`' air and
    /// element density, and the `bands`.
    ///
    /// # Errors
    /// [`Error::RadiationTable`] naming the first difference.
    pub fn check_matches(
        &self,
        wheel: &ModalWheel,
        settings: &RadiationSettings,
        bands: &[Band],
    ) -> Result<()> {
        let fail = |message: String| {
            Err(Error::RadiationTable {
                message: format!("it was not computed for this wheel and air: {message}; recompute it with `railnoise radiation`"),
            })
        };
        let same = |a: f64, b: f64| (a - b).abs() <= SAME_FREQUENCY * a.abs().max(b.abs());
        let air = [
            (
                "air_density_kg_per_m3",
                self.air_density_kg_per_m3,
                settings.medium.density,
            ),
            (
                "sound_speed_m_per_s",
                self.sound_speed_m_per_s,
                settings.medium.sound_speed,
            ),
            (
                "elements_per_wavelength",
                self.elements_per_wavelength,
                settings.elements_per_wavelength,
            ),
        ];
        if let Some((key, table, asked)) = air.iter().find(|(_, a, b)| !same(*a, *b)) {
            return fail(format!("it has {key} = {table}, the scenario {asked}"));
        }
        if self.modes.len() != wheel.modes.len() {
            return fail(format!(
                "it has {} modes, the wheel {}",
                self.modes.len(),
                wheel.modes.len()
            ));
        }
        for (i, (key, mode)) in self.modes.iter().zip(&wheel.modes).enumerate() {
            if key.n != mode.order || !same(key.frequency_hz, mode.natural_frequency) {
                return fail(format!(
                    "its mode {i} is n = {} at {} Hz, the wheel's n = {} at {} Hz",
                    key.n, key.frequency_hz, mode.order, mode.natural_frequency
                ));
            }
        }
        let expected = self.modes.len() * bands.len();
        let banded = self.rows.len() == expected
            && self.rows.iter().enumerate().all(|(i, r)| {
                r.mode == i / bands.len() && same(r.band_hz, bands[i % bands.len()].nominal)
            });
        if !banded {
            return fail(format!(
                "it has {} rows, not one per mode and band of {} bands {} Hz to {} Hz in order",
                self.rows.len(),
                bands.len(),
                bands.first().map_or(0.0, |b| b.nominal),
                bands.last().map_or(0.0, |b| b.nominal)
            ));
        }
        Ok(())
    }
}
