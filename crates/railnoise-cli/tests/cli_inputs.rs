//! Inputs that once gave a wrong message, an `inf` in an output or unbounded work: each is now
//! refused at the input with exit code 1, a message that names the file, the table and the key
//! as written, and nothing written.

mod common;

use common::{refused, refused_by, replaced, REFERENCE};

/// `[simulation] allow_out_of_range = true` added to a scenario.
fn allowed(scenario: &str) -> String {
    format!("{scenario}\n[simulation]\nallow_out_of_range = true\n")
}

/// A scenario with the reference case and `[modal_wheel]` keys.
fn with_modal_wheel(keys: &str) -> String {
    format!("{REFERENCE}\n[modal_wheel]\n{keys}\n")
}

/// A modes file of one mode with the given contact shape.
fn modes_file(radial: f64) -> String {
    format!(
        r#"{{"contact_point_m": [0.46, 0.0], "frequency_limit_hz": 6000.0, "wheel_mass_kg": 300.0,
  "modes": [{{"order": 2, "natural_frequency_hz": 400.0, "loss_factor": 1e-4,
    "family": "axial", "nodal_circles": 0,
    "contact_shape": {{"radial": {radial:e}, "axial": 0.1, "circumferential": 0.0}}}}]}}"#
    )
}

#[test]
fn a_huge_speed_let_through_by_allow_out_of_range_names_speed_kmh() {
    let scenario = allowed(&replaced("speed_kmh = 80.0", "speed_kmh = 1e308"));
    refused(
        &scenario,
        &[],
        &["in bad.toml: speed_kmh = 1e308 km/h: must be 1e-6 km/h to 500000000 km/h"],
    );
}

#[test]
fn a_modulus_that_overflows_in_si_is_shown_as_written() {
    let scenario = allowed(&replaced(
        "model = \"wu-thompson-2002\"",
        "model = \"table-1\"\nrail_youngs_modulus_gpa = 1e308",
    ));
    refused_by(
        "track",
        &scenario,
        &[],
        &["in bad.toml: [track]: rail_youngs_modulus_gpa = 1e308 GPa: must be"],
    );
}

#[test]
fn a_speed_far_beyond_any_train_still_runs_when_allowed() {
    // 5e8 km/h turns the wheel in 21 ns, less than one automatic step: the revolution gets
    // its minimum of 64 steps instead of an error about a zero time step.
    let dir = tempfile::tempdir().unwrap();
    let scenario = allowed(&replaced("speed_kmh = 80.0", "speed_kmh = 5e8"));
    std::fs::write(dir.path().join("fast.toml"), scenario).unwrap();
    let output = common::railnoise(&["run", "fast.toml"], dir.path());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stderr}");
    let summary = std::fs::read_to_string(dir.path().join("out/summary.json")).unwrap();
    assert!(summary.contains("\"steps\": 64"), "{summary}");
}

#[test]
fn type_errors_inside_tagged_tables_name_their_key() {
    let track = |keys: &str| replaced("model = \"wu-thompson-2002\"", keys);
    let cases = [
        (
            track("model = \"table-1\"\nbeam = 3"),
            "in bad.toml: [track]: beam = 3: invalid type",
        ),
        (
            track("model = \"table-1\"\nfit_band_hz = 3"),
            "in bad.toml: [track]: fit_band_hz = 3: invalid type: integer `3`, expected an array",
        ),
        (
            replaced("length_mm = 121.0", "length_mm = \"long\""),
            "in bad.toml: [[defect]] 1: length_mm = \"long\": invalid type: string \"long\"",
        ),
        (
            replaced("radius_m = 0.46", "radius_m = [0.46]"),
            "in bad.toml: [wheel]: radius_m = [0.46]: invalid type",
        ),
        (
            format!("{REFERENCE}\n[[defect.also]]\nkind = \"new-flat\"\ndepth_mm = true\n"),
            "in bad.toml: [[defect]] 1: [[defect.also]] 1: depth_mm = true: invalid type",
        ),
    ];
    for (scenario, expected) in cases {
        refused(&scenario, &[], &[expected]);
    }
}

#[test]
fn a_wheel_radius_is_named_as_written_by_every_command() {
    let scenario = replaced("radius_m = 0.46", "radius_m = -1");
    for command in ["run", "wheel", "wheel-modes", "hybrid-check"] {
        refused_by(
            command,
            &scenario,
            &[],
            &["in bad.toml: [wheel]: radius_m = -1 m: must be finite and > 0 m"],
        );
    }
}

#[test]
fn a_modes_file_with_an_absurd_shape_is_refused_before_any_receptance() {
    let scenario = with_modal_wheel("modes_file = \"modes.json\"");
    let modes = modes_file(1e200);
    for command in ["wheel", "wheel-modes"] {
        refused_by(
            command,
            &scenario,
            &[("modes.json", &modes)],
            &[
                "in bad.toml: [modal_wheel]: modes.json: ",
                "mode 0: a shape value of 1e200 1/√kg is not a mass-normalised mode",
            ],
        );
    }
}

#[test]
fn a_plausible_modes_file_is_read() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = with_modal_wheel("modes_file = \"modes.json\"");
    std::fs::write(dir.path().join("m.toml"), scenario).unwrap();
    std::fs::write(dir.path().join("modes.json"), modes_file(0.2)).unwrap();
    let output = common::railnoise(&["wheel-modes", "m.toml"], dir.path());
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

#[cfg(unix)]
#[test]
fn a_modes_file_that_is_not_a_regular_file_is_refused_without_blocking() {
    for (name, target) in [("fifo", None), ("zero", Some("/dev/zero"))] {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(name);
        match target {
            Some(device) => std::os::unix::fs::symlink(device, &path).unwrap(),
            None => {
                let made = std::process::Command::new("mkfifo").arg(&path).status();
                if !made.is_ok_and(|s| s.success()) {
                    continue;
                }
            }
        }
        let scenario = with_modal_wheel(&format!("modes_file = \"{name}\""));
        std::fs::write(dir.path().join("bad.toml"), scenario).unwrap();
        let output = common::railnoise(&["wheel-modes", "bad.toml"], dir.path());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        assert!(
            stderr.contains("(named by `modes_file`): not a regular file"),
            "{stderr}"
        );
    }
}

#[test]
fn finite_element_work_is_bounded_before_the_solve() {
    let cases = [
        // A 2 µm web meshed with 10 mm elements: slivers, which gave 0 Hz modes.
        (
            "section = \"outline\"\noutline_mm = [[100.0, 0.0], [460.0, 0.0], [460.0, 0.002], [100.0, 0.002]]\ncontact_point_mm = [460.0, 0.001]",
            "[modal_wheel]: element_size_mm = 10 mm: must be small enough to follow the outline",
        ),
        // 1 mm elements: 43 000 elements, many minutes of solving.
        (
            "element_size_mm = 1.0",
            "[modal_wheel]: element_size_mm = 1 mm: must be large enough for at most max_elements = 5000 elements",
        ),
        // A mistyped order ran for ever.
        ("max_order = 4000000000", "[modal_wheel]: max_order = 4e9: must be <= 100"),
        ("max_elements = 0", "[modal_wheel]: max_elements = 0: must be 1 to 200000"),
    ];
    for (keys, expected) in cases {
        refused_by("wheel-modes", &with_modal_wheel(keys), &[], &[expected]);
    }
    // A 5 m wheel (let through by allow_out_of_range) at 3 mm elements.
    let huge = allowed(&with_modal_wheel(
        "tread_radius_mm = 2500.0\nelement_size_mm = 3.0",
    ));
    refused_by("wheel-modes", &huge, &[], &["max_elements = 5000"]);
}

#[test]
fn a_new_flat_too_short_to_have_a_spectrum_is_refused() {
    // 3 µm long: 2.4e-12 m deep; its geometric spectrum underflowed, so every x0_db cell was
    // empty beside force levels of numerical noise.
    let scenario = allowed(
        &replaced("kind = \"rounded-flat\"", "kind = \"new-flat\"")
            .replace("depth_mm = 2.0\n", "")
            .replace("length_mm = 121.0", "length_mm = 0.003"),
    );
    refused(
        &scenario,
        &[],
        &["[[defect]] 1 (new-flat): the depth l²/8r implied by length_mm = 0.003 = 2.44565217391e-9 mm: must be 5e-8 mm"],
    );
}
