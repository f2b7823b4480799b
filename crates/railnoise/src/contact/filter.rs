//! The contact filter: how the finite contact patch attenuates roughness of short wavelength.
//!
//! A roughness wave of wavelength λ (wavenumber k = 2π/λ) shorter than the contact patch is
//! averaged over it, so the force it excites is weaker than that of a point contact. The
//! attenuation depends on k a alone, a the semi-axis of the Hertz ellipse along the rail
//! ([`ContactGeometry::semi_axes`]). A filter is a level in dB (≤ 0) added to the roughness
//! level of a band, and the band is given by its spatial frequencies 1/λ [1/m] (for a
//! frequency band f at a speed V: 1/λ = f/V):
//!
//! * [`ContactFilter::Cnossos`]: Table G-2 of the CNOSSOS-EU railway model (Directive (EU)
//!   2015/996 Appendix G as amended by (EU) 2021/1226, the file `data/cnossos_contact_filter_A3.csv`,
//!   NoiseModelling's transcription), its 50 kN / 920 mm column taken as a function of k a: for
//!   a patch of semi-axis a the filter at λ is the column's value at λ a_ref/a, a_ref that of
//!   50 kN on a 920 mm wheel with the same rail and steel, interpolated linearly in ln λ between
//!   the table's band centres and held constant beyond its ends (0 dB above 2 m,
//!   −29.7 dB below 0.8 mm). A band takes the value at its centre wavelength, as the table
//!   gives band values.
//! * [`ContactFilter::Analytic`]: |H(ka)|² = [2 J₁(ka)/(ka)]², the mean of a roughness wave
//!   e^{ikx} over a circular patch of radius a with uniform weight (∫ e^{ikx} dA / πa² =
//!   2 J₁(ka)/(ka)); the simple form of the contact filter (Remington, J. Acoust. Soc. Am.
//!   81(6), 1987; Thompson, Railway Noise and Vibration, 2009, chapter 5). It is averaged over
//!   the band linearly in wavenumber (16-point Gauss–Legendre) before it is taken to dB.
//! * [`ContactFilter::None`]: 0 dB, a point contact.
//!
//! The k a scaling reproduces the table's own 25 kN and 100 kN columns (920 mm wheel) to
//! 0.99 dB and 0.80 dB at worst over its 35 bands, and its 360 mm and 680 mm columns (50 kN)
//! to 0.81 dB and 0.82 dB, with the Hertz ellipse of a UIC 60 crown (0.3 m); see the tests and
//! `docs/rolling-noise-inputs.md`.

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::contact::ContactGeometry;
use crate::error::Result;
use crate::radiation::GaussRule;
use crate::spectrum::{compiled_column, Band};
use crate::units::{KN, MM};

/// CNOSSOS-EU contact filter A3 (Directive (EU) 2015/996 Appendix G, Table G-2 as amended by
/// (EU) 2021/1226) for five load and wheel cases, dB per wavelength band from 2000 mm to
/// 0.8 mm; its first line names its source (NoiseModelling, commit 35d2da1b).
pub const CONTACT_FILTER_A3_CSV: &str = include_str!("../../data/cnossos_contact_filter_A3.csv");

/// Wheel load of the A3 column the CNOSSOS filter is scaled from, 50 kN \[N\].
pub const CNOSSOS_REFERENCE_LOAD: f64 = 50.0 * KN;

/// Wheel radius of the A3 column the CNOSSOS filter is scaled from, 920 mm / 2 \[m\].
pub const CNOSSOS_REFERENCE_WHEEL_RADIUS: f64 = 460.0 * MM;

/// Gauss points per band of the analytic filter's average. The integrand is smooth (the
/// square of an entire function), so Gauss converges fast; the tests compare 16 points with a
/// fine midpoint sum.
const ANALYTIC_POINTS: usize = 16;

/// The contact patch a filter is evaluated for: its semi-axis along the rail, and that of the
/// CNOSSOS table's reference case on the same rail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactPatch {
    /// Semi-axis a of the Hertz ellipse along the rail \[m\].
    pub half_length: f64,
    /// The same for [`CNOSSOS_REFERENCE_LOAD`] on a wheel of [`CNOSSOS_REFERENCE_WHEEL_RADIUS`]
    /// with the geometry's tread, rail and steel \[m\].
    pub reference_half_length: f64,
}

impl ContactPatch {
    /// The patch of a wheel load W \[N\] on a contact geometry. The semi-axis is always that of
    /// Hertz's ellipse, whatever the geometry's [`crate::contact::HertzMethod`]: the circle of
    /// equal area grows with the wheel radius as R^{1/6}, the ellipse's axis along the rail
    /// nearly as R^{2/3}, and only the latter reproduces the table's 360 mm column (the circle
    /// misses it by 4.9 dB).
    ///
    /// # Errors
    /// A non-positive load; the geometry's own ([`ContactGeometry::semi_axes`]).
    pub fn new(load: f64, geometry: &ContactGeometry) -> Result<Self> {
        let reference = ContactGeometry {
            wheel_radius: CNOSSOS_REFERENCE_WHEEL_RADIUS,
            ..*geometry
        };
        Ok(ContactPatch {
            half_length: geometry.semi_axes(load)?.0,
            reference_half_length: reference.semi_axes(CNOSSOS_REFERENCE_LOAD)?.0,
        })
    }
}

/// Which contact filter to apply. Each is a level in dB (≤ 0) added to the roughness of a
/// band, a function of k a (k = 2π/λ, a = [`ContactPatch::half_length`]); the formulas and
/// their sources are on the variants and in `docs/rolling-noise-inputs.md`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum ContactFilter {
    /// CNOSSOS-EU Table G-2 (A3) as amended by (EU) 2021/1226, scaled by k a from its
    /// 50 kN / 920 mm column: at λ the column's value at λ a_ref/a, interpolated in ln λ,
    /// ends held; a band takes the value at its centre wavelength.
    Cnossos,
    /// |H(ka)|² = [2 J₁(ka)/(ka)]², the mean of a roughness wave over a circular patch of
    /// radius a (Remington 1987), averaged linearly in wavenumber over a band by 16-point
    /// Gauss–Legendre.
    Analytic,
    /// No filter: 0 dB.
    None,
}

impl ContactFilter {
    /// The filter at one wavelength λ \[m\] \[dB\].
    pub fn at_wavelength_db(self, patch: &ContactPatch, wavelength: f64) -> f64 {
        match self {
            ContactFilter::Cnossos => {
                cnossos_reference_db(wavelength * patch.reference_half_length / patch.half_length)
            }
            ContactFilter::Analytic => {
                10.0 * analytic_filter(std::f64::consts::TAU / wavelength * patch.half_length)
                    .log10()
            }
            ContactFilter::None => 0.0,
        }
    }

    /// The filter of the band of spatial frequencies 1/λ from `lowest` to `highest` [1/m]
    /// \[dB\]: at the centre wavelength 1/√(lowest · highest) for the table, averaged over the
    /// band for the analytic filter.
    pub fn band_db(self, patch: &ContactPatch, lowest: f64, highest: f64) -> f64 {
        match self {
            ContactFilter::Analytic => {
                let rule = GaussRule::new(ANALYTIC_POINTS);
                let mean: f64 = rule
                    .nodes
                    .iter()
                    .zip(&rule.weights)
                    .map(|(&t, &w)| {
                        let spatial = lowest + t * (highest - lowest);
                        w * analytic_filter(std::f64::consts::TAU * spatial * patch.half_length)
                    })
                    .sum();
                10.0 * mean.log10()
            }
            other => other.at_wavelength_db(patch, 1.0 / (lowest * highest).sqrt()),
        }
    }

    /// The filter in each frequency band at a speed V [m/s] \[dB\]: the band [f_l, f_u] is the
    /// band of spatial frequencies [f_l/V, f_u/V].
    pub fn frequency_bands_db(self, patch: &ContactPatch, speed: f64, bands: &[Band]) -> Vec<f64> {
        bands
            .iter()
            .map(|band| self.band_db(patch, band.lower / speed, band.upper / speed))
            .collect()
    }
}

/// The analytic contact filter |H(ka)|² = [2 J₁(ka)/(ka)]² [-] (linear, 1 at ka = 0; first
/// zero at the first zero of J₁, ka = 3.8317).
pub fn analytic_filter(ka: f64) -> f64 {
    // 2 J₁(x)/x = 1 − x²/8 + …: below 1e-8 the series' first term is exact to rounding.
    if ka.abs() < 1e-8 {
        return 1.0;
    }
    let h = 2.0 * libm::j1(ka) / ka;
    h * h
}

/// The 50 kN / 920 mm column of A3 at a wavelength λ [m] [dB], interpolated in ln λ, ends held.
fn cnossos_reference_db(wavelength: f64) -> f64 {
    let table = cnossos_reference();
    let x = wavelength.ln();
    let (first, last) = (table[0], table[table.len() - 1]);
    if x <= first.0 {
        return first.1;
    }
    if x >= last.0 {
        return last.1;
    }
    let above = table.partition_point(|&(ln, _)| ln < x);
    let ((x0, y0), (x1, y1)) = (table[above - 1], table[above]);
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// (ln λ [m], dB) of the reference column, λ increasing; read once.
fn cnossos_reference() -> &'static [(f64, f64)] {
    static TABLE: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut table: Vec<(f64, f64)> = compiled_column(
            CONTACT_FILTER_A3_CSV,
            "wavelength_exact_mm",
            "A3_load50kN_D920mm_dB",
        )
        .into_iter()
        .map(|(mm, db)| ((mm * MM).ln(), db))
        .collect();
        table.reverse();
        table
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spectrum::bands_between;

    /// The geometry of the table's cases as far as it matters here: a cylindrical tread on a
    /// UIC 60 crown (0.3 m), E = 210 GPa, ν = 0.3 (the paper's contact, wheel radius varied).
    fn case(load: f64, wheel_radius: f64) -> ContactPatch {
        let geometry = ContactGeometry {
            wheel_radius,
            ..ContactGeometry::wu_thompson_2002()
        };
        ContactPatch::new(load, &geometry).unwrap()
    }

    /// The largest |scaled − table| over the table's bands [dB] and where [mm].
    fn worst_difference(column: &str, patch: &ContactPatch) -> (f64, f64) {
        compiled_column(CONTACT_FILTER_A3_CSV, "wavelength_exact_mm", column)
            .into_iter()
            .map(|(mm, table)| {
                let scaled = ContactFilter::Cnossos.at_wavelength_db(patch, mm * MM);
                (scaled - table, mm)
            })
            .fold((0.0, 0.0), |worst, d| {
                if d.0.abs() > worst.0.abs() {
                    d
                } else {
                    worst
                }
            })
    }

    #[test]
    fn scaling_the_50kn_column_gives_the_tables_other_loads() {
        // The acceptance bound is 1 dB in every band. The table's columns are not exact k a
        // shifts of each other (their plateaus, e.g. −17.7/−17.8 dB, sit at different k a), so
        // the scaled column misses each by up to 0.99 dB (25 kN at 5 mm: the reference holds
        // −21.5 dB at 6.3 mm where the 25 kN column has −20.5 dB at 5 mm) and 0.80 dB (100 kN
        // at 8 mm).
        for (column, load, worst_db) in [
            ("A3_load25kN_D920mm_dB", 25.0 * KN, 0.995),
            ("A3_load100kN_D920mm_dB", 100.0 * KN, 0.805),
        ] {
            let (difference, at_mm) = worst_difference(column, &case(load, 0.46));
            assert!(
                difference.abs() < 1.0,
                "{column}: {difference:.3} dB at {at_mm} mm"
            );
            // Pin the reported numbers (to the 0.005 dB they are quoted to) so the docs stay true.
            assert!(
                (difference.abs() - worst_db).abs() < 0.01,
                "{column}: {difference:.3} dB at {at_mm} mm"
            );
        }
    }

    #[test]
    fn scaling_to_other_wheels_uses_the_ellipse() {
        // The table's 360 mm and 680 mm columns (50 kN) follow from the axis along the rail of
        // Hertz's ellipse on a 0.3 m crown to 0.810 and 0.815 dB; bounded at 0.85 dB so that the
        // docs' numbers stay true (the acceptance bound is 1 dB, as for the loads).
        for (column, radius) in [
            ("A3_load50kN_D360mm_dB", 0.18),
            ("A3_load50kN_D680mm_dB", 0.34),
        ] {
            let (difference, at_mm) = worst_difference(column, &case(50.0 * KN, radius));
            assert!(
                difference.abs() < 0.85,
                "{column}: {difference:.3} dB at {at_mm} mm"
            );
        }
    }

    #[test]
    fn the_reference_case_is_the_table_itself() {
        let patch = case(CNOSSOS_REFERENCE_LOAD, CNOSSOS_REFERENCE_WHEEL_RADIUS);
        assert_eq!(patch.half_length, patch.reference_half_length);
        let (difference, at_mm) = worst_difference("A3_load50kN_D920mm_dB", &patch);
        // ln of the exact wavelengths round-trips to a few ulp: the interpolation returns the
        // node value to rounding.
        assert!(difference.abs() < 1e-9, "{difference} dB at {at_mm} mm");
        // Ends held: 0 dB at long wavelengths, the last value at short ones.
        assert_eq!(ContactFilter::Cnossos.at_wavelength_db(&patch, 10.0), 0.0);
        assert_eq!(ContactFilter::Cnossos.at_wavelength_db(&patch, 1e-5), -29.7);
    }

    #[test]
    fn the_analytic_filter_vanishes_at_long_waves_and_at_the_first_zero_of_j1() {
        // [2J₁(x)/x]² = 1 − x²/4 + …: at ka = 1e-3 the level is −1.1e-6 dB.
        assert!((10.0 * analytic_filter(1e-3).log10()).abs() < 2e-6);
        assert_eq!(analytic_filter(0.0), 1.0);
        // J₁'s first zero is 3.831705970 (Abramowitz & Stegun, Table 9.5); the filter falls to
        // zero there and rises on either side.
        let zero = 3.831_705_970_207_512;
        assert!(analytic_filter(zero) < 1e-25, "{}", analytic_filter(zero));
        assert!(analytic_filter(zero - 0.1) > 1e-4 && analytic_filter(zero + 0.1) > 1e-4);
        // A band average of a long-wave band is 0 dB too (to the x²/4 term's 1e-6 dB).
        let patch = case(50.0 * KN, 0.46);
        let long = ContactFilter::Analytic.band_db(&patch, 0.1, 0.11);
        assert!(long.abs() < 1e-4 && long <= 0.0, "{long}");
    }

    #[test]
    fn sixteen_gauss_points_average_a_band() {
        // Bands from ka ≈ 0.3 to 30, including those holding the filter's zeros, against a
        // 4000-point midpoint sum (error ~1e-8 relative); 16 points agree to rounding except
        // where a zero makes the band's mean small, and there still to 1e-6 dB.
        let patch = case(50.0 * KN, 0.46);
        let band_ratio = 10f64.powf(0.1);
        for j in 0..20 {
            let lowest = 10.0 * band_ratio.powi(j);
            let highest = lowest * band_ratio;
            let fine: f64 = (0..4000)
                .map(|i| {
                    let spatial = lowest + (i as f64 + 0.5) / 4000.0 * (highest - lowest);
                    analytic_filter(std::f64::consts::TAU * spatial * patch.half_length)
                })
                .sum::<f64>()
                / 4000.0;
            let gauss = ContactFilter::Analytic.band_db(&patch, lowest, highest);
            let fine = 10.0 * fine.log10();
            assert!(
                (gauss - fine).abs() < 1e-6,
                "band {j}: {gauss} vs {fine} dB"
            );
        }
    }

    #[test]
    fn frequency_bands_are_wavelength_bands_at_a_speed() {
        // At V the band f ↔ 1/λ = f/V: the table filter of the 1 kHz band at 10^{1.3} m/s is
        // the table's value at 19.95 mm, V/f_m. 1e-4 dB: the file gives its wavelengths to
        // 0.1 µm (19.9526 mm for 10^{1.3} mm, 1.2e-6 relative), and the slope there is
        // 12 dB per unit of ln λ.
        let patch = case(CNOSSOS_REFERENCE_LOAD, CNOSSOS_REFERENCE_WHEEL_RADIUS);
        let bands = bands_between(1000.0, 1000.0);
        let at_speed =
            ContactFilter::Cnossos.frequency_bands_db(&patch, 19.952_623_149_688_8, &bands);
        assert!((at_speed[0] + 8.0).abs() < 1e-4, "{at_speed:?}");
        assert_eq!(
            ContactFilter::None.frequency_bands_db(&patch, 20.0, &bands),
            vec![0.0]
        );
    }
}
