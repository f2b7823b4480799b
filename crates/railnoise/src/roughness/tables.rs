//! The CNOSSOS-EU roughness tables (Directive (EU) 2015/996, Annex II, Appendix G, Table G-1
//! as amended by Delegated Directive (EU) 2021/1226), on the directive's 32 bands from
//! 1000 mm to 0.8 mm.

use serde::{Deserialize, Serialize};

use crate::roughness::RoughnessSpectrum;
use crate::spectrum::compiled_column;
use crate::units::MM;

/// CNOSSOS-EU wheel roughness L_r,VEH (Table G-1, wheel part), dB re 1 µm, as transcribed by
/// NoiseModelling (commit 35d2da1b) on 35 bands from 2000 mm; the first line names the source.
/// It agrees with the directive's text to its 0.1 dB at all 32 of its bands (the 2000, 1600
/// and 1250 mm rows are NoiseModelling's padding, not read).
pub const WHEEL_ROUGHNESS_CSV: &str =
    include_str!("../../data/cnossos_wheel_roughness_Lr_VEH_noisemodelling.csv");

/// CNOSSOS-EU rail roughness L_r,TR (Table G-1b as replaced by (EU) 2021/1226), dB re 1 µm,
/// as transcribed by NoiseModelling (commit 35d2da1b); the first line names the source. The
/// 'average network' column is the 2021 one, in force (checked against the Official Journal
/// text, as the README of the project's shared data records).
pub const RAIL_ROUGHNESS_CSV: &str = include_str!("../../data/cnossos_rail_roughness_Lr_TR.csv");

/// The wavelength tables of the CNOSSOS-EU source-module catalogues of 2015 (European
/// Commission JRC), the coefficients of the directive's original 2015 text, before (EU)
/// 2021/1226; the first line names the source. Read for the 2015 'average network' rail
/// roughness only.
pub const CNOSSOS_2015_WAVELENGTH_TABLES_CSV: &str =
    include_str!("../../data/cnossos_rail_wavelength_tables_2015.csv");

/// Longest wavelength of the directive's tables, 1000 mm [m]; longer rows are padding.
const LONGEST: f64 = 1000.0 * MM;

/// Wheel roughness of CNOSSOS-EU Table G-1 by braking system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum WheelRoughness {
    /// Cast-iron tread brakes (freight), 11.1 dB at 50 mm.
    CastIronTread,
    /// Composite (K-block) tread brakes.
    Composite,
    /// Disc brakes (no tread braking).
    DiscBrake,
}

impl WheelRoughness {
    /// The table's spectrum, 1000 mm … 0.8 mm [dB re 1 µm].
    pub fn spectrum(self) -> RoughnessSpectrum {
        let column = match self {
            WheelRoughness::CastIronTread => "Lr_VEH_cast_iron_tread_dB_re_1um",
            WheelRoughness::Composite => "Lr_VEH_composite_dB_re_1um",
            WheelRoughness::DiscBrake => "Lr_VEH_disc_brake_dB_re_1um",
        };
        directive_bands(WHEEL_ROUGHNESS_CSV, column)
    }
}

/// Rail roughness of CNOSSOS-EU Table G-1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum RailRoughness {
    /// The limit of EN ISO 3095:2013 for type-test track, 17.1 dB from 1000 to 400 mm.
    EnIso3095,
    /// An average network, as in force since (EU) 2021/1226: 25.0 dB at 1000 mm.
    AverageNetwork,
    /// An average network as in the directive's original 2015 text: 11.0 dB from 1000 to
    /// 400 mm, then 1 dB a band down to −15 dB (the coefficients of the CNOSSOS-EU reference
    /// test workbook).
    AverageNetwork2015,
}

impl RailRoughness {
    /// The table's spectrum, 1000 mm … 0.8 mm [dB re 1 µm].
    pub fn spectrum(self) -> RoughnessSpectrum {
        match self {
            RailRoughness::EnIso3095 => {
                directive_bands(RAIL_ROUGHNESS_CSV, "Lr_TR_EN_ISO_3095_2013_dB_re_1um")
            }
            RailRoughness::AverageNetwork => directive_bands(
                RAIL_ROUGHNESS_CSV,
                "Lr_TR_average_network_NoiseModelling_dB_re_1um",
            ),
            RailRoughness::AverageNetwork2015 => catalogue_row("rail_roughness", "4"),
        }
    }
}

/// A column of a NoiseModelling table on the directive's bands (exact wavelengths ≤ 1000 mm).
fn directive_bands(text: &str, column: &str) -> RoughnessSpectrum {
    let (wavelengths, levels): (Vec<f64>, Vec<f64>) =
        compiled_column(text, "wavelength_exact_mm", column)
            .into_iter()
            .map(|(mm, level)| (mm * MM, level))
            .filter(|&(wavelength, _)| wavelength <= LONGEST * (1.0 + 1e-9))
            .unzip();
    RoughnessSpectrum::new(&wavelengths, &levels)
        .expect("the compiled-in table is on the band grid")
}

/// A row of the 2015 catalogue table (one table a row, one column a nominal wavelength [mm]
/// after `table,id,description`).
fn catalogue_row(table: &str, id: &str) -> RoughnessSpectrum {
    let mut reader = crate::spectrum::commented_csv(CNOSSOS_2015_WAVELENGTH_TABLES_CSV);
    let headers = reader
        .headers()
        .expect("the compiled-in table has a header")
        .clone();
    let row = reader
        .records()
        .map(|r| r.expect("the compiled-in table is valid CSV"))
        .find(|r| &r[0] == table && &r[1] == id)
        .unwrap_or_else(|| panic!("the 2015 catalogue has no {table} {id}"));
    let number = |field: &str| {
        field
            .parse::<f64>()
            .expect("a number in the compiled-in table")
    };
    let wavelengths: Vec<f64> = headers.iter().skip(3).map(|mm| number(mm) * MM).collect();
    let levels: Vec<f64> = row.iter().skip(3).map(number).collect();
    RoughnessSpectrum::new(&wavelengths, &levels)
        .expect("the compiled-in table is on the band grid")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The directive's text for the wheel (`cnossos_G1_wheel_roughness_directive2015.csv`), to
    /// 0.1 dB, nominal wavelengths.
    const DIRECTIVE_WHEEL_CSV: &str =
        include_str!("../../data/cnossos_G1_wheel_roughness_directive2015.csv");

    #[test]
    fn every_table_has_the_directives_32_bands() {
        let spectra = [
            WheelRoughness::CastIronTread.spectrum(),
            WheelRoughness::Composite.spectrum(),
            WheelRoughness::DiscBrake.spectrum(),
            RailRoughness::EnIso3095.spectrum(),
            RailRoughness::AverageNetwork.spectrum(),
            RailRoughness::AverageNetwork2015.spectrum(),
        ];
        for spectrum in &spectra {
            let wavelengths = spectrum.wavelengths();
            assert_eq!(wavelengths.len(), 32);
            // 10^{30/10} mm and 10^{−1/10} mm exactly (to rounding of the powers).
            assert!(
                (wavelengths[0] - 1.0).abs() < 1e-12
                    && (wavelengths[31] / 0.794_328_234_7e-3 - 1.0).abs() < 1e-9
            );
            assert_eq!(spectrum.wavelengths(), spectra[0].wavelengths());
        }
    }

    #[test]
    fn the_wheel_tables_are_the_directives_to_its_rounding() {
        // The directive gives 0.1 dB: the 2-decimal values lie within 0.05 dB of it (plus the
        // rounding of the decimal strings, 1e-9).
        for (roughness, column) in [
            (
                WheelRoughness::CastIronTread,
                "Lr_VEH_cast_iron_tread_dB_re_1um",
            ),
            (WheelRoughness::Composite, "Lr_VEH_composite_dB_re_1um"),
            (WheelRoughness::DiscBrake, "Lr_VEH_disc_brake_dB_re_1um"),
        ] {
            let directive = compiled_column(DIRECTIVE_WHEEL_CSV, "wavelength_mm", column);
            let levels = roughness.spectrum();
            for ((mm, text), ours) in directive.iter().zip(levels.levels_db()) {
                assert!(
                    (ours - text).abs() <= 0.05 + 1e-9,
                    "{column} at {mm} mm: {ours} vs {text}"
                );
            }
        }
        assert_eq!(
            WheelRoughness::CastIronTread.spectrum().levels_db()[13],
            11.11
        );
    }

    #[test]
    fn the_rail_tables_and_the_2015_text() {
        let iso = RailRoughness::EnIso3095.spectrum();
        assert_eq!((iso.levels_db()[0], iso.levels_db()[31]), (17.1, -14.0));
        let network = RailRoughness::AverageNetwork.spectrum();
        assert_eq!(
            (network.levels_db()[0], network.levels_db()[31]),
            (25.0, -19.0)
        );
        let original = RailRoughness::AverageNetwork2015.spectrum();
        assert_eq!(&original.levels_db()[..5], &[11.0; 5]);
        assert_eq!(original.levels_db()[31], -15.0);
        // The 2015 catalogue's EN ISO 3095 row is the in-force column: two transcriptions agree.
        assert_eq!(catalogue_row("rail_roughness", "3"), iso);
    }
}
