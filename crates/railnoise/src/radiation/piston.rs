//! Rigid pistons in an infinite rigid baffle (the sleeper, and a closed-form check).
//!
//! For a baffled plane piston of uniform velocity V the Rayleigh integral gives
//! p(x) = (iωρ₀V/2π) ∫ e^{−ikR}/R dS′, so that W = ½ Re ∫ p V* dS and
//! σ = W/(ρ₀c₀ S ½|V|²) = (k/2πS) ∫_S ∫_S sin(kR)/R dS dS′ (S one face's area).

use super::quadrature::GaussRule;
use super::special::bessel_j;

/// σ of a rigid rectangular piston `length` × `width` \[m\] in a rigid baffle at wavenumber `k`
/// [rad/m], referred to its area and velocity. The fourfold integral reduces, with
/// u = x − x′ and v = y − y′, to the exact double integral
/// σ = (2k/πab) ∫₀^a ∫₀^b (a − u)(b − v) sin(k√(u² + v²))/√(u² + v²) du dv, integrated by
/// Gauss–Legendre panels no longer than a quarter wavelength.
pub fn rectangular_piston_efficiency(length: f64, width: f64, k: f64) -> f64 {
    let rule = GaussRule::new(8);
    let panels = |extent: f64| (extent * k / std::f64::consts::FRAC_PI_2).ceil().max(1.0) as usize;
    let axis = |extent: f64| -> Vec<(f64, f64)> {
        let count = panels(extent);
        let step = extent / count as f64;
        (0..count)
            .flat_map(|p| {
                rule.nodes
                    .iter()
                    .zip(&rule.weights)
                    .map(move |(t, w)| ((p as f64 + t) * step, w * step))
            })
            .collect()
    };
    let (us, vs) = (axis(length), axis(width));
    let mut sum = 0.0;
    for &(u, wu) in &us {
        for &(v, wv) in &vs {
            let r = u.hypot(v);
            // sin(kR)/R → k as R → 0 (Gauss nodes never reach R = 0; kept for safety).
            let kernel = if r > 0.0 { (k * r).sin() / r } else { k };
            sum += wu * wv * (length - u) * (width - v) * kernel;
        }
    }
    2.0 * k * sum / (std::f64::consts::PI * length * width)
}

/// σ of a rigid circular piston of `radius` \[m\] in a rigid baffle at wavenumber `k` [rad/m],
/// referred to its area and velocity: 1 − J₁(2ka)/(ka) (Kinsler et al., eq. 7.5.12).
pub fn circular_piston_efficiency(radius: f64, k: f64) -> f64 {
    let ka = k * radius;
    1.0 - bessel_j(1, 2.0 * ka) / ka
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_rectangle_radiates_like_a_point_source_in_a_baffle() {
        // Compact piston: σ → k²S/2π, with a relative correction of order (kD)²/10.
        let (a, b, k) = (0.01, 0.02, 1.0);
        let sigma = rectangular_piston_efficiency(a, b, k);
        let compact = k * k * a * b / std::f64::consts::TAU;
        assert!((sigma / compact - 1.0).abs() < 1e-4, "{sigma} vs {compact}");
    }

    #[test]
    fn a_large_rectangle_tends_to_one() {
        // kL = 2000: σ = 1 − O(1/(k·side)), within 0.5 %.
        let sigma = rectangular_piston_efficiency(2.0, 1.0, 1000.0);
        assert!((sigma - 1.0).abs() < 5e-3, "{sigma}");
    }
}
