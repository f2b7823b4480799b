//! A trajectory tabulated on a uniform grid, interpolated by cubic Hermite polynomials.
//!
//! Used where x₀(z₀) has no closed form (the rail dip of eqs. 6, measured profiles). Values
//! and slopes are both tabulated, so the interpolant is C¹ and accurate to O(h⁴): the
//! time integrator sees a smooth input and keeps its order.

/// x₀ and dx₀/dz₀ on a uniform grid of z₀.
#[derive(Debug, Clone, PartialEq)]
pub struct TabulatedTrajectory {
    start: f64,
    spacing: f64,
    values: Vec<f64>,
    slopes: Vec<f64>,
}

impl TabulatedTrajectory {
    /// Tabulates `value_and_slope(z0)` on `points` equally spaced positions from `start` to
    /// `end` \[m\].
    ///
    /// # Panics
    /// If fewer than two points are asked for or `end <= start` (programming errors).
    pub fn sample(
        start: f64,
        end: f64,
        points: usize,
        mut value_and_slope: impl FnMut(f64) -> (f64, f64),
    ) -> Self {
        assert!(
            points >= 2 && end > start,
            "a table needs two points and a positive span"
        );
        let spacing = (end - start) / (points - 1) as f64;
        let (values, slopes) = (0..points)
            .map(|i| value_and_slope(start + spacing * i as f64))
            .unzip();
        TabulatedTrajectory {
            start,
            spacing,
            values,
            slopes,
        }
    }

    /// First tabulated position \[m\].
    pub fn start(&self) -> f64 {
        self.start
    }

    /// Last tabulated position \[m\].
    pub fn end(&self) -> f64 {
        self.start + self.spacing * (self.values.len() - 1) as f64
    }

    /// x₀ and dx₀/dz₀ at `z0`; zero outside the table.
    pub fn at(&self, z0: f64) -> (f64, f64) {
        let u = (z0 - self.start) / self.spacing;
        if !(u >= 0.0 && u <= (self.values.len() - 1) as f64) {
            return (0.0, 0.0);
        }
        let i = (u as usize).min(self.values.len() - 2);
        let s = u - i as f64;
        let h = self.spacing;
        let (y0, y1) = (self.values[i], self.values[i + 1]);
        let (m0, m1) = (self.slopes[i] * h, self.slopes[i + 1] * h);
        let s2 = s * s;
        let s3 = s2 * s;
        let value = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
            + (s3 - 2.0 * s2 + s) * m0
            + (-2.0 * s3 + 3.0 * s2) * y1
            + (s3 - s2) * m1;
        let slope = ((6.0 * s2 - 6.0 * s) * y0
            + (3.0 * s2 - 4.0 * s + 1.0) * m0
            + (-6.0 * s2 + 6.0 * s) * y1
            + (3.0 * s2 - 2.0 * s) * m1)
            / h;
        (value, slope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_cubic_exactly() {
        let f = |z: f64| (z * z * z - 0.3 * z, 3.0 * z * z - 0.3);
        let table = TabulatedTrajectory::sample(0.0, 1.0, 5, f);
        for i in 0..=37 {
            let z = i as f64 / 37.0;
            let (v, s) = table.at(z);
            assert!(
                (v - f(z).0).abs() < 1e-14 && (s - f(z).1).abs() < 1e-12,
                "{z}"
            );
        }
        assert_eq!(table.at(1.5), (0.0, 0.0));
    }
}
