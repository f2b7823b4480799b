//! The automatic step meets the accuracy a sweep promises, checked by step halving over the
//! 240 cases of the paper's flats (Fig. 13's four flats × 10–200 km/h × 25, 50 and 100 kN):
//! peak force to 1e-4 and band levels to 0.01 dB up to the 10 kHz band, contact lost as often,
//! each point against itself at half the step it took (the band step, or the step of firm
//! contact where the force stayed above its floor).

use railnoise::paper;
use railnoise::scenario::Case;
use railnoise::spectrum::third_octave_bands;
use railnoise::study::{
    accurate_step_for, sweep, SweepPoint, BAND_TOLERANCE_DB, FIRM_CONTACT_FLOOR,
};
use railnoise::units::KN;

const LOADS_KN: [f64; 3] = [25.0, 50.0, 100.0];

/// Richardson's factor from a difference between steps h and h/2 to the error at h, for a
/// method of order p: 2^p/(2^p − 1). The peak converges at RK4's fourth order; the bands at
/// about order 2.5, which is the Hertz spring's f ∝ δ^{3/2} as contact is lost.
fn richardson(order: f64) -> f64 {
    2f64.powf(order) / (2f64.powf(order) - 1.0)
}

/// The sweep's points over the four flats × three loads × 10–200 km/h, case by case, load by
/// load, speed by speed, with the case each was run from.
fn points() -> Vec<(Case, SweepPoint)> {
    let bands = third_octave_bands();
    let speeds: Vec<f64> = (1..=20).map(|k| 10.0 * f64::from(k)).collect();
    let mut all = Vec::new();
    for flat in paper::fig13_flats() {
        let case = Case::reference().with_defect(flat).unwrap();
        for load_kn in LOADS_KN {
            let one = std::slice::from_ref(&case);
            let points = sweep(one, &speeds, &[load_kn], &bands, &|| {}).unwrap();
            all.extend(points.into_iter().map(|point| (case.clone(), point)));
        }
    }
    all
}

/// A point run again at half the step it took.
fn at_half_step(case: &Case, point: &SweepPoint) -> SweepPoint {
    let mut loaded = case.with_load(point.load_kn * KN).unwrap();
    loaded.options.time_step = Some(0.5 * point.time_step);
    let (speed, load) = ([point.speed_kmh], [point.load_kn]);
    sweep(&[loaded], &speed, &load, &third_octave_bands(), &|| {})
        .unwrap()
        .remove(0)
}

#[test]
fn the_automatic_step_meets_the_tolerances_by_step_halving() {
    let points = points();
    assert_eq!(points.len(), 240);
    let band_step = accurate_step_for(&third_octave_bands()).unwrap();
    let (mut peak, mut band, mut worst) = (0.0f64, 0.0f64, String::new());
    let mut firm = 0;
    for (case, a) in &points {
        let b = &at_half_step(case, a);
        let case = format!("{} at {} km/h, {} kN", a.defect, a.speed_kmh, a.load_kn);
        // A point at the longer step of firm contact never came near losing it.
        if a.time_step > band_step {
            firm += 1;
            let least = a.summary.min_force / (a.load_kn * KN);
            assert!(least >= FIRM_CONTACT_FLOOR, "{case}: {least} W");
        }
        assert_eq!(
            a.summary.loss_of_contact_count(),
            b.summary.loss_of_contact_count(),
            "{case}"
        );
        let relative = (a.summary.peak_force / b.summary.peak_force - 1.0).abs();
        peak = peak.max(relative * richardson(4.0));
        for (x, y) in a.spectra.bands.iter().zip(&b.spectra.bands) {
            let pairs = [
                (x.force_db(), y.force_db()),
                (x.equivalent_roughness_db(), y.equivalent_roughness_db()),
            ];
            for (p, q) in pairs {
                if p.is_finite() && q.is_finite() && (p - q).abs() * richardson(2.5) > band {
                    band = (p - q).abs() * richardson(2.5);
                    worst = format!("{case}, {} Hz band", x.band.nominal);
                }
            }
        }
    }
    eprintln!(
        "estimated errors at the automatic step: peak {peak:.2e}, bands {band:.4} dB ({worst}); \
         {firm} points at the step of firm contact"
    );
    // The low speeds below the onset of loss of contact (11 points at 100 kN, 17 in all).
    assert!(firm >= 10, "{firm} points at the step of firm contact");
    // The tolerances of a sweep's outputs.
    assert!(peak <= 1e-4, "peak {peak}");
    assert!(band <= BAND_TOLERANCE_DB, "{band} dB at {worst}");
}
