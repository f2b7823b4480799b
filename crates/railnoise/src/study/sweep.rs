//! A sweep: every case over a grid of speeds and loads, each with the spectra of its
//! revolution (Fig. 13 and the levels of section 6.1).

use crate::error::Result;
use crate::interaction::ImpactSummary;
use crate::scenario::{naming_the_step, Case};
use crate::spectrum::Band;
use crate::study::band_step::{resolving, BandRuns};
use crate::study::CaseSpectra;
use crate::units::KN;

/// One point of a sweep: a case at one speed and load.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// The case's label.
    pub defect: String,
    /// Train speed [km/h], as asked.
    pub speed_kmh: f64,
    /// Static wheel load \[kN\], as asked.
    pub load_kn: f64,
    /// The impact summary of the last revolution.
    pub summary: ImpactSummary,
    /// The RK4 step used \[s\].
    pub time_step: f64,
    /// Revolutions integrated.
    pub revolutions: usize,
    /// The spectra of the last revolution.
    pub spectra: CaseSpectra,
}

/// Runs every case at every load \[kN\] and speed [km/h], in the order case × load × speed, and
/// calls `progress` once per point done (from any thread).
///
/// Each case keeps its own `[simulation]` settings (step, revolutions); the history of the
/// last revolution is always recorded, since the spectra need every step, up to where the
/// response has settled and the rest follows in closed form, with long steps through the decay
/// ([`SimulationOptions::for_spectra`](crate::interaction::SimulationOptions::for_spectra)).
/// What does not
/// depend on the speed (the automatic step, the modal bounds) is prepared once per case and
/// load.
///
/// # Errors
/// An invalid load; the first failing point.
pub fn sweep(
    cases: &[Case],
    speeds_kmh: &[f64],
    loads_kn: &[f64],
    bands: &[Band],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>> {
    sweep_keeping(cases, speeds_kmh, loads_kn, bands, Kept::Lines, progress)
}

/// As [`sweep`], keeping of each point's spectra only the band and overall levels: the
/// line spectra in [`CaseSpectra::spectra`] are left without lines (their fundamentals and
/// limits kept). A point's lines (K = f_u T of them, 11 700 at 10 km/h, for each of force,
/// x₀ and R_eq) are then freed as soon as its levels are taken, instead of some 0.5 MB a
/// point at low speed held to the end of the sweep.
///
/// # Errors
/// As for [`sweep`].
pub fn sweep_levels(
    cases: &[Case],
    speeds_kmh: &[f64],
    loads_kn: &[f64],
    bands: &[Band],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>> {
    sweep_keeping(cases, speeds_kmh, loads_kn, bands, Kept::Levels, progress)
}

/// What a sweep keeps of each point's spectra.
#[derive(Clone, Copy)]
enum Kept {
    Lines,
    Levels,
}

fn sweep_keeping(
    cases: &[Case],
    speeds_kmh: &[f64],
    loads_kn: &[f64],
    bands: &[Band],
    kept: Kept,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>> {
    let resolved = cases
        .iter()
        .map(|case| resolving(case, bands))
        .collect::<Result<Vec<_>>>()?;
    // Each case and load prepared on its own thread: an equilibrium and a settle bound apiece.
    let pairs: Vec<(&Case, f64)> = resolved
        .iter()
        .flat_map(|case| loads_kn.iter().map(move |&load_kn| (case, load_kn)))
        .collect();
    let prepared = super::map_in_order(&pairs, |&(case, load_kn)| {
        let loaded = case.with_load(load_kn * KN)?;
        // The spectra need the force and x₀ of the whole revolution, which the settled tail
        // gives in closed form once the impact has died down.
        let options = loaded.options.clone().for_spectra();
        let runs = BandRuns::new(&loaded, bands, options).map_err(naming_the_step)?;
        Ok((loaded, load_kn, runs))
    })?;
    // Run a speed's cases and loads one after the other: they share the revolution's count of
    // steps, so the spectra's transform plans, chirp values, line factors and (where the
    // records' lengths agree) filter kept per thread serve them all. The points are returned
    // case by case, load by load, speed by speed.
    let (cases_len, loads, speeds) = (cases.len(), loads_kn.len(), speeds_kmh.len());
    let points: Vec<(usize, &Case, &BandRuns, f64, f64)> = (0..speeds)
        .flat_map(|s| (0..cases_len).flat_map(move |c| (0..loads).map(move |l| (c, s, l))))
        .map(|(c, s, l)| {
            let (case, load_kn, runs) = &prepared[c * loads + l];
            let returned_at = (c * loads + l) * speeds + s;
            (returned_at, case, runs, *load_kn, speeds_kmh[s])
        })
        .collect();
    let one = |&(at, case, runs, load_kn, speed_kmh): &(usize, &Case, &BandRuns, f64, f64)| {
        let point = run_point(case, runs, load_kn, speed_kmh, bands, kept);
        progress();
        point.map(|point| (at, point))
    };
    let mut run = super::map_in_order(&points, one)?;
    run.sort_unstable_by_key(|&(at, _)| at);
    Ok(run.into_iter().map(|(_, point)| point).collect())
}

fn run_point(
    case: &Case,
    runs: &BandRuns,
    load_kn: f64,
    speed_kmh: f64,
    bands: &[Band],
    kept: Kept,
) -> Result<SweepPoint> {
    // Divided, not multiplied by 1/3.6: the speeds of a sweep and of `run` agree to the bit.
    let speed = speed_kmh / 3.6;
    let response = runs.run(&case.trajectory, speed)?;
    let mut spectra = CaseSpectra::of(case, speed, &response, bands)?;
    if let Kept::Levels = kept {
        spectra.spectra.drop_lines();
    }
    if let Some(history) = response.history {
        history.recycle();
    }
    Ok(SweepPoint {
        defect: case.label.clone(),
        speed_kmh,
        load_kn,
        summary: response.summary,
        time_step: response.time_step,
        revolutions: response.revolutions,
        spectra,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper;
    use crate::spectrum::third_octave_bands;

    #[test]
    fn points_come_case_by_case_load_by_load_speed_by_speed() {
        let bands = third_octave_bands();
        let flats = paper::fig13_flats();
        let cases: Vec<Case> = (flats[..2].iter())
            .map(|flat| Case::reference().with_defect(flat.clone()).unwrap())
            .collect();
        let (speeds, loads) = ([150.0, 180.0], [50.0, 100.0]);
        let points = sweep_levels(&cases, &speeds, &loads, &bands, &|| {}).unwrap();
        let order: Vec<(&str, f64, f64)> = (points.iter())
            .map(|p| (p.defect.as_str(), p.load_kn, p.speed_kmh))
            .collect();
        let (a, b) = (cases[0].label.as_str(), cases[1].label.as_str());
        let expected = [
            (a, 50.0, 150.0),
            (a, 50.0, 180.0),
            (a, 100.0, 150.0),
            (a, 100.0, 180.0),
            (b, 50.0, 150.0),
            (b, 50.0, 180.0),
            (b, 100.0, 150.0),
            (b, 100.0, 180.0),
        ];
        assert_eq!(order, expected);
        // Each point is its own run, whatever ran beside it.
        let alone = sweep_levels(&cases[1..], &speeds[1..], &loads[..1], &bands, &|| {}).unwrap();
        assert_eq!(points[5].summary, alone[0].summary);
        assert_eq!(points[5].spectra.bands, alone[0].spectra.bands);
    }

    #[test]
    fn a_sweep_of_levels_has_the_levels_of_a_whole_sweep_and_no_lines() {
        let bands = third_octave_bands();
        let case = Case::reference()
            .with_defect(paper::fig13_flats()[0].clone())
            .unwrap();
        let (speeds, loads) = ([30.0, 120.0], [50.0]);
        let whole = sweep(std::slice::from_ref(&case), &speeds, &loads, &bands, &|| {}).unwrap();
        let levels = sweep_levels(&[case], &speeds, &loads, &bands, &|| {}).unwrap();
        for (w, l) in whole.iter().zip(&levels) {
            assert_eq!(w.summary, l.summary);
            assert_eq!(w.spectra.bands, l.spectra.bands);
            assert_eq!(w.spectra.overall, l.spectra.overall);
            let (kept, dropped) = (&w.spectra.spectra, &l.spectra.spectra);
            assert!(kept.equivalent_roughness.lines.len() > 100);
            for spectrum in [
                &dropped.force,
                &dropped.trajectory,
                &dropped.equivalent_roughness,
            ] {
                assert!(spectrum.lines.is_empty());
            }
            assert_eq!(kept.force.fundamental, dropped.force.fundamental);
        }
    }
}
