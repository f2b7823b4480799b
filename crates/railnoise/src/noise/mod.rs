//! Sound power of one wheel and its track per one-third-octave band, from a vertical roughness
//! (section 6.2): the coupled vertical/lateral interaction at the contact, the wheel's modes,
//! the rail's waves, the sleepers through the pads, and their radiation efficiencies.
//!
//! # Per unit roughness, then per band
//! At each frequency the interaction gives the contact force per unit roughness amplitude
//! ([`crate::interaction::ContactReceptances`]), and from it, per unit roughness amplitude:
//! * wheel: Σ_m |q̇_m|² P_m, the modes' velocities and their powers at unit modal velocity
//!   ([`crate::vibration::wheel`]);
//! * rail, vertical: ρ₀c₀ σ_v P ½ω² |F_v|² ∫|α_v(x)|² dx, σ_v referred to the perimeter P and
//!   the rigid-body velocity, ∫ over both sides in closed form from the waves
//!   ([`crate::track::RailWaves::squared_integral`]); lateral likewise with F_l and the
//!   lateral bending waves (the shear centre's motion);
//! * sleepers: ρ₀c₀ σ_s S′ ½ω² |F_v|² |w_s/w|² ∫|α_v|² dx, the sleeper moving with the rail
//!   through the pad ([`crate::track::TrackParameters::sleeper_displacement_ratio`]) and S′ the
//!   sleeper area radiating per metre of one rail (half a sleeper per spacing).
//!
//! A roughness of band mean square R_b² \[m²\] (rms², a sum of sinusoids of amplitudes a_i with
//! Σ a_i²/2 = R_b², spread evenly over the band's frequencies) then radiates
//! 2 R_b² ⟨P(f)⟩_b, ⟨·⟩_b the mean over the band's frequencies, taken by
//! [`crate::spectrum::band_mean`] cut at the wheel's natural frequencies. σ of each radiator
//! is its band's value (at the band centre) throughout the band.
//!
//! The same band means give the contact force, the velocities at the contact and under it
//! ([`BandResponse`]), at R_b² ⟨|X|²⟩ for a response X per unit roughness amplitude.

mod band;

pub use band::{BandPower, BandResponse, SoundPowerLevels};

use crate::error::{Error, Result};
use crate::interaction::ContactReceptances;
use crate::radiation::{Medium, RailRadiationRow, SleeperRadiationRow};
use std::cell::Cell;

use crate::spectrum::{band_means, Band, Peak};
use crate::track::{ContactPoint, CoupledTrack};
use crate::vibration::{modal_velocities, wheel_receptance, WheelRadiator};
use crate::wheel::ModalWheel;

/// Relative accuracy of each band mean: 1e-4, 4e-4 dB.
const BAND_TOLERANCE: f64 = 1e-4;

/// How many quantities the band means integrate together ([`NoiseModel::response_at`]).
const RESPONSES: usize = 13;

/// One wheel on its track with everything the sound power needs, the radiation tables on the
/// bands of the noise model.
#[derive(Debug, Clone)]
pub struct NoiseModel<'a> {
    /// The wheel's modes.
    pub wheel: &'a ModalWheel,
    /// The wheel's modal radiation, on the model's bands.
    pub wheel_radiation: &'a WheelRadiator,
    /// The track, vertical and lateral.
    pub track: &'a CoupledTrack,
    /// Where the contact sits on the rail head.
    pub contact_point: ContactPoint,
    /// Vertical (linearised Hertz) and lateral contact stiffness [N/m].
    pub contact_stiffness: [f64; 2],
    /// σ of the rail per band (the free-field columns are used).
    pub rail_radiation: &'a [RailRadiationRow],
    /// Perimeter of the rail section \[m\].
    pub rail_perimeter: f64,
    /// σ of the sleeper per band.
    pub sleeper_radiation: &'a [SleeperRadiationRow],
    /// Sleeper area radiating per metre of one rail [m²/m].
    pub sleeper_area_per_length: f64,
    /// The air.
    pub medium: Medium,
}

impl NoiseModel<'_> {
    /// The power per component per unit roughness amplitude at `frequency` \[Hz\] in band
    /// number `band` of the radiation tables, in the order of [`BandPower::components`].
    ///
    /// # Errors
    /// A singular interaction ([`ContactReceptances::response`]).
    pub fn power_at(&self, band: usize, frequency: f64) -> Result<[f64; 6]> {
        let all = self.response_at(band, frequency)?;
        Ok(std::array::from_fn(|i| all[i]))
    }

    /// Everything per unit roughness amplitude at `frequency` [Hz] in band number `band`:
    /// the six powers, then |F_v|², |F_l|², the wheel's and the rail's |v_v|², |v_l|² at the
    /// contact and the sleeper's |v|² under it ([`BandResponse`]'s order).
    fn response_at(&self, band: usize, frequency: f64) -> Result<[f64; RESPONSES]> {
        let omega = std::f64::consts::TAU * frequency;
        let [k_v, k_l] = self.contact_stiffness;
        // The waves once: the contact receptance and the vibration integrals share them.
        let waves = self.track.waves(frequency);
        let receptances = ContactReceptances {
            wheel: wheel_receptance(self.wheel, omega),
            contact: [(1.0 / k_v).into(), (1.0 / k_l).into()],
            rail: waves.contact_receptance(&self.contact_point),
        };
        let response = receptances.response()?;
        let force = response.force;
        let wheel = self
            .wheel_radiation
            .power(band, &modal_velocities(self.wheel, omega, force));
        let vertical = waves.vertical.squared_integral();
        let lateral = waves.lateral.squared_integral();
        let sleeper_ratio = self
            .track
            .vertical
            .sleeper_displacement_ratio(frequency)
            .norm_sqr();
        let rho_c = self.medium.impedance();
        let omega_squared = omega * omega;
        let rail = &self.rail_radiation[band];
        let per_length = |sigma: f64, area: f64, force: f64, integral: f64| {
            rho_c * sigma * area * 0.5 * omega_squared * force * integral
        };
        let (f_v, f_l) = (force[0].norm_sqr(), force[1].norm_sqr());
        let velocity = |x: num_complex::Complex64| omega_squared * x.norm_sqr();
        let rail_vertical_velocity = velocity(response.rail[0]);
        Ok([
            wheel.total,
            wheel.axial,
            wheel.radial,
            per_length(rail.vertical_free_field, self.rail_perimeter, f_v, vertical),
            per_length(rail.lateral_free_field, self.rail_perimeter, f_l, lateral),
            per_length(
                self.sleeper_radiation[band].sigma,
                self.sleeper_area_per_length,
                f_v,
                sleeper_ratio * vertical,
            ),
            f_v,
            f_l,
            velocity(response.wheel[0]),
            velocity(response.wheel[1]),
            rail_vertical_velocity,
            velocity(response.rail[1]),
            sleeper_ratio * rail_vertical_velocity,
        ])
    }

    /// Sound power per band for the roughness mean squares `roughness` \[m²\] in `bands` (the
    /// bands of the radiation tables, in order).
    ///
    /// # Errors
    /// [`Error::Inconsistent`] when the bands, the roughness and the tables disagree; a
    /// singular interaction.
    pub fn band_powers(&self, bands: &[Band], roughness: &[f64]) -> Result<Vec<BandPower>> {
        self.band_powers_to(bands, roughness, BAND_TOLERANCE)
    }

    /// [`NoiseModel::band_powers`] with each band mean to the relative `tolerance` (the
    /// default is 1e-4), for convergence checks.
    ///
    /// # Errors
    /// As [`NoiseModel::band_powers`].
    pub fn band_powers_to(
        &self,
        bands: &[Band],
        roughness: &[f64],
        tolerance: f64,
    ) -> Result<Vec<BandPower>> {
        let responses = self.band_responses(bands, roughness, tolerance)?;
        Ok(responses.into_iter().map(|r| r.power).collect())
    }

    /// Power, force and velocities per band for the roughness mean squares `roughness` \[m²\],
    /// each band mean to the relative `tolerance`.
    ///
    /// # Errors
    /// As [`NoiseModel::band_powers`].
    pub fn band_responses(
        &self,
        bands: &[Band],
        roughness: &[f64],
        tolerance: f64,
    ) -> Result<Vec<BandResponse>> {
        self.check_bands(bands, roughness)?;
        let peaks: Vec<Peak> = self
            .wheel
            .modes
            .iter()
            .map(|m| Peak {
                frequency: m.natural_frequency,
                half_width: 0.5 * m.loss_factor * m.natural_frequency,
            })
            .collect();
        bands
            .iter()
            .enumerate()
            .map(|(b, band)| {
                // A failure inside the quadrature is kept and returned after it.
                let failure = Cell::new(None);
                let response = |f: f64| {
                    self.response_at(b, f).unwrap_or_else(|e| {
                        failure.set(Some(e));
                        [0.0; RESPONSES]
                    })
                };
                let means = band_means(band.lower, band.upper, &peaks, tolerance, &response);
                if let Some(e) = failure.take() {
                    return Err(e);
                }
                Ok(BandResponse::from_means(band.nominal, roughness[b], &means))
            })
            .collect()
    }

    fn check_bands(&self, bands: &[Band], roughness: &[f64]) -> Result<()> {
        let same = |hz: &[f64]| {
            hz.len() == bands.len() && hz.iter().zip(bands).all(|(h, b)| *h == b.nominal)
        };
        let rail: Vec<f64> = self.rail_radiation.iter().map(|r| r.band_hz).collect();
        let sleeper: Vec<f64> = self.sleeper_radiation.iter().map(|r| r.band_hz).collect();
        if roughness.len() != bands.len()
            || !same(self.wheel_radiation.bands_hz())
            || !same(&rail)
            || !same(&sleeper)
        {
            return Err(Error::Inconsistent {
                message: format!(
                    "the noise bands ({} from {} Hz), the roughness ({} values) and the radiation tables (wheel {}, rail {}, sleeper {} bands) must be the same bands",
                    bands.len(),
                    bands.first().map_or(0.0, |b| b.nominal),
                    roughness.len(),
                    self.wheel_radiation.bands_hz().len(),
                    rail.len(),
                    sleeper.len()
                ),
            });
        }
        Ok(())
    }
}
