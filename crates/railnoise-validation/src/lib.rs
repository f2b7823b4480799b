//! The comparison of railnoise with Wu & Thompson (2002), built on one table of claims.
//!
//! Every statement of the paper that railnoise is checked against is a [`Claim`]: its id,
//! the paper's statement and source, the computed value, the tolerance and why, and whether
//! it agrees or is a declared known disagreement. [`generate`] computes every claim and renders
//! the same claims into `docs/validation.md` with its figures, and `docs/wheel-modes.md`; the
//! crate's tests assert the claims and that the committed documents are what [`generate`]
//! produces now. `cargo run --release -p railnoise-validation -- --out docs` regenerates them.

pub mod claim;
mod impact;
mod impact_runs;
pub mod markdown;
mod noise;
mod radiation;
pub mod report;
mod spectra;
mod track;
mod wheel_modes;

pub use claim::{Claim, Criterion, Status};
pub use report::{generate, Report};

/// A section of `validation.md`: its text, its figures and the claims it checks.
#[derive(Debug, Default)]
pub struct Section {
    /// Markdown text, the claims' tables included.
    pub text: String,
    /// Figures: file name under `validation/` and SVG contents.
    pub figures: Vec<(String, String)>,
    /// The claims checked in the section, in the order of its tables.
    pub claims: Vec<Claim>,
}

impl Section {
    /// An empty section headed by `heading` (markdown, without the trailing blank line).
    pub fn new(heading: &str) -> Self {
        Section {
            text: format!("{heading}\n\n"),
            ..Section::default()
        }
    }

    /// Appends markdown text.
    pub fn push(&mut self, text: &str) {
        self.text.push_str(text);
    }

    /// Appends the claims' table and keeps the claims.
    pub fn claims(&mut self, claims: Vec<Claim>) {
        self.text.push_str(&markdown::claims_table(&claims));
        self.claims.extend(claims);
    }

    /// Adds a figure under `validation/`.
    pub fn figure(&mut self, name: &str, svg: String) {
        self.figures.push((name.to_string(), svg));
    }
}
