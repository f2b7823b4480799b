//! Prints the modes of the UIC 920 mm preset below 6 kHz and their convergence under mesh
//! refinement, as markdown tables (`docs/wheel-modes.md` is generated with the same tables by
//! `cargo run --release -p railnoise-validation -- --out docs`).
//!
//! `cargo run --release -p railnoise --example wheel_modes > /tmp/tables.md`; with the argument
//! `corners`, the study of which corners limit the convergence rate instead (about 30 s).

use railnoise::wheel::fe::{
    mesh, modal_analysis, HubBoundary, Material, ModalOptions, WheelSection,
};
use railnoise::wheel::{ModalWheel, ModeFamily};
use railnoise::Result;

fn family(f: ModeFamily) -> &'static str {
    match f {
        ModeFamily::Axial => "axial",
        ModeFamily::Radial => "radial",
        ModeFamily::Circumferential => "circumferential",
    }
}

fn analyse(h: f64, options: &ModalOptions) -> Result<ModalWheel> {
    let section = WheelSection::uic_920_freight().outline()?;
    modal_analysis(&mesh(&section, h)?, &Material::steel(), options)
}

fn overview(wheel: &ModalWheel) {
    println!("| n | axial [Hz] (nodal circles) | radial [Hz] | circumferential [Hz] |");
    println!("|---|---|---|---|");
    let highest = wheel.modes.iter().map(|m| m.order).max().unwrap_or(0);
    for n in 0..=highest {
        let list = |fam: ModeFamily, circles: bool| {
            let items: Vec<String> = wheel
                .modes
                .iter()
                .filter(|m| m.order == n && m.family == fam)
                .map(|m| {
                    if circles {
                        format!("{:.0} ({})", m.natural_frequency, m.nodal_circles)
                    } else {
                        format!("{:.0}", m.natural_frequency)
                    }
                })
                .collect();
            if items.is_empty() {
                "–".to_string()
            } else {
                items.join(", ")
            }
        };
        println!(
            "| {n} | {} | {} | {} |",
            list(ModeFamily::Axial, true),
            list(ModeFamily::Radial, false),
            list(ModeFamily::Circumferential, false)
        );
    }
}

fn detail(wheel: &ModalWheel) {
    println!(
        "| n | family | nodal circles | f [Hz] | U (radial) | W (axial) | V (circumferential) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for m in &wheel.modes {
        let s = m.contact_shape;
        println!(
            "| {} | {} | {} | {:.1} | {:+.4} | {:+.4} | {:+.4} |",
            m.order,
            family(m.family),
            m.nodal_circles,
            m.natural_frequency,
            s.radial,
            s.axial,
            s.circumferential
        );
    }
}

fn convergence() -> Result<()> {
    let sizes = [
        0.02,
        0.02 / 2f64.sqrt(),
        0.01,
        0.01 / 2f64.sqrt(),
        0.005,
        0.005 / 2f64.sqrt(),
    ];
    let options = ModalOptions {
        max_order: 2,
        frequency_limit: 3500.0,
        ..ModalOptions::default()
    };
    let runs: Vec<ModalWheel> = sizes
        .iter()
        .map(|&h| analyse(h, &options))
        .collect::<Result<_>>()?;
    print!("| mode (n, family, circles) |");
    for h in sizes {
        print!(" h = {:.1} mm |", h * 1e3);
    }
    println!();
    println!("|---|{}", "---|".repeat(sizes.len()));
    let count = runs.iter().map(|r| r.modes.len()).min().unwrap_or(0);
    // Rates from halvings of the element size (every other mesh): steps of √2 are too small
    // against the scatter of non-nested meshes.
    let mut rates = vec![Vec::new(); sizes.len() - 4];
    for i in 0..count {
        let m = &runs[0].modes[i];
        print!("| {} {} {} |", m.order, family(m.family), m.nodal_circles);
        for r in &runs {
            print!(" {:.2} |", r.modes[i].natural_frequency);
        }
        println!();
        let f: Vec<f64> = runs.iter().map(|r| r.modes[i].natural_frequency).collect();
        for (k, rate) in rates.iter_mut().enumerate() {
            let (d1, d2) = (f[k] - f[k + 2], f[k + 2] - f[k + 4]);
            rate.push((d1 / d2).log2());
        }
    }
    println!();
    println!("| meshes [mm] | median observed rate p (|Δf| ∝ h^p) | range |");
    println!("|---|---|---|");
    for (k, r) in rates.iter_mut().enumerate() {
        r.sort_by(f64::total_cmp);
        println!(
            "| {:.1}, {:.1}, {:.1} | {:.2} | {:.2} … {:.2} |",
            sizes[k] * 1e3,
            sizes[k + 2] * 1e3,
            sizes[k + 4] * 1e3,
            r[r.len() / 2],
            r[0],
            r[r.len() - 1]
        );
    }
    Ok(())
}

/// Convergence rates of the n = 0 modes from 10 to 2.5 mm for the preset, without its
/// flange, and without flange and fillets (sharp re-entrant web corners).
fn corners() -> Result<()> {
    let preset = WheelSection::uic_920_freight();
    let mut no_flange = preset.clone();
    no_flange.flange_height = 0.0;
    no_flange.flange_root_width = 0.0;
    no_flange.flange_tip_width = 0.0;
    let mut sharp = no_flange.clone();
    sharp.fillet_radius = 0.0;
    let options = ModalOptions {
        max_order: 0,
        frequency_limit: 3500.0,
        ..ModalOptions::default()
    };
    println!("| section | mode | f (2.5 mm) [Hz] | rate 20, 10, 5 mm | rate 10, 5, 2.5 mm |");
    println!("|---|---|---|---|---|");
    for (name, section) in [
        ("preset", preset),
        ("no flange", no_flange),
        ("no flange, sharp corners", sharp),
    ] {
        let outline = section.outline()?;
        let f: Vec<Vec<f64>> = [0.02, 0.01, 0.005, 0.0025]
            .iter()
            .map(|&h| {
                let wheel = modal_analysis(&mesh(&outline, h)?, &Material::steel(), &options)?;
                Ok(wheel.modes.iter().map(|m| m.natural_frequency).collect())
            })
            .collect::<Result<_>>()?;
        for (i, finest) in f[3].iter().enumerate() {
            let rate = |k: usize| ((f[k][i] - f[k + 1][i]) / (f[k + 1][i] - f[k + 2][i])).log2();
            println!(
                "| {name} | {i} | {finest:.2} | {:.2} | {:.2} |",
                rate(0),
                rate(1)
            );
        }
    }
    Ok(())
}

fn main() -> Result<()> {
    if std::env::args().any(|a| a == "corners") {
        return corners();
    }
    let fixed = analyse(0.01, &ModalOptions::default())?;
    println!(
        "Wheel mass {:.1} kg, {} modes below 6 kHz\n",
        fixed.wheel_mass,
        fixed.modes.len()
    );
    overview(&fixed);
    println!();
    detail(&fixed);
    println!();
    let axle = 600.0 - fixed.wheel_mass;
    let on_axle = analyse(
        0.01,
        &ModalOptions {
            hub: HubBoundary::Mass { mass: axle },
            max_order: 1,
            ..ModalOptions::default()
        },
    )?;
    println!("Hub on a {axle:.0} kg axle share (n = 0, 1):\n");
    detail(&on_axle);
    println!();
    convergence()
}
