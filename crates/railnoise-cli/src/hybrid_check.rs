//! `railnoise hybrid-check`: the hybrid method against direct integration (section 5.3,
//! Figs. 16 and 17).

use std::path::Path;

use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use railnoise::hybrid::{HybridBand, HybridCase, HybridComparison};
use railnoise::paper;
use railnoise::study::{hybrid_case_of, hybrid_models_of, hybrid_study, HybridStudy};

use crate::load::load;
use crate::output::Outputs;
use crate::plot::{render, Figure, Panel, Series};
use crate::say;
use crate::spectra::cell;
use crate::InputError;

/// The paper's range for judging the method [Hz], section 5.3.
const JUDGED_RANGE_HZ: [f64; 2] = [25.0, 5000.0];

/// Runs the command: the Fig. 16 case (or the scenario's cases), or with `grid` the Fig. 17
/// grid (with the scenario's models when a scenario is given), and writes the outputs to `out`.
pub fn hybrid(scenario: Option<&Path>, grid: bool, out: &Path) -> Result<()> {
    let (models, cases) = match scenario {
        Some(path) => {
            let loaded = load(Some(path))?;
            let first = loaded
                .cases
                .first()
                .ok_or_else(|| InputError("the scenario has no [[defect]]".to_string()))?;
            let models = hybrid_models_of(first)?;
            let cases = if grid {
                say(format!(
                    "--grid: the 18 cases of Fig. 17 with the wheel, contact and track of {}; \
                     its own [[defect]] cases are not run",
                    loaded.source
                ));
                paper::fig17_grid()
            } else {
                loaded
                    .cases
                    .iter()
                    .map(hybrid_case_of)
                    .collect::<Result<Vec<HybridCase>, _>>()?
            };
            (models, cases)
        }
        None if grid => (paper::hybrid_models(), paper::fig17_grid()),
        None => (paper::hybrid_models(), vec![paper::fig16_case()]),
    };
    let progress = ProgressBar::new(cases.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {elapsed} elapsed")
            .expect("the progress template is valid"),
    );
    let study = hybrid_study(models, &cases, &|| progress.inc(1))?;
    progress.finish_and_clear();
    let mut outputs = Outputs::default();
    let (stem, plot) = if grid {
        ("hybrid_grid", grid_plot(&study)?)
    } else {
        ("hybrid", hybrid_plot(&study)?)
    };
    outputs.add(&format!("{stem}.csv"), hybrid_csv(&study.comparisons)?);
    outputs.add_figure(stem, plot);
    let written = outputs.write(out)?;
    say(format!(
        "{} against {} (direct integration)",
        study.models.simple_wheel.name(),
        study.models.modal_wheel.name()
    ));
    for c in &study.comparisons {
        say(report(c));
    }
    for path in written {
        say(format!("wrote {}", path.display()));
    }
    Ok(())
}

/// Worst |direct − hybrid| and the largest correction, over the paper's 25–5000 Hz.
fn report(c: &HybridComparison) -> String {
    match c.worst_bands(JUDGED_RANGE_HZ[0], JUDGED_RANGE_HZ[1]) {
        Some(w) => format!(
            "{}: direct − hybrid at most {:.2} dB ({} Hz band); correction up to {:.1} dB ({} Hz band); {} revolutions",
            c.label,
            w.largest_error_db,
            w.largest_error_band_hz,
            w.largest_correction_db,
            w.largest_correction_band_hz,
            w.revolutions
        ),
        None => format!("{}: no band holds a harmonic", c.label),
    }
}

fn hybrid_csv(comparisons: &[HybridComparison]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "band_hz",
        "direct_db",
        "hybrid_db",
        "two_mass_db",
        "difference_db",
        "correction_db",
        "case",
    ])?;
    for c in comparisons {
        for b in &c.bands {
            writer.write_record([
                b.band.nominal.to_string(),
                cell(b.direct_db()),
                cell(b.hybrid_db()),
                cell(b.two_mass_db()),
                cell(b.error_db()),
                cell(b.correction_db()),
                c.label.clone(),
            ])?;
        }
    }
    Ok(writer.into_inner()?)
}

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
pub(crate) fn hybrid_plot(study: &HybridStudy) -> Result<Figure> {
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
pub(crate) fn grid_plot(study: &HybridStudy) -> Result<Figure> {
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
