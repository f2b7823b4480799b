//! Helpers of the command-line tests.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The shipped reference scenario.
pub const REFERENCE: &str = include_str!("../../../../scenarios/reference.toml");

/// Runs the binary in `dir`.
pub fn railnoise(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railnoise"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("runs")
}

/// The repository's `scenarios/` folder.
pub fn scenarios() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
}

/// Runs a bad scenario: exit code 1, the message names what is wrong, and nothing is written.
pub fn refused(scenario: &str, extra_files: &[(&str, &str)], expected: &[&str]) {
    refused_by("run", scenario, extra_files, expected);
}

/// As [`refused`], for any command that takes a scenario and `--out`.
pub fn refused_by(command: &str, scenario: &str, extra_files: &[(&str, &str)], expected: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("bad.toml"), scenario).unwrap();
    for (name, contents) in extra_files {
        std::fs::write(dir.path().join(name), contents).unwrap();
    }
    let output = railnoise(&[command, "bad.toml", "--out", "out"], dir.path());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{command}: stderr: {stderr}");
    for fragment in expected {
        assert!(
            stderr.contains(fragment),
            "expected {fragment:?} in: {stderr}"
        );
    }
    assert!(
        !dir.path().join("out").exists(),
        "outputs were written for a refused scenario"
    );
}

pub fn replaced(from: &str, to: &str) -> String {
    assert!(REFERENCE.contains(from), "{from}");
    REFERENCE.replace(from, to)
}

/// Every path under `root` with its contents (`None` for a directory).
pub fn listing(root: &Path) -> BTreeMap<PathBuf, Option<Vec<u8>>> {
    let mut found = BTreeMap::new();
    let mut pending = vec![root.to_path_buf()];
    while let Some(dir) = pending.pop() {
        for entry in fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let relative = path.strip_prefix(root).unwrap().to_path_buf();
            if path.is_dir() {
                found.insert(relative, None);
                pending.push(path);
            } else {
                found.insert(relative, Some(fs::read(&path).unwrap()));
            }
        }
    }
    found
}
