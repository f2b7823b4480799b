//! The Fig. 13 sweep through the library alone: the four flats of Fig. 13 × 10–200 km/h at
//! 100 kN, each with the spectra of its revolution, printed as `sweep.csv`.
//!
//! `cargo run --release -p railnoise --example sweep` prints the same table, to the digit, as
//! `railnoise sweep scenarios/flats-fig13.toml --speeds-kmh 10:200:10` writes.

use railnoise::paper;
use railnoise::scenario::Case;
use railnoise::spectrum::third_octave_bands;
use railnoise::study::{sweep, SweepRow};

/// A number for the table; empty when it does not exist (a band without a harmonic).
fn cell(value: Option<f64>) -> String {
    value.map_or(String::new(), |v| v.to_string())
}

fn main() -> railnoise::Result<()> {
    let reference = Case::reference();
    let cases = paper::fig13_flats()
        .into_iter()
        .map(|flat| reference.with_defect(flat))
        .collect::<railnoise::Result<Vec<_>>>()?;
    // 10, 20, … 200 km/h, spelled as the command line's 10:200:10 spells them.
    let speeds: Vec<f64> = (0..20).map(|i| 10.0 + 10.0 * i as f64).collect();
    let points = sweep(&cases, &speeds, &[100.0], &third_octave_bands(), &|| {})?;
    println!("{}", SweepRow::COLUMNS.join(","));
    for point in &points {
        let r = SweepRow::of(point);
        let cells = [
            r.defect,
            r.speed_kmh.to_string(),
            r.load_kn.to_string(),
            r.peak_force_kn.to_string(),
            r.peak_ratio.to_string(),
            r.min_force_kn.to_string(),
            r.loss_of_contact_count.to_string(),
            r.time_out_of_contact_ms.to_string(),
            r.peak_time_ms.to_string(),
            r.impact_count.to_string(),
            cell(r.first_loss_of_contact_ms),
            r.time_step_us.to_string(),
            cell(r.force_db_20_5000_hz),
            cell(r.req_db_20_5000_hz),
            cell(r.x0_db_20_5000_hz),
        ];
        println!("{}", cells.join(","));
    }
    Ok(())
}
