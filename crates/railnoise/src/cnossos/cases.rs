//! The test-case format of the Commission's CNOSSOS-EU railway emission workbook: one case a
//! CSV row (vehicle and table ids of the 2015 catalogues, speed, running condition, flow,
//! track, the two angles), run with [`Coefficients::Directive2015`] as the workbook was.

use serde::Serialize;

use crate::cnossos::directivity::Angles;
use crate::cnossos::line::{line_emission, Flow};
use crate::cnossos::sources::{Aerodynamic, Bridge, Impact, Operation, Track, Traction, Vehicle};
use crate::cnossos::tables::{Catalogue2015, SourceHeight};
use crate::cnossos::{Coefficients, OCTAVES};
use crate::error::{Error, Result};
use crate::units::KMH;

/// The input columns of a case, in order: exactly those of the workbook's extract.
pub const INPUT_COLUMNS: [&str; 19] = [
    "case",
    "source_height",
    "vehicle",
    "speed_kmh",
    "condition",
    "idling_time_h",
    "flow_veh_per_h",
    "curve_radius_m",
    "track_transfer",
    "superstructure_transfer",
    "rail_roughness",
    "impact_roughness",
    "joint_density_per_m",
    "bridge_constant_db",
    "squeal_excess_db",
    "phi_deg",
    "psi_deg",
    "aero_v0_kmh",
    "aero_alpha",
];

/// The result columns, which may follow the inputs (the workbook's own levels; not read):
/// the octave bands 63 Hz … 8 kHz and the total [dB re 1 pW/m].
pub const RESULT_COLUMNS: [&str; 9] = [
    "lw_63", "lw_125", "lw_250", "lw_500", "lw_1000", "lw_2000", "lw_4000", "lw_8000", "lw_total",
];

/// The reference time T_ref of the idling term (eq. 2.3.4) in the workbook, 12 h \[s\]. The
/// workbook fixes only the product T_ref L = 1200 h m; a case gives T_idle.
pub const WORKBOOK_REFERENCE_TIME: f64 = 12.0 * 3600.0;

/// The section length L of the idling term (eq. 2.3.4) in the workbook, 100 m \[m\].
pub const WORKBOOK_SECTION_LENGTH: f64 = 100.0;

/// One case: its fields as written, and the vehicle, track, operation and receiver angles
/// they describe.
#[derive(Debug, Clone, Serialize)]
pub struct Case {
    /// The one-based data row (the header not counted).
    pub row: usize,
    /// The input fields as written, in the order of [`INPUT_COLUMNS`].
    pub inputs: Vec<String>,
    /// The source height whose levels the case gives.
    pub height: SourceHeight,
    /// The vehicle, from the 2015 catalogue.
    pub vehicle: Vehicle,
    /// The track section.
    pub track: Track,
    /// Its running condition.
    pub operation: Operation,
    /// The angles to the receiver.
    pub angles: Angles,
}

/// The levels of a case: L'_W,eq,line at its source height [dB re 1 pW/m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CaseLevels {
    /// Octave bands 63 Hz … 8 kHz.
    pub octaves: [f64; OCTAVES],
    /// Their energy sum.
    pub total: f64,
}

impl Case {
    /// Runs the case with the 2015 coefficient set, as the workbook was computed.
    ///
    /// # Errors
    /// None for a case from [`parse_cases`], which validated every value; as for
    /// [`line_emission`] for one built by hand.
    pub fn levels(&self) -> Result<CaseLevels> {
        let emission = line_emission(
            &[Flow {
                vehicle: &self.vehicle,
                operation: self.operation,
            }],
            &self.track,
            self.angles,
            Coefficients::Directive2015,
        )?;
        Ok(CaseLevels {
            octaves: emission.octaves(self.height),
            total: emission.total(self.height),
        })
    }
}

/// Reads cases from CSV text: `#` comment lines, a header of exactly [`INPUT_COLUMNS`]
/// (optionally followed by exactly [`RESULT_COLUMNS`]), one case a row. Vehicle and table ids
/// refer to the 2015 catalogues ([`Catalogue2015`]). `source_name` (a file name) is quoted in
/// errors.
///
/// # Errors
/// [`Error::CaseField`] naming the row and column of the first bad value: a header that is
/// not the format's, a field that is not a number or not in its range, an id that is not in
/// the catalogue, an unknown source height or running condition, a row of the wrong length.
pub fn parse_cases(text: &str, source_name: &str) -> Result<Vec<Case>> {
    let mut cases = Vec::new();
    for_each_case(text, source_name, |case| {
        cases.push(case);
        Ok(())
    })?;
    Ok(cases)
}

/// What is kept of a case once it has been run: its fields as written and its levels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseOutcome {
    /// The input fields as written, in the order of [`INPUT_COLUMNS`].
    pub inputs: Vec<String>,
    /// The source height the levels are for.
    pub height: SourceHeight,
    /// The levels.
    pub levels: CaseLevels,
}

/// Reads and runs every case ([`parse_cases`], [`Case::levels`]), each as soon as it is read,
/// keeping only its fields and levels.
///
/// # Errors
/// As for [`parse_cases`].
pub fn run_cases(text: &str, source_name: &str) -> Result<Vec<CaseOutcome>> {
    let mut outcomes = Vec::new();
    for_each_case(text, source_name, |case| {
        let levels = case.levels()?;
        outcomes.push(CaseOutcome {
            inputs: case.inputs,
            height: case.height,
            levels,
        });
        Ok(())
    })?;
    Ok(outcomes)
}

/// Reads the cases one by one and hands each to `each`, stopping at the first error.
fn for_each_case(
    text: &str,
    source_name: &str,
    mut each: impl FnMut(Case) -> Result<()>,
) -> Result<()> {
    let fail = |row: usize, line: usize, column: &str, message: String| Error::CaseField {
        source_name: source_name.to_string(),
        row,
        line,
        column: column.to_string(),
        message,
    };
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| fail(0, 1, "", e.to_string()))?
        .clone();
    let header_line = headers.position().map_or(1, |p| p.line() as usize);
    let expected: Vec<&str> = INPUT_COLUMNS
        .iter()
        .chain(&RESULT_COLUMNS)
        .copied()
        .collect();
    let width = match headers.len() {
        n if n == INPUT_COLUMNS.len() || n == expected.len() => n,
        n => {
            return Err(fail(
                0,
                header_line,
                headers
                    .get(n.min(expected.len()).saturating_sub(1))
                    .unwrap_or(""),
                format!(
                    "{n} columns; give the {} input columns, optionally followed by the {} \
                     result columns ({})",
                    INPUT_COLUMNS.len(),
                    RESULT_COLUMNS.len(),
                    expected.join(",")
                ),
            ))
        }
    };
    if let Some((found, wanted)) = headers
        .iter()
        .zip(&expected)
        .find(|(found, wanted)| found != *wanted)
    {
        return Err(fail(
            0,
            header_line,
            found,
            format!("expected the column {wanted} here"),
        ));
    }
    let catalogue = Catalogue2015::get();
    let mut count = 0;
    for (index, record) in reader.records().enumerate() {
        let row = index + 1;
        let record = record.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line() as usize);
            fail(row, line, "", e.to_string())
        })?;
        let line = record.position().map_or(0, |p| p.line() as usize);
        if record.len() != width {
            return Err(fail(
                row,
                line,
                expected.get(record.len().min(width)).copied().unwrap_or(""),
                format!("{} fields where the header has {width}", record.len()),
            ));
        }
        let field = |column: usize| &record[column];
        let bad = |column: usize, message: String| fail(row, line, INPUT_COLUMNS[column], message);
        let number = |column: usize| -> Result<f64> {
            let text = field(column);
            match text.parse::<f64>() {
                Ok(value) if value.is_finite() => Ok(value),
                _ => Err(bad(column, format!("{text:?} is not a finite number"))),
            }
        };
        let at_least = |column: usize, low: f64, strict: bool| -> Result<f64> {
            let value = number(column)?;
            if value > low || (!strict && value == low) {
                Ok(value)
            } else {
                let relation = if strict { ">" } else { ">=" };
                Err(bad(column, format!("{value} must be {relation} {low}")))
            }
        };
        let id = |column: usize| -> Result<u32> {
            let text = field(column);
            text.parse::<u32>().map_err(|_| {
                bad(
                    column,
                    format!("{text:?} is not a catalogue id (a whole number)"),
                )
            })
        };
        let missing = |column: usize, table: &str, id: u32| {
            bad(column, format!("the 2015 catalogue has no {table} {id}"))
        };
        let wavelength = |column: usize, table: &str| -> Result<_> {
            let id = id(column)?;
            catalogue
                .wavelength_table(table, id)
                .cloned()
                .ok_or_else(|| missing(column, table, id))
        };
        let frequency = |column: usize, table: &str, id: u32, height| -> Result<_> {
            catalogue
                .frequency_table(table, id, height)
                .copied()
                .ok_or_else(|| missing(column, table, id))
        };

        if field(0).is_empty() {
            return Err(bad(0, "empty; name the case".into()));
        }
        let height = match field(1) {
            "A" => SourceHeight::A,
            "B" => SourceHeight::B,
            other => return Err(bad(1, format!("{other:?}: give A or B"))),
        };
        let vehicle_id = id(2)?;
        let entry = catalogue
            .vehicle(vehicle_id)
            .ok_or_else(|| missing(2, "vehicle", vehicle_id))?;
        let speed = at_least(3, 0.0, false)? * KMH;
        let idling = match field(4) {
            "constant" => false,
            "idling" => true,
            other => {
                return Err(bad(
                    4,
                    format!(
                        "{other:?}: give constant or idling (the directive's two running \
                         conditions)"
                    ),
                ))
            }
        };
        let idling_time = at_least(5, 0.0, false)? * 3600.0;
        let flow = at_least(6, 0.0, false)? / 3600.0;
        at_least(7, 0.0, true)?;
        let track_transfer = frequency(8, "track_transfer", id(8)?, None)?;
        let superstructure = frequency(9, "superstructure_transfer", id(9)?, None)?;
        let rail_roughness = wavelength(10, "rail_roughness")?;
        let joint_density = at_least(12, 0.0, false)?;
        // No joint, no impact: the id is then not read (and may be empty).
        let impact = if joint_density > 0.0 {
            Some(Impact {
                roughness: wavelength(11, "impact_roughness")?,
                joint_density,
            })
        } else {
            if !field(11).is_empty() {
                id(11)?;
            }
            None
        };
        let bridge = number(13)?;
        let squeal = number(14)?;
        let phi = number(15)?.to_radians();
        let psi = number(16)?;
        if psi.abs() > 90.0 {
            return Err(bad(16, format!("{psi}° must lie within −90° … 90°")));
        }
        let reference_speed = at_least(17, 0.0, true)? * KMH;
        let alpha = number(18)?;

        let vehicle_column = 2;
        let traction = |table: &str| -> Result<[_; 2]> {
            Ok([
                frequency(vehicle_column, table, entry.traction, Some(SourceHeight::A))?,
                frequency(vehicle_column, table, entry.traction, Some(SourceHeight::B))?,
            ])
        };
        let vehicle = Vehicle {
            axles: entry.axles,
            wheel_roughness: catalogue
                .wavelength_table("wheel_roughness", entry.wheel_roughness)
                .cloned()
                .ok_or_else(|| missing(vehicle_column, "wheel_roughness", entry.wheel_roughness))?,
            contact_filter: catalogue
                .wavelength_table("contact_filter", entry.contact_filter)
                .cloned()
                .ok_or_else(|| missing(vehicle_column, "contact_filter", entry.contact_filter))?,
            wheel_transfer: frequency(
                vehicle_column,
                "wheel_transfer",
                entry.wheel_transfer,
                None,
            )?,
            superstructure_transfer: Some(superstructure),
            traction: Some(Traction {
                constant: traction("traction_constant")?,
                idling: traction("traction_idling")?,
            }),
            aerodynamic: Some(Aerodynamic {
                reference: [
                    frequency(
                        vehicle_column,
                        "aerodynamic",
                        entry.aerodynamic,
                        Some(SourceHeight::A),
                    )?,
                    frequency(
                        vehicle_column,
                        "aerodynamic",
                        entry.aerodynamic,
                        Some(SourceHeight::B),
                    )?,
                ],
                reference_speed,
                alpha,
            }),
            tram: false,
        };
        let operation = if idling {
            Operation::Idling {
                idling_time,
                reference_time: WORKBOOK_REFERENCE_TIME,
                section_length: WORKBOOK_SECTION_LENGTH,
            }
        } else {
            if speed <= 0.0 {
                return Err(bad(3, "0 km/h at constant speed: give a speed > 0".into()));
            }
            Operation::Constant { speed, flow }
        };
        count += 1;
        each(Case {
            row,
            inputs: record
                .iter()
                .take(INPUT_COLUMNS.len())
                .map(String::from)
                .collect(),
            height,
            vehicle,
            track: Track {
                rail_roughness,
                track_transfer,
                impact,
                bridge: Bridge::Constant(bridge),
                squeal_db: squeal,
            },
            operation,
            angles: Angles {
                horizontal: phi,
                vertical: psi.to_radians(),
            },
        })?;
    }
    if count == 0 {
        return Err(fail(0, header_line, "", "no cases after the header".into()));
    }
    Ok(())
}
