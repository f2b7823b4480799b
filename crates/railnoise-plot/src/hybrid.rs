//! The hybrid method against direct integration (section 5.3, Figs. 16 and 17).

use anyhow::Result;
use railnoise::hybrid::{HybridBand, HybridComparison};
use railnoise::study::HybridStudy;

use crate::chart::{render, Figure, Panel, Series};

/// A curve over the bands of a comparison.
fn curve(
    label: String,
    c: &HybridComparison,
    level: impl Fn(&HybridBand) -> f64,
    dashed: bool,
) -> Series {
    // Empty bands (−∞ dB) are left out when drawn.
    let (x, y) = (
        c.bands.iter().map(|b| b.band.nominal).collect(),
        c.bands.iter().map(&level).collect(),
    );
    if dashed {
        Series::dashed(label, x, y)
    } else {
        Series::solid(label, x, y)
    }
}

/// Wheel velocity at the contact by the three routes, one panel per case (Fig. 16).
pub fn hybrid_plot(study: &HybridStudy) -> Result<Figure> {
    let (simple, modal) = (
        study.models.simple_wheel.name(),
        study.models.modal_wheel.name(),
    );
    let panels: Vec<Panel> = study
        .comparisons
        .iter()
        .map(|c| Panel {
            title: format!("Wheel velocity at the contact point, {} (Fig. 16)", c.label),
            x_label: "frequency [Hz]".into(),
            y_label: "velocity [dB re 1e-9 m/s]".into(),
            log_x: true,
            series: vec![
                curve(format!("direct ({modal})"), c, |b| b.direct_db(), false),
                curve(
                    format!("hybrid ({simple} → {modal})"),
                    c,
                    |b| b.hybrid_db(),
                    true,
                ),
                curve(
                    format!("{simple}, before correction"),
                    c,
                    |b| b.two_mass_db(),
                    true,
                ),
            ],
        })
        .collect();
    render(&panels, 900, 420)
}

/// Direct − hybrid for every case of the grid, one panel per flat depth (Fig. 17).
pub fn grid_plot(study: &HybridStudy) -> Result<Figure> {
    let comparisons = &study.comparisons;
    let panels: Vec<Panel> = ["1 mm", "2 mm"]
        .iter()
        .map(|depth| Panel {
            title: format!("Direct − hybrid, new {depth} flats (Fig. 17)"),
            x_label: "frequency [Hz]".into(),
            y_label: "difference [dB]".into(),
            log_x: true,
            series: comparisons
                .iter()
                .filter(|c| c.label.contains(&format!(" {depth}")))
                .map(|c| curve(c.label.clone(), c, |b| b.error_db(), false))
                .collect(),
        })
        .collect();
    render(&panels, 900, 460)
}
