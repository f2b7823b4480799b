//! Radiation benchmarks (placeholder, filled below).
fn main() {}
