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

/// A case's speed and load, as titles give them.
fn operating_point(outcome: &CaseOutcome) -> String {
    format!(
        "{:.0} km/h, W = {:.0} kN",
        outcome.speed * 3.6,
        outcome.response.summary.static_load / 1e3
    )
}

/// The title's ending when every case runs at one speed and load (": 80 km/h, W = 100 kN"),
/// and otherwise an empty ending with each case's point in its label.
fn labels_and_point(outcomes: &[CaseOutcome]) -> (Vec<String>, String) {
    let points: Vec<String> = outcomes.iter().map(operating_point).collect();
    let shared = points.windows(2).all(|w| w[0] == w[1]);
    let labels = outcomes
        .iter()
        .zip(&points)
        .map(|(o, p)| {
            if shared {
                o.case.label.clone()
            } else {
                format!("{}, {p}", o.case.label)
            }
        })
        .collect();
    let ending = match points.first() {
        Some(point) if shared => format!(", {point}"),
        _ => String::new(),
    };
    (labels, ending)
}

/// One-third-octave spectra of the contact force (Fig. 12).
pub fn force_spectrum_plot(outcomes: &[CaseOutcome]) -> Result<Figure> {
    let (labels, point) = labels_and_point(outcomes);
    let panel = Panel {
        title: format!("One-third-octave spectrum of the contact force (Fig. 12){point}"),
        x_label: "frequency [Hz]".into(),
        y_label: "force [dB re 1 N]".into(),
        log_x: true,
        series: outcomes
            .iter()
            .zip(labels)
            .map(|(o, label)| {
                band_series(
                    label,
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
    let (labels, point) = labels_and_point(outcomes);
    let series = |x: &dyn Fn(&RoughnessBand) -> f64| {
        outcomes
            .iter()
            .zip(&labels)
            .flat_map(|(o, label)| {
                let bands = &o.spectra.bands;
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
                title: format!(
                    "Equivalent roughness and the displacement input (Figs. 18, 19){point}"
                ),
                x_label: "frequency [Hz]".into(),
                y_label: "level [dB re 1 µm]".into(),
                log_x: true,
                series: series(&|b| b.band.nominal),
            },
            Panel {
                title: format!("Against wavelength λ = V/f{point}"),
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
