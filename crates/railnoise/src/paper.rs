//! The cases of Wu & Thompson (2002), every number typed once.
//!
//! The models' own presets ([`LumpedWheel::two_mass`], [`LumpedWheel::three_mass`],
//! [`RationalReceptance::wu_thompson_2002`], [`TrackParameters::table_1`],
//! [`HertzContact::default`]) take their values from here; the
//! compound cases of the figures (the flats of Fig. 13, the case of Fig. 16, the grid of
//! Fig. 17) are built here. Section and figure numbers are the paper's.

use crate::contact::HertzContact;
use crate::geometry::{Defect, ParabolicFlat, WheelTrajectory};
use crate::hybrid::{HybridCase, HybridModels};
use crate::scenario::{Case, Scenario};
use crate::track::{BeamTheory, Foundation, RationalReceptance, TrackParameters};
use crate::units::{KMH, KN, MM};
use crate::wheel::LumpedWheel;

/// Wheel (rolling) radius r \[m\], section 4.3: the UIC 920 mm freight wheel.
pub const WHEEL_RADIUS: f64 = 0.46;

/// Static wheel load W \[N\], section 4.3 (also 25 and 50 kN in Figs. 17 and 23).
pub const STATIC_LOAD: f64 = 100e3;

/// Hertz constant C_H [N/m^1.5], section 4.3.
pub const HERTZ_CONSTANT: f64 = 93.7e9;

/// Numerator b₁ … b₄ of eq. (7), Fig. 6 caption (SI: H in m/N, s in rad/s).
pub const FIG6_NUMERATOR: [f64; 4] = [3.28e-6, 1.87e-2, 23.6, 3.97e4];

/// Denominator a₁ … a₄ of eq. (7), Fig. 6 caption (monic, the leading 1 omitted).
pub const FIG6_DENOMINATOR: [f64; 4] = [1.77e3, 1.26e7, 7.87e9, 3.93e12];

/// The two-mass wheel of Fig. 7: M_w \[kg\], m_w \[kg\], k_w [N/m] and the damping ratio ζ of
/// c_w = 2ζ√(k_w M_w).
pub const FIG7_WHEEL: TwoMassWheel = TwoMassWheel {
    unsprung_mass: 600.0,
    contact_mass: 3.0,
    stiffness: 5e9,
    damping_ratio: 0.025,
};

/// The three-mass wheel of Fig. 15 as the chain M_w1 – k_w1 – M_w2 – k_w2 – m_w: masses \[kg\],
/// stiffnesses [N/m] and dampings [N·s/m], top to contact (topology in `docs/model.md`).
pub const FIG15_WHEEL: ([f64; 3], [f64; 2], [f64; 2]) =
    ([400.0, 200.0, 3.0], [15e9, 5.92e9], [0.245e3, 54.4e3]);

/// The parameters of Fig. 7's two-mass wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoMassWheel {
    /// Unsprung mass M_w, carrying the static load \[kg\].
    pub unsprung_mass: f64,
    /// Contact mass m_w \[kg\].
    pub contact_mass: f64,
    /// Stiffness k_w between them [N/m].
    pub stiffness: f64,
    /// Damping ratio ζ of c_w = 2ζ√(k_w M_w).
    pub damping_ratio: f64,
}

/// The track of Table 1: UIC 60 rail (Timoshenko beam) on pads, sleepers and ballast, with
/// the sleeper spacing of section 3.2.
pub const TABLE_1: TrackParameters = TrackParameters {
    rail_youngs_modulus: 2.1e11,
    rail_shear_modulus: 0.77e11,
    rail_density: 7850.0,
    rail_loss_factor: 0.02,
    rail_area: 7.69e-3,
    rail_second_moment_of_area: 30.55e-6,
    rail_shear_coefficient: 0.4,
    pad_stiffness: 583e6,
    pad_loss_factor: 0.25,
    sleeper_mass: 270.0,
    ballast_stiffness: 83.3e6,
    ballast_loss_factor: 1.0,
    sleeper_spacing: 0.6,
    beam_theory: BeamTheory::Timoshenko,
    foundation: Foundation::PadSleeperBallast,
};

/// The speed of the reference case and of Figs. 10(b), 16 and 20 [m/s]: 80 km/h.
pub const REFERENCE_SPEED: f64 = 80.0 * KMH;

/// The four flats of Fig. 13, as (kind, depth \[m\], length \[m\]): rounded flats of 2 mm / 121 mm
/// and 1 mm / 85.8 mm (section 4.3, Appendix A), new flats of 2 mm / 86 mm and 1 mm (length
/// √(8rd) = 60.7 mm).
pub fn fig13_flats() -> Vec<Defect> {
    let rounded = |depth: f64, length: f64| {
        ParabolicFlat::rounded_flat(depth * MM, length * MM, WHEEL_RADIUS)
            .map(Defect::RoundedFlat)
            .expect("the paper's flats are valid")
    };
    let new = |depth: f64, length: Option<f64>| {
        ParabolicFlat::new_flat(Some(depth * MM), length.map(|l| l * MM), WHEEL_RADIUS)
            .map(Defect::NewFlat)
            .expect("the paper's flats are valid")
    };
    vec![
        rounded(2.0, 121.0),
        rounded(1.0, 85.8),
        new(2.0, Some(86.0)),
        new(1.0, None),
    ]
}

/// The models of section 5.3: the two-mass wheel of Fig. 7, the three-mass wheel of Fig. 15,
/// C_H = 93.7 GN/m^1.5 and the track of Fig. 6.
pub fn hybrid_models() -> HybridModels {
    HybridModels {
        simple_wheel: LumpedWheel::two_mass(),
        modal_wheel: LumpedWheel::three_mass(),
        contact: HertzContact::default(),
        track: RationalReceptance::wu_thompson_2002(),
    }
}

/// A new flat of eq. (4) of depth d [m] (its length l [m] if given, else √(8rd)) on the paper's
/// wheel, at a load [N] and speed [m/s], for the hybrid check.
fn hybrid_new_flat(depth: f64, length: Option<f64>, static_load: f64, speed: f64) -> HybridCase {
    let flat = ParabolicFlat::new_flat(Some(depth), length, WHEEL_RADIUS)
        .expect("the paper's flats are valid");
    HybridCase {
        label: format!(
            "new flat {} mm, {} kN, {} km/h",
            depth / MM,
            static_load / KN,
            (speed / KMH).round()
        ),
        trajectory: WheelTrajectory::single(Defect::NewFlat(flat), WHEEL_RADIUS)
            .expect("a single flat fits on the wheel"),
        static_load,
        speed,
        revolutions: HybridCase::PERIODIC,
        time_step: None,
        max_steps: crate::interaction::DEFAULT_MAX_STEPS,
    }
}

/// Fig. 16: a new 2 mm flat (86 mm long, section 4.3), 50 kN, 80 km/h.
pub fn fig16_case() -> HybridCase {
    hybrid_new_flat(2e-3, Some(0.086), 50e3, REFERENCE_SPEED)
}

/// The grid of Fig. 17: new flats of 1 mm (60.7 mm long) and 2 mm (86 mm) × loads of 25, 50
/// and 100 kN × speeds of 40, 80 and 160 km/h.
pub fn fig17_grid() -> Vec<HybridCase> {
    let mut cases = Vec::new();
    for (depth, length) in [(1e-3, None), (2e-3, Some(0.086))] {
        for load in [25e3, 50e3, 100e3] {
            for speed in [40.0, 80.0, 160.0] {
                cases.push(hybrid_new_flat(depth, length, load, speed * KMH));
            }
        }
    }
    cases
}

impl Case {
    /// The reference case, `scenarios/reference.toml`: the rounded flat of Fig. 10(b), 2 mm deep
    /// and 121 mm long, W = 100 kN, 80 km/h, the two-mass wheel of Fig. 7 on the track of
    /// Fig. 6.
    pub fn reference() -> Case {
        let no_files = |_: &str| Err("the reference scenario reads no files".to_string());
        Scenario::reference()
            .cases(&no_files)
            .expect("the reference scenario builds")
            .remove(0)
    }

    /// The same case with other defects on its wheel, labelled by them.
    ///
    /// # Errors
    /// Defects that do not fit on the wheel (see [`WheelTrajectory::single`]).
    pub fn with_defect(&self, defect: Defect) -> crate::Result<Case> {
        let trajectory = WheelTrajectory::single(defect, self.wheel_radius)?;
        Ok(Case {
            label: trajectory.label(),
            trajectory,
            ..self.clone()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fig13_flats_have_the_papers_dimensions() {
        let lengths: Vec<f64> = fig13_flats()
            .iter()
            .map(|d| (d.extent().1 - d.extent().0) / MM)
            .collect();
        let expected = [121.0, 85.8, 86.0, (8.0 * WHEEL_RADIUS * 1e-3).sqrt() / MM];
        for (l, e) in lengths.iter().zip(expected) {
            assert!((l - e).abs() < 1e-9, "{l} mm against {e} mm");
        }
    }

    #[test]
    fn the_reference_case_is_the_papers_fig10b() {
        let case = Case::reference();
        assert_eq!(case.label, "rounded-flat 2 mm / 121 mm");
        assert_eq!(case.wheel_radius, WHEEL_RADIUS);
        assert_eq!(case.system.static_load, STATIC_LOAD);
        assert_eq!(case.speed, Some(80.0 * KMH));
    }

    #[test]
    fn the_fig17_grid_has_18_cases_and_fig16_is_one_of_them() {
        let grid = fig17_grid();
        assert_eq!(grid.len(), 18);
        assert!(grid.iter().any(|c| c.label == fig16_case().label));
        assert_eq!(fig16_case().label, "new flat 2 mm, 50 kN, 80 km/h");
    }
}
