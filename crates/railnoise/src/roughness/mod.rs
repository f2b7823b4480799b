//! Roughness: the equivalent roughness of an impact (section 5.2, eq. 10; section 6.1).
//!
//! The force of a time-domain run over one wheel revolution is periodic; its line spectrum
//! turned back through eq. (9) is the roughness that a linear model would need to produce the
//! same force: the input a frequency-domain noise model takes. [`ImpactSpectra`] holds, for one
//! revolution, the force, the defect input x₀ and the equivalent roughness R_eq as line spectra
//! and gives their one-third-octave levels against frequency and wavelength λ = V/f.

mod equivalent;

pub use equivalent::{equivalent_roughness, ImpactSpectra, OverallLevels, RoughnessBand};
