//! A-weighted sound power against speed, as Figs. 21–23 draw it.

use anyhow::Result;

use crate::chart::{render, Figure, Panel, Series};

/// One curve of L_WA against speed.
#[derive(Debug, Clone)]
pub struct SpeedCurve {
    /// Legend entry.
    pub label: String,
    /// Speeds [km/h].
    pub speeds_kmh: Vec<f64>,
    /// L_WA [dB(A) re 1 pW] at each speed.
    pub lwa_db: Vec<f64>,
    /// Dashed instead of solid.
    pub dashed: bool,
    /// The palette entry, to pair curves (a flat from its equivalent roughness and from its
    /// x₀ input); `None` for the curve's own place.
    pub colour: Option<usize>,
}

/// L_WA against speed on a logarithmic speed axis, one curve each.
///
/// # Errors
/// A drawing failure.
pub fn noise_sweep_plot(title: &str, curves: &[SpeedCurve]) -> Result<Figure> {
    let series = curves
        .iter()
        .map(|c| {
            let make = if c.dashed {
                Series::dashed
            } else {
                Series::solid
            };
            let series = make(c.label.clone(), c.speeds_kmh.clone(), c.lwa_db.clone());
            match c.colour {
                Some(colour) => series.coloured(colour),
                None => series,
            }
        })
        .collect();
    let panel = Panel {
        title: title.to_string(),
        x_label: "speed [km/h]".into(),
        y_label: "L_WA [dB(A) re 1 pW]".into(),
        log_x: true,
        series,
    };
    render(&[panel], 900, 520)
}
