//! `railnoise sweep`: every case over a grid of speeds and loads, in parallel.

use std::path::Path;

use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use railnoise::study::{sweep as run_sweep, BandRow, SweepPoint, SweepRow};
use railnoise_plot::sweep_plot;

use crate::grid::parse_grid;
use crate::load::{load, located};
use crate::output::Outputs;
use crate::say;

/// Runs the sweep and writes sweep.csv, sweep_bands.csv and sweep.svg to `out`.
pub fn sweep(scenario: &Path, speeds_kmh: &str, loads_kn: Option<&str>, out: &Path) -> Result<()> {
    let loaded = load(Some(scenario))?;
    let speeds = parse_grid(speeds_kmh, "--speeds-kmh")?;
    let loads = match loads_kn {
        Some(text) => parse_grid(text, "--loads-kn")?,
        None => vec![loaded.scenario.vehicle()?.static_load_kn],
    };
    let total = loaded.cases.len() * loads.len() * speeds.len();
    let progress = ProgressBar::new(total as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {elapsed} elapsed, {eta} to go")
            .expect("the progress template is valid"),
    );
    let bands = located(&loaded.source, loaded.scenario.spectra.bands())?;
    let points = located(
        &loaded.source,
        run_sweep(&loaded.cases, &speeds, &loads, &bands, &|| progress.inc(1)),
    )?;
    progress.finish_and_clear();
    let mut outputs = Outputs::default();
    outputs.add("sweep.csv", sweep_csv(&points)?);
    outputs.add("sweep_bands.csv", sweep_bands_csv(&points)?);
    outputs.add_figure("sweep", sweep_plot(&points)?);
    let written = outputs.write(out)?;
    say(format!("{} cases from {}", points.len(), loaded.source));
    let largest =
        |key: fn(&SweepPoint) -> f64| points.iter().max_by(|a, b| key(a).total_cmp(&key(b)));
    if let Some(p) = largest(|p| p.summary.peak_force) {
        say(format!(
            "largest peak force: {:.1} kN ({:.3} W) for {} at {} km/h, W = {} kN",
            p.summary.peak_force / 1e3,
            p.summary.peak_ratio(),
            p.defect,
            p.speed_kmh,
            p.load_kn
        ));
    }
    if let Some(p) = largest(|p| p.summary.peak_ratio()) {
        say(format!(
            "largest peak ratio: {:.3} W ({:.1} kN) for {} at {} km/h, W = {} kN",
            p.summary.peak_ratio(),
            p.summary.peak_force / 1e3,
            p.defect,
            p.speed_kmh,
            p.load_kn
        ));
    }
    for path in written {
        say(format!("wrote {}", path.display()));
    }
    Ok(())
}

fn sweep_csv(points: &[SweepPoint]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(SweepRow::COLUMNS)?;
    for point in points {
        writer.write_record(SweepRow::of(point).cells())?;
    }
    Ok(writer.into_inner()?)
}

/// `sweep_bands.csv`: the one-third-octave levels of every case, one row per case and band.
fn sweep_bands_csv(points: &[SweepPoint]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["defect", "speed_kmh", "load_kn"];
    header.extend(BandRow::COLUMNS);
    writer.write_record(&header)?;
    for point in points {
        for band in &point.spectra.bands {
            let mut cells = vec![
                point.defect.clone(),
                point.speed_kmh.to_string(),
                point.load_kn.to_string(),
            ];
            cells.extend(BandRow::of(band).cells());
            writer.write_record(&cells)?;
        }
    }
    Ok(writer.into_inner()?)
}
