//! The contact force laws the kernel evaluates at every stage, with loss of contact.

/// A contact force law with loss of contact: the force and tangent stiffness at a compression.
pub(crate) trait Law: Copy {
    /// Force f [N] and tangent stiffness df/dδ [N/m] at compression δ [m]; both zero for δ ≤ 0.
    fn force(self, compression: f64) -> (f64, f64);
}

/// Eq. (8c): f = C_H δ^{3/2}.
#[derive(Debug, Clone, Copy)]
pub(crate) struct HertzLaw {
    /// C_H [N/m^1.5].
    pub constant: f64,
}

impl Law for HertzLaw {
    #[inline(always)]
    fn force(self, compression: f64) -> (f64, f64) {
        let root = if compression > 0.0 {
            compression.sqrt()
        } else {
            0.0
        };
        (
            self.constant * compression.max(0.0) * root,
            1.5 * self.constant * root,
        )
    }
}

/// f = k δ.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LinearLaw {
    /// k [N/m].
    pub stiffness: f64,
}

impl Law for LinearLaw {
    #[inline(always)]
    fn force(self, compression: f64) -> (f64, f64) {
        if compression > 0.0 {
            (self.stiffness * compression, self.stiffness)
        } else {
            (0.0, 0.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_laws_give_force_and_tangent_stiffness() {
        let hertz = HertzLaw { constant: 93.7e9 };
        let delta = 4e-5;
        let (force, stiffness) = hertz.force(delta);
        assert!((force - 93.7e9 * delta.powf(1.5)).abs() < 1e-9 * force);
        // df/dδ = (3/2) C_H^{2/3} f^{1/3}, the form used for the linearisation.
        let tangent = crate::contact::HertzContact::default().stiffness_at(force);
        assert!((stiffness - tangent).abs() < 1e-12 * tangent);
        assert_eq!(LinearLaw { stiffness: 2e9 }.force(1e-5), (2e9 * 1e-5, 2e9));
    }
}
