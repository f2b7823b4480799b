//! `railnoise sweep`: every case over a grid of speeds and loads, in parallel.

use std::path::Path;

use anyhow::Result;
use indicatif::{ProgressBar, ProgressStyle};
use railnoise::interaction::{ImpactSummary, SimulationOptions, Simulator};
use railnoise::scenario::Case;
use rayon::prelude::*;

use crate::grid::parse_grid;
use crate::load::load;
use crate::output::Outputs;
use crate::plot::{render_svg, Panel, Series};
use crate::say;
use crate::spectra::{band_cells, case_spectra, cell, CaseSpectra};

/// One point of the sweep.
struct Point<'a> {
    case: &'a Case,
    simulator: &'a Simulator,
    speed_kmh: f64,
    load_kn: f64,
}

/// One row of sweep.csv.
struct Row {
    defect: String,
    speed_kmh: f64,
    load_kn: f64,
    summary: ImpactSummary,
    time_step: f64,
    /// One-third-octave levels of the revolution and their overall values (20–5000 Hz).
    spectra: CaseSpectra,
}

/// Runs the sweep and writes sweep.csv, sweep_bands.csv and sweep.svg to `out`.
pub fn sweep(scenario: &Path, speeds_kmh: &str, loads_kn: Option<&str>, out: &Path) -> Result<()> {
    let loaded = load(Some(scenario))?;
    let speeds = parse_grid(speeds_kmh, "--speeds-kmh")?;
    let loads = match loads_kn {
        Some(text) => parse_grid(text, "--loads-kn")?,
        None => vec![loaded.scenario.vehicle()?.static_load_kn],
    };
    // One prepared system per case and load, shared by all its speeds.
    let mut prepared = Vec::with_capacity(loaded.cases.len() * loads.len());
    for case in &loaded.cases {
        for &load_kn in &loads {
            let loaded_case = case.with_load(load_kn * 1e3)?;
            // Whole revolutions with their history: the spectra need every step.
            let options = SimulationOptions {
                time_step: case.options.time_step,
                ..SimulationOptions::default()
            };
            let simulator = Simulator::new(loaded_case.system.clone(), options)?;
            prepared.push((loaded_case, load_kn, simulator));
        }
    }
    let mut points = Vec::with_capacity(prepared.len() * speeds.len());
    for (case, load_kn, simulator) in &prepared {
        points.extend(speeds.iter().map(|&speed_kmh| Point {
            case,
            simulator,
            speed_kmh,
            load_kn: *load_kn,
        }));
    }
    let progress = ProgressBar::new(points.len() as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {elapsed} elapsed, {eta} to go")
            .expect("the progress template is valid"),
    );
    let rows = points
        .par_iter()
        .map(|point| {
            let row = run_point(point);
            progress.inc(1);
            row
        })
        .collect::<Result<Vec<_>>>()?;
    progress.finish_and_clear();
    let mut outputs = Outputs::default();
    outputs.add("sweep.csv", sweep_csv(&rows)?);
    outputs.add("sweep_bands.csv", sweep_bands_csv(&rows)?);
    outputs.add("sweep.svg", sweep_svg(&rows)?);
    let written = outputs.write(out)?;
    let worst = rows
        .iter()
        .max_by(|a, b| a.summary.peak_ratio().total_cmp(&b.summary.peak_ratio()));
    say(format!("{} cases from {}", rows.len(), loaded.source));
    if let Some(worst) = worst {
        say(format!(
            "largest peak: {:.3} W ({:.1} kN) for {} at {} km/h, W = {} kN",
            worst.summary.peak_ratio(),
            worst.summary.peak_force / 1e3,
            worst.defect,
            worst.speed_kmh,
            worst.load_kn
        ));
    }
    for path in written {
        say(format!("wrote {}", path.display()));
    }
    Ok(())
}

fn run_point(point: &Point) -> Result<Row> {
    let response = point
        .simulator
        .run(&point.case.trajectory, point.speed_kmh / 3.6)?;
    let spectra = case_spectra(point.case, point.speed_kmh / 3.6, &response)?;
    Ok(Row {
        defect: point.case.label.clone(),
        speed_kmh: point.speed_kmh,
        load_kn: point.load_kn,
        summary: response.summary,
        time_step: response.time_step,
        spectra,
    })
}

fn sweep_csv(rows: &[Row]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "defect",
        "speed_kmh",
        "load_kn",
        "peak_force_kn",
        "peak_ratio",
        "min_force_kn",
        "loss_of_contact_count",
        "time_out_of_contact_ms",
        "peak_time_ms",
        "impact_count",
        "first_loss_of_contact_ms",
        "time_step_us",
        "force_db_20_5000_hz",
        "req_db_20_5000_hz",
        "x0_db_20_5000_hz",
    ])?;
    for row in rows {
        let s = &row.summary;
        writer.write_record([
            row.defect.clone(),
            row.speed_kmh.to_string(),
            row.load_kn.to_string(),
            (s.peak_force / 1e3).to_string(),
            s.peak_ratio().to_string(),
            (s.min_force / 1e3).to_string(),
            s.loss_of_contact_count().to_string(),
            (s.time_out_of_contact() * 1e3).to_string(),
            (s.peak_time * 1e3).to_string(),
            s.impacts.len().to_string(),
            s.losses_of_contact
                .first()
                .map_or(String::new(), |l| (l.start * 1e3).to_string()),
            (row.time_step * 1e6).to_string(),
            cell(row.spectra.overall.force_db),
            cell(row.spectra.overall.equivalent_roughness_db),
            cell(row.spectra.overall.trajectory_db),
        ])?;
    }
    Ok(writer.into_inner()?)
}

/// `sweep_bands.csv`: the one-third-octave levels of every case, one row per case and band.
fn sweep_bands_csv(rows: &[Row]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "defect",
        "speed_kmh",
        "load_kn",
        "band_hz",
        "wavelength_m",
        "force_db",
        "req_db",
        "x0_db",
    ])?;
    for row in rows {
        for band in &row.spectra.bands {
            let mut cells = vec![
                row.defect.clone(),
                row.speed_kmh.to_string(),
                row.load_kn.to_string(),
            ];
            cells.extend(band_cells(band));
            writer.write_record(&cells)?;
        }
    }
    Ok(writer.into_inner()?)
}

/// Peak ratio against speed, one curve per defect and load (Fig. 13).
fn sweep_svg(rows: &[Row]) -> Result<String> {
    let mut series: Vec<Series> = Vec::new();
    let mut keys: Vec<(String, u64)> = Vec::new();
    for row in rows {
        let key = (row.defect.clone(), row.load_kn.to_bits());
        let index = match keys.iter().position(|k| *k == key) {
            Some(i) => i,
            None => {
                keys.push(key);
                series.push(Series::solid(
                    format!("{}, W = {} kN", row.defect, row.load_kn),
                    vec![],
                    vec![],
                ));
                series.len() - 1
            }
        };
        series[index].x.push(row.speed_kmh);
        series[index].y.push(row.summary.peak_ratio());
    }
    let panel = Panel {
        title: "Peak contact force over static load".into(),
        x_label: "train speed [km/h]".into(),
        y_label: "peak force / static load".into(),
        log_x: false,
        series,
    };
    render_svg(&[panel], 900, 520)
}
