//! `railnoise radiation`: radiation efficiencies of the rail and the sleeper per band.

use std::path::{Path, PathBuf};

use anyhow::Result;
use railnoise::radiation::{outline_from_csv, uic60_outline};
use railnoise::scenario::RadiationSpec;
use railnoise::study::{
    radiation_bands, rail_radiation, sleeper_radiation, RadiationSettings, RailRadiationRow,
    SleeperRadiationRow,
};
use railnoise_plot::chart::{render, Figure, Panel, Series};

use crate::load::{load_scenario, located, read_named};
use crate::output::Outputs;
use crate::say;

/// Runs the command and writes its outputs to `out`.
pub fn radiation(scenario: Option<&Path>, out: &Path) -> Result<()> {
    let (source, spec, directory) = match scenario {
        Some(path) => {
            let (source, scenario) = load_scenario(path)?;
            let directory = path.parent().map(Path::to_path_buf).unwrap_or_default();
            (source, scenario.radiation, directory)
        }
        None => (
            "the default track (UIC 60 rail, 2.5 m × 0.25 m sleeper)".to_string(),
            RadiationSpec::default(),
            PathBuf::new(),
        ),
    };
    let settings = located(&source, spec.settings())?;
    let (outline, rail_name) = match &spec.rail_outline_file {
        Some(name) => {
            let text = read_named(&directory, "rail_outline_file", name)
                .map_err(crate::InputError)
                .map_err(|e| anyhow::Error::new(e).context(format!("in {source}: [radiation]")))?;
            let place = format!("[radiation] rail_outline_file = \"{name}\"");
            let outline = located(
                &source,
                outline_from_csv(&text).map_err(|e| e.within(place)),
            )?;
            (outline, name.clone())
        }
        None => (uic60_outline(), "UIC 60".to_string()),
    };
    let bands = radiation_bands();
    let rail = located(&source, rail_radiation(&outline, &settings, &bands))?;
    let sleeper = sleeper_radiation(&settings, &bands);
    let mut outputs = Outputs::default();
    outputs.add("rail_radiation.csv", rail_csv(&rail)?);
    outputs.add("sleeper_radiation.csv", sleeper_csv(&sleeper)?);
    outputs.add_figure("rail_radiation", rail_plot(&rail, &rail_name, &settings)?);
    outputs.add_figure("sleeper_radiation", sleeper_plot(&sleeper, &settings)?);
    let written = outputs.write(out)?;
    say(format!(
        "{source}: {rail_name} rail and a {} m × {} m sleeper, {} bands 50 Hz–10 kHz",
        settings.sleeper[0],
        settings.sleeper[1],
        bands.len()
    ));
    for path in written {
        say(format!("wrote {}", path.display()));
    }
    Ok(())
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
