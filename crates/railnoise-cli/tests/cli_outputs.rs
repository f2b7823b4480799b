//! The output directory end to end: a command's outputs appear all together or not at all, and
//! an unusable `--out` is the user's to fix (exit code 1).

mod common;

use std::fs;
use std::path::Path;

use common::{listing, railnoise};

/// Runs `railnoise run --out <out>` in `dir`; asserts exit code 1 and returns standard error.
fn refused_run(dir: &Path, out: &str) -> String {
    let output = railnoise(&["run", "--out", out], dir);
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(output.status.code(), Some(1), "stderr: {stderr}");
    stderr
}

#[test]
fn a_directory_squatting_on_an_output_name_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    assert!(railnoise(&["run", "--out", "out"], dir.path())
        .status
        .success());
    let out = dir.path().join("out");
    fs::remove_file(out.join("time_history.csv")).unwrap();
    fs::create_dir(out.join("time_history.csv")).unwrap();
    fs::write(out.join("time_history.csv/mine.txt"), "the user's").unwrap();
    // A changed summary shows that the earlier one is not rewritten.
    fs::write(out.join("summary.json"), "{}").unwrap();
    let before = listing(dir.path());
    let stderr = refused_run(dir.path(), "out");
    assert!(stderr.contains("time_history.csv"), "{stderr}");
    assert!(stderr.contains("is a directory"), "{stderr}");
    assert_eq!(listing(dir.path()), before);
}

#[test]
fn an_output_directory_under_a_regular_file_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("somefile"), "x").unwrap();
    let before = listing(dir.path());
    let stderr = refused_run(dir.path(), "somefile/sub");
    assert!(stderr.contains("somefile/sub"), "{stderr}");
    assert_eq!(listing(dir.path()), before);
}

#[test]
fn an_output_directory_that_is_a_file_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("somefile"), "x").unwrap();
    let stderr = refused_run(dir.path(), "somefile");
    assert!(stderr.contains("not a directory"), "{stderr}");
    assert_eq!(fs::read(dir.path().join("somefile")).unwrap(), b"x");
}

#[cfg(unix)]
#[test]
fn a_read_only_output_directory_is_bad_input() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    fs::set_permissions(&out, fs::Permissions::from_mode(0o555)).unwrap();
    // Permissions do not stop root (as in CI); the path-under-a-file test covers it there.
    let root = fs::write(out.join("probe"), "").is_ok();
    if !root {
        let stderr = refused_run(dir.path(), "out");
        assert!(stderr.contains("out"), "{stderr}");
        assert_eq!(fs::read_dir(&out).unwrap().count(), 0);
    }
    fs::set_permissions(&out, fs::Permissions::from_mode(0o755)).unwrap();
}

#[test]
fn a_run_keeps_other_files_and_leaves_no_staging_behind() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    fs::write(out.join("notes.txt"), "the user's").unwrap();
    for _ in 0..2 {
        let output = railnoise(&["run", "--out", "out"], dir.path());
        assert!(output.status.success());
    }
    assert_eq!(fs::read(out.join("notes.txt")).unwrap(), b"the user's");
    let hidden: Vec<_> = listing(dir.path())
        .into_keys()
        .filter(|path| path.to_string_lossy().contains(".railnoise-staging"))
        .collect();
    assert!(hidden.is_empty(), "{hidden:?}");
    assert!(out.join("summary.json").is_file());
    assert_eq!(
        listing(dir.path()).len(),
        12,
        "out, notes.txt and ten outputs"
    );
}

#[test]
fn a_grid_with_a_vanishing_step_is_too_many_points() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("s.toml"), common::REFERENCE).unwrap();
    let output = railnoise(
        &[
            "sweep",
            "s.toml",
            "--speeds-kmh",
            "1:2:1e-300",
            "--out",
            "out",
        ],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("too many points"), "{stderr}");
    assert!(!dir.path().join("out").exists());
}

#[test]
fn coefficients_that_would_put_an_infinity_in_a_table_are_refused_at_the_input() {
    // b₁ = 1e300 makes |H| overflow at high frequencies: 205 cells of the receptance table
    // would read "inf". The input is refused naming its keys, before anything is computed;
    // even with allow_out_of_range, the overflow is refused. (The last guard, a table that
    // holds a non-finite number, is tested in `output.rs`.)
    let dir = tempfile::tempdir().unwrap();
    let track = "[track]\nmodel = \"rational\"\nnumerator_si = [1e300, 1.0]\ndenominator_si = [1.0, 100.0]\n";
    for (extra, expected) in [
        ("", "numerator_si and denominator_si: the static receptance H(0) = b_N/a_N = 0.01 m/N is outside 1e-10–1e-6 m/N"),
        ("[simulation]\nallow_out_of_range = true\n", "numerator_si and denominator_si: the largest |H(iω)| over 1 Hz–20 kHz = inf m/N: must be finite"),
    ] {
        fs::write(dir.path().join("inf.toml"), format!("{track}{extra}")).unwrap();
        let output = railnoise(&["track", "inf.toml"], dir.path());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        assert!(stderr.contains(&format!("in inf.toml: [track]: {expected}")), "{stderr}");
        assert!(!dir.path().join("out").exists());
    }
}
