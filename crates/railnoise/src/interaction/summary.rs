//! The impact summary: peak and minimum force, loss-of-contact intervals, impacts.
//!
//! Times are measured from the start of the (first) defect, in seconds; forces in newtons.

use serde::{Deserialize, Serialize};

/// An interval during which wheel and rail are apart.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactLoss {
    /// Time contact is lost \[s\].
    pub start: f64,
    /// Time contact is regained \[s\] (the end of the record if it never is).
    pub end: f64,
}

impl ContactLoss {
    /// Duration \[s\].
    pub fn duration(&self) -> f64 {
        self.end - self.start
    }
}

/// The wheel striking the rail again after a loss of contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Impact {
    /// Time contact is regained \[s\].
    pub time: f64,
    /// Largest force until contact is next lost \[N\].
    pub peak_force: f64,
    /// Time of that largest force \[s\].
    pub peak_time: f64,
}

/// What a user asks first about an impact.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImpactSummary {
    /// Static wheel load W \[N\].
    pub static_load: f64,
    /// Largest contact force \[N\], located between steps by cubic interpolation.
    pub peak_force: f64,
    /// Time of the largest contact force \[s\].
    pub peak_time: f64,
    /// Smallest contact force \[N\] (zero when contact is lost).
    pub min_force: f64,
    /// Time of the smallest contact force \[s\] (the first loss of contact if contact is lost).
    pub min_force_time: f64,
    /// Every loss of contact, in order.
    pub losses_of_contact: Vec<ContactLoss>,
    /// Every impact (contact regained), in order.
    pub impacts: Vec<Impact>,
}

impl ImpactSummary {
    /// Peak force over static load, the ratio of Figs. 9 and 13.
    pub fn peak_ratio(&self) -> f64 {
        self.peak_force / self.static_load
    }

    /// Number of losses of contact.
    pub fn loss_of_contact_count(&self) -> usize {
        self.losses_of_contact.len()
    }

    /// Total time out of contact \[s\].
    pub fn time_out_of_contact(&self) -> f64 {
        // A fold from +0: an empty f64 sum is −0, which would print as "-0".
        self.losses_of_contact
            .iter()
            .map(ContactLoss::duration)
            .fold(0.0, |a, b| a + b)
    }
}
