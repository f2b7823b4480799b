//! `railnoise wheel`: the contact-point receptances of the wheel models, like Fig. 8.

use std::path::{Path, PathBuf};

use anyhow::Result;
use railnoise::scenario::{ModalWheelSpec, WheelModelName};

use crate::load::{located, parse_scenario, read_named, ScenarioText};
use crate::output::Outputs;
use crate::wheel_receptance::{
    modal_wheel_curves, paper_wheels, receptance_csv, receptance_plot, WheelCurve,
};
use railnoise_plot::Stroke;

/// Runs the command: the paper's two lumped wheels, the scenario's own chain if it has one,
/// and the modal wheel of its `[modal_wheel]` (the UIC 920 mm preset without one).
pub fn wheel(scenario: Option<&Path>, out: &Path) -> Result<()> {
    let scenario = ScenarioText::read_optional(scenario)?;
    let (outputs, report) = wheel_outputs(scenario.as_ref(), true)?;
    outputs.write_and_report(out, [report])
}

/// The file of `railnoise wheel` (with `figures`, its plot) and the line it prints.
///
/// # Errors
/// As the command's.
pub fn wheel_outputs(scenario: Option<&ScenarioText>, figures: bool) -> Result<(Outputs, String)> {
    let (source, spec, chain, radius, directory) = match scenario {
        Some(input) => {
            let (source, scenario) = parse_scenario(input)?;
            let chain = scenario
                .wheel
                .as_ref()
                .filter(|w| w.model() == WheelModelName::Chain)
                .map(|w| located(&source, w.lumped_wheel()))
                .transpose()?;
            let directory = input.directory.clone();
            let radius = scenario.wheel_radius_or_default();
            (source, scenario.modal_wheel, chain, radius, directory)
        }
        None => (
            "the paper's wheels and the UIC 920 mm preset".to_string(),
            ModalWheelSpec::default(),
            None,
            0.46,
            PathBuf::new(),
        ),
    };
    let read_file = |name: &str| read_named(&directory, "modes_file", name);
    let modal = located(&source, spec.modal_wheel(radius, &read_file, &mut |_| {}))?;
    let mut curves = paper_wheels();
    if let Some(chain) = chain {
        curves.push(WheelCurve {
            label: "the scenario's wheel chain".into(),
            key: "chain".into(),
            receptance: Box::new(move |w| chain.receptance(w)),
            stroke: Stroke::Solid,
        });
    }
    curves.extend(modal_wheel_curves(&modal).into_iter().take(1));
    let mut outputs = Outputs::new(figures);
    outputs.add("wheel_receptance.csv", receptance_csv(&curves)?);
    outputs.add_figure_with("wheel_receptance", || receptance_plot(&curves))?;
    let report = format!("receptances of {} wheel models ({source})", curves.len());
    Ok((outputs, report))
}
