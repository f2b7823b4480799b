//! The summary of a run in people's units: what `summary.json` holds, one object per case.
//!
//! Keys carry their unit: SI values times 3.6 for km/h, 1e3 for ms and kN, 1e6 for µs. A
//! quantity that does not exist for a case (the periodicity of a single revolution, the level
//! of bands without a harmonic) is `None`, written as null.

use serde::{Deserialize, Serialize};

use crate::roughness::OverallLevels;
use crate::scenario::Case;
use crate::study::CaseOutcome;
use crate::units::KN;

/// One loss of contact [ms from the start of the defect].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactLossSummary {
    /// When contact is lost \[ms\].
    pub start_ms: f64,
    /// When it is regained \[ms\].
    pub end_ms: f64,
}

/// One impact: the wheel coming back onto the rail after a loss of contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ImpactSummaryRow {
    /// When contact is regained \[ms\].
    pub time_ms: f64,
    /// The peak force of the re-contact \[kN\].
    pub peak_force_kn: f64,
    /// When that peak occurs \[ms\].
    pub peak_time_ms: f64,
}

/// The fit of a fitted track over its band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FitSummary {
    /// The band of the fit [Hz].
    pub band_hz: Option<[f64; 2]>,
    /// Largest magnitude error against the exact receptance [dB].
    pub max_error_db: f64,
    /// Root-mean-square magnitude error [dB].
    pub rms_error_db: f64,
    /// Largest phase error [degrees].
    pub max_phase_error_deg: f64,
}

/// The track of a case: eq. (7)'s order and coefficients and, when fitted, the fit's errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackSummary {
    /// Order N of eq. (7).
    pub order: usize,
    /// b₁ … b_N (SI).
    pub numerator_si: Vec<f64>,
    /// a₁ … a_N (SI).
    pub denominator_si: Vec<f64>,
    /// The fit, when the receptance was fitted.
    pub fit: Option<FitSummary>,
}

/// Overall levels over 20–5000 Hz; `None` where no band holds a harmonic.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LevelsSummary {
    /// Contact force [dB re 1 N].
    pub force_db_re_1_n: Option<f64>,
    /// Equivalent roughness, eq. (10) [dB re 1 µm].
    pub equivalent_roughness_db_re_1_um: Option<f64>,
    /// The defect input x₀ [dB re 1 µm].
    pub x0_db_re_1_um: Option<f64>,
}

/// The summary of one case, as written to `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseSummary {
    /// The case's label.
    pub defect: String,
    /// Train speed [km/h].
    pub speed_kmh: f64,
    /// Static wheel load W \[kN\].
    pub static_load_kn: f64,
    /// Wheel radius \[m\].
    pub wheel_radius_m: f64,
    /// Hertz constant [GN/m^1.5]; `None` for a linear contact spring.
    pub hertz_constant_gn_per_m1_5: Option<f64>,
    /// Largest contact force \[kN\].
    pub peak_force_kn: f64,
    /// When it occurs \[ms\].
    pub peak_time_ms: f64,
    /// Peak force over the static load.
    pub peak_ratio: f64,
    /// Smallest contact force \[kN\].
    pub min_force_kn: f64,
    /// When it occurs \[ms\].
    pub min_force_time_ms: f64,
    /// Number of losses of contact.
    pub loss_of_contact_count: usize,
    /// Total time out of contact \[ms\].
    pub time_out_of_contact_ms: f64,
    /// Every loss of contact.
    pub losses_of_contact: Vec<ContactLossSummary>,
    /// Number of impacts (re-contacts after a loss of contact).
    pub impact_count: usize,
    /// Every impact.
    pub impacts: Vec<ImpactSummaryRow>,
    /// RK4 step \[µs\].
    pub time_step_us: f64,
    /// Stability limit of RK4 at the peak force \[µs\].
    pub stability_limit_us: f64,
    /// Duration of one wheel revolution \[ms\].
    pub revolution_ms: f64,
    /// Revolutions integrated.
    pub revolutions: usize,
    /// Relative change of the state over the last revolution; `None` for one revolution.
    pub periodic_change: Option<f64>,
    /// RK4 steps taken.
    pub steps: usize,
    /// The track.
    pub track: TrackSummary,
    /// Overall levels over 20–5000 Hz.
    pub levels_20_5000_hz: Option<LevelsSummary>,
}

/// A value that exists only when finite.
fn finite(value: f64) -> Option<f64> {
    value.is_finite().then_some(value)
}

impl TrackSummary {
    /// The track of a case.
    pub fn of(case: &Case) -> Self {
        let receptance = &case.track.receptance;
        TrackSummary {
            order: receptance.order(),
            numerator_si: receptance.numerator.clone(),
            denominator_si: receptance.denominator.clone(),
            fit: case.track.fit.as_ref().map(|f| FitSummary {
                band_hz: case.track.fit_band_hz,
                max_error_db: f.report.max_error_db,
                rms_error_db: f.report.rms_error_db,
                max_phase_error_deg: f.report.max_phase_error_deg,
            }),
        }
    }
}

impl LevelsSummary {
    /// Overall levels, `None` for −∞ dB.
    pub fn of(levels: &OverallLevels) -> Self {
        LevelsSummary {
            force_db_re_1_n: finite(levels.force_db),
            equivalent_roughness_db_re_1_um: finite(levels.equivalent_roughness_db),
            x0_db_re_1_um: finite(levels.trajectory_db),
        }
    }
}

impl CaseSummary {
    /// The summary of an outcome.
    pub fn of(outcome: &CaseOutcome) -> Self {
        let (case, r) = (&outcome.case, &outcome.response);
        let s = &r.summary;
        CaseSummary {
            defect: case.label.clone(),
            speed_kmh: outcome.speed * 3.6,
            static_load_kn: s.static_load / KN,
            wheel_radius_m: case.wheel_radius,
            hertz_constant_gn_per_m1_5: case.system.contact.hertz().map(|h| h.constant / 1e9),
            peak_force_kn: s.peak_force / KN,
            peak_time_ms: s.peak_time * 1e3,
            peak_ratio: s.peak_ratio(),
            min_force_kn: s.min_force / KN,
            min_force_time_ms: s.min_force_time * 1e3,
            loss_of_contact_count: s.loss_of_contact_count(),
            time_out_of_contact_ms: s.time_out_of_contact() * 1e3,
            losses_of_contact: s
                .losses_of_contact
                .iter()
                .map(|l| ContactLossSummary {
                    start_ms: l.start * 1e3,
                    end_ms: l.end * 1e3,
                })
                .collect(),
            impact_count: s.impacts.len(),
            impacts: s
                .impacts
                .iter()
                .map(|i| ImpactSummaryRow {
                    time_ms: i.time * 1e3,
                    peak_force_kn: i.peak_force / KN,
                    peak_time_ms: i.peak_time * 1e3,
                })
                .collect(),
            time_step_us: r.time_step * 1e6,
            stability_limit_us: outcome.stability_limit * 1e6,
            revolution_ms: case.trajectory.circumference() / outcome.speed * 1e3,
            revolutions: r.revolutions,
            periodic_change: r.periodic_change.and_then(finite),
            steps: r.steps,
            track: TrackSummary::of(case),
            levels_20_5000_hz: Some(LevelsSummary::of(&outcome.spectra.overall)),
        }
    }
}
