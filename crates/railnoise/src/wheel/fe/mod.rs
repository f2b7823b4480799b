//! The wheel's modes from an axisymmetric finite-element model (section 6.2).
//!
//! The chain: a cross-section ([`WheelSection`] or any [`SectionPolygon`]) → [`mesh()`] of
//! nine-node quadrilaterals → for each circumferential order n = 0 … N, assembled stiffness
//! and consistent mass ([`assemble`]) with the hub condition ([`HubBoundary`]) → every mode
//! below the frequency limit ([`modal_analysis`]) → a [`crate::wheel::ModalWheel`].
//! Orders decouple exactly for an axisymmetric wheel; the two orientations of each n ≥ 1
//! mode share one eigenproblem and are stored once (conventions in [`crate::wheel::ModalWheel`]).
//!
//! ```
//! use railnoise::wheel::fe::{mesh, modal_analysis, Material, ModalOptions, WheelSection};
//! use railnoise::wheel::ContactDirection;
//!
//! let section = WheelSection::uic_920_freight().outline()?;
//! let options = ModalOptions { max_order: 2, frequency_limit: 2000.0, ..ModalOptions::default() };
//! let wheel = modal_analysis(&mesh(&section, 0.02)?, &Material::steel(), &options)?;
//! let omega = 2.0 * std::f64::consts::PI * 1000.0;
//! let h = wheel.receptance(omega, ContactDirection::Radial, ContactDirection::Radial);
//! assert!(h.norm() > 0.0);
//! # Ok::<(), railnoise::Error>(())
//! ```

pub mod analysis;
pub mod assembly;
mod classify;
mod eigen;
mod element;
pub mod hub;
pub mod material;
pub mod mesh;
pub mod mesher;
pub mod polygon;
pub mod section;
mod splitmix;
mod triangulation;

pub use analysis::{modal_analysis, modal_analysis_with_progress, ModalOptions, MAX_ORDER};
pub use assembly::{assemble, dof, SectionMatrices};
pub use hub::HubBoundary;
pub use material::Material;
pub use mesh::Mesh;
pub(crate) use mesher::element_size_error;
pub use mesher::{estimated_elements, mesh, MAX_ASPECT_RATIO, MAX_ELEMENTS};
pub use polygon::SectionPolygon;
pub use section::WheelSection;
