//! The sizes of the coupled system the kernel is compiled for: constants for the common
//! wheel/track shapes, so that the loops unroll, and run-time sizes for any other.

use crate::interaction::MAX_TRACK_ORDER;
use crate::wheel::MAX_MASSES;

/// Capacity of the state array of the run-time shape.
pub(crate) const MAX_STATES: usize = 2 * MAX_MASSES + MAX_TRACK_ORDER;

/// Sizes of the coupled system: masses n and track order N, state length 2n + N.
pub(crate) trait Shape: Copy {
    /// A state or state rate.
    type State: Copy + AsRef<[f64]> + AsMut<[f64]>;
    /// Number of wheel masses.
    fn masses(self) -> usize;
    /// Number of track states.
    fn order(self) -> usize;
    /// A zero state.
    fn zero(self) -> Self::State;
    /// Length of the state vector.
    #[inline(always)]
    fn len(self) -> usize {
        2 * self.masses() + self.order()
    }
}

/// Sizes known at compile time (S = 2M + T).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fixed<const M: usize, const T: usize, const S: usize>;

impl<const M: usize, const T: usize, const S: usize> Shape for Fixed<M, T, S> {
    type State = [f64; S];
    #[inline(always)]
    fn masses(self) -> usize {
        M
    }
    #[inline(always)]
    fn order(self) -> usize {
        T
    }
    #[inline(always)]
    fn zero(self) -> [f64; S] {
        [0.0; S]
    }
}

/// Sizes known at run time.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Dynamic {
    pub masses: usize,
    pub order: usize,
}

impl Shape for Dynamic {
    type State = [f64; MAX_STATES];
    #[inline(always)]
    fn masses(self) -> usize {
        self.masses
    }
    #[inline(always)]
    fn order(self) -> usize {
        self.order
    }
    #[inline(always)]
    fn zero(self) -> [f64; MAX_STATES] {
        [0.0; MAX_STATES]
    }
}
