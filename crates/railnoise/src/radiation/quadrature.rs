//! Gauss–Legendre rules, the quadrature of every boundary integral.

/// An n-point Gauss–Legendre rule on [0, 1]: nodes and weights (the weights sum to 1).
#[derive(Debug, Clone)]
pub(crate) struct GaussRule {
    pub(crate) nodes: Vec<f64>,
    pub(crate) weights: Vec<f64>,
}

impl GaussRule {
    /// The rule of `n` points, exact for polynomials of degree 2n − 1. Nodes by Newton's method
    /// on the Legendre recurrence from Tricomi's initial guess (converged to machine precision).
    pub(crate) fn new(n: usize) -> GaussRule {
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n {
            let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut derivative = 1.0;
            for _ in 0..100 {
                let (p, dp) = legendre(n, x);
                derivative = dp;
                let step = p / dp;
                x -= step;
                if step.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre(n, x);
            derivative = if dp.is_finite() { dp } else { derivative };
            // Mapped from [−1, 1] to [0, 1]: node (1 − x)/2 ascending, weight halved.
            nodes[i] = 0.5 * (1.0 - x);
            weights[i] = 1.0 / ((1.0 - x * x) * derivative * derivative);
        }
        GaussRule { nodes, weights }
    }
}

/// The rules for a straight element (or a piece of one) seen from a point at `distance`: 3
/// points from three lengths away, 6 from one length, and closer than that the piece is
/// bisected. For a kernel analytic off the point (1/R, log R, e^{−ikR}) the Gauss error falls
/// as ρ^{−2n}, ρ the Bernstein-ellipse parameter of the point: ρ ≥ 12 at three lengths
/// (3 points: ~3e-7 relative), ρ ≥ 4.2 at one length (6 points: ~3e-8).
#[derive(Debug, Clone)]
pub(crate) struct ElementRules {
    near: GaussRule,
    far: GaussRule,
}

impl ElementRules {
    /// Bisections allowed before the near rule is used anyway (a point on the element).
    const DEPTH: usize = 24;

    pub(crate) fn new() -> ElementRules {
        ElementRules {
            near: GaussRule::new(6),
            far: GaussRule::new(3),
        }
    }

    /// The rule for a piece of `length` at `distance` after `depth` bisections, or `None`
    /// when it must be bisected.
    pub(crate) fn choose(&self, distance: f64, length: f64, depth: usize) -> Option<&GaussRule> {
        if distance >= 3.0 * length {
            Some(&self.far)
        } else if distance >= length || depth >= Self::DEPTH {
            Some(&self.near)
        } else {
            None
        }
    }
}

/// P_n(x) and P_n′(x) by the three-term recurrence.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
        p0 = p1;
        p1 = p2;
    }
    (p1, n as f64 * (x * p1 - p0) / (x * x - 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rules_integrate_polynomials_of_degree_2n_minus_1_exactly() {
        for n in [1, 2, 5, 8, 16, 40] {
            let rule = GaussRule::new(n);
            for degree in 0..2 * n {
                let sum: f64 = rule
                    .nodes
                    .iter()
                    .zip(&rule.weights)
                    .map(|(x, w)| w * x.powi(degree as i32))
                    .sum();
                // ∫₀¹ x^d dx = 1/(d+1); round-off of n terms of order one.
                let exact = 1.0 / (degree + 1) as f64;
                assert!(
                    (sum - exact).abs() < 1e-13,
                    "n = {n}, degree {degree}: {sum} vs {exact}"
                );
            }
        }
    }
}
