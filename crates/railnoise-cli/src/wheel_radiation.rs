//! The wheel's part of `railnoise radiation`: its modes' radiation per band, computed with a
//! progress bar or read back from `radiation.json`, as a table and a plot.

use std::path::Path;

use anyhow::{Context, Result};
use railnoise::scenario::ModalWheelSpec;
use railnoise::spectrum::Band;
use railnoise::study::{
    wheel_radiation, RadiationSettings, WheelRadiationRow, WheelRadiationTable,
};
use railnoise::wheel::{ModalWheel, ModeFamily};
use railnoise_plot::chart::{render, Figure, Panel, Series};

use crate::load::{located, read_named};
use crate::output::Outputs;
use crate::say;
use crate::wheel_modes::family;

/// Lowest σ plotted: 10 lg σ = −40 dB, where a mode radiates 10⁴ times less than a piston of
/// its size; below it the curves only rise steeply, as published wheel plots cut them.
const PLOTTED_FROM: f64 = 1e-4;

/// The wheel's modes from `spec` (the `[modal_wheel]` table) for a tread of `radius` [m].
pub fn wheel_of(
    spec: &ModalWheelSpec,
    radius: f64,
    directory: &Path,
    source: &str,
) -> Result<ModalWheel> {
    let read_file = |name: &str| read_named(directory, "modes_file", name);
    crate::wheel_modes::solve(spec, radius, &read_file).with_context(|| format!("in {source}"))
}

/// Where a wheel's radiation table came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TableSource {
    /// `[radiation] radiation_file`.
    File(String),
    /// The table shipped for the preset wheel.
    Preset,
    /// Computed by boundary elements.
    Computed,
}

impl TableSource {
    /// In words, for messages and summaries.
    pub fn describe(&self) -> String {
        match self {
            TableSource::File(name) => format!("read from {name}"),
            TableSource::Preset => "the shipped table of the UIC 920 mm preset".to_string(),
            TableSource::Computed => "computed by boundary elements".to_string(),
        }
    }
}

/// The wheel's radiation table: read from `radiation_file` when the scenario names one (and
/// checked against the wheel, the air and the bands); else, with `use_preset`, the shipped
/// table when it belongs to this wheel, air and bands; else computed.
pub fn table(
    wheel: &ModalWheel,
    settings: &RadiationSettings,
    bands: &[Band],
    radiation_file: Option<&str>,
    (directory, source): (&Path, &str),
    use_preset: bool,
) -> Result<(WheelRadiationTable, TableSource)> {
    if let Some(name) = radiation_file {
        let text = read_named(directory, "radiation_file", name)
            .map_err(crate::InputError)
            .map_err(|e| anyhow::Error::new(e).context(format!("in {source}: [radiation]")))?;
        let place = format!("[radiation] radiation_file = \"{name}\"");
        let table = located(
            source,
            WheelRadiationTable::from_json(&text)
                .and_then(|t| t.check_matches(wheel, settings, bands).map(|()| t))
                .map_err(|e| e.within(place)),
        )?;
        say(format!("{source}: the wheel's radiation read from {name}"));
        return Ok((table, TableSource::File(name.to_string())));
    }
    if use_preset {
        if let Some(table) = WheelRadiationTable::preset_for(wheel, settings, bands) {
            return Ok((table, TableSource::Preset));
        }
    }
    let template = "{bar:40} wheel radiation, band {pos}/{len}, {elapsed} elapsed";
    let progress = crate::progress::bar(bands.len(), template, true);
    let rows = wheel_radiation(wheel, settings, bands, &|| progress.inc(1));
    progress.finish_and_clear();
    let rows = located(source, rows)?;
    Ok((
        WheelRadiationTable::new(wheel, settings, rows),
        TableSource::Computed,
    ))
}

/// Adds `wheel_radiation.csv`, `radiation.json` and the plot to `outputs`.
pub fn add_outputs(outputs: &mut Outputs, table: &WheelRadiationTable, title: &str) -> Result<()> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for row in &table.rows {
        writer.serialize(row)?;
    }
    outputs.add("wheel_radiation.csv", writer.into_inner()?);
    outputs.add(
        "radiation.json",
        located("radiation.json", table.to_json())? + "\n",
    );
    outputs.add_figure_with("wheel_radiation", || plot(&table.rows, title))?;
    Ok(())
}

/// Whether a mode's row belongs to a panel.
type Belongs = fn(&WheelRadiationRow) -> bool;

/// The last panel's title.
const OTHERS: &str = "axial modes with more nodal circles, circumferential modes";

/// The panels of the plot: the families that make up most of a wheel's noise, each by its
/// number of nodal circles, then every other mode (more nodal circles, circumferential).
const PANELS: [(&str, Belongs); 4] = [
    ("axial modes, no nodal circle", |r| {
        r.family == ModeFamily::Axial && r.nodal_circles == 0
    }),
    ("axial modes, one nodal circle", |r| {
        r.family == ModeFamily::Axial && r.nodal_circles == 1
    }),
    ("radial modes", |r| r.family == ModeFamily::Radial),
    (OTHERS, |r| {
        !(r.family == ModeFamily::Radial || r.family == ModeFamily::Axial && r.nodal_circles <= 1)
    }),
];

/// σ in dB against band, one curve per mode, a panel per family as [`PANELS`].
fn plot(rows: &[WheelRadiationRow], title: &str) -> Result<Figure> {
    let panels: Vec<Panel> = PANELS
        .iter()
        .map(|&(name, belongs)| {
            let mut modes: Vec<usize> =
                rows.iter().filter(|r| belongs(r)).map(|r| r.mode).collect();
            modes.dedup();
            let series = modes
                .iter()
                .map(|&mode| {
                    let of_mode: Vec<&WheelRadiationRow> = rows
                        .iter()
                        .filter(|r| r.mode == mode && r.sigma >= PLOTTED_FROM)
                        .collect();
                    let first = rows.iter().find(|r| r.mode == mode).expect("mode");
                    let label = match (name == OTHERS, first.family) {
                        (true, ModeFamily::Circumferential) => {
                            format!(
                                "n = {}, {}, {:.0} Hz",
                                first.n,
                                family(first.family),
                                first.frequency_hz
                            )
                        }
                        (true, _) => format!(
                            "n = {}, {} nodal circles, {:.0} Hz",
                            first.n, first.nodal_circles, first.frequency_hz
                        ),
                        (false, _) => format!("n = {}, {:.0} Hz", first.n, first.frequency_hz),
                    };
                    Series::solid(
                        label,
                        of_mode.iter().map(|r| r.band_hz).collect(),
                        of_mode.iter().map(|r| 10.0 * r.sigma.log10()).collect(),
                    )
                })
                .collect();
            Panel {
                title: format!("{title}: {name}"),
                x_label: "one-third-octave band [Hz]".into(),
                y_label: "10 lg σ [dB] (σ re wheel surface)".into(),
                log_x: true,
                series,
            }
        })
        .filter(|p| !p.series.is_empty())
        .collect();
    render(&panels, 960, 400)
}
