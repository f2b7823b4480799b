//! Scenarios too large to run, or naming files that cannot be read in bounded time and memory:
//! each refused quickly with exit code 1 and a message naming what is too large.

mod common;

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::{refused, replaced, REFERENCE};

/// The reference defect, to be replaced by a profile.
const REFERENCE_DEFECT: &str = "kind = \"rounded-flat\"\ndepth_mm = 2.0\nlength_mm = 121.0";

/// Runs `railnoise run bad.toml` in `dir`, killed after 60 s so that a regression that blocks
/// fails the test instead of hanging it.
fn run_within_a_minute(dir: &Path) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_railnoise"))
        .args(["run", "bad.toml", "--out", "out"])
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let start = Instant::now();
    while child.try_wait().expect("waits").is_none() {
        if start.elapsed() > Duration::from_secs(60) {
            child.kill().expect("kills");
            child.wait().expect("reaps");
            panic!("railnoise did not finish within 60 s");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    child.wait_with_output().expect("collects")
}

/// Runs a scenario whose profile is `file`: refused with exit code 1 and `expected` in the
/// message.
fn profile_refused(dir: &Path, file: &str, expected: &[&str]) {
    let scenario = replaced(
        REFERENCE_DEFECT,
        &format!("kind = \"profile\"\nfile = \"{file}\""),
    );
    std::fs::write(dir.join("bad.toml"), scenario).unwrap();
    let output = run_within_a_minute(dir);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "stderr: {stderr}");
    for fragment in expected {
        assert!(
            stderr.contains(fragment),
            "expected {fragment:?} in: {stderr}"
        );
    }
}

#[test]
fn a_long_name_is_refused_with_the_defects_index_and_length() {
    let name = "n".repeat(10_000);
    let scenario = replaced(
        "depth_mm = 2.0",
        &format!("name = \"{name}\"\ndepth_mm = 2.0"),
    );
    refused(
        &scenario,
        &[],
        &["[[defect]] 1: name is 10000 characters long", "200"],
    );
}

#[test]
fn too_many_defects_are_refused() {
    let one = "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\n";
    let scenario = format!("{REFERENCE}\n{}", one.repeat(1000));
    refused(&scenario, &[], &["[[defect]]: 1001 entries", "1000"]);
}

#[test]
fn a_scenario_file_over_the_size_limit_is_refused() {
    let padding = "# padding\n".repeat(1024 * 1024 + 1);
    let scenario = format!("{REFERENCE}\n{padding}");
    refused(
        &scenario,
        &[],
        &["cannot read the scenario bad.toml", "limit of 10 MB"],
    );
}

#[test]
fn duplicate_names_are_refused_with_both_indices() {
    let twin = "[[defect]]\nname = \"twin\"\nkind = \"new-flat\"\ndepth_mm = 1.0\n";
    let scenario = format!("{REFERENCE}\n{twin}{twin}");
    refused(
        &scenario,
        &[],
        &["[[defect]] 2 and [[defect]] 3 are both labelled \"twin\""],
    );
}

#[test]
fn identical_unnamed_defects_are_refused_with_a_hint() {
    let scenario = format!("{REFERENCE}\n[[defect]]\n{REFERENCE_DEFECT}\n");
    refused(
        &scenario,
        &[],
        &[
            "[[defect]] 1 and [[defect]] 2",
            "give each a distinct `name`",
        ],
    );
}

#[test]
fn a_fifo_as_profile_is_refused_without_blocking() {
    let dir = tempfile::tempdir().unwrap();
    let made = Command::new("mkfifo")
        .arg(dir.path().join("fifo.csv"))
        .status();
    match made {
        Ok(status) if status.success() => {}
        _ => {
            eprintln!("skipped: mkfifo is not available");
            return;
        }
    }
    profile_refused(
        dir.path(),
        "fifo.csv",
        &[
            "fifo.csv (named by `file`)",
            "not a regular file",
            "[[defect]] 1",
        ],
    );
}

#[test]
fn dev_zero_as_profile_is_refused_without_exhausting_memory() {
    let dir = tempfile::tempdir().unwrap();
    profile_refused(
        dir.path(),
        "/dev/zero",
        &["/dev/zero (named by `file`)", "not a regular file"],
    );
}

#[test]
fn an_implausibly_deep_profile_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bump.csv"),
        "position_mm,depth_mm\n0,0\n50,-1000000\n100,0\n",
    )
    .unwrap();
    profile_refused(
        dir.path(),
        "bump.csv",
        &[
            "profile bump.csv (its largest |depth|)",
            "depth_mm = ",
            "outside 0.05–10 mm",
        ],
    );
}
