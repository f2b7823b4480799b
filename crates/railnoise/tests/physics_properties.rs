//! Properties of every valid run (issue 9), over random plausible scenarios: flats 0.1–3 mm
//! deep with lengths from the geometry, loads 25–150 kN, speeds 10–250 km/h, the paper's wheels
//! and track.
//!
//! - the peak contact force is at least the static load (a flat unloads and then strikes);
//! - no contact force in the history is negative;
//! - the force is exactly zero at every step strictly inside a reported loss of contact, and
//!   positive at every step outside them;
//! - the summary agrees with the history: its peak is at least the largest sample and its
//!   minimum at most the smallest, losses are ordered and disjoint, each impact is the end of
//!   a loss, and the counts of `summary.json` are those of the lists.

use proptest::prelude::*;
use railnoise::scenario::Scenario;
use railnoise::study::{run_case, CaseSummary};

/// The wheel radius of the paper's UIC 920 mm wheel [m].
const RADIUS: f64 = 0.46;

/// A plausible case: the scenario text and a description for failures.
#[derive(Debug, Clone)]
struct Plausible {
    new_flat: bool,
    depth_mm: f64,
    /// The length over the new flat's chord √(8 R d), for a rounded flat.
    length_factor: f64,
    load_kn: f64,
    speed_kmh: f64,
    three_mass: bool,
}

impl Plausible {
    fn toml(&self) -> String {
        let wheel = if self.three_mass {
            "three-mass"
        } else {
            "two-mass"
        };
        let defect = if self.new_flat {
            format!("kind = \"new-flat\"\ndepth_mm = {}", self.depth_mm)
        } else {
            let chord_mm = (8.0 * RADIUS * self.depth_mm * 1e-3).sqrt() * 1e3;
            format!(
                "kind = \"rounded-flat\"\ndepth_mm = {}\nlength_mm = {}",
                self.depth_mm,
                chord_mm * self.length_factor
            )
        };
        format!(
            "speed_kmh = {}\n[vehicle]\nstatic_load_kn = {}\n[wheel]\nradius_m = {RADIUS}\n\
             model = \"{wheel}\"\n[contact]\nhertz_constant_gn_per_m1_5 = 93.7\n[track]\n\
             model = \"wu-thompson-2002\"\n[[defect]]\n{defect}\n",
            self.speed_kmh, self.load_kn
        )
    }
}

fn plausible() -> impl Strategy<Value = Plausible> {
    (
        any::<bool>(),
        0.1..3.0f64,
        1.0..1.6f64,
        25.0..150.0f64,
        10.0..250.0f64,
        any::<bool>(),
    )
        .prop_map(
            |(new_flat, depth_mm, length_factor, load_kn, speed_kmh, three_mass)| Plausible {
                new_flat,
                depth_mm,
                length_factor,
                load_kn,
                speed_kmh,
                three_mass,
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn valid_runs_keep_the_physics(case in plausible()) {
        let text = case.toml();
        let scenario = Scenario::from_toml(&text).expect("a plausible scenario parses");
        let cases = scenario.cases(&|_: &str| Err("no files".to_string())).expect("it is valid");
        let bands = scenario.spectra.bands().expect("the default bands");
        let outcome = run_case(&cases[0], case.speed_kmh / 3.6, &bands).expect("it runs");
        let summary = &outcome.response.summary;
        let history = outcome.response.history.as_ref().expect("a history");
        let force = &history.contact_force;
        let load = case.load_kn * 1e3;

        prop_assert!(summary.peak_force >= load, "peak {} N below the load {load} N", summary.peak_force);
        let (smallest, largest) = force
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &f| (lo.min(f), hi.max(f)));
        prop_assert!(smallest >= 0.0, "a negative contact force {smallest} N");
        prop_assert!(summary.peak_force >= largest * (1.0 - 1e-12), "peak {} N below a sample {largest} N", summary.peak_force);
        prop_assert!(summary.min_force <= smallest, "minimum {} N above a sample {smallest} N", summary.min_force);

        let losses = &summary.losses_of_contact;
        for pair in losses.windows(2) {
            prop_assert!(pair[0].end <= pair[1].start, "losses overlap: {:?}", pair);
        }
        for loss in losses {
            prop_assert!(loss.start <= loss.end, "a loss that ends before it starts: {loss:?}");
        }
        for (&t, &f) in history.time.iter().zip(force) {
            let inside = losses.iter().any(|l| l.start < t && t < l.end);
            let outside = losses.iter().all(|l| t < l.start || t > l.end);
            if inside {
                prop_assert!(f == 0.0, "force {f} N at {t} s, inside a loss of contact {losses:?}");
            }
            if outside {
                prop_assert!(f > 0.0, "force {f} N at {t} s, outside every loss of contact {losses:?}");
            }
        }
        prop_assert_eq!(summary.min_force == 0.0, !losses.is_empty(), "minimum {} N with {} losses", summary.min_force, losses.len());

        // Every impact is the end of a loss; only a loss still open at the end of the record
        // has none.
        let impacts = &summary.impacts;
        prop_assert!(impacts.len() == losses.len() || impacts.len() + 1 == losses.len());
        for (impact, loss) in impacts.iter().zip(losses) {
            prop_assert_eq!(impact.time, loss.end);
            prop_assert!(impact.peak_force <= summary.peak_force);
        }

        let written = CaseSummary::of(&outcome);
        prop_assert_eq!(written.loss_of_contact_count, losses.len());
        prop_assert_eq!(written.losses_of_contact.len(), losses.len());
        prop_assert_eq!(written.impact_count, impacts.len());
        let out_ms: f64 = losses.iter().map(|l| (l.end - l.start) * 1e3).sum();
        prop_assert!((written.time_out_of_contact_ms - out_ms).abs() <= 1e-9 * out_ms.max(1.0));
        prop_assert!((written.peak_force_kn - summary.peak_force / 1e3).abs() <= 1e-9 * written.peak_force_kn);
    }
}

/// The summary's minimum force sat above a sample of the history (20 782 N reported, 20 760 N
/// one step later): a step whose compression turned without reaching zero never updated the
/// minimum. A three-mass wheel on a shallow rounded flat, no loss of contact.
#[test]
fn the_minimum_force_is_at_most_every_sample() {
    let case = Plausible {
        new_flat: false,
        depth_mm: 0.1,
        length_factor: 1.39409781446202,
        load_kn: 37.423508613203104,
        speed_kmh: 19.963051849611407,
        three_mass: true,
    };
    let scenario = Scenario::from_toml(&case.toml()).unwrap();
    let cases = scenario.cases(&|_: &str| Err("no files".into())).unwrap();
    let bands = scenario.spectra.bands().unwrap();
    let outcome = run_case(&cases[0], case.speed_kmh / 3.6, &bands).unwrap();
    let summary = &outcome.response.summary;
    let history = outcome.response.history.as_ref().unwrap();
    let (index, smallest) = history
        .contact_force
        .iter()
        .copied()
        .enumerate()
        .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
    assert!(
        summary.min_force <= smallest,
        "minimum {} N at {} s; sample {smallest} N at step {index} of {}, t = {} s",
        summary.min_force,
        summary.min_force_time,
        history.len(),
        history.time[index]
    );
}
