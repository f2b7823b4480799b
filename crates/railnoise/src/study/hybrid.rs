//! The hybrid check of section 5.3 on a scenario's models or the paper's (Figs. 16 and 17).

use crate::error::{Error, Result};
use crate::hybrid::{hybrid_check, HybridCase, HybridComparison, HybridModels};
use crate::scenario::{naming_the_step, Case};
use crate::spectrum::{bands_between, Band};
use crate::wheel::LumpedWheel;

/// A hybrid check: the models, the cases and their comparisons.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridStudy {
    /// The models compared.
    pub models: HybridModels,
    /// One comparison per case, in order.
    pub comparisons: Vec<HybridComparison>,
}

/// The bands of the comparison: 20 Hz–10 kHz, around the paper's 25–5000 Hz.
pub fn hybrid_bands() -> Vec<Band> {
    bands_between(20.0, 10_000.0)
}

/// The models of a scenario's case: its wheel as the simple one against the three-mass wheel
/// of Fig. 15, with its contact and track.
///
/// # Errors
/// A case whose wheel is the three-mass wheel itself: there would be nothing to correct.
pub fn hybrid_models_of(case: &Case) -> Result<HybridModels> {
    let modal_wheel = LumpedWheel::three_mass();
    if case.system.wheel == modal_wheel {
        return Err(Error::Inconsistent {
            message: "the hybrid check runs the scenario's [wheel] against the three-mass wheel \
                      of Fig. 15; give a simpler wheel (model = \"two-mass\" or a chain)"
                .to_string(),
        });
    }
    let contact = *case
        .system
        .contact
        .hertz()
        .ok_or_else(|| Error::Inconsistent {
            message: "the hybrid check linearises a Hertz contact; this case has a linear spring"
                .to_string(),
        })?;
    Ok(HybridModels {
        simple_wheel: case.system.wheel.clone(),
        modal_wheel,
        contact,
        track: case.track.receptance.clone(),
    })
}

/// The hybrid case of a scenario's case at its speed, with the scenario's revolutions when it
/// sets `[simulation] revolutions` (`explicit_revolutions`), else [`HybridCase::PERIODIC`].
///
/// # Errors
/// A case without a speed.
pub fn hybrid_case_of(case: &Case, explicit_revolutions: bool) -> Result<HybridCase> {
    let speed = case.speed.ok_or_else(|| Error::Inconsistent {
        message: "speed_kmh is required for the hybrid check".to_string(),
    })?;
    Ok(HybridCase {
        label: case.label.clone(),
        trajectory: case.trajectory.clone(),
        static_load: case.system.static_load,
        speed,
        revolutions: if explicit_revolutions {
            case.options.revolutions
        } else {
            HybridCase::PERIODIC
        },
        time_step: case.options.time_step,
        max_steps: case.options.max_steps,
    })
}

/// Runs the check of every case (in parallel with the `parallel` feature) in
/// [`hybrid_bands`], calling `progress` once per case done.
///
/// # Errors
/// The first failing case.
pub fn hybrid_study(
    models: HybridModels,
    cases: &[HybridCase],
    progress: &(dyn Fn() + Sync),
) -> Result<HybridStudy> {
    let bands = hybrid_bands();
    let one = |case: &HybridCase| {
        let comparison = hybrid_check(&models, case, &bands).map_err(naming_the_step);
        progress();
        comparison
    };
    let comparisons = super::map_in_order(cases, one)?;
    Ok(HybridStudy {
        models,
        comparisons,
    })
}
