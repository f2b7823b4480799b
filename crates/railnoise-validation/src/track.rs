//! Section 2 of the report: the track of section 3.2 (Table 1, Fig. 6) and its rational fit.

use std::f64::consts::TAU;

use anyhow::Result;
use num_complex::Complex64;
use railnoise::contact::HertzContact;
use railnoise::geometry::{Defect, ParabolicFlat, WheelTrajectory};
use railnoise::interaction::{CoupledSystem, SimulationOptions, Simulator};
use railnoise::track::{
    fit_track, BeamTheory, FitBand, FitCriterion, FitOptions, RationalFit, RationalReceptance,
    TrackParameters, TrackStateSpace,
};
use railnoise::track::{track_decay_rate, wave_decay_rate};
use railnoise::wheel::LumpedWheel;

use crate::claim::{Claim, Criterion};
use crate::markdown::Table;
use crate::Section;
use railnoise_plot::chart::{receptance_svg, render_svg, Panel, ReceptanceCurve, Series, Stroke};

const RADIUS: f64 = 0.46;

/// Largest |dB| and |°| of a/b over 400 log-spaced frequencies in [low, high] [Hz].
fn mismatch(
    low: f64,
    high: f64,
    a: impl Fn(f64) -> Complex64,
    b: impl Fn(f64) -> Complex64,
) -> (f64, f64) {
    let frequencies = FitBand {
        low_hz: low,
        high_hz: high,
        points: 400,
    }
    .frequencies();
    let m = railnoise::track::mismatch(&frequencies, a, b);
    (m.max_error_db, m.max_phase_error_deg)
}

/// Why the exact receptance may differ from Fig. 6's fit by 2.5 dB and 10°.
const FIT_ERROR_WHY: &str = "an order-4 fit of this track misses it by 2 dB and 9° (section 2.2): \
                             Fig. 6 can be no closer to its own track";

/// Section 2: the track of Table 1 and its rational fit.
pub fn section() -> Result<Section> {
    let mut s = Section::new("## 2. Track (paper section 3.2, Table 1, Fig. 6)");
    let track = TrackParameters::table_1();
    let paper = RationalReceptance::wu_thompson_2002();
    let exact = |f: f64| track.point_receptance(f);
    let fig6 = |f: f64| paper.receptance(TAU * f);
    let (db, deg) = mismatch(50.0, 5000.0, fig6, exact);
    let euler = TrackParameters {
        beam_theory: BeamTheory::EulerBernoulli,
        ..track.clone()
    };
    s.push(&format!(
        "### 2.1 The continuously supported track against the Fig. 6 fit\n\nThe exact point receptance \
         of the Table 1 track (Timoshenko rail, pad–sleeper–ballast, hysteretic loss factors; \
         closed form from the roots of the dispersion relation, checked against numerical \
         wavenumber integration to 5e-11 in the tests) differs from the paper's eq. (7) fit by at \
         most **{db:.2} dB and {deg:.1}°** over 50–5000 Hz. That is the paper's own fit error, so \
         Table 1 with these modelling choices is the track behind Fig. 6. An Euler–Bernoulli rail \
         misses by {:.1} dB at high frequency.\n\n",
        mismatch(50.0, 5000.0, |f| euler.point_receptance(f), exact).0
    ));
    let statement = "the eq. (7) fit of Fig. 6 describes the Table 1 track over 50–5000 Hz";
    s.claims(vec![
        Claim::new(
            "2.1-table-1-magnitude",
            "section 3.2, Table 1, Fig. 6",
            statement,
        )
        .judged(
            db,
            format!("{db:.2} dB at most"),
            Criterion::AtMost(2.5),
            " dB",
            FIT_ERROR_WHY,
        ),
        Claim::new(
            "2.1-table-1-phase",
            "section 3.2, Table 1, Fig. 6",
            statement,
        )
        .judged(
            deg,
            format!("{deg:.1}° at most"),
            Criterion::AtMost(10.0),
            "°",
            FIT_ERROR_WHY,
        ),
    ]);
    s.push("\n");
    coefficients(&mut s, &track, &paper)?;
    statics(&mut s, &track);
    high_orders(&mut s, &track)?;
    time_domain(&mut s, &track)?;
    s.figure(
        "fig6_track_receptance.svg",
        receptance_figure(&track, &paper)?,
    );
    s.figure("track_decay_rate.svg", decay_figure(&track)?);
    s.push(
        "![Track receptance](validation/fig6_track_receptance.svg)\n\n\
         ![Track decay rate](validation/track_decay_rate.svg)\n\n",
    );
    Ok(s)
}

fn fit(track: &TrackParameters, criterion: FitCriterion) -> Result<RationalFit> {
    Ok(fit_track(
        track,
        &FitBand::paper(),
        &FitOptions {
            criterion,
            ..FitOptions::default()
        },
    )?)
}

fn coefficients(
    s: &mut Section,
    track: &TrackParameters,
    paper: &RationalReceptance,
) -> Result<()> {
    s.push(
        "### 2.2 Our order-4 fit against Fig. 6\n\nOrder 4 over 50–5000 Hz, 200 log-spaced \
         samples. The paper does not say how it minimised \"the differences\"; the table shows \
         three criteria.\n\n",
    );
    let fits = [
        (
            "Sanathanan–Koerner (default)",
            fit(track, FitCriterion::SanathananKoerner)?,
        ),
        ("log least squares", fit(track, FitCriterion::LeastSquares)?),
        ("minimax", fit(track, FitCriterion::Minimax)?),
    ];
    let mut table = Table::new(&["coefficient", "Fig. 6", fits[0].0, fits[1].0, fits[2].0]);
    let names = ["b1", "b2", "b3", "b4", "a1", "a2", "a3", "a4"];
    let all = |r: &RationalReceptance| {
        r.numerator
            .iter()
            .chain(&r.denominator)
            .copied()
            .collect::<Vec<f64>>()
    };
    let theirs = all(paper);
    for (i, name) in names.iter().enumerate() {
        let mut row = vec![name.to_string(), format!("{:.3e}", theirs[i])];
        for (_, f) in &fits {
            let ours = all(&f.receptance)[i];
            row.push(format!(
                "{ours:.3e} ({:+.1} %)",
                100.0 * (ours / theirs[i] - 1.0)
            ));
        }
        table.row(row);
    }
    let mut errors = vec!["H against Fig. 6, 50–5000 Hz".to_string(), "—".to_string()];
    let mut exact_errors = vec!["H against the exact receptance".to_string()];
    let (db, deg) = mismatch(
        50.0,
        5000.0,
        |f| paper.receptance(TAU * f),
        |f| track.point_receptance(f),
    );
    exact_errors.push(format!("{db:.2} dB, {deg:.1}°"));
    for (_, f) in &fits {
        let (db, _) = mismatch(
            50.0,
            5000.0,
            |v| f.receptance.receptance(TAU * v),
            |v| paper.receptance(TAU * v),
        );
        errors.push(format!("{db:.2} dB"));
        exact_errors.push(format!(
            "{:.2} dB ({:.2} rms), {:.1}°",
            f.report.max_error_db, f.report.rms_error_db, f.report.max_phase_error_deg
        ));
    }
    table.row(errors);
    table.row(exact_errors);
    s.push(&table.render());
    let sk = &fits[0].1.receptance;
    let worst = all(sk)
        .iter()
        .zip(&theirs)
        .map(|(a, b)| (a / b - 1.0).abs())
        .fold(0.0, f64::max);
    let sk_report = &fits[0].1.report;
    let a1 = |f: &RationalFit| f.receptance.denominator[0];
    s.push(&format!(
        "\nThe fixed point of Sanathanan and Koerner's linearised iteration with relative weights \
         reproduces every coefficient of Fig. 6 within **{:.1} %** and, against the exact \
         receptance, the paper's own error profile ({:.1} dB, {:.2} dB rms, {:.0}° against Fig. \
         6's {db:.1} dB and {deg:.0}°). The optimum of the log error is an equally good \
         description of the track (its H is as close to Fig. 6's) but puts a₁, the sum of the \
         four poles' bandwidths, {:.0} % higher: the coefficients of an order-4 fit are poorly \
         determined and only H is well defined. The default is the criterion that reproduces the \
         paper.\n\n",
        100.0 * worst,
        sk_report.max_error_db,
        sk_report.rms_error_db,
        sk_report.max_phase_error_deg,
        100.0 * (a1(&fits[1].1) / a1(&fits[0].1) - 1.0),
    ));
    s.claims(vec![Claim::new(
        "2.2-fig-6-coefficients",
        "Fig. 6, eq. (7)",
        "an order-4 fit of the Table 1 track over 50–5000 Hz has Fig. 6's coefficients",
    )
    .judged(
        100.0 * worst,
        format!("every coefficient within {:.1} %", 100.0 * worst),
        Criterion::AtMost(10.0),
        " %",
        "the coefficients of an order-4 fit are poorly determined (a₁ moves by 10 % between \
         equally good criteria): 10 % tells the paper's fit from any other",
    )]);
    s.push("\n");
    Ok(())
}

fn statics(s: &mut Section, track: &TrackParameters) {
    let k = track.foundation_stiffness(0.0);
    let ei = Complex64::new(
        track.rail_youngs_modulus * track.rail_second_moment_of_area,
        0.0,
    ) * Complex64::new(1.0, track.rail_loss_factor);
    let beta = (k / (4.0 * ei)).powf(0.25);
    let winkler = beta / (2.0 * k);
    let eb = TrackParameters {
        beam_theory: BeamTheory::EulerBernoulli,
        ..track.clone()
    }
    .point_receptance(0.0);
    let timoshenko = track.point_receptance(0.0);
    let excess = timoshenko.norm() / winkler.norm() - 1.0;
    s.push(&format!(
        "### 2.3 Static limit\n\nAt 0 Hz the Euler–Bernoulli variant equals the Winkler-beam \
         closed form β/(2k), β⁴ = k/(4EI), to {:.1e} (complex k and EI of the damped layers). The \
         Timoshenko rail does **not** tend to β/(2k) within 2 %: it is **{:.1} %** more \
         compliant, because Table 1's κ = 0.4 makes the rail soft in shear and the shear \
         deflection adds to the bending one. Its static receptance equals the closed form of a \
         Timoshenko beam on a Winkler foundation, (1/√k + a/√EI)/(2√(ka + 2√(EI k))) with \
         a = EI/κGA, to rounding (tested); with a shear-stiff rail it tends to β/(2k) (tested). \
         The 2 % expectation holds only for κGA far above Table 1's.\n\n",
        (eb - winkler).norm() / winkler.norm(),
        100.0 * excess
    ));
}

fn high_orders(s: &mut Section, track: &TrackParameters) -> Result<()> {
    s.push(
        "### 2.4 Beyond the paper: higher orders\n\nMinimax fits (stable, every pole above a tenth \
         of the band's lowest frequency), largest magnitude and phase error against the exact \
         receptance:\n\n",
    );
    let mut table = Table::new(&["order", "20–5000 Hz", "100–5000 Hz"]);
    let mut reached = (false, false);
    for order in [4, 6, 8, 10] {
        let mut row = vec![order.to_string()];
        for (i, low) in [20.0, 100.0].into_iter().enumerate() {
            let band = FitBand {
                low_hz: low,
                high_hz: 5000.0,
                points: 300,
            };
            let options = FitOptions {
                order,
                criterion: FitCriterion::Minimax,
                tolerance_db: 10.0,
            };
            let r = fit_track(track, &band, &options)?.report;
            let ok = r.max_error_db <= TARGET_DB && r.max_phase_error_deg <= TARGET_DEG;
            if i == 0 {
                reached.0 |= ok
            } else {
                reached.1 |= ok
            }
            row.push(format!(
                "{:.2} dB, {:.1}°",
                r.max_error_db, r.max_phase_error_deg
            ));
        }
        table.row(row);
    }
    s.push(&table.render());
    s.push("\n");
    let statement = |band: &str| {
        format!("a rational fit of order ≤ 10 is within {TARGET_DB} dB and {TARGET_DEG}° of the exact receptance over {band}")
    };
    let why =
        "a target of railnoise beyond the paper: the accuracy of the track's one-third-octave \
               levels that the noise model needs";
    s.claims(vec![
        Claim::new(
            "2.4-order-10-from-20-hz",
            "beyond the paper",
            statement("20–5000 Hz"),
        )
        .holds(reached.0, "not reached at orders 4–10 (table)", why)
        .known_disagreement(
            "hysteretic damping has no causal time-domain counterpart; the 20 Hz end is out \
                 of reach by principle, not by order (below)",
        ),
        Claim::new(
            "2.4-order-10-from-100-hz",
            "beyond the paper",
            statement("100–5000 Hz"),
        )
        .holds(reached.1, "reached (table)", why),
    ]);
    s.push(&format!(
        "\nBelow 100 Hz the frequency-independent loss factors (η_b = 1) give the exact receptance a \
         phase of about −30° over a nearly flat magnitude down to 0 Hz ({:.0}° at 10 Hz). No causal \
         system does that: a stable real rational function has a real H(0) and obeys the \
         gain–phase relation, so it can approach that phase only with poles and zeros below the \
         band, and poles near 0 Hz make the static deflection W·H(0) meaningless. Hysteretic \
         damping has no causal time-domain counterpart; with it, the 20 Hz end of the target is \
         out of reach by principle, not by order.\n\n",
        track.point_receptance(10.0).arg().to_degrees()
    ));
    Ok(())
}

/// The accuracy asked of the higher-order fits: magnitude [dB] and phase [°].
const TARGET_DB: f64 = 0.5;
const TARGET_DEG: f64 = 3.0;

fn peak(track: TrackStateSpace, depth: f64, length: f64, speed_kmh: f64) -> Result<f64> {
    let system = CoupledSystem::new(
        LumpedWheel::two_mass(),
        track,
        HertzContact::default(),
        100e3,
    )?;
    let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS)?;
    let trajectory = WheelTrajectory::single(Defect::RoundedFlat(flat), RADIUS)?;
    Ok(Simulator::new(system, SimulationOptions::summary_only())?
        .run(&trajectory, speed_kmh / 3.6)?
        .summary
        .peak_force)
}

fn time_domain(s: &mut Section, track: &TrackParameters) -> Result<()> {
    s.push(
        "### 2.5 The fitted track in the time domain\n\nPeak contact force, W = 100 kN, two-mass \
         wheel:\n\n",
    );
    let fig6 = RationalReceptance::wu_thompson_2002().state_space();
    let own = fit(track, FitCriterion::SanathananKoerner)?
        .receptance
        .state_space();
    let band = FitBand {
        low_hz: 20.0,
        high_hz: 5000.0,
        points: 300,
    };
    let options = FitOptions {
        order: 10,
        criterion: FitCriterion::Minimax,
        tolerance_db: 1.5,
    };
    let high = fit_track(track, &band, &options)?.modal_state_space();
    let mut table = Table::new(&[
        "flat",
        "speed",
        "Fig. 6 [kN]",
        "own order 4",
        "order 10, 20–5000 Hz (modal form)",
    ]);
    let mut claims = Vec::new();
    let mut raised: Vec<(f64, f64)> = Vec::new();
    for (name, depth, length) in [("2 mm rounded", 2e-3, 0.121), ("2 mm new", 2e-3, 0.086)] {
        for speed in [30.0, 80.0] {
            let a = peak(fig6.clone(), depth, length, speed)?;
            let b = peak(own.clone(), depth, length, speed)?;
            let c = peak(high.clone(), depth, length, speed)?;
            table.row(vec![
                name.into(),
                format!("{speed} km/h"),
                format!("{:.1}", a / 1e3),
                format!("{:.1} kN ({:+.2} %)", b / 1e3, 100.0 * (b / a - 1.0)),
                format!("{:.1} kN ({:+.2} %)", c / 1e3, 100.0 * (c / a - 1.0)),
            ]);
            raised.push((speed, 100.0 * (c / a - 1.0)));
            claims.push(own_fit_claim(name, speed, a, b));
        }
    }
    s.push(&table.render());
    s.push("\n");
    s.claims(claims);
    let range = |speed: f64| {
        let r: Vec<f64> = raised
            .iter()
            .filter(|x| x.0 == speed)
            .map(|x| x.1)
            .collect();
        let (lo, hi) = (
            r.iter().copied().fold(f64::INFINITY, f64::min),
            r.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        format!("{lo:.1}–{hi:.1} %")
    };
    s.push(&format!(
        "\nThe order-10 fit follows the exact receptance down to 20 Hz, where both order-4 fits \
         (the paper's and ours) are too compliant (their H(0) is {:.2e} m/N against the exact \
         {:.2e} m/N): the stiffer low-frequency track raises the slow impacts at 30 km/h by {} \
         and the 80 km/h ones by {}.\n\n",
        RationalReceptance::wu_thompson_2002()
            .receptance(0.0)
            .norm(),
        track.point_receptance(0.0).norm(),
        range(30.0),
        range(80.0)
    ));
    Ok(())
}

/// Our order-4 fit gives the peak force of Fig. 6's fit: `paper` and `own` peaks [N].
fn own_fit_claim(name: &str, speed: f64, paper: f64, own: f64) -> Claim {
    let id = match (name, speed as u32) {
        ("2 mm rounded", 30) => "2.5-own-fit-rounded-30",
        ("2 mm rounded", _) => "2.5-own-fit-rounded-80",
        (_, 30) => "2.5-own-fit-new-30",
        _ => "2.5-own-fit-new-80",
    };
    Claim::new(
        id,
        "Fig. 6, section 4.3",
        format!("{name} flat, {speed} km/h: our order-4 fit gives the peak force of Fig. 6's"),
    )
    .judged(
        100.0 * (own / paper - 1.0),
        format!("{:.1} kN against {:.1} kN", own / 1e3, paper / 1e3),
        Criterion::Near {
            target: 0.0,
            tolerance: 2.0,
        },
        " %",
        "the peak ratios of section 4.3 are quoted to two figures",
    )
}

fn receptance_figure(track: &TrackParameters, paper: &RationalReceptance) -> Result<String> {
    let own = fit(track, FitCriterion::SanathananKoerner)?.receptance;
    let f: Vec<f64> = (0..=300)
        .map(|i| 10.0 * 10f64.powf(i as f64 / 100.0))
        .collect();
    let curve = |label: &str, h: &dyn Fn(f64) -> Complex64, stroke| ReceptanceCurve {
        label: label.to_string(),
        values: f.iter().map(|&v| h(v)).collect(),
        stroke,
    };
    let curves = [
        curve(
            "exact, Table 1",
            &|v| track.point_receptance(v),
            Stroke::Solid,
        ),
        curve(
            "eq. (7), Fig. 6",
            &|v| paper.receptance(TAU * v),
            Stroke::Dashed,
        ),
        curve(
            "eq. (7), our order-4 fit",
            &|v| own.receptance(TAU * v),
            Stroke::Dashed,
        ),
    ];
    receptance_svg("Track point receptance (Fig. 6)", &f, &curves, true)
}

fn decay_figure(track: &TrackParameters) -> Result<String> {
    let f: Vec<f64> = (0..=200)
        .map(|i| 50.0 * 100f64.powf(i as f64 / 200.0))
        .collect();
    let panel = Panel {
        title: "Decay rate along the rail, Table 1 track".into(),
        x_label: "frequency [Hz]".into(),
        y_label: "decay rate [dB/m]".into(),
        log_x: true,
        series: vec![
            Series::solid(
                "track decay rate (EN 15461 positions)",
                f.clone(),
                f.iter().map(|&v| track_decay_rate(track, v)).collect(),
            ),
            Series::dashed(
                "least-attenuated wave (Im k)",
                f.clone(),
                f.iter().map(|&v| wave_decay_rate(track, v)).collect(),
            ),
        ],
    };
    render_svg(&[panel], 800, 420)
}
