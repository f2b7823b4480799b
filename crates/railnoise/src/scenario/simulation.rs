//! `[simulation]`: time step and revolutions.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::interaction::{Revolutions, SimulationOptions, DEFAULT_MAX_STEPS};
use crate::scenario::{keyed, Checker};
use crate::units::{count_error, US};

/// The table name in messages and in the range table.
const TABLE: &str = "[simulation]";

/// `revolutions`: a count, or until the response repeats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(untagged, expecting = "a positive integer or \"until-periodic\"")]
#[non_exhaustive]
pub enum RevolutionsSpec {
    /// This many wheel revolutions.
    Count(u64),
    /// `"until-periodic"`.
    Named(UntilPeriodic),
}

/// The one named revolutions value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum UntilPeriodic {
    /// Integrate until the response repeats from one revolution to the next.
    #[serde(rename = "until-periodic")]
    UntilPeriodic,
}

/// Default relative tolerance for `revolutions = "until-periodic"`.
pub const DEFAULT_PERIODIC_TOLERANCE: f64 = 1e-6;
/// Default most revolutions for `revolutions = "until-periodic"`.
pub const DEFAULT_MAX_REVOLUTIONS: usize = 50;

/// The `[simulation]` table; every key is optional.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    /// RK4 step \[µs\]; default: automatic, from the system's highest natural frequency.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_step_us: Option<f64>,
    /// A number of revolutions (default 1), or `"until-periodic"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revolutions: Option<RevolutionsSpec>,
    /// Relative change over a revolution that counts as periodic; default 1e-6.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub periodic_tolerance: Option<f64>,
    /// Most revolutions tried for `"until-periodic"`; default 50.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_revolutions: Option<usize>,
    /// Most RK4 steps of a run over all its revolutions (of each point of a sweep); default
    /// 20 000 000 ([`DEFAULT_MAX_STEPS`]). A run that would take more is refused before it
    /// starts, whatever `allow_out_of_range`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<u64>,
    /// Run values outside their plausible range (they are refused otherwise); default false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub allow_out_of_range: bool,
}

impl SimulationSpec {
    /// The options of a run with a time history.
    ///
    /// # Errors
    /// A non-positive step or tolerance, a revolutions value that is neither a positive
    /// integer nor `"until-periodic"`.
    pub fn options(&self) -> Result<SimulationOptions> {
        let time_step = self.time_step_us.map(|step| step * US);
        let revolutions = match self.revolutions {
            None => Revolutions::Count(1),
            Some(RevolutionsSpec::Count(n)) if n >= 1 => Revolutions::Count(n as usize),
            Some(RevolutionsSpec::Count(n)) => {
                return Err(count_error(
                    "revolutions",
                    n as usize,
                    "a positive integer or \"until-periodic\"",
                ))
            }
            Some(RevolutionsSpec::Named(UntilPeriodic::UntilPeriodic)) => self.periodic()?,
        };
        if !matches!(revolutions, Revolutions::UntilPeriodic { .. })
            && (self.periodic_tolerance.is_some() || self.max_revolutions.is_some())
        {
            return Err(Error::Inconsistent {
                message: "periodic_tolerance and max_revolutions are read only with \
                          revolutions = \"until-periodic\""
                    .to_string(),
            });
        }
        Ok(SimulationOptions {
            time_step,
            revolutions,
            record_history: true,
            stop_when_settled: false,
            closed_form_tail: false,
            long_decay_steps: false,
            max_automatic_step: None,
            max_steps: self.max_steps.unwrap_or(DEFAULT_MAX_STEPS),
        })
    }

    /// Checks every value against its range.
    ///
    /// # Errors
    /// The first value outside its domain or, unless allowed, its plausible range.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.optional(TABLE, "time_step_us", self.time_step_us)?;
        checker.optional(TABLE, "periodic_tolerance", self.periodic_tolerance)?;
        // A count, checked as a number: the cast to f64 rounds but cannot overflow.
        checker.optional(TABLE, "max_steps", self.max_steps.map(|n| n as f64))
    }

    /// Maps an error the simulation raised about a library parameter to this table's key.
    pub fn keyed(error: Error) -> Error {
        keyed(TABLE, error)
    }

    fn periodic(&self) -> Result<Revolutions> {
        let tolerance = self
            .periodic_tolerance
            .unwrap_or(DEFAULT_PERIODIC_TOLERANCE);
        let max = self.max_revolutions.unwrap_or(DEFAULT_MAX_REVOLUTIONS);
        if max < 2 {
            return Err(count_error(
                "max_revolutions",
                max,
                ">= 2 (periodicity compares two revolutions)",
            ));
        }
        Ok(Revolutions::UntilPeriodic { tolerance, max })
    }
}

/// An error of the integration named after the key that caused it: a step beyond the
/// stability limit can only be the `time_step_us` the user gave (the automatic step is below
/// it), so the message names that key; any other error unchanged.
pub fn naming_the_step(error: Error) -> Error {
    match error {
        Error::TimeStepTooLarge { .. } => error.within("[simulation] time_step_us"),
        other => other,
    }
}
