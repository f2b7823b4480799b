//! The workspace's `rust-version` is the real minimum: the newest `rust-version` that any
//! locked dependency built for this host declares (`cargo metadata`).

use std::process::Command;

/// A `rust-version` as numbers: "1.88" → [1, 88, 0].
fn version(text: &str) -> [u64; 3] {
    let mut parts = text
        .split('.')
        .map(|p| p.parse::<u64>().expect("a version number"));
    [0; 3].map(|_| parts.next().unwrap_or(0))
}

#[test]
fn rust_version_is_the_newest_that_a_locked_dependency_needs() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let rustc = Command::new("rustc")
        .arg("-vV")
        .output()
        .expect("rustc runs");
    let host = String::from_utf8_lossy(&rustc.stdout)
        .lines()
        .find_map(|l| l.strip_prefix("host: ").map(str::to_string))
        .expect("rustc names its host");
    let output = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--locked", "--offline"])
        .args(["--filter-platform", &host])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let metadata: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let members: Vec<&str> = metadata["workspace_members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap())
        .collect();
    let resolved: Vec<&str> = metadata["resolve"]["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["id"].as_str().unwrap())
        .collect();
    let mut needed = ([0; 3], String::new());
    let mut declared = None;
    for package in metadata["packages"].as_array().unwrap() {
        let id = package["id"].as_str().unwrap();
        let Some(rust_version) = package["rust_version"].as_str() else {
            continue;
        };
        if members.contains(&id) {
            declared = Some(version(rust_version));
        } else if resolved.contains(&id) && version(rust_version) > needed.0 {
            needed = (
                version(rust_version),
                package["name"].as_str().unwrap().to_string(),
            );
        }
    }
    assert_eq!(
        declared,
        Some(needed.0),
        "the workspace declares {declared:?}; {} needs {:?}",
        needed.1,
        needed.0
    );
}
