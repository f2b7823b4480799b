//! The pipeline every front end calls: a [`Case`](crate::scenario::Case) at a speed and load →
//! its response (section 4) → the spectra of its revolution and the equivalent roughness
//! (sections 5–6.1) → overall levels and a summary in people's units.
//!
//! * [`run_case`] runs one case and returns a [`CaseOutcome`]; [`CaseSummary`] is what
//!   `summary.json` holds.
//! * [`sweep`] runs cases over speeds × loads (in parallel with the default `parallel`
//!   feature), reporting progress through a callback; [`SweepRow`] is a row of `sweep.csv`;
//!   [`sweep_levels`] keeps of each point only its levels, for sweeps of many points.
//! * [`HistoryRows`] chooses which steps of a time history an output keeps.
//! * [`hybrid_study`] runs the hybrid check of section 5.3 on a scenario's models or the paper's.
//! * [`rail_radiation`] and [`sleeper_radiation`] tabulate the radiation efficiencies of the
//!   track per band; [`wheel_radiation`] that of every wheel mode, cached as a
//!   [`WheelRadiationTable`].
//!
//! The command-line tool and the Python package are argument parsing, files and plots over
//! these functions; every number they write comes from here.
//!
//! ```
//! use railnoise::paper;
//! use railnoise::scenario::Case;
//! use railnoise::spectrum::third_octave_bands;
//! use railnoise::study::{run_case, sweep, CaseSummary};
//!
//! // The reference case (Fig. 10(b)) at 80 km/h: its summary as summary.json holds it.
//! let case = Case::reference();
//! let outcome = run_case(&case, 80.0 / 3.6, &third_octave_bands())?;
//! let summary = CaseSummary::of(&outcome);
//! assert_eq!(summary.loss_of_contact_count, 2);
//!
//! // The four flats of Fig. 13 over 10–200 km/h at 100 kN, with spectra (all cores).
//! let flats: Vec<Case> = paper::fig13_flats()
//!     .into_iter()
//!     .map(|flat| case.with_defect(flat))
//!     .collect::<Result<_, _>>()?;
//! let speeds: Vec<f64> = (1..=20).map(|i| 10.0 * i as f64).collect();
//! let points = sweep(&flats, &speeds, &[100.0], &third_octave_bands(), &|| {})?;
//! assert_eq!(points.len(), 80);
//! # Ok::<(), railnoise::Error>(())
//! ```

mod band_step;
mod hybrid;
mod noise;
mod outcome;
mod radiation;
mod rows;
mod summary;
mod sweep;
mod wheel_radiation;

pub use crate::radiation::{RadiationSettings, RailRadiationRow, SleeperRadiationRow};
pub use crate::vibration::{ModeKey, WheelRadiationRow, WheelRadiationTable};
pub use band_step::{
    accurate_step_for, firm_step_for, largest_step_for, resolving, BAND_STEP_PRODUCT,
    BAND_TOLERANCE_DB, FIRM_BAND_STEP_PRODUCT, FIRM_CONTACT_FLOOR,
};
pub use hybrid::{hybrid_bands, hybrid_case_of, hybrid_models_of, hybrid_study, HybridStudy};
pub use noise::{
    filter_name, lwa_slope, noise_sources, noise_sweep, noise_sweep_steps, sensitivity,
    slope_per_decade, speed_curve, DefectRun, NoiseBand, NoiseComponentRow, NoiseOutcome, NoiseRow,
    NoiseSetup, NoiseSource, NoiseSweepRow, SensitivityRow, SENSITIVITY_OFFSETS_MM,
    SENSITIVITY_PAD_FACTORS,
};
pub use outcome::{run_case, run_cases, CaseOutcome, CaseSpectra, OVERALL_BAND_RANGE_HZ};
pub use radiation::{radiation_bands, rail_radiation, sleeper_radiation};
pub use rows::{BandRow, HistoryRows, SweepRow, DEFAULT_HISTORY_ROWS};
pub use summary::{CaseSummary, ContactLossSummary, ImpactSummaryRow, LevelsSummary, TrackSummary};
pub use sweep::{sweep, sweep_levels, SweepPoint};
pub use wheel_radiation::{wheel_meridian, wheel_radiation};

/// `f` over `items`, in order: in parallel with the `parallel` feature, else one by one.
///
/// The error is that of the first item in order that fails, as one by one, whichever thread
/// meets a failure first: items after the first failure met so far are skipped, and those
/// before it still run, so that the lowest failing item always runs and reports.
fn map_in_order<T: Sync, R: Send>(
    items: &[T],
    f: impl Fn(&T) -> crate::Result<R> + Sync + Send,
) -> crate::Result<Vec<R>> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        use std::sync::atomic::{AtomicUsize, Ordering};
        let first_failure = AtomicUsize::new(usize::MAX);
        // One item a piece: rayon otherwise runs runs of items that no other thread can take
        // a share of, and one thread ran up to the last 11 ms of a 240-point sweep alone. The
        // items are runs of 0.3–4 ms, against some microseconds a piece for the split.
        let results: Vec<Option<crate::Result<R>>> = items
            .par_iter()
            .with_max_len(1)
            .enumerate()
            .map(|(i, item)| {
                if i > first_failure.load(Ordering::Relaxed) {
                    return None;
                }
                let result = f(item);
                if result.is_err() {
                    first_failure.fetch_min(i, Ordering::Relaxed);
                }
                Some(result)
            })
            .collect();
        results.into_iter().flatten().collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        items.iter().map(f).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;
    use std::time::Duration;

    /// Items 10 and 70 of 80 fail; the first is slow, the second fast, so that a thread
    /// meets the later failure first: the error is still item 10's, in every run (a test that
    /// tells the orders apart with two threads or more, as here and in CI).
    #[test]
    fn the_first_failure_in_order_is_reported() {
        let items: Vec<usize> = (0..80).collect();
        for _ in 0..5 {
            let error = map_in_order(&items, |&i| match i {
                10 => {
                    std::thread::sleep(Duration::from_millis(30));
                    Err(Error::Numerical(format!("item {i}")))
                }
                70 => Err(Error::Numerical(format!("item {i}"))),
                _ => Ok(i),
            })
            .unwrap_err();
            assert_eq!(
                error.to_string(),
                Error::Numerical("item 10".into()).to_string()
            );
        }
        assert_eq!(map_in_order(&items, |&i| Ok(2 * i)).unwrap()[79], 158);
    }

    /// While one thread is held up by a long item, the other takes every item left, however
    /// they were split: none waits behind the long one.
    #[cfg(feature = "parallel")]
    #[test]
    fn no_item_waits_behind_a_long_one() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let items: Vec<usize> = (0..64).collect();
        let threads = pool.install(|| {
            map_in_order(&items, |&i| {
                if i == 0 {
                    std::thread::sleep(Duration::from_millis(100));
                }
                Ok(rayon::current_thread_index())
            })
            .unwrap()
        });
        let behind: Vec<usize> = (1..items.len())
            .filter(|&i| threads[i] == threads[0])
            .collect();
        assert!(
            behind.is_empty(),
            "items {behind:?} ran after item 0 on its thread"
        );
    }
}
