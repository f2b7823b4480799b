//! Builds the impact summary on the fly, one integration step at a time.

use crate::interaction::hermite::{Cubic, Knot};
use crate::interaction::{ContactLoss, Impact, ImpactSummary};

/// The contact at one instant, as the monitor needs it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ContactSample {
    pub time: f64,
    pub force: f64,
    pub force_rate: f64,
    pub compression: f64,
    pub compression_rate: f64,
}

impl ContactSample {
    pub(crate) fn force_knot(&self) -> Knot {
        Knot {
            time: self.time,
            value: self.force,
            rate: self.force_rate,
        }
    }

    fn compression_knot(&self) -> Knot {
        Knot {
            time: self.time,
            value: self.compression,
            rate: self.compression_rate,
        }
    }
}

/// Running extremes and contact changes.
#[derive(Debug, Clone)]
pub(crate) struct ImpactMonitor {
    static_load: f64,
    started: bool,
    previous: ContactSample,
    peak: (f64, f64),
    minimum: (f64, f64),
    /// A force above this needs looking at: the peak, or the open impact's peak if lower.
    watch_above: f64,
    loss_started: Option<f64>,
    losses: Vec<ContactLoss>,
    impacts: Vec<Impact>,
}

impl ImpactMonitor {
    pub(crate) fn new(static_load: f64) -> Self {
        let nothing = ContactSample {
            time: 0.0,
            force: 0.0,
            force_rate: 0.0,
            compression: 0.0,
            compression_rate: 0.0,
        };
        ImpactMonitor {
            static_load,
            started: false,
            previous: nothing,
            peak: (0.0, f64::NEG_INFINITY),
            minimum: (0.0, f64::INFINITY),
            watch_above: f64::NEG_INFINITY,
            loss_started: None,
            losses: Vec::new(),
            impacts: Vec::new(),
        }
    }

    /// Takes the next sample; samples must come in time order.
    ///
    /// Most steps change nothing: in contact at both ends, no turning point of the force or
    /// the compression between them, and no new extreme. Those return at once.
    #[inline(always)]
    pub(crate) fn push(&mut self, sample: ContactSample) {
        let previous = std::mem::replace(&mut self.previous, sample);
        let quiet = self.started
            && previous.compression > 0.0
            && sample.compression > 0.0
            && !(previous.compression_rate < 0.0 && sample.compression_rate > 0.0)
            && sample.force <= self.watch_above
            && sample.force >= self.minimum.1
            && (previous.force_rate > 0.0) == (sample.force_rate > 0.0)
            && (previous.force_rate < 0.0) == (sample.force_rate < 0.0);
        // Out of contact at both ends, and the compression's cubic cannot reach zero between
        // them: no crossing, no force, nothing to note (most steps of a loss of contact).
        let apart = self.started
            && previous.compression <= 0.0
            && sample.compression <= 0.0
            && Cubic::stays_below_zero(previous.compression_knot(), sample.compression_knot());
        if !(quiet || apart) {
            self.look_closer(previous, sample);
        }
    }

    #[inline(never)]
    fn look_closer(&mut self, previous: ContactSample, sample: ContactSample) {
        if !self.started {
            self.started = true;
            self.start(sample);
        } else if previous.compression > 0.0
            && sample.compression > 0.0
            && !self.may_dip(&previous, &sample)
        {
            self.in_contact_between(&previous, &sample);
        } else {
            self.contact_changes_between(&previous, &sample);
        }
        self.watch_above = match (self.loss_started, self.impacts.last()) {
            (None, Some(impact)) => impact.peak_force.min(self.peak.1),
            _ => self.peak.1,
        };
    }

    fn start(&mut self, sample: ContactSample) {
        self.peak = (sample.time, sample.force);
        self.minimum = (sample.time, sample.force);
        if sample.compression <= 0.0 {
            self.loss_started = Some(sample.time);
        }
    }

    /// Whether the compression could touch zero between two positive samples: only if it falls
    /// at the first and rises at the second.
    fn may_dip(&self, a: &ContactSample, b: &ContactSample) -> bool {
        a.compression_rate < 0.0 && b.compression_rate > 0.0
    }

    fn in_contact_between(&mut self, a: &ContactSample, b: &ContactSample) {
        if a.force_rate > 0.0 && b.force_rate <= 0.0 || b.force > self.peak.1 {
            let (time, force) = Cubic::new(a.force_knot(), b.force_knot()).maximum();
            self.note_force(time, force);
        }
        if a.force_rate < 0.0 && b.force_rate >= 0.0 || b.force < self.minimum.1 {
            let (time, force) = Cubic::new(a.force_knot(), b.force_knot()).minimum();
            if force < self.minimum.1 {
                self.minimum = (time, force.max(0.0));
            }
        }
    }

    fn note_force(&mut self, time: f64, force: f64) {
        if force > self.peak.1 {
            self.peak = (time, force);
        }
        if self.loss_started.is_none() {
            if let Some(impact) = self.impacts.last_mut() {
                if force > impact.peak_force {
                    impact.peak_force = force;
                    impact.peak_time = time;
                }
            }
        }
    }

    fn contact_changes_between(&mut self, a: &ContactSample, b: &ContactSample) {
        let crossings = Cubic::new(a.compression_knot(), b.compression_knot()).zero_crossings();
        if crossings.is_empty() && a.compression > 0.0 && b.compression > 0.0 {
            // The compression turned without reaching zero: in contact throughout, so the
            // minimum is positive. The cubic of the force may dip below zero at so shallow a
            // turn; the smaller sample bounds the minimum then.
            let (time, force) = Cubic::new(a.force_knot(), b.force_knot()).minimum();
            let lowest = if force > 0.0 {
                (time, force)
            } else if a.force <= b.force {
                (a.time, a.force)
            } else {
                (b.time, b.force)
            };
            if lowest.1 < self.minimum.1 {
                self.minimum = lowest;
            }
        }
        for (time, direction) in crossings {
            if direction < 0.0 && self.loss_started.is_none() {
                self.loss_started = Some(time);
                if self.minimum.1 > 0.0 {
                    self.minimum = (time, 0.0);
                }
            } else if direction > 0.0 {
                if let Some(start) = self.loss_started.take() {
                    self.losses.push(ContactLoss { start, end: time });
                    self.impacts.push(Impact {
                        time,
                        peak_force: 0.0,
                        peak_time: time,
                    });
                }
            }
        }
        // Force extremes over the part of the step in contact: the force is zero outside, and
        // the end sample carries the rest.
        if b.force > 0.0 {
            self.note_force(b.time, b.force);
        }
    }

    /// Takes a kink of the input met between two samples: the contact there with the rates
    /// just before it and just after. The force's slope jumps there, so the cubics between
    /// samples end and start at the kink, each with its own side's rate.
    pub(crate) fn push_kink(&mut self, before: ContactSample, after: ContactSample) {
        self.push(before);
        self.previous = after;
    }

    /// The largest and smallest contact force so far [N].
    pub(crate) fn extremes(&self) -> (f64, f64) {
        (self.peak.1, self.minimum.1)
    }

    /// The summary of everything pushed so far. An open loss of contact ends at the last sample.
    pub(crate) fn finish(mut self) -> ImpactSummary {
        if let Some(start) = self.loss_started.take() {
            self.losses.push(ContactLoss {
                start,
                end: self.previous.time,
            });
        }
        ImpactSummary {
            static_load: self.static_load,
            peak_force: self.peak.1,
            peak_time: self.peak.0,
            min_force: self.minimum.1,
            min_force_time: self.minimum.0,
            losses_of_contact: self.losses,
            impacts: self.impacts,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A compression history δ(t) = cos(2π t) − 0.5 sampled coarsely: contact is lost at
    /// t = 1/6 and regained at t = 5/6.
    #[test]
    fn locates_contact_changes_between_samples() {
        let mut monitor = ImpactMonitor::new(1.0);
        let w = std::f64::consts::TAU;
        for i in 0..=20 {
            let t = i as f64 / 20.0;
            let compression = (w * t).cos() - 0.5;
            let compression_rate = -w * (w * t).sin();
            let force = compression.max(0.0).powf(1.5);
            let force_rate = 1.5 * compression.max(0.0).sqrt() * compression_rate;
            monitor.push(ContactSample {
                time: t,
                force,
                force_rate,
                compression,
                compression_rate,
            });
        }
        let summary = monitor.finish();
        assert_eq!(summary.loss_of_contact_count(), 1);
        let loss = summary.losses_of_contact[0];
        // Cubic interpolation over steps of 1/20: error O(h^4) of the cosine, about 1e-4.
        assert!((loss.start - 1.0 / 6.0).abs() < 2e-4, "{loss:?}");
        assert!((loss.end - 5.0 / 6.0).abs() < 2e-4, "{loss:?}");
        assert_eq!(summary.min_force, 0.0);
        assert_eq!(summary.impacts.len(), 1);
    }
}
