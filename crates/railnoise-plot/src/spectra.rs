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

/// The labels of the curves and the title's ending: what every case shares (speed, load) goes
/// in the title (", 80 km/h, W = 100 kN"), what differs goes after each case's label, unless
/// the label says it already (cases named by their speed).
fn labels_and_point(outcomes: &[CaseOutcome]) -> (Vec<String>, String) {
    let speeds: Vec<String> = outcomes
        .iter()
        .map(|o| format!("{:.0} km/h", o.speed * 3.6))
        .collect();
    let loads: Vec<String> = outcomes
        .iter()
        .map(|o| format!("W = {:.0} kN", o.response.summary.static_load / 1e3))
        .collect();
    let shared = |values: &[String]| values.windows(2).all(|w| w[0] == w[1]);
    let mut ending = String::new();
    let mut varying: Vec<&[String]> = Vec::new();
    for values in [&speeds[..], &loads[..]] {
        match values.first() {
            Some(value) if shared(values) => ending.push_str(&format!(", {value}")),
            Some(_) => varying.push(values),
            None => {}
        }
    }
    let labels = outcomes
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let mut label = o.case.label.clone();
            for values in &varying {
                if !label.contains(values[i].as_str()) {
                    label.push_str(&format!(", {}", values[i]));
                }
            }
            label
        })
        .collect();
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
