//! `railnoise sweep`: every case over a grid of speeds and loads, in parallel.

use std::path::Path;

use anyhow::Result;
use railnoise::study::{sweep_levels as run_sweep, BandRow, SweepPoint, SweepRow};
use railnoise_plot::sweep_plot;
use rayon::prelude::*;

use crate::grid::parse_grid;
use crate::load::{load, located, Loaded};
use crate::output::Outputs;

/// Runs the sweep and writes sweep.csv, sweep_bands.csv and sweep.svg to `out`.
pub fn sweep(scenario: &Path, speeds_kmh: &str, loads_kn: Option<&str>, out: &Path) -> Result<()> {
    let loaded = load(Some(scenario))?;
    let speeds = parse_grid(speeds_kmh, "--speeds-kmh")?;
    let loads = loads_kn
        .map(|text| parse_grid(text, "--loads-kn"))
        .transpose()?;
    let points = sweep_with_progress(&loaded, &speeds, loads.as_deref(), true)?;
    let outputs = sweep_outputs(&points, true)?;
    let mut lines = vec![format!("{} cases from {}", points.len(), loaded.source)];
    let largest =
        |key: fn(&SweepPoint) -> f64| points.iter().max_by(|a, b| key(a).total_cmp(&key(b)));
    if let Some(p) = largest(|p| p.summary.peak_force) {
        lines.push(format!(
            "largest peak force: {:.1} kN ({:.3} W) for {} at {} km/h, W = {} kN",
            p.summary.peak_force / 1e3,
            p.summary.peak_ratio(),
            p.defect,
            p.speed_kmh,
            p.load_kn
        ));
    }
    if let Some(p) = largest(|p| p.summary.peak_ratio()) {
        lines.push(format!(
            "largest peak ratio: {:.3} W ({:.1} kN) for {} at {} km/h, W = {} kN",
            p.summary.peak_ratio(),
            p.summary.peak_force / 1e3,
            p.defect,
            p.speed_kmh,
            p.load_kn
        ));
    }
    outputs.write_and_report(out, lines)
}

/// [`sweep_points`] with a progress bar on standard error if `show`.
///
/// # Errors
/// As [`sweep_points`].
pub fn sweep_with_progress(
    loaded: &Loaded,
    speeds_kmh: &[f64],
    loads_kn: Option<&[f64]>,
    show: bool,
) -> Result<Vec<SweepPoint>> {
    let total = loaded.cases.len() * loads_kn.map_or(1, <[f64]>::len) * speeds_kmh.len();
    let bar = crate::progress::counting(total, "cases", show);
    let points = sweep_points(loaded, speeds_kmh, loads_kn, &|| bar.inc(1));
    bar.finish_and_clear();
    points
}

/// Every case of a loaded scenario at every speed [km/h] and load [kN] (the scenario's load
/// for `None`), calling `progress` once per point done.
///
/// # Errors
/// A scenario without a `[vehicle]` load when none is given; the first failing point.
pub fn sweep_points(
    loaded: &Loaded,
    speeds_kmh: &[f64],
    loads_kn: Option<&[f64]>,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>> {
    let loads = match loads_kn {
        Some(loads) => loads.to_vec(),
        None => vec![loaded.scenario.vehicle()?.static_load_kn],
    };
    let bands = located(&loaded.source, loaded.scenario.spectra.bands())?;
    located(
        &loaded.source,
        run_sweep(&loaded.cases, speeds_kmh, &loads, &bands, progress),
    )
}

/// The files of `railnoise sweep`: `sweep.csv`, `sweep_bands.csv`, and with `figures` the plot.
///
/// # Errors
/// A table or plot that cannot be built.
pub fn sweep_outputs(points: &[SweepPoint], figures: bool) -> Result<Outputs> {
    // The tables and the plot do not depend on one another: built side by side.
    let ((table, bands), figure) = rayon::join(
        || rayon::join(|| sweep_csv(points), || sweep_bands_csv(points)),
        || figures.then(|| sweep_plot(points)).transpose(),
    );
    let mut outputs = Outputs::new(figures);
    outputs.add("sweep.csv", table?);
    outputs.add("sweep_bands.csv", bands?);
    if let Some(figure) = figure? {
        outputs.add_figure("sweep", figure);
    }
    Ok(outputs)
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
/// Most of a sweep's text (31 rows a point): the points' rows are formatted in parallel, in
/// chunks whose texts are joined in order.
fn sweep_bands_csv(points: &[SweepPoint]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["defect", "speed_kmh", "load_kn"];
    header.extend(BandRow::COLUMNS);
    writer.write_record(&header)?;
    let mut text = writer.into_inner()?;
    let chunks: Vec<Result<Vec<u8>>> = points.par_chunks(16).map(band_rows).collect();
    for chunk in chunks {
        text.extend(chunk?);
    }
    Ok(text)
}

/// The rows of `sweep_bands.csv` of some points.
fn band_rows(points: &[SweepPoint]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for point in points {
        // The point's cells once, for its 31 rows.
        let (speed, load) = (point.speed_kmh.to_string(), point.load_kn.to_string());
        for band in &point.spectra.bands {
            let cells = BandRow::of(band).cells();
            let point_cells = [point.defect.as_str(), speed.as_str(), load.as_str()];
            writer.write_record(
                point_cells
                    .into_iter()
                    .chain(cells.iter().map(String::as_str)),
            )?;
        }
    }
    Ok(writer.into_inner()?)
}
