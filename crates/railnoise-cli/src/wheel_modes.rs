//! `railnoise wheel-modes`: the wheel's modes from its finite-element model (section 6.2).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use railnoise::scenario::ModalWheelSpec;
use railnoise::wheel::{ModalWheel, ModeFamily};

use crate::load::{located, parse_scenario, read_named, ScenarioText};
use crate::output::Outputs;
use crate::wheel_receptance::{modal_wheel_curves, paper_wheels, receptance_csv, receptance_plot};
use railnoise_plot::chart::{render, Figure, Panel, Series};
use railnoise_plot::mesh_figure;

/// The paper's wheel radius, for a run without a scenario [m].
pub(crate) const DEFAULT_RADIUS: f64 = 0.46;

/// Runs the command and writes its outputs to `out`.
pub fn wheel_modes(scenario: Option<&Path>, out: &Path) -> Result<()> {
    let input = ScenarioText::read_optional(scenario)?;
    let (source, wheel, outputs) = solved(input.as_ref(), true)?;
    let header = format!(
        "{source}: {} modes below {} Hz (each n ≥ 1 mode is a pair), wheel mass {:.1} kg",
        wheel.modes.len(),
        wheel.frequency_limit,
        wheel.wheel_mass
    );
    outputs.write_and_report(out, [header, mode_table(&wheel)])
}

/// The files of `railnoise wheel-modes` for a scenario (the UIC 920 mm preset for `None`):
/// `modes.csv`, `modes.json`, `modal_wheel_receptance.csv`, and with `figures` the plots.
///
/// # Errors
/// A wheel that cannot be meshed or solved, or modal data that cannot be read.
pub fn wheel_modes_outputs(scenario: Option<&ScenarioText>, figures: bool) -> Result<Outputs> {
    Ok(solved(scenario, figures)?.2)
}

/// The scenario's modal wheel solved (or read), its name and its files.
fn solved(scenario: Option<&ScenarioText>, figures: bool) -> Result<(String, ModalWheel, Outputs)> {
    let (source, spec, radius, directory) = match scenario {
        Some(input) => {
            let (source, scenario) = parse_scenario(input)?;
            let radius = scenario.wheel_radius_or_default();
            (
                source,
                scenario.modal_wheel,
                radius,
                input.directory.clone(),
            )
        }
        None => (
            "UIC 920 mm freight wheel preset".to_string(),
            ModalWheelSpec::default(),
            DEFAULT_RADIUS,
            PathBuf::new(),
        ),
    };
    let read_file = |name: &str| read_named(&directory, "modes_file", name);
    let mesh = if spec.from_file() {
        None
    } else {
        Some(located(&source, spec.model(radius))?.mesh)
    };
    let wheel = solve(&spec, radius, &read_file).with_context(|| format!("in {source}"))?;
    let mut outputs = Outputs::new(figures);
    outputs.add("modes.csv", modes_csv(&wheel)?);
    outputs.add("modes.json", wheel.to_json()? + "\n");
    outputs.add_figure_with("wheel_mode_frequencies", || frequencies_plot(&wheel))?;
    let mut curves = modal_wheel_curves(&wheel);
    curves.extend(paper_wheels());
    // Not `wheel_receptance`: `railnoise wheel` writes that name with other columns.
    outputs.add("modal_wheel_receptance.csv", receptance_csv(&curves)?);
    outputs.add_figure_with("modal_wheel_receptance", || receptance_plot(&curves))?;
    if let Some(mesh) = &mesh {
        let title = format!("{source}: {} elements", mesh.elements.len());
        outputs.add_figure_with("wheel_mesh", || mesh_figure(mesh, &title))?;
    }
    // The curves borrow the wheel.
    drop(curves);
    Ok((source, wheel, outputs))
}

/// Solves the model with a progress bar over the circumferential orders.
pub(crate) fn solve(
    spec: &ModalWheelSpec,
    radius: f64,
    read_file: &dyn Fn(&str) -> Result<String, String>,
) -> Result<ModalWheel> {
    let orders = spec.max_order.unwrap_or(10) as usize + 1;
    let template = "{bar:40} order {pos}/{len}, {elapsed} elapsed";
    let progress = crate::progress::bar(orders, template, true);
    let wheel = spec.modal_wheel(radius, read_file, &mut |_| progress.inc(1));
    progress.finish_and_clear();
    Ok(wheel?)
}

/// A family as `modes.csv` spells it.
pub(crate) fn family(family: ModeFamily) -> &'static str {
    match family {
        ModeFamily::Axial => "axial",
        ModeFamily::Radial => "radial",
        ModeFamily::Circumferential => "circumferential",
    }
}

fn modes_csv(wheel: &ModalWheel) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "n",
        "frequency_hz",
        "family",
        "nodal_circles",
        "loss_factor",
        "radial_at_contact",
        "axial_at_contact",
        "circumferential_at_contact",
    ])?;
    for m in &wheel.modes {
        writer.write_record([
            m.order.to_string(),
            m.natural_frequency.to_string(),
            family(m.family).to_string(),
            m.nodal_circles.to_string(),
            m.loss_factor.to_string(),
            m.contact_shape.radial.to_string(),
            m.contact_shape.axial.to_string(),
            m.contact_shape.circumferential.to_string(),
        ])?;
    }
    Ok(writer.into_inner()?)
}

/// Modes by order and family, frequencies in hertz.
fn mode_table(wheel: &ModalWheel) -> String {
    let highest = wheel.modes.iter().map(|m| m.order).max().unwrap_or(0);
    let mut text = format!(
        "{:>3}  {:<28} {:<28} {:<28}\n",
        "n", "axial [Hz]", "radial [Hz]", "circumferential [Hz]"
    );
    for n in 0..=highest {
        let list = |f: ModeFamily| {
            let items: Vec<String> = wheel
                .modes
                .iter()
                .filter(|m| m.order == n && m.family == f)
                .map(|m| format!("{:.0}", m.natural_frequency))
                .collect();
            if items.is_empty() {
                "–".to_string()
            } else {
                items.join(", ")
            }
        };
        text.push_str(&format!(
            "{n:>3}  {:<28} {:<28} {:<28}\n",
            list(ModeFamily::Axial),
            list(ModeFamily::Radial),
            list(ModeFamily::Circumferential)
        ));
    }
    text.trim_end().to_string()
}

fn frequencies_plot(wheel: &ModalWheel) -> Result<Figure> {
    let series = [
        ModeFamily::Axial,
        ModeFamily::Radial,
        ModeFamily::Circumferential,
    ]
    .into_iter()
    .map(|f| {
        let modes: Vec<_> = wheel.modes.iter().filter(|m| m.family == f).collect();
        Series::points(
            format!("{} modes", family(f)),
            modes.iter().map(|m| f64::from(m.order)).collect(),
            modes.iter().map(|m| m.natural_frequency).collect(),
        )
    })
    .collect();
    let panel = Panel {
        title: "Natural frequencies by circumferential order".into(),
        x_label: "number of nodal diameters n".into(),
        y_label: "natural frequency [Hz]".into(),
        log_x: false,
        series,
    };
    render(&[panel], 800, 460)
}
