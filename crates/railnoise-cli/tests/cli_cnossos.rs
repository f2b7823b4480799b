//! `railnoise cnossos --cases`: the Commission's CNOSSOS-EU railway emission workbook run
//! through the command, and bad rows refused with nothing written.

mod common;

use std::fs;

use common::{listing, railnoise};

/// The 40 workbook cases with the workbook's own levels (the library's copy).
const CASES: &str = include_str!("../../railnoise/data/cnossos_rail_emission_cases_2015.csv");

/// The data rows of a CSV text (comments skipped), fields split.
fn rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn every_workbook_case_is_reproduced_by_the_command() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("cases.csv"), CASES).unwrap();
    let output = railnoise(
        &["cnossos", "--cases", "cases.csv", "--out", "out"],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    let written = fs::read_to_string(dir.path().join("out/cnossos_cases.csv")).unwrap();
    let (expected, computed) = (rows(CASES), rows(&written));
    assert_eq!(expected[0], computed[0], "the header");
    assert_eq!(expected.len(), computed.len());
    let mut worst = 0.0f64;
    for (e, c) in expected.iter().zip(&computed).skip(1) {
        // The input columns come back as they were read.
        assert_eq!(e[..19], c[..19]);
        for (column, (want, got)) in expected[0][19..].iter().zip(e[19..].iter().zip(&c[19..])) {
            let (want, got): (f64, f64) = (want.parse().unwrap(), got.parse().unwrap());
            // Both are printed to two decimals: the workbook's rounding and ours, ±0.005 dB
            // each, and the computed value lies within 0.0055 dB of the workbook's before
            // rounding (tests/cnossos.rs), so 0.01 dB holds after both roundings; 1e-9 absorbs
            // the binary rounding of the two decimal strings.
            assert!(
                (want - got).abs() <= 0.01 + 1e-9,
                "case {} {column}: {got} vs {want}",
                e[0]
            );
            worst = worst.max((want - got).abs());
        }
    }
    eprintln!("worst printed deviation {worst:.3} dB");
}

#[test]
fn a_table_without_result_columns_is_run_too() {
    let dir = tempfile::tempdir().unwrap();
    let inputs: String = CASES
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split(',').take(19).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    fs::write(dir.path().join("in.csv"), inputs).unwrap();
    let output = railnoise(
        &["cnossos", "--cases", "in.csv", "--out", "out"],
        dir.path(),
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let written = fs::read_to_string(dir.path().join("out/cnossos_cases.csv")).unwrap();
    assert_eq!(rows(&written)[0], rows(CASES)[0]);
}

#[test]
fn a_bad_row_exits_with_1_names_row_and_column_and_writes_nothing() {
    for (row, column, value, what) in [
        (4, 3, "-30", "must be >= 0"),
        (2, 2, "1", "no vehicle 1"),
        (9, 4, "braking", "constant or idling"),
        (1, 16, "x", "not a finite number"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let name = common_header_name(column);
        let mut lines: Vec<String> = CASES
            .lines()
            .filter(|l| !l.starts_with('#'))
            .map(String::from)
            .collect();
        let mut fields: Vec<String> = lines[row].split(',').map(String::from).collect();
        fields[column] = value.to_string();
        lines[row] = fields.join(",");
        fs::write(dir.path().join("bad.csv"), lines.join("\n") + "\n").unwrap();
        let before = listing(dir.path());
        let output = railnoise(
            &["cnossos", "--cases", "bad.csv", "--out", "out"],
            dir.path(),
        );
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        // The header is line 1 of this file, so data row r is line r + 1.
        let place = format!("bad.csv, row {row} (line {}), column {name}:", row + 1);
        assert!(stderr.contains(&place) && stderr.contains(what), "{stderr}");
        assert_eq!(listing(dir.path()), before, "nothing is written");
    }
}

#[test]
fn a_missing_table_is_the_users_to_fix() {
    let dir = tempfile::tempdir().unwrap();
    let output = railnoise(&["cnossos", "--cases", "none.csv"], dir.path());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("cannot read the cases none.csv"),
        "{stderr}"
    );
    assert!(!dir.path().join("out").exists());
}

/// The name of an input column by index.
fn common_header_name(column: usize) -> String {
    rows(CASES)[0][column].clone()
}

#[test]
fn a_table_over_the_size_limit_is_refused_before_it_is_read_whole() {
    let dir = tempfile::tempdir().unwrap();
    // One byte over 50 MB (`MAX_CASES_BYTES`).
    let file = fs::File::create(dir.path().join("huge.csv")).unwrap();
    file.set_len(50 * 1024 * 1024 + 1).unwrap();
    let output = railnoise(&["cnossos", "--cases", "huge.csv"], dir.path());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("larger than the limit of 50 MB"),
        "{stderr}"
    );
    assert!(!dir.path().join("out").exists());
}
