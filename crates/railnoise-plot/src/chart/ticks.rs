//! Tick labels formatted for their axis: decimals from the spacing, decades on log axes.

use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;

/// Number of tick labels asked of plotters on each axis; [`linear_ticks`] reckons with it.
pub const TICKS: usize = 10;

/// The spacing plotters will choose between the ticks of a linear axis.
pub(super) fn tick_step(low: f64, high: f64) -> f64 {
    let ticks = RangedCoordf64::from(low..high).key_points(TICKS);
    match ticks.as_slice() {
        [a, b, ..] => b - a,
        _ => (high - low).abs(),
    }
}

/// Decimals that show every multiple of `step` exactly: 0 for 1 or 20, 1 for 0.5 or 2.5, 2 for
/// 0.25.
pub(super) fn decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    (0..9)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0)
        })
        .unwrap_or(9)
}

/// A linear axis's tick label: decimals from the tick spacing, never "-0".
pub fn format_tick(value: f64, step: f64) -> String {
    let text = format!("{value:.*}", decimals(step));
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// Tick labels of a linear axis over `low..high`, with the decimals its tick spacing needs.
pub fn linear_ticks(low: f64, high: f64) -> impl Fn(&f64) -> String {
    let step = tick_step(low, high);
    move |v: &f64| format_tick(*v, step)
}

/// A log axis's tick label: "10", "100", "1000", "0.1"; from 100 000 up, "1e5".
pub fn format_log_tick(value: f64) -> String {
    if value >= 1e5 {
        let exponent = value.log10().floor();
        let mantissa = value / 10f64.powf(exponent);
        return format!(
            "{}e{exponent}",
            format_tick(mantissa, 0.1).trim_end_matches(".0")
        );
    }
    let magnitude = value.abs().log10().floor();
    // Enough decimals for two significant figures below 1, none from 1 up.
    let step = 10f64.powf(magnitude.min(0.0) - 1.0);
    let text = format_tick(value, step);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// The labelled points of a log axis over `low..high`: the decades when it spans more than
/// 2.5 of them, 1-2-5 in each decade down to 1.2 decades (a spectrum 50 Hz–10 kHz), 1-2-3-5-7
/// below (speeds 30–200 km/h), so that a short axis is never left with one or two labels.
pub fn log_key_points(low: f64, high: f64) -> Vec<f64> {
    if !(low > 0.0 && high > low && low.is_finite() && high.is_finite()) {
        return Vec::new();
    }
    let span = (high / low).log10();
    let mantissas: &[f64] = if span > 2.5 {
        &[1.0]
    } else if span > 1.2 {
        &[1.0, 2.0, 5.0]
    } else {
        &[1.0, 2.0, 3.0, 5.0, 7.0]
    };
    let first = low.log10().floor() as i32;
    let last = high.log10().ceil() as i32;
    (first..=last)
        .flat_map(|e| mantissas.iter().map(move |m| m * 10f64.powi(e)))
        .filter(|v| *v >= low * (1.0 - 1e-9) && *v <= high * (1.0 + 1e-9))
        .collect()
}
