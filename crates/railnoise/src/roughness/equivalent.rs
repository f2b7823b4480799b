//! The equivalent roughness of eq. (10) and the spectra of one revolution (section 6.1).

use serde::{Deserialize, Serialize};

use crate::error::Result;

use crate::geometry::WheelTrajectory;
use crate::interaction::{InputKink, LinearInteraction, SettledTail, TimeHistory};
use crate::spectrum::{
    level_db, Band, BandLevel, LineSpectrum, PeriodRecord, Reference, SlopeJump,
};
use crate::units::{require_positive, Unit};

/// The equivalent roughness of a contact-force spectrum [N → m], eq. (10):
/// R_eq = −F (α^W + α^C + α^R), line by line (signs in the module `interaction::linear`).
///
/// It inverts [`LinearInteraction::force`] exactly: for a linear run R_eq is the input.
pub fn equivalent_roughness(force: &LineSpectrum, interaction: &LinearInteraction) -> LineSpectrum {
    let sums = interaction.receptance_sums(force.fundamental, force.lines.len());
    force.map_lines(|m, force| -force * sums[m])
}

/// The spectra of one wheel revolution of a time-domain run, in a set of bands.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImpactSpectra {
    /// Train speed V [m/s].
    pub speed: f64,
    /// The one-third-octave bands; the spectra run up to the highest band's upper edge.
    pub bands: Vec<Band>,
    /// Contact force \[N\]; line 0 is the mean, the static load.
    pub force: LineSpectrum,
    /// The defect input x₀ \[m\] (positive for an indentation); line 0 is its mean.
    pub trajectory: LineSpectrum,
    /// Equivalent roughness R_eq \[m\], eq. (10); no mean line.
    pub equivalent_roughness: LineSpectrum,
}

/// One one-third-octave band of [`ImpactSpectra`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RoughnessBand {
    /// The band.
    pub band: Band,
    /// Wavelength λ = V/f_m at the band's exact mid-band frequency \[m\].
    pub wavelength: f64,
    /// Contact-force fluctuation \[N²\].
    pub force: BandLevel,
    /// Equivalent roughness \[m²\].
    pub equivalent_roughness: BandLevel,
    /// Defect input x₀ \[m²\].
    pub trajectory: BandLevel,
}

impl RoughnessBand {
    /// Force level [dB re 1 N].
    pub fn force_db(&self) -> f64 {
        self.force.level_db(Reference::Force)
    }

    /// Equivalent-roughness level [dB re 1 µm].
    pub fn equivalent_roughness_db(&self) -> f64 {
        self.equivalent_roughness.level_db(Reference::Displacement)
    }

    /// Level of the defect input x₀ [dB re 1 µm].
    pub fn trajectory_db(&self) -> f64 {
        self.trajectory.level_db(Reference::Displacement)
    }
}

/// Overall levels over a set of bands: the sum of their mean squares.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OverallLevels {
    /// Force [dB re 1 N].
    pub force_db: f64,
    /// Equivalent roughness [dB re 1 µm].
    pub equivalent_roughness_db: f64,
    /// Defect input x₀ [dB re 1 µm].
    pub trajectory_db: f64,
}

impl OverallLevels {
    /// The overall levels of some bands (for example those from 20 Hz to 5 kHz).
    pub fn of(rows: &[RoughnessBand]) -> Self {
        let total = |pick: fn(&RoughnessBand) -> BandLevel| {
            rows.iter().map(|r| pick(r).mean_square).sum::<f64>()
        };
        OverallLevels {
            force_db: level_db(total(|r| r.force), Reference::Force),
            equivalent_roughness_db: level_db(
                total(|r| r.equivalent_roughness),
                Reference::Displacement,
            ),
            trajectory_db: level_db(total(|r| r.trajectory), Reference::Displacement),
        }
    }
}

impl ImpactSpectra {
    /// The spectra of a time history of one revolution at speed V [m/s] of a wheel of radius
    /// r \[m\], up to the upper edge of the highest of `bands`.
    ///
    /// The period is T = 2πr/V, so the lines lie at multiples of V/(2πr). The force becomes an
    /// equivalent roughness through `interaction`, which should hold the receptances of the
    /// time-domain model (e.g. [`LinearInteraction::of_system`]): then R_eq equals x₀ wherever
    /// the contact behaves linearly.
    ///
    /// # Errors
    /// A non-positive speed or radius; [`crate::Error::RecordTooShort`] for a history shorter
    /// than one revolution; a period that is not a whole number of the history's steps;
    /// [`crate::Error::BandNotResolved`] for a band above the Nyquist frequency of the step.
    pub fn new(
        history: &TimeHistory,
        speed: f64,
        wheel_radius: f64,
        interaction: &LinearInteraction,
        bands: &[Band],
    ) -> Result<Self> {
        Self::with_tail(history, None, None, speed, wheel_radius, interaction, bands)
    }

    /// As [`ImpactSpectra::new`], for a history that ends where a [`SettledTail`] of the
    /// contact force takes over (x₀ is zero there); `None` for a whole revolution. With the
    /// wheel's `trajectory`, x₀'s lines are its Fourier series in closed form where its
    /// defects have one ([`WheelTrajectory::fourier_coefficients`]), instead of the transform
    /// of its samples.
    ///
    /// # Errors
    /// As for [`ImpactSpectra::new`].
    pub fn with_tail(
        history: &TimeHistory,
        tail: Option<&SettledTail>,
        trajectory: Option<&WheelTrajectory>,
        speed: f64,
        wheel_radius: f64,
        interaction: &LinearInteraction,
        bands: &[Band],
    ) -> Result<Self> {
        require_positive("speed", speed, Unit::M_PER_S)?;
        require_positive("wheel radius", wheel_radius, Unit::M)?;
        let period = std::f64::consts::TAU * wheel_radius / speed;
        let limit = bands.iter().map(|b| b.upper).fold(0.0, f64::max);
        let step = history.time_step();
        // Without a tail the record must hold the whole revolution.
        for samples in [&history.contact_force, &history.trajectory] {
            if tail.is_none() && (samples.len() as f64) < (period / step).round() {
                return Err(crate::Error::RecordTooShort {
                    record_ms: samples.len() as f64 * step * 1e3,
                    samples: samples.len(),
                    period_ms: period * 1e3,
                });
            }
        }
        let lines = (limit * period).floor() as usize + 1;
        let rest = tail.map_or_else(Vec::new, |tail| tail.force_dft_lines(lines));
        let force_kinks: Vec<SlopeJump> = history.kinks.iter().map(InputKink::of_force).collect();
        let force = PeriodRecord {
            recorded: &history.contact_force,
            tail: &rest,
            kinks: &force_kinks,
        };
        let checked = |full: LineSpectrum| {
            full.check_bands(bands)?;
            Ok::<_, crate::Error>(full.into_truncated(limit))
        };
        let samples = (period / step).round() as usize;
        // The closed form has no Nyquist line: the samples give it where the lines reach it.
        let closed_form = trajectory
            .filter(|_| 2 * (lines - 1) < samples)
            .and_then(|t| t.fourier_coefficients(lines));
        let (force, trajectory) = match closed_form {
            Some(coefficients) => {
                let [force] = LineSpectrum::from_records_and_tails([force], step, period, limit)?;
                let x0 = LineSpectrum::from_fourier_coefficients(
                    coefficients,
                    force.fundamental,
                    force.upper_limit,
                );
                (checked(force)?, checked(x0)?)
            }
            None => {
                let input_kinks: Vec<SlopeJump> =
                    history.kinks.iter().map(InputKink::of_trajectory).collect();
                // x₀ is zero over the tail: it starts after the last defect.
                let trajectory = PeriodRecord {
                    recorded: &history.trajectory,
                    tail: &[],
                    kinks: &input_kinks,
                };
                let [force, trajectory] =
                    LineSpectrum::from_records_and_tails([force, trajectory], step, period, limit)?;
                (checked(force)?, checked(trajectory)?)
            }
        };
        let equivalent_roughness = equivalent_roughness(&force, interaction);
        Ok(ImpactSpectra {
            speed,
            bands: bands.to_vec(),
            force,
            trajectory,
            equivalent_roughness,
        })
    }

    /// Frees the lines of the three spectra, keeping their fundamentals and limits: what a
    /// sweep that keeps only levels holds of them.
    pub(crate) fn drop_lines(&mut self) {
        for spectrum in [
            &mut self.force,
            &mut self.trajectory,
            &mut self.equivalent_roughness,
        ] {
            spectrum.lines = Vec::new();
        }
    }

    /// The one-third-octave levels of the three spectra in each band.
    pub fn band_levels(&self) -> Vec<RoughnessBand> {
        let levels = |spectrum: &LineSpectrum| {
            spectrum
                .band_levels(&self.bands)
                .expect("the bands were checked against the spectra when they were built")
        };
        let (force, roughness, trajectory) = (
            levels(&self.force),
            levels(&self.equivalent_roughness),
            levels(&self.trajectory),
        );
        self.bands
            .iter()
            .enumerate()
            .map(|(i, &band)| RoughnessBand {
                band,
                wavelength: self.speed / band.centre,
                force: force[i],
                equivalent_roughness: roughness[i],
                trajectory: trajectory[i],
            })
            .collect()
    }

    /// The overall levels over all the bands.
    pub fn overall(&self) -> OverallLevels {
        OverallLevels::of(&self.band_levels())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::HertzContact;
    use crate::track::RationalReceptance;
    use crate::wheel::LumpedWheel;
    use num_complex::Complex64;

    #[test]
    fn eq_10_inverts_eq_9() {
        let interaction = LinearInteraction::linearised(
            LumpedWheel::three_mass().into(),
            &HertzContact::default(),
            50e3,
            RationalReceptance::wu_thompson_2002().into(),
        )
        .unwrap();
        let roughness = LineSpectrum {
            fundamental: 5.0,
            lines: (0..2000)
                .map(|m| Complex64::from_polar(1e-5 / (1.0 + m as f64).powi(2), m as f64))
                .collect(),
            upper_limit: 10e3,
        };
        let back = equivalent_roughness(&interaction.force(&roughness), &interaction);
        for m in 1..2000 {
            let (r, b) = (roughness.lines[m], back.lines[m]);
            assert!((r - b).norm() <= 1e-12 * r.norm(), "line {m}: {r} vs {b}");
        }
    }
}
