//! Static equilibrium, time-step convergence and the stability limit.

mod common;

use common::{paper_system, rounded_flat};
use railnoise::interaction::{
    automatic_time_step, simulate, stability_limit, SimulationOptions, STEP_PER_INVERSE_OMEGA,
};
use railnoise::Error;

#[test]
fn the_run_starts_at_the_exact_static_equilibrium() {
    let load = 100e3;
    let system = paper_system(load);
    let response = simulate(
        &system,
        &rounded_flat(2e-3, 0.121),
        80.0 / 3.6,
        &SimulationOptions::default(),
    )
    .unwrap();
    let history = response.history.unwrap();
    let compression = (load / 93.7e9f64).powf(2.0 / 3.0);
    let rail = load * 3.97e4 / 3.93e12;
    // Closed forms, so only rounding separates them: 1e-12 relative.
    assert!((history.contact_force[0] - load).abs() < 1e-9 * load);
    assert!(
        (-history.gap[0] - compression).abs() < 1e-12 * compression,
        "{}",
        -history.gap[0]
    );
    assert!((history.rail_displacement[0] - rail).abs() < 1e-12 * rail);
    assert!((history.wheel_displacement[0] - rail - compression).abs() < 1e-12 * rail);
}

/// Peak force of the rounded 2 mm flat at 30 km/h (no loss of contact) with step h [s].
fn peak_without_loss(h: f64) -> f64 {
    let options = SimulationOptions {
        time_step: Some(h),
        ..SimulationOptions::summary_only()
    };
    let response = simulate(
        &paper_system(100e3),
        &rounded_flat(2e-3, 0.121),
        30.0 / 3.6,
        &options,
    )
    .unwrap();
    assert_eq!(response.summary.loss_of_contact_count(), 0);
    response.summary.peak_force
}

#[test]
fn halving_the_step_shrinks_the_error_at_fourth_order() {
    // h ω_max from 1 down to 0.25: inside the asymptotic range and far above rounding.
    let base = automatic_time_step(&paper_system(100e3)).unwrap() / STEP_PER_INVERSE_OMEGA;
    let reference = peak_without_loss(base / 64.0);
    let errors: Vec<f64> = [1.0, 2.0, 4.0]
        .iter()
        .map(|d| (peak_without_loss(base / d) - reference).abs())
        .collect();
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        // RK4 and the cubic that locates the peak between steps are both fourth order; the
        // observed order of a smooth problem sits within half an order of 4.
        assert!(
            (3.5..=4.5).contains(&order),
            "observed order {order:.2} from errors {errors:?}"
        );
    }
}

#[test]
fn the_automatic_step_converges_the_peak_to_1e4() {
    let system = paper_system(100e3);
    let auto = automatic_time_step(&system).unwrap();
    for (depth, length) in [(2e-3, 0.121), (2e-3, 0.086), (1e-3, 0.0858), (1e-3, 0.0607)] {
        for speed in [30.0, 80.0, 160.0] {
            let run = |h: f64| {
                let options = SimulationOptions {
                    time_step: Some(h),
                    ..SimulationOptions::summary_only()
                };
                simulate(&system, &rounded_flat(depth, length), speed / 3.6, &options)
                    .unwrap()
                    .summary
                    .peak_force
            };
            let (coarse, fine) = (run(auto), run(auto / 8.0));
            let error = ((coarse - fine) / fine).abs();
            assert!(
                error < 1e-4,
                "{depth} m / {length} m at {speed} km/h: {error:.2e}"
            );
        }
    }
}

#[test]
fn a_step_beyond_the_stability_limit_is_refused_with_the_limit() {
    let system = paper_system(100e3);
    let limit = stability_limit(&system, 100e3).unwrap().limit;
    let options = SimulationOptions {
        time_step: Some(1.05 * limit),
        ..SimulationOptions::default()
    };
    let error = simulate(&system, &rounded_flat(2e-3, 0.121), 80.0 / 3.6, &options).unwrap_err();
    match &error {
        Error::TimeStepTooLarge { limit_us, .. } => assert!((limit_us - limit * 1e6).abs() < 1e-9),
        other => panic!("expected TimeStepTooLarge, got {other}"),
    }
    assert!(
        error
            .to_string()
            .contains(&format!("{:.4} µs", limit * 1e6)),
        "{error}"
    );
    // Just inside the limit the run is stable (and the peak-force check passes too).
    let options = SimulationOptions {
        time_step: Some(0.5 * limit),
        ..SimulationOptions::default()
    };
    assert!(simulate(&system, &rounded_flat(2e-3, 0.121), 30.0 / 3.6, &options).is_ok());
}

#[test]
fn stopping_when_settled_changes_nothing_in_the_summary() {
    // The early stop of a sweep must give the very summary of the whole revolution.
    for load in [25e3, 100e3] {
        let system = paper_system(load);
        for (depth, length) in [(2e-3, 0.121), (1e-3, 0.0607)] {
            for speed in [10.0, 40.0, 80.0, 200.0] {
                let full = SimulationOptions {
                    record_history: false,
                    ..SimulationOptions::default()
                };
                let flat = rounded_flat(depth, length);
                let a = simulate(&system, &flat, speed / 3.6, &full).unwrap();
                let b = simulate(
                    &system,
                    &flat,
                    speed / 3.6,
                    &SimulationOptions::summary_only(),
                )
                .unwrap();
                assert!(b.steps < a.steps, "{} vs {}", b.steps, a.steps);
                assert_eq!(
                    a.summary, b.summary,
                    "{depth} m flat at {speed} km/h, {load} N"
                );
            }
        }
    }
}

/// The rounded 2 mm flat at 30 km/h touches its least force where x₀ peaks, at the middle of
/// the flat: a kink of x₀, and so of the force. The monitor sees the contact at the kink with
/// each side's rate; a cubic drawn across it had put the minimum 1.03 kN (3 %) too low at a
/// 10.584 µs step.
#[test]
fn a_least_force_at_a_kink_is_found_whatever_the_step() {
    let minimum = |h: f64| {
        let options = SimulationOptions {
            time_step: Some(h),
            ..SimulationOptions::summary_only()
        };
        simulate(
            &paper_system(100e3),
            &rounded_flat(2e-3, 0.121),
            30.0 / 3.6,
            &options,
        )
        .unwrap()
        .summary
        .min_force
    };
    let reference = minimum(1.25e-6);
    for h in [2.5e-6, 5.35e-6, 10.584e-6, 10.7e-6, 14e-6] {
        // RK4's own error at these steps is below 1e-5 of the force (docs/validation.md §1.6).
        let relative = (minimum(h) / reference - 1.0).abs();
        assert!(relative < 1e-5, "h = {h}: {relative}");
    }
}
