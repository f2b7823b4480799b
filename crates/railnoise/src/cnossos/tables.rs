//! The coefficient tables of Appendix G, compiled in from `data/` with their sources: the text
//! in force (Directive (EU) 2015/996 as amended by (EU) 2021/1226) and the 2015 catalogues of
//! the Commission's reference program, which its test workbook was computed with.

use std::collections::HashMap;
use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::cnossos::bands::{BandLevels, WavelengthTable, BANDS};
use crate::contact::CONTACT_FILTER_A3_CSV;
use crate::roughness::{
    RailRoughness, RoughnessSpectrum, WheelRoughness, CNOSSOS_2015_WAVELENGTH_TABLES_CSV,
    RAIL_ROUGHNESS_CSV,
};
use crate::spectrum::{commented_csv, compiled_column};
use crate::units::MM;

/// Impact roughness L_R,IMPACT-SINGLE of one joint, switch or crossing per 100 m (Table G-4 as
/// replaced by (EU) 2021/1226), 2000 mm … 0.8 mm; the first line names the source.
pub const IMPACT_ROUGHNESS_CSV: &str =
    include_str!("../../data/cnossos_impact_roughness_Lr_IMPACT.csv");

/// Track transfer L_H,TR (Table G-3, track part, as replaced by (EU) 2021/1226), eight
/// track types, 50 Hz … 10 kHz; the first line names the source.
pub const TRACK_TRANSFER_CSV: &str = include_str!("../../data/cnossos_track_transfer_LH_TR.csv");

/// Vehicle (wheel) transfer L_H,VEH (Table G-3, vehicle part), four wheel diameters; the
/// first line names the source.
pub const VEHICLE_TRANSFER_CSV: &str =
    include_str!("../../data/cnossos_vehicle_transfer_LH_VEH.csv");

/// Bridge transfer L_H,BRIDGE (Table G-7 as replaced by (EU) 2021/1226), the '+10 dB(A)' and
/// '+15 dB(A)' bridges; the first line names the source.
pub const BRIDGE_TRANSFER_CSV: &str =
    include_str!("../../data/cnossos_bridge_transfer_LH_BRIDGE.csv");

/// The 2015 vehicle catalogue of the reference program (`CNOSSOS_Rail_Vehicles.xml` v1.1):
/// axles and the ids of each vehicle's spectra; the first line names the source.
pub const CATALOGUE_2015_VEHICLES_CSV: &str =
    include_str!("../../data/cnossos_rail_vehicles_2015.csv");

/// The 2015 catalogues' spectra given per frequency band (transfer functions, traction,
/// aerodynamic noise), one a row; the first line names the source.
pub const CATALOGUE_2015_FREQUENCY_TABLES_CSV: &str =
    include_str!("../../data/cnossos_rail_frequency_tables_2015.csv");

/// The track type of the track transfer function L_H,TR (Table G-3, in force).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TrackType {
    /// Mono-block sleepers on a soft rail pad.
    MonoblockSoftPad,
    /// Mono-block sleepers on a medium-stiffness rail pad.
    MonoblockMediumPad,
    /// Mono-block sleepers on a stiff rail pad.
    MonoblockStiffPad,
    /// Bi-block sleepers on a soft rail pad.
    BiblockSoftPad,
    /// Bi-block sleepers on a medium-stiffness rail pad.
    BiblockMediumPad,
    /// Bi-block sleepers on a stiff rail pad.
    BiblockStiffPad,
    /// Wooden sleepers.
    WoodenSleepers,
    /// Direct fastening on a bridge (added by (EU) 2021/1226).
    DirectFasteningBridge,
}

impl TrackType {
    /// L_H,TR per band [dB re 1 pW/m per axle and 1 µm of roughness] (Table G-3, in force).
    pub fn transfer(self) -> BandLevels {
        let column = match self {
            TrackType::MonoblockSoftPad => "LH_TR_monoblock_soft_pad_dB",
            TrackType::MonoblockMediumPad => "LH_TR_monoblock_medium_pad_dB",
            TrackType::MonoblockStiffPad => "LH_TR_monoblock_stiff_pad_dB",
            TrackType::BiblockSoftPad => "LH_TR_biblock_soft_pad_dB",
            TrackType::BiblockMediumPad => "LH_TR_biblock_medium_pad_dB",
            TrackType::BiblockStiffPad => "LH_TR_biblock_stiff_pad_dB",
            TrackType::WoodenSleepers => "LH_TR_wooden_sleepers_dB",
            TrackType::DirectFasteningBridge => "LH_TR_direct_fastening_bridge_dB",
        };
        frequency_column(TRACK_TRANSFER_CSV, column)
    }
}

/// The wheel of the vehicle transfer function L_H,VEH (Table G-3, no wheel measure).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WheelType {
    /// 920 mm wheel.
    Diameter920,
    /// 840 mm wheel.
    Diameter840,
    /// 680 mm wheel.
    Diameter680,
    /// 1200 mm wheel.
    Diameter1200,
}

impl WheelType {
    /// L_H,VEH per band \[dB\] (Table G-3, in force).
    pub fn transfer(self) -> BandLevels {
        let column = match self {
            WheelType::Diameter920 => "LH_VEH_wheel_D920mm_dB",
            WheelType::Diameter840 => "LH_VEH_wheel_D840mm_dB",
            WheelType::Diameter680 => "LH_VEH_wheel_D680mm_dB",
            WheelType::Diameter1200 => "LH_VEH_wheel_D1200mm_dB",
        };
        frequency_column(VEHICLE_TRANSFER_CSV, column)
    }
}

/// A column of the contact filter A3 (Table G-2 as replaced by (EU) 2021/1226), by wheel load
/// and wheel diameter. The directive's table itself, per wavelength band: not the k a-scaled
/// filter of the physical model ([`crate::contact::ContactFilter::Cnossos`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactFilterA3 {
    /// 50 kN on a 360 mm wheel.
    Load50kNWheel360mm,
    /// 50 kN on a 680 mm wheel.
    Load50kNWheel680mm,
    /// 25 kN on a 920 mm wheel.
    Load25kNWheel920mm,
    /// 50 kN on a 920 mm wheel.
    Load50kNWheel920mm,
    /// 100 kN on a 920 mm wheel.
    Load100kNWheel920mm,
}

impl ContactFilterA3 {
    /// The column, 2000 mm … 0.8 mm \[dB\].
    pub fn table(self) -> WavelengthTable {
        let column = match self {
            ContactFilterA3::Load50kNWheel360mm => "A3_load50kN_D360mm_dB",
            ContactFilterA3::Load50kNWheel680mm => "A3_load50kN_D680mm_dB",
            ContactFilterA3::Load25kNWheel920mm => "A3_load25kN_D920mm_dB",
            ContactFilterA3::Load50kNWheel920mm => "A3_load50kN_D920mm_dB",
            ContactFilterA3::Load100kNWheel920mm => "A3_load100kN_D920mm_dB",
        };
        wavelength_column(CONTACT_FILTER_A3_CSV, column)
    }
}

/// The bridge of the bridge transfer function L_H,BRIDGE (Table G-7 as replaced by (EU)
/// 2021/1226).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BridgeType {
    /// The directive's '+10 dB(A)' bridge (the file's 'concrete or masonry').
    Plus10dBA,
    /// The directive's '+15 dB(A)' bridge (the file's 'steel ballasted').
    Plus15dBA,
}

impl BridgeType {
    /// L_H,BRIDGE per band \[dB\].
    pub fn transfer(self) -> BandLevels {
        let column = match self {
            BridgeType::Plus10dBA => "LH_BRIDGE_concrete_or_masonry_dB",
            BridgeType::Plus15dBA => "LH_BRIDGE_steel_ballasted_dB",
        };
        frequency_column(BRIDGE_TRANSFER_CSV, column)
    }
}

/// The wheel roughness of Table G-1 (in force; unchanged by (EU) 2021/1226), 1000 mm … 0.8 mm:
/// [`WheelRoughness::spectrum`] as a table to read at the bands.
pub fn wheel_roughness_in_force(roughness: WheelRoughness) -> WavelengthTable {
    WavelengthTable::from_spectrum(&roughness.spectrum())
}

/// The rail roughness of Table G-1b as replaced by (EU) 2021/1226, on all its bands 2000 mm …
/// 0.8 mm (the bands above 1000 mm are read at speeds above 180 km/h, where λ = V/50 Hz
/// exceeds 1 m). [`RailRoughness::AverageNetwork2015`] is the 2015 text's row, 1000 … 0.8 mm.
pub fn rail_roughness_table(roughness: RailRoughness) -> WavelengthTable {
    match roughness {
        RailRoughness::EnIso3095 => {
            wavelength_column(RAIL_ROUGHNESS_CSV, "Lr_TR_EN_ISO_3095_2013_dB_re_1um")
        }
        RailRoughness::AverageNetwork => wavelength_column(
            RAIL_ROUGHNESS_CSV,
            "Lr_TR_average_network_NoiseModelling_dB_re_1um",
        ),
        other => WavelengthTable::from_spectrum(&other.spectrum()),
    }
}

/// The impact roughness of one joint, switch or crossing per 100 m, L_R,IMPACT-SINGLE
/// (Table G-4 as replaced by (EU) 2021/1226), 2000 mm … 0.8 mm.
pub fn impact_roughness_single() -> WavelengthTable {
    wavelength_column(
        IMPACT_ROUGHNESS_CSV,
        "Lr_IMPACT_single_joint_switch_crossing_per_100m_dB_re_1um",
    )
}

/// A column of an in-force wavelength table (key `wavelength_exact_mm`) on all its rows.
fn wavelength_column(text: &str, column: &str) -> WavelengthTable {
    let (wavelengths, levels): (Vec<f64>, Vec<f64>) =
        compiled_column(text, "wavelength_exact_mm", column)
            .into_iter()
            .map(|(mm, level)| (mm * MM, level))
            .unzip();
    WavelengthTable::from_spectrum(
        &RoughnessSpectrum::new(&wavelengths, &levels)
            .expect("the compiled-in table is on the band grid"),
    )
}

/// A column of an in-force frequency table (24 rows, 50 Hz … 10 kHz).
fn frequency_column(text: &str, column: &str) -> BandLevels {
    let values: Vec<f64> = compiled_column(text, "f_nominal_Hz", column)
        .into_iter()
        .map(|(_, value)| value)
        .collect();
    values
        .try_into()
        .expect("a compiled-in frequency table has 24 rows")
}

/// A vehicle of the 2015 catalogue: its axles and the ids of its spectra in the catalogue's
/// tables.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct CatalogueVehicle {
    /// The catalogue id.
    pub id: u32,
    /// The catalogue's code (`SNCF BB66400`).
    pub code: String,
    /// The catalogue's description.
    pub description: String,
    /// Axles per vehicle, N_a.
    pub axles: u32,
    /// Id of its `wheel_transfer` row.
    pub wheel_transfer: u32,
    /// Id of its `contact_filter` row.
    pub contact_filter: u32,
    /// Id of its `wheel_roughness` row.
    pub wheel_roughness: u32,
    /// Id of its `traction_constant` and `traction_idling` rows.
    pub traction: u32,
    /// Id of its `aerodynamic` rows.
    pub aerodynamic: u32,
}

/// The two source heights of Annex II 2.3.1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SourceHeight {
    /// Source A, 0.5 m above the plane of the rail heads: rolling, impact, squeal, bridge,
    /// the lower part of traction and aerodynamic noise.
    A,
    /// Source B, 4.0 m above the plane of the rail heads: the upper part of traction and aerodynamic noise.
    B,
}

impl SourceHeight {
    /// 0 for A, 1 for B: the index of the height in the pairs of this module.
    pub fn index(self) -> usize {
        match self {
            SourceHeight::A => 0,
            SourceHeight::B => 1,
        }
    }
}

/// The 2015 catalogues of the reference program: vehicles, and every spectrum by table and id
/// (and source height, for traction and aerodynamic noise).
#[derive(Debug)]
pub struct Catalogue2015 {
    vehicles: HashMap<u32, CatalogueVehicle>,
    /// The table names of the files, each once; the maps below key a table by its index here,
    /// so that a look-up allocates nothing.
    names: Vec<String>,
    wavelength: HashMap<(usize, u32), WavelengthTable>,
    frequency: HashMap<(usize, u32, Option<SourceHeight>), BandLevels>,
}

impl Catalogue2015 {
    /// The catalogue, parsed once from the compiled-in files.
    pub fn get() -> &'static Catalogue2015 {
        static CATALOGUE: OnceLock<Catalogue2015> = OnceLock::new();
        CATALOGUE.get_or_init(Catalogue2015::parse)
    }

    /// The vehicle of a catalogue id.
    pub fn vehicle(&self, id: u32) -> Option<&CatalogueVehicle> {
        self.vehicles.get(&id)
    }

    /// A wavelength table (`wheel_roughness`, `contact_filter`, `rail_roughness`,
    /// `impact_roughness`) by id.
    pub fn wavelength_table(&self, table: &str, id: u32) -> Option<&WavelengthTable> {
        self.wavelength.get(&(self.name_index(table)?, id))
    }

    /// A frequency table (`wheel_transfer`, `track_transfer`, `superstructure_transfer`:
    /// no height; `traction_constant`, `traction_idling`, `aerodynamic`: per height) by id.
    pub fn frequency_table(
        &self,
        table: &str,
        id: u32,
        height: Option<SourceHeight>,
    ) -> Option<&BandLevels> {
        self.frequency.get(&(self.name_index(table)?, id, height))
    }

    fn name_index(&self, table: &str) -> Option<usize> {
        self.names.iter().position(|name| name == table)
    }

    fn parse() -> Catalogue2015 {
        let number = |field: &str| -> f64 {
            field
                .parse()
                .unwrap_or_else(|_| panic!("{field:?} in a compiled-in catalogue"))
        };
        let id = |field: &str| -> u32 {
            field
                .parse()
                .unwrap_or_else(|_| panic!("id {field:?} in a compiled-in catalogue"))
        };
        let mut vehicles = HashMap::new();
        let mut reader = commented_csv(CATALOGUE_2015_VEHICLES_CSV);
        for record in reader.records() {
            let r = record.expect("the compiled-in catalogue is valid CSV");
            let vehicle = CatalogueVehicle {
                id: id(&r[0]),
                code: r[1].to_string(),
                description: r[2].to_string(),
                axles: id(&r[3]),
                wheel_transfer: id(&r[4]),
                contact_filter: id(&r[5]),
                wheel_roughness: id(&r[6]),
                traction: id(&r[7]),
                aerodynamic: id(&r[8]),
            };
            vehicles.insert(vehicle.id, vehicle);
        }
        let mut names: Vec<String> = Vec::new();
        let mut index = |name: &str| -> usize {
            names.iter().position(|n| n == name).unwrap_or_else(|| {
                names.push(name.to_string());
                names.len() - 1
            })
        };
        let mut wavelength = HashMap::new();
        let mut reader = commented_csv(CNOSSOS_2015_WAVELENGTH_TABLES_CSV);
        let wavelengths: Vec<f64> = reader
            .headers()
            .expect("the compiled-in catalogue has a header")
            .iter()
            .skip(3)
            .map(|mm| number(mm) * MM)
            .collect();
        for record in reader.records() {
            let r = record.expect("the compiled-in catalogue is valid CSV");
            let levels: Vec<f64> = r.iter().skip(3).map(number).collect();
            let spectrum = RoughnessSpectrum::new(&wavelengths, &levels)
                .expect("the compiled-in catalogue is on the band grid");
            wavelength.insert(
                (index(&r[0]), id(&r[1])),
                WavelengthTable::from_spectrum(&spectrum),
            );
        }
        let mut frequency = HashMap::new();
        let mut reader = commented_csv(CATALOGUE_2015_FREQUENCY_TABLES_CSV);
        for record in reader.records() {
            let r = record.expect("the compiled-in catalogue is valid CSV");
            let height = match &r[2] {
                "" => None,
                "A" => Some(SourceHeight::A),
                "B" => Some(SourceHeight::B),
                other => panic!("source {other:?} in the compiled-in catalogue"),
            };
            let levels: Vec<f64> = r.iter().skip(4).map(number).collect();
            assert_eq!(levels.len(), BANDS, "a catalogue row of 24 bands");
            frequency.insert(
                (index(&r[0]), id(&r[1]), height),
                levels.try_into().expect("24 bands"),
            );
        }
        Catalogue2015 {
            vehicles,
            names,
            wavelength,
            frequency,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_catalogue_holds_every_row_of_its_files() {
        let catalogue = Catalogue2015::get();
        // 20 vehicles; 11 wavelength rows; 44 frequency rows (the files' line counts less
        // the source and header lines): no row lost to a duplicate key.
        assert_eq!(catalogue.vehicles.len(), 20);
        assert_eq!(catalogue.wavelength.len(), 11);
        assert_eq!(catalogue.frequency.len(), 44);
        let vehicle = catalogue.vehicle(7).unwrap();
        assert_eq!((vehicle.axles, vehicle.traction), (6, 7));
        let filter = catalogue.wavelength_table("contact_filter", 6).unwrap();
        assert_eq!(filter.levels_db()[31], -23.6);
        assert!((filter.wavelengths()[31] - 0.8 * MM).abs() < 1e-15);
        let aero = catalogue
            .frequency_table("aerodynamic", 3, Some(SourceHeight::B))
            .unwrap();
        assert_eq!(aero[15], 105.2);
    }

    #[test]
    fn the_in_force_tables_have_their_bands() {
        assert_eq!(
            rail_roughness_table(RailRoughness::AverageNetwork)
                .levels_db()
                .len(),
            35
        );
        assert_eq!(
            wheel_roughness_in_force(WheelRoughness::CastIronTread)
                .levels_db()
                .len(),
            32
        );
        assert_eq!(impact_roughness_single().levels_db()[34], -50.0);
        assert_eq!(TrackType::DirectFasteningBridge.transfer()[0], 75.4);
        assert_eq!(BridgeType::Plus15dBA.transfer()[0], 90.1);
        assert_eq!(
            ContactFilterA3::Load50kNWheel920mm
                .table()
                .levels_db()
                .len(),
            35
        );
    }
}
