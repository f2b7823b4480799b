//! Sound radiation from vibrating surfaces: boundary elements for long sections (the rail)
//! and bodies of revolution (the wheel), and baffled pistons (the sleeper).
//!
//! # Conventions (stated once, for the whole module)
//!
//! **Time.** Complex amplitudes multiply e^{iωt}: a quantity is Re(â e^{iωt}), time averages
//! are ½ Re(â b̂*). Outgoing waves are therefore e^{−ikr}: H⁽²⁾ Hankel functions in 2D,
//! G = e^{−ikR}/(4πR) in 3D, and the momentum equation reads ∂p/∂n = −iωρ₀ v_n, with n the
//! outward normal (out of the body, into the fluid).
//!
//! **Radiation efficiency.** σ = W / (ρ₀c₀ S ⟨v²⟩), with W the time-averaged radiated power
//! and S⟨v²⟩ a surface and a time- and space-averaged mean-square velocity named by each
//! result:
//! * a section's rigid-body motion ([`PlaneRadiator::rigid_body_efficiency`]): S is the
//!   perimeter P of the section (per unit length) and ⟨v²⟩ = ½|V|² the mean square of the
//!   rigid-body velocity, not of its normal component. Its high-frequency limit is
//!   ∫(n·e)² ds / P ([`Section::plane_wave_limit`]), not 1;
//! * a given normal velocity ([`PlaneField::efficiency`], [`RingField::efficiency`]): S is the
//!   whole vibrating surface and ⟨v²⟩ the mean square of the normal velocity over it;
//! * pistons: S is the piston's area (one face), ⟨v²⟩ = ½|V|².
//!
//! **Irregular frequencies.** The exterior boundary integral equation fails at the
//! eigenfrequencies of the interior Dirichlet problem; CHIEF rows (the same equation at
//! points inside the body, where its left side is zero) are added and the overdetermined
//! system is solved by least squares.
//!
//! Geometry comes in as plain outlines (`[y, z]` or `[r, z]` in metres): reading files is the
//! front ends' business. Details and validation: `docs/radiation.md`.

mod axisymmetric;
mod boundary;
mod collocation;
mod exact;
mod medium;
mod piston;
mod plane;
mod quadrature;
mod ring_kernel;
mod section;
mod settings;
mod special;
mod uic60;

pub use axisymmetric::{AxisymmetricOptions, Meridian, ModalRadiation, RingField, RingRadiator};
pub use boundary::{Element, MAX_ELEMENTS};
pub use exact::{cylinder_efficiency, sphere_efficiency};
pub use medium::Medium;
// The contact filter averages over wavenumber bands with the same rules.
pub use piston::{circular_piston_efficiency, rectangular_piston_efficiency};
pub use plane::{
    rigid_body_efficiencies, PlaneField, PlaneOptions, PlaneRadiator, RigidBodyEfficiency,
};
pub(crate) use quadrature::GaussRule;
pub use section::Section;
pub use settings::{RadiationSettings, RailRadiationRow, SleeperRadiationRow};
pub use uic60::{outline_from_csv, uic60_outline, UIC60_OUTLINE_CSV};
