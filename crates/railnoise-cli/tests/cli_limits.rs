//! Runs whose work has no sensible bound (a crawling speed, a vanishing step, a very stiff
//! part, astronomically many revolutions) are refused before they start, with the numbers
//! and the keys that drive them, whatever `allow_out_of_range`.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{replaced, REFERENCE};

/// Longer than any refusal can take; a run that got past the limit would take far longer.
const TIMEOUT: Duration = Duration::from_secs(60);

/// What a finished command gave.
struct Outcome {
    code: Option<i32>,
    stderr: String,
}

/// Runs the binary in `dir`, killing it and failing the test after [`TIMEOUT`].
fn railnoise_within(args: &[&str], dir: &Path) -> Outcome {
    let stderr_path = dir.join("stderr.txt");
    let mut child = Command::new(env!("CARGO_BIN_EXE_railnoise"))
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::null())
        // To a file, not a pipe: a pipe left unread could stall the child.
        .stderr(std::fs::File::create(&stderr_path).unwrap())
        .spawn()
        .expect("runs");
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > TIMEOUT {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("railnoise {args:?} still running after {TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Outcome {
        code: status.code(),
        stderr: std::fs::read_to_string(&stderr_path).unwrap(),
    }
}

/// The reference scenario with `allow_out_of_range = true` (and any further
/// `[simulation]` lines), so that the plausible ranges do not refuse it first.
fn allowed(scenario: &str, simulation: &str) -> String {
    let head = "speed_kmh = ";
    let at = scenario.find(head).expect("a top-level speed");
    let line_end = at + scenario[at..].find('\n').unwrap() + 1;
    format!(
        "{}[simulation]\nallow_out_of_range = true\n{simulation}\n{}",
        &scenario[..line_end],
        &scenario[line_end..]
    )
}

/// Runs `args` on `scenario` (written as `s.toml`): a clean refusal naming `key` and
/// `max_steps`, not a panic (101) nor an abort (134, or a signal), and nothing written.
fn refused_as_too_much_work(scenario: &str, args: &[&str], key: &str) {
    refused_saying(scenario, args, &[key, "max_steps", "RK4 steps"]);
}

/// Runs `args` on `scenario`: a clean refusal whose message holds every fragment, and
/// nothing written.
fn refused_saying(scenario: &str, args: &[&str], fragments: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.toml"), scenario).unwrap();
    let outcome = railnoise_within(args, dir.path());
    let stderr = &outcome.stderr;
    let code = outcome
        .code
        .unwrap_or_else(|| panic!("killed by a signal: {stderr}"));
    assert!(![0, 101, 134].contains(&code), "exit code {code}: {stderr}");
    for &fragment in fragments {
        assert!(
            stderr.contains(fragment),
            "expected {fragment:?} in: {stderr}"
        );
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        !dir.path().join("out").exists(),
        "outputs were written for a refused run"
    );
}

fn run_refused(scenario: &str, key: &str) {
    refused_as_too_much_work(scenario, &["run", "s.toml", "--out", "out"], key);
}

#[test]
fn a_crawling_speed_is_refused() {
    let scenario = replaced("speed_kmh = 80.0", "speed_kmh = 0.000001");
    run_refused(&allowed(&scenario, ""), "speed_kmh");
}

/// Values a million times beyond their plausible range are refused at the input even with
/// `allow_out_of_range`, naming the key, before any work is estimated.
fn refused_beyond_hard_limits(scenario: &str, key: &str) {
    let args = ["run", "s.toml", "--out", "out"];
    refused_saying(
        scenario,
        &args,
        &[key, "the widest that allow_out_of_range = true runs"],
    );
}

#[test]
fn a_speed_near_zero_is_refused() {
    let scenario = replaced("speed_kmh = 80.0", "speed_kmh = 1e-300");
    refused_beyond_hard_limits(&allowed(&scenario, ""), "speed_kmh = 1e-300 km/h");
}

#[test]
fn a_vanishing_step_is_refused() {
    refused_beyond_hard_limits(
        &allowed(REFERENCE, "time_step_us = 1e-300"),
        "[simulation]: time_step_us = 1e-300 µs",
    );
}

#[test]
fn a_sweep_point_at_a_speed_near_zero_is_refused() {
    refused_as_too_much_work(
        &allowed(REFERENCE, ""),
        &["sweep", "s.toml", "--speeds-kmh", "1e-320", "--out", "out"],
        "speed_kmh",
    );
}

#[test]
fn a_fast_first_order_track_is_refused() {
    let scenario = replaced(
        "model = \"wu-thompson-2002\"",
        "model = \"rational\"\nnumerator_si = [1300.0]\ndenominator_si = [250000.0]",
    );
    run_refused(&allowed(&scenario, ""), "stiffest part of the system");
}

/// A 0.1 g mass on a 5000 GN/m spring: ω = 2.2e8 rad/s, an automatic step of 2.2 ns and some
/// 58 million steps for the reference revolution, beyond the default 20 million.
#[test]
fn a_stiff_chain_wheel_is_refused() {
    let scenario = replaced(
        "model = \"two-mass\"",
        "model = \"chain\"\nmasses_kg = [600.0, 0.0001]\nstiffnesses_gn_per_m = [5000.0]\n\
         dampings_kns_per_m = [1.0]",
    );
    run_refused(&allowed(&scenario, ""), "stiffest part of the system");
}

#[test]
fn astronomically_many_revolutions_are_refused() {
    run_refused(
        &allowed(REFERENCE, "revolutions = 9223372036854775807"),
        "revolutions",
    );
}

#[test]
fn until_periodic_is_bounded_by_its_most_revolutions() {
    let scenario = allowed(
        REFERENCE,
        "revolutions = \"until-periodic\"\nmax_revolutions = 9223372036854775807",
    );
    run_refused(&scenario, "max_revolutions");
}

#[test]
fn a_raised_limit_lets_a_refused_run_through() {
    // Six revolutions of the reference (29 400 steps each) exceed a limit of 100 000 steps
    // and fit in one of 200 000.
    let dir = tempfile::tempdir().unwrap();
    let lines = |max_steps: u64| format!("revolutions = 6\nmax_steps = {max_steps}");
    std::fs::write(
        dir.path().join("s.toml"),
        allowed(REFERENCE, &lines(100_000)),
    )
    .unwrap();
    let low = railnoise_within(&["run", "s.toml", "--out", "out"], dir.path());
    assert_ne!(low.code, Some(0), "{}", low.stderr);
    assert!(low.stderr.contains("max_steps = 100000"), "{}", low.stderr);
    assert!(!dir.path().join("out").exists());
    std::fs::write(
        dir.path().join("s.toml"),
        allowed(REFERENCE, &lines(200_000)),
    )
    .unwrap();
    let high = railnoise_within(&["run", "s.toml", "--out", "out"], dir.path());
    assert_eq!(high.code, Some(0), "{}", high.stderr);
    assert!(dir.path().join("out/summary.json").exists());
}

#[test]
fn a_limit_of_zero_steps_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("s.toml"),
        allowed(REFERENCE, "max_steps = 0"),
    )
    .unwrap();
    let outcome = railnoise_within(&["run", "s.toml", "--out", "out"], dir.path());
    assert_eq!(outcome.code, Some(1), "{}", outcome.stderr);
    assert!(outcome.stderr.contains("max_steps"), "{}", outcome.stderr);
}
