//! `railnoise run` and `railnoise sweep` end to end: outputs, exit codes, and one test per kind
//! of bad input.

mod common;

use common::{railnoise, refused, replaced, scenarios, REFERENCE};

#[test]
fn run_with_no_scenario_runs_the_reference_case() {
    let dir = tempfile::tempdir().unwrap();
    let output = railnoise(&["run"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let table = String::from_utf8_lossy(&output.stdout);
    assert!(
        table.contains("rounded-flat 2 mm / 121 mm") && table.contains("peak / W"),
        "{table}"
    );
    let out = dir.path().join("out");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let case = &summary["cases"][0];
    assert_eq!(case["loss_of_contact_count"], 2);
    assert!(case["peak_ratio"].as_f64().unwrap() > 4.0);
    let csv = std::fs::read_to_string(out.join("time_history.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(
        header,
        "defect,time_s,contact_force_n,wheel_displacement_m,rail_displacement_m,trajectory_m,gap_m,wheel_velocity_m_per_s"
    );
    let svg = std::fs::read_to_string(out.join("time_history.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("contact force"));
    // No temporary files are left behind.
    let names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    // Seven files and a PNG beside each of the three SVGs.
    assert_eq!(names.len(), 10, "{names:?}");
}

/// The scenario file that must work, as the specification spells it.
const SPECIFIED: &str = r#"speed_kmh = 80.0
[vehicle]
static_load_kn = 100.0
[wheel]
radius_m = 0.46
model = "two-mass"          # Fig. 7; also "three-mass" (Fig. 15) or a user chain
[contact]
hertz_constant_gn_per_m1_5 = 93.7
[track]
model = "wu-thompson-2002"  # eq. (7) with the Fig. 6 coefficients
[[defect]]
kind = "rounded-flat"       # also "new-flat", "rail-dip", "profile"
depth_mm = 2.0
length_mm = 121.0
"#;

#[test]
fn the_specified_scenario_file_runs_as_the_reference_case() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("s.toml"), SPECIFIED).unwrap();
    let output = railnoise(&["run", "s.toml", "--out", "a"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(railnoise(&["run", "--out", "b"], dir.path())
        .status
        .success());
    let summary = |d: &str| -> serde_json::Value {
        let text = std::fs::read_to_string(dir.path().join(d).join("summary.json")).unwrap();
        serde_json::from_str::<serde_json::Value>(&text).unwrap()["cases"][0].clone()
    };
    assert_eq!(summary("a"), summary("b"));
}

#[test]
fn the_shipped_reference_scenario_is_the_built_in_one() {
    assert_eq!(REFERENCE, railnoise::scenario::REFERENCE_SCENARIO);
}

#[test]
fn every_shipped_scenario_runs() {
    for entry in std::fs::read_dir(scenarios()).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let dir = tempfile::tempdir().unwrap();
            let output = railnoise(&["run", path.to_str().unwrap()], dir.path());
            assert!(
                output.status.success(),
                "{}: {}",
                path.display(),
                String::from_utf8_lossy(&output.stderr)
            );
        }
    }
}

#[test]
fn sweep_writes_the_grid() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenarios().join("flats-fig13.toml");
    let output = railnoise(
        &[
            "sweep",
            scenario.to_str().unwrap(),
            "--speeds-kmh",
            "20:60:20",
            "--loads-kn",
            "50,100",
        ],
        dir.path(),
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let csv = std::fs::read_to_string(dir.path().join("out/sweep.csv")).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with(
        "defect,speed_kmh,load_kn,peak_force_kn,peak_ratio,min_force_kn,loss_of_contact_count,time_out_of_contact_ms"
    ));
    assert_eq!(lines.count(), 4 * 3 * 2);
    assert!(dir.path().join("out/sweep.svg").exists());
}

#[test]
fn unknown_key() {
    refused(
        &replaced("depth_mm = 2.0", "depht_mm = 2.0"),
        &[],
        &["unknown field `depht_mm`", "line"],
    );
}

#[test]
fn missing_field() {
    refused(
        &replaced("static_load_kn = 100.0", ""),
        &[],
        &["missing field `static_load_kn`"],
    );
}

#[test]
fn zero_depth() {
    refused(
        &replaced("depth_mm = 2.0", "depth_mm = 0.0"),
        &[],
        &["[[defect]] 1", "depth_mm = 0 mm", "> 0 mm"],
    );
}

#[test]
fn negative_length() {
    refused(
        &replaced("length_mm = 121.0", "length_mm = -121.0"),
        &[],
        &["length_mm = -121 mm", "> 0 mm"],
    );
}

#[test]
fn negative_speed() {
    refused(
        &replaced("speed_kmh = 80.0", "speed_kmh = -80.0"),
        &[],
        &["speed_kmh = -80 km/h", "> 0 km/h"],
    );
}

#[test]
fn zero_load() {
    refused(
        &replaced("static_load_kn = 100.0", "static_load_kn = 0.0"),
        &[],
        &["[vehicle]", "static_load_kn = 0 kN"],
    );
}

#[test]
fn negative_radius() {
    refused(
        &replaced("radius_m = 0.46", "radius_m = -0.46"),
        &[],
        &["[wheel]", "radius_m = -0.46 m"],
    );
}

#[test]
fn nan_value() {
    refused(
        &replaced("depth_mm = 2.0", "depth_mm = nan"),
        &[],
        &["depth_mm = NaN mm", "finite"],
    );
}

const CHAIN: &str = "model = \"chain\"\nmasses_kg = [600.0, MASS]\nstiffnesses_gn_per_m = [STIFFNESS]\ndampings_kns_per_m = [86.6]";

#[test]
fn non_positive_mass() {
    let chain = CHAIN.replace("MASS", "0.0").replace("STIFFNESS", "5.0");
    refused(
        &replaced("model = \"two-mass\"", &chain),
        &[],
        &["masses_kg[1] = 0 kg"],
    );
}

#[test]
fn non_positive_stiffness() {
    let chain = CHAIN.replace("MASS", "3.0").replace("STIFFNESS", "-5.0");
    refused(
        &replaced("model = \"two-mass\"", &chain),
        &[],
        &["stiffnesses_gn_per_m[0] = -5 GN/m"],
    );
}

#[test]
fn flat_longer_than_the_circumference() {
    let long = replaced(
        "depth_mm = 2.0\nlength_mm = 121.0",
        "depth_mm = 0.1\nlength_mm = 3000.0",
    );
    // 3 m is no plausible flat; allowed, the model still refuses what cannot exist.
    let long = format!("{long}\n[simulation]\nallow_out_of_range = true\n");
    refused(
        &long,
        &[],
        &["length_mm = 3000 mm", "circumference 2πr = 2890.3 mm"],
    );
}

#[test]
fn flat_deeper_than_its_length_allows() {
    refused(
        &replaced("depth_mm = 2.0", "depth_mm = 5.0"),
        &[],
        &["depth_mm = 5 mm", "l²/8r = 3.9785 mm"],
    );
}

#[test]
fn overlapping_defects() {
    let two = format!(
        "{REFERENCE}\n[[defect.also]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nposition_mm = 50.0\n"
    );
    refused(&two, &[], &["defects overlap", "move one"]);
    assert_eq!(
        stderr_line(&two),
        "error: in bad.toml: [[defect]] 1 (rounded-flat): defects overlap on the tread: \
         rounded-flat 2 mm / 121 mm runs from 0.0 to 121.0 mm and new-flat 1 mm / 60.7 mm \
         starts at 50.0 mm; move one further around the tread"
    );
}

/// The one line a refused scenario prints.
fn stderr_line(scenario: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.toml"), scenario).unwrap();
    let output = railnoise(&["run", "bad.toml", "--out", "out"], dir.path());
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    stderr.trim_end().to_string()
}

#[test]
fn an_error_prints_its_message_once() {
    assert_eq!(
        stderr_line(&replaced("depth_mm = 2.0", "depth_mm = -2.0")),
        "error: in bad.toml: [[defect]] 1 (rounded-flat): depth_mm = -2 mm: must be finite and \
         > 0 mm"
    );
}

#[test]
fn a_value_in_the_wrong_unit_is_refused_with_a_hint() {
    assert_eq!(
        stderr_line(&replaced("radius_m = 0.46", "radius_m = 460")),
        "error: in bad.toml: [wheel]: radius_m = 460 m is outside 0.2–0.8 m; did you mean \
         0.46 m?; set [simulation] allow_out_of_range = true to run it anyway"
    );
    refused(
        &replaced("depth_mm = 2.0", "depth_mm = 0.002"),
        &[],
        &[
            "depth_mm = 0.002 mm is outside 0.05–10 mm",
            "allow_out_of_range",
        ],
    );
}

#[test]
fn unstable_time_step() {
    let step = format!("{REFERENCE}\n[simulation]\ntime_step_us = 100.0\n");
    refused(
        &step,
        &[],
        &[
            "time step 100.0000 µs exceeds the RK4 stability limit",
            "µs",
        ],
    );
}

const PROFILE_SCENARIO: &str = "[[defect]]\nkind = \"profile\"\nfile = \"p.csv\"\n";

fn with_profile() -> String {
    let start = REFERENCE.find("[[defect]]").unwrap();
    format!("{}{PROFILE_SCENARIO}", &REFERENCE[..start])
}

#[test]
fn profile_unsorted() {
    let csv = "position_mm,depth_mm\n0,0\n10,0.5\n5,0.2\n20,0\n";
    refused(
        &with_profile(),
        &[("p.csv", csv)],
        &["p.csv, line 4", "does not increase"],
    );
}

#[test]
fn profile_with_nan() {
    let csv = "position_mm,depth_mm\n0,0\n10,NaN\n20,0\n";
    refused(
        &with_profile(),
        &[("p.csv", csv)],
        &["p.csv, line 3", "finite"],
    );
}

#[test]
fn profile_with_too_few_points() {
    let csv = "position_mm,depth_mm\n0,0\n10,0.5\n";
    refused(&with_profile(), &[("p.csv", csv)], &["p.csv", "at least 3"]);
}

#[test]
fn profile_missing() {
    refused(&with_profile(), &[], &["p.csv", "cannot read"]);
}

#[test]
fn bad_sweep_grid() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenarios().join("reference.toml");
    let output = railnoise(
        &[
            "sweep",
            scenario.to_str().unwrap(),
            "--speeds-kmh",
            "200:10:10",
        ],
        dir.path(),
    );
    assert_eq!(output.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&output.stderr).contains("--speeds-kmh"));
    assert!(!dir.path().join("out").exists());
}

#[test]
fn usage_errors_exit_with_1() {
    let dir = tempfile::tempdir().unwrap();
    assert_eq!(
        railnoise(&["frobnicate"], dir.path()).status.code(),
        Some(1)
    );
    assert_eq!(railnoise(&["--help"], dir.path()).status.code(), Some(0));
}

#[test]
fn run_writes_the_spectra_and_the_equivalent_roughness() {
    let dir = tempfile::tempdir().unwrap();
    let output = railnoise(&["run"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let out = dir.path().join("out");
    let roughness = std::fs::read_to_string(out.join("equivalent_roughness.csv")).unwrap();
    let mut lines = roughness.lines();
    assert_eq!(
        lines.next().unwrap(),
        "defect,band_hz,wavelength_m,force_db,req_db,x0_db"
    );
    assert_eq!(lines.count(), 31, "10 Hz to 10 kHz");
    let spectrum = std::fs::read_to_string(out.join("force_spectrum.csv")).unwrap();
    assert!(spectrum.starts_with("defect,resolution,frequency_hz,force_db"));
    assert!(spectrum.contains(",narrowband,") && spectrum.contains(",third-octave,"));
    for file in ["force_spectrum.svg", "equivalent_roughness.svg"] {
        assert!(out.join(file).exists(), "{file}");
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let levels = &summary["cases"][0]["levels_20_5000_hz"];
    let (req, x0) = (
        levels["equivalent_roughness_db_re_1_um"].as_f64().unwrap(),
        levels["x0_db_re_1_um"].as_f64().unwrap(),
    );
    // Contact is lost at 80 km/h: the equivalent roughness lies below the input (section 6.1).
    assert!(req < x0, "{req} vs {x0}");
}

#[test]
fn a_band_the_time_step_cannot_resolve_is_refused() {
    // 50 µs is stable (the limit is 60 µs) but its Nyquist frequency, 10 kHz, lies inside the
    // 10 kHz band.
    let coarse = format!("{REFERENCE}\n[simulation]\ntime_step_us = 50.0\n");
    refused(
        &coarse,
        &[],
        &[
            "cannot resolve the 10000 Hz band",
            "at most 44.563 µs",
            "[spectra] max_band_hz",
        ],
    );
}

#[test]
fn sweep_adds_levels_and_bands() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenarios().join("reference.toml");
    let output = railnoise(
        &["sweep", scenario.to_str().unwrap(), "--speeds-kmh", "30,80"],
        dir.path(),
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let csv = std::fs::read_to_string(dir.path().join("out/sweep.csv")).unwrap();
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .ends_with("force_db_20_5000_hz,req_db_20_5000_hz,x0_db_20_5000_hz"));
    let bands = std::fs::read_to_string(dir.path().join("out/sweep_bands.csv")).unwrap();
    assert!(
        bands.starts_with("defect,speed_kmh,load_kn,band_hz,wavelength_m,force_db,req_db,x0_db")
    );
    assert_eq!(bands.lines().count(), 1 + 2 * 31);
}
