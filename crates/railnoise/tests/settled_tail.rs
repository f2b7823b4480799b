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
    for case in fig13_cases() {
        let (whole, short) = (simulator(&case, false), simulator(&case, true));
        for speed_kmh in (1..=20).map(|k| 10.0 * f64::from(k)) {
            let speed = speed_kmh / 3.6;
            let a = whole.run(&case.trajectory, speed).unwrap();
            let b = short.run(&case.trajectory, speed).unwrap();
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
        "{settled} of 80 runs settled; {steps_saved} steps saved; worst band {worst_db:.2e} dB"
    );
    eprintln!("not settled within the revolution: {unsettled:?}");
    // The response dies down within about 50 ms of the flat: only at the top speeds, whose
    // revolution lasts 52–58 ms, may it run on to the end.
    assert!(
        unsettled
            .iter()
            .all(|case| case.contains("at 19") || case.contains("at 200")),
        "{unsettled:?}"
    );
    // The tolerance for the band levels of a settled run.
    assert!(worst_db <= 0.01, "{worst_db} dB");
}
