//! `railnoise track`, `wheel`, `wheel-modes` and `hybrid-check` end to end.

mod common;

use common::{railnoise, refused, replaced, REFERENCE};

#[test]
fn track_with_no_scenario_writes_the_table_1_fit() {
    let dir = tempfile::tempdir().unwrap();
    let output = railnoise(&["track"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let printed = String::from_utf8_lossy(&output.stdout);
    assert!(
        printed.contains("a1 = ") && printed.contains("dB max"),
        "{printed}"
    );
    let csv = std::fs::read_to_string(dir.path().join("out/track_receptance.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "frequency_hz,exact_abs_m_per_n,exact_phase_deg,fit_abs_m_per_n,fit_phase_deg,decay_rate_db_per_m,wave_decay_rate_db_per_m"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 301);
    assert!(
        rows[0].starts_with("10,") && rows[300].starts_with("10000"),
        "{} … {}",
        rows[0],
        rows[300]
    );
    let fit: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("out/track_fit.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(fit["denominator_si"].as_array().unwrap().len(), 4);
    assert!(fit["against_exact"]["max_error_db"].as_f64().unwrap() < 3.0);
    for file in ["track_receptance.svg", "track_receptance.png"] {
        assert!(dir.path().join("out").join(file).exists(), "{file}");
    }
}

#[test]
fn an_out_path_naming_a_file_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("taken"), "not a directory").unwrap();
    let output = railnoise(&["track", "--out", "taken"], dir.path());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "stderr: {stderr}");
    assert!(
        stderr.contains("taken") && stderr.contains("not a directory"),
        "{stderr}"
    );
    let files: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(files.len(), 1, "something was written: {files:?}");
    assert_eq!(
        std::fs::read_to_string(dir.path().join("taken")).unwrap(),
        "not a directory"
    );
}

/// The reference scenario with a physical track carrying `keys`.
fn physical_track(keys: &str) -> String {
    replaced(
        "model = \"wu-thompson-2002\"",
        &format!("model = \"table-1\"\n{keys}"),
    )
}

#[test]
fn bad_physical_track_values_are_named() {
    for (keys, expected) in [
        (
            "pad_stiffness_mn_per_m2 = 0.0",
            "pad_stiffness_mn_per_m2 = 0 MN/m²",
        ),
        (
            "ballast_stiffness_mn_per_m2 = -83.3",
            "ballast_stiffness_mn_per_m2 = -83.3 MN/m²",
        ),
        (
            "sleeper_mass_kg_per_m = -270.0",
            "sleeper_mass_kg_per_m = -270 kg/m",
        ),
        (
            "rail_youngs_modulus_gpa = 0.0",
            "rail_youngs_modulus_gpa = 0 GPa",
        ),
        ("rail_area_cm2 = 0.0", "rail_area_cm2 = 0 cm²"),
        (
            "rail_second_moment_cm4 = -3055.0",
            "rail_second_moment_cm4 = -3055 cm⁴",
        ),
        ("rail_shear_coefficient = 0.0", "rail_shear_coefficient = 0"),
        ("pad_loss_factor = -0.25", "pad_loss_factor = -0.25"),
        (
            "fit_band_hz = [100.0, 100.0]",
            "fit_band_hz: high_hz = 100 Hz",
        ),
        (
            "fit_band_hz = [5000.0, 50.0]",
            "fit_band_hz: high_hz = 50 Hz",
        ),
        ("fit_order = 1", "fit_order = 1: must be >= 2"),
        (
            "fit_order = 150",
            "fit_order = 150: must be <= 16 (the most track states a run integrates)",
        ),
        // `track` refuses what `run` could not integrate (issue 9, class 5).
        (
            "fit_order = 17",
            "fit_order = 17: must be <= 16 (the most track states a run integrates)",
        ),
        (
            "fit_order = 2",
            "fit_order: the order-2 rational fit misses the receptance",
        ),
    ] {
        refused(&physical_track(keys), &[], &["[track]", expected]);
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("bad.toml"), physical_track(keys)).unwrap();
        let output = railnoise(&["track", "bad.toml"], dir.path());
        assert_eq!(output.status.code(), Some(1), "{keys}");
        assert!(!dir.path().join("out").exists());
    }
}

#[test]
fn a_physical_track_runs_and_reports_its_fit() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("t.toml"), physical_track("fit_order = 4")).unwrap();
    let output = railnoise(&["run", "t.toml"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap(),
    )
    .unwrap();
    let fit = &summary["cases"][0]["track"]["fit"];
    assert!(fit["max_error_db"].as_f64().unwrap() < 3.0, "{fit}");
    assert_eq!(fit["band_hz"], serde_json::json!([50.0, 5000.0]));
}

#[test]
fn wheel_modes_of_the_preset_and_their_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let help = railnoise(&["wheel-modes", "--help"], dir.path());
    let help = String::from_utf8_lossy(&help.stdout).into_owned();
    let output = railnoise(&["wheel-modes", "--out", "a"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let csv = std::fs::read_to_string(dir.path().join("a/modes.csv")).unwrap();
    assert!(csv.starts_with(
        "n,frequency_hz,family,nodal_circles,loss_factor,radial_at_contact,axial_at_contact"
    ));
    assert!(csv.lines().count() > 20, "{csv}");
    for file in [
        "modes.json",
        "wheel_mesh.svg",
        "wheel_mesh.png",
        "wheel_mode_frequencies.svg",
        "wheel_mode_frequencies.png",
        "modal_wheel_receptance.svg",
        "modal_wheel_receptance.png",
        "modal_wheel_receptance.csv",
    ] {
        assert!(dir.path().join("a").join(file).exists(), "{file}");
        assert!(help.contains(file), "--help does not name {file}");
    }
    assert!(help.contains("modes.csv"));
    // Modes brought back from the JSON give the same tables.
    std::fs::copy(
        dir.path().join("a/modes.json"),
        dir.path().join("modes.json"),
    )
    .unwrap();
    let scenario = format!("{REFERENCE}\n[modal_wheel]\nmodes_file = \"modes.json\"\n");
    std::fs::write(dir.path().join("m.toml"), scenario).unwrap();
    let output = railnoise(&["wheel-modes", "m.toml", "--out", "b"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(!dir.path().join("a/wheel_receptance.csv").exists());
    for file in ["modes.csv", "modal_wheel_receptance.csv"] {
        let a = std::fs::read_to_string(dir.path().join("a").join(file)).unwrap();
        let b = std::fs::read_to_string(dir.path().join("b").join(file)).unwrap();
        assert_eq!(a, b, "{file}");
    }
}

#[test]
fn bad_wheel_models_are_refused() {
    for (keys, expected) in [
        ("frequency_limit_hz = 50.0", "below the first wheel mode"),
        ("youngs_modulus_gpa = -210.0", "young"),
        ("poisson_ratio = 0.6", "poisson"),
        ("section = \"outline\"\noutline_mm = [[100.0, 0.0], [460.0, 50.0], [460.0, 0.0], [100.0, 50.0]]\ncontact_point_mm = [460.0, 25.0]", "intersect"),
        ("element_size_mm = 0.0", "element_size_mm = 0 mm"),
        ("hub = \"mass\"", "hub_mass_kg"),
        ("modes_file = \"missing.json\"", "missing.json"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("bad.toml"), format!("{REFERENCE}\n[modal_wheel]\n{keys}\n")).unwrap();
        let output = railnoise(&["wheel-modes", "bad.toml"], dir.path());
        let stderr = String::from_utf8_lossy(&output.stderr).to_lowercase();
        assert_eq!(output.status.code(), Some(1), "{keys}: {stderr}");
        assert!(stderr.contains(&expected.to_lowercase()), "{keys}: expected {expected:?} in {stderr}");
        assert!(!dir.path().join("out").exists());
    }
}

#[test]
fn wheel_writes_the_fig_8_receptances() {
    let dir = tempfile::tempdir().unwrap();
    let output = railnoise(&["wheel"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let csv = std::fs::read_to_string(dir.path().join("out/wheel_receptance.csv")).unwrap();
    assert!(csv.starts_with(
        "frequency_hz,two_mass_abs_m_per_n,two_mass_phase_deg,three_mass_abs_m_per_n"
    ));
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .contains("finite_element_radial_abs_m_per_n"));
    for file in ["wheel_receptance.svg", "wheel_receptance.png"] {
        assert!(dir.path().join("out").join(file).exists(), "{file}");
    }
}

#[test]
fn hybrid_check_reproduces_fig_16_and_runs_the_fig_17_grid() {
    let dir = tempfile::tempdir().unwrap();
    let output = railnoise(&["hybrid-check"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let csv = std::fs::read_to_string(dir.path().join("out/hybrid.csv")).unwrap();
    assert!(csv.starts_with("band_hz,direct_db,hybrid_db,two_mass_db"));
    assert!(dir.path().join("out/hybrid.svg").exists());
    let output = railnoise(&["hybrid-check", "--grid", "--out", "grid"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let grid = std::fs::read_to_string(dir.path().join("grid/hybrid_grid.csv")).unwrap();
    let cases: std::collections::BTreeSet<&str> = grid
        .lines()
        .skip(1)
        .map(|l| l.rsplit_once(",\"").map_or(l, |p| p.0))
        .collect();
    assert!(grid.lines().count() > 18 * 20, "{}", cases.len());
    assert!(dir.path().join("grid/hybrid_grid.svg").exists());
}

#[test]
fn implausible_values_run_when_allowed_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = replaced("radius_m = 0.46", "radius_m = 460");
    std::fs::write(dir.path().join("r.toml"), &scenario).unwrap();
    let refused = railnoise(&["track", "r.toml"], dir.path());
    assert_eq!(refused.status.code(), Some(1));
    assert!(!dir.path().join("out").exists());
    let allowed = format!("{scenario}\n[simulation]\nallow_out_of_range = true\n");
    std::fs::write(dir.path().join("a.toml"), allowed).unwrap();
    let output = railnoise(&["track", "a.toml"], dir.path());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert_eq!(
        stderr.trim_end(),
        "warning: [wheel] radius_m = 460 m is outside its plausible range 0.2–0.8 m; running it \
         as asked (allow_out_of_range = true)"
    );
}

#[test]
fn track_needs_only_the_track_table() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("t.toml"),
        "[track]\nmodel = \"wu-thompson-2002\"\n",
    )
    .unwrap();
    let output = railnoise(&["track", "t.toml"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(dir.path().join("out/track_fit.json").exists());
    std::fs::write(
        dir.path().join("n.toml"),
        "[vehicle]\nstatic_load_kn = 100.0\n",
    )
    .unwrap();
    let output = railnoise(&["track", "n.toml", "--out", "n"], dir.path());
    assert_eq!(output.status.code(), Some(1));
    assert_eq!(
        String::from_utf8_lossy(&output.stderr).trim_end(),
        "error: in n.toml: the scenario has no [track], which this command needs"
    );
}

#[test]
fn wheel_modes_needs_only_the_modal_wheel_table() {
    let dir = tempfile::tempdir().unwrap();
    let table = "[modal_wheel]\nelement_size_mm = 25.0\nmax_order = 1\n";
    std::fs::write(dir.path().join("m.toml"), table).unwrap();
    let output = railnoise(&["wheel-modes", "m.toml"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(dir.path().join("out/modes.csv").exists());
}

#[test]
fn wheel_modes_errors_name_the_file_and_table() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("bad.toml"),
        "[modal_wheel]\nelement_size_mm = 0.0\n",
    )
    .unwrap();
    let output = railnoise(&["wheel-modes", "bad.toml"], dir.path());
    assert_eq!(output.status.code(), Some(1));
    assert_eq!(
        String::from_utf8_lossy(&output.stderr).trim_end(),
        "error: in bad.toml: [modal_wheel]: element_size_mm = 0 mm: must be finite and > 0 mm"
    );
    let hub = "[modal_wheel]\nhub = \"mass\"\n";
    std::fs::write(dir.path().join("hub.toml"), hub).unwrap();
    let output = railnoise(&["wheel-modes", "hub.toml"], dir.path());
    assert_eq!(
        String::from_utf8_lossy(&output.stderr).trim_end(),
        "error: in hub.toml: [modal_wheel]: [modal_wheel] with hub = \"mass\" needs hub_mass_kg"
    );
    assert!(!dir.path().join("out").exists());
}

#[test]
fn radiation_writes_the_rail_sleeper_and_wheel_tables() {
    let dir = tempfile::tempdir().unwrap();
    let output = railnoise(&["radiation"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let rail = std::fs::read_to_string(dir.path().join("out/rail_radiation.csv")).unwrap();
    assert!(rail.starts_with(
        "band_hz,vertical_free_field,lateral_free_field,vertical_ground,lateral_ground\n50.0,"
    ));
    assert_eq!(rail.lines().count(), 25, "24 bands 50 Hz–10 kHz");
    let sleeper = std::fs::read_to_string(dir.path().join("out/sleeper_radiation.csv")).unwrap();
    // The 0.0727 at the 50 Hz band (its exact centre, 50.12 Hz).
    let first: f64 = sleeper.lines().nth(1).unwrap()[5..].parse().unwrap();
    assert!((first - 0.0727).abs() < 0.5e-4, "{sleeper}");
    for file in ["rail_radiation", "sleeper_radiation", "wheel_radiation"] {
        for ext in ["svg", "png"] {
            assert!(dir.path().join(format!("out/{file}.{ext}")).exists());
        }
    }
    // The wheel: one row per mode of the preset (34 below 6 kHz) and band.
    let wheel = std::fs::read_to_string(dir.path().join("out/wheel_radiation.csv")).unwrap();
    assert!(wheel.starts_with(
        "n,family,nodal_circles,frequency_hz,band_hz,sigma,sigma_axial,sigma_radial,mode,"
    ));
    assert_eq!(wheel.lines().count(), 1 + 34 * 24);
    // Read back from radiation.json: the same table, without the boundary elements.
    std::fs::write(
        dir.path().join("cached.toml"),
        "[radiation]\nradiation_file = \"out/radiation.json\"\n",
    )
    .unwrap();
    let output = railnoise(&["radiation", "cached.toml", "--out", "cached"], dir.path());
    assert!(
        String::from_utf8_lossy(&output.stdout).contains("the wheel's radiation read from"),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let again = std::fs::read_to_string(dir.path().join("cached/wheel_radiation.csv")).unwrap();
    assert_eq!(again, wheel);
    // A table of other air is refused, naming the key and the difference.
    std::fs::write(
        dir.path().join("warm.toml"),
        "[radiation]\nradiation_file = \"out/radiation.json\"\nsound_speed_m_per_s = 349\n",
    )
    .unwrap();
    let output = railnoise(&["radiation", "warm.toml", "--out", "warm"], dir.path());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("[radiation] radiation_file = \"out/radiation.json\": wheel radiation table: it was not computed for this wheel and air: it has sound_speed_m_per_s = 343, the scenario 349"),
        "{stderr}"
    );
    assert!(!dir.path().join("warm").exists());
    // A user's outline, and a bad one named by its key.
    let square = "y_mm,z_mm\n-50,0\n50,0\n50,100\n-50,100\n";
    std::fs::write(dir.path().join("square.csv"), square).unwrap();
    std::fs::write(
        dir.path().join("r.toml"),
        "[radiation]\nrail_outline_file = \"square.csv\"\n",
    )
    .unwrap();
    let output = railnoise(
        &["radiation", "r.toml", "--out", "sq", "--skip-wheel"],
        dir.path(),
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    std::fs::write(dir.path().join("bad.csv"), "y_m,z_m\n0,0\n1,x\n0,1\n").unwrap();
    std::fs::write(
        dir.path().join("b.toml"),
        "[radiation]\nrail_outline_file = \"bad.csv\"\n",
    )
    .unwrap();
    let output = railnoise(
        &["radiation", "b.toml", "--out", "bad", "--skip-wheel"],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(
            "in b.toml: [radiation] rail_outline_file = \"bad.csv\": radiating boundary: line 3"
        ),
        "{stderr}"
    );
    assert!(!dir.path().join("bad").exists());
}
