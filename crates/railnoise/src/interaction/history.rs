//! The time history of one wheel revolution.

use std::cell::RefCell;

use serde::{Deserialize, Serialize};

use crate::spectrum::SlopeJump;

/// Samples at the integration steps over one revolution, t from 0 (the start of the first
/// defect) to T − h, so that the record is one period for a discrete Fourier transform.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TimeHistory {
    /// Time since the start of the defect \[s\].
    pub time: Vec<f64>,
    /// Contact force f \[N\].
    pub contact_force: Vec<f64>,
    /// Displacement of the wheel at the contact (the contact mass) \[m\], positive downwards.
    pub wheel_displacement: Vec<f64>,
    /// Velocity of the wheel at the contact [m/s], positive downwards.
    pub wheel_velocity: Vec<f64>,
    /// Displacement of the rail at the contact \[m\], positive downwards.
    pub rail_displacement: Vec<f64>,
    /// The defect input x₀ \[m\], positive for an indentation.
    pub trajectory: Vec<f64>,
    /// Gap between wheel and rail \[m\]: −δ, positive when apart, negative in compression.
    pub gap: Vec<f64>,
    /// The kinks of x₀ the revolution crossed (the ends and middle of a flat), with the slope
    /// jumps they make in x₀ and in the contact force, for spectra that are exact across them
    /// ([`crate::spectrum::SlopeJump`]).
    #[serde(default)]
    pub kinks: Vec<InputKink>,
}

/// A kink of the input x₀ at a time of the history, and the jumps of the rates it makes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputKink {
    /// Time of the kink \[s\].
    pub time: f64,
    /// Jump of ẋ₀ across it [m/s].
    pub trajectory_jump: f64,
    /// Jump of the contact force's rate across it [N/s]: −k_t times the jump of ẋ₀, with the
    /// contact's tangent stiffness k_t there (zero out of contact).
    pub force_jump: f64,
}

impl InputKink {
    /// The jump of x₀'s rate, for its spectrum.
    pub fn of_trajectory(&self) -> SlopeJump {
        SlopeJump {
            time: self.time,
            jump: self.trajectory_jump,
        }
    }

    /// The jump of the contact force's rate, for its spectrum.
    pub fn of_force(&self) -> SlopeJump {
        SlopeJump {
            time: self.time,
            jump: self.force_jump,
        }
    }
}

thread_local! {
    /// The vectors of histories done with on this thread, for the next run's. A fresh vector
    /// of 10⁴–10⁵ samples comes from the system as untouched pages, and their first writes
    /// cost a sweep's point about as much as integrating its settled impact.
    static SPARE: RefCell<Vec<Vec<f64>>> = const { RefCell::new(Vec::new()) };
}

impl TimeHistory {
    /// An empty history with room for `samples` in the columns a run records: time, force
    /// and x₀, and with `responses` the wheel's and rail's motion and the gap (a run with a
    /// closed-form tail records no responses, and its columns for them stay unallocated).
    pub(crate) fn with_capacity(samples: usize, responses: bool) -> Self {
        let vector = |recorded: bool| {
            if !recorded {
                return Vec::new();
            }
            let spare = SPARE.with(|spare| spare.borrow_mut().pop());
            let mut vector = spare.unwrap_or_default();
            vector.clear();
            vector.reserve(samples);
            vector
        };
        // The columns every run records take the spare vectors first.
        let (time, contact_force, trajectory) = (vector(true), vector(true), vector(true));
        TimeHistory {
            time,
            contact_force,
            wheel_displacement: vector(responses),
            wheel_velocity: vector(responses),
            rail_displacement: vector(responses),
            trajectory,
            gap: vector(responses),
            kinks: Vec::new(),
        }
    }

    /// Hands the history's vectors to the next run on this thread (a sweep's points, whose
    /// histories are dropped once their spectra are taken); columns never allocated are left.
    pub(crate) fn recycle(self) {
        let vectors = [
            self.time,
            self.contact_force,
            self.wheel_displacement,
            self.wheel_velocity,
            self.rail_displacement,
            self.trajectory,
            self.gap,
        ];
        SPARE.with(|spare| {
            let mut spare = spare.borrow_mut();
            // One history's worth at most.
            let room = vectors.len().saturating_sub(spare.len());
            let allocated = vectors.into_iter().filter(|v| v.capacity() > 0);
            spare.extend(allocated.take(room));
        });
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The sampling interval \[s\] (zero with fewer than two samples).
    pub fn time_step(&self) -> f64 {
        if self.time.len() < 2 {
            0.0
        } else {
            self.time[1] - self.time[0]
        }
    }
}
