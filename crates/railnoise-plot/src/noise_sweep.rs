//! A-weighted sound power against speed (Figs. 21–23 of Wu & Thompson 2002).

use anyhow::{ensure, Result};

use crate::chart::{render, Figure, Panel, Series};

/// One curve of [`noise_sweep_plot`]: a source's L_WA at each speed.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedCurve {
    /// Legend entry: the source, and the load or input where the figure mixes them.
    pub label: String,
    /// Speeds [km/h].
    pub speeds_kmh: Vec<f64>,
    /// L_WA at each speed [dB(A) re 1 pW].
    pub lwa_db: Vec<f64>,
    /// Drawn dashed (the paper's thin or secondary lines), else solid.
    pub dashed: bool,
    /// The palette entry, to pair curves (a flat from its equivalent roughness and from its
    /// x₀ input); `None` for the curve's own place.
    pub colour: Option<usize>,
}

/// L_WA [dB(A) re 1 pW] against speed [km/h] on a logarithmic speed axis, where a level rising
/// as N lg V is a straight line, one curve per source.
///
/// # Errors
/// A curve whose speeds and levels differ in number; a drawing failure.
pub fn noise_sweep_plot(title: &str, curves: &[SpeedCurve]) -> Result<Figure> {
    for c in curves {
        ensure!(
            c.speeds_kmh.len() == c.lwa_db.len(),
            "curve '{}': {} speeds but {} levels",
            c.label,
            c.speeds_kmh.len(),
            c.lwa_db.len()
        );
    }
    let series: Vec<Series> = curves
        .iter()
        .map(|c| {
            let (x, y) = (c.speeds_kmh.clone(), c.lwa_db.clone());
            let series = if c.dashed {
                Series::dashed(c.label.clone(), x, y)
            } else {
                Series::solid(c.label.clone(), x, y)
            };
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
    render(&[panel], 1000, 520)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_curve_is_in_the_legend_and_a_mismatched_curve_is_refused() {
        let curve = |label: &str, dashed| SpeedCurve {
            label: label.into(),
            speeds_kmh: vec![30.0, 60.0, 120.0],
            lwa_db: vec![100.0, 109.0, 118.0],
            dashed,
            colour: None,
        };
        let figure = noise_sweep_plot(
            "L_WA, 100 kN",
            &[curve("flat", false), curve("rough", true)],
        )
        .unwrap();
        for text in [
            "flat",
            "rough",
            "speed [km/h]",
            "L_WA [dB(A) re 1 pW]",
            "100 kN",
        ] {
            assert!(figure.svg.contains(text), "{text}");
        }
        let mut bad = curve("bad", false);
        bad.lwa_db.pop();
        assert!(noise_sweep_plot("t", &[bad]).is_err());
    }
}
