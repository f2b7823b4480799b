//! `[roughness]`, `[contact_filter]` and `[noise]`: the inputs of the noise stage (section 6.2)
//! beyond the wheel and the track.

use serde::{Deserialize, Serialize};

use crate::contact::ContactFilter;
use crate::error::{Error, Result};
use crate::roughness::{RailRoughness, RoughnessSpectrum, WheelRoughness};
use crate::scenario::{Checker, ReadFile};
use crate::units::KN;

/// Wheel roughness of `[roughness] wheel`: a CNOSSOS-EU table or none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WheelRoughnessName {
    /// Cast-iron tread brakes (the paper's "typical tread-braked" wheel), the default.
    #[default]
    CastIronTread,
    /// Composite (K-block) tread brakes.
    Composite,
    /// Disc brakes.
    DiscBrake,
    /// No wheel roughness.
    None,
}

/// Rail roughness of `[roughness] rail`: a CNOSSOS-EU table or none.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RailRoughnessName {
    /// The EN ISO 3095:2013 limit ("good-quality track"), the default.
    #[default]
    #[serde(rename = "en-iso-3095")]
    EnIso3095,
    /// An average network (the text in force, (EU) 2021/1226).
    AverageNetwork,
    /// An average network as in the 2015 text.
    #[serde(rename = "average-network-2015")]
    AverageNetwork2015,
    /// No rail roughness.
    None,
}

/// The `[roughness]` table: the rolling-noise source, wheel and rail roughness added
/// incoherently. Default: cast-iron tread-braked wheel on EN ISO 3095 rail.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoughnessSpec {
    /// Label of the source in outputs; default `roughness (<wheel> + <rail>)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// `"cast-iron-tread"` (default), `"composite"`, `"disc-brake"` or `"none"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel: Option<WheelRoughnessName>,
    /// `"en-iso-3095"` (default), `"average-network"`, `"average-network-2015"` or `"none"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail: Option<RailRoughnessName>,
    /// A measured wheel roughness CSV (`wavelength_m` or `wavelength_mm`, `level_db` re 1 µm),
    /// relative to the scenario file, instead of `wheel`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_file: Option<String>,
    /// A measured rail roughness CSV, likewise, instead of `rail`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_file: Option<String>,
}

/// The rolling-noise sources of a scenario: one `[roughness]` table, or several as
/// `[[roughness]]` (to compare brake types or tracks side by side), each with its own `name`.
/// Without either, one source of the defaults (cast-iron tread on EN ISO 3095 rail).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RoughnessList(pub Vec<RoughnessSpec>);

impl RoughnessList {
    /// The sources' roughness, read through `read_file` for the files.
    ///
    /// # Errors
    /// As [`RoughnessSpec::roughness`], with the table's place among several; two sources
    /// with the same label.
    pub fn sources(&self, read_file: ReadFile) -> Result<Vec<RollingRoughness>> {
        if self.0.is_empty() {
            return Ok(vec![RoughnessSpec::default().roughness(read_file)?]);
        }
        let several = self.0.len() > 1;
        let sources = self
            .0
            .iter()
            .enumerate()
            .map(|(i, spec)| {
                spec.roughness(read_file).map_err(|e| {
                    if several {
                        e.within(format!("[[roughness]] {}", i + 1))
                    } else {
                        e
                    }
                })
            })
            .collect::<Result<Vec<_>>>()?;
        for (i, source) in sources.iter().enumerate() {
            if let Some(j) = sources[..i].iter().position(|s| s.label == source.label) {
                return Err(Error::Inconsistent {
                    message: format!(
                        "[[roughness]] {} and {} are both labelled \"{}\"; give each a `name`",
                        j + 1,
                        i + 1,
                        source.label
                    ),
                });
            }
        }
        Ok(sources)
    }
}

impl Serialize for RoughnessList {
    fn serialize<S: serde::Serializer>(
        &self,
        serializer: S,
    ) -> std::result::Result<S::Ok, S::Error> {
        match self.0.as_slice() {
            [one] => one.serialize(serializer),
            many => many.serialize(serializer),
        }
    }
}

impl<'de> Deserialize<'de> for RoughnessList {
    fn deserialize<D: serde::Deserializer<'de>>(
        deserializer: D,
    ) -> std::result::Result<Self, D::Error> {
        use serde::de::Error as _;
        // A table is one source, an array of tables several.
        match toml::Value::deserialize(deserializer)? {
            toml::Value::Array(tables) => tables
                .into_iter()
                .map(|t| t.try_into().map_err(D::Error::custom))
                .collect::<std::result::Result<Vec<_>, _>>()
                .map(RoughnessList),
            table => table
                .try_into()
                .map(|one| RoughnessList(vec![one]))
                .map_err(D::Error::custom),
        }
    }
}

/// The roughness of a rolling-noise source, ready to map onto frequency bands.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollingRoughness {
    /// Its label in outputs (starts with `roughness`).
    pub label: String,
    /// The wheel's and the rail's spectra, each on its own bands (added as energy after the
    /// mapping to frequency).
    pub spectra: Vec<RoughnessSpectrum>,
}

impl RoughnessSpec {
    /// The spectra this table names, read through `read_file` for the files.
    ///
    /// # Errors
    /// [`Error::Inconsistent`] when both a table name and a file are given for one side, or
    /// both sides are `none`; a file that cannot be read or parsed, named by its key.
    pub fn roughness(&self, read_file: ReadFile) -> Result<RollingRoughness> {
        let wheel = self.side(
            "wheel",
            self.wheel_file.as_deref(),
            self.wheel.map(|w| w != WheelRoughnessName::None),
            || wheel_table(self.wheel.unwrap_or_default()),
            read_file,
        )?;
        let rail = self.side(
            "rail",
            self.rail_file.as_deref(),
            self.rail.map(|r| r != RailRoughnessName::None),
            || rail_table(self.rail.unwrap_or_default()),
            read_file,
        )?;
        let spectra: Vec<RoughnessSpectrum> = [&wheel, &rail]
            .into_iter()
            .filter_map(|s| s.as_ref().map(|(spectrum, _)| spectrum.clone()))
            .collect();
        if spectra.is_empty() {
            return Err(Error::Inconsistent {
                message: "[roughness]: wheel = \"none\" and rail = \"none\" leave no roughness; \
                          set [noise] include_roughness = false instead"
                    .to_string(),
            });
        }
        let names: Vec<String> = [wheel, rail]
            .into_iter()
            .flatten()
            .map(|(_, name)| name)
            .collect();
        let label = self
            .name
            .clone()
            .unwrap_or_else(|| format!("roughness ({})", names.join(" + ")));
        Ok(RollingRoughness { label, spectra })
    }

    /// One side's spectrum and its name: the file, the table, or none.
    fn side(
        &self,
        side: &str,
        file: Option<&str>,
        table_given: Option<bool>,
        table: impl Fn() -> Option<(RoughnessSpectrum, String)>,
        read_file: ReadFile,
    ) -> Result<Option<(RoughnessSpectrum, String)>> {
        let Some(name) = file else {
            return Ok(table());
        };
        if table_given.is_some() {
            return Err(Error::Inconsistent {
                message: format!("[roughness]: give either {side} or {side}_file, not both"),
            });
        }
        let place = format!("[roughness] {side}_file = \"{name}\"");
        let text = read_file(name).map_err(|message| Error::Inconsistent {
            message: format!("{place}: {message}"),
        })?;
        let spectrum = RoughnessSpectrum::from_csv(&text, name).map_err(|e| e.within(place))?;
        Ok(Some((spectrum, format!("{side} {name}"))))
    }
}

fn wheel_table(name: WheelRoughnessName) -> Option<(RoughnessSpectrum, String)> {
    let (table, label) = match name {
        WheelRoughnessName::CastIronTread => (WheelRoughness::CastIronTread, "cast-iron tread"),
        WheelRoughnessName::Composite => (WheelRoughness::Composite, "composite tread"),
        WheelRoughnessName::DiscBrake => (WheelRoughness::DiscBrake, "disc-braked wheel"),
        WheelRoughnessName::None => return None,
    };
    Some((table.spectrum(), label.to_string()))
}

fn rail_table(name: RailRoughnessName) -> Option<(RoughnessSpectrum, String)> {
    let (table, label) = match name {
        RailRoughnessName::EnIso3095 => (RailRoughness::EnIso3095, "EN ISO 3095 rail"),
        RailRoughnessName::AverageNetwork => {
            (RailRoughness::AverageNetwork, "average-network rail")
        }
        RailRoughnessName::AverageNetwork2015 => (
            RailRoughness::AverageNetwork2015,
            "average-network rail (2015)",
        ),
        RailRoughnessName::None => return None,
    };
    Some((table.spectrum(), label.to_string()))
}

/// The `[contact_filter]` table: how the contact patch filters a rolling roughness. A flat's
/// equivalent roughness is never filtered: eq. (10) already holds the contact.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactFilterSpec {
    /// `"cnossos"` (default: CNOSSOS-EU A3 scaled by k·a), `"analytic"` ([2J₁(ka)/ka]²) or
    /// `"none"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<ContactFilter>,
    /// Wheel load the patch is sized for \[kN\]; default the load of each case (so the filter
    /// follows the load); set it to hold the filter fixed across loads.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_kn: Option<f64>,
}

impl ContactFilterSpec {
    /// Checks every value against its range.
    ///
    /// # Errors
    /// A value outside its domain, or implausible unless allowed.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.optional("[contact_filter]", "load_kn", self.load_kn)
    }

    /// The filter.
    pub fn filter(&self) -> ContactFilter {
        self.kind.unwrap_or(ContactFilter::Cnossos)
    }

    /// The load the patch is sized for at a case's load W \[N\] \[N\].
    pub fn load(&self, case_load: f64) -> f64 {
        self.load_kn.map_or(case_load, |l| l * KN)
    }
}

/// What excites the noise model for a defect (`[noise] input`, `--input`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DefectInput {
    /// The equivalent roughness of eq. (10) from the time-domain run (the paper's method).
    #[default]
    EquivalentRoughness,
    /// The relative displacement input x₀ of the defect itself (Fig. 22's thin lines), which
    /// ignores the loss of contact.
    X0,
}

/// Default relative accuracy of each band mean of the noise model: 1e-4 (4e-4 dB).
pub const DEFAULT_BAND_TOLERANCE: f64 = 1e-4;

/// The `[noise]` table; every key is optional.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseSpec {
    /// What excites the model for a defect: `"equivalent-roughness"` (default) or `"x0"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub input: Option<DefectInput>,
    /// Whether the `[roughness]` source (default tread-braked) is a source; default true.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub include_roughness: Option<bool>,
    /// Whether each `[[defect]]` is a source; default true.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub include_defects: Option<bool>,
    /// Relative accuracy of each band mean; default 1e-4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub band_tolerance: Option<f64>,
    /// Speeds of `railnoise noise-sweep` [km/h]; default 30–200 km/h in steps of 10 (Fig. 21).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speeds_kmh: Option<Vec<f64>>,
    /// Static wheel loads of `railnoise noise-sweep` \[kN\]; default `[vehicle] static_load_kn`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loads_kn: Option<Vec<f64>>,
}

impl NoiseSpec {
    /// Checks every value against its range.
    ///
    /// # Errors
    /// A value outside its domain, or implausible unless allowed.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.optional("[noise]", "band_tolerance", self.band_tolerance)?;
        if let Some(speeds) = &self.speeds_kmh {
            checker.list("[noise]", "speeds_kmh", speeds)?;
        }
        if let Some(loads) = &self.loads_kn {
            checker.list("[noise]", "loads_kn", loads)?;
        }
        Ok(())
    }
}
