//! Section 3 of the report: force spectra, equivalent roughness and the hybrid method
//! (paper sections 4.3, 5 and 6.1; Figs. 12, 16–19).

use anyhow::Result;
use railnoise::contact::ContactLaw;
use railnoise::geometry::{Defect, ParabolicFlat, WheelTrajectory};
use railnoise::hybrid::{hybrid_check, HybridComparison};
use railnoise::interaction::{simulate, LinearInteraction, Revolutions, SimulationOptions};
use railnoise::paper;
use railnoise::roughness::{ImpactSpectra, RoughnessBand};
use railnoise::scenario::{Case, Scenario};
use railnoise::spectrum::{a_weighting_db, bands_between, Band, LineSpectrum, Reference};
use railnoise::study::{hybrid_bands, run_case, CaseOutcome, HybridStudy};

use super::markdown::{verdict, Table};
use super::Section;
use railnoise_plot::{force_spectrum_plot, roughness_plot};
use railnoise_plot::{grid_plot, hybrid_plot};

const RADIUS: f64 = paper::WHEEL_RADIUS;

/// The IEC 61260-1 / IEC 61672-1 table the library is checked against.
const IEC_TABLE: &str = include_str!(
    "../../../railnoise/tests/data/iec61260_third_octave_bands_and_iec61672_A_weighting.csv"
);

/// The reference case with a new 2 mm or rounded 2 mm flat (section 4.3) under a load [kN].
fn flat_case(new: bool, load_kn: f64) -> Result<Case> {
    let read = |_: &str| Err("no files".to_string());
    let mut case = Scenario::reference()
        .cases(&read)?
        .remove(0)
        .with_load(load_kn * 1e3)?;
    let (defect, label) = if new {
        (
            Defect::NewFlat(ParabolicFlat::new_flat(Some(2e-3), Some(0.086), RADIUS)?),
            "2 mm new flat",
        )
    } else {
        (
            Defect::RoundedFlat(ParabolicFlat::rounded_flat(2e-3, 0.121, RADIUS)?),
            "2 mm rounded flat",
        )
    };
    case.trajectory = WheelTrajectory::single(defect, RADIUS)?;
    case.label = label.to_string();
    Ok(case)
}

/// The spectra of a case at a speed [km/h], labelled with the speed.
fn spectra_at(case: &Case, speed_kmh: f64) -> Result<CaseOutcome> {
    let mut outcome = run_case(
        case,
        speed_kmh / 3.6,
        &railnoise::spectrum::third_octave_bands(),
    )?;
    outcome.case.label = format!("{speed_kmh} km/h");
    Ok(outcome)
}

pub fn section() -> Result<Section> {
    let mut text = String::from("## 3. Force spectra, equivalent roughness and the hybrid method (sections 4.3, 5, 6.1)\n\n");
    let mut figures = Vec::new();
    conventions(&mut text)?;
    linear_limit(&mut text)?;
    roughness(&mut text, &mut figures)?;
    hybrid(&mut text, &mut figures)?;
    Ok(Section { text, figures })
}

fn conventions(text: &mut String) -> Result<()> {
    text.push_str("### 3.1 Spectra and bands\n\n");
    let case = flat_case(true, 100.0)?;
    let fundamental = |v: f64| v / 3.6 / (std::f64::consts::TAU * RADIUS);
    // Parseval: the bands from 1 Hz to the highest the record resolves hold every line.
    let response = simulate(
        &case.system,
        &case.trajectory,
        80.0 / 3.6,
        &SimulationOptions::default(),
    )?;
    let history = response.history.as_ref().expect("recorded");
    let period = case.trajectory.circumference() / (80.0 / 3.6);
    let spectrum =
        LineSpectrum::from_periodic_record(&history.contact_force, history.time_step(), period)?;
    let mean = history.contact_force.iter().sum::<f64>() / history.len() as f64;
    let mean_square = history
        .contact_force
        .iter()
        .map(|f| (f - mean).powi(2))
        .sum::<f64>()
        / history.len() as f64;
    let nyquist = 0.5 / history.time_step();
    let bands: Vec<Band> = bands_between(1.0, 200_000.0)
        .into_iter()
        .filter(|b| b.upper <= nyquist)
        .collect();
    let banded: f64 = spectrum
        .truncated(bands[bands.len() - 1].upper)
        .band_levels(&bands)?
        .iter()
        .map(|b| b.mean_square)
        .sum();
    let lines_above = spectrum
        .lines
        .iter()
        .enumerate()
        .skip(1)
        .filter(|(m, _)| spectrum.frequency(*m) >= bands[bands.len() - 1].upper)
        .map(|(_, a)| a.norm_sqr())
        .sum::<f64>();
    let parseval = ((banded + lines_above) / mean_square - 1.0).abs();
    let (mut edge, mut weighting) = (0.0f64, 0.0f64);
    for line in IEC_TABLE.lines().skip(2) {
        let v: Vec<f64> = line
            .split(',')
            .map(|x| x.parse().unwrap_or(f64::NAN))
            .collect();
        let band = Band::from_index(v[0] as i32);
        edge = edge
            .max((band.lower - v[3]).abs())
            .max((band.upper - v[4]).abs())
            .max((band.centre - v[2]).abs());
        // Table 3 lists the weighting at the exact mid-band frequencies under nominal labels.
        weighting = weighting.max((a_weighting_db(v[2]) - v[5]).abs());
    }
    let mut table = Table::new(&["check", "paper / standard", "railnoise", "agrees"]);
    table.row(vec![
        "fundamental at 30 km/h".into(),
        "2.88 Hz (§4.3)".into(),
        format!("{:.4} Hz", fundamental(30.0)),
        verdict((fundamental(30.0) - 2.88).abs() < 0.005),
    ]);
    table.row(vec![
        "fundamental at 120 km/h".into(),
        "11.5 Hz (§4.3)".into(),
        format!("{:.3} Hz", fundamental(120.0)),
        verdict((fundamental(120.0) - 11.5).abs() < 0.05),
    ]);
    table.row(vec![
        "Parseval: band mean squares + lines above the bands vs the record's mean square".into(),
        "equal".into(),
        format!("{parseval:.1e} relative"),
        verdict(parseval < 1e-9),
    ]);
    table.row(vec![
        "band centres and edges, 10 Hz–20 kHz".into(),
        "IEC 61260-1 (table to 4 decimals)".into(),
        format!("within {edge:.1e} Hz"),
        verdict(edge < 1e-4),
    ]);
    table.row(vec![
        "A-weighting at the mid-band frequencies".into(),
        "IEC 61672-1 Table 3 (0.1 dB)".into(),
        format!("within {weighting:.3} dB"),
        verdict(weighting <= 0.1),
    ]);
    text.push_str(&table.render());
    text.push_str("\nLine spectra are one-sided rms values of the harmonics of one revolution; conventions in `docs/model.md` §6.\n\n");
    Ok(())
}

fn linear_limit(text: &mut String) -> Result<()> {
    text.push_str(
        "### 3.2 Linear limit\n\nA linear contact spring (k_H at 100 kN) and a 0.1 mm flat: contact is \
         never lost, so the time-domain force must be eq. (9) of its own input x₀. Worst band \
         difference over 20–2000 Hz:\n\n",
    );
    let case = flat_case(false, 100.0)?;
    let stiffness = case.system.contact.linearised_stiffness(100e3)?;
    let system = case
        .system
        .clone()
        .with_contact_law(ContactLaw::Linear { stiffness })?;
    let trajectory = WheelTrajectory::single(
        Defect::RoundedFlat(ParabolicFlat::rounded_flat(1e-4, 0.086, RADIUS)?),
        RADIUS,
    )?;
    let interaction = LinearInteraction::of_system(&system)?;
    let bands = bands_between(20.0, 2000.0);
    let mut table = Table::new(&[
        "speed",
        "worst |time domain − eq. (9)|",
        "band",
        "within 0.1 dB",
    ]);
    for speed_kmh in [30.0, 80.0, 160.0] {
        let options = SimulationOptions {
            revolutions: Revolutions::UntilPeriodic {
                tolerance: 1e-6,
                max: 6,
            },
            ..SimulationOptions::default()
        };
        let response = simulate(&system, &trajectory, speed_kmh / 3.6, &options)?;
        let history = response.history.as_ref().expect("recorded");
        let spectra = ImpactSpectra::new(history, speed_kmh / 3.6, RADIUS, &interaction, &bands)?;
        let eq9 = interaction.force(&spectra.trajectory);
        let (a, b) = (spectra.force.band_levels(&bands)?, eq9.band_levels(&bands)?);
        let (error, band) = a
            .iter()
            .zip(&b)
            .filter(|(x, _)| x.lines > 0)
            .map(|(x, y)| {
                (
                    (x.level_db(Reference::Force) - y.level_db(Reference::Force)).abs(),
                    x.band.nominal,
                )
            })
            .fold((0.0, 0.0), |w, d| if d.0 > w.0 { d } else { w });
        table.row(vec![
            format!("{speed_kmh} km/h"),
            format!("{error:.1e} dB"),
            format!("{band} Hz"),
            verdict(error < 0.1),
        ]);
    }
    text.push_str(&table.render());
    text.push('\n');
    Ok(())
}

/// Smallest and largest R_eq − x₀ over bands in [low, high] with lines, and where.
fn difference_range(bands: &[RoughnessBand], low: f64, high: f64) -> ((f64, f64), (f64, f64)) {
    let d: Vec<(f64, f64)> = bands
        .iter()
        .filter(|b| b.band.nominal >= low && b.band.nominal <= high && b.force.lines > 0)
        .map(|b| {
            (
                b.equivalent_roughness_db() - b.trajectory_db(),
                b.band.nominal,
            )
        })
        .collect();
    let min = d
        .iter()
        .copied()
        .fold((f64::INFINITY, 0.0), |m, x| if x.0 < m.0 { x } else { m });
    let max = d.iter().copied().fold(
        (f64::NEG_INFINITY, 0.0),
        |m, x| if x.0 > m.0 { x } else { m },
    );
    (min, max)
}

fn roughness(text: &mut String, figures: &mut Vec<(String, String)>) -> Result<()> {
    text.push_str(
        "### 3.3 Force spectra and equivalent roughness (Figs. 12, 18, 19)\n\nNew 2 mm flat, 100 kN, \
         Fig. 6 track; R_eq = −F(α^W + α^C + α^R) (eq. 10) with the receptances of the \
         time-domain model, so that a linear run returns its input.\n\n",
    );
    let new = flat_case(true, 100.0)?;
    let rounded = flat_case(false, 100.0)?;
    let speeds = [30.0, 50.0, 80.0, 120.0];
    let new_spectra = speeds
        .iter()
        .map(|&v| spectra_at(&new, v))
        .collect::<Result<Vec<_>>>()?;
    let rounded_spectra = speeds
        .iter()
        .map(|&v| spectra_at(&rounded, v))
        .collect::<Result<Vec<_>>>()?;
    let (s30, s80) = (&new_spectra[0], &new_spectra[2]);
    let (low30, high30) = difference_range(&s30.spectra.bands, 50.0, 2500.0);
    let (low80, high80) = difference_range(&s80.spectra.bands, 50.0, 5000.0);
    let overall = |s: &CaseOutcome| {
        s.spectra.overall.equivalent_roughness_db - s.spectra.overall.trajectory_db
    };
    let mut table = Table::new(&["statement (section 6.1)", "railnoise", "agrees"]);
    table.row(vec![
        "30 km/h: R_eq very similar to x₀ (within 1 dB, 50–2500 Hz)".into(),
        format!(
            "{:+.2} dB ({} Hz) to {:+.2} dB ({} Hz)",
            low30.0, low30.1, high30.0, high30.1
        ),
        verdict(low30.0 >= -1.0 && high30.0 <= 1.0),
    ]);
    table.row(vec![
        "80 km/h: R_eq about 3–5 dB below x₀ (2–9 dB in every band, 50–5000 Hz)".into(),
        format!(
            "{:+.2} dB ({} Hz) to {:+.2} dB ({} Hz)",
            low80.0, low80.1, high80.0, high80.1
        ),
        verdict(low80.0 >= -9.0 && high80.0 <= -2.0),
    ]);
    table.row(vec![
        "80 km/h, overall 20–5000 Hz: 3–6 dB below".into(),
        format!(
            "R_eq {:.1}, x₀ {:.1} dB re 1 µm: {:+.2} dB",
            s80.spectra.overall.equivalent_roughness_db,
            s80.spectra.overall.trajectory_db,
            overall(s80)
        ),
        verdict(overall(s80) <= -3.0 && overall(s80) >= -6.0),
    ]);
    text.push_str(&table.render());
    let mut trend = Table::new(&[
        "speed",
        "force, 50 Hz band [dB re 1 N]",
        "force, 5 kHz band",
        "R_eq − x₀ overall, 20–5000 Hz",
    ]);
    for (v, s) in speeds.iter().zip(&new_spectra) {
        let level = |nominal: f64| {
            s.spectra
                .bands
                .iter()
                .find(|b| b.band.nominal == nominal)
                .map_or(f64::NAN, |b| b.force_db())
        };
        trend.row(vec![
            format!("{v} km/h"),
            format!("{:.1}", level(50.0)),
            format!("{:.1}", level(5000.0)),
            format!("{:+.2} dB", overall(s)),
        ]);
    }
    text.push_str(&format!(
        "\nAs in Fig. 12, the force below 100 Hz falls with speed and the force above 2 kHz rises, the \
         main components lying at 100–1000 Hz; the equivalent roughness falls below the input as \
         loss of contact grows:\n\n{}\n![Force spectra, new flat](validation/fig12_force_new.svg)\n\n\
         ![Force spectra, rounded flat](validation/fig12_force_rounded.svg)\n\n\
         ![Equivalent roughness at 30 km/h](validation/fig19_roughness_30.svg)\n\n\
         ![Equivalent roughness at 80 km/h](validation/fig19_roughness_80.svg)\n\n",
        trend.render()
    ));
    figures.push((
        "fig12_force_new.svg".into(),
        force_spectrum_plot(&new_spectra)?.svg,
    ));
    figures.push((
        "fig12_force_rounded.svg".into(),
        force_spectrum_plot(&rounded_spectra)?.svg,
    ));
    figures.push((
        "fig19_roughness_30.svg".into(),
        roughness_plot(std::slice::from_ref(&new_spectra[0]))?.svg,
    ));
    figures.push((
        "fig19_roughness_80.svg".into(),
        roughness_plot(std::slice::from_ref(&new_spectra[2]))?.svg,
    ));
    Ok(())
}

/// The worst |direct − hybrid| over 25–5000 Hz and its band.
fn worst_error(c: &HybridComparison) -> (f64, f64) {
    c.worst_bands(25.0, 5000.0).map_or((0.0, 0.0), |w| {
        (w.largest_error_db, w.largest_error_band_hz)
    })
}

fn hybrid(text: &mut String, figures: &mut Vec<(String, String)>) -> Result<()> {
    text.push_str(
        "### 3.4 The hybrid method against direct integration (section 5.3, Figs. 16, 17)\n\nWheel \
         velocity at the contact, one-third octaves, dB re 1e-9 m/s. Direct: eq. (8) with the \
         three-mass wheel. Hybrid: the two-mass wheel's force → R_eq → eq. (9) with the \
         three-mass wheel. Runs repeat revolutions until periodic (the modal wheel's start-up \
         transient decays in 11–23 ms on the rail; `docs/model.md` §8).\n\n",
    );
    let models = paper::hybrid_models();
    let bands = hybrid_bands();
    let fig16 = hybrid_check(&models, &paper::fig16_case(), &bands)?;
    let (worst, at) = worst_error(&fig16);
    let in_band = |lo: f64, hi: f64| {
        fig16.bands.iter().filter(move |b| {
            b.band.nominal >= lo && b.band.nominal <= hi && b.correction_db().is_finite()
        })
    };
    let resonance = fig16
        .bands
        .iter()
        .find(|b| b.band.contains(1679.0))
        .map_or(f64::NAN, |b| b.correction_db());
    let below = in_band(25.0, 800.0)
        .map(|b| b.correction_db().abs())
        .fold(0.0, f64::max);
    let mut table = Table::new(&[
        "Fig. 16 (new 2 mm flat, 50 kN, 80 km/h)",
        "paper",
        "railnoise",
        "agrees",
    ]);
    table.row(vec![
        "direct − hybrid, every band 25–5000 Hz".into(),
        "agree closely".into(),
        format!("at most {worst:.2} dB ({at} Hz band)"),
        verdict(worst <= 1.0),
    ]);
    table.row(vec![
        "correction hybrid − two-mass in the resonance band".into(),
        "up to 12 dB".into(),
        format!("{resonance:.1} dB (1600 Hz band)"),
        verdict(resonance >= 8.0),
    ]);
    table.row(vec![
        "correction below 1 kHz (bands 25–800 Hz)".into(),
        "small".into(),
        format!("at most {below:.2} dB"),
        verdict(below < 1.0),
    ]);
    text.push_str(&table.render());
    let grid: Vec<HybridComparison> = paper::fig17_grid()
        .iter()
        .map(|c| hybrid_check(&models, c, &bands))
        .collect::<Result<_, _>>()?;
    let mut grid_table = Table::new(&[
        "case (Fig. 17 grid)",
        "worst |direct − hybrid|",
        "band",
        "revolutions",
    ]);
    let mut overall = 0.0f64;
    for c in &grid {
        let (e, b) = worst_error(c);
        overall = overall.max(e);
        grid_table.row(vec![
            c.label.clone(),
            format!("{e:.2} dB"),
            format!("{b} Hz"),
            format!("{}", c.revolutions[0].max(c.revolutions[1])),
        ]);
    }
    text.push_str(&format!(
        "\nOver the Fig. 17 grid the error is at most **{overall:.2} dB** (limit 2 dB: {}):\n\n{}\n\
         The paper finds the only significant error in the band of the lightly damped resonance, \
         below 2 dB. Here the error stays below 0.5 dB in every band of every case and is largest \
         in the 1250–3150 Hz bands, usually the 2000 Hz band, where the direct response has its \
         trough above the resonance (a small absolute difference on a low level); the paper's \
         larger resonance-band error is not reproduced. An unsettled record is one explanation: \
         with a single revolution from rest the errors below 1.25 kHz reach 0.5 dB at 160 km/h.\n\n\
         ![Fig. 16](validation/fig16_hybrid.svg)\n\n![Fig. 17](validation/fig17_hybrid_grid.svg)\n\n",
        verdict(overall < 2.0),
        grid_table.render()
    ));
    let study = |comparisons| HybridStudy {
        models: models.clone(),
        comparisons,
    };
    figures.push((
        "fig16_hybrid.svg".into(),
        hybrid_plot(&study(vec![fig16]))?.svg,
    ));
    figures.push(("fig17_hybrid_grid.svg".into(), grid_plot(&study(grid))?.svg));
    Ok(())
}
