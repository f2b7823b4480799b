//! Section 1 of the report: defect geometry, wheels, contact and the time-domain impacts
//! (paper sections 2–4).

use anyhow::Result;
use railnoise::contact::{ContactGeometry, HertzMethod};
use railnoise::geometry::envelope::{rolling_circle, SampledProfile};
use railnoise::geometry::{ChordFlat, Defect, ParabolicFlat, RailDip, WheelTrajectory};
use railnoise::interaction::{ImpactSummary, SimulationOptions, Simulator};
use railnoise::scenario::{Case, Scenario};
use railnoise::spectrum::{bands_between, Band};
use railnoise::wheel::LumpedWheel;

use super::markdown::{verdict, Table};
use super::{impact_runs, Section};
use railnoise_plot::chart::{receptance_svg, render_svg, Panel, ReceptanceCurve, Series, Stroke};

const RADIUS: f64 = 0.46;
const TAU: f64 = std::f64::consts::TAU;

/// The paper's flats as section 4.3 and Fig. 13 give them: (label, depth, length).
pub(super) const FLATS: [(&str, f64, f64); 4] = [
    ("2 mm rounded flat (121 mm)", 2e-3, 0.121),
    ("1 mm rounded flat (85.8 mm)", 1e-3, 0.0858),
    ("2 mm new flat (86 mm)", 2e-3, 0.086),
    ("1 mm new flat (60.7 mm)", 1e-3, 0.0607),
];

/// The reference case with another defect.
pub(super) fn case_with(label: &str, depth: f64, length: f64) -> Result<Case> {
    let read = |_: &str| Err("no files".to_string());
    let mut case = Scenario::reference().cases(&read)?.remove(0);
    let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS)?;
    case.trajectory = WheelTrajectory::single(Defect::RoundedFlat(flat), RADIUS)?;
    case.label = label.to_string();
    Ok(case)
}

pub(super) fn summary(case: &Case, speed_kmh: f64, load_kn: f64) -> Result<ImpactSummary> {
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

pub fn section() -> Result<Section> {
    let mut text =
        String::from("## 1. Wheel-flat impacts in the time domain (paper sections 2–4)\n\n");
    let mut figures = Vec::new();
    trajectories(&mut text, &mut figures)?;
    wheels(&mut text, &mut figures);
    contact(&mut text)?;
    impact_runs::statements(&mut text)?;
    impact_runs::onset(&mut text)?;
    impact_runs::convergence(&mut text)?;
    impact_runs::histories(&mut text, &mut figures)?;
    impact_runs::peak_ratios(&mut text, &mut figures)?;
    Ok(Section { text, figures })
}

fn trajectories(text: &mut String, figures: &mut Vec<(String, String)>) -> Result<()> {
    text.push_str("### 1.1 Wheel-centre trajectories (eqs. 1–6, Appendix A)\n\n");
    text.push_str(
        "The rolling-circle envelope of each closed-form profile, sampled every 10 µm, against the \
         closed-form trajectory. The closed forms make small-angle approximations; the bounds say \
         how large those may be.\n\n",
    );
    let mut table = Table::new(&[
        "profile → trajectory",
        "worst difference [µm]",
        "at z₀ [mm]",
        "bound [µm]",
        "within",
    ]);
    for (depth, length) in [(2e-3, 0.121), (1e-3, 0.0858)] {
        let flat = ParabolicFlat::rounded_flat(depth, length, RADIUS)?;
        let (worst, at) = envelope_error(|z| flat.profile(z), |z0| flat.trajectory(z0), length);
        table.row(vec![
            format!(
                "App. A (eqs. A1–A5), d = {} mm, l = {} mm → eq. (4)",
                depth * 1e3,
                length * 1e3
            ),
            format!("{:.3}", worst * 1e6),
            format!("{:.1}", at * 1e3),
            "2".into(),
            verdict(worst < 2e-6),
        ]);
    }
    for depth in [1e-3, 2e-3] {
        let new = ParabolicFlat::new_flat(Some(depth), None, RADIUS)?;
        let exact = ChordFlat::new(depth, RADIUS)?;
        let (worst, at) = envelope_error(|z| new.profile(z), |z0| exact.trajectory(z0), new.length);
        let bound = depth * depth / RADIUS;
        table.row(vec![
            format!("eq. (3), d = {} mm → eq. (1) with z₀ = rθ", depth * 1e3),
            format!("{:.3}", worst * 1e6),
            format!("{:.1}", at * 1e3),
            format!("{:.2} (d²/r)", bound * 1e6),
            verdict(worst < bound),
        ]);
    }
    let (depth, length) = RailDip::NEWTON_CLARK;
    let dip = RailDip::new(depth, length, RADIUS)?;
    let (worst, at) = envelope_error(
        |z| dip.profile(z),
        |z0| dip.trajectory_and_slope(z0).0,
        length,
    );
    table.row(vec![
        "eq. (5), d = 2.15 mm, l = 150 mm → eqs. (6)".into(),
        format!("{:.5}", worst * 1e6),
        format!("{:.1}", at * 1e3),
        "0.001 (θ ≈ tan θ, second order)".into(),
        verdict(worst < 1e-9),
    ]);
    text.push_str(&table.render());
    text.push_str(
        "\nEq. (1) is written in the rotation angle θ and mapped to the centre position by z₀ = rθ; \
         a rigid wheel pivoting about a corner has its centre at r sin θ instead, so the two differ \
         by up to 2d²/3r (5.8 µm for 2 mm). The envelope reproduces the exact pivoting geometry to \
         1e-10 m (tested).\n\n![Profiles and trajectories](validation/trajectories.svg)\n\n",
    );
    figures.push(("trajectories.svg".into(), trajectory_figure()?));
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

fn wheels(text: &mut String, figures: &mut Vec<(String, String)>) {
    text.push_str("### 1.2 Wheel models (Figs. 7, 8 and 15)\n\n");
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
    let mut table = Table::new(&["quantity", "paper", "railnoise", "agrees"]);
    table.row(vec![
        "two-mass trough".into(),
        "≈ 460 Hz (section 3.3)".into(),
        format!("{trough:.2} Hz"),
        verdict((trough - 459.0).abs() <= 2.0),
    ]);
    table.row(vec![
        "three-mass trough".into(),
        "kept below 1 kHz".into(),
        format!("{trough3:.2} Hz"),
        verdict((trough3 - 459.0).abs() <= 2.0),
    ]);
    table.row(vec![
        "three-mass light resonance".into(),
        "1688 Hz (section 5.3)".into(),
        format!("{peak:.2} Hz"),
        verdict((1650.0..=1720.0).contains(&peak)),
    ]);
    table.row(vec![
        "three-mass − two-mass, one-third octaves 20–800 Hz".into(),
        "agree below 1 kHz (Fig. 8)".into(),
        format!("worst {:.2} dB at {} Hz", worst.0, worst.1),
        verdict(worst.0 < 1.0),
    ]);
    text.push_str(&table.render());
    text.push_str(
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
        figures.push(("wheel_receptance.svg".into(), svg));
    }
}

fn contact(text: &mut String) -> Result<()> {
    text.push_str("### 1.3 Hertz constant (section 4.3)\n\n");
    let sphere = ContactGeometry::wu_thompson_2002();
    let mut elliptic = sphere;
    elliptic.method = HertzMethod::Elliptic;
    let (a, b) = (
        sphere.hertz_contact()?.constant,
        elliptic.hertz_contact()?.constant,
    );
    text.push_str(&format!(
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
    Ok(())
}
