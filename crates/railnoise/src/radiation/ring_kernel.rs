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

/// The ring kernels of circumferential order `order` at wavenumber `k`.
#[derive(Debug, Clone)]
pub(crate) struct RingKernel {
    k: f64,
    order: usize,
    rule: GaussRule,
    element_rules: ElementRules,
}

impl RingKernel {
    pub(crate) fn new(k: f64, order: usize) -> RingKernel {
        RingKernel {
            k,
            order,
            rule: GaussRule::new(8),
            element_rules: ElementRules::new(),
        }
    }

    /// (g cos nφ, ∂g/∂n_y cos nφ) at x from the point of the ring at y with normal `normal`
    /// and angle φ, given s = sin²(φ/2).
    fn point(
        &self,
        x: [f64; 2],
        y: [f64; 2],
        normal: [f64; 2],
        s: f64,
        cos_n: f64,
    ) -> (Complex64, Complex64) {
        let (dr, dz) = (x[0] - y[0], x[1] - y[1]);
        let r = (dr * dr + dz * dz + 4.0 * x[0] * y[0] * s).sqrt();
        let g = Complex64::from_polar(QUARTER_PI_INV / r, -self.k * r) * cos_n;
        // r_x cos φ − r_y = (r_x − r_y) − 2 r_x sin²(φ/2), without cancellation near φ = 0.
        let projection = normal[0] * (dr - 2.0 * x[0] * s) + normal[1] * dz;
        let h = g * Complex64::new(1.0, self.k * r) * (projection / (r * r));
        (g, h)
    }

    /// Longest φ panel for the phase kR (its rate is at most k√(r_x r_y)) and cos nφ [rad]: 5
    /// radians of either per 8-point panel, where the Gauss error of e^{iΔt} is
    /// Δ¹⁶ (8!)⁴/(17 (16!)³) ≈ 3e-12.
    fn longest_panel(&self, x: [f64; 2], y: [f64; 2]) -> f64 {
        5.0 / (self.k * (x[0] * y[0]).sqrt())
            .max(self.order as f64)
            .max(1.0)
    }

    /// The ring kernels (G_n, H_n) times r_y: per unit meridian length at y.
    fn ring(&self, x: [f64; 2], y: [f64; 2], normal: [f64; 2]) -> (Complex64, Complex64) {
        let d = (x[0] - y[0]).hypot(x[1] - y[1]);
        let width = d / (x[0] * y[0]).sqrt().max(f64::MIN_POSITIVE);
        let (g, h) = self.over_phi(x, y, normal, 0.0, width);
        (g * (2.0 * y[0]), h * (2.0 * y[0]))
    }

    /// ∫ from `start` to π of the point kernel dφ, on panels growing geometrically from
    /// `width` and no longer than [`Self::longest_panel`].
    fn over_phi(
        &self,
        x: [f64; 2],
        y: [f64; 2],
        normal: [f64; 2],
        start: f64,
        width: f64,
    ) -> (Complex64, Complex64) {
        let longest = self.longest_panel(x, y);
        let (mut g, mut h) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        let mut a = start;
        let mut step = width.max(1e-12).min(longest);
        while a < std::f64::consts::PI {
            let b = (a + step).min(std::f64::consts::PI);
            for (t, w) in self.rule.nodes.iter().zip(&self.rule.weights) {
                let phi = a + t * (b - a);
                let s = (0.5 * phi).sin().powi(2);
                let (gi, hi) = self.point(x, y, normal, s, (self.order as f64 * phi).cos());
                g += gi * (w * (b - a));
                h += hi * (w * (b - a));
            }
            a = b;
            step = (2.0 * (b - start).max(step)).min(longest);
        }
        (g, h)
    }

    /// (∫ G_n r_y dl, ∫ H_n r_y dl) over the meridian segment a–b from x, bisected as
    /// [`ElementRules`] asks.
    pub(crate) fn element(
        &self,
        x: [f64; 2],
        a: [f64; 2],
        b: [f64; 2],
        depth: usize,
    ) -> (Complex64, Complex64) {
        let length = (b[0] - a[0]).hypot(b[1] - a[1]);
        let Some(rule) = self
            .element_rules
            .choose(distance_to_segment(x, a, b), length, depth)
        else {
            let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            let (g1, h1) = self.element(x, a, m, depth + 1);
            let (g2, h2) = self.element(x, m, b, depth + 1);
            return (g1 + g2, h1 + h2);
        };
        let normal = Element {
            start: a,
            end: b,
            arc_length: 0.0,
        }
        .normal();
        let (mut g, mut h) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        for (t, w) in rule.nodes.iter().zip(&rule.weights) {
            let y = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            let (gi, hi) = self.ring(x, y, normal);
            g += gi * (w * length);
            h += hi * (w * length);
        }
        (g, h)
    }

    /// The same integrals over `element` from its own midpoint: Duffy's transform on the
    /// rectangle |t| ≤ L/2, 0 ≤ φ ≤ φ₀ = min(π, L/r_x) around the singular point (two halves in
    /// t, two triangles each, the Jacobian u cancelling 1/R), panels beyond φ₀.
    pub(crate) fn self_element(&self, element: &Element) -> (Complex64, Complex64) {
        let x = element.midpoint();
        let normal = element.normal();
        let length = element.length();
        let tangent = [
            (element.end[0] - element.start[0]) / length,
            (element.end[1] - element.start[1]) / length,
        ];
        let along = |t: f64| [x[0] + t * tangent[0], x[1] + t * tangent[1]];
        let phi0 = (length / x[0]).min(std::f64::consts::PI);
        let (mut g, mut h) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        let mut add = |t: f64, phi: f64, weight: f64| {
            let y = along(t);
            let s = (0.5 * phi).sin().powi(2);
            let (gi, hi) = self.point(x, y, normal, s, (self.order as f64 * phi).cos());
            // ×2: the mirror half φ < 0; × r_y: the ring's length element.
            g += gi * (2.0 * y[0] * weight);
            h += hi * (2.0 * y[0] * weight);
        };
        for sign in [-1.0, 1.0] {
            let (a, b) = (sign * 0.5 * length, phi0);
            for (u, wu) in self.rule.nodes.iter().zip(&self.rule.weights) {
                for (v, wv) in self.rule.nodes.iter().zip(&self.rule.weights) {
                    let jacobian = (a * b * u).abs() * wu * wv;
                    add(a * u, b * u * v, jacobian);
                    add(a * u * v, b * u, jacobian);
                }
            }
        }
        if phi0 < std::f64::consts::PI {
            for (t, w) in self.rule.nodes.iter().zip(&self.rule.weights) {
                let y = along((t - 0.5) * length);
                let (gi, hi) = self.over_phi(x, y, normal, phi0, phi0);
                g += gi * (2.0 * y[0] * w * length);
                h += hi * (2.0 * y[0] * w * length);
            }
        }
        (g, h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_order_zero_static_ring_is_the_complete_elliptic_integral() {
        // G₀ at k = 0 is 4K(m)/(4π√((r_x + r_y)² + Δz²)), m = 4 r_x r_y/((r_x + r_y)² + Δz²).
        let kernel = RingKernel::new(0.0, 0);
        let (x, y) = ([1.0, 0.0], [0.8, 0.3]);
        let (g, _) = kernel.ring(x, y, [1.0, 0.0]);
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
}
