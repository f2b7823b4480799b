//! The Fourier series of a wheel's trajectory over one revolution, in closed form where its
//! defects have one: the flats of eq. (4).
//!
//! A flat of length l = 2a and depth d whose middle lies at rolled distance c has
//! x₀ = d (1 − |s − c|/a)² for |s − c| ≤ a (eq. 4, symmetric about the middle), so that
//!
//! ∫ x₀(s) e^{−iκs} ds = e^{−iκc} · 2d/a² ∫₀^a (a − v)² cos κv dv = e^{−iκc} · 4da F(κa),
//!
//! F(θ) = (θ − sin θ)/θ³ (by parts twice; F(0) = 1/6, so the mean is dl/3 over C). The
//! series of the periodic trajectory has c_m = (1/C) ∫₀^C x₀(s) e^{−2πims/C} ds, κ = 2πm/C.
//! These are the lines the discrete transform of the sampled x₀ approaches: the samples'
//! transform adds the aliases c_{m ± N}, of some (m/N)³ of a line for the curvature jumps at
//! the flat's ends, 10⁻⁴ of it at the highest band at the band step.

use std::f64::consts::TAU;

use num_complex::Complex64;

use crate::geometry::{Defect, ParabolicFlat, WheelTrajectory};

/// Lines between two exact phasors; those in between are products of the one before and a
/// step, which round by some 10⁻¹⁶ each.
const ANCHOR_EVERY: usize = 64;

/// Below this θ, F(θ) by its series: θ − sin θ loses about log₁₀(6/θ²) digits to
/// cancellation, 1.4 at θ = 0.5, where eight terms of the series are exact to 10⁻¹⁷.
const SERIES_BELOW: f64 = 0.5;

impl WheelTrajectory {
    /// The complex Fourier coefficients c_m = (1/C) ∫₀^C x₀(s) e^{−2πims/C} ds \[m\] of the
    /// trajectory over one revolution (C = 2πr), m = 0 … count − 1, if every defect's is known
    /// in closed form (the flats of eq. 4: new flats in their approximate form and rounded
    /// flats); `None` otherwise.
    pub fn fourier_coefficients(&self, count: usize) -> Option<Vec<Complex64>> {
        let flats: Vec<(f64, &ParabolicFlat)> = (self.defects().iter())
            .map(|placed| match &placed.defect {
                Defect::NewFlat(flat) | Defect::RoundedFlat(flat) => Some((placed.position, flat)),
                _ => None,
            })
            .collect::<Option<_>>()?;
        let mut lines = vec![Complex64::new(0.0, 0.0); count];
        for (position, flat) in flats {
            add_flat_lines(&mut lines, position, flat, self.circumference());
        }
        Some(lines)
    }
}

/// Adds a flat's part of each line, (4da/C) F(κa) e^{−iκc}, with the phasors e^{−iκc} and
/// e^{iκa} (whose imaginary part is sin κa) stepped from line to line.
fn add_flat_lines(
    lines: &mut [Complex64],
    position: f64,
    flat: &ParabolicFlat,
    circumference: f64,
) {
    let half = 0.5 * flat.length;
    let middle = position + half;
    let scale = 4.0 * flat.depth * half / circumference;
    // Turns of the middle's phase and of θ = κa a line.
    let (middle_turns, half_turns) = (middle / circumference, half / circumference);
    let phasor = |turns: f64| Complex64::from_polar(1.0, TAU * turns.fract());
    let (middle_step, half_step) = (phasor(-middle_turns), phasor(half_turns));
    let mut at_middle = Complex64::new(1.0, 0.0);
    let mut at_half = Complex64::new(1.0, 0.0);
    for (m, line) in lines.iter_mut().enumerate() {
        if m.is_multiple_of(ANCHOR_EVERY) {
            let turns = m as f64;
            at_middle = phasor(-turns * middle_turns);
            at_half = phasor(turns * half_turns);
        }
        let theta = TAU * m as f64 * half_turns;
        *line += scale * shape(theta, at_half.im) * at_middle;
        at_middle *= middle_step;
        at_half *= half_step;
    }
}

/// F(θ) = (θ − sin θ)/θ³, given sin θ; by its series Σ_k (−θ²)^k/(2k + 3)! for small θ.
fn shape(theta: f64, sin: f64) -> f64 {
    if theta < SERIES_BELOW {
        // (−1)^k/(2k + 3)! for k = 7 … 0, for Horner's rule in θ².
        const TERMS: [f64; 8] = [
            -1.0 / 355_687_428_096_000.0,
            1.0 / 1_307_674_368_000.0,
            -1.0 / 6_227_020_800.0,
            1.0 / 39_916_800.0,
            -1.0 / 362_880.0,
            1.0 / 5_040.0,
            -1.0 / 120.0,
            1.0 / 6.0,
        ];
        let square = theta * theta;
        return TERMS.iter().fold(0.0, |sum, term| sum * square + term);
    }
    (theta - sin) / (theta * theta * theta)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{ChordFlat, PlacedDefect};

    const RADIUS: f64 = 0.46;

    /// c_m by Simpson's rule on each smooth piece of the trajectory, fine against the line's
    /// wavelength: an oracle independent of the closed form.
    fn by_quadrature(trajectory: &WheelTrajectory, m: usize) -> Complex64 {
        let c = trajectory.circumference();
        let kappa = TAU * m as f64 / c;
        let mut points = trajectory.breakpoints();
        points.push(points[0] + c);
        let mut sum = Complex64::new(0.0, 0.0);
        for piece in points.windows(2) {
            let (a, b) = (piece[0], piece[1]);
            let n = 200_000;
            let h = (b - a) / n as f64;
            let f = |s: f64| trajectory.at(s).0 * Complex64::from_polar(1.0, -kappa * s);
            let mut piece_sum = f(a) + f(b);
            for i in 1..n {
                let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
                piece_sum += weight * f(a + i as f64 * h);
            }
            sum += piece_sum * h / 3.0;
        }
        sum / c
    }

    #[test]
    fn the_closed_form_is_the_quadrature_of_the_trajectory() {
        // Two flats, the second past the middle of the wheel, and lines from the mean to
        // 12 kHz at 10 km/h (line 11 675), through the series' range and beyond.
        let new = ParabolicFlat::new_flat(Some(2e-3), None, RADIUS).unwrap();
        let rounded = ParabolicFlat::rounded_flat(1e-3, 0.0858, RADIUS).unwrap();
        let trajectory = WheelTrajectory::new(
            vec![
                PlacedDefect {
                    position: 0.0,
                    defect: Defect::NewFlat(new),
                },
                PlacedDefect {
                    position: 1.9,
                    defect: Defect::RoundedFlat(rounded),
                },
            ],
            RADIUS,
        )
        .unwrap();
        let lines = trajectory.fourier_coefficients(11_676).unwrap();
        let mean = (new.depth * new.length + rounded.depth * rounded.length) / 3.0;
        assert!((lines[0].re / (mean / trajectory.circumference()) - 1.0).abs() < 1e-14);
        for m in [0, 1, 2, 5, 6, 63, 64, 65, 700, 5_000, 11_675] {
            let oracle = by_quadrature(&trajectory, m);
            // Simpson's error at (κh)⁴/180 of the line, below 1e-11 here; the closed form's
            // own rounding is some 1e-14 of the largest line.
            let tolerance = 1e-10 * oracle.norm() + 1e-14 * lines[0].norm();
            assert!(
                (lines[m] - oracle).norm() < tolerance,
                "line {m}: {} against {oracle}",
                lines[m]
            );
        }
    }

    #[test]
    fn the_series_and_the_quotient_agree_where_they_meet() {
        // The quotient loses some 6ε/θ² to cancellation: 5e-15 at θ = 0.5.
        for theta in [0.3f64, 0.45, 0.499] {
            let quotient = (theta - theta.sin()) / theta.powi(3);
            assert!(
                (shape(theta, theta.sin()) / quotient - 1.0).abs() < 1e-13,
                "{theta}"
            );
        }
        let near = SERIES_BELOW - 1e-12;
        let (below, at) = (shape(near, near.sin()), shape(0.5, 0.5f64.sin()));
        assert!((below / at - 1.0).abs() < 1e-13, "{below} against {at}");
        assert_eq!(shape(0.0, 0.0), 1.0 / 6.0);
    }

    #[test]
    fn a_defect_without_a_closed_form_leaves_it_to_the_samples() {
        let chord = ChordFlat::new(2e-3, RADIUS).unwrap();
        let trajectory = WheelTrajectory::single(Defect::NewFlatExact(chord), RADIUS).unwrap();
        assert!(trajectory.fourier_coefficients(10).is_none());
    }
}
