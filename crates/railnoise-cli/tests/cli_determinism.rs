//! The outputs do not depend on how many threads compute them, nor on the run.

mod common;

use std::process::Command;

use common::scenarios;

/// `sweep.csv` and `sweep_bands.csv` of the Fig. 13 sweep with `threads` worker threads.
fn sweep_with(threads: &str, dir: &std::path::Path) -> (Vec<u8>, Vec<u8>) {
    let out = dir.join(format!("out-{threads}"));
    let status = Command::new(env!("CARGO_BIN_EXE_railnoise"))
        .args([
            "sweep",
            scenarios().join("flats-fig13.toml").to_str().unwrap(),
            "--speeds-kmh",
            "10:200:10",
            "--out",
            out.to_str().unwrap(),
        ])
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    (
        std::fs::read(out.join("sweep.csv")).unwrap(),
        std::fs::read(out.join("sweep_bands.csv")).unwrap(),
    )
}

#[test]
fn a_sweep_is_bit_identical_on_one_thread_two_threads_and_again() {
    let dir = tempfile::tempdir().unwrap();
    let one = sweep_with("1", dir.path());
    let two = sweep_with("2", dir.path());
    let again = sweep_with("2", &dir.path().join("again"));
    assert!(one == two, "sweep outputs differ between 1 and 2 threads");
    assert!(two == again, "sweep outputs differ between two runs");
}
