//! Frequency axes for narrowband curves (receptances, as in Figs. 6 and 8).

/// Frequencies \[Hz\] from `from` to `to` inclusive, `per_decade` points per decade evenly spaced
/// in log f, anchored at `from` (the last point is `to` exactly).
///
/// # Panics
/// If `from` is not positive, `to` is below `from` or `per_decade` is zero (programming errors).
pub fn log_spaced(from: f64, to: f64, per_decade: usize) -> Vec<f64> {
    assert!(
        from > 0.0 && to >= from && per_decade > 0,
        "bad frequency axis"
    );
    if to == from {
        return vec![from];
    }
    let decades = (to / from).log10();
    let intervals = (decades * per_decade as f64).ceil().max(1.0) as usize;
    (0..=intervals)
        .map(|i| {
            if i == intervals {
                to
            } else {
                from * 10f64.powf(decades * i as f64 / intervals as f64)
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_and_spacing() {
        let f = log_spaced(10.0, 10_000.0, 100);
        assert_eq!(f.len(), 301);
        assert_eq!((f[0], f[300]), (10.0, 10_000.0));
        assert!((f[100] - 100.0).abs() < 1e-9);
        assert_eq!(log_spaced(50.0, 50.0, 10), vec![50.0]);
    }
}
