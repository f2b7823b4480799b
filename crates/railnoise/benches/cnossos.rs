//! CNOSSOS-EU railway emission benchmarks: the Commission's workbook cases, and the batch
//! throughput of the case format.
//!
//! `cargo bench -p railnoise --bench cnossos`. Targets (issue 12): the 40 workbook cases
//! ≤ 5 ms in all; 10⁵ cases per second on one core with the CSV parsing included.

use divan::counter::ItemsCount;
use divan::Bencher;
use railnoise::cnossos::cases::{parse_cases, run_cases};

fn main() {
    divan::main();
}

/// The 40 cases of the workbook, with their result columns.
const CASES: &str = include_str!("../data/cnossos_rail_emission_cases_2015.csv");

/// The 40 workbook cases read from their CSV text and computed, on one core.
#[divan::bench]
fn workbook_40_cases(bencher: Bencher) {
    bencher.bench(|| run_cases(divan::black_box(CASES), "cases.csv").unwrap());
}

/// A batch of 10 000 cases (the 40 repeated), parsed and computed, counted in cases: the
/// throughput of `railnoise cnossos --cases` before its output is formatted.
#[divan::bench(sample_count = 20)]
fn batch_10000_cases(bencher: Bencher) {
    let mut lines = CASES.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().unwrap();
    let rows: Vec<&str> = lines.collect();
    let mut text = format!("{header}\n");
    for _ in 0..250 {
        for row in &rows {
            text.push_str(row);
            text.push('\n');
        }
    }
    let cases = parse_cases(&text, "batch.csv").unwrap().len();
    bencher
        .counter(ItemsCount::new(cases))
        .bench(|| run_cases(divan::black_box(&text), "batch.csv").unwrap());
}

/// Only the computation of the 40 cases, already parsed.
#[divan::bench]
fn workbook_40_cases_computed_only(bencher: Bencher) {
    let cases = parse_cases(CASES, "cases.csv").unwrap();
    bencher.bench(|| {
        cases
            .iter()
            .map(|case| case.levels().unwrap().total)
            .sum::<f64>()
    });
}
