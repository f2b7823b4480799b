//! Tests of scenario files: parsing, the cases they build and their refusals.

use super::*;

fn no_files(_: &str) -> std::result::Result<String, String> {
    Err("no files here".to_string())
}

#[test]
fn the_reference_scenario_builds_the_paper_case() {
    let cases = Scenario::reference().cases(&no_files).unwrap();
    assert_eq!(cases.len(), 1);
    let case = &cases[0];
    assert_eq!(case.label, "rounded-flat 2 mm / 121 mm");
    assert!((case.speed.unwrap() - 80.0 / 3.6).abs() < 1e-12);
    assert_eq!(case.system.static_load, 100e3);
    assert_eq!(case.system.contact.hertz().unwrap().constant, 93.7e9);
}

#[test]
fn unknown_keys_are_named() {
    let text = REFERENCE_SCENARIO.replace("depth_mm = 2.0", "depht_mm = 2.0");
    let err = Scenario::from_toml(&text).unwrap_err().to_string();
    assert!(err.contains("depht_mm"), "{err}");
}

#[test]
fn bad_values_name_their_table() {
    let text = REFERENCE_SCENARIO.replace("depth_mm = 2.0", "depth_mm = -2.0");
    let err = Scenario::from_toml(&text)
        .unwrap()
        .cases(&no_files)
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("[[defect]] 1 (rounded-flat): depth_mm = -2 mm"),
        "{err}"
    );
}

#[test]
fn type_errors_in_tagged_tables_name_the_key() {
    let cases = [
        (
            "[track]\nmodel = \"table-1\"\nbeam = 3\n",
            "[track]: beam = 3: ",
        ),
        (
            "[wheel]\nmodel = \"chain\"\nradius_m = 0.46\nmasses_kg = 600.0\n",
            "[wheel]: masses_kg = 600.0: invalid type",
        ),
        (
            "[[defect]]\nkind = \"rail-dip\"\ndepth_mm = \"x\"\n",
            "[[defect]] 1: depth_mm = \"x\": invalid type",
        ),
    ];
    for (text, expected) in cases {
        let err = Scenario::from_toml(text).unwrap_err().to_string();
        assert!(err.starts_with(expected), "{text}: {err}");
    }
    // Errors the parser places itself keep its line and column.
    let err = Scenario::from_toml("speed_kmh = \"fast\"\n")
        .unwrap_err()
        .to_string();
    assert!(err.contains("line 1, column 13"), "{err}");
}

fn reference_with(from: &str, to: &str) -> Scenario {
    assert!(REFERENCE_SCENARIO.contains(from), "{from}");
    Scenario::from_toml(&REFERENCE_SCENARIO.replace(from, to)).unwrap()
}

#[test]
fn every_shipped_scenario_round_trips() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios");
    let mut count = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let text = std::fs::read_to_string(&path).unwrap();
            let scenario = Scenario::from_toml(&text).unwrap();
            let written = toml::to_string(&scenario).unwrap();
            let again = Scenario::from_toml(&written)
                .unwrap_or_else(|e| panic!("{}: {e}\n{written}", path.display()));
            assert_eq!(again, scenario, "{}", path.display());
            count += 1;
        }
    }
    assert!(count >= 10, "{count} scenarios");
}

#[test]
fn a_key_of_another_kind_is_refused_by_name() {
    let text = "[[defect]]\nkind = \"profile\"\nfile = \"p.csv\"\nlength_mm = 10.0\n";
    let err = Scenario::from_toml(text).unwrap_err().to_string();
    assert!(err.contains("unknown field `length_mm`"), "{err}");
    assert!(err.contains("`file`"), "{err}");
    let text = "[wheel]\nmodel = \"two-mass\"\nradius_m = 0.46\nmasses_kg = [1.0]\n";
    let err = Scenario::from_toml(text).unwrap_err().to_string();
    assert!(err.contains("unknown field `masses_kg`"), "{err}");
    let text = "[track]\nmodel = \"wu-thompson-2002\"\npad_loss_factor = 0.2\n";
    let err = Scenario::from_toml(text).unwrap_err().to_string();
    assert!(err.contains("unknown field `pad_loss_factor`"), "{err}");
}

#[test]
fn an_unknown_kind_lists_the_known_ones() {
    let err = Scenario::from_toml("[[defect]]\nkind = \"flat\"\n")
        .unwrap_err()
        .to_string();
    for kind in ["new-flat", "rounded-flat", "rail-dip", "profile"] {
        assert!(err.contains(kind), "{err}");
    }
    let err = Scenario::from_toml("[wheel]\nmodel = \"one-mass\"\nradius_m = 0.46\n")
        .unwrap_err()
        .to_string();
    assert!(err.contains("two-mass") && err.contains("chain"), "{err}");
}

#[test]
fn required_keys_of_a_kind_are_named() {
    let text = "[[defect]]\nkind = \"rounded-flat\"\ndepth_mm = 1.0\n";
    let err = Scenario::from_toml(text).unwrap_err().to_string();
    assert!(err.contains("missing field `length_mm`"), "{err}");
    let text = "[wheel]\nmodel = \"chain\"\nradius_m = 0.46\nmasses_kg = [1.0]\n";
    let err = Scenario::from_toml(text).unwrap_err().to_string();
    assert!(
        err.contains("missing field `stiffnesses_gn_per_m`"),
        "{err}"
    );
}

#[test]
fn revolutions_is_a_count_or_until_periodic() {
    for (value, expected) in [
        ("3", RevolutionsSpec::Count(3)),
        (
            "\"until-periodic\"",
            RevolutionsSpec::Named(UntilPeriodic::UntilPeriodic),
        ),
    ] {
        let s = Scenario::from_toml(&format!("[simulation]\nrevolutions = {value}\n")).unwrap();
        assert_eq!(s.simulation.revolutions, Some(expected));
    }
    let err = Scenario::from_toml("[simulation]\nrevolutions = \"forever\"\n")
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("a positive integer or \"until-periodic\""),
        "{err}"
    );
}

#[test]
fn tables_are_required_only_where_used() {
    let track_only = Scenario::from_toml("[track]\nmodel = \"table-1\"\n").unwrap();
    assert!(track_only.track().is_ok());
    let err = track_only.cases(&no_files).unwrap_err();
    assert!(
        matches!(err.root(), Error::MissingTable { table, .. } if table == "[[defect]]"),
        "{err}"
    );
    let no_wheel = Scenario {
        wheel: None,
        ..Scenario::reference()
    };
    let err = no_wheel.cases(&no_files).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the scenario has no [wheel], which a run needs"
    );
}

#[test]
fn implausible_values_are_refused_unless_allowed() {
    let radius = reference_with("radius_m = 0.46", "radius_m = 460");
    let err = radius.cases(&no_files).unwrap_err();
    assert!(
        matches!(
            err.root(),
            Error::Implausible { key, value, hint: Some(hint), .. }
                if key == "radius_m" && *value == 460.0 && (hint - 0.46).abs() < 1e-12
        ),
        "{err}"
    );
    assert!(
        err.to_string()
            .starts_with("[wheel]: radius_m = 460 m is outside 0.2–0.8 m; did you mean 0.46 m?"),
        "{err}"
    );
    let shallow = reference_with("depth_mm = 2.0", "depth_mm = 0.002");
    let err = shallow.cases(&no_files).unwrap_err();
    assert!(
        matches!(err.root(), Error::Implausible { key, .. } if key == "depth_mm"),
        "{err}"
    );
    let mut allowed = shallow.clone();
    allowed.simulation.allow_out_of_range = true;
    let cases = allowed.cases(&no_files).unwrap();
    assert_eq!(cases[0].warnings.len(), 1, "{:?}", cases[0].warnings);
    assert!(cases[0].warnings[0].contains("depth_mm = 0.002 mm is outside"));
}

#[test]
fn a_value_the_model_cannot_take_is_refused_even_when_allowed() {
    let mut negative = reference_with("depth_mm = 2.0", "depth_mm = -2.0");
    negative.simulation.allow_out_of_range = true;
    let err = negative.cases(&no_files).unwrap_err();
    assert!(
        matches!(
            err.root(),
            Error::OutOfRange { parameter, value, unit, .. }
                if parameter == "depth_mm" && *value == -2.0 && unit.symbol == "mm"
        ),
        "{err}"
    );
}

#[test]
fn library_limits_are_shown_in_the_keys_unit() {
    let deep = reference_with("depth_mm = 2.0", "depth_mm = 5.0");
    let err = deep.cases(&no_files).unwrap_err();
    assert!(
        err.to_string().starts_with(
            "[[defect]] 1 (rounded-flat): depth_mm = 5 mm: must be <= l²/8r = 3.9785 mm"
        ),
        "{err}"
    );
}

#[test]
fn a_flat_shorter_than_the_contact_patch_is_warned_of() {
    // A new flat 0.05 mm deep is 13.6 mm long; under 250 kN the patch is 16.9 mm long.
    let text = REFERENCE_SCENARIO
        .replace("static_load_kn = 100.0", "static_load_kn = 250.0")
        .replace(
            "kind = \"rounded-flat\"\ndepth_mm = 2.0\nlength_mm = 121.0",
            "kind = \"new-flat\"\ndepth_mm = 0.05",
        );
    let short = Scenario::from_toml(&text).unwrap();
    let cases = short.cases(&no_files).unwrap();
    assert_eq!(cases[0].warnings.len(), 1, "{:?}", cases[0].warnings);
    assert!(
        cases[0].warnings[0].ends_with(
            "the flat new-flat 0.05 mm / 13.6 mm is shorter than the 16.9 mm \
                            Hertz contact patch at the static load; a point contact overstates \
                            its effect"
        ),
        "{}",
        cases[0].warnings[0]
    );
    assert!(Scenario::reference().cases(&no_files).unwrap()[0]
        .warnings
        .is_empty());
}

/// The reference scenario with `extra` defects appended.
fn with_defects(extra: &str) -> String {
    format!("{REFERENCE_SCENARIO}\n{extra}")
}

#[test]
fn a_long_name_is_refused_with_its_index_and_length() {
    let long = "x".repeat(MAX_NAME_CHARS + 1);
    let text = with_defects(&format!(
        "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nname = \"{long}\"\n"
    ));
    let err = Scenario::from_toml(&text).unwrap_err();
    assert_eq!(
        err,
        Error::NameTooLong {
            defect: 2,
            also: None,
            length: 201,
            limit: 200
        }
    );
    assert!(
        err.to_string().starts_with("[[defect]] 2: name is 201"),
        "{err}"
    );
    let fits = "y".repeat(MAX_NAME_CHARS);
    let text = REFERENCE_SCENARIO.replace(
        "depth_mm = 2.0",
        &format!("name = \"{fits}\"\ndepth_mm = 2.0"),
    );
    assert!(Scenario::from_toml(&text).is_ok());
}

#[test]
fn too_many_defects_are_refused_after_parsing() {
    let one = "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\n";
    let err = Scenario::from_toml(&one.repeat(MAX_DEFECTS + 1)).unwrap_err();
    assert!(
        matches!(&err, Error::TooManyEntries { table, count: 1001, limit: 1000 } if table == "[[defect]]"),
        "{err}"
    );
    let also = "[[defect.also]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nposition_mm = 1.0\n";
    let err = Scenario::from_toml(&with_defects(&also.repeat(MAX_ALSO + 1))).unwrap_err();
    assert!(
        matches!(
            &err,
            Error::TooManyEntries {
                count: 101,
                limit: 100,
                ..
            }
        ),
        "{err}"
    );
    assert!(err.to_string().contains("[[defect]] 1"), "{err}");
}

#[test]
fn two_cases_with_one_label_are_refused() {
    let named = "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nname = \"A\"\n";
    let text = format!("{}{named}{named}", with_defects(""));
    let err = Scenario::from_toml(&text)
        .unwrap()
        .cases(&no_files)
        .unwrap_err();
    assert_eq!(
        err,
        Error::DuplicateLabel {
            first: 2,
            second: 3,
            label: "A".to_string()
        }
    );
    let unnamed = "[[defect]]\nkind = \"new-flat\"\ndepth_mm = 1.0\n";
    let text = format!("{}{unnamed}{unnamed}", with_defects(""));
    let err = Scenario::from_toml(&text)
        .unwrap()
        .cases(&no_files)
        .unwrap_err();
    assert!(
        err.to_string().contains("give each a distinct `name`"),
        "{err}"
    );
}

#[test]
fn a_measured_profile_is_checked_against_the_defect_ranges() {
    let text = REFERENCE_SCENARIO.replace(
        "kind = \"rounded-flat\"\ndepth_mm = 2.0\nlength_mm = 121.0",
        "kind = \"profile\"\nfile = \"p.csv\"",
    );
    let bump = |_: &str| -> std::result::Result<String, String> {
        Ok("position_mm,depth_mm\n0,0\n50,-1000000\n100,0\n".to_string())
    };
    let scenario = Scenario::from_toml(&text).unwrap();
    let err = scenario.cases(&bump).unwrap_err();
    assert!(
        matches!(err.root(), Error::Implausible { key, value, .. } if key == "depth_mm" && *value == 1e6),
        "{err}"
    );
    assert!(
        err.to_string()
            .contains("profile p.csv (its largest |depth|)"),
        "{err}"
    );
    let mut allowed = scenario.clone();
    allowed.simulation.allow_out_of_range = true;
    let cases = allowed.cases(&bump).unwrap();
    assert!(
        cases[0]
            .warnings
            .iter()
            .any(|w| w.starts_with("profile p.csv: ")),
        "{:?}",
        cases[0].warnings
    );
    let short = |_: &str| -> std::result::Result<String, String> {
        Ok("position_mm,depth_mm\n0,0\n0.25,0.5\n0.5,0\n".to_string())
    };
    let err = scenario.cases(&short).unwrap_err();
    assert!(
        matches!(err.root(), Error::Implausible { key, .. } if key == "length_mm"),
        "{err}"
    );
    let good = |_: &str| -> std::result::Result<String, String> {
        Ok("position_mm,depth_mm\n0,0\n50,1\n100,0\n".to_string())
    };
    assert!(scenario.cases(&good).is_ok());
}

#[test]
fn overlapping_defects_carry_their_positions() {
    let text = format!(
            "{REFERENCE_SCENARIO}\n[[defect.also]]\nkind = \"new-flat\"\ndepth_mm = 1.0\nposition_mm = 50.0\n"
        );
    let err = Scenario::from_toml(&text)
        .unwrap()
        .cases(&no_files)
        .unwrap_err();
    assert!(
        matches!(
            err.root(),
            Error::Overlap { first_end, second_start, .. }
                if (first_end - 0.121).abs() < 1e-9 && (second_start - 0.05).abs() < 1e-9
        ),
        "{err}"
    );
}

#[test]
fn several_roughness_tables_round_trip() {
    let text = "[[roughness]]\nname = \"a\"\nwheel = \"composite\"\n\n\
                [[roughness]]\nname = \"b\"\nrail = \"average-network\"\n";
    let scenario = Scenario::from_toml(text).unwrap();
    assert_eq!(scenario.roughness.0.len(), 2);
    let written = toml::to_string(&scenario).unwrap();
    assert_eq!(
        Scenario::from_toml(&written).unwrap(),
        scenario,
        "{written}"
    );
    let one = Scenario::from_toml("[roughness]\nwheel = \"disc-brake\"\n").unwrap();
    let written = toml::to_string(&one).unwrap();
    assert!(written.contains("[roughness]"), "{written}");
    assert_eq!(Scenario::from_toml(&written).unwrap(), one);
}
