//! Defect geometry → wheel-centre trajectory (section 2, Appendix A).
//!
//! A defect's trajectory x₀(z₀) is the relative displacement input between wheel and rail
//! (positive for an indentation, in metres) as a function of the wheel-centre position z₀
//! measured from the start of the defect. In the moving-irregularity model (section 3.1) it
//! becomes a function of time through z₀ = V t.
//!
//! | defect | trajectory | profile |
//! |---|---|---|
//! | new flat | eq. (2), or eq. (1) exactly | eq. (3) |
//! | rounded flat | eq. (4) | eqs. (A1)–(A5) |
//! | rail dip | eqs. (6) | eq. (5) |
//! | measured | rolling-circle envelope | sampled |
//!
//! The Fourier series of a wheel's trajectory over a revolution is known in closed form for
//! the flats of eq. (4) ([`WheelTrajectory::fourier_coefficients`]).

mod envelope;
mod flat;
mod fourier;
mod profile;
mod rail_dip;
mod table;

pub use envelope::{rolling_circle, rolling_circle_table, SampledProfile};
pub use flat::{
    new_flat_depth, new_flat_length, ChordFlat, NewFlatForm, ParabolicFlat,
    NEW_FLAT_LENGTH_TOLERANCE,
};
pub use profile::{MeasuredProfile, Surface, MIN_PROFILE_POINTS};
pub use rail_dip::RailDip;
pub use table::TabulatedTrajectory;

use crate::error::{Error, Result};
use crate::units::MM;

/// One defect on the wheel or the rail.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Defect {
    /// A newly formed flat, eq. (2) (or eq. (4) with its measured length).
    NewFlat(ParabolicFlat),
    /// A newly formed flat with the exact pivoting trajectory of eq. (1).
    NewFlatExact(ChordFlat),
    /// A rounded flat, eq. (4).
    RoundedFlat(ParabolicFlat),
    /// A cosine dip in the railhead, eqs. (5)–(6).
    RailDip(RailDip),
    /// A measured profile, through the rolling-circle envelope.
    Measured(MeasuredProfile),
}

impl Defect {
    /// Short name of the kind of defect, as in scenario files.
    pub fn kind(&self) -> &'static str {
        match self {
            Defect::NewFlat(_) | Defect::NewFlatExact(_) => "new-flat",
            Defect::RoundedFlat(_) => "rounded-flat",
            Defect::RailDip(_) => "rail-dip",
            Defect::Measured(_) => "profile",
        }
    }

    /// A label for tables and plots, e.g. `rounded-flat 2 mm / 121 mm`.
    pub fn label(&self) -> String {
        let (start, end) = self.extent();
        match self {
            Defect::Measured(p) => format!("profile {}", p.source_name),
            _ => format!(
                "{} {} mm / {} mm",
                self.kind(),
                round_to(self.depth() / MM, 3),
                round_to((end - start) / MM, 1)
            ),
        }
    }

    /// Largest depth of the defect \[m\].
    pub fn depth(&self) -> f64 {
        match self {
            Defect::NewFlat(f) | Defect::RoundedFlat(f) => f.depth,
            Defect::NewFlatExact(f) => f.depth,
            Defect::RailDip(d) => d.depth,
            Defect::Measured(p) => p.profile().deepest(),
        }
    }

    /// First and last wheel-centre position where x₀ may be non-zero \[m\].
    pub fn extent(&self) -> (f64, f64) {
        match self {
            Defect::NewFlat(f) | Defect::RoundedFlat(f) => (0.0, f.length),
            Defect::NewFlatExact(f) => (0.0, f.length()),
            Defect::RailDip(d) => d.extent(),
            Defect::Measured(p) => p.extent(),
        }
    }

    /// x₀ \[m\] and dx₀/dz₀ [-] at the wheel-centre position z₀.
    #[inline(always)]
    pub fn trajectory_and_slope(&self, z0: f64) -> (f64, f64) {
        match self {
            Defect::NewFlat(f) | Defect::RoundedFlat(f) => {
                (f.trajectory(z0), f.trajectory_slope(z0))
            }
            Defect::NewFlatExact(f) => (f.trajectory(z0), f.trajectory_slope(z0)),
            Defect::RailDip(d) => d.trajectory_and_slope(z0),
            Defect::Measured(p) => p.trajectory_and_slope(z0),
        }
    }

    /// The profile depth x_p(z) \[m\] (eqs. 3, 5, A1 or the samples).
    pub fn profile(&self, z: f64) -> f64 {
        match self {
            Defect::NewFlat(f) | Defect::RoundedFlat(f) => f.profile(z),
            Defect::NewFlatExact(f) => f.profile(z),
            Defect::RailDip(d) => d.profile(z),
            Defect::Measured(p) => p.profile().depth(z),
        }
    }

    /// Positions where the trajectory is not smooth; the integrator steps exactly onto them.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Defect::NewFlat(f) | Defect::RoundedFlat(f) => f.breakpoints().to_vec(),
            Defect::NewFlatExact(f) => f.breakpoints().to_vec(),
            Defect::RailDip(_) | Defect::Measured(_) => {
                let (start, end) = self.extent();
                vec![start, end]
            }
        }
    }
}

fn round_to(value: f64, digits: i32) -> f64 {
    let scale = 10f64.powi(digits);
    (value * scale).round() / scale
}

/// A defect at its place around the wheel.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedDefect {
    /// Distance around the tread from the start of the first defect to this one's \[m\].
    pub position: f64,
    /// The defect.
    pub defect: Defect,
}

/// The trajectory over one wheel revolution: every defect on the wheel at its position.
///
/// Positions s are distances rolled since the start of the first defect, and the trajectory
/// repeats with the circumference 2πr.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelTrajectory {
    circumference: f64,
    defects: Vec<PlacedDefect>,
    /// Each defect's extent (start, end) [m], from its own start: looked up at every stage
    /// of a run's steps, once.
    extents: Vec<(f64, f64)>,
    /// Rolled distances (after, before) between which x₀ is zero: from the end of the last
    /// defect to where the first reappears (the end of the revolution, or earlier for a defect
    /// that reaches back before s = 0).
    quiet: (f64, f64),
}

impl WheelTrajectory {
    /// One defect, starting at s = 0.
    ///
    /// # Errors
    /// As for [`WheelTrajectory::new`].
    pub fn single(defect: Defect, radius: f64) -> Result<Self> {
        Self::new(
            vec![PlacedDefect {
                position: 0.0,
                defect,
            }],
            radius,
        )
    }

    /// Several defects around a wheel of radius r.
    ///
    /// # Errors
    /// No defects; a position outside [0, 2πr); defects whose extents overlap.
    pub fn new(defects: Vec<PlacedDefect>, radius: f64) -> Result<Self> {
        crate::units::require_positive("radius", radius, crate::units::Unit::M)?;
        let circumference = std::f64::consts::TAU * radius;
        if defects.is_empty() {
            return Err(Error::Inconsistent {
                message: "a wheel needs at least one [[defect]]".to_string(),
            });
        }
        for placed in &defects {
            if !(placed.position >= 0.0 && placed.position < circumference) {
                return Err(crate::units::limit_error(
                    "position",
                    placed.position,
                    crate::units::Unit::M,
                    "<",
                    "the circumference 2πr",
                    circumference,
                ));
            }
        }
        let ends = |pick: fn(&PlacedDefect) -> f64| defects.iter().map(pick);
        let last_end = ends(|p| p.position + p.defect.extent().1).fold(0.0, f64::max);
        let first_start = ends(|p| p.position + p.defect.extent().0).fold(0.0, f64::min);
        let trajectory = WheelTrajectory {
            circumference,
            quiet: (last_end, circumference + first_start),
            extents: defects.iter().map(|p| p.defect.extent()).collect(),
            defects,
        };
        trajectory.check_overlaps()?;
        Ok(trajectory)
    }

    /// Wheel circumference 2πr \[m\].
    pub fn circumference(&self) -> f64 {
        self.circumference
    }

    /// The defects and their positions.
    pub fn defects(&self) -> &[PlacedDefect] {
        &self.defects
    }

    /// A label for the whole wheel: the defects' labels joined.
    pub fn label(&self) -> String {
        self.defects
            .iter()
            .map(|p| p.defect.label())
            .collect::<Vec<_>>()
            .join(" + ")
    }

    /// x₀ \[m\] and dx₀/ds [-] at the rolled distance s (any s; the wheel repeats).
    pub fn at(&self, s: f64) -> (f64, f64) {
        self.at_within_revolution(s.rem_euclid(self.circumference))
    }

    /// As [`WheelTrajectory::at`] for 0 ≤ s ≤ 2πr, without the division that wraps s.
    ///
    /// Inlined into the integration: a call out of it at every stage of a step within a
    /// defect cost 4 % of a sweep with spectra (whose runs are mostly within the defect),
    /// though 3.7 % more time for a summary-only sweep, whose runs are mostly past it.
    #[inline(always)]
    pub fn at_within_revolution(&self, s: f64) -> (f64, f64) {
        // Most of an integrated revolution lies after the defects, where x₀ is zero.
        if s > self.quiet.0 && s < self.quiet.1 {
            return (0.0, 0.0);
        }
        let mut total = (0.0, 0.0);
        for (placed, &(start, end)) in self.defects.iter().zip(&self.extents) {
            let mut local = s - placed.position;
            if local > end {
                local -= self.circumference;
            } else if local < start {
                local += self.circumference;
            }
            if local >= start && local <= end {
                let (value, slope) = placed.defect.trajectory_and_slope(local);
                total.0 += value;
                total.1 += slope;
            }
        }
        total
    }

    /// Rolled distances in [0, 2πr) where the trajectory is not smooth, sorted.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut points: Vec<f64> = self
            .defects
            .iter()
            .flat_map(|p| {
                p.defect
                    .breakpoints()
                    .into_iter()
                    .map(|b| (p.position + b).rem_euclid(self.circumference))
            })
            .collect();
        points.sort_by(f64::total_cmp);
        points.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        points
    }

    /// dx₀/dz₀ [-] just before and just after rolled distance s (equal where x₀ is smooth).
    pub fn slopes_around(&self, s: f64) -> (f64, f64) {
        // One-sided slopes a hair either side. Each piece of a defect is smooth, so they differ
        // from the limits by its curvature (of the order of 1/r) times the hair: 1e-8 of a
        // flat's slope jump.
        let hair = 1e-9 * self.circumference;
        let slope = |s: f64| self.at_within_revolution(s).1;
        (slope(s - hair), slope(s + hair))
    }

    /// The jump of dx₀/dz₀ across rolled distance s [-]: the slope just after it minus just
    /// before (zero where x₀ is smooth).
    pub fn slope_jump_at(&self, s: f64) -> f64 {
        let (before, after) = self.slopes_around(s);
        after - before
    }

    /// Rolled distance at which the last defect ends, within the first revolution \[m\].
    pub fn end_of_defects(&self) -> f64 {
        self.defects
            .iter()
            .map(|p| p.position + p.defect.extent().1)
            .fold(0.0, f64::max)
    }

    /// Whether x₀ is zero from [`WheelTrajectory::end_of_defects`] to the end of the
    /// revolution: no defect reaches back before rolled distance 0, to reappear at the end.
    pub fn quiet_after_defects(&self) -> bool {
        self.defects
            .iter()
            .all(|p| p.position + p.defect.extent().0 >= 0.0)
            && self.end_of_defects() <= self.circumference
    }

    fn check_overlaps(&self) -> Result<()> {
        let mut spans: Vec<(f64, f64, String)> = self
            .defects
            .iter()
            .map(|p| {
                let (start, end) = p.defect.extent();
                (p.position + start, p.position + end, p.defect.label())
            })
            .collect();
        spans.sort_by(|a, b| a.0.total_cmp(&b.0));
        let wrapped_first = spans
            .first()
            .map(|f| (f.0 + self.circumference, f.2.clone()));
        for (i, span) in spans.iter().enumerate() {
            let (next_start, next_label) = match spans.get(i + 1) {
                Some(next) => (next.0, next.2.clone()),
                None if spans.len() > 1 || span.1 - span.0 >= self.circumference => {
                    wrapped_first.clone().expect("at least one defect")
                }
                None => continue,
            };
            if span.1 > next_start {
                return Err(Error::Overlap {
                    first: span.2.clone(),
                    first_start: span.0,
                    first_end: span.1,
                    second: next_label,
                    second_start: next_start,
                });
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: f64 = 0.46;

    fn flat(depth: f64) -> Defect {
        Defect::NewFlat(ParabolicFlat::new_flat(Some(depth), None, R).unwrap())
    }

    #[test]
    fn defects_repeat_every_revolution_and_add_up() {
        let wheel = WheelTrajectory::new(
            vec![
                PlacedDefect {
                    position: 0.0,
                    defect: flat(2e-3),
                },
                PlacedDefect {
                    position: 1.0,
                    defect: flat(1e-3),
                },
            ],
            R,
        )
        .unwrap();
        let c = wheel.circumference();
        let middle = 0.5 * flat(2e-3).extent().1;
        assert!((wheel.at(middle).0 - 2e-3).abs() < 1e-15);
        assert!((wheel.at(middle + 3.0 * c).0 - 2e-3).abs() < 1e-12);
        let second = 1.0 + 0.5 * flat(1e-3).extent().1;
        assert!((wheel.at(second).0 - 1e-3).abs() < 1e-12);
        assert_eq!(wheel.at(0.5).0, 0.0);
        assert_eq!(wheel.breakpoints().len(), 6);
    }

    #[test]
    fn overlapping_defects_are_refused() {
        let err = WheelTrajectory::new(
            vec![
                PlacedDefect {
                    position: 0.0,
                    defect: flat(2e-3),
                },
                PlacedDefect {
                    position: 0.05,
                    defect: flat(1e-3),
                },
            ],
            R,
        )
        .unwrap_err();
        assert!(err.to_string().contains("overlap"), "{err}");
        let wraps = WheelTrajectory::new(
            vec![
                PlacedDefect {
                    position: 0.0,
                    defect: flat(2e-3),
                },
                PlacedDefect {
                    position: std::f64::consts::TAU * R - 0.01,
                    defect: flat(1e-3),
                },
            ],
            R,
        );
        assert!(wraps.is_err());
    }
}
