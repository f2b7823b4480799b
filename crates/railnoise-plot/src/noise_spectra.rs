//! The noise stage's band spectra: sound power of one wheel and its track per band, as
//! Fig. 20 draws it, and the share of each component in every band.

use anyhow::Result;
use railnoise::noise::BandPower;
use railnoise::spectrum::{a_weighting_db, level_db, Reference};
use railnoise::study::NoiseOutcome;

use crate::chart::{render, Figure, Panel, Series};

/// One component of a band's power.
type Component = fn(&BandPower) -> f64;

/// Height of one panel [px].
const PANEL_HEIGHT: u32 = 420;

/// The power level of a band power [dB re 1 pW].
fn power_db(watts: f64) -> f64 {
    level_db(watts, Reference::Power)
}

/// The outcomes grouped by source, in their order.
fn by_source(outcomes: &[NoiseOutcome]) -> Vec<Vec<&NoiseOutcome>> {
    let mut groups: Vec<Vec<&NoiseOutcome>> = Vec::new();
    for outcome in outcomes {
        match groups.iter_mut().find(|g| g[0].source == outcome.source) {
            Some(group) => group.push(outcome),
            None => groups.push(vec![outcome]),
        }
    }
    groups
}

/// "80 km/h, 100 kN".
fn case_of(outcome: &NoiseOutcome) -> String {
    format!("{} km/h, {} kN", outcome.speed_kmh, outcome.load_kn)
}

/// Fig. 20: one panel per source. A source at one speed and load shows its total and its
/// wheel, rail and sleeper components; at several, the total at each. Each reference curve
/// is drawn as markers on the panels of rolling roughness at its speed.
///
/// # Errors
/// A drawing failure.
pub fn noise_spectra_plot(
    outcomes: &[NoiseOutcome],
    references: &[ReferenceCurve],
) -> Result<Figure> {
    let panels: Vec<Panel> = by_source(outcomes)
        .iter()
        .map(|group| {
            let mut panel = spectra_panel(group);
            if group[0].defect.is_none() {
                for r in references {
                    if group.iter().any(|o| o.speed_kmh == r.speed_kmh) {
                        let label = if group.len() == 1 {
                            r.label.clone()
                        } else {
                            format!("{}, {} km/h", r.label, r.speed_kmh)
                        };
                        panel.series.push(Series::points(
                            label,
                            r.bands_hz.clone(),
                            r.levels_db.clone(),
                        ));
                    }
                }
            }
            panel
        })
        .collect();
    render(&panels, 900, PANEL_HEIGHT)
}

/// A spectrum of another method drawn beside a rolling-noise source at one speed (the
/// CNOSSOS-EU estimate per wheel and rail).
#[derive(Debug, Clone)]
pub struct ReferenceCurve {
    /// Legend entry.
    pub label: String,
    /// The speed it is for [km/h].
    pub speed_kmh: f64,
    /// Band frequencies \[Hz\].
    pub bands_hz: Vec<f64>,
    /// Levels [dB re 1 pW].
    pub levels_db: Vec<f64>,
}

fn spectra_panel(group: &[&NoiseOutcome]) -> Panel {
    let first = group[0];
    let bands: Vec<f64> = first.bands.iter().map(|b| b.band.nominal).collect();
    let curve = |outcome: &NoiseOutcome, pick: &dyn Fn(&BandPower) -> f64| -> Vec<f64> {
        outcome.powers().iter().map(|p| power_db(pick(p))).collect()
    };
    let (title, series) = if group.len() == 1 {
        let series = vec![
            Series::solid("total", bands.clone(), curve(first, &BandPower::total)),
            Series::dashed("wheel", bands.clone(), curve(first, &|p| p.wheel)),
            Series::dashed(
                "rail",
                bands.clone(),
                curve(first, &|p| p.rail_vertical + p.rail_lateral),
            ),
            Series::dashed("sleepers", bands.clone(), curve(first, &|p| p.sleeper)),
        ];
        (format!("{}, {}", first.source, case_of(first)), series)
    } else {
        let same_load = group.iter().all(|o| o.load_kn == first.load_kn);
        let series = group
            .iter()
            .map(|o| {
                let label = if same_load {
                    format!("{} km/h", o.speed_kmh)
                } else {
                    case_of(o)
                };
                Series::solid(label, bands.clone(), curve(o, &BandPower::total))
            })
            .collect();
        let title = if same_load {
            format!(
                "{}, {} kN: wheel, rail and sleepers",
                first.source, first.load_kn
            )
        } else {
            format!("{}: wheel, rail and sleepers", first.source)
        };
        (title, series)
    };
    Panel {
        title,
        x_label: "frequency [Hz]".into(),
        y_label: "sound power level [dB re 1 pW]".into(),
        log_x: true,
        series,
    }
}

/// Where the A-weighted sound power comes from: each band's A-weighted power [W, mW or µW,
/// whichever suits the panel] stacked by component, sleepers, rail vertical, rail lateral,
/// then the wheel, so that the area under the top curve is L_WA. One panel per outcome.
///
/// # Errors
/// A drawing failure.
pub fn noise_components_plot(outcomes: &[&NoiseOutcome]) -> Result<Figure> {
    let panels: Vec<Panel> = outcomes.iter().map(|o| components_panel(o)).collect();
    render(&panels, 900, PANEL_HEIGHT)
}

/// A unit for powers up to `largest` [W]: its name and its size in W.
fn power_unit(largest: f64) -> (&'static str, f64) {
    if largest >= 1.0 {
        ("W", 1.0)
    } else if largest >= 1e-3 {
        ("mW", 1e-3)
    } else {
        ("µW", 1e-6)
    }
}

fn components_panel(outcome: &NoiseOutcome) -> Panel {
    let weights: Vec<f64> = outcome
        .bands
        .iter()
        .map(|b| 10f64.powf(a_weighting_db(b.band.centre) / 10.0))
        .collect();
    let powers = outcome.powers();
    let bands: Vec<f64> = outcome.bands.iter().map(|b| b.band.nominal).collect();
    let largest = powers
        .iter()
        .zip(&weights)
        .map(|(p, w)| p.total() * w)
        .fold(0.0, f64::max);
    let (unit, size) = power_unit(largest);
    let parts: [(&str, Component); 4] = [
        ("sleepers", |p| p.sleeper),
        ("rail, vertical", |p| p.rail_vertical),
        ("rail, lateral", |p| p.rail_lateral),
        ("wheel", |p| p.wheel),
    ];
    let mut running = vec![0.0; powers.len()];
    let series = parts
        .iter()
        .map(|(label, pick)| {
            for ((sum, p), w) in running.iter_mut().zip(&powers).zip(&weights) {
                *sum += pick(p) * w / size;
            }
            Series::stacked(*label, bands.clone(), running.clone())
        })
        .collect();
    Panel {
        title: format!(
            "{}, {}: L_WA {:.1} dB(A) re 1 pW",
            outcome.source,
            case_of(outcome),
            outcome.levels.total
        ),
        x_label: "frequency [Hz]".into(),
        y_label: format!("A-weighted sound power per band [{unit}]"),
        log_x: true,
        series,
    }
}
