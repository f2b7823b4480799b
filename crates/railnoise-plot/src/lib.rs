//! Figures of railnoise results as SVG and PNG, shared by the `railnoise` command and the
//! validation report so that both draw a result the same way.
//!
//! [`chart`] draws stacked panels of labelled series and receptances; [`mesh`] the wheel's
//! cross-section mesh. The other modules turn library results into figures: [`impact`] the
//! time history of a run, [`spectra`] its force spectrum and equivalent roughness, [`sweep`]
//! the peak forces of a sweep, [`noise_spectra`] and [`noise_sweep`] the noise stage's band
//! spectra and A-weighted levels against speed, [`hybrid`] the check of the hybrid method and [`wheel`] the
//! wheels' contact-point receptances. Every builder returns a [`Figure`].

pub mod chart;
pub mod hybrid;
pub mod impact;
pub mod mesh;
pub mod noise_spectra;
pub mod noise_sweep;
pub mod spectra;
pub mod sweep;
pub mod wheel;

pub use chart::{Figure, Panel, ReceptanceCurve, Series, Stroke};
pub use hybrid::{grid_plot, hybrid_plot};
pub use impact::time_history_plot;
pub use mesh::mesh_figure;
pub use noise_spectra::{noise_components_plot, noise_spectra_plot, ReferenceCurve};
pub use noise_sweep::{noise_sweep_plot, SpeedCurve};
pub use spectra::{force_spectrum_plot, roughness_plot};
pub use sweep::sweep_plot;
