//! What a first use ran into, one test each: the first harmonic of the force spectrum, the
//! size of the time history, the sweep's settings and plots, the hybrid check's labels, the
//! help texts, the summary's wording and the scenario templates.

mod common;

use common::{railnoise, replaced, scenarios};

fn stdout_of(args: &[&str], dir: &std::path::Path) -> String {
    let output = railnoise(args, dir);
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

#[test]
fn the_force_spectrum_starts_at_the_first_harmonic() {
    // V/(2πr) at 80 km/h on the 0.46 m wheel: 22.22/(2π·0.46) = 7.6886 Hz.
    let dir = tempfile::tempdir().unwrap();
    stdout_of(&["run"], dir.path());
    let csv = std::fs::read_to_string(dir.path().join("out/force_spectrum.csv")).unwrap();
    let first = csv.lines().nth(1).unwrap();
    let f: f64 = first.split(',').nth(2).unwrap().parse().unwrap();
    assert!(first.contains(",narrowband,"), "{first}");
    assert!(
        (f - 80.0 / 3.6 / (std::f64::consts::TAU * 0.46)).abs() < 1e-9,
        "{first}"
    );
    assert!((f - 7.689).abs() < 5e-4);
}

#[test]
fn a_slow_run_writes_a_decimated_history_unless_asked() {
    // 5 km/h: a revolution of 2.08 s, 196 000 steps (the force stays above 0.15 W, so the
    // run takes the peak-force step, 10.6 µs); the default keeps at most 50 000 rows, the
    // peak force among them.
    let dir = tempfile::tempdir().unwrap();
    let slow = replaced("speed_kmh = 80.0", "speed_kmh = 5.0");
    std::fs::write(dir.path().join("slow.toml"), slow).unwrap();
    stdout_of(&["run", "slow.toml"], dir.path());
    let csv = std::fs::read_to_string(dir.path().join("out/time_history.csv")).unwrap();
    let rows = csv.lines().count() - 1;
    assert!((40_000..=50_000).contains(&rows), "{rows} rows");
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap(),
    )
    .unwrap();
    assert!(summary["cases"][0]["steps"].as_u64().unwrap() > 190_000);
    let largest_force = |csv: &str| {
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').nth(2).unwrap().parse::<f64>().unwrap())
            .fold(f64::MIN, f64::max)
    };
    stdout_of(
        &["run", "slow.toml", "--history", "full", "--out", "full"],
        dir.path(),
    );
    let full = std::fs::read_to_string(dir.path().join("full/time_history.csv")).unwrap();
    assert!(full.lines().count() > 190_000);
    assert_eq!(
        largest_force(&csv),
        largest_force(&full),
        "the peak step is kept"
    );
    stdout_of(
        &["run", "slow.toml", "--history", "none", "--out", "none"],
        dir.path(),
    );
    assert!(!dir.path().join("none/time_history.csv").exists());
    assert!(dir.path().join("none/summary.json").exists());
}

#[test]
fn sweep_honours_the_revolutions_of_the_scenario() {
    // Two revolutions from rest: the second starts with the first's decay, so the force
    // differs from a single revolution's in its last digits at least.
    let dir = tempfile::tempdir().unwrap();
    let two = format!("{}\n[simulation]\nrevolutions = 2\n", common::REFERENCE);
    std::fs::write(dir.path().join("one.toml"), common::REFERENCE).unwrap();
    std::fs::write(dir.path().join("two.toml"), &two).unwrap();
    let run = |file: &str, out: &str| {
        stdout_of(
            &["sweep", file, "--speeds-kmh", "80", "--out", out],
            dir.path(),
        );
        std::fs::read_to_string(dir.path().join(out).join("sweep.csv")).unwrap()
    };
    let (one, two) = (run("one.toml", "a"), run("two.toml", "b"));
    assert_ne!(one, two, "the sweep ignored revolutions = 2");
    // `run` with the same file reports the same peak as the sweep.
    stdout_of(&["run", "two.toml", "--out", "c"], dir.path());
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("c/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["cases"][0]["revolutions"], 2);
    let peak = summary["cases"][0]["peak_force_kn"]
        .as_f64()
        .unwrap()
        .to_string();
    assert!(two.lines().nth(1).unwrap().contains(&peak), "{two}");
}

#[test]
fn a_sweep_over_loads_at_one_speed_is_plotted_against_load() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenarios().join("reference.toml");
    let text = stdout_of(
        &[
            "sweep",
            scenario.to_str().unwrap(),
            "--speeds-kmh",
            "80",
            "--loads-kn",
            "25,50,100",
        ],
        dir.path(),
    );
    assert!(text.contains("largest peak force") && text.contains("largest peak ratio"));
    let svg = std::fs::read_to_string(dir.path().join("out/sweep.svg")).unwrap();
    assert!(svg.contains("static wheel load [kN]"), "not against load");
    // Three points on one curve: a polyline with three vertices.
    assert!(svg.contains("80 km/h"), "the legend names the speed");
}

#[test]
fn the_hybrid_check_names_the_scenario_wheel_and_says_what_the_grid_runs() {
    let dir = tempfile::tempdir().unwrap();
    let chain = replaced(
        "model = \"two-mass\"",
        "model = \"chain\"\nmasses_kg = [600.0, 5.0]\nstiffnesses_gn_per_m = [4.0]\ndampings_kns_per_m = [80.0]",
    );
    std::fs::write(dir.path().join("chain.toml"), chain).unwrap();
    let text = stdout_of(&["hybrid-check", "chain.toml"], dir.path());
    assert!(
        text.contains("chain wheel of 2 masses against three-mass wheel (Fig. 15)"),
        "{text}"
    );
    let svg = std::fs::read_to_string(dir.path().join("out/hybrid.svg")).unwrap();
    assert!(svg.contains("chain wheel of 2 masses, before correction"));
    assert!(!svg.contains("two-mass"), "a chain wheel labelled two-mass");
    let text = stdout_of(
        &["hybrid-check", "chain.toml", "--grid", "--out", "g"],
        dir.path(),
    );
    assert!(text.contains("--grid: the 18 cases of Fig. 17"), "{text}");
    let single = std::fs::read_to_string(dir.path().join("out/hybrid.csv")).unwrap();
    let grid = std::fs::read_to_string(dir.path().join("g/hybrid_grid.csv")).unwrap();
    assert_eq!(
        single.lines().next(),
        grid.lines().next(),
        "the same columns"
    );
}

#[test]
fn help_lists_every_file_a_command_writes() {
    let dir = tempfile::tempdir().unwrap();
    let run = stdout_of(&["run", "--help"], dir.path());
    for file in [
        "summary.json",
        "time_history.csv",
        "time_history.svg",
        "force_spectrum.csv",
        "force_spectrum.svg",
        "equivalent_roughness.csv",
        "equivalent_roughness.svg",
    ] {
        assert!(run.contains(file), "{file}: {run}");
    }
    let sweep = stdout_of(&["sweep", "--help"], dir.path());
    for file in ["sweep.csv", "sweep_bands.csv", "sweep.svg"] {
        assert!(sweep.contains(file), "{file}: {sweep}");
    }
}

#[test]
fn the_summary_says_what_an_impact_is() {
    let dir = tempfile::tempdir().unwrap();
    let table = stdout_of(&["run"], dir.path());
    assert!(
        table.contains("impacts (re-contacts after a loss)"),
        "{table}"
    );
}

#[test]
fn the_run_template_runs_as_printed_and_with_every_key_uncommented() {
    let dir = tempfile::tempdir().unwrap();
    let template = stdout_of(&["template", "run"], dir.path());
    for line in template.lines() {
        let code = line.split(" #").next().unwrap().trim();
        assert!(code.matches(" = ").count() <= 1, "one key per line: {line}");
    }
    std::fs::write(dir.path().join("t.toml"), &template).unwrap();
    stdout_of(&["run", "t.toml", "--out", "a"], dir.path());
    std::fs::write(dir.path().join("u.toml"), uncommented(&template)).unwrap();
    stdout_of(&["run", "u.toml", "--out", "b"], dir.path());
    // The contact fragment replaces the run template's [contact] table.
    let contact = stdout_of(&["template", "contact"], dir.path());
    let geometry = template.replace(
        "hertz_constant_gn_per_m1_5 = 93.7",
        &uncommented(&contact).replace("[contact]\n", ""),
    );
    std::fs::write(dir.path().join("g.toml"), geometry).unwrap();
    stdout_of(&["run", "g.toml", "--out", "c"], dir.path());
}

/// A template with every commented-out key line (`# key = value`) made active.
fn uncommented(template: &str) -> String {
    let is_key = |rest: &str| {
        rest.split_once(" = ").is_some_and(|(key, _)| {
            !key.is_empty()
                && key
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c == '_' || c.is_ascii_digit())
        })
    };
    template
        .lines()
        .map(|l| match l.strip_prefix("# ") {
            Some(rest) if is_key(rest) => rest,
            _ => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_track_wheel_modes_radiation_and_noise_templates_run_with_every_key_uncommented() {
    let dir = tempfile::tempdir().unwrap();
    // The radiation template has no wheel keys: its wheel is the preset, run elsewhere.
    for (which, extra) in [
        ("track", None),
        ("wheel-modes", None),
        ("radiation", Some("--skip-wheel")),
        ("noise", None),
    ] {
        let template = stdout_of(&["template", which], dir.path());
        for (name, text) in [("t", template.clone()), ("u", uncommented(&template))] {
            let file = format!("{which}-{name}.toml");
            std::fs::write(dir.path().join(&file), text).unwrap();
            let out = format!("{which}-{name}");
            let mut args = vec![which, &file, "--out", &out];
            args.extend(extra);
            stdout_of(&args, dir.path());
        }
    }
}

#[test]
fn the_readme_shows_the_run_template_as_printed() {
    let readme = include_str!("../../../README.md");
    let template = include_str!("../templates/run.toml");
    assert!(
        readme.contains(template),
        "README.md's scenario differs from `template run`"
    );
}

#[test]
fn a_step_too_coarse_for_the_bands_names_the_key_the_limit_and_the_way_out() {
    // 50 µs is inside the RK4 stability limit (60 µs) but resolves only up to 10 kHz: the
    // 10 kHz band's upper edge, 11 220 Hz, needs h ≤ 1/(2 · 11 220 Hz) = 44.56 µs.
    let dir = tempfile::tempdir().unwrap();
    let coarse = format!("{}\n[simulation]\ntime_step_us = 50.0\n", common::REFERENCE);
    std::fs::write(dir.path().join("coarse.toml"), &coarse).unwrap();
    let output = railnoise(&["run", "coarse.toml"], dir.path());
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(
        stderr.trim_end(),
        "error: in coarse.toml: [simulation] time_step_us = 50 µs cannot resolve the 10000 Hz \
         band (its upper edge 11220.2 Hz needs a step of at most 44.563 µs); set time_step_us to \
         44.563 µs or less, leave it out (automatic), or set [spectra] max_band_hz below 10000 Hz"
    );
    assert!(!dir.path().join("out").exists());
    let lower = format!("{coarse}[spectra]\nmax_band_hz = 8000.0\n");
    std::fs::write(dir.path().join("lower.toml"), lower).unwrap();
    stdout_of(&["run", "lower.toml"], dir.path());
    let csv = std::fs::read_to_string(dir.path().join("out/equivalent_roughness.csv")).unwrap();
    assert!(
        csv.lines().last().unwrap().contains(",8000,"),
        "the bands end at 8 kHz"
    );
}

#[test]
fn a_one_mass_wheel_gets_a_step_that_resolves_the_bands() {
    // Without the wheel's 5 GN/m spring the automatic step 0.25/ω_max would be 60 µs; it is
    // capped at the 44.56 µs the 10 kHz band needs.
    let dir = tempfile::tempdir().unwrap();
    let one_mass = replaced(
        "model = \"two-mass\"",
        "model = \"chain\"\nmasses_kg = [600.0]\nstiffnesses_gn_per_m = []\ndampings_kns_per_m = []",
    )
    .replace("static_load_kn = 100.0", "static_load_kn = 50.0");
    std::fs::write(dir.path().join("one.toml"), one_mass).unwrap();
    stdout_of(&["run", "one.toml"], dir.path());
    let text = stdout_of(
        &[
            "sweep",
            "one.toml",
            "--speeds-kmh",
            "80",
            "--loads-kn",
            "25,50,100",
        ],
        dir.path(),
    );
    assert!(text.contains("3 cases"), "{text}");
}

#[test]
fn the_hybrid_check_honours_the_revolutions_of_the_scenario() {
    // By default each run repeats revolutions until periodic to 1e-4 (two at 80 km/h); a
    // scenario's own [simulation] revolutions replace that, for its cases and for --grid.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("default.toml"), common::REFERENCE).unwrap();
    let default = stdout_of(&["hybrid-check", "default.toml"], dir.path());
    assert!(default.contains("; 2 revolutions"), "{default}");
    let three = format!("{}\n[simulation]\nrevolutions = 3\n", common::REFERENCE);
    std::fs::write(dir.path().join("three.toml"), three).unwrap();
    let text = stdout_of(&["hybrid-check", "three.toml", "--out", "t"], dir.path());
    assert!(text.contains("; 3 revolutions"), "{text}");
    let strict = format!(
        "{}\n[simulation]\nrevolutions = \"until-periodic\"\nperiodic_tolerance = 1e-12\nmax_revolutions = 2\n",
        common::REFERENCE
    );
    std::fs::write(dir.path().join("strict.toml"), strict).unwrap();
    let output = railnoise(&["hybrid-check", "strict.toml", "--out", "s"], dir.path());
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("not periodic after 2"), "{stderr}");
}
