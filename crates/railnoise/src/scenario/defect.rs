//! `[[defect]]`: the defects to run, each with any further defects on the same wheel.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::geometry::{
    ChordFlat, Defect, MeasuredProfile, NewFlatForm, ParabolicFlat, PlacedDefect, RailDip, Surface,
    WheelTrajectory,
};
use crate::scenario::{keyed, range_of, Checker};
use crate::units::MM;

/// The table name in messages and in the range table.
const TABLE: &str = "[[defect]]";

/// The kinds of defect a scenario can name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DefectKind {
    /// A newly formed flat (eqs. 1–3).
    NewFlat,
    /// A rounded flat (eq. 4, Appendix A).
    RoundedFlat,
    /// A cosine dip in the railhead (eqs. 5–6).
    RailDip,
    /// A measured profile from a CSV file (rolling-circle envelope).
    Profile,
}

/// Reads a file named in a scenario (a measured profile); the caller decides where files live.
pub type ReadFile<'a> = &'a dyn Fn(&str) -> std::result::Result<String, String>;

/// One `[[defect]]` table (or one entry of its `[[defect.also]]` list), by `kind`; each kind
/// takes exactly its own keys. `name`, `position_mm` and `also` are shared by every kind and
/// repeated in each, because serde cannot flatten them into a table that refuses unknown keys.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum DefectSpec {
    /// A newly formed flat: its depth, its length or both.
    NewFlat {
        /// A label for tables and plots; default: kind and dimensions.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Depth \[mm\].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        depth_mm: Option<f64>,
        /// Length \[mm\].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        length_mm: Option<f64>,
        /// `"approximate"` (eq. 2, default) or `"exact"` (eq. 1).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        form: Option<NewFlatForm>,
        /// In `[[defect.also]]`: distance around the tread from the start of the main defect
        /// to the start of this one \[mm\].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        position_mm: Option<f64>,
        /// Further defects on the same wheel.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        also: Vec<DefectSpec>,
    },
    /// A rounded flat.
    RoundedFlat {
        /// A label for tables and plots.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Depth \[mm\].
        depth_mm: f64,
        /// Length \[mm\].
        length_mm: f64,
        /// In `[[defect.also]]`: position around the tread \[mm\].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        position_mm: Option<f64>,
        /// Further defects on the same wheel.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        also: Vec<DefectSpec>,
    },
    /// A cosine dip in the railhead.
    RailDip {
        /// A label for tables and plots.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// Depth \[mm\].
        depth_mm: f64,
        /// Length \[mm\].
        length_mm: f64,
        /// In `[[defect.also]]`: position around the tread \[mm\].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        position_mm: Option<f64>,
        /// Further defects on the same wheel.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        also: Vec<DefectSpec>,
    },
    /// A measured profile.
    Profile {
        /// A label for tables and plots.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        name: Option<String>,
        /// The CSV file, relative to the scenario file.
        file: String,
        /// `"wheel"` (default) or `"rail"`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        surface: Option<Surface>,
        /// In `[[defect.also]]`: position around the tread \[mm\].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        position_mm: Option<f64>,
        /// Further defects on the same wheel.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        also: Vec<DefectSpec>,
    },
}

impl DefectSpec {
    /// Which kind.
    pub fn kind(&self) -> DefectKind {
        match self {
            DefectSpec::NewFlat { .. } => DefectKind::NewFlat,
            DefectSpec::RoundedFlat { .. } => DefectKind::RoundedFlat,
            DefectSpec::RailDip { .. } => DefectKind::RailDip,
            DefectSpec::Profile { .. } => DefectKind::Profile,
        }
    }

    /// The label given with `name`.
    pub fn name(&self) -> Option<&str> {
        self.shared().0.as_deref()
    }

    /// The position given with `position_mm` \[mm\].
    pub fn position_mm(&self) -> Option<f64> {
        self.shared().1
    }

    /// The further defects on the same wheel.
    pub fn also(&self) -> &[DefectSpec] {
        self.shared().2
    }

    fn shared(&self) -> (&Option<String>, Option<f64>, &[DefectSpec]) {
        match self {
            DefectSpec::NewFlat {
                name,
                position_mm,
                also,
                ..
            }
            | DefectSpec::RoundedFlat {
                name,
                position_mm,
                also,
                ..
            }
            | DefectSpec::RailDip {
                name,
                position_mm,
                also,
                ..
            }
            | DefectSpec::Profile {
                name,
                position_mm,
                also,
                ..
            } => (name, *position_mm, also),
        }
    }

    /// Checks this defect's values, and its companions', against their ranges.
    ///
    /// # Errors
    /// The first value outside its domain or, unless allowed, its plausible range, with the
    /// `[[defect.also]]` entry it is in.
    pub fn check(&self, checker: &mut Checker, radius: f64) -> Result<()> {
        if let DefectSpec::NewFlat {
            depth_mm,
            length_mm,
            ..
        } = self
        {
            check_implied(*depth_mm, *length_mm, radius, checker)?;
        }
        let (depth, length) = match self {
            DefectSpec::NewFlat {
                depth_mm,
                length_mm,
                ..
            } => (*depth_mm, *length_mm),
            DefectSpec::RoundedFlat {
                depth_mm,
                length_mm,
                ..
            }
            | DefectSpec::RailDip {
                depth_mm,
                length_mm,
                ..
            } => (Some(*depth_mm), Some(*length_mm)),
            DefectSpec::Profile { .. } => (None, None),
        };
        checker.optional(TABLE, "depth_mm", depth)?;
        checker.optional(TABLE, "length_mm", length)?;
        checker.optional(TABLE, "position_mm", self.position_mm())?;
        for (i, other) in self.also().iter().enumerate() {
            other
                .check(checker, radius)
                .map_err(|e| e.within(also_context(i, other)))?;
        }
        Ok(())
    }

    /// The wheel trajectory of this defect and its companions on a wheel of radius r \[m\].
    ///
    /// # Errors
    /// Invalid geometry, overlaps, a `position_mm` on the main defect, nested `also`.
    pub fn trajectory(&self, radius: f64, read_file: ReadFile) -> Result<WheelTrajectory> {
        if self.position_mm().is_some() {
            return Err(Error::Inconsistent {
                message: "position_mm belongs in [[defect.also]] entries; the main defect starts \
                          at 0"
                    .to_string(),
            });
        }
        let mut placed = vec![PlacedDefect {
            position: 0.0,
            defect: self.defect(radius, read_file)?,
        }];
        for (i, other) in self.also().iter().enumerate() {
            let placed_other = other
                .placed(radius, read_file)
                .map_err(|e| e.within(also_context(i, other)))?;
            placed.push(placed_other);
        }
        WheelTrajectory::new(placed, radius).map_err(|e| keyed(TABLE, e))
    }

    /// The label of the case: the name, or the defects' own labels.
    pub fn label(&self, trajectory: &WheelTrajectory) -> String {
        self.name()
            .map_or_else(|| trajectory.label(), str::to_string)
    }

    fn placed(&self, radius: f64, read_file: ReadFile) -> Result<PlacedDefect> {
        if !self.also().is_empty() {
            return Err(Error::Inconsistent {
                message: "[[defect.also]] entries cannot have their own `also`".to_string(),
            });
        }
        let position = self.position_mm().ok_or_else(|| Error::MissingKey {
            key: "position_mm".to_string(),
            table: "[[defect.also]]".to_string(),
        })?;
        Ok(PlacedDefect {
            position: position * MM,
            defect: self.defect(radius, read_file)?,
        })
    }

    /// The defect itself.
    fn defect(&self, radius: f64, read_file: ReadFile) -> Result<Defect> {
        self.unkeyed_defect(radius, read_file)
            .map_err(|e| keyed(TABLE, e))
    }

    fn unkeyed_defect(&self, radius: f64, read_file: ReadFile) -> Result<Defect> {
        match self {
            DefectSpec::NewFlat {
                depth_mm,
                length_mm,
                form,
                ..
            } => new_flat(
                depth_mm.map(|d| d * MM),
                length_mm.map(|l| l * MM),
                *form,
                radius,
            ),
            DefectSpec::RoundedFlat {
                depth_mm,
                length_mm,
                ..
            } => Ok(Defect::RoundedFlat(ParabolicFlat::rounded_flat(
                depth_mm * MM,
                length_mm * MM,
                radius,
            )?)),
            DefectSpec::RailDip {
                depth_mm,
                length_mm,
                ..
            } => Ok(Defect::RailDip(RailDip::new(
                depth_mm * MM,
                length_mm * MM,
                radius,
            )?)),
            DefectSpec::Profile { file, surface, .. } => {
                let text = read_file(file).map_err(|message| Error::Profile {
                    source_name: file.clone(),
                    line: 0,
                    message,
                })?;
                Ok(Defect::Measured(MeasuredProfile::from_csv(
                    &text,
                    file,
                    surface.unwrap_or_default(),
                    radius,
                )?))
            }
        }
    }
}

/// A new flat from its depth and/or length [m], by the form asked for.
fn new_flat(
    depth: Option<f64>,
    length: Option<f64>,
    form: Option<NewFlatForm>,
    radius: f64,
) -> Result<Defect> {
    match form.unwrap_or_default() {
        NewFlatForm::Approximate => {
            if depth.is_none() && length.is_none() {
                return Err(Error::MissingKey {
                    key: "depth_mm or length_mm".to_string(),
                    table: "kind = \"new-flat\"".to_string(),
                });
            }
            Ok(Defect::NewFlat(ParabolicFlat::new_flat(
                depth, length, radius,
            )?))
        }
        NewFlatForm::Exact => {
            if length.is_some() {
                return Err(Error::KeyNotForKind {
                    key: "length_mm".to_string(),
                    kind: "form = \"exact\" (eq. 1 fixes the length)".to_string(),
                    allowed: vec!["depth_mm".to_string()],
                });
            }
            let depth = depth.ok_or_else(|| Error::MissingKey {
                key: "depth_mm".to_string(),
                table: "form = \"exact\"".to_string(),
            })?;
            Ok(Defect::NewFlatExact(ChordFlat::new(depth, radius)?))
        }
    }
}

/// A new flat given by one dimension implies the other (d = l²/8r): that one must stay
/// representable too (a 3 µm flat is 2.4e-12 m deep, below any number its spectrum can hold).
fn check_implied(
    depth_mm: Option<f64>,
    length_mm: Option<f64>,
    radius: f64,
    checker: &mut Checker,
) -> Result<()> {
    let radius_mm = radius / MM;
    match (depth_mm, length_mm) {
        (None, Some(l)) => checker.implied(
            range_of(TABLE, "depth_mm"),
            &format!("the depth l²/8r implied by length_mm = {l}"),
            crate::geometry::new_flat_depth(l, radius_mm),
        ),
        (Some(d), None) => checker.implied(
            range_of(TABLE, "length_mm"),
            &format!("the length √(8rd) implied by depth_mm = {d}"),
            crate::geometry::new_flat_length(d, radius_mm),
        ),
        _ => Ok(()),
    }
}

/// The context of a `[[defect.also]]` entry (one-based).
fn also_context(i: usize, other: &DefectSpec) -> String {
    format!("[[defect.also]] {} ({})", i + 1, kebab(other.kind()))
}

/// The scenario spelling of a kind.
pub fn kebab(kind: DefectKind) -> &'static str {
    match kind {
        DefectKind::NewFlat => "new-flat",
        DefectKind::RoundedFlat => "rounded-flat",
        DefectKind::RailDip => "rail-dip",
        DefectKind::Profile => "profile",
    }
}
