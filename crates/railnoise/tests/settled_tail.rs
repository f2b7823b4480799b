//! The settled tail of a sweep: a revolution stopped once its impact has died down, with the
//! rest of its contact force in closed form, gives the summary and the spectra of the whole
//! revolution integrated step by step.

use railnoise::interaction::{SimulationOptions, Simulator};
use railnoise::paper;
use railnoise::scenario::Case;
use railnoise::spectrum::third_octave_bands;
use railnoise::study::{resolving, CaseSpectra};

/// The Fig. 13 flats at 100 kN with their automatic step capped for the bands, as a sweep
/// runs them.
fn fig13_cases() -> Vec<Case> {
    let bands = third_octave_bands();
    paper::fig13_flats()
        .into_iter()
        .map(|flat| resolving(&Case::reference().with_defect(flat).unwrap(), &bands).unwrap())
        .collect()
}

fn simulator(case: &Case, closed_form_tail: bool) -> Simulator {
    let options = SimulationOptions {
        closed_form_tail,
        ..case.options.clone()
    };
    Simulator::new(case.system.clone(), options).unwrap()
}

#[test]
fn the_tail_gives_the_spectra_and_summary_of_the_whole_revolution() {
    let bands = third_octave_bands();
    let (mut worst_db, mut settled, mut steps_saved) = (0.0f64, 0, 0usize);
    let mut unsettled = Vec::new();
    let mut integrated = 0usize;
    for case in fig13_cases() {
        let (whole, short) = (simulator(&case, false), simulator(&case, true));
        for speed_kmh in (1..=20).map(|k| 10.0 * f64::from(k)) {
            let speed = speed_kmh / 3.6;
            let a = whole.run(&case.trajectory, speed).unwrap();
            let b = short.run(&case.trajectory, speed).unwrap();
            integrated += b.steps;
            assert_eq!(a.summary, b.summary, "{} at {speed_kmh} km/h", case.label);
            let Some(tail) = &b.tail else {
                unsettled.push(format!("{} at {speed_kmh} km/h", case.label));
                continue;
            };
            settled += 1;
            steps_saved += tail.samples - tail.start;
            let sa = CaseSpectra::of(&case, speed, &a, &bands).unwrap();
            let sb = CaseSpectra::of(&case, speed, &b, &bands).unwrap();
            for (x, y) in sa.bands.iter().zip(&sb.bands) {
                for (p, q) in [
                    (x.force_db(), y.force_db()),
                    (x.equivalent_roughness_db(), y.equivalent_roughness_db()),
                    (x.trajectory_db(), y.trajectory_db()),
                ] {
                    if p.is_finite() || q.is_finite() {
                        worst_db = worst_db.max((p - q).abs());
                    }
                }
            }
        }
    }
    eprintln!(
        "{settled} of 80 runs settled; {integrated} steps integrated, {steps_saved} saved; \
         worst band {worst_db:.2e} dB"
    );
    eprintln!("not settled within the revolution: {unsettled:?}");
    // The response dies down to the tail within about 40 ms of the flat: only at the top
    // speeds, whose revolution lasts 52–58 ms, may it run on to the end.
    assert!(
        unsettled
            .iter()
            .all(|case| case.contains("at 19") || case.contains("at 200")),
        "{unsettled:?}"
    );
    // The tolerance for the band levels of a settled run.
    assert!(worst_db <= 0.01, "{worst_db} dB");
}

/// The tail's force against the force of the whole revolution integrated step by step, sample
/// by sample: the root-mean-square error over the tail relative to the deviation from W.
fn tail_error(case: &Case, speed: f64) -> (f64, f64) {
    let whole = simulator(case, false).run(&case.trajectory, speed).unwrap();
    let short = simulator(case, true).run(&case.trajectory, speed).unwrap();
    let tail = short.tail.expect("a settled tail");
    // What the spectra need, and nothing else, up to where the tail takes over.
    let recorded = short.history.expect("a history");
    assert_eq!(recorded.contact_force.len(), tail.start);
    assert_eq!(recorded.trajectory.len(), tail.start);
    assert!(recorded.gap.is_empty() && recorded.wheel_velocity.is_empty());
    let force = &whole.history.expect("a history").contact_force;
    let (mut error, mut deviation) = (0.0, 0.0);
    for (k, f) in force.iter().enumerate().skip(tail.start) {
        error += (tail.force(k) - f).powi(2);
        deviation += (f - tail.load).powi(2);
    }
    let start = (force[tail.start] - tail.load) / tail.load;
    ((error / deviation).sqrt(), start)
}

#[test]
fn the_second_order_tail_follows_the_integrated_force() {
    let bands = third_octave_bands();
    let mut worst: f64 = 0.0;
    for load in [25e3, 100e3] {
        for flat in paper::fig13_flats() {
            let case = Case::reference().with_defect(flat).unwrap();
            let case = resolving(&case.with_load(load).unwrap(), &bands).unwrap();
            for speed_kmh in [10.0, 80.0, 160.0] {
                let (error, start) = tail_error(&case, speed_kmh / 3.6);
                eprintln!(
                    "{} at {speed_kmh} km/h, {load} N: tail from {start:+.2e} W, \
                     rms error {error:.2e} of the deviation",
                    case.label
                );
                worst = worst.max(error);
            }
        }
    }
    // The first-order tail from 10⁻³ W accepted ΔF/(6W) = 1.7e-4 of the deviation; the
    // second order must do as well from its few percent of W, where the first order would
    // be off by about 1e-3 (measured 3e-4 to 1.2e-3 on these runs), and a wrong second-order
    // term would be off by more. Measured: at most about 2e-5.
    assert!(worst <= 1e-3 / 6.0, "{worst}");
}

/// The largest change of a band level (force and R_eq) between two runs' spectra [dB].
fn worst_band_change(a: &CaseSpectra, b: &CaseSpectra) -> f64 {
    let mut worst: f64 = 0.0;
    for (x, y) in a.bands.iter().zip(&b.bands) {
        for (p, q) in [
            (x.force_db(), y.force_db()),
            (x.equivalent_roughness_db(), y.equivalent_roughness_db()),
        ] {
            if p.is_finite() || q.is_finite() {
                worst = worst.max((p - q).abs());
            }
        }
    }
    worst
}

#[test]
fn long_steps_through_the_decay_keep_the_bands_of_the_whole_revolution() {
    let bands = third_octave_bands();
    let (mut worst_db, mut worst_peak) = (0.0f64, 0.0f64);
    let (mut short_steps, mut long_steps) = (0, 0);
    for load in [25e3, 100e3] {
        for flat in paper::fig13_flats() {
            let case = Case::reference().with_defect(flat).unwrap();
            let case = resolving(&case.with_load(load).unwrap(), &bands).unwrap();
            let whole = simulator(&case, false);
            let short = simulator(&case, true);
            let long =
                Simulator::new(case.system.clone(), case.options.clone().for_spectra()).unwrap();
            for speed_kmh in [10.0, 50.0, 100.0, 160.0] {
                let speed = speed_kmh / 3.6;
                let a = whole.run(&case.trajectory, speed).unwrap();
                let b = short.run(&case.trajectory, speed).unwrap();
                let c = long.run(&case.trajectory, speed).unwrap();
                short_steps += b.steps;
                long_steps += c.steps;
                // The history keeps its grid up to where the tail takes over.
                let tail = c.tail.as_ref().expect("a settled tail");
                let history = c.history.as_ref().expect("a history");
                assert_eq!(history.time.len(), tail.start);
                assert!(
                    (history.time.iter().enumerate()).all(|(k, &t)| t == k as f64 * c.time_step)
                );
                let (sa, sc) = (
                    CaseSpectra::of(&case, speed, &a, &bands).unwrap(),
                    CaseSpectra::of(&case, speed, &c, &bands).unwrap(),
                );
                worst_db = worst_db.max(worst_band_change(&sa, &sc));
                let peak = c.summary.peak_force / a.summary.peak_force - 1.0;
                worst_peak = worst_peak.max(peak.abs());
                assert_eq!(
                    c.summary.losses_of_contact.len(),
                    a.summary.losses_of_contact.len(),
                    "{} at {speed_kmh} km/h, {load} N",
                    case.label
                );
            }
        }
    }
    eprintln!(
        "steps {short_steps} at the short step, {long_steps} with long steps; worst band \
         {worst_db:.2e} dB, peak {worst_peak:.1e}"
    );
    // Measured 1.6e-4 dB (the settled tail alone: 1.8e-4). A tenth of the band tolerance, so
    // that the automatic step's own error (0.0069 dB at worst) and this stay within 0.01 dB.
    assert!(worst_db <= 1e-3, "{worst_db} dB");
    // The long step is within the peak-force rule (1e-4); measured 1e-7 on the 240 cases.
    assert!(worst_peak <= 1e-5, "{worst_peak}");
    // Fewer steps: 32 % on these runs (37 % on the 160 runs of 10–200 km/h); at least 30 %.
    let fewer = 1.0 - long_steps as f64 / short_steps as f64;
    assert!(fewer >= 0.3, "{long_steps} of {short_steps}");
}
