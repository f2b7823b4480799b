//! Helpers for the radiation tests.

/// `count` points on the circle of `radius` about the origin, counter-clockwise.
pub fn circle(radius: f64, count: usize) -> Vec<[f64; 2]> {
    (0..count)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / count as f64;
            [radius * a.cos(), radius * a.sin()]
        })
        .collect()
}

/// The meridian of a sphere of `radius`, `[r, z]` from the south pole to the north pole.
pub fn sphere_meridian(radius: f64, count: usize) -> Vec<[f64; 2]> {
    (0..=count)
        .map(|i| {
            let polar = std::f64::consts::PI * (1.0 - i as f64 / count as f64);
            [(radius * polar.sin()).max(0.0), radius * polar.cos()]
        })
        .map(|p| if p[0] < 1e-15 { [0.0, p[1]] } else { p })
        .collect()
}

/// Relative difference a/b − 1.
pub fn relative(a: f64, b: f64) -> f64 {
    a / b - 1.0
}
