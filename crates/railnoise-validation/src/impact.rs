//! Section 1 of the report: defect geometry, wheels, contact and the time-domain impacts
//! (paper sections 2–4).

use anyhow::Result;
use railnoise::contact::{ContactGeometry, HertzMethod};
use railnoise::geometry::{rolling_circle, SampledProfile};
use railnoise::geometry::{ChordFlat, Defect, ParabolicFlat, RailDip, WheelTrajectory};
use railnoise::interaction::{ImpactSummary, SimulationOptions, Simulator};
use railnoise::scenario::{Case, Scenario};
use railnoise::spectrum::{bands_between, Band};
use railnoise::wheel::LumpedWheel;

use crate::claim::{Claim, Criterion};
use crate::{impact_runs, Section};
use railnoise_plot::chart::{receptance_svg, render_svg, Panel, ReceptanceCurve, Series, Stroke};

const RADIUS: f64 = 0.46;
const TAU: f64 = std::f64::consts::TAU;

/// The paper's flats as section 4.3 and Fig. 13 give them: (label, depth, length).
pub(crate) const FLATS: [(&str, f64, f64); 4] = [
    ("2 mm rounded flat (121 mm)", 2e-3, 0.121),
    ("1 mm rounded flat (85.8 mm)", 1e-3, 0.0858),
    ("2 mm new flat (86 mm)", 2e-3, 0.086),
    ("1 mm new flat (60.7 mm)", 1e-3, 0.0607),
];

/// The reference case with another defect.
pub(crate) fn case_with(label: &str, depth: f64, length: f64) -> Result<Case> {
    let read = |_: &str| Err("no files".to_string());
    let mut case = Scenario::reference().cases(&read)?.remove(0);
    let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS)?;
    case.trajectory = WheelTrajectory::single(Defect::RoundedFlat(flat), RADIUS)?;
    case.label = label.to_string();
    Ok(case)
}

pub(crate) fn summary(case: &Case, speed_kmh: f64, load_kn: f64) -> Result<ImpactSummary> {
    let system = case.with_load(load_kn * 1e3)?.system;
    let simulator = Simulator::new(system, SimulationOptions::summary_only())?;
    Ok(simulator.run(&case.trajectory, speed_kmh / 3.6)?.summary)
}

/// Worst |envelope of the profile − expected trajectory| over the flat and where [m].
fn envelope_error(
    profile: impl Fn(f64) -> f64,
    expected: impl Fn(f64) -> f64,
    length: f64,
) -> (f64, f64) {
    let sampled = SampledProfile::from_function(
        -0.01,
        length + 0.01,
        ((length + 0.02) / 1e-5) as usize + 1,
        profile,
    );
    (0..=2000)
        .map(|i| -0.005 + (length + 0.01) * i as f64 / 2000.0)
        .map(|z0| {
            (
                (rolling_circle(&sampled, RADIUS, z0).0 - expected(z0)).abs(),
                z0,
            )
        })
        .fold((0.0, 0.0), |w, d| if d.0 > w.0 { d } else { w })
}

/// Section 1: trajectories, wheels, contact and the time-domain runs.
pub fn section() -> Result<Section> {
    let mut s = Section::new("## 1. Wheel-flat impacts in the time domain (paper sections 2–4)");
    trajectories(&mut s)?;
    wheels(&mut s);
    contact(&mut s)?;
    impact_runs::statements(&mut s)?;
    impact_runs::onset(&mut s)?;
    impact_runs::convergence(&mut s)?;
    impact_runs::histories(&mut s)?;
    impact_runs::peak_ratios(&mut s)?;
    Ok(s)
}

/// Why the envelope may differ from eq. (4) by 2 µm.
const ROUNDED_WHY: &str = "eq. (4) is the closed form of App. A's small-angle envelope; 2 µm is \
                           0.1 % of a 2 mm flat";

fn trajectories(s: &mut Section) -> Result<()> {
    s.push("### 1.1 Wheel-centre trajectories (eqs. 1–6, Appendix A)\n\n");
    s.push(
        "The rolling-circle envelope of each closed-form profile, sampled every 10 µm, against the \
         closed-form trajectory. The closed forms make small-angle approximations; the tolerances \
         say how large those may be.\n\n",
    );
    let mut claims = Vec::new();
    for (id, depth, length) in [
        ("1.1-rounded-2mm-trajectory", 2e-3, 0.121),
        ("1.1-rounded-1mm-trajectory", 1e-3, 0.0858),
    ] {
        let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS)?;
        let (worst, at) = envelope_error(|z| flat.profile(z), |z0| flat.trajectory(z0), length);
        claims.push(
            Claim::new(
                id,
                "App. A, eq. (4)",
                format!(
                    "the rounded flat of eqs. (A1–A5), d = {} mm, l = {} mm, moves the wheel \
                     centre along eq. (4)",
                    depth * 1e3,
                    length * 1e3
                ),
            )
            .judged(
                worst * 1e6,
                format!("worst {:.3} µm at z₀ = {:.1} mm", worst * 1e6, at * 1e3),
                Criterion::Below(2.0),
                " µm",
                ROUNDED_WHY,
            ),
        );
    }
    for (id, depth) in [
        ("1.1-new-1mm-trajectory", 1e-3),
        ("1.1-new-2mm-trajectory", 2e-3),
    ] {
        let new = ParabolicFlat::new_flat(Some(depth), None, RADIUS)?;
        let exact = ChordFlat::new(depth, RADIUS)?;
        let (worst, at) = envelope_error(|z| new.profile(z), |z0| exact.trajectory(z0), new.length);
        let bound = depth * depth / RADIUS;
        claims.push(
            Claim::new(
                id,
                "eqs. (1), (3)",
                format!(
                    "the new flat of eq. (3), d = {} mm, moves the wheel centre along eq. (1) \
                     with z₀ = rθ",
                    depth * 1e3
                ),
            )
            .judged(
                worst * 1e6,
                format!("worst {:.3} µm at z₀ = {:.1} mm", worst * 1e6, at * 1e3),
                Criterion::Below((bound * 1e6 * 100.0).round() / 100.0),
                " µm",
                "d²/r: the order of the small-angle error of eq. (3)'s parabola and of z₀ = rθ",
            ),
        );
    }
    let (depth, length) = RailDip::NEWTON_CLARK;
    let dip = RailDip::new(depth, length, RADIUS)?;
    let (worst, at) = envelope_error(
        |z| dip.profile(z),
        |z0| dip.trajectory_and_slope(z0).0,
        length,
    );
    claims.push(
        Claim::new(
            "1.1-rail-dip-trajectory",
            "eqs. (5), (6)",
            format!(
                "the rail dip of eq. (5), d = {} mm, l = {} mm, moves the wheel centre along \
                 eqs. (6)",
                depth * 1e3,
                length * 1e3
            ),
        )
        .judged(
            worst * 1e6,
            format!("worst {:.5} µm at z₀ = {:.1} mm", worst * 1e6, at * 1e3),
            Criterion::Below(0.001),
            " µm",
            "eqs. (6) take θ ≈ tan θ, an error of second order in the dip's slope",
        ),
    );
    s.claims(claims);
    s.push(&format!(
        "\nEq. (1) is written in the rotation angle θ and mapped to the centre position by z₀ = rθ; \
         a rigid wheel pivoting about a corner has its centre at r sin θ instead, so the two differ \
         by up to 2d²/3r ({:.1} µm for 2 mm). The envelope reproduces the exact pivoting geometry to \
         1e-10 m (tested).\n\n![Profiles and trajectories](validation/trajectories.svg)\n\n",
        2.0 * 2e-3 * 2e-3 / (3.0 * RADIUS) * 1e6
    ));
    s.figure("trajectories.svg", trajectory_figure()?);
    Ok(())
}

fn trajectory_figure() -> Result<String> {
    let panel = |title: &str,
                 profile: &dyn Fn(f64) -> f64,
                 trajectory: &dyn Fn(f64) -> f64,
                 length: f64| {
        let z: Vec<f64> = (0..=400)
            .map(|i| -0.01 + (length + 0.02) * i as f64 / 400.0)
            .collect();
        let mm: Vec<f64> = z.iter().map(|v| v * 1e3).collect();
        Panel {
            title: title.into(),
            x_label: "position along the surface [mm]".into(),
            y_label: "depth [mm]".into(),
            log_x: false,
            series: vec![
                Series::solid(
                    "profile x_p",
                    mm.clone(),
                    z.iter().map(|&v| profile(v) * 1e3).collect(),
                ),
                Series::dashed(
                    "wheel-centre trajectory x0",
                    mm,
                    z.iter().map(|&v| trajectory(v) * 1e3).collect(),
                ),
            ],
        }
    };
    let new = ParabolicFlat::new_flat(Some(2e-3), None, RADIUS)?;
    let rounded = ParabolicFlat::rounded_flat(2e-3, 0.121, RADIUS)?;
    let dip = RailDip::new(2.15e-3, 0.150, RADIUS)?;
    render_svg(
        &[
            panel(
                "2 mm new flat (Fig. 2(b))",
                &|z| new.profile(z),
                &|z| new.trajectory(z),
                new.length,
            ),
            panel(
                "2 mm rounded flat, l = 121 mm (Fig. 3)",
                &|z| rounded.profile(z),
                &|z| rounded.trajectory(z),
                0.121,
            ),
            panel(
                "Railhead dip of eq. (5), Fig. 4",
                &|z| dip.profile(z),
                &|z| dip.trajectory_and_slope(z).0,
                0.150,
            ),
        ],
        800,
        300,
    )
}

fn band_level(wheel: &LumpedWheel, band: &Band) -> f64 {
    10.0 * band
        .log_mean(200, |f| wheel.receptance(TAU * f).norm_sqr())
        .log10()
}

fn wheels(s: &mut Section) {
    s.push("### 1.2 Wheel models (Figs. 7, 8 and 15)\n\n");
    let (two, three) = (LumpedWheel::two_mass(), LumpedWheel::three_mass());
    let extreme = |wheel: &LumpedWheel, from: f64, to: f64, largest: bool| {
        (0..=((to - from) * 100.0) as usize)
            .map(|i| from + 0.01 * i as f64)
            .map(|f| (f, wheel.receptance(TAU * f).norm()))
            .fold(
                (0.0, if largest { 0.0 } else { f64::INFINITY }),
                |b, (f, a)| {
                    if (largest && a > b.1) || (!largest && a < b.1) {
                        (f, a)
                    } else {
                        b
                    }
                },
            )
            .0
    };
    let trough = extreme(&two, 300.0, 700.0, false);
    let trough3 = extreme(&three, 300.0, 700.0, false);
    let peak = extreme(&three, 1000.0, 3000.0, true);
    let worst = bands_between(20.0, 800.0)
        .into_iter()
        .map(|b| {
            (
                (band_level(&three, &b) - band_level(&two, &b)).abs(),
                b.nominal,
            )
        })
        .fold((0.0, 0.0), |w, d| if d.0 > w.0 { d } else { w });
    s.claims(vec![
        Claim::new(
            "1.2-two-mass-trough",
            "section 3.3",
            "the two-mass wheel's receptance has its trough at ≈ 460 Hz",
        )
        .judged(
            trough,
            format!("{trough:.2} Hz"),
            Criterion::Near {
                target: 460.0,
                tolerance: 2.0,
            },
            " Hz",
            "\"≈ 460\" quotes two figures: ± 2 Hz covers its rounding",
        ),
        Claim::new(
            "1.2-three-mass-trough",
            "section 5.3, Fig. 15",
            "the three-mass wheel keeps the two-mass wheel's trough below 1 kHz",
        )
        .judged(
            trough3 - trough,
            format!("{trough3:.2} Hz ({:+.2} Hz)", trough3 - trough),
            Criterion::Near {
                target: 0.0,
                tolerance: 2.0,
            },
            " Hz",
            "the same ± 2 Hz as the two-mass trough it is to keep",
        ),
        Claim::new(
            "1.2-three-mass-resonance",
            "section 5.3",
            "the three-mass wheel's lightly damped resonance is at 1688 Hz",
        )
        .judged(
            peak,
            format!("{peak:.2} Hz"),
            Criterion::Between {
                low: 1650.0,
                high: 1720.0,
            },
            " Hz",
            "Fig. 15 gives its masses and stiffnesses to two or three figures: about ± 2 % of \
             1688 Hz (the bounds of tests/wheels.rs)",
        ),
        Claim::new(
            "1.2-wheels-agree-below-1khz",
            "Fig. 8",
            "the three-mass and two-mass wheels agree below 1 kHz (one-third octaves 20–800 Hz)",
        )
        .judged(
            worst.0,
            format!("worst {:.2} dB at {} Hz", worst.0, worst.1),
            Criterion::Below(1.0),
            " dB",
            "\"agree\" taken as less than 1 dB in every band",
        ),
    ]);
    s.push(
        "\nThe topology of Fig. 15 is derived in `docs/model.md`: the chain M_w1 – k_w1 – M_w2 – \
         k_w2 – m_w is the only arrangement of the caption's numbers that keeps the 460 Hz trough \
         and puts a lightly damped resonance at 1688 Hz.\n\n![Wheel receptances](validation/wheel_receptance.svg)\n\n",
    );
    let f: Vec<f64> = (0..=600)
        .map(|i| 10f64 * 1000f64.powf(i as f64 / 600.0))
        .collect();
    let curve = |label: &str, w: &LumpedWheel, stroke| ReceptanceCurve {
        label: label.to_string(),
        values: f.iter().map(|&v| w.receptance(TAU * v)).collect(),
        stroke,
    };
    let curves = [
        curve("two-mass wheel (Fig. 7)", &two, Stroke::Dashed),
        curve("three-mass modal wheel (Fig. 15)", &three, Stroke::Solid),
    ];
    if let Ok(svg) = receptance_svg(
        "Wheel receptance at the contact point (Fig. 8)",
        &f,
        &curves,
        false,
    ) {
        s.figure("wheel_receptance.svg", svg);
    }
}

fn contact(s: &mut Section) -> Result<()> {
    s.push("### 1.3 Hertz constant (section 4.3)\n\n");
    let sphere = ContactGeometry::wu_thompson_2002();
    let mut elliptic = sphere;
    elliptic.method = HertzMethod::Elliptic;
    let (a, b) = (
        sphere.hertz_contact()?.constant,
        elliptic.hertz_contact()?.constant,
    );
    s.push(&format!(
        "The paper gives C_H = 93.7 GN/m^1.5 for r = 0.46 m. With a UIC 60 railhead (crown radius \
         0.3 m), E = 210 GPa and ν = 0.3, the equivalent-sphere formula C_H = (4/3) E* √(R′R″)^½ \
         gives **{:.2} GN/m^1.5** ({:+.2} %), and Hertz's exact elliptical solution {:.2} GN/m^1.5 \
         ({:+.2} %). The paper's value is the former, quoted to three figures; scenario files that \
         give no constant use the former with the wheel's own radius.\n\n",
        a / 1e9,
        (a / 93.7e9 - 1.0) * 100.0,
        b / 1e9,
        (b / 93.7e9 - 1.0) * 100.0
    ));
    s.claims(vec![Claim::new(
        "1.3-hertz-constant",
        "section 4.3",
        "C_H = 93.7 GN/m^1.5 for r = 0.46 m",
    )
    .judged(
        a / 1e9,
        format!("{:.2} GN/m^1.5 (equivalent sphere)", a / 1e9),
        Criterion::Relative {
            target: 93.7,
            tolerance: 0.001,
        },
        " GN/m^1.5",
        "the paper states neither the railhead radius nor the moduli behind its \
         three-figure constant",
    )]);
    s.push("\n");
    Ok(())
}
