//! The claims of the paper and how each is judged.
//!
//! A [`Claim`] pairs what the paper states with what railnoise computes and the criterion that
//! decides whether they agree. The criterion's numbers are the only copy of the tolerance: the
//! verdict, the report's "tolerance" column and the tests all read them from here.

use std::fmt::Write;

/// How a computed value is compared with the paper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Criterion {
    /// |value − target| ≤ tolerance.
    Near {
        /// The paper's value.
        target: f64,
        /// Largest accepted difference, in the value's unit.
        tolerance: f64,
    },
    /// |value / target − 1| ≤ tolerance.
    Relative {
        /// The paper's value.
        target: f64,
        /// Largest accepted relative difference (0.02 = 2 %).
        tolerance: f64,
    },
    /// value = target exactly (counts).
    Equals(f64),
    /// value ≤ limit.
    AtMost(f64),
    /// value ≥ limit.
    AtLeast(f64),
    /// value > limit.
    Above(f64),
    /// value < limit.
    Below(f64),
    /// low < value ≤ high.
    Between {
        /// Exclusive lower end.
        low: f64,
        /// Inclusive upper end.
        high: f64,
    },
    /// low ≤ value ≤ high.
    Interval {
        /// Inclusive lower end.
        low: f64,
        /// Inclusive upper end.
        high: f64,
    },
    /// A qualitative statement that holds or not (the value is 1 or 0).
    Holds,
}

impl Criterion {
    /// Whether `value` meets the criterion (a NaN never does).
    pub fn accepts(self, value: f64) -> bool {
        match self {
            Criterion::Near { target, tolerance } => (value - target).abs() <= tolerance,
            Criterion::Relative { target, tolerance } => (value / target - 1.0).abs() <= tolerance,
            Criterion::Equals(target) => value == target,
            Criterion::AtMost(limit) => value <= limit,
            Criterion::AtLeast(limit) => value >= limit,
            Criterion::Above(limit) => value > limit,
            Criterion::Below(limit) => value < limit,
            Criterion::Between { low, high } => value > low && value <= high,
            Criterion::Interval { low, high } => value >= low && value <= high,
            Criterion::Holds => value == 1.0,
        }
    }

    /// The criterion in words, with `unit` after its numbers.
    pub fn describe(self, unit: &str) -> String {
        let u = |v: f64| format!("{}{}", number(v), unit);
        match self {
            Criterion::Near { target, tolerance } => format!("{} ± {}", u(target), u(tolerance)),
            Criterion::Relative { target, tolerance } => {
                format!("{} ± {} %", u(target), number(100.0 * tolerance))
            }
            Criterion::Equals(target) => format!("= {}", u(target)),
            Criterion::AtMost(limit) => format!("≤ {}", u(limit)),
            Criterion::AtLeast(limit) => format!("≥ {}", u(limit)),
            Criterion::Above(limit) => format!("> {}", u(limit)),
            Criterion::Below(limit) => format!("< {}", u(limit)),
            Criterion::Between { low, high } => format!("> {} and ≤ {}", u(low), u(high)),
            Criterion::Interval { low, high } => format!("{} to {}", u(low), u(high)),
            Criterion::Holds => "holds".to_string(),
        }
    }
}

/// A number as short as it can be written without losing its digits.
fn number(value: f64) -> String {
    let text = format!("{value}");
    if text.len() > 8 || (value != 0.0 && value.abs() < 1e-3) {
        format!("{value:.1e}")
    } else {
        text
    }
}

/// What the tests and the report say of a claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The computed value meets the criterion.
    Agrees,
    /// It does not, as declared, for the reason given.
    KnownDisagreement(&'static str),
    /// It does not and nothing explains why: a failure.
    Fails,
    /// A disagreement is declared but the value now meets the criterion: the explanation is
    /// stale, a failure too.
    StaleDisagreement(&'static str),
}

/// One statement of the paper (or of a standard it relies on) checked against railnoise.
#[derive(Debug, Clone, PartialEq)]
pub struct Claim {
    /// Stable identifier, `<section>-<name>`, e.g. `1.2-two-mass-trough`.
    pub id: &'static str,
    /// Where the statement is: paper section, figure, equation or standard.
    pub source: &'static str,
    /// The statement, with the number it quotes.
    pub statement: String,
    /// What railnoise computes, as shown in the report.
    pub computed: String,
    /// The value the criterion judges (1 or 0 for [`Criterion::Holds`]).
    pub value: f64,
    /// How the value is judged.
    pub criterion: Criterion,
    /// Unit of the criterion's numbers, with its leading space (" Hz"), or "".
    pub unit: &'static str,
    /// Why the tolerance is what it is.
    pub why: &'static str,
    /// A declared disagreement and its explanation, when the paper is not reproduced.
    pub known_disagreement: Option<&'static str>,
}

impl Claim {
    /// A claim judged by `criterion` on `value`, with nothing declared.
    pub fn new(id: &'static str, source: &'static str, statement: impl Into<String>) -> Self {
        Claim {
            id,
            source,
            statement: statement.into(),
            computed: String::new(),
            value: f64::NAN,
            criterion: Criterion::Holds,
            unit: "",
            why: "",
            known_disagreement: None,
        }
    }

    /// The computed value, its text in the report, and the criterion with its unit and reason.
    pub fn judged(
        mut self,
        value: f64,
        computed: impl Into<String>,
        criterion: Criterion,
        unit: &'static str,
        why: &'static str,
    ) -> Self {
        self.value = value;
        self.computed = computed.into();
        self.criterion = criterion;
        self.unit = unit;
        self.why = why;
        self
    }

    /// A qualitative claim: `holds` says whether the statement is true of the results.
    pub fn holds(self, holds: bool, computed: impl Into<String>, why: &'static str) -> Self {
        self.judged(
            if holds { 1.0 } else { 0.0 },
            computed,
            Criterion::Holds,
            "",
            why,
        )
    }

    /// Declares that railnoise does not reproduce the claim, and why.
    pub fn known_disagreement(mut self, explanation: &'static str) -> Self {
        self.known_disagreement = Some(explanation);
        self
    }

    /// Whether the computed value meets the criterion.
    pub fn agrees(&self) -> bool {
        self.criterion.accepts(self.value)
    }

    /// The claim's status: agreement, declared disagreement, or one of the two failures.
    pub fn status(&self) -> Status {
        match (self.agrees(), self.known_disagreement) {
            (true, None) => Status::Agrees,
            (false, Some(why)) => Status::KnownDisagreement(why),
            (false, None) => Status::Fails,
            (true, Some(why)) => Status::StaleDisagreement(why),
        }
    }

    /// Whether the status is acceptable: it agrees, or disagrees as declared.
    pub fn is_accepted(&self) -> bool {
        matches!(self.status(), Status::Agrees | Status::KnownDisagreement(_))
    }

    /// The claim in one paragraph, for a failing test's message.
    pub fn explain(&self) -> String {
        let mut text = format!(
            "claim {} ({}): {}\n  railnoise: {} (value {})\n  criterion: {} ({})",
            self.id,
            self.source,
            self.statement,
            self.computed,
            self.value,
            self.criterion.describe(self.unit),
            self.why
        );
        match self.status() {
            Status::Agrees => text.push_str("\n  agrees"),
            Status::KnownDisagreement(why) => {
                let _ = write!(text, "\n  known disagreement: {why}");
            }
            Status::Fails => text.push_str("\n  FAILS, and no disagreement is declared"),
            Status::StaleDisagreement(why) => {
                let _ = write!(
                    text,
                    "\n  AGREES although a disagreement is declared (remove it): {why}"
                );
            }
        }
        text
    }
}

/// The claims that are not accepted, explained one by one; empty when all are.
pub fn failures(claims: &[Claim]) -> Vec<String> {
    claims
        .iter()
        .filter(|c| !c.is_accepted())
        .map(Claim::explain)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn claim(value: f64) -> Claim {
        Claim::new("0-test", "nowhere", "a statement").judged(
            value,
            "computed",
            Criterion::Near {
                target: 1.0,
                tolerance: 0.1,
            },
            " Hz",
            "a reason",
        )
    }

    #[test]
    fn the_status_follows_the_criterion_and_the_declaration() {
        assert_eq!(claim(1.05).status(), Status::Agrees);
        assert_eq!(claim(1.2).status(), Status::Fails);
        let known = claim(1.2).known_disagreement("why");
        assert_eq!(known.status(), Status::KnownDisagreement("why"));
        let stale = claim(1.0).known_disagreement("why");
        assert_eq!(stale.status(), Status::StaleDisagreement("why"));
        assert!(!stale.is_accepted());
        assert_eq!(failures(&[claim(1.0), claim(2.0)]).len(), 1);
    }

    #[test]
    fn nan_never_agrees() {
        for criterion in [
            Criterion::AtMost(1.0),
            Criterion::AtLeast(1.0),
            Criterion::Between {
                low: 0.0,
                high: 1.0,
            },
        ] {
            assert!(!criterion.accepts(f64::NAN));
        }
    }

    #[test]
    fn criteria_describe_their_numbers() {
        assert_eq!(
            Criterion::Relative {
                target: 3.5,
                tolerance: 0.02
            }
            .describe(" W"),
            "3.5 W ± 2 %"
        );
        assert_eq!(Criterion::Below(1e-9).describe(""), "< 1.0e-9");
    }
}
