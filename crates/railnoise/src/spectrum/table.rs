//! Columns of the band tables the library compiles in: CSV text whose first line is a
//! `# source:` comment, then a header row naming each column with its unit.

/// A CSV reader over `text` that skips `#` comment lines and trims every field: the format of
/// every table the library reads (compiled in or given by users).
pub(crate) fn commented_csv(text: &str) -> csv::Reader<&[u8]> {
    csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes())
}

/// One column of a compiled-in table against another: (key, value) pairs in file order.
///
/// # Panics
/// If either column is missing or a field is not a number. The tables are compiled in, so that
/// is a programming error, and the tests of each table read every column they use.
pub(crate) fn compiled_column(text: &str, key: &str, column: &str) -> Vec<(f64, f64)> {
    let mut reader = commented_csv(text);
    let headers = reader
        .headers()
        .expect("a compiled-in table has a header")
        .clone();
    let at = |name: &str| {
        headers
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("the compiled-in table has no column {name}"))
    };
    let (key, column) = (at(key), at(column));
    reader
        .records()
        .map(|record| {
            let record = record.expect("a compiled-in table is valid CSV");
            let number = |i: usize| -> f64 {
                record[i]
                    .parse()
                    .unwrap_or_else(|_| panic!("{:?} in a compiled-in table", &record[i]))
            };
            (number(key), number(column))
        })
        .collect()
}
