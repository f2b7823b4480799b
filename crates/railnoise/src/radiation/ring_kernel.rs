//! The Fourier-mode ring Green's functions of a body of revolution.
//!
//! A source density ∝ cos nφ on the ring of radius r_y at height z_y, seen from the point
//! x = (r_x, 0, z_x), gives the single- and double-layer ring kernels
//!
//! > G_n = ∫₀^{2π} g(R) cos nφ dφ,  H_n = ∫₀^{2π} ∂g/∂n_y cos nφ dφ,  g = e^{−ikR}/(4πR),
//! > R² = (r_x − r_y)² + (z_x − z_y)² + 4 r_x r_y sin²(φ/2),
//! > ∂g/∂n_y = (1 + ikR) e^{−ikR}/(4πR³) [n_r (r_x cos φ − r_y) + n_z (z_x − z_y)],
//!
//! integrated numerically over φ (the integrands are even in φ: twice [0, π]). Near the ring
//! the integrand peaks within Δφ ~ d/√(r_x r_y), d the distance in the meridian plane, so the
//! φ panels grow geometrically from that width; they are also short enough for the phase kR
//! and for cos nφ. On its own element the point source is singular (1/R); the element is then
//! integrated in (t, φ) over the rectangle around the singular point by Duffy's transform,
//! which cancels the 1/R, and the rest of the ring by panels.

use num_complex::Complex64;

use super::boundary::{distance_to_segment, Element};
use super::quadrature::{ElementRules, GaussRule};

/// 1/(4π).
const QUARTER_PI_INV: f64 = 1.0 / (4.0 * std::f64::consts::PI);

/// (single, double) layer integrals of one circumferential order.
pub(crate) type Pair = [Complex64; 2];

/// The ring kernels of several circumferential orders at wavenumber `k`, from one set of φ
/// samples: the point kernel (its exponential the costly part) is shared, and cos nφ of every
/// order follows from cos φ by the Chebyshev recurrence.
#[derive(Debug, Clone)]
pub(crate) struct RingKernel {
    k: f64,
    /// The orders, ascending and distinct.
    orders: Vec<usize>,
    rule: GaussRule,
    element_rules: ElementRules,
}

impl RingKernel {
    /// # Panics
    /// When `orders` is empty or not strictly ascending.
    pub(crate) fn new(k: f64, orders: &[usize]) -> RingKernel {
        assert!(
            !orders.is_empty() && orders.windows(2).all(|w| w[0] < w[1]),
            "ascending orders"
        );
        RingKernel {
            k,
            orders: orders.to_vec(),
            rule: GaussRule::new(8),
            element_rules: ElementRules::new(),
        }
    }

    /// The number of orders.
    pub(crate) fn len(&self) -> usize {
        self.orders.len()
    }

    /// (g, ∂g/∂n_y) at x from the point of the ring at y with normal `normal` and angle φ,
    /// given s = sin²(φ/2).
    fn point(&self, x: [f64; 2], y: [f64; 2], normal: [f64; 2], s: f64) -> (Complex64, Complex64) {
        let (dr, dz) = (x[0] - y[0], x[1] - y[1]);
        let r = (dr * dr + dz * dz + 4.0 * x[0] * y[0] * s).sqrt();
        let g = Complex64::from_polar(QUARTER_PI_INV / r, -self.k * r);
        // r_x cos φ − r_y = (r_x − r_y) − 2 r_x sin²(φ/2), without cancellation near φ = 0.
        let projection = normal[0] * (dr - 2.0 * x[0] * s) + normal[1] * dz;
        let h = g * Complex64::new(1.0, self.k * r) * (projection / (r * r));
        (g, h)
    }

    /// Adds `weight` × (g, h) × cos nφ to each order's pair of `out`, given cos φ.
    fn add(&self, out: &mut [Pair], c1: f64, g: Complex64, h: Complex64, weight: f64) {
        let (mut previous, mut current) = (c1, 1.0); // cos(−φ), cos 0
        let mut next_order = 0;
        for (slot, &order) in out.iter_mut().zip(&self.orders) {
            while next_order < order {
                (previous, current) = (current, 2.0 * c1 * current - previous);
                next_order += 1;
            }
            slot[0] += g * (current * weight);
            slot[1] += h * (current * weight);
        }
    }

    /// The point kernel at (φ, y) added to every order, given sin(φ/2): sin²(φ/2) places the
    /// point on the ring and cos φ = 1 − 2 sin²(φ/2) weights the orders, so a point costs one
    /// sine besides the kernel's own exponential.
    fn add_point(
        &self,
        out: &mut [Pair],
        x: [f64; 2],
        y: [f64; 2],
        normal: [f64; 2],
        half_sine: f64,
        weight: f64,
    ) {
        let s = half_sine * half_sine;
        let (g, h) = self.point(x, y, normal, s);
        self.add(out, 1.0 - 2.0 * s, g, h, weight);
    }

    /// Longest φ panel for the phase kR (its rate is at most k√(r_x r_y)) and cos nφ of the
    /// highest order [rad]: 5 radians of either per 8-point panel, where the Gauss error of
    /// e^{iΔt} is Δ¹⁶ (8!)⁴/(17 (16!)³) ≈ 3e-12.
    fn longest_panel(&self, x: [f64; 2], y: [f64; 2]) -> f64 {
        self.longest_panel_at((x[0] * y[0]).sqrt())
    }

    /// [`Self::longest_panel`] for √(r_x r_y) = `scale`.
    fn longest_panel_at(&self, scale: f64) -> f64 {
        let highest = *self.orders.last().expect("orders") as f64;
        5.0 / (self.k * scale).max(highest).max(1.0)
    }

    /// Adds `weight` × the ring kernels (G_n, H_n) times r_y (per unit meridian length at y):
    /// by the trapezoidal rule when the ring is far enough for it to be the cheaper, else on
    /// graded panels.
    fn ring(&self, out: &mut [Pair], x: [f64; 2], y: [f64; 2], normal: [f64; 2], weight: f64) {
        let d = (x[0] - y[0]).hypot(x[1] - y[1]);
        let scale = (x[0] * y[0]).sqrt().max(f64::MIN_POSITIVE);
        let width = d / scale;
        match self.trapezoid_intervals(width, scale) {
            Some(m) => self.trapezoid(out, x, y, normal, m, 2.0 * y[0] * weight),
            None => self.over_phi(out, x, y, normal, 0.0, width, 2.0 * y[0] * weight),
        }
    }

    /// Intervals of the trapezoidal rule on [0, π] for a ring at distance `width` × `scale`
    /// (scale = √(r_x r_y)), or `None` when the panels need fewer samples. The integrand is
    /// 2π-periodic and even, so the rule with M intervals on [0, π] is the 2M-point rule on
    /// the circle, exact for cosines of degree below 2M, and its error falls as e^{−2Ma} past
    /// the integrand's bandwidth, a = 2 asinh(width/2) the half-width of its strip of
    /// analyticity (R = 0 at φ = ±ia). The bandwidth is the phase rate, at most k·scale, plus
    /// the highest order; 1.2 × it + 10 + 28/a puts the error below 1e-13 (a test), where the panels' is up to
    /// 5e-10.
    fn trapezoid_intervals(&self, width: f64, scale: f64) -> Option<usize> {
        let a = 2.0 * (0.5 * width).asinh();
        if a < 0.05 {
            return None;
        }
        let highest = *self.orders.last().expect("orders") as f64;
        let bandwidth = self.k * scale + highest;
        let points = (0.5 * (1.2 * bandwidth + 10.0 + 28.0 / a)).ceil() as usize;
        let panels = (std::f64::consts::PI / self.longest_panel_at(scale)).ceil() as usize;
        (points < panels * self.rule.nodes.len()).then_some(points.max(2))
    }

    /// Adds `weight` × ∫₀^π of the point kernel dφ by the trapezoidal rule of `m` intervals.
    fn trapezoid(
        &self,
        out: &mut [Pair],
        x: [f64; 2],
        y: [f64; 2],
        normal: [f64; 2],
        m: usize,
        weight: f64,
    ) {
        let h = std::f64::consts::PI / m as f64;
        // sin(jh/2) by rotation through h/2, taken afresh every 32 points so that the
        // rounding of the rotations (one ulp each) stays below 32 ulp.
        let (turn_sin, turn_cos) = (0.5 * h).sin_cos();
        let (mut sine, mut cosine) = (0.0, 1.0);
        for j in 0..=m {
            if j > 0 {
                (sine, cosine) = if j.is_multiple_of(32) {
                    (0.5 * h * j as f64).sin_cos()
                } else {
                    (
                        sine * turn_cos + cosine * turn_sin,
                        cosine * turn_cos - sine * turn_sin,
                    )
                };
            }
            let end = if j == 0 || j == m { 0.5 } else { 1.0 };
            self.add_point(out, x, y, normal, sine, weight * h * end);
        }
    }

    /// Adds `weight` × ∫ from `start` to π of the point kernel dφ, on panels growing
    /// geometrically from `width` and no longer than [`Self::longest_panel`].
    #[allow(clippy::too_many_arguments)]
    fn over_phi(
        &self,
        out: &mut [Pair],
        x: [f64; 2],
        y: [f64; 2],
        normal: [f64; 2],
        start: f64,
        width: f64,
        weight: f64,
    ) {
        let longest = self.longest_panel(x, y);
        let mut a = start;
        let mut step = width.max(1e-12).min(longest);
        while a < std::f64::consts::PI {
            let b = (a + step).min(std::f64::consts::PI);
            for (t, w) in self.rule.nodes.iter().zip(&self.rule.weights) {
                let phi = a + t * (b - a);
                self.add_point(out, x, y, normal, (0.5 * phi).sin(), weight * w * (b - a));
            }
            a = b;
            step = (2.0 * (b - start).max(step)).min(longest);
        }
    }

    /// Adds (∫ G_n r_y dl, ∫ H_n r_y dl) over the meridian segment a–b from x, bisected as
    /// [`ElementRules`] asks, to `out`.
    pub(crate) fn element(
        &self,
        out: &mut [Pair],
        x: [f64; 2],
        a: [f64; 2],
        b: [f64; 2],
        depth: usize,
    ) {
        let length = (b[0] - a[0]).hypot(b[1] - a[1]);
        let Some(rule) = self
            .element_rules
            .choose(distance_to_segment(x, a, b), length, depth)
        else {
            let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            self.element(out, x, a, m, depth + 1);
            self.element(out, x, m, b, depth + 1);
            return;
        };
        let normal = Element {
            start: a,
            end: b,
            arc_length: 0.0,
        }
        .normal();
        for (t, w) in rule.nodes.iter().zip(&rule.weights) {
            let y = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            self.ring(out, x, y, normal, w * length);
        }
    }

    /// Adds the same integrals over `element` from its own midpoint: Duffy's transform on the
    /// rectangle |t| ≤ L/2, 0 ≤ φ ≤ φ₀ = min(π, L/r_x) around the singular point (two halves in
    /// t, two triangles each, the Jacobian u cancelling 1/R), panels beyond φ₀.
    pub(crate) fn self_element(&self, out: &mut [Pair], element: &Element) {
        let x = element.midpoint();
        let normal = element.normal();
        let length = element.length();
        let tangent = [
            (element.end[0] - element.start[0]) / length,
            (element.end[1] - element.start[1]) / length,
        ];
        let along = |t: f64| [x[0] + t * tangent[0], x[1] + t * tangent[1]];
        let phi0 = (length / x[0]).min(std::f64::consts::PI);
        for sign in [-1.0, 1.0] {
            let (a, b) = (sign * 0.5 * length, phi0);
            for (u, wu) in self.rule.nodes.iter().zip(&self.rule.weights) {
                for (v, wv) in self.rule.nodes.iter().zip(&self.rule.weights) {
                    let jacobian = (a * b * u).abs() * wu * wv;
                    // ×2: the mirror half φ < 0; × r_y: the ring's length element.
                    for (t, phi) in [(a * u, b * u * v), (a * u * v, b * u)] {
                        let y = along(t);
                        self.add_point(out, x, y, normal, (0.5 * phi).sin(), 2.0 * y[0] * jacobian);
                    }
                }
            }
        }
        if phi0 < std::f64::consts::PI {
            for (t, w) in self.rule.nodes.iter().zip(&self.rule.weights) {
                let y = along((t - 0.5) * length);
                self.over_phi(out, x, y, normal, phi0, phi0, 2.0 * y[0] * w * length);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_zero_static_ring_is_the_complete_elliptic_integral() {
        // G₀ at k = 0 is 4K(m)/(4π√((r_x + r_y)² + Δz²)), m = 4 r_x r_y/((r_x + r_y)² + Δz²).
        let kernel = RingKernel::new(0.0, &[0]);
        let (x, y) = ([1.0, 0.0], [0.8, 0.3]);
        let mut out = [[Complex64::new(0.0, 0.0); 2]];
        kernel.ring(&mut out, x, y, [1.0, 0.0], 1.0);
        let g = out[0][0];
        let q = (x[0] + y[0]).powi(2) + (x[1] - y[1]).powi(2);
        let m: f64 = 4.0 * x[0] * y[0] / q;
        // K(m) by the arithmetic–geometric mean: π / (2 AGM(1, √(1 − m))).
        let (mut a, mut b) = (1.0_f64, (1.0 - m).sqrt());
        for _ in 0..30 {
            (a, b) = (0.5 * (a + b), (a * b).sqrt());
        }
        let elliptic_k = std::f64::consts::PI / (2.0 * a);
        let expected = 4.0 * elliptic_k / (4.0 * std::f64::consts::PI * q.sqrt()) * y[0];
        // The φ panels resolve the peak: ~1e-12 relative.
        assert!(
            (g.re - expected).abs() < 1e-10 * expected,
            "{} vs {expected}",
            g.re
        );
    }

    /// Wheel-sized rings from near (across a 28 mm web, a = 0.07) to far, wavenumbers up to 10 kHz in air, orders
    /// to 10: the rule chosen, against the same rule with 4000 intervals (exact to round-off).
    #[test]
    fn the_trapezoidal_rule_is_exact_to_round_off_wherever_it_is_used() {
        let orders: Vec<usize> = (0..=10).collect();
        let zero = [Complex64::new(0.0, 0.0); 2];
        let mut used = 0;
        for k in [1.0, 20.0, 80.0, 183.0] {
            let kernel = RingKernel::new(k, &orders);
            let pairs: [([f64; 2], [f64; 2]); 5] = [
                ([0.4, 0.0], [0.4, 0.13]),
                ([0.4, 0.0], [0.4, 0.028]),
                ([0.45, 0.02], [0.2, -0.05]),
                ([0.12, 0.08], [0.46, 0.0]),
                ([0.3, 0.0], [0.3, 0.6]),
            ];
            for (x, y) in pairs {
                let scale = (x[0] * y[0]).sqrt();
                let width = (x[0] - y[0]).hypot(x[1] - y[1]) / scale;
                let Some(m) = kernel.trapezoid_intervals(width, scale) else {
                    continue;
                };
                used += 1;
                let (mut chosen, mut exact) = (vec![zero; 11], vec![zero; 11]);
                kernel.trapezoid(&mut chosen, x, y, [0.6, 0.8], m, 1.0);
                kernel.trapezoid(&mut exact, x, y, [0.6, 0.8], 4000, 1.0);
                let size = exact.iter().flatten().map(|v| v.norm()).fold(0.0, f64::max);
                for (o, (c, e)) in chosen.iter().zip(&exact).enumerate() {
                    for layer in 0..2 {
                        let error = (c[layer] - e[layer]).norm() / size;
                        // Round-off of ~100 terms, and a rule margin of 1e-13.
                        assert!(error < 1e-12, "k {k}, {x:?}–{y:?}, order {o}: {error:e}");
                    }
                }
            }
        }
        assert!(
            used >= 12,
            "the trapezoidal rule was used in {used} cases only"
        );
    }

    #[test]
    fn orders_computed_together_equal_orders_computed_alone() {
        // Together the φ rules follow the highest order; alone, each order's own, and one may
        // take the panels where the other takes the trapezoidal rule. The panels are accurate
        // to 5e-10 (against a 4000-interval trapezoidal rule), so the two agree to 1e-9.
        let (x, a, b) = ([0.5, 0.1], [0.45, 0.3], [0.3, 0.4]);
        let orders = [0, 1, 3, 6];
        let together = RingKernel::new(20.0, &orders);
        let mut all = [[Complex64::new(0.0, 0.0); 2]; 4];
        together.element(&mut all, x, a, b, 0);
        for (pair, order) in all.iter().zip(orders) {
            let mut one = [[Complex64::new(0.0, 0.0); 2]];
            RingKernel::new(20.0, &[order]).element(&mut one, x, a, b, 0);
            for layer in 0..2 {
                let error = (one[0][layer] - pair[layer]).norm() / one[0][layer].norm();
                assert!(error < 1e-9, "order {order}, layer {layer}: {error:e}");
            }
        }
    }
}
