//! Cubic Hermite interpolation between two integration steps.
//!
//! The integrator knows the value and the rate of the contact force and of the compression at
//! each step; the cubic through both ends locates peaks and contact changes between steps to
//! the integrator's own order, far finer than the step.

/// A quantity and its rate of change at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Knot {
    pub time: f64,
    pub value: f64,
    pub rate: f64,
}

/// The cubic Hermite interpolant on [a.time, b.time].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cubic {
    start: f64,
    span: f64,
    // value(s) = c0 + c1 s + c2 s² + c3 s³ for s = (t − start)/span in [0, 1]
    c: [f64; 4],
}

impl Cubic {
    pub(crate) fn new(a: Knot, b: Knot) -> Self {
        let span = b.time - a.time;
        let (y0, y1) = (a.value, b.value);
        let (m0, m1) = (a.rate * span, b.rate * span);
        Cubic {
            start: a.time,
            span,
            c: [
                y0,
                m0,
                3.0 * (y1 - y0) - 2.0 * m0 - m1,
                2.0 * (y0 - y1) + m0 + m1,
            ],
        }
    }

    /// Whether the cubic through two knots stays below zero over their whole interval, with
    /// a margin over the rounding of its evaluation, so that [`Cubic::zero_crossings`] would
    /// find none.
    ///
    /// On s in [0, 1] the cubic is y₀ h₀₀ + y₁ h₀₁ + m₀ h₁₀ + m₁ h₁₁ with h₀₀ + h₀₁ = 1, both
    /// in [0, 1], 0 ≤ h₁₀ ≤ 4/27 and −4/27 ≤ h₁₁ ≤ 0 (m = rate × span), so it is at most
    /// max(y₀, y₁) + (4/27)(max(m₀, 0) + max(−m₁, 0)). Horner's rule on coefficients formed
    /// from y and m errs by a few ulp of at most 10 (|y₀| + |y₁| + |m₀| + |m₁|); the margin,
    /// 10⁻¹² of that sum, is a thousand times more.
    pub(crate) fn stays_below_zero(a: Knot, b: Knot) -> bool {
        let span = b.time - a.time;
        let (m0, m1) = (a.rate * span, b.rate * span);
        let bound = a.value.max(b.value) + 4.0 / 27.0 * (m0.max(0.0) + (-m1).max(0.0));
        let size = a.value.abs() + b.value.abs() + m0.abs() + m1.abs();
        bound < -1e-12 * size
    }

    /// The value at a time within the interval.
    pub(crate) fn at(&self, time: f64) -> f64 {
        self.value_at((time - self.start) / self.span)
    }

    fn value_at(&self, s: f64) -> f64 {
        self.c[0] + s * (self.c[1] + s * (self.c[2] + s * self.c[3]))
    }

    fn time_at(&self, s: f64) -> f64 {
        self.start + s * self.span
    }

    /// Interior stationary points, s in (0, 1), of the cubic.
    fn stationary_points(&self) -> impl Iterator<Item = f64> {
        // d/ds: c1 + 2 c2 s + 3 c3 s²
        let (a, b, c) = (3.0 * self.c[3], 2.0 * self.c[2], self.c[1]);
        let roots: [Option<f64>; 2] = if a.abs() <= 1e-14 * (b.abs() + c.abs()) {
            [(b != 0.0).then(|| -c / b), None]
        } else {
            let discriminant = b * b - 4.0 * a * c;
            if discriminant < 0.0 {
                [None, None]
            } else {
                // Numerically stable pair of roots.
                let q = -0.5 * (b + b.signum() * discriminant.sqrt());
                [Some(q / a), (q != 0.0).then(|| c / q)]
            }
        };
        roots.into_iter().flatten().filter(|s| *s > 0.0 && *s < 1.0)
    }

    /// Whether the cubic's rate keeps one sign over the whole interval, with a margin over
    /// rounding: then its extremes are its ends, and [`Cubic::stationary_points`] (a square
    /// root) finds none inside. Most steps of an impact's rise or fall are so.
    ///
    /// The rate c₁ + 2c₂ s + 3c₃ s² is tested at both ends and, where it is concave or convex
    /// towards zero inside, at its vertex; each must be of one sign by 10⁻¹² of the sum of
    /// its terms' sizes, far more than the rounding of the roots the square root would give.
    fn is_monotonic(&self) -> bool {
        let (a, b, c) = (3.0 * self.c[3], 2.0 * self.c[2], self.c[1]);
        let margin = 1e-12 * (a.abs() + b.abs() + c.abs());
        let (start, end) = (c, a + b + c);
        let sign = if start > margin && end > margin {
            1.0
        } else if start < -margin && end < -margin {
            -1.0
        } else {
            return false;
        };
        // A rate curving back towards zero between its ends does so most at its vertex.
        if a * sign > 0.0 {
            let vertex = -b / (2.0 * a);
            if vertex > 0.0 && vertex < 1.0 {
                return sign * (c - b * b / (4.0 * a)) > margin;
            }
        }
        true
    }

    /// The largest value on the interval and its time.
    pub(crate) fn maximum(&self) -> (f64, f64) {
        self.extreme(|candidate, best| candidate > best)
    }

    /// The smallest value on the interval and its time.
    pub(crate) fn minimum(&self) -> (f64, f64) {
        self.extreme(|candidate, best| candidate < best)
    }

    fn extreme(&self, better: impl Fn(f64, f64) -> bool) -> (f64, f64) {
        let mut best = (self.time_at(0.0), self.value_at(0.0));
        if self.is_monotonic() {
            let end = (self.time_at(1.0), self.value_at(1.0));
            return if better(end.1, best.1) { end } else { best };
        }
        for s in self.stationary_points().chain([1.0]) {
            let value = self.value_at(s);
            if better(value, best.1) {
                best = (self.time_at(s), value);
            }
        }
        best
    }

    /// Times where the cubic crosses zero, in order, each with the sign of the crossing
    /// (+1 rising through zero, −1 falling). A zero at the very start is not a crossing.
    pub(crate) fn zero_crossings(&self) -> Vec<(f64, f64)> {
        let mut edges: Vec<f64> = self.stationary_points().collect();
        edges.sort_by(f64::total_cmp);
        edges.insert(0, 0.0);
        edges.push(1.0);
        let mut crossings = Vec::new();
        for pair in edges.windows(2) {
            let (mut low, mut high) = (pair[0], pair[1]);
            let (v_low, v_high) = (self.value_at(low), self.value_at(high));
            let falling = v_low > 0.0 && v_high <= 0.0;
            let rising = v_low <= 0.0 && v_high > 0.0;
            if !(falling || rising) {
                continue;
            }
            // Monotonic on this piece: bisect to the root.
            for _ in 0..60 {
                let mid = 0.5 * (low + high);
                if (self.value_at(mid) > 0.0) == (v_low > 0.0) {
                    low = mid;
                } else {
                    high = mid;
                }
            }
            crossings.push((
                self.time_at(0.5 * (low + high)),
                if rising { 1.0 } else { -1.0 },
            ));
        }
        crossings
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn knot(time: f64, f: impl Fn(f64) -> (f64, f64)) -> Knot {
        let (value, rate) = f(time);
        Knot { time, value, rate }
    }

    #[test]
    fn reproduces_a_cubic_and_finds_its_extremes_and_roots() {
        // (t − 0.2)(t − 0.7)(t − 1.5): roots at 0.2 and 0.7 within [0, 1].
        let f = |t: f64| {
            let value = (t - 0.2) * (t - 0.7) * (t - 1.5);
            let rate = (t - 0.7) * (t - 1.5) + (t - 0.2) * (t - 1.5) + (t - 0.2) * (t - 0.7);
            (value, rate)
        };
        let cubic = Cubic::new(knot(0.0, f), knot(1.0, f));
        let crossings = cubic.zero_crossings();
        assert_eq!(crossings.len(), 2);
        assert!((crossings[0].0 - 0.2).abs() < 1e-12 && crossings[0].1 > 0.0);
        assert!((crossings[1].0 - 0.7).abs() < 1e-12 && crossings[1].1 < 0.0);
        let (t_max, v_max) = cubic.maximum();
        let expected = (4.8 - 5.16f64.sqrt()) / 6.0; // root of f' between the zeros
        assert!((t_max - expected).abs() < 1e-12, "{t_max}");
        assert!((v_max - f(t_max).0).abs() < 1e-12);
        assert!(cubic.minimum().1 <= f(1.0).0);
    }

    /// Extremes found from the ends alone, where the cubic is monotonic, against the search
    /// of its stationary points, over cubics of every shape from a fixed sequence (values and
    /// rates of either sign): the same bits. About one in six of them is monotonic.
    #[test]
    fn the_extremes_of_a_monotonic_cubic_are_its_ends_to_the_bit() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let (mut shortcuts, total) = (0, 20_000);
        for _ in 0..total {
            let a = Knot {
                time: 0.3,
                value: next(),
                rate: 10.0 * next(),
            };
            let b = Knot {
                time: 0.5,
                value: next(),
                rate: 10.0 * next(),
            };
            let cubic = Cubic::new(a, b);
            let searched = |better: fn(f64, f64) -> bool| {
                let mut best = (cubic.time_at(0.0), cubic.value_at(0.0));
                for s in cubic.stationary_points().chain([1.0]) {
                    if better(cubic.value_at(s), best.1) {
                        best = (cubic.time_at(s), cubic.value_at(s));
                    }
                }
                best
            };
            if cubic.is_monotonic() {
                shortcuts += 1;
                assert_eq!(cubic.stationary_points().count(), 0, "{a:?} {b:?}");
            }
            assert_eq!(cubic.maximum(), searched(|x, y| x > y), "{a:?} {b:?}");
            assert_eq!(cubic.minimum(), searched(|x, y| x < y), "{a:?} {b:?}");
        }
        assert!(shortcuts > total / 10, "{shortcuts} of {total}");
    }

    /// The bound of `stays_below_zero` against the cubic itself, sampled finely, for knots
    /// below zero with rates of either sign: never says "below" of a cubic that reaches zero,
    /// and is not so loose that it refuses every cubic that does not.
    #[test]
    fn a_cubic_said_to_stay_below_zero_does() {
        let (mut below, mut tried) = (0, 0);
        for i in 0..40 {
            for j in 0..40 {
                let a = Knot {
                    time: 1.0,
                    value: -1.0,
                    rate: -20.0 + i as f64,
                };
                let b = Knot {
                    time: 1.5,
                    value: -0.3,
                    rate: -20.0 + j as f64,
                };
                let cubic = Cubic::new(a, b);
                let highest = (0..=1000)
                    .map(|k| cubic.value_at(k as f64 / 1000.0))
                    .fold(f64::NEG_INFINITY, f64::max);
                tried += 1;
                if Cubic::stays_below_zero(a, b) {
                    below += 1;
                    assert!(highest < 0.0, "rates {} {}: {highest}", a.rate, b.rate);
                    assert!(cubic.zero_crossings().is_empty());
                }
            }
        }
        // A cubic that falls from its start (rate ≤ 0) and rises into its end (rate ≥ 0) is
        // bounded by its larger end, −0.3: those 21 × 20 pairs of the 1 600 at least.
        assert!(below >= 420, "{below} of {tried}");
    }
}
