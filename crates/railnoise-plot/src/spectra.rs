//! Force spectra and equivalent roughness of a run (Figs. 12, 18 and 19).

use anyhow::Result;
use railnoise::roughness::RoughnessBand;
use railnoise::study::CaseOutcome;

use crate::chart::{render, Figure, Panel, Series};

/// A curve over the bands; empty bands (−∞ dB) are left out when drawn.
fn band_series(
    label: String,
    bands: &[RoughnessBand],
    x: impl Fn(&RoughnessBand) -> f64,
    level: impl Fn(&RoughnessBand) -> f64,
    dashed: bool,
) -> Series {
    let (xs, ys) = (
        bands.iter().map(&x).collect(),
        bands.iter().map(&level).collect(),
    );
    if dashed {
        Series::dashed(label, xs, ys)
    } else {
        Series::solid(label, xs, ys)
    }
}

/// One-third-octave spectra of the contact force (Fig. 12).
pub fn force_spectrum_plot(outcomes: &[CaseOutcome]) -> Result<Figure> {
    let panel = Panel {
        title: "One-third-octave spectrum of the contact force (Fig. 12)".into(),
        x_label: "frequency [Hz]".into(),
        y_label: "force [dB re 1 N]".into(),
        log_x: true,
        series: outcomes
            .iter()
            .map(|o| {
                band_series(
                    o.case.label.clone(),
                    &o.spectra.bands,
                    |b| b.band.nominal,
                    RoughnessBand::force_db,
                    false,
                )
            })
            .collect(),
    };
    render(&[panel], 900, 480)
}

/// Equivalent roughness against the defect input, against frequency and wavelength
/// (Figs. 18 and 19).
pub fn roughness_plot(outcomes: &[CaseOutcome]) -> Result<Figure> {
    let series = |x: &dyn Fn(&RoughnessBand) -> f64| {
        outcomes
            .iter()
            .flat_map(|o| {
                let (label, bands) = (&o.case.label, &o.spectra.bands);
                [
                    band_series(
                        format!("{label}: equivalent roughness"),
                        bands,
                        x,
                        RoughnessBand::equivalent_roughness_db,
                        false,
                    ),
                    band_series(
                        format!("{label}: input x0"),
                        bands,
                        x,
                        RoughnessBand::trajectory_db,
                        true,
                    ),
                ]
            })
            .collect()
    };
    render(
        &[
            Panel {
                title: "Equivalent roughness and the displacement input (Figs. 18, 19)".into(),
                x_label: "frequency [Hz]".into(),
                y_label: "level [dB re 1 µm]".into(),
                log_x: true,
                series: series(&|b| b.band.nominal),
            },
            Panel {
                title: "Against wavelength λ = V/f".into(),
                x_label: "wavelength [m]".into(),
                y_label: "level [dB re 1 µm]".into(),
                log_x: true,
                series: series(&|b| b.wavelength),
            },
        ],
        900,
        420,
    )
}
