//! Force spectra and equivalent roughness of a run (section 6.1): CSV tables and the plots of
//! Figs. 12, 18 and 19.

use anyhow::Result;
use railnoise::spectrum::Reference;
use railnoise::study::{BandRow, CaseOutcome};

/// A level for a table: empty for a band with no harmonic in it (−∞ dB).
pub fn cell(level_db: f64) -> String {
    if level_db.is_finite() {
        level_db.to_string()
    } else {
        String::new()
    }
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
            row.extend(BandRow::of(band).cells());
            writer.write_record(&row)?;
        }
    }
    Ok(writer.into_inner()?)
}
