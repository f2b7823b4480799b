//! Closed-form radiation efficiencies of the sphere and the infinite cylinder, the oracles of
//! the boundary-element models.

use num_complex::Complex64;

use super::special::{hankel2_0, hankel2_1, spherical_hankel2_derivative};

/// σ of the spherical-harmonic surface velocity of degree `degree` on a sphere, at
/// ka = `ka`, referred to the sphere's area and the mean-square normal velocity:
/// σ_n = 1/((ka)² |h_n⁽²⁾′(ka)|²) (Junger and Feit, *Sound, Structures and Their
/// Interaction*, §10.2). Independent of the circumferential order of the harmonic.
pub fn sphere_efficiency(degree: usize, ka: f64) -> f64 {
    1.0 / (ka * ka * spherical_hankel2_derivative(degree, ka).norm_sqr())
}

/// σ of the surface velocity ∝ cos nθ on an infinite circular cylinder, at ka = `ka`, per
/// unit length, referred to the circumference and the mean-square normal velocity:
/// σ_n = 2/(π ka |H_n⁽²⁾′(ka)|²) (Junger and Feit, §4.2).
pub fn cylinder_efficiency(order: usize, ka: f64) -> f64 {
    2.0 / (std::f64::consts::PI * ka * hankel2_derivative(order, ka).norm_sqr())
}

/// H_n⁽²⁾′(x) = H_{n−1} − (n/x) H_n (−H₁ for n = 0), H_n by the upward recurrence
/// H_{n+1} = (2n/x) H_n − H_{n−1}, stable for the growing Y part.
fn hankel2_derivative(order: usize, x: f64) -> Complex64 {
    let (mut previous, mut current) = (hankel2_0(x), hankel2_1(x));
    if order == 0 {
        return -current;
    }
    for n in 1..order {
        let next = current * (2.0 * n as f64 / x) - previous;
        previous = current;
        current = next;
    }
    previous - current * (order as f64 / x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_oracles_give_the_issue_values() {
        // mpmath to 16 digits; the formulas themselves are exact, so 1e-12.
        let cases = [
            (sphere_efficiency(0, 1.0), 0.5),
            (sphere_efficiency(1, 0.5), 0.015_384_615_384_615_385),
            (sphere_efficiency(2, 2.0), 0.429_530_201_342_281_87),
            (cylinder_efficiency(0, 1.0), 0.791_876_712_066_185_5),
            (cylinder_efficiency(1, 0.5), 0.197_456_957_346_690_41),
            (cylinder_efficiency(2, 2.0), 1.024_788_216_244_378_2),
        ];
        for (got, expected) in cases {
            assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
        }
    }
}
