//! Failures the harness found, each as its minimal scenario; each test failed before its fix.

use crate::common::{railnoise, replaced};

/// Runs `command` on a scenario in a fresh directory: exit code and standard error.
fn outcome(command: &str, scenario: &str) -> (Option<i32>, String) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.toml"), scenario).unwrap();
    let output = railnoise(&[command, "s.toml", "--out", "out"], dir.path());
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// A rational track with 1e300 coefficients looped forever in the balancing of the coupled
/// system's matrix (`run` and `hybrid-check` never returned). It now returns.
#[test]
fn a_rational_track_of_1e300_does_not_hang() {
    let scenario = replaced(
        "model = \"wu-thompson-2002\"",
        "model = \"rational\"\nnumerator_si = [1e300, 1e300]\ndenominator_si = [1770.0, 1.26e7]",
    );
    for command in ["run", "hybrid-check"] {
        let (code, stderr) = outcome(command, &scenario);
        assert!(matches!(code, Some(1 | 2)), "{command}: {code:?} {stderr}");
    }
}

/// The same scenario exits 2 ("numerical failure: eigenvalues of the coupled system:
/// NoConvergence"), naming no key: it should be refused with exit 1 naming numerator_si.
#[test]
fn a_rational_track_of_1e300_is_refused() {
    let scenario = replaced(
        "model = \"wu-thompson-2002\"",
        "model = \"rational\"\nnumerator_si = [1e300, 1e300]\ndenominator_si = [1770.0, 1.26e7]",
    );
    for command in ["run", "hybrid-check"] {
        let (code, stderr) = outcome(command, &scenario);
        assert_eq!(code, Some(1), "{command}: {stderr}");
        assert!(stderr.contains("numerator_si"), "{command}: {stderr}");
    }
}

/// A third-order rational track whose b₃ is 1000 times Fig. 6's is not passive: the coupled
/// system grew and `run`, `sweep` and `hybrid-check` exited 2 ("the time integration diverged
/// at t = 36.9 ms"). It is refused, naming the coefficients, with or without
/// `allow_out_of_range` (which lets its implausible static receptance through).
#[test]
fn an_unstable_rational_track_is_refused() {
    let scenario = replaced(
        "model = \"wu-thompson-2002\"",
        "model = \"rational\"\nnumerator_si = [3.28e-06, 0.0187, 23600.0]\n\
         denominator_si = [1770.0, 12600000.0, 7870000000.0]",
    );
    let allowed = format!("{scenario}\n[simulation]\nallow_out_of_range = true\n");
    let (code, stderr) = outcome("run", &allowed);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("numerator_si and denominator_si: the track is not passive"),
        "{stderr}"
    );
    for command in ["run", "hybrid-check"] {
        let (code, stderr) = outcome(command, &scenario);
        assert_eq!(code, Some(1), "{command}: {stderr}");
        assert!(stderr.contains("[track]"), "{command}: {stderr}");
    }
}

/// A `time_step_us` beyond the stability limit was refused by `run` and `sweep` without naming
/// the key ("time step 89.7 µs exceeds the RK4 stability limit …").
#[test]
fn a_step_beyond_the_stability_limit_names_time_step_us() {
    let scenario = format!(
        "{}\n[simulation]\ntime_step_us = 89.7\n",
        crate::common::REFERENCE
    );
    let (code, stderr) = outcome("run", &scenario);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("[simulation] time_step_us"), "{stderr}");
}

/// `hybrid-check` ignored `[simulation] time_step_us`: a step beyond the stability limit ran
/// with exit 0 where `run` refuses it.
#[test]
fn the_hybrid_check_honours_the_time_step() {
    let scenario = format!(
        "{}\n[simulation]\ntime_step_us = 89.7\n",
        crate::common::REFERENCE
    );
    let (code, stderr) = outcome("hybrid-check", &scenario);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("in s.toml: [simulation] time_step_us: time step 89.7000 µs exceeds"),
        "{stderr}"
    );
}
