//! `railnoise radiation`: radiation efficiencies of the rail, the sleeper and the wheel's
//! modes per band.

use std::path::{Path, PathBuf};

use anyhow::Result;
use railnoise::radiation::{outline_from_csv, uic60_outline};
use railnoise::scenario::{ModalWheelSpec, RadiationSpec};
use railnoise::study::{
    radiation_bands, rail_radiation, sleeper_radiation, RadiationSettings, RailRadiationRow,
    SleeperRadiationRow,
};
use railnoise_plot::chart::{render, Figure, Panel, Series};

use crate::load::{located, parse_scenario, read_named, ScenarioText};
use crate::output::Outputs;
use crate::wheel_modes::DEFAULT_RADIUS;
use crate::wheel_radiation::{add_outputs, table, wheel_of};

/// Runs the command and writes its outputs to `out`; `skip_wheel` leaves the wheel out.
pub fn radiation(scenario: Option<&Path>, out: &Path, skip_wheel: bool) -> Result<()> {
    let scenario = ScenarioText::read_optional(scenario)?;
    let (outputs, report) = radiation_outputs(scenario.as_ref(), skip_wheel, true)?;
    outputs.write_and_report(out, [report])
}

/// The files of `railnoise radiation` (with `figures`, its plots) and the line it prints.
///
/// # Errors
/// As the command's.
pub fn radiation_outputs(
    scenario: Option<&ScenarioText>,
    skip_wheel: bool,
    figures: bool,
) -> Result<(Outputs, String)> {
    let (source, spec, directory, wheel_spec, radius) = match scenario {
        Some(input) => {
            let (source, scenario) = parse_scenario(input)?;
            let radius = scenario.wheel_radius_or_default();
            let directory = input.directory.clone();
            (source, scenario.radiation, directory, scenario.modal_wheel, radius)
        }
        None => (
            "the default track and wheel (UIC 60 rail, 2.5 m × 0.25 m sleeper, UIC 920 mm wheel preset)"
                .to_string(),
            RadiationSpec::default(),
            PathBuf::new(),
            ModalWheelSpec::default(),
            DEFAULT_RADIUS,
        ),
    };
    let settings = located(&source, spec.settings())?;
    let (outline, rail_name) = rail_outline(&spec, &directory, &source)?;
    let bands = radiation_bands();
    let rail = located(&source, rail_radiation(&outline, &settings, &bands))?;
    let sleeper = sleeper_radiation(&settings, &bands);
    let mut outputs = Outputs::new(figures);
    outputs.add("rail_radiation.csv", rail_csv(&rail)?);
    outputs.add("sleeper_radiation.csv", sleeper_csv(&sleeper)?);
    outputs.add_figure_with("rail_radiation", || rail_plot(&rail, &rail_name, &settings))?;
    outputs.add_figure_with("sleeper_radiation", || sleeper_plot(&sleeper, &settings))?;
    let mut wheel_line = String::new();
    if !skip_wheel {
        let wheel = wheel_of(&wheel_spec, radius, &directory, &source)?;
        let table = table(
            &wheel,
            &settings,
            &bands,
            spec.radiation_file.as_deref(),
            (&directory, &source),
            false,
        )?
        .0;
        let title = format!(
            "Wheel, {} modes below {} Hz",
            wheel.modes.len(),
            wheel.frequency_limit
        );
        add_outputs(&mut outputs, &table, &title)?;
        wheel_line = format!(", and {} wheel modes", wheel.modes.len());
    }
    let report = format!(
        "{source}: {rail_name} rail and a {} m × {} m sleeper{wheel_line}, {} bands 50 Hz–10 kHz",
        settings.sleeper[0],
        settings.sleeper[1],
        bands.len()
    );
    Ok((outputs, report))
}

/// The rail outline the scenario names, or the UIC 60's, with its name.
pub(crate) fn rail_outline(
    spec: &RadiationSpec,
    directory: &Path,
    source: &str,
) -> Result<(Vec<[f64; 2]>, String)> {
    let Some(name) = &spec.rail_outline_file else {
        return Ok((uic60_outline(), "UIC 60".to_string()));
    };
    let text = read_named(directory, "rail_outline_file", name)
        .map_err(crate::InputError)
        .map_err(|e| anyhow::Error::new(e).context(format!("in {source}: [radiation]")))?;
    let place = format!("[radiation] rail_outline_file = \"{name}\"");
    let outline = located(source, outline_from_csv(&text).map_err(|e| e.within(place)))?;
    Ok((outline, name.clone()))
}

fn rail_csv(rows: &[RailRadiationRow]) -> Result<String> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for row in rows {
        writer.serialize(row)?;
    }
    Ok(String::from_utf8(writer.into_inner()?)?)
}

fn sleeper_csv(rows: &[SleeperRadiationRow]) -> Result<String> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for row in rows {
        writer.serialize(row)?;
    }
    Ok(String::from_utf8(writer.into_inner()?)?)
}

/// 10 lg σ [dB]: the way radiation efficiencies are plotted, over four decades.
fn decibels(sigma: f64) -> f64 {
    10.0 * sigma.log10()
}

fn rail_plot(
    rows: &[RailRadiationRow],
    rail: &str,
    settings: &RadiationSettings,
) -> Result<Figure> {
    let bands: Vec<f64> = rows.iter().map(|r| r.band_hz).collect();
    let curve =
        |pick: fn(&RailRadiationRow) -> f64| rows.iter().map(|r| decibels(pick(r))).collect();
    let series = vec![
        Series::solid(
            "vertical, free field",
            bands.clone(),
            curve(|r| r.vertical_free_field),
        ),
        Series::dashed(
            "lateral, free field",
            bands.clone(),
            curve(|r| r.lateral_free_field),
        ),
        Series::points(
            format!(
                "vertical, ground {} mm below the foot",
                settings.ground_distance * 1e3
            ),
            bands.clone(),
            curve(|r| r.vertical_ground),
        ),
        Series::points(
            format!(
                "lateral, ground {} mm below the foot",
                settings.ground_distance * 1e3
            ),
            bands,
            curve(|r| r.lateral_ground),
        ),
    ];
    let panel = Panel {
        title: format!(
            "{rail} rail: radiation efficiency of its rigid-body motions (ρ₀ = {} kg/m³, c₀ = {} m/s)",
            settings.medium.density, settings.medium.sound_speed
        ),
        x_label: "one-third-octave band [Hz]".into(),
        y_label: "10 lg σ [dB] (σ re perimeter and rigid-body velocity)".into(),
        log_x: true,
        series,
    };
    render(&[panel], 900, 480)
}

fn sleeper_plot(rows: &[SleeperRadiationRow], settings: &RadiationSettings) -> Result<Figure> {
    let bands: Vec<f64> = rows.iter().map(|r| r.band_hz).collect();
    let sigma = rows.iter().map(|r| decibels(r.sigma)).collect();
    let panel = Panel {
        title: format!(
            "Sleeper {} m × {} m, baffled rigid piston: radiation efficiency",
            settings.sleeper[0], settings.sleeper[1]
        ),
        x_label: "one-third-octave band [Hz]".into(),
        y_label: "10 lg σ [dB] (σ re piston area)".into(),
        log_x: true,
        series: vec![Series::solid("sleeper", bands, sigma)],
    };
    render(&[panel], 900, 420)
}
