//! Markdown tables for the reports.

use crate::claim::{Claim, Status};

/// A table with a header row.
pub struct Table {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column titles.
    pub fn new(header: &[&str]) -> Self {
        Table {
            header: header.iter().map(|h| h.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// Appends a row.
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    /// The table as GitHub-flavoured markdown.
    pub fn render(&self) -> String {
        let line = |cells: &[String]| format!("| {} |\n", cells.join(" | "));
        let mut text = line(&self.header);
        text.push_str(&line(&vec!["---".to_string(); self.header.len()]));
        for row in &self.rows {
            text.push_str(&line(row));
        }
        text
    }
}

/// The verdict cell: "yes", or "**no**" with the declared explanation (a failing claim never
/// reaches the report: the report is not written).
fn verdict(claim: &Claim) -> String {
    match claim.status() {
        Status::Agrees => "yes".to_string(),
        Status::KnownDisagreement(why) => format!("**no** (known: {why})"),
        Status::Fails => "**no** (unexplained)".to_string(),
        Status::StaleDisagreement(_) => "yes (a disagreement is declared)".to_string(),
    }
}

/// Claims as a table: id, source and statement, what railnoise computes, the tolerance and
/// why, and the verdict.
pub fn claims_table(claims: &[Claim]) -> String {
    let mut table = Table::new(&["claim", "paper", "railnoise", "tolerance", "agrees"]);
    for c in claims {
        table.row(vec![
            format!("`{}`", c.id),
            format!("{} ({})", c.statement, c.source),
            c.computed.clone(),
            format!("{}: {}", c.criterion.describe(c.unit), c.why),
            verdict(c),
        ]);
    }
    table.render()
}
