//! `railnoise noise` and `railnoise noise-sweep`: the files, their columns and the refusals.

mod common;

use std::path::Path;

use common::{railnoise, refused_by, scenarios};

fn ok(args: &[&str], dir: &Path) -> String {
    let output = railnoise(args, dir);
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// The rows of a CSV file, the header first.
fn rows(path: &Path) -> Vec<Vec<String>> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_path(path)
        .unwrap();
    reader
        .records()
        .map(|r| r.unwrap().iter().map(str::to_string).collect())
        .collect()
}

/// Every number of a table is finite (a level of no input is an empty cell, never NaN or inf).
fn all_finite(table: &[Vec<String>], from_column: usize) {
    for row in &table[1..] {
        for cell in &row[from_column..] {
            if let Ok(value) = cell.parse::<f64>() {
                assert!(value.is_finite(), "{row:?}");
            }
        }
    }
}

#[test]
fn noise_with_no_scenario_is_the_fig_20_case_and_writes_every_file() {
    let dir = tempfile::tempdir().unwrap();
    let stdout = ok(&["noise"], dir.path());
    assert!(stdout.contains("Fig. 20"), "{stdout}");
    let out = dir.path().join("out");
    let noise = rows(&out.join("noise.csv"));
    assert_eq!(
        noise[0][..10].join(","),
        "source,speed_kmh,load_kn,band_hz,wheel_axial_db,wheel_radial_db,rail_vertical_db,rail_lateral_db,sleeper_db,total_db"
    );
    // Two sources (the roughness, then the flat) × 24 bands 50 Hz–10 kHz.
    assert_eq!(noise.len(), 1 + 2 * 24);
    assert!(noise[1][0].starts_with("roughness"));
    assert_eq!(noise[25][0], "new-flat 2 mm / 86 mm");
    assert_eq!((&noise[1][3][..], &noise[24][3][..]), ("50", "10000"));
    all_finite(&noise, 1);
    let components = rows(&out.join("noise_components.csv"));
    assert_eq!(components.len(), noise.len());
    all_finite(&components, 1);
    // The flat's equivalent roughness is never filtered: it already holds the contact.
    let filter = components[0]
        .iter()
        .position(|c| c == "contact_filter_db")
        .unwrap();
    assert!(components[25..].iter().all(|r| r[filter] == "0"));
    assert!(components[1..25]
        .iter()
        .any(|r| r[filter].parse::<f64>().unwrap() < -10.0));
    let sensitivity = rows(&out.join("noise_sensitivity.csv"));
    assert_eq!(sensitivity.len(), 1 + 2 * 10);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("noise_summary.json")).unwrap())
            .unwrap();
    let flat = &summary["sources"][1];
    assert_eq!(flat["source"], "new-flat 2 mm / 86 mm");
    let lwa = flat["lwa_db"]["total"].as_f64().unwrap();
    assert!((100.0..140.0).contains(&lwa), "{lwa}");
    assert!(summary["inputs"]["contact_filter"]["defects"]
        .as_str()
        .unwrap()
        .starts_with("none"));
    for figure in ["noise_spectra", "noise_components"] {
        for ext in ["svg", "png"] {
            assert!(
                out.join(format!("{figure}.{ext}")).is_file(),
                "{figure}.{ext}"
            );
        }
    }
}

#[test]
fn noise_sweep_runs_every_source_load_and_speed_and_the_x0_input_beside() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenarios().join("noise-fig23.toml");
    let stdout = ok(
        &[
            "noise-sweep",
            scenario.to_str().unwrap(),
            "--speeds-kmh",
            "40,80",
            "--input",
            "x0",
        ],
        dir.path(),
    );
    assert!(stdout.contains("dB per decade of speed"), "{stdout}");
    let out = dir.path().join("out");
    let sweep = rows(&out.join("noise_sweep.csv"));
    assert_eq!(
        sweep[0][..7].join(","),
        "source,speed_kmh,load_kn,lwa_total_db,lwa_wheel_db,lwa_rail_db,lwa_sleeper_db"
    );
    // (roughness + flat) × 3 loads × 2 speeds, then the flat's x0 input × 3 × 2.
    assert_eq!(sweep.len(), 1 + 12 + 6);
    assert_eq!(sweep[13][0], "rounded-flat 2 mm / 121 mm, x0 input");
    all_finite(&sweep, 1);
    let slopes = rows(&out.join("noise_slopes.csv"));
    assert_eq!(slopes.len(), 1 + 3 * 3);
    for figure in ["noise_sweep", "noise_sweep_x0"] {
        assert!(out.join(format!("{figure}.png")).is_file());
    }
}

#[test]
fn bad_noise_keys_are_named_with_their_table() {
    let base = std::fs::read_to_string(scenarios().join("noise-fig20.toml")).unwrap();
    refused_by(
        "noise",
        &base.replace("contact_offset_mm = 10.0", "contact_offset_mm = 400.0"),
        &[],
        &["[track.lateral]", "contact_offset_mm", "400"],
    );
    refused_by(
        "noise",
        &base.replace("rail = \"en-iso-3095\"", "rail = \"smooth\""),
        &[],
        &["smooth", "en-iso-3095"],
    );
    refused_by(
        "noise",
        &format!("{base}\n[noise]\nloads_kn = [0.001]\n"),
        &[],
        &["[noise]", "loads_kn"],
    );
    refused_by(
        "noise",
        &base.replace(
            "rail = \"en-iso-3095\"",
            "rail = \"en-iso-3095\"\nrail_file = \"r.csv\"",
        ),
        &[("r.csv", "wavelength_mm,level_db\n10,0\n")],
        &["[roughness]", "rail_file"],
    );
}

#[test]
fn a_measured_roughness_file_replaces_the_table() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(scenarios().join("noise-fig20.toml")).unwrap();
    let scenario = base.replace(
        "rail = \"en-iso-3095\"",
        "rail_file = \"rail.csv\"\nname = \"roughness (measured rail)\"",
    );
    std::fs::write(dir.path().join("s.toml"), scenario).unwrap();
    let mut csv = String::from("wavelength_mm,level_db\n");
    for j in (-1..=30).rev() {
        csv.push_str(&format!("{},-5\n", 10f64.powf(f64::from(j) / 10.0)));
    }
    std::fs::write(dir.path().join("rail.csv"), csv).unwrap();
    ok(&["noise", "s.toml"], dir.path());
    let noise = rows(&dir.path().join("out/noise.csv"));
    assert_eq!(noise[1][0], "roughness (measured rail)");
}

#[test]
fn several_roughness_sources_run_side_by_side_with_distinct_names() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(scenarios().join("noise-fig20.toml")).unwrap();
    let two = base.replace(
        "[roughness]\nwheel = \"cast-iron-tread\"\nrail = \"en-iso-3095\"\n",
        "[[roughness]]\nname = \"roughness, cast iron\"\nwheel = \"cast-iron-tread\"\n\n\
         [[roughness]]\nname = \"roughness, disc brakes\"\nwheel = \"disc-brake\"\n",
    );
    assert_ne!(two, base);
    std::fs::write(dir.path().join("two.toml"), &two).unwrap();
    ok(&["noise", "two.toml"], dir.path());
    let sweep = rows(&dir.path().join("out/noise.csv"));
    assert_eq!(sweep.len(), 1 + 3 * 24);
    assert_eq!(sweep[1][0], "roughness, cast iron");
    assert_eq!(sweep[25][0], "roughness, disc brakes");
    refused_by(
        "noise",
        &two.replace("roughness, disc brakes", "roughness, cast iron"),
        &[],
        &["[[roughness]] 1 and 2", "name"],
    );
    refused_by(
        "noise",
        &two.replace(
            "wheel = \"disc-brake\"",
            "wheel = \"disc-brake\"\nspeed = 3",
        ),
        &[],
        &["unknown field `speed`"],
    );
}

#[test]
fn noise_writes_the_cnossos_emission_beside_and_cnossos_flat_adds_the_flat() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::read_to_string(scenarios().join("noise-fig20.toml")).unwrap();
    std::fs::write(
        dir.path().join("c.toml"),
        format!("{base}\n[cnossos]\naxles = 4\njoint_density_per_m = 0.02\n"),
    )
    .unwrap();
    ok(&["noise", "c.toml"], dir.path());
    let cnossos = rows(&dir.path().join("out/cnossos.csv"));
    assert_eq!(
        cnossos[0][..5].join(","),
        "band_hz,track_db,vehicle_db,impact_db,total_db"
    );
    assert_eq!(cnossos.len(), 1 + 24);
    all_finite(&cnossos, 0);
    // The joints' part is there and below the total.
    let impact: f64 = cnossos[12][3].parse().unwrap();
    let total: f64 = cnossos[12][4].parse().unwrap();
    assert!(impact < total, "{impact} {total}");

    let stdout = ok(&["cnossos-flat", "c.toml", "--out", "flat"], dir.path());
    assert!(stdout.contains("dB(A) with 1 flat(s)"), "{stdout}");
    let roughness = rows(&dir.path().join("flat/cnossos_flat_roughness.csv"));
    assert_eq!(
        roughness[0].join(","),
        "defect,speed_kmh,load_kn,wavelength_mm,req_db,impact_single_db"
    );
    // The directive's 32 wavelength bands, by their nominal labels.
    assert_eq!(roughness.len(), 1 + 32);
    assert_eq!(
        (&roughness[1][3][..], &roughness[32][3][..]),
        ("1000", "0.8")
    );
    let levels = rows(&dir.path().join("flat/cnossos_flat.csv"));
    assert_eq!(levels.len(), 1 + 24);
    for row in &levels[1..] {
        let [without, with]: [f64; 2] = [row[4].parse().unwrap(), row[6].parse().unwrap()];
        assert!(with > without, "{row:?}");
    }
}
