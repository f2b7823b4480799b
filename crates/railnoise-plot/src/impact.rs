//! The time history of a run around its defect (Figs. 10 and 11).

use anyhow::Result;
use railnoise::study::CaseOutcome;

use crate::chart::{render, Figure, Panel, Series};

/// How much of the revolution the plot shows [s]: the defects, the impacts after them and a
/// little of the decay, as Figs. 10 and 11 do.
fn plot_window(outcome: &CaseOutcome) -> f64 {
    let passage = outcome.case.trajectory.end_of_defects() / outcome.speed;
    let last_impact = outcome
        .response
        .summary
        .impacts
        .last()
        .map_or(0.0, |i| i.time);
    let revolution = outcome.case.trajectory.circumference() / outcome.speed;
    (3.0 * passage)
        .max(last_impact + passage)
        .max(0.01)
        .min(revolution)
}

/// Force (upper) and displacements (lower) around the defect for each case, like Fig. 10.
pub fn time_history_plot(outcomes: &[CaseOutcome]) -> Result<Figure> {
    let mut panels = Vec::new();
    for outcome in outcomes {
        let Some(h) = outcome.response.history.as_ref() else {
            continue;
        };
        let window = plot_window(outcome);
        let end = h.time.partition_point(|&t| t <= window);
        let ms: Vec<f64> = h.time[..end].iter().map(|t| t * 1e3).collect();
        let title = format!(
            "{} at {:.0} km/h, W = {:.0} kN",
            outcome.case.label,
            outcome.speed * 3.6,
            outcome.response.summary.static_load / 1e3
        );
        panels.push(Panel {
            title: title.clone(),
            x_label: "time [ms]".into(),
            y_label: "contact force [kN]".into(),
            log_x: false,
            series: vec![Series::solid(
                "contact force",
                ms.clone(),
                scaled(&h.contact_force[..end], 1e-3),
            )],
        });
        panels.push(Panel {
            title: "displacements from the static position (positive downwards)".into(),
            x_label: "time [ms]".into(),
            y_label: "displacement [mm]".into(),
            log_x: false,
            series: vec![
                Series::solid(
                    "wheel",
                    ms.clone(),
                    from_start(&h.wheel_displacement[..end], 1e3),
                ),
                Series::dashed(
                    "rail",
                    ms.clone(),
                    from_start(&h.rail_displacement[..end], 1e3),
                ),
                Series::dashed(
                    "relative displacement excitation x0",
                    ms,
                    scaled(&h.trajectory[..end], 1e3),
                ),
            ],
        });
    }
    render(&panels, 900, 330)
}

fn scaled(values: &[f64], factor: f64) -> Vec<f64> {
    values.iter().map(|v| v * factor).collect()
}

/// Values relative to the first (the static position), scaled.
fn from_start(values: &[f64], factor: f64) -> Vec<f64> {
    let start = values.first().copied().unwrap_or(0.0);
    values.iter().map(|v| (v - start) * factor).collect()
}
