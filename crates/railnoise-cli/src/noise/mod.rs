//! `railnoise noise` and `railnoise noise-sweep`: sound power of one wheel and its track from
//! each source of a scenario (its rolling roughness and its defects), section 6.2.

use std::path::Path;

use anyhow::Result;
use railnoise::scenario::{DefectInput, Scenario, NOISE_FIG20_SCENARIO};
use railnoise::study::{
    filter_name, noise_sources, noise_sweep, noise_sweep_steps, radiation_bands, sensitivity,
    NoiseBand, NoiseComponentRow, NoiseOutcome, NoiseRow, NoiseSetup, NoiseSource, SensitivityRow,
};
use serde_json::json;

use crate::load::{located, read_named, ScenarioText};
use crate::output::Outputs;
use crate::wheel_radiation::{table, wheel_of, TableSource};

mod sweep;
pub use sweep::{noise_sweep_command, noise_sweep_outputs};

/// A scenario ready for the noise stage: its sources and the prepared model.
struct Prepared {
    source: String,
    scenario: Scenario,
    sources: Vec<NoiseSource>,
    setup: NoiseSetup,
    /// Where the wheel's radiation came from.
    table_source: TableSource,
}

/// Reads the scenario (or `default`, named `default_name`), builds its sources and the noise
/// model: the wheel's modes, its radiation (file, the shipped preset table, or computed), the
/// rail and sleeper radiation.
fn prepare(scenario: Option<&ScenarioText>, default: &str, default_name: &str) -> Result<Prepared> {
    let input = ScenarioText::or_built_in(scenario, default, default_name);
    let (source, scenario) = crate::load::parse_scenario(&input)?;
    let directory = &input.directory;
    let read_file = |name: &str| read_named(directory, "file", name);
    let sources = located(&source, noise_sources(&scenario, &read_file))?;
    let warnings: Vec<String> = sources
        .iter()
        .filter_map(|s| match s {
            NoiseSource::Defect(case) => Some(case.warnings.clone()),
            NoiseSource::Roughness(_) => None,
        })
        .flatten()
        .collect();
    crate::load::warn(&warnings);
    let radius = scenario.wheel_radius_or_default();
    let wheel = wheel_of(&scenario.modal_wheel, radius, directory, &source)?;
    let settings = located(&source, scenario.radiation.settings())?;
    let bands = radiation_bands();
    let (table, table_source) = table(
        &wheel,
        &settings,
        &bands,
        scenario.radiation.radiation_file.as_deref(),
        (directory, &source),
        true,
    )?;
    let (outline, _) = crate::radiation::rail_outline(&scenario.radiation, directory, &source)?;
    let setup = located(
        &source,
        NoiseSetup::new(&scenario, wheel, &table, &outline, &bands),
    )?;
    Ok(Prepared {
        source,
        scenario,
        sources,
        setup,
        table_source,
    })
}

/// Runs `railnoise noise`: every source at the speeds (default the scenario's) and its load.
pub fn noise_command(
    scenario: Option<&Path>,
    speeds_kmh: Option<&str>,
    input: Option<DefectInput>,
    out: &Path,
) -> Result<()> {
    let scenario = ScenarioText::read_optional(scenario)?;
    let (outputs, report) = noise_outputs(scenario.as_ref(), speeds_kmh, input, true, true)?;
    outputs.write_and_report(out, report)
}

/// The files of `railnoise noise` (with `figures`, its plots) and the lines it prints; a
/// progress bar on standard error if `progress`.
///
/// # Errors
/// As the command's.
pub fn noise_outputs(
    scenario: Option<&ScenarioText>,
    speeds_kmh: Option<&str>,
    input: Option<DefectInput>,
    figures: bool,
    progress: bool,
) -> Result<(Outputs, Vec<String>)> {
    let prepared = prepare(
        scenario,
        NOISE_FIG20_SCENARIO,
        "the built-in Fig. 20 case (new 2 mm flat and tread-braked roughness, 100 kN, 80 km/h)",
    )?;
    let speeds =
        crate::grid::speeds_or_scenario(speeds_kmh, prepared.scenario.speed_kmh, &prepared.source)?;
    let load = located(&prepared.source, prepared.scenario.vehicle())?.static_load_kn;
    let input = input.unwrap_or(prepared.scenario.noise.input.unwrap_or_default());
    let steps = noise_sweep_steps(&prepared.sources, speeds.len(), 1);
    let progress = crate::progress::counting(steps, "runs and spectra", progress);
    let outcomes = located(
        &prepared.source,
        noise_sweep(
            &prepared.setup,
            &prepared.sources,
            &speeds,
            &[load],
            input,
            &|| progress.inc(1),
        ),
    )?;
    progress.finish_and_clear();
    // The sensitivity at the first speed of each source.
    let firsts: Vec<&NoiseOutcome> = outcomes.iter().step_by(speeds.len()).collect();
    let mut sensitivity_rows = Vec::new();
    for outcome in &firsts {
        sensitivity_rows.extend(located(
            &prepared.source,
            sensitivity(&prepared.setup, outcome),
        )?);
    }
    let mut outputs = Outputs::new(figures);
    outputs.add(
        "noise.csv",
        csv_table(&NoiseRow::COLUMNS, band_rows(&outcomes, NoiseRow::cells))?,
    );
    outputs.add(
        "noise_components.csv",
        csv_table(
            &NoiseComponentRow::COLUMNS,
            band_rows(&outcomes, NoiseComponentRow::cells),
        )?,
    );
    outputs.add(
        "noise_sensitivity.csv",
        csv_table(
            &SensitivityRow::COLUMNS,
            sensitivity_rows.iter().map(SensitivityRow::cells),
        )?,
    );
    outputs.add(
        "noise_summary.json",
        serde_json::to_string_pretty(&summary(&prepared, &outcomes)?)? + "\n",
    );
    let cnossos = match &prepared.scenario.cnossos {
        Some(spec) => Some(located(&prepared.source, cnossos_beside(spec, &speeds))?),
        None => None,
    };
    let references: Vec<railnoise_plot::ReferenceCurve> =
        cnossos.iter().flat_map(|c| c.curves.clone()).collect();
    if let Some(c) = &cnossos {
        outputs.add("cnossos.csv", csv_table(&CNOSSOS_COLUMNS, c.rows.clone())?);
    }
    outputs.add_figure_with("noise_spectra", || {
        railnoise_plot::noise_spectra_plot(&outcomes, &references)
    })?;
    outputs.add_figure_with("noise_components", || {
        railnoise_plot::noise_components_plot(&firsts)
    })?;
    let mut report = vec![format!(
        "{}: {} sources at {} km/h, {} kN (wheel radiation {})",
        prepared.source,
        prepared.sources.len(),
        list(&speeds),
        load,
        prepared.table_source.describe()
    )];
    for o in &outcomes {
        report.push(format!(
            "  {} at {} km/h: L_WA {:.1} dB(A) (wheel {:.1}, rail {:.1}, sleepers {:.1}); {}",
            o.source,
            o.speed_kmh,
            o.levels.total,
            o.levels.wheel,
            o.levels.rail,
            o.levels.sleeper,
            o.input
        ));
    }
    Ok((outputs, report))
}

/// "30, 50, 80".
fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(f64::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A CSV table: the header, then the rows.
pub(crate) fn csv_table(
    columns: &[&str],
    rows: impl IntoIterator<Item = Vec<String>>,
) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(columns)?;
    for row in rows {
        writer.write_record(row)?;
    }
    Ok(writer.into_inner()?)
}

/// One row per band of every outcome.
fn band_rows<'a>(
    outcomes: &'a [NoiseOutcome],
    cells: fn(&NoiseOutcome, &NoiseBand) -> Vec<String>,
) -> impl Iterator<Item = Vec<String>> + 'a {
    outcomes
        .iter()
        .flat_map(move |o| o.bands.iter().map(move |b| cells(o, b)))
}

/// `noise_summary.json`: each outcome's A-weighted levels, and the inputs the model used.
fn summary(prepared: &Prepared, outcomes: &[NoiseOutcome]) -> Result<serde_json::Value> {
    let setup = &prepared.setup;
    let loads: Vec<f64> = {
        let mut loads: Vec<f64> = outcomes.iter().map(|o| o.load_kn).collect();
        loads.dedup();
        loads
    };
    let stiffness: Vec<serde_json::Value> = loads
        .iter()
        .map(|&load| {
            let [vertical, lateral] = setup.contact_stiffness(load * 1e3)?;
            Ok(json!({
                "load_kn": load,
                "vertical_mn_per_m": vertical / 1e6,
                "lateral_mn_per_m": lateral / 1e6,
            }))
        })
        .collect::<railnoise::Result<_>>()?;
    let track = &setup.track;
    Ok(json!({
        "scenario": prepared.source,
        "sources": outcomes.iter().map(|o| json!({
            "source": o.source,
            "speed_kmh": o.speed_kmh,
            "load_kn": o.load_kn,
            "input": o.input,
            "lwa_db": o.levels,
            "defect": o.defect,
        })).collect::<Vec<_>>(),
        "inputs": {
            "bands_hz": setup.bands.iter().map(|b| b.nominal).collect::<Vec<_>>(),
            "wheel": {
                "modes": setup.wheel.modes.len(),
                "frequency_limit_hz": setup.wheel.frequency_limit,
                "radiation": prepared.table_source.describe(),
            },
            "track": {
                "vertical": "Timoshenko rail on pad-sleeper-ballast (Table 1 unless the scenario's [track] is physical)",
                "pad_stiffness_mn_per_m2": track.vertical.pad_stiffness / 1e6,
                "ballast_stiffness_mn_per_m2": track.vertical.ballast_stiffness / 1e6,
                "lateral_pad_stiffness_mn_per_m2": track.lateral.lateral_pad_stiffness / 1e6,
                "lateral_ballast_stiffness_mn_per_m2": track.lateral.lateral_ballast_stiffness / 1e6,
                "rotational_pad_stiffness_kn": track.lateral.rotational_pad_stiffness / 1e3,
            },
            "contact_point": {
                "lateral_offset_mm": setup.contact_point.lateral_offset * 1e3,
                "height_above_shear_centre_mm": setup.contact_point.height_above_shear_centre * 1e3,
            },
            "contact_stiffness": stiffness,
            "contact_filter": {
                "roughness": filter_name(setup.filter.filter()),
                "load_kn": setup.filter.load_kn,
                "defects": "none: the equivalent roughness (eq. 10) already holds the contact",
            },
            "rail_perimeter_m": setup.rail_perimeter,
            "sleeper_area_per_length_m2_per_m": setup.sleeper_area_per_length,
            "air": {
                "density_kg_per_m3": setup.medium.density,
                "sound_speed_m_per_s": setup.medium.sound_speed,
            },
            "band_tolerance": setup.tolerance,
        },
        "conventions": "sound power of one wheel and its track (one rail), dB re 1 pW; L_WA A-weighted per band at its exact centre (IEC 61672-1) and summed over 50 Hz-10 kHz",
    }))
}

/// The columns of `cnossos.csv`: L_W,0 per vehicle of rolling noise through the track and the
/// vehicle, the joints' impact part, and the total (rolling and bridge), dB re 1 pW; then the
/// speed and the total per wheel and rail (L_W,0 − 10 lg 2N_a, beside one wheel and its track).
const CNOSSOS_COLUMNS: [&str; 7] = [
    "band_hz",
    "track_db",
    "vehicle_db",
    "impact_db",
    "total_db",
    "speed_kmh",
    "per_wheel_and_rail_db",
];

/// The CNOSSOS-EU emission of the scenario's `[cnossos]` vehicle and track at each speed.
struct CnossosBeside {
    rows: Vec<Vec<String>>,
    curves: Vec<railnoise_plot::ReferenceCurve>,
}

fn cnossos_beside(
    spec: &railnoise::scenario::CnossosSpec,
    speeds: &[f64],
) -> railnoise::Result<CnossosBeside> {
    use railnoise::cnossos::{rolling_emission, FREQUENCIES_HZ};
    let vehicle = spec.vehicle()?;
    let track = spec.track()?;
    let cell = |l: f64| {
        if l.is_finite() {
            l.to_string()
        } else {
            String::new()
        }
    };
    let (mut rows, mut curves) = (Vec::new(), Vec::new());
    for &speed_kmh in speeds {
        let e = rolling_emission(&vehicle, &track, speed_kmh / 3.6, spec.coefficients())?;
        for (i, band) in FREQUENCIES_HZ.iter().enumerate() {
            rows.push(vec![
                band.to_string(),
                cell(e.track[i]),
                cell(e.vehicle[i]),
                cell(e.impact[i]),
                cell(e.total[i]),
                speed_kmh.to_string(),
                cell(e.per_wheel_and_rail[i]),
            ]);
        }
        curves.push(railnoise_plot::ReferenceCurve {
            label: format!("CNOSSOS-EU per wheel and rail ({} axles)", vehicle.axles),
            speed_kmh,
            bands_hz: FREQUENCIES_HZ.to_vec(),
            levels_db: e.per_wheel_and_rail.to_vec(),
        });
    }
    Ok(CnossosBeside { rows, curves })
}
