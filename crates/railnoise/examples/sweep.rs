//! The Fig. 13 sweep through the library alone: the four flats of Fig. 13 × 10–200 km/h at
//! 100 kN, each with the spectra of its revolution, printed as `sweep.csv`.
//!
//! `cargo run --release -p railnoise --example sweep` prints the same table, to the digit, as
//! `railnoise sweep scenarios/flats-fig13.toml --speeds-kmh 10:200:10` writes.

use railnoise::paper;
use railnoise::scenario::Case;
use railnoise::spectrum::third_octave_bands;
use railnoise::study::{sweep, SweepRow};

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
        println!("{}", SweepRow::of(point).cells().join(","));
    }
    Ok(())
}
