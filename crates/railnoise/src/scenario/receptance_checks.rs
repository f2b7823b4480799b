//! What a track's receptance must be, whoever gave it: plausible in size (for a user's eq. (7)
//! coefficients) and passive (for those and for every fit).

use crate::error::{Error, Result};
use crate::scenario::ranges::{key, Domain, KeyRange};
use crate::scenario::Checker;
use crate::track::RationalReceptance;
use crate::units::Unit;

const TABLE: &str = "[track]";

/// Plausible static receptance H(0) of a rail [m/N]: a static stiffness of 1 MN/m to 10 GN/m
/// (ballasted and slab tracks have 20–500 MN/m).
const STATIC_RECEPTANCE: KeyRange = key(
    TABLE,
    "numerator_si and denominator_si: the static receptance H(0) = b_N/a_N",
    None,
    Unit::M_PER_N,
    Domain::Positive,
    [1e-10, 1e-6],
);

/// Plausible largest |H(iω)| over 1 Hz–20 kHz [m/N]: a resonance may be some hundred times
/// the static receptance, no more for a damped track.
const PEAK_RECEPTANCE: KeyRange = key(
    TABLE,
    "numerator_si and denominator_si: the largest |H(iω)| over 1 Hz–20 kHz",
    None,
    Unit::M_PER_N,
    Domain::Positive,
    [1e-10, 1e-5],
);

/// Checks a user's eq. (7) coefficients by what they mean: the receptance they give, so that a
/// mistyped coefficient (1e300) is refused here, naming the keys, not found as `inf` in an
/// output. Coefficients that do not make a receptance at all are left to
/// [`TrackSpec::track_model`], which says why.
pub(super) fn check_rational(
    numerator: &[f64],
    denominator: &[f64],
    checker: &mut Checker,
) -> Result<()> {
    let Ok(receptance) = RationalReceptance::new(numerator.to_vec(), denominator.to_vec()) else {
        return Ok(());
    };
    checker.derived(
        &STATIC_RECEPTANCE,
        STATIC_RECEPTANCE.key,
        receptance.static_receptance(),
    )?;
    let peak = (0..=430)
        .map(|i| 2.0 * std::f64::consts::PI * 10f64.powf(i as f64 / 100.0))
        .map(|omega| receptance.receptance(omega).norm())
        .fold(
            0.0,
            |a: f64, b| if b.is_nan() { f64::NAN } else { a.max(b) },
        );
    checker.derived(&PEAK_RECEPTANCE, PEAK_RECEPTANCE.key, peak)
}

/// Refuses a receptance that would give energy to the wheel (see
/// [`RationalReceptance::active_frequency`]); `what` names the keys that made it.
pub(super) fn require_passive(
    receptance: &RationalReceptance,
    what: &str,
    advice: &str,
) -> Result<()> {
    match receptance.active_frequency() {
        None => Ok(()),
        Some((frequency, ratio)) => Err(Error::Inconsistent {
            message: format!(
                "{what}: the track is not passive: Im H(iω) = {ratio:.2e} |H| > 0 at {frequency:.1} \
                 Hz, so it would feed energy into the wheel and the coupled system would excite \
                 itself (a passive receptance has Im H <= 0 at every frequency){advice}"
            ),
        }),
    }
}
