//! Modal analysis of a meshed wheel section: orders n = 0 … N, every mode below a limit.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::units::{require_positive, Unit};
use crate::wheel::fe::assembly::{assemble_validated, dof, SectionMatrices};
use crate::wheel::fe::classify;
use crate::wheel::fe::eigen::{self, Eigenpair};
use crate::wheel::fe::hub::{DofMap, HubBoundary};
use crate::wheel::fe::material::Material;
use crate::wheel::fe::mesh::Mesh;
use crate::wheel::{ContactShape, DampingRule, ModalWheel, WheelMode};

/// What to compute.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalOptions {
    /// Keep every mode with a natural frequency below this \[Hz\]. Section 6.2: 6 kHz.
    #[serde(rename = "frequency_limit_hz")]
    pub frequency_limit: f64,
    /// Highest circumferential order N; orders 0 … N are computed.
    pub max_order: u32,
    /// Boundary condition at the bore.
    pub hub: HubBoundary,
    /// Modal loss factors.
    pub damping: DampingRule,
}

impl Default for ModalOptions {
    /// 6 kHz (section 6.2), orders 0 … 10, bore fixed, [`DampingRule::default`].
    fn default() -> Self {
        ModalOptions {
            frequency_limit: 6000.0,
            max_order: 10,
            hub: HubBoundary::Fixed,
            damping: DampingRule::default(),
        }
    }
}

/// Highest circumferential order a modal analysis computes. A 920 mm wheel has no mode below
/// 6 kHz beyond n ≈ 12; the bound keeps a mistyped order from running for days.
pub const MAX_ORDER: u32 = 100;

impl ModalOptions {
    /// Checks the limit, the highest order, the hub mass and the damping.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the field.
    pub fn validate(&self) -> Result<()> {
        require_positive("frequency_limit", self.frequency_limit, Unit::HZ)?;
        if self.max_order > MAX_ORDER {
            return Err(crate::units::count_error(
                "max_order",
                self.max_order as usize,
                format!("<= {MAX_ORDER}"),
            ));
        }
        self.hub.validate()?;
        self.damping.validate()
    }
}

/// Every mode of the wheel below `options.frequency_limit` for orders 0 … `options.max_order`.
///
/// # Errors
/// Those of [`Mesh::validate`], [`Material::validate`] and [`ModalOptions::validate`];
/// [`Error::Inconsistent`] for a held bore without bore nodes;
/// [`Error::FrequencyLimitBelowFirstMode`] when no mode lies below the limit;
/// [`Error::Numerical`] if the eigensolver fails.
pub fn modal_analysis(
    mesh: &Mesh,
    material: &Material,
    options: &ModalOptions,
) -> Result<ModalWheel> {
    modal_analysis_with_progress(mesh, material, options, &mut |_| {})
}

/// As [`modal_analysis`], calling `progress(n)` once order n is solved (for progress bars).
///
/// # Errors
/// As for [`modal_analysis`].
pub fn modal_analysis_with_progress(
    mesh: &Mesh,
    material: &Material,
    options: &ModalOptions,
    progress: &mut dyn FnMut(u32),
) -> Result<ModalWheel> {
    mesh.validate()?;
    material.validate()?;
    options.validate()?;
    if mesh.bore_nodes.is_empty() && options.hub != HubBoundary::Free {
        return Err(Error::Inconsistent {
            message: "the mesh has no bore nodes to hold; use a free hub or mark the bore"
                .to_string(),
        });
    }
    let omega_limit = 2.0 * std::f64::consts::PI * options.frequency_limit;
    let limit = omega_limit * omega_limit;
    let mut modes = Vec::new();
    for order in 0..=options.max_order {
        let system = ReducedSystem::new(mesh, material, &options.hub, order)?;
        for pair in eigen::eigenpairs_below(&system.stiffness, &system.mass, limit)? {
            modes.push(system.describe(mesh, pair, &options.damping));
        }
        progress(order);
    }
    if modes.is_empty() {
        return Err(first_mode_error(mesh, material, options, limit));
    }
    Ok(ModalWheel {
        contact_point: mesh.nodes[mesh.contact_node],
        frequency_limit: options.frequency_limit,
        wheel_mass: mesh.volume() * material.density,
        surface_nodes: mesh.surface_nodes.iter().map(|&k| mesh.nodes[k]).collect(),
        modes,
        axle_mass: 0.0,
    })
}

/// The error for an empty basis, naming the lowest mode over the computed orders.
fn first_mode_error(mesh: &Mesh, material: &Material, options: &ModalOptions, limit: f64) -> Error {
    let mut lowest = f64::INFINITY;
    for order in 0..=options.max_order {
        let first = ReducedSystem::new(mesh, material, &options.hub, order)
            .and_then(|s| eigen::smallest_eigenvalue(&s.stiffness, &s.mass, limit));
        match first {
            Ok(value) => lowest = lowest.min(value),
            Err(e) => return e,
        }
    }
    Error::FrequencyLimitBelowFirstMode {
        limit_hz: options.frequency_limit,
        first_mode_hz: lowest.max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
    }
}

/// The problem of one order on the free DOFs, with what is needed to describe its modes.
struct ReducedSystem {
    order: u32,
    full: SectionMatrices,
    map: DofMap,
    stiffness: faer::sparse::SparseColMat<usize, f64>,
    mass: faer::sparse::SparseColMat<usize, f64>,
    nodal_mass: Vec<f64>,
}

impl ReducedSystem {
    fn new(mesh: &Mesh, material: &Material, hub: &HubBoundary, order: u32) -> Result<Self> {
        let full = assemble_validated(mesh, material, order)?;
        let map = DofMap::new(mesh, hub, order);
        let stiffness = map.reduce(&full.stiffness, 0.0)?;
        let mass = map.reduce(&full.mass, map.axle_mass())?;
        let nodal_mass = classify::nodal_masses(&full.mass);
        Ok(ReducedSystem {
            order,
            full,
            map,
            stiffness,
            mass,
            nodal_mass,
        })
    }

    fn describe(&self, mesh: &Mesh, pair: Eigenpair, damping: &DampingRule) -> WheelMode {
        let mut x = self.map.expand(&pair.vector);
        // Eigenvectors have no sign; fix one so that results are reproducible.
        let largest = x
            .iter()
            .fold(0.0f64, |m, &v| if v.abs() > m.abs() { v } else { m });
        if largest < 0.0 {
            x.iter_mut().for_each(|v| *v = -*v);
        }
        let at = |node: usize| [0, 1, 2].map(|c| x[dof(node, c)]);
        let [radial, axial, circumferential] = at(mesh.contact_node);
        let family = classify::family(classify::component_energies(&self.full.mass, &x));
        WheelMode {
            order: self.order,
            natural_frequency: pair.value.max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
            loss_factor: damping.loss_factor(self.order),
            family,
            nodal_circles: classify::nodal_circles(
                mesh,
                &self.nodal_mass,
                &x,
                classify::dominant_component(family),
            ),
            contact_shape: ContactShape {
                radial,
                axial,
                circumferential,
            },
            surface_shape: mesh.surface_nodes.iter().map(|&k| at(k)).collect(),
        }
    }
}
