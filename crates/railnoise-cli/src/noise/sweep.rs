//! `railnoise noise-sweep`: A-weighted sound power of every source over speeds × loads, with
//! the slopes against speed (Figs. 21–23), and for flats the x₀ input beside (Fig. 22).

use std::path::Path;

use anyhow::Result;
use railnoise::scenario::{DefectInput, NOISE_FIG21_SCENARIO};
use railnoise::study::{
    noise_sweep, noise_sweep_steps, slope_per_decade, NoiseOutcome, NoiseSource, NoiseSweepRow,
};
use railnoise_plot::{noise_sweep_plot, SpeedCurve};
use serde::Serialize;

use super::{csv_table, prepare};
use crate::grid::parse_grid;
use crate::load::{located, ScenarioText};
use crate::output::Outputs;

/// The speeds of Fig. 21 [km/h]: 30–200 in steps of 10.
fn fig21_speeds() -> Vec<f64> {
    (3..=20).map(|i| 10.0 * f64::from(i)).collect()
}

/// The label of a flat's row from its x₀ input (Fig. 22's thin lines).
fn x0_label(source: &str) -> String {
    format!("{source}, x0 input")
}

/// One fitted slope of `noise_slopes.csv`.
#[derive(Debug, Clone, Serialize)]
struct SlopeRow {
    source: String,
    load_kn: f64,
    from_kmh: f64,
    to_kmh: f64,
    total_db_per_decade: Option<f64>,
    wheel_db_per_decade: Option<f64>,
    rail_db_per_decade: Option<f64>,
    sleeper_db_per_decade: Option<f64>,
}

/// Runs `railnoise noise-sweep`.
pub fn noise_sweep_command(
    scenario: Option<&Path>,
    speeds_kmh: Option<&str>,
    loads_kn: Option<&str>,
    input: Option<DefectInput>,
    out: &Path,
) -> Result<()> {
    let scenario = ScenarioText::read_optional(scenario)?;
    let grid = (speeds_kmh, loads_kn);
    let (outputs, report) = noise_sweep_outputs(scenario.as_ref(), grid, input, true, true)?;
    outputs.write_and_report(out, report)
}

/// The files of `railnoise noise-sweep` over the grid (`--speeds-kmh`, `--loads-kn`), with
/// `figures` its plots, and the lines it prints; a progress bar on standard error if
/// `progress`.
///
/// # Errors
/// As the command's.
pub fn noise_sweep_outputs(
    scenario: Option<&ScenarioText>,
    (speeds_kmh, loads_kn): (Option<&str>, Option<&str>),
    input: Option<DefectInput>,
    figures: bool,
    progress: bool,
) -> Result<(Outputs, Vec<String>)> {
    let prepared = prepare(
        scenario,
        NOISE_FIG21_SCENARIO,
        "the built-in Fig. 21 sweep (the four flats of Fig. 13 and tread-braked roughness, 100 kN)",
    )?;
    let noise = &prepared.scenario.noise;
    let speeds = match speeds_kmh {
        Some(text) => parse_grid(text, "--speeds-kmh")?,
        None => noise.speeds_kmh.clone().unwrap_or_else(fig21_speeds),
    };
    let loads = match loads_kn {
        Some(text) => parse_grid(text, "--loads-kn")?,
        None => match &noise.loads_kn {
            Some(loads) => loads.clone(),
            None => vec![located(&prepared.source, prepared.scenario.vehicle())?.static_load_kn],
        },
    };
    let with_x0 = input == Some(DefectInput::X0);
    let defects: Vec<NoiseSource> = prepared
        .sources
        .iter()
        .filter(|s| matches!(s, NoiseSource::Defect(_)))
        .cloned()
        .collect();
    let mut steps = noise_sweep_steps(&prepared.sources, speeds.len(), loads.len());
    if with_x0 {
        steps += noise_sweep_steps(&defects, speeds.len(), loads.len());
    }
    let progress = crate::progress::counting(steps, "runs and spectra", progress);
    let tick = || progress.inc(1);
    let run = |sources: &[NoiseSource], input| {
        located(
            &prepared.source,
            noise_sweep(&prepared.setup, sources, &speeds, &loads, input, &tick),
        )
    };
    let mut outcomes = run(&prepared.sources, DefectInput::EquivalentRoughness)?;
    if with_x0 {
        let mut x0 = run(&defects, DefectInput::X0)?;
        for o in &mut x0 {
            o.source = x0_label(&o.source);
        }
        outcomes.extend(x0);
    }
    progress.finish_and_clear();
    let groups = curves_of(&outcomes);
    let slopes: Vec<SlopeRow> = groups.iter().map(|g| slope_of(g)).collect();
    let mut outputs = Outputs::new(figures);
    outputs.add(
        "noise_sweep.csv",
        csv_table(
            &NoiseSweepRow::COLUMNS,
            outcomes.iter().map(NoiseSweepRow::cells),
        )?,
    );
    outputs.add("noise_slopes.csv", slopes_csv(&slopes)?);
    outputs.add_figure_with("noise_sweep", || sweep_figure(&groups, &loads, false))?;
    if with_x0 {
        outputs.add_figure_with("noise_sweep_x0", || sweep_figure(&groups, &loads, true))?;
    }
    let mut report = vec![format!(
        "{}: {} sources × {} speeds × {} loads",
        prepared.source,
        prepared.sources.len(),
        speeds.len(),
        loads.len()
    )];
    for s in &slopes {
        let slope = s
            .total_db_per_decade
            .map_or("-".to_string(), |v| format!("{v:.1}"));
        report.push(format!(
            "  {}, {} kN: L_WA rises {slope} dB per decade of speed over {}–{} km/h",
            s.source, s.load_kn, s.from_kmh, s.to_kmh
        ));
    }
    Ok((outputs, report))
}

/// The outcomes of one source at one load, over the speeds in order.
fn curves_of(outcomes: &[NoiseOutcome]) -> Vec<Vec<&NoiseOutcome>> {
    let mut groups: Vec<Vec<&NoiseOutcome>> = Vec::new();
    for o in outcomes {
        match groups
            .iter_mut()
            .find(|g| g[0].source == o.source && g[0].load_kn == o.load_kn)
        {
            Some(g) => g.push(o),
            None => groups.push(vec![o]),
        }
    }
    groups
}

fn slope_of(group: &[&NoiseOutcome]) -> SlopeRow {
    let speeds: Vec<f64> = group.iter().map(|o| o.speed_kmh).collect();
    let slope = |pick: fn(&NoiseOutcome) -> f64| {
        let levels: Vec<f64> = group.iter().map(|o| pick(o)).collect();
        slope_per_decade(&speeds, &levels).filter(|s| s.is_finite())
    };
    SlopeRow {
        source: group[0].source.clone(),
        load_kn: group[0].load_kn,
        from_kmh: speeds.iter().copied().fold(f64::INFINITY, f64::min),
        to_kmh: speeds.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        total_db_per_decade: slope(|o| o.levels.total),
        wheel_db_per_decade: slope(|o| o.levels.wheel),
        rail_db_per_decade: slope(|o| o.levels.rail),
        sleeper_db_per_decade: slope(|o| o.levels.sleeper),
    }
}

fn slopes_csv(rows: &[SlopeRow]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    for row in rows {
        writer.serialize(row)?;
    }
    Ok(writer.into_inner()?)
}

/// Figs. 21/23 (every curve from the equivalent roughness and the rolling roughness), or
/// with `x0` Fig. 22 (each flat's equivalent roughness solid, its x₀ input dashed).
fn sweep_figure(
    groups: &[Vec<&NoiseOutcome>],
    loads: &[f64],
    x0: bool,
) -> Result<railnoise_plot::Figure> {
    let one_load = loads.len() == 1;
    let is_x0 = |g: &[&NoiseOutcome]| g[0].input.starts_with("x0");
    let shown: Vec<&Vec<&NoiseOutcome>> = groups
        .iter()
        .filter(|g| if x0 { g[0].defect.is_some() } else { !is_x0(g) })
        .collect();
    // In Fig. 22 a flat's two curves share a colour: its place among the equivalent-roughness
    // curves.
    let plain: Vec<(&str, f64)> = shown
        .iter()
        .filter(|g| !is_x0(g))
        .map(|g| (g[0].source.as_str(), g[0].load_kn))
        .collect();
    let curves: Vec<SpeedCurve> = shown
        .iter()
        .map(|g| {
            let label = if one_load {
                g[0].source.clone()
            } else {
                format!("{}, {} kN", g[0].source, g[0].load_kn)
            };
            let colour = x0
                .then(|| {
                    plain
                        .iter()
                        .position(|(s, l)| g[0].source == x0_label(s) && *l == g[0].load_kn)
                })
                .flatten();
            SpeedCurve {
                label,
                speeds_kmh: g.iter().map(|o| o.speed_kmh).collect(),
                lwa_db: g.iter().map(|o| o.levels.total).collect(),
                dashed: if x0 { is_x0(g) } else { g[0].defect.is_none() },
                colour,
            }
        })
        .collect();
    let load = if one_load {
        format!("{} kN", loads[0])
    } else {
        format!("{} kN", super::list(loads))
    };
    let title = if x0 {
        format!(
            "One wheel and its track, {load}: equivalent roughness (solid) and x0 input (dashed)"
        )
    } else {
        format!("One wheel and its track, {load}: A-weighted sound power")
    };
    noise_sweep_plot(&title, &curves)
}
