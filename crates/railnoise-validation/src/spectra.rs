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

use crate::claim::{Claim, Criterion};
use crate::markdown::Table;
use crate::Section;
use railnoise_plot::{force_spectrum_plot, roughness_plot};
use railnoise_plot::{grid_plot, hybrid_plot};

const RADIUS: f64 = paper::WHEEL_RADIUS;

/// The IEC 61260-1 / IEC 61672-1 table the library is checked against.
const IEC_TABLE: &str = include_str!(
    "../../railnoise/tests/data/iec61260_third_octave_bands_and_iec61672_A_weighting.csv"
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

/// Section 3: spectra, equivalent roughness and the hybrid method.
pub fn section() -> Result<Section> {
    let mut s = Section::new(
        "## 3. Force spectra, equivalent roughness and the hybrid method (sections 4.3, 5, 6.1)",
    );
    conventions(&mut s)?;
    linear_limit(&mut s)?;
    roughness(&mut s)?;
    hybrid(&mut s)?;
    Ok(s)
}

fn conventions(s: &mut Section) -> Result<()> {
    s.push("### 3.1 Spectra and bands\n\n");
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
        // The table's own values carry a floating-point rounding of 1e-12 relative.
        let off = |ours: f64, table: f64| (ours - table).abs() - 1e-12 * table;
        edge = edge
            .max(off(band.lower, v[3]))
            .max(off(band.upper, v[4]))
            .max(off(band.centre, v[2]));
        // Table 3 lists the weighting at the exact mid-band frequencies under nominal labels.
        weighting = weighting.max((a_weighting_db(v[2]) - v[5]).abs());
    }
    let f30 = fundamental(30.0);
    let f120 = fundamental(120.0);
    s.claims(vec![
        Claim::new(
            "3.1-fundamental-30",
            "section 4.3",
            "the fundamental at 30 km/h is 2.88 Hz",
        )
        .judged(
            f30,
            format!("{f30:.4} Hz"),
            Criterion::Near {
                target: 2.88,
                tolerance: 0.005,
            },
            " Hz",
            "half a unit in the last of the paper's three figures",
        ),
        Claim::new(
            "3.1-fundamental-120",
            "section 4.3",
            "the fundamental at 120 km/h is 11.5 Hz",
        )
        .judged(
            f120,
            format!("{f120:.3} Hz"),
            Criterion::Near {
                target: 11.5,
                tolerance: 0.05,
            },
            " Hz",
            "half a unit in the last of the paper's three figures",
        ),
        Claim::new(
            "3.1-parseval",
            "Parseval's theorem",
            "the band mean squares and the lines above the bands sum to the record's mean square",
        )
        .judged(
            parseval,
            format!("{parseval:.1e} relative"),
            Criterion::AtMost(1e-9),
            "",
            "relative; rounding of sums over some 10⁵ samples stays far below 1e-9",
        ),
        Claim::new(
            "3.1-iec-61260-bands",
            "IEC 61260-1",
            "one-third-octave centres and edges, 10 Hz–20 kHz, as the standard's table",
        )
        .judged(
            edge,
            format!("within {edge:.1e} Hz"),
            Criterion::AtMost(5e-5),
            " Hz",
            "half a unit in the table's fourth decimal",
        ),
        Claim::new(
            "3.1-iec-61672-a-weighting",
            "IEC 61672-1 Table 3",
            "A-weighting at the mid-band frequencies as the standard's table",
        )
        .judged(
            weighting,
            format!("within {weighting:.3} dB"),
            Criterion::AtMost(0.1),
            " dB",
            "the table gives 0.1 dB",
        ),
    ]);
    s.push("\nLine spectra are one-sided rms values of the harmonics of one revolution; conventions in `docs/model.md` §6.\n\n");
    Ok(())
}

fn linear_limit(s: &mut Section) -> Result<()> {
    s.push(
        "### 3.2 Linear limit\n\nA linear contact spring (k_H at 100 kN) and a 0.1 mm flat: contact is \
         never lost, so the time-domain force must be eq. (9) of its own input x₀. Worst band \
         difference over 20–2000 Hz.\n\n",
    );
    let case = flat_case(false, 100.0)?;
    let stiffness = railnoise::contact::HertzContact::default().linearised_stiffness(100e3)?;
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
    let mut claims = Vec::new();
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
        claims.push(
            Claim::new(
                match speed_kmh as u32 {
                    30 => "3.2-linear-limit-30",
                    80 => "3.2-linear-limit-80",
                    _ => "3.2-linear-limit-160",
                },
                "eq. (9)",
                format!("{speed_kmh} km/h: without loss of contact the time-domain force is eq. (9) of its input"),
            )
            .judged(
                error,
                format!("worst {error:.1e} dB ({band} Hz band)"),
                Criterion::Below(0.1),
                " dB",
                "well below the differences the paper discusses",
            ),
        );
    }
    s.claims(claims);
    s.push("\n");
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

fn roughness(s: &mut Section) -> Result<()> {
    s.push(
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
    let range = |(low, high): ((f64, f64), (f64, f64))| {
        format!(
            "{:+.2} dB ({} Hz) to {:+.2} dB ({} Hz)",
            low.0, low.1, high.0, high.1
        )
    };
    let similar = low30.0.abs().max(high30.0.abs());
    let below =
        "\"about 3–5 dB\" is the trend of Fig. 19; single bands may scatter 1 dB above and 4 dB \
                 below it";
    s.claims(vec![
        Claim::new(
            "3.3-req-30-similar",
            "section 6.1, Fig. 19",
            "30 km/h: R_eq is very similar to x₀ (bands 50–2500 Hz)",
        )
        .judged(
            similar,
            range((low30, high30)),
            Criterion::Below(1.0),
            " dB",
            "\"very similar\" taken as within 1 dB in every band",
        ),
        Claim::new(
            "3.3-req-80-below-at-most",
            "section 6.1, Fig. 19",
            "80 km/h: R_eq is about 3–5 dB below x₀ (bands 50–5000 Hz, the band closest to x₀)",
        )
        .judged(
            high80.0,
            range((low80, high80)),
            Criterion::AtMost(-2.0),
            " dB",
            below,
        ),
        Claim::new(
            "3.3-req-80-below-at-least",
            "section 6.1, Fig. 19",
            "80 km/h: R_eq is about 3–5 dB below x₀ (bands 50–5000 Hz, the band furthest below x₀)",
        )
        .judged(
            low80.0,
            range((low80, high80)),
            Criterion::AtLeast(-9.0),
            " dB",
            below,
        ),
        Claim::new(
            "3.3-req-80-overall",
            "section 6.1",
            "80 km/h, overall level 20–5000 Hz: R_eq 3–6 dB below x₀",
        )
        .judged(
            overall(s80),
            format!(
                "R_eq {:.1}, x₀ {:.1} dB re 1 µm: {:+.2} dB",
                s80.spectra.overall.equivalent_roughness_db,
                s80.spectra.overall.trajectory_db,
                overall(s80)
            ),
            Criterion::Interval {
                low: -6.0,
                high: -3.0,
            },
            " dB",
            "the paper's range",
        ),
    ]);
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
    s.push(&format!(
        "\nAs in Fig. 12, the force below 100 Hz falls with speed and the force above 2 kHz rises, the \
         main components lying at 100–1000 Hz; the equivalent roughness falls below the input as \
         loss of contact grows:\n\n{}\n![Force spectra, new flat](validation/fig12_force_new.svg)\n\n\
         ![Force spectra, rounded flat](validation/fig12_force_rounded.svg)\n\n\
         ![Equivalent roughness at 30 km/h](validation/fig19_roughness_30.svg)\n\n\
         ![Equivalent roughness at 80 km/h](validation/fig19_roughness_80.svg)\n\n",
        trend.render()
    ));
    s.figure(
        "fig12_force_new.svg",
        force_spectrum_plot(&new_spectra)?.svg,
    );
    s.figure(
        "fig12_force_rounded.svg",
        force_spectrum_plot(&rounded_spectra)?.svg,
    );
    s.figure(
        "fig19_roughness_30.svg",
        roughness_plot(std::slice::from_ref(&new_spectra[0]))?.svg,
    );
    s.figure(
        "fig19_roughness_80.svg",
        roughness_plot(std::slice::from_ref(&new_spectra[2]))?.svg,
    );
    Ok(())
}

/// The worst |direct − hybrid| over 25–5000 Hz and its band.
fn worst_error(c: &HybridComparison) -> (f64, f64) {
    c.worst_bands(25.0, 5000.0).map_or((0.0, 0.0), |w| {
        (w.largest_error_db, w.largest_error_band_hz)
    })
}

fn hybrid(s: &mut Section) -> Result<()> {
    s.push(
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
    s.claims(vec![
        Claim::new("3.4-fig16-agree", "section 5.3, Fig. 16", "new 2 mm flat, 50 kN, 80 km/h: direct and hybrid agree closely in every band 25–5000 Hz")
            .judged(
                worst,
                format!("at most {worst:.2} dB ({at} Hz band)"),
                Criterion::Below(1.0),
                " dB",
                "\"agree closely\": half the 2 dB the paper allows over its grid",
            ),
        Claim::new("3.4-fig16-resonance-correction", "section 5.3, Fig. 16", "the correction hybrid − two-mass reaches up to 12 dB in the resonance band")
            .judged(
                resonance,
                format!("{resonance:.1} dB (1600 Hz band)"),
                Criterion::AtLeast(8.0),
                " dB",
                "\"up to 12 dB\" is read from Fig. 16; 8 dB keeps the correction large",
            ),
        Claim::new("3.4-fig16-small-below-1khz", "section 5.3, Fig. 16", "the correction is small below 1 kHz (bands 25–800 Hz)")
            .judged(
                below,
                format!("at most {below:.2} dB"),
                Criterion::Below(1.0),
                " dB",
                "\"small\" taken as less than 1 dB",
            ),
    ]);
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
    let mut worst_bands = Vec::new();
    for c in &grid {
        let (e, b) = worst_error(c);
        overall = overall.max(e);
        worst_bands.push(b);
        grid_table.row(vec![
            c.label.clone(),
            format!("{e:.2} dB"),
            format!("{b} Hz"),
            format!("{}", c.revolutions[0].max(c.revolutions[1])),
        ]);
    }
    let (low_band, high_band) = (
        worst_bands.iter().copied().fold(f64::INFINITY, f64::min),
        worst_bands.iter().copied().fold(0.0, f64::max),
    );
    let in_resonance = worst_bands.iter().filter(|&&b| b == 1600.0).count();
    s.push(&format!(
        "\nOver the Fig. 17 grid the error is at most **{overall:.2} dB**:\n\n{}\n",
        grid_table.render()
    ));
    s.claims(vec![
        Claim::new("3.4-fig17-below-2db", "section 5.3, Fig. 17", "over the grid the error is below 2 dB in every band")
            .judged(
                overall,
                format!("at most {overall:.2} dB"),
                Criterion::Below(2.0),
                " dB",
                "the paper's own bound",
            ),
        Claim::new("3.4-fig17-resonance-band", "section 5.3, Fig. 17", "the only significant error is in the band of the lightly damped resonance (1600 Hz)")
            .holds(
                in_resonance * 2 > grid.len(),
                format!(
                    "largest in the 1600 Hz band in {in_resonance} of {} cases; largest bands {low_band}–{high_band} Hz",
                    grid.len()
                ),
                "the band of the largest error in most cases",
            )
            .known_disagreement(
                "the error is largest where the direct response has its trough above the \
                 resonance, a small absolute difference on a low level; an unsettled record is one \
                 explanation of the paper's larger resonance-band error",
            ),
    ]);
    s.push(&format!(
        "\nThe paper finds the only significant error in the band of the lightly damped resonance, \
         below 2 dB. Here the error is at most {overall:.2} dB in every band of every case and is \
         largest in the {low_band}–{high_band} Hz bands, where the direct response has its trough \
         above the resonance (a small absolute difference on a low level); the paper's larger \
         resonance-band error is not reproduced. An unsettled record is one explanation: with a \
         single revolution from rest the errors below 1.25 kHz grow, most at 160 km/h.\n\n\
         ![Fig. 16](validation/fig16_hybrid.svg)\n\n![Fig. 17](validation/fig17_hybrid_grid.svg)\n\n",
    ));
    let study = |comparisons| HybridStudy {
        models: models.clone(),
        comparisons,
    };
    s.figure("fig16_hybrid.svg", hybrid_plot(&study(vec![fig16]))?.svg);
    s.figure("fig17_hybrid_grid.svg", grid_plot(&study(grid))?.svg);
    Ok(())
}
