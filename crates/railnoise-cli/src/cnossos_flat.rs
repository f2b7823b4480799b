//! `railnoise cnossos-flat`: each flat of a scenario as a CNOSSOS-EU impact roughness (its
//! equivalent roughness on the directive's wavelength grid, Table G-4's form), and the rolling
//! noise of a vehicle carrying it beside the same vehicle without.

use std::path::Path;

use anyhow::Result;
use railnoise::cnossos::bands::{a_weighted_total, nominal_wavelength};
use railnoise::cnossos::{vehicle_with_flats, FlatImpact, FREQUENCIES_HZ, SHORTEST_BAND};
use railnoise::scenario::{CnossosSpec, NOISE_FIG20_SCENARIO};
use railnoise::spectrum::Band;
use railnoise::study::sweep;

use crate::grid::parse_grid;
use crate::load::{located, ScenarioText};
use crate::noise::csv_table;
use crate::output::Outputs;

/// Shortest wavelength of the directive's grid, the lower edge of its 0.8 mm band
/// (10^{j/10} mm × 10^{−1/20}) [m].
fn shortest_wavelength() -> f64 {
    1e-3 * 10f64.powf(f64::from(SHORTEST_BAND) / 10.0 - 0.05)
}

/// The bands 10 Hz up to the one holding V/λ_min at the highest speed: the run must resolve
/// every wavelength band of the grid.
fn bands_for(highest_speed: f64) -> Vec<Band> {
    let needed = highest_speed / shortest_wavelength();
    let top = (10.0 * (needed / 1000.0).log10()).ceil() as i32 + 1;
    (-10..=top.min(23)).map(Band::from_index).collect()
}

/// A cell: the number, or empty where it is not finite.
fn cell(value: f64) -> String {
    if value.is_finite() {
        value.to_string()
    } else {
        String::new()
    }
}

/// Runs the command.
pub fn cnossos_flat(
    scenario: Option<&Path>,
    speeds_kmh: Option<&str>,
    loads_kn: Option<&str>,
    out: &Path,
) -> Result<()> {
    let scenario = ScenarioText::read_optional(scenario)?;
    let (outputs, report) = cnossos_flat_outputs(scenario.as_ref(), speeds_kmh, loads_kn)?;
    outputs.write_and_report(out, report)
}

/// The files of `railnoise cnossos-flat` over the grids (`--speeds-kmh`, `--loads-kn`) and
/// the lines it prints.
///
/// # Errors
/// As the command's.
pub fn cnossos_flat_outputs(
    scenario: Option<&ScenarioText>,
    speeds_kmh: Option<&str>,
    loads_kn: Option<&str>,
) -> Result<(Outputs, Vec<String>)> {
    let loaded = crate::load::load_input(
        scenario,
        NOISE_FIG20_SCENARIO,
        "the built-in Fig. 20 case (new 2 mm flat, 100 kN, 80 km/h)",
    )?;
    let source = &loaded.source;
    let speeds = crate::grid::speeds_or_scenario(speeds_kmh, loaded.scenario.speed_kmh, source)?;
    let loads = match loads_kn {
        Some(text) => parse_grid(text, "--loads-kn")?,
        None => vec![located(source, loaded.scenario.vehicle())?.static_load_kn],
    };
    let spec: CnossosSpec = loaded.scenario.cnossos.clone().unwrap_or_default();
    let vehicle = located(source, spec.vehicle())?;
    let track = located(source, spec.track())?;
    let fastest = speeds.iter().copied().fold(0.0, f64::max) / 3.6;
    let points = located(
        source,
        sweep(&loaded.cases, &speeds, &loads, &bands_for(fastest), &|| {}),
    )?;
    let mut roughness_rows = Vec::new();
    let mut level_rows = Vec::new();
    let mut lines = Vec::new();
    for (point, case) in points.iter().zip(
        loaded
            .cases
            .iter()
            .flat_map(|c| std::iter::repeat_n(c, speeds.len() * loads.len())),
    ) {
        let speed = point.speed_kmh / 3.6;
        let impact = located(
            source,
            FlatImpact::new(
                &point.spectra.spectra.equivalent_roughness,
                speed,
                case.wheel_radius,
            ),
        )?;
        let levels = located(
            source,
            vehicle_with_flats(
                &vehicle,
                &track,
                &impact,
                spec.flats(),
                speed,
                spec.coefficients(),
            ),
        )?;
        let head = [
            point.defect.clone(),
            point.speed_kmh.to_string(),
            point.load_kn.to_string(),
        ];
        for ((wavelength, req), single) in impact
            .wavelengths
            .iter()
            .zip(&impact.equivalent_roughness_db)
            .zip(&impact.single_db)
        {
            let mut row = head.to_vec();
            let nominal_mm = nominal_wavelength(*wavelength) * 1e3;
            row.extend([nominal_mm.to_string(), cell(*req), cell(*single)]);
            roughness_rows.push(row);
        }
        for (i, band) in FREQUENCIES_HZ.iter().enumerate() {
            let mut row = head.to_vec();
            row.extend([
                band.to_string(),
                cell(levels.without[i]),
                cell(levels.flats[i]),
                cell(levels.with[i]),
            ]);
            level_rows.push(row);
        }
        lines.push(format!(
            "  {} at {} km/h, {} kN: CNOSSOS-EU L_W,0 {:.1} dB(A) without, {:.1} dB(A) with {} flat(s) per vehicle",
            point.defect,
            point.speed_kmh,
            point.load_kn,
            a_weighted_total(&levels.without),
            a_weighted_total(&levels.with),
            spec.flats()
        ));
    }
    let mut outputs = Outputs::default();
    outputs.add(
        "cnossos_flat_roughness.csv",
        csv_table(
            &[
                "defect",
                "speed_kmh",
                "load_kn",
                "wavelength_mm",
                "req_db",
                "impact_single_db",
            ],
            roughness_rows,
        )?,
    );
    outputs.add(
        "cnossos_flat.csv",
        csv_table(
            &[
                "defect",
                "speed_kmh",
                "load_kn",
                "band_hz",
                "without_db",
                "flats_db",
                "with_db",
            ],
            level_rows,
        )?,
    );
    let mut report = vec![format!(
        "{source}: {} vehicle axles, the flats' equivalent roughness as impact roughness (no contact filter: eq. 10 holds the contact)",
        vehicle.axles
    )];
    report.extend(lines);
    Ok((outputs, report))
}
