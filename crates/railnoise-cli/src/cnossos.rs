//! `railnoise cnossos --cases CASES.csv`: the CNOSSOS-EU railway emission of each case of a
//! table in the format of the Commission's test workbook, written as `cnossos_cases.csv`.

use std::io::Read;
use std::path::Path;

use anyhow::Result;
use railnoise::cnossos::cases::{run_cases, CaseOutcome, INPUT_COLUMNS, RESULT_COLUMNS};

use crate::output::Outputs;
use crate::InputError;

/// Largest case table read [bytes]: a case is about 100 bytes of text and 1.2 kB in memory
/// once read (its fields and levels are all kept until the table is written), so 50 MB is
/// half a million cases and about 0.6 GB: the full workbook (under 20 000 cases) 25 times
/// over.
pub const MAX_CASES_BYTES: u64 = 50 * 1024 * 1024;

/// Runs the command: reads every case, computes them all, then writes `cnossos_cases.csv`
/// (nothing when a row is bad).
pub fn cnossos(cases: &Path, out: &Path) -> Result<()> {
    let text = read_cases(cases)?;
    let name = cases_name(cases);
    let (outputs, results) = cnossos_outputs(&text, &name)?;
    let report = format!(
        "CNOSSOS-EU railway emission (2015 coefficients) of {} cases from {}",
        results.len(),
        cases.display()
    );
    outputs.write_and_report(out, [report])
}

/// The file of `railnoise cnossos` for a case table's text (named `name` in messages):
/// `cnossos_cases.csv`, and the number of cases.
///
/// # Errors
/// A bad row, naming it.
pub fn cnossos_outputs(text: &str, name: &str) -> Result<(Outputs, Vec<CaseOutcome>)> {
    let results = run_cases(text, name)?;
    let mut outputs = Outputs::default();
    outputs.add("cnossos_cases.csv", cases_csv(&results)?);
    Ok((outputs, results))
}

/// The output table: each case's input fields as read, then its octave levels and total
/// [dB re 1 pW/m] to two decimals, as the workbook prints them.
pub fn cases_csv(results: &[CaseOutcome]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(INPUT_COLUMNS.iter().chain(&RESULT_COLUMNS))?;
    for outcome in results {
        let numbers = outcome
            .levels
            .octaves
            .iter()
            .chain([&outcome.levels.total])
            .map(|level| format!("{level:.2}"));
        writer.write_record(outcome.inputs.iter().cloned().chain(numbers))?;
    }
    Ok(writer.into_inner()?)
}

/// The name of a case table in messages: its file name.
pub(crate) fn cases_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Reads the case table: a regular file or a pipe, at most [`MAX_CASES_BYTES`], UTF-8.
pub(crate) fn read_cases(path: &Path) -> Result<String> {
    let fail = |reason: String| {
        InputError(format!(
            "cannot read the cases {}: {reason}",
            path.display()
        ))
    };
    let file = std::fs::File::open(path).map_err(|e| fail(e.to_string()))?;
    let mut bytes = Vec::new();
    file.take(MAX_CASES_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(e.to_string()))?;
    if bytes.len() as u64 > MAX_CASES_BYTES {
        return Err(fail(format!(
            "larger than the limit of {} MB",
            MAX_CASES_BYTES / (1024 * 1024)
        ))
        .into());
    }
    Ok(String::from_utf8(bytes).map_err(|e| fail(format!("not UTF-8 text ({e})")))?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use railnoise::cnossos::cases::parse_cases;

    const CASES: &str = include_str!("../../railnoise/data/cnossos_rail_emission_cases_2015.csv");

    #[test]
    fn the_table_keeps_the_inputs_and_prints_two_decimals() {
        let results = run_cases(CASES, "cases.csv").unwrap();
        let text = String::from_utf8(cases_csv(&results).unwrap()).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            INPUT_COLUMNS
                .iter()
                .chain(&RESULT_COLUMNS)
                .copied()
                .collect::<Vec<_>>()
                .join(",")
        );
        // Each row starts with the case's input fields as they were in the table.
        let first_input = CASES
            .lines()
            .find(|l| !l.starts_with('#') && !l.starts_with("case,"))
            .unwrap();
        let first = lines.next().unwrap();
        let inputs: Vec<&str> = first_input.split(',').take(INPUT_COLUMNS.len()).collect();
        assert!(first.starts_with(&(inputs.join(",") + ",")), "{first}");
        // The last field is the total with two decimals.
        let total = first.rsplit(',').next().unwrap();
        assert_eq!(total.split('.').nth(1).map(str::len), Some(2), "{first}");
        assert_eq!(text.lines().count(), results.len() + 1);
        // What was written reads back as the same cases.
        let again = parse_cases(&text, "out.csv").unwrap();
        assert_eq!(again.len(), results.len());
    }
}
