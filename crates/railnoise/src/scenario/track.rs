//! `[track]`: the track model at the contact point.
//!
//! Either the paper's eq. (7) coefficients, user coefficients, or the physical track of
//! section 3.2 (Table 1's parameters, each overridable by its key, or every key given), whose
//! exact receptance is fitted by eq. (7) over `fit_band_hz` at `fit_order`.

use serde::{Deserialize, Serialize};

use super::lateral::LateralTrackSpec;
use super::receptance_checks::{check_rational, require_passive};
use crate::error::{Error, Result};
use crate::interaction::MAX_TRACK_ORDER;
use crate::scenario::{keyed, Checker};
use crate::track::{
    fit_track, BeamTheory, FitBand, FitCriterion, FitOptions, Foundation, RationalFit,
    RationalReceptance, TrackParameters, TrackStateSpace,
};
use crate::units::count_error;

/// The table name in messages and in the range table.
const TABLE: &str = "[track]";

/// The named track models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TrackModelName {
    /// Eq. (7) with the coefficients of Fig. 6.
    #[serde(rename = "wu-thompson-2002")]
    WuThompson2002,
    /// Eq. (7) with user coefficients `numerator_si` and `denominator_si`.
    Rational,
    /// The continuously supported track with Table 1's parameters, each overridable.
    #[serde(rename = "table-1")]
    Table1,
    /// The continuously supported track with every physical parameter given.
    Continuous,
}

/// Default fit band \[Hz\]: the paper's 50–5000 Hz (section 3.2).
pub const DEFAULT_FIT_BAND_HZ: [f64; 2] = [50.0, 5000.0];
/// Default fit order: eq. (7) as printed.
pub const DEFAULT_FIT_ORDER: usize = 4;
/// Default largest fit error \[dB\].
pub const DEFAULT_FIT_TOLERANCE_DB: f64 = 3.0;
/// Samples per decade of the fit band.
const FIT_POINTS_PER_DECADE: f64 = 100.0;

/// The `[track]` table, by `model`; each model takes exactly its own keys.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", deny_unknown_fields)]
pub enum TrackSpec {
    /// Eq. (7) with the coefficients of Fig. 6; no other key.
    #[serde(rename = "wu-thompson-2002")]
    WuThompson2002 {
        /// `[track.lateral]`, for the noise stage (which uses Table 1 for this model).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        lateral: Option<LateralTrackSpec>,
    },
    /// Eq. (7) with user coefficients.
    #[serde(rename = "rational")]
    Rational {
        /// b₁ … b_N of eq. (7), SI (H in m/N, s in rad/s), highest power first.
        numerator_si: Vec<f64>,
        /// a₁ … a_N of eq. (7), SI, highest power first, the leading 1 omitted.
        denominator_si: Vec<f64>,
        /// `[track.lateral]`, for the noise stage (which uses Table 1 for this model).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        lateral: Option<LateralTrackSpec>,
    },
    /// The physical track of Table 1, any key overriding, fitted by eq. (7).
    #[serde(rename = "table-1")]
    Table1(Table1Track),
    /// A physical track with every key given, fitted by eq. (7).
    #[serde(rename = "continuous")]
    Continuous(ContinuousTrack),
}

/// `[track]` with `model = "table-1"`: every physical key optional (Table 1's value).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table1Track {
    /// Rail Young's modulus E \[GPa\]; Table 1: 210.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_youngs_modulus_gpa: Option<f64>,
    /// Rail shear modulus G \[GPa\]; Table 1: 77.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_shear_modulus_gpa: Option<f64>,
    /// Rail density ρ [kg/m³]; Table 1: 7850.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_density_kg_per_m3: Option<f64>,
    /// Rail loss factor η_r (on E and G); Table 1: 0.02.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_loss_factor: Option<f64>,
    /// Rail cross-section area A \[cm²\]; Table 1: 76.9.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_area_cm2: Option<f64>,
    /// Rail second moment of area for vertical bending I \[cm⁴\]; Table 1: 3055.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_second_moment_cm4: Option<f64>,
    /// Timoshenko shear coefficient κ; Table 1: 0.4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_shear_coefficient: Option<f64>,
    /// Pad stiffness per unit length of rail k_p [MN/m²]; Table 1: 583.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pad_stiffness_mn_per_m2: Option<f64>,
    /// Pad loss factor η_p; Table 1: 0.25.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pad_loss_factor: Option<f64>,
    /// Sleeper mass per unit length of rail (half a sleeper) m_s [kg/m]; Table 1: 270.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sleeper_mass_kg_per_m: Option<f64>,
    /// Ballast stiffness per unit length of rail k_b [MN/m²]; Table 1: 83.3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ballast_stiffness_mn_per_m2: Option<f64>,
    /// Ballast loss factor η_b; Table 1: 1.0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ballast_loss_factor: Option<f64>,
    /// Sleeper spacing \[m\] (positions of the track decay rate); section 3.2: 0.6.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sleeper_spacing_m: Option<f64>,
    /// `"timoshenko"` (default) or `"euler-bernoulli"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beam: Option<BeamTheory>,
    /// `"pad-sleeper-ballast"` (default) or `"winkler"` (no sleeper mass).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub foundation: Option<Foundation>,
    /// Band of the rational fit \[Hz\]; default [50, 5000].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_band_hz: Option<[f64; 2]>,
    /// Order N of the fit; default 4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_order: Option<usize>,
    /// Largest magnitude error of the fit over its band \[dB\]; default 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_tolerance_db: Option<f64>,
    /// `"sanathanan-koerner"` (default), `"least-squares"` or `"minimax"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_criterion: Option<FitCriterion>,
    /// `[track.lateral]`: lateral bending, torsion and the contact position, for the noise
    /// stage.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral: Option<LateralTrackSpec>,
}

/// `[track]` with `model = "continuous"`: every physical key required.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContinuousTrack {
    /// Rail Young's modulus E \[GPa\].
    pub rail_youngs_modulus_gpa: f64,
    /// Rail shear modulus G \[GPa\].
    pub rail_shear_modulus_gpa: f64,
    /// Rail density ρ [kg/m³].
    pub rail_density_kg_per_m3: f64,
    /// Rail loss factor η_r (on E and G).
    pub rail_loss_factor: f64,
    /// Rail cross-section area A \[cm²\].
    pub rail_area_cm2: f64,
    /// Rail second moment of area for vertical bending I \[cm⁴\].
    pub rail_second_moment_cm4: f64,
    /// Timoshenko shear coefficient κ.
    pub rail_shear_coefficient: f64,
    /// Pad stiffness per unit length of rail k_p [MN/m²].
    pub pad_stiffness_mn_per_m2: f64,
    /// Pad loss factor η_p.
    pub pad_loss_factor: f64,
    /// Sleeper mass per unit length of rail (half a sleeper) m_s [kg/m].
    pub sleeper_mass_kg_per_m: f64,
    /// Ballast stiffness per unit length of rail k_b [MN/m²].
    pub ballast_stiffness_mn_per_m2: f64,
    /// Ballast loss factor η_b.
    pub ballast_loss_factor: f64,
    /// Sleeper spacing \[m\] (positions of the track decay rate).
    pub sleeper_spacing_m: f64,
    /// `"timoshenko"` or `"euler-bernoulli"`.
    pub beam: BeamTheory,
    /// `"pad-sleeper-ballast"` or `"winkler"`.
    pub foundation: Foundation,
    /// Band of the rational fit \[Hz\]; default [50, 5000].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_band_hz: Option<[f64; 2]>,
    /// Order N of the fit; default 4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_order: Option<usize>,
    /// Largest magnitude error of the fit over its band \[dB\]; default 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_tolerance_db: Option<f64>,
    /// `"sanathanan-koerner"` (default), `"least-squares"` or `"minimax"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_criterion: Option<FitCriterion>,
    /// `[track.lateral]`: lateral bending, torsion and the contact position, for the noise
    /// stage.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral: Option<LateralTrackSpec>,
}

/// The fit keys, whichever physical model carries them.
#[derive(Debug, Clone, Copy, PartialEq)]
struct FitKeys {
    band_hz: Option<[f64; 2]>,
    order: Option<usize>,
    tolerance_db: Option<f64>,
    criterion: Option<FitCriterion>,
}

/// A track ready for the time-domain model, with what it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedTrack {
    /// Eq. (7): the given or the fitted receptance.
    pub receptance: RationalReceptance,
    /// Its state space: eq. (8b) up to order 4, the real modal form above (the companion
    /// matrix of a high-order fit spans too many orders of magnitude).
    pub state_space: TrackStateSpace,
    /// The physical track, when the model is one.
    pub physical: Option<TrackParameters>,
    /// The fit and its accuracy, when the receptance was fitted.
    pub fit: Option<RationalFit>,
    /// The band it was fitted over \[Hz\].
    pub fit_band_hz: Option<[f64; 2]>,
}

impl TrackSpec {
    /// `model = "table-1"` with no overrides: Table 1 fitted at order 4 over 50–5000 Hz.
    pub fn table_1() -> Self {
        TrackSpec::Table1(Table1Track::default())
    }

    /// Which model.
    pub fn model(&self) -> TrackModelName {
        match self {
            TrackSpec::WuThompson2002 { .. } => TrackModelName::WuThompson2002,
            TrackSpec::Rational { .. } => TrackModelName::Rational,
            TrackSpec::Table1(_) => TrackModelName::Table1,
            TrackSpec::Continuous(_) => TrackModelName::Continuous,
        }
    }

    /// The fit criterion (the default for models that are not fitted).
    pub fn fit_criterion(&self) -> FitCriterion {
        self.fit_keys()
            .and_then(|f| f.criterion)
            .unwrap_or_default()
    }

    fn fit_keys(&self) -> Option<FitKeys> {
        let keys = |band_hz, order, tolerance_db, criterion| FitKeys {
            band_hz,
            order,
            tolerance_db,
            criterion,
        };
        match self {
            TrackSpec::WuThompson2002 { .. } | TrackSpec::Rational { .. } => None,
            TrackSpec::Table1(t) => Some(keys(
                t.fit_band_hz,
                t.fit_order,
                t.fit_tolerance_db,
                t.fit_criterion,
            )),
            TrackSpec::Continuous(t) => Some(keys(
                t.fit_band_hz,
                t.fit_order,
                t.fit_tolerance_db,
                t.fit_criterion,
            )),
        }
    }

    /// Checks every physical key against its range (`[track.lateral]` is checked on its own,
    /// [`LateralTrackSpec::check`]).
    ///
    /// # Errors
    /// The first value outside its domain or, unless allowed, its plausible range.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        match self {
            TrackSpec::WuThompson2002 { .. } => return Ok(()),
            TrackSpec::Rational {
                numerator_si,
                denominator_si,
                ..
            } => return check_rational(numerator_si, denominator_si, checker),
            TrackSpec::Table1(t) => t.check(checker)?,
            TrackSpec::Continuous(t) => t.check(checker)?,
        }
        let fit = self.fit_keys().expect("a physical track has fit keys");
        if let Some(band) = fit.band_hz {
            checker.list(TABLE, "fit_band_hz", &band)?;
        }
        checker.optional(TABLE, "fit_tolerance_db", fit.tolerance_db)
    }

    /// The track this table describes.
    ///
    /// # Errors
    /// Invalid values, named by their key; a fit that misses the receptance by more than its
    /// tolerance; each with the table.
    pub fn track_model(&self) -> Result<PreparedTrack> {
        self.unlocated_track_model().map_err(|e| e.within(TABLE))
    }

    fn unlocated_track_model(&self) -> Result<PreparedTrack> {
        let physical = match self {
            TrackSpec::WuThompson2002 { .. } => {
                return Ok(PreparedTrack::rational(
                    RationalReceptance::wu_thompson_2002(),
                ))
            }
            TrackSpec::Rational {
                numerator_si,
                denominator_si,
                ..
            } => {
                let receptance =
                    RationalReceptance::new(numerator_si.clone(), denominator_si.clone())?;
                require_passive(&receptance, "numerator_si and denominator_si", "")?;
                return Ok(PreparedTrack::rational(receptance));
            }
            TrackSpec::Table1(t) => t.physical(),
            TrackSpec::Continuous(t) => t.physical(),
        };
        physical.validate().map_err(|e| keyed(TABLE, e))?;
        fitted(
            physical,
            self.fit_keys().expect("a physical track has fit keys"),
        )
    }
}

impl PreparedTrack {
    /// A track given by its coefficients: nothing physical, nothing fitted.
    fn rational(receptance: RationalReceptance) -> Self {
        let state_space = receptance.state_space();
        PreparedTrack {
            receptance,
            state_space,
            physical: None,
            fit: None,
            fit_band_hz: None,
        }
    }
}

impl Table1Track {
    fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.optional(
            TABLE,
            "rail_youngs_modulus_gpa",
            self.rail_youngs_modulus_gpa,
        )?;
        checker.optional(TABLE, "rail_shear_modulus_gpa", self.rail_shear_modulus_gpa)?;
        checker.optional(TABLE, "rail_density_kg_per_m3", self.rail_density_kg_per_m3)?;
        checker.optional(TABLE, "rail_loss_factor", self.rail_loss_factor)?;
        checker.optional(TABLE, "rail_area_cm2", self.rail_area_cm2)?;
        checker.optional(TABLE, "rail_second_moment_cm4", self.rail_second_moment_cm4)?;
        checker.optional(TABLE, "rail_shear_coefficient", self.rail_shear_coefficient)?;
        checker.optional(
            TABLE,
            "pad_stiffness_mn_per_m2",
            self.pad_stiffness_mn_per_m2,
        )?;
        checker.optional(TABLE, "pad_loss_factor", self.pad_loss_factor)?;
        checker.optional(TABLE, "sleeper_mass_kg_per_m", self.sleeper_mass_kg_per_m)?;
        checker.optional(
            TABLE,
            "ballast_stiffness_mn_per_m2",
            self.ballast_stiffness_mn_per_m2,
        )?;
        checker.optional(TABLE, "ballast_loss_factor", self.ballast_loss_factor)?;
        checker.optional(TABLE, "sleeper_spacing_m", self.sleeper_spacing_m)?;
        Ok(())
    }

    /// Table 1 with the given keys in place, in SI.
    pub(super) fn physical(&self) -> TrackParameters {
        let base = TrackParameters::table_1();
        TrackParameters {
            rail_youngs_modulus: self
                .rail_youngs_modulus_gpa
                .map_or(base.rail_youngs_modulus, |v| v * 1e9),
            rail_shear_modulus: self
                .rail_shear_modulus_gpa
                .map_or(base.rail_shear_modulus, |v| v * 1e9),
            rail_density: self
                .rail_density_kg_per_m3
                .map_or(base.rail_density, |v| v * 1.0),
            rail_loss_factor: self
                .rail_loss_factor
                .map_or(base.rail_loss_factor, |v| v * 1.0),
            rail_area: self.rail_area_cm2.map_or(base.rail_area, |v| v * 1e-4),
            rail_second_moment_of_area: self
                .rail_second_moment_cm4
                .map_or(base.rail_second_moment_of_area, |v| v * 1e-8),
            rail_shear_coefficient: self
                .rail_shear_coefficient
                .map_or(base.rail_shear_coefficient, |v| v * 1.0),
            pad_stiffness: self
                .pad_stiffness_mn_per_m2
                .map_or(base.pad_stiffness, |v| v * 1e6),
            pad_loss_factor: self
                .pad_loss_factor
                .map_or(base.pad_loss_factor, |v| v * 1.0),
            sleeper_mass: self
                .sleeper_mass_kg_per_m
                .map_or(base.sleeper_mass, |v| v * 1.0),
            ballast_stiffness: self
                .ballast_stiffness_mn_per_m2
                .map_or(base.ballast_stiffness, |v| v * 1e6),
            ballast_loss_factor: self
                .ballast_loss_factor
                .map_or(base.ballast_loss_factor, |v| v * 1.0),
            sleeper_spacing: self
                .sleeper_spacing_m
                .map_or(base.sleeper_spacing, |v| v * 1.0),
            beam_theory: self.beam.unwrap_or_default(),
            foundation: self.foundation.unwrap_or_default(),
        }
    }
}

impl ContinuousTrack {
    fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.check(
            TABLE,
            "rail_youngs_modulus_gpa",
            None,
            self.rail_youngs_modulus_gpa,
        )?;
        checker.check(
            TABLE,
            "rail_shear_modulus_gpa",
            None,
            self.rail_shear_modulus_gpa,
        )?;
        checker.check(
            TABLE,
            "rail_density_kg_per_m3",
            None,
            self.rail_density_kg_per_m3,
        )?;
        checker.check(TABLE, "rail_loss_factor", None, self.rail_loss_factor)?;
        checker.check(TABLE, "rail_area_cm2", None, self.rail_area_cm2)?;
        checker.check(
            TABLE,
            "rail_second_moment_cm4",
            None,
            self.rail_second_moment_cm4,
        )?;
        checker.check(
            TABLE,
            "rail_shear_coefficient",
            None,
            self.rail_shear_coefficient,
        )?;
        checker.check(
            TABLE,
            "pad_stiffness_mn_per_m2",
            None,
            self.pad_stiffness_mn_per_m2,
        )?;
        checker.check(TABLE, "pad_loss_factor", None, self.pad_loss_factor)?;
        checker.check(
            TABLE,
            "sleeper_mass_kg_per_m",
            None,
            self.sleeper_mass_kg_per_m,
        )?;
        checker.check(
            TABLE,
            "ballast_stiffness_mn_per_m2",
            None,
            self.ballast_stiffness_mn_per_m2,
        )?;
        checker.check(TABLE, "ballast_loss_factor", None, self.ballast_loss_factor)?;
        checker.check(TABLE, "sleeper_spacing_m", None, self.sleeper_spacing_m)?;
        Ok(())
    }

    /// The given track, in SI.
    pub(super) fn physical(&self) -> TrackParameters {
        TrackParameters {
            rail_youngs_modulus: self.rail_youngs_modulus_gpa * 1e9,
            rail_shear_modulus: self.rail_shear_modulus_gpa * 1e9,
            rail_density: self.rail_density_kg_per_m3 * 1.0,
            rail_loss_factor: self.rail_loss_factor * 1.0,
            rail_area: self.rail_area_cm2 * 1e-4,
            rail_second_moment_of_area: self.rail_second_moment_cm4 * 1e-8,
            rail_shear_coefficient: self.rail_shear_coefficient * 1.0,
            pad_stiffness: self.pad_stiffness_mn_per_m2 * 1e6,
            pad_loss_factor: self.pad_loss_factor * 1.0,
            sleeper_mass: self.sleeper_mass_kg_per_m * 1.0,
            ballast_stiffness: self.ballast_stiffness_mn_per_m2 * 1e6,
            ballast_loss_factor: self.ballast_loss_factor * 1.0,
            sleeper_spacing: self.sleeper_spacing_m * 1.0,
            beam_theory: self.beam,
            foundation: self.foundation,
        }
    }
}

/// Fits eq. (7) to the physical track's exact receptance.
fn fitted(physical: TrackParameters, keys: FitKeys) -> Result<PreparedTrack> {
    let [low_hz, high_hz] = keys.band_hz.unwrap_or(DEFAULT_FIT_BAND_HZ);
    let band = FitBand {
        low_hz,
        high_hz,
        points: fit_points(low_hz, high_hz),
    };
    band.validate().map_err(|e| e.within("fit_band_hz"))?;
    let options = FitOptions {
        order: keys.order.unwrap_or(DEFAULT_FIT_ORDER),
        criterion: keys.criterion.unwrap_or_default(),
        tolerance_db: keys.tolerance_db.unwrap_or(DEFAULT_FIT_TOLERANCE_DB),
    };
    if options.order < 2 {
        return Err(count_error(
            "fit_order",
            options.order,
            ">= 2 (eq. 7 needs at least one resonance)",
        ));
    }
    if options.order > MAX_TRACK_ORDER {
        // Checked here rather than when the run builds its state space, so that `track`
        // refuses what `run` could not integrate.
        return Err(count_error(
            "fit_order",
            options.order,
            format!("<= {MAX_TRACK_ORDER} (the most track states a run integrates)"),
        ));
    }
    let fit = fit_track(&physical, &band, &options).map_err(|e| match e {
        Error::FitOrderUnsupported { .. } | Error::FitInaccurate { .. } => e.within("fit_order"),
        other => other,
    })?;
    require_passive(
        &fit.receptance,
        &format!(
            "fit_order = {} ({:?} fit)",
            options.order, options.criterion
        ),
        "; choose another fit_order or fit_criterion",
    )?;
    let state_space = if options.order <= DEFAULT_FIT_ORDER {
        fit.receptance.state_space()
    } else {
        fit.modal_state_space()
    };
    Ok(PreparedTrack {
        receptance: fit.receptance.clone(),
        state_space,
        physical: Some(physical),
        fit: Some(fit),
        fit_band_hz: Some([low_hz, high_hz]),
    })
}

/// Log-spaced samples of a fit band: 100 per decade, at least 50.
fn fit_points(low_hz: f64, high_hz: f64) -> usize {
    if !(low_hz > 0.0 && high_hz > low_hz && high_hz.is_finite()) {
        return 2;
    }
    ((high_hz / low_hz).log10() * FIT_POINTS_PER_DECADE)
        .ceil()
        .max(50.0) as usize
        + 1
}
