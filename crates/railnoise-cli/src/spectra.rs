//! Force spectra and equivalent roughness of a run (section 6.1): CSV tables and the plots of
//! Figs. 12, 18 and 19.

use anyhow::Result;
use railnoise::roughness::RoughnessBand;
use railnoise::spectrum::Reference;
use railnoise::study::{BandRow, CaseOutcome};

use crate::plot::{render, Figure, Panel, Series};

/// A level for a table: empty for a band with no harmonic in it (−∞ dB).
pub fn cell(level_db: f64) -> String {
    optional(level_db.is_finite().then_some(level_db))
}

/// A value that may not exist: empty when it does not.
pub fn optional(value: Option<f64>) -> String {
    value.map_or(String::new(), |v| v.to_string())
}

/// `force_spectrum.csv`: every line (narrowband, rms, dB re 1 N) and every one-third-octave
/// band of the contact-force fluctuation.
pub fn force_spectrum_csv(outcomes: &[CaseOutcome]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(["defect", "resolution", "frequency_hz", "force_db"])?;
    for outcome in outcomes {
        let (label, case) = (outcome.case.label.as_str(), &outcome.spectra);
        // Harmonics 1, 2, …: the mean (the static load) is not a fluctuation.
        for (f, level) in case.spectra.force.line_levels_db(Reference::Force) {
            writer.write_record([label, "narrowband", &f.to_string(), &cell(level)])?;
        }
        for band in &case.bands {
            writer.write_record([
                label,
                "third-octave",
                &band.band.nominal.to_string(),
                &cell(band.force_db()),
            ])?;
        }
    }
    Ok(writer.into_inner()?)
}

/// `equivalent_roughness.csv`: one row per one-third-octave band.
pub fn equivalent_roughness_csv(outcomes: &[CaseOutcome]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["defect"];
    header.extend(BandRow::COLUMNS);
    writer.write_record(&header)?;
    for outcome in outcomes {
        for band in &outcome.spectra.bands {
            let mut row = vec![outcome.case.label.clone()];
            row.extend(band_cells(&BandRow::of(band)));
            writer.write_record(&row)?;
        }
    }
    Ok(writer.into_inner()?)
}

/// The band columns of the tables: `band_hz,wavelength_m,force_db,req_db,x0_db`.
pub fn band_cells(row: &BandRow) -> [String; 5] {
    [
        row.band_hz.to_string(),
        row.wavelength_m.to_string(),
        optional(row.force_db),
        optional(row.req_db),
        optional(row.x0_db),
    ]
}

/// A curve over the bands; empty bands (−∞ dB) are left out when drawn.
fn band_series(
    label: String,
    bands: &[RoughnessBand],
    x: impl Fn(&RoughnessBand) -> f64,
    level: impl Fn(&RoughnessBand) -> f64,
    dashed: bool,
) -> Series {
    let (xs, ys) = (
        bands.iter().map(&x).collect(),
        bands.iter().map(&level).collect(),
    );
    if dashed {
        Series::dashed(label, xs, ys)
    } else {
        Series::solid(label, xs, ys)
    }
}

/// One-third-octave spectra of the contact force (Fig. 12).
pub fn force_spectrum_plot(outcomes: &[CaseOutcome]) -> Result<Figure> {
    let panel = Panel {
        title: "One-third-octave spectrum of the contact force (Fig. 12)".into(),
        x_label: "frequency [Hz]".into(),
        y_label: "force [dB re 1 N]".into(),
        log_x: true,
        series: outcomes
            .iter()
            .map(|o| {
                band_series(
                    o.case.label.clone(),
                    &o.spectra.bands,
                    |b| b.band.nominal,
                    RoughnessBand::force_db,
                    false,
                )
            })
            .collect(),
    };
    render(&[panel], 900, 480)
}

/// Equivalent roughness against the defect input, against frequency and wavelength
/// (Figs. 18 and 19).
pub fn roughness_plot(outcomes: &[CaseOutcome]) -> Result<Figure> {
    let series = |x: &dyn Fn(&RoughnessBand) -> f64| {
        outcomes
            .iter()
            .flat_map(|o| {
                let (label, bands) = (&o.case.label, &o.spectra.bands);
                [
                    band_series(
                        format!("{label}: equivalent roughness"),
                        bands,
                        x,
                        RoughnessBand::equivalent_roughness_db,
                        false,
                    ),
                    band_series(
                        format!("{label}: input x0"),
                        bands,
                        x,
                        RoughnessBand::trajectory_db,
                        true,
                    ),
                ]
            })
            .collect()
    };
    render(
        &[
            Panel {
                title: "Equivalent roughness and the displacement input (Figs. 18, 19)".into(),
                x_label: "frequency [Hz]".into(),
                y_label: "level [dB re 1 µm]".into(),
                log_x: true,
                series: series(&|b| b.band.nominal),
            },
            Panel {
                title: "Against wavelength λ = V/f".into(),
                x_label: "wavelength [m]".into(),
                y_label: "level [dB re 1 µm]".into(),
                log_x: true,
                series: series(&|b| b.wavelength),
            },
        ],
        900,
        420,
    )
}
