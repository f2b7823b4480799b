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
    let mut series: Vec<Series> = curves
        .iter()
        .map(|c| {
            let (x, y) = (c.speeds_kmh.clone(), c.lwa_db.clone());
            if c.dashed {
                Series::dashed(c.label.clone(), x, y)
            } else {
                Series::solid(c.label.clone(), x, y)
            }
        })
        .collect();
    // A log axis is labelled from its first whole decade up: 30–200 km/h would read "100,
    // 200" only. An unlabelled, undrawn point at the decade below the lowest speed starts the
    // axis there (10 km/h for Fig. 21), so that 30, 40, … 90 km/h are labelled too; last, so
    // that the curves keep their colours.
    let lowest = curves
        .iter()
        .flat_map(|c| c.speeds_kmh.iter().copied())
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold(f64::INFINITY, f64::min);
    if lowest.is_finite() {
        let decade = 10f64.powf(lowest.log10().floor());
        series.push(Series::points("", vec![decade], vec![f64::NAN]));
    }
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
