//! The claims table and the committed documents.
//!
//! Both tests share one generation of the report (about a minute on two cores).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use railnoise_validation::report::REGENERATE;
use railnoise_validation::{generate, Report};

fn report() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| generate().expect("the report is computed"))
}

/// The workspace's `docs/`.
fn docs() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs")
}

#[test]
fn every_claim_agrees_or_is_a_declared_known_disagreement() {
    let report = report();
    assert!(!report.claims.is_empty());
    if let Err(failures) = report.check() {
        panic!("{failures:#}");
    }
}

#[test]
fn claim_ids_are_unique() {
    let mut ids: Vec<&str> = report().claims.iter().map(|c| c.id).collect();
    ids.sort_unstable();
    let count = ids.len();
    ids.dedup();
    assert_eq!(ids.len(), count, "duplicate claim ids");
}

#[test]
fn committed_documents_and_figures_are_fresh() {
    let report = report();
    let fresh = tempfile::tempdir().unwrap();
    report.write(fresh.path()).unwrap();
    let mut stale = Vec::new();
    for (name, contents) in &report.files {
        match std::fs::read(docs().join(name)) {
            Ok(committed) if committed == *contents => {}
            Ok(_) => stale.push(format!("{} differs", name.display())),
            Err(e) => stale.push(format!("{} cannot be read: {e}", name.display())),
        }
    }
    // A figure that the report no longer makes must not linger in docs/validation/.
    let made: Vec<PathBuf> = report.files.iter().map(|(n, _)| n.clone()).collect();
    for entry in std::fs::read_dir(docs().join("validation")).unwrap() {
        let name = Path::new("validation").join(entry.unwrap().file_name());
        if !made.contains(&name) {
            stale.push(format!("{} is no longer generated", name.display()));
        }
    }
    assert!(
        stale.is_empty(),
        "docs/ is not what the code produces now:\n  {}\nregenerate with `{REGENERATE}`",
        stale.join("\n  ")
    );
}
