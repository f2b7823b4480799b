//! `[modal_wheel]`: the wheel's modes for the frequency-domain stages, from the axisymmetric
//! finite-element model of a cross-section, or read from a modal data file.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::scenario::ReadFile;
use crate::scenario::{keyed, Checker};
use crate::units::{count_error, GPA, MM};

/// The table name in messages and in the range table.
const TABLE: &str = "[modal_wheel]";
use crate::wheel::fe::{
    element_size_error, estimated_elements, mesh, modal_analysis_with_progress, HubBoundary,
    Material, Mesh, ModalOptions, SectionPolygon, WheelSection, MAX_ELEMENTS,
};
use crate::wheel::{DampingRule, ModalWheel};

/// Default target element size \[mm\]: within 0.1 % of a 3.5 mm mesh for every mode below
/// 6 kHz (docs/wheel-modes.md).
pub const DEFAULT_ELEMENT_SIZE_MM: f64 = 10.0;

/// Unsprung mass per wheel of the paper's wheelset \[kg\]: M_w of Fig. 7.
pub const DEFAULT_AXLE_MASS_KG: f64 = 600.0;

/// The named cross-sections.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SectionName {
    /// The idealised UIC 920 mm freight wheel (docs/wheel-modes.md), dimensions overridable.
    #[serde(rename = "uic-920-freight")]
    Uic920Freight,
    /// A user outline, `outline_mm` with `contact_point_mm`.
    Outline,
}

/// How the bore is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum HubName {
    /// On a rigid, immovable axle.
    #[default]
    Fixed,
    /// Free.
    Free,
    /// On a rigid axle moving as `hub_mass_kg`.
    Mass,
}

/// The `[modal_wheel]` table; every key is optional.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalWheelSpec {
    /// Modes computed elsewhere (JSON, the format `railnoise wheel-modes` writes), relative to
    /// the scenario file; excludes every other key.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes_file: Option<String>,
    /// `"uic-920-freight"` (default) or `"outline"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub section: Option<SectionName>,
    /// Outline vertices (r, z) \[mm\], for `section = "outline"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outline_mm: Option<Vec<[f64; 2]>>,
    /// The nominal contact point (r, z) on the outline \[mm\], for `section = "outline"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_point_mm: Option<[f64; 2]>,
    /// Preset overrides \[mm\] (see `WheelSection`): default the preset's, with the tread radius
    /// taken from `[wheel] radius_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tread_radius_mm: Option<f64>,
    /// Rim width \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rim_width_mm: Option<f64>,
    /// Rim depth below the tread \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rim_depth_mm: Option<f64>,
    /// Web thickness \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub web_thickness_mm: Option<f64>,
    /// Axial offset of the web mid-plane from the taping line \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub web_offset_mm: Option<f64>,
    /// Bore radius \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hub_bore_radius_mm: Option<f64>,
    /// Hub outer radius \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hub_outer_radius_mm: Option<f64>,
    /// Hub width \[mm\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hub_width_mm: Option<f64>,
    /// Target element size \[mm\]; default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub element_size_mm: Option<f64>,
    /// Most elements of the mesh, a bound on the work of the solve; default
    /// [`DEFAULT_MAX_ELEMENTS`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_elements: Option<usize>,
    /// Keep modes below this \[Hz\]; default 6000 (section 6.2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frequency_limit_hz: Option<f64>,
    /// Highest circumferential order; default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_order: Option<u32>,
    /// `"fixed"` (default), `"free"` or `"mass"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hub: Option<HubName>,
    /// Mass moving with the bore for `hub = "mass"` \[kg\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hub_mass_kg: Option<f64>,
    /// Unsprung mass per wheel moving rigidly with a held bore \[kg\], added to the receptance
    /// as the wheelset's rigid-body motion; default 600 (the paper's M_w, Fig. 7) with
    /// `hub = "fixed"`, none otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axle_mass_kg: Option<f64>,
    /// Loss factor of modes with n ≥ 2; default 1e-4 (section 5.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loss_factor: Option<f64>,
    /// Loss factor of n = 0 modes; default 2e-3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loss_factor_n0: Option<f64>,
    /// Loss factor of n = 1 modes; default 2e-2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub loss_factor_n1: Option<f64>,
    /// Young's modulus of the wheel steel \[GPa\]; default 210.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus_gpa: Option<f64>,
    /// Poisson's ratio of the wheel steel; default 0.3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    /// Density of the wheel steel [kg/m³]; default 7850.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density_kg_per_m3: Option<f64>,
}

/// Default most elements of a finite-element wheel mesh: about 30 s of solving for orders
/// 0 … 10 (measured with `railnoise wheel-modes`: the preset at 3 mm, about 4 500 elements,
/// 29 s; at the default 10 mm, about 410, 1 s).
pub const DEFAULT_MAX_ELEMENTS: usize = 5_000;

/// The finite-element model a `[modal_wheel]` table describes.
#[derive(Debug, Clone, PartialEq)]
pub struct FiniteElementWheel {
    /// The cross-section outline.
    pub outline: SectionPolygon,
    /// Its mesh.
    pub mesh: Mesh,
    /// The wheel steel.
    pub material: Material,
    /// Orders, limit, hub and damping.
    pub options: ModalOptions,
}

impl ModalWheelSpec {
    /// Whether the modes come from a file rather than the finite-element model.
    pub fn from_file(&self) -> bool {
        self.modes_file.is_some()
    }

    /// Checks every value against its range.
    ///
    /// # Errors
    /// The first value outside its domain or, unless allowed, its plausible range.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        let keys = [
            ("tread_radius_mm", self.tread_radius_mm),
            ("rim_width_mm", self.rim_width_mm),
            ("rim_depth_mm", self.rim_depth_mm),
            ("web_thickness_mm", self.web_thickness_mm),
            ("web_offset_mm", self.web_offset_mm),
            ("hub_bore_radius_mm", self.hub_bore_radius_mm),
            ("hub_outer_radius_mm", self.hub_outer_radius_mm),
            ("hub_width_mm", self.hub_width_mm),
            ("element_size_mm", self.element_size_mm),
            ("frequency_limit_hz", self.frequency_limit_hz),
            ("hub_mass_kg", self.hub_mass_kg),
            ("axle_mass_kg", self.axle_mass_kg),
            ("loss_factor", self.loss_factor),
            ("loss_factor_n0", self.loss_factor_n0),
            ("loss_factor_n1", self.loss_factor_n1),
            ("youngs_modulus_gpa", self.youngs_modulus_gpa),
            ("poisson_ratio", self.poisson_ratio),
            ("density_kg_per_m3", self.density_kg_per_m3),
        ];
        keys.iter()
            .try_for_each(|(key, value)| checker.optional(TABLE, key, *value))
    }

    /// The finite-element model, for a wheel of rolling radius `radius` \[m\] unless the table
    /// sets its own.
    ///
    /// # Errors
    /// Keys that do not belong together, invalid dimensions or options, a bad outline; each
    /// with the table, and with its key when the value is one.
    pub fn model(&self, radius: f64) -> Result<FiniteElementWheel> {
        self.unkeyed_model(radius)
            .map_err(|e| keyed(TABLE, e).within(TABLE))
    }

    fn unkeyed_model(&self, radius: f64) -> Result<FiniteElementWheel> {
        if self.modes_file.is_some() {
            return Err(Error::Inconsistent {
                message: "modes_file excludes the finite-element keys".to_string(),
            });
        }
        let outline = self.outline(radius)?;
        let size = self.element_size_mm.unwrap_or(DEFAULT_ELEMENT_SIZE_MM);
        self.check_work(&outline, size * MM)?;
        let mesh = mesh(&outline, size * MM)?;
        let material = self.material()?;
        let options = self.options()?;
        Ok(FiniteElementWheel {
            outline,
            mesh,
            material,
            options,
        })
    }

    /// The modes: from `modes_file`, or by solving the model (`progress(n)` after order n).
    ///
    /// # Errors
    /// As for [`ModalWheelSpec::model`]; an unreadable or invalid modes file.
    pub fn modal_wheel(
        &self,
        radius: f64,
        read_file: ReadFile,
        progress: &mut dyn FnMut(u32),
    ) -> Result<ModalWheel> {
        self.unkeyed_modal_wheel(radius, read_file, progress)
            .map_err(|e| keyed(TABLE, e).within(TABLE))
    }

    fn unkeyed_modal_wheel(
        &self,
        radius: f64,
        read_file: ReadFile,
        progress: &mut dyn FnMut(u32),
    ) -> Result<ModalWheel> {
        if let Some(file) = &self.modes_file {
            let others = ModalWheelSpec {
                modes_file: None,
                ..self.clone()
            };
            if others != ModalWheelSpec::default() {
                return Err(Error::Inconsistent {
                    message: "modes_file excludes every other [modal_wheel] key".to_string(),
                });
            }
            let text = read_file(file).map_err(|message| Error::ModalData {
                message: format!("{file}: {message}"),
            })?;
            return ModalWheel::from_json(&text).map_err(|e| e.within(file));
        }
        let model = self.unkeyed_model(radius)?;
        let mut wheel =
            modal_analysis_with_progress(&model.mesh, &model.material, &model.options, progress)?;
        wheel.axle_mass = self.axle_mass()?;
        Ok(wheel)
    }

    /// Refuses a mesh of more than `max_elements` before it is made: the solve's time grows
    /// faster than its element count.
    fn check_work(&self, outline: &SectionPolygon, element_size: f64) -> Result<()> {
        let limit = self.max_elements.unwrap_or(DEFAULT_MAX_ELEMENTS);
        if limit == 0 || limit > MAX_ELEMENTS {
            return Err(count_error(
                "max_elements",
                limit,
                format!("1 to {MAX_ELEMENTS}"),
            ));
        }
        let estimate = estimated_elements(outline, element_size);
        if estimate <= limit as f64 {
            return Ok(());
        }
        Err(element_size_error(
            element_size,
            format!(
                "large enough for at most max_elements = {limit} elements (this section would \
                 have about {estimate:.0}; {DEFAULT_MAX_ELEMENTS} take some 30 s to solve); \
                 raise [modal_wheel] max_elements to run it"
            ),
        ))
    }

    /// The rigid unsprung mass added to the receptance [kg].
    fn axle_mass(&self) -> Result<f64> {
        match (self.hub.unwrap_or_default(), self.axle_mass_kg) {
            (HubName::Fixed, None) => Ok(DEFAULT_AXLE_MASS_KG),
            (HubName::Fixed, Some(mass)) => Ok(mass),
            (_, None) => Ok(0.0),
            (_, Some(_)) => Err(Error::Inconsistent {
                message: "axle_mass_kg is read only with hub = \"fixed\" (a free or mass-loaded hub carries its own rigid-body motion)".to_string(),
            }),
        }
    }

    fn outline(&self, radius: f64) -> Result<SectionPolygon> {
        let overrides = [
            self.tread_radius_mm,
            self.rim_width_mm,
            self.rim_depth_mm,
            self.web_thickness_mm,
            self.web_offset_mm,
            self.hub_bore_radius_mm,
            self.hub_outer_radius_mm,
            self.hub_width_mm,
        ];
        match self.section.unwrap_or(SectionName::Uic920Freight) {
            SectionName::Uic920Freight => {
                if self.outline_mm.is_some() || self.contact_point_mm.is_some() {
                    return Err(Error::Inconsistent {
                        message: "outline_mm and contact_point_mm are read only with section = \"outline\"".to_string(),
                    });
                }
                let preset = WheelSection::uic_920_freight();
                let mm = |value: Option<f64>, default: f64| value.map_or(default, |v| v * MM);
                let section = WheelSection {
                    tread_radius: mm(self.tread_radius_mm, radius),
                    rim_width: mm(self.rim_width_mm, preset.rim_width),
                    rim_depth: mm(self.rim_depth_mm, preset.rim_depth),
                    web_thickness: mm(self.web_thickness_mm, preset.web_thickness),
                    web_offset: mm(self.web_offset_mm, preset.web_offset),
                    hub_bore_radius: mm(self.hub_bore_radius_mm, preset.hub_bore_radius),
                    hub_outer_radius: mm(self.hub_outer_radius_mm, preset.hub_outer_radius),
                    hub_width: mm(self.hub_width_mm, preset.hub_width),
                    ..preset
                };
                section.validate()?;
                section.outline()
            }
            SectionName::Outline => {
                if overrides.iter().any(Option::is_some) {
                    return Err(Error::Inconsistent {
                        message: "the preset's dimension keys are read only with section = \"uic-920-freight\"".to_string(),
                    });
                }
                let (Some(vertices), Some(contact)) = (&self.outline_mm, self.contact_point_mm)
                else {
                    return Err(Error::MissingKey {
                        key: "outline_mm and contact_point_mm".to_string(),
                        table: "[modal_wheel] with section = \"outline\"".to_string(),
                    });
                };
                let polygon = SectionPolygon {
                    vertices: vertices.iter().map(|[r, z]| [r * MM, z * MM]).collect(),
                    contact_point: [contact[0] * MM, contact[1] * MM],
                };
                polygon.validate()?;
                Ok(polygon)
            }
        }
    }

    fn material(&self) -> Result<Material> {
        let steel = Material::steel();
        let material = Material {
            young_modulus: self
                .youngs_modulus_gpa
                .map_or(steel.young_modulus, |e| e * GPA),
            poisson_ratio: self.poisson_ratio.unwrap_or(steel.poisson_ratio),
            density: self.density_kg_per_m3.unwrap_or(steel.density),
        };
        material.validate()?;
        Ok(material)
    }

    fn options(&self) -> Result<ModalOptions> {
        let defaults = ModalOptions::default();
        let hub = match (self.hub.unwrap_or_default(), self.hub_mass_kg) {
            (HubName::Fixed, None) => HubBoundary::Fixed,
            (HubName::Free, None) => HubBoundary::Free,
            (HubName::Mass, Some(mass)) => HubBoundary::Mass { mass },
            (HubName::Mass, None) => {
                return Err(Error::MissingKey {
                    key: "hub_mass_kg".to_string(),
                    table: "[modal_wheel] with hub = \"mass\"".to_string(),
                })
            }
            (_, Some(_)) => {
                return Err(Error::Inconsistent {
                    message: "hub_mass_kg is read only with hub = \"mass\"".to_string(),
                })
            }
        };
        let rule = DampingRule::default();
        let options = ModalOptions {
            frequency_limit: self.frequency_limit_hz.unwrap_or(defaults.frequency_limit),
            max_order: self.max_order.unwrap_or(defaults.max_order),
            hub,
            damping: DampingRule {
                order_0: self.loss_factor_n0.unwrap_or(rule.order_0),
                order_1: self.loss_factor_n1.unwrap_or(rule.order_1),
                higher_orders: self.loss_factor.unwrap_or(rule.higher_orders),
            },
        };
        options.validate()?;
        Ok(options)
    }
}
