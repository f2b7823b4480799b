//! Complex values of a few consecutive lines side by side, real and imaginary parts apart:
//! plain arrays whose arithmetic the compiler keeps in vector registers.
//!
//! Each operation is that of `num_complex` (the same products, sums and quotients in the same
//! order), so that a line computed in lanes equals the line computed alone to the bit. The
//! loops are plain `for` loops over fixed arrays: a closure (as in `array::from_fn`) may be
//! left out of line, and then is not compiled for the instruction set dispatched to.

use num_complex::Complex64;

/// Lines side by side.
pub(crate) const LANES: usize = 8;

/// Lines between two exact re-anchorings of phasors stepped from line to line by products:
/// the products' rounding (some 1e-16 each) never accumulates over more than a block.
pub(crate) const ANCHOR_BLOCK: usize = 512;

/// [`LANES`] complex values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lanes {
    pub re: [f64; LANES],
    pub im: [f64; LANES],
}

impl Lanes {
    /// Every lane `z`.
    #[inline(always)]
    pub fn splat(z: Complex64) -> Self {
        Lanes {
            re: [z.re; LANES],
            im: [z.im; LANES],
        }
    }

    /// Lane j the value `f(j)`.
    pub fn of(f: impl Fn(usize) -> Complex64) -> Self {
        let mut lanes = Lanes::splat(Complex64::new(0.0, 0.0));
        for j in 0..LANES {
            let z = f(j);
            (lanes.re[j], lanes.im[j]) = (z.re, z.im);
        }
        lanes
    }

    /// Lane j.
    #[inline(always)]
    pub fn get(&self, j: usize) -> Complex64 {
        Complex64::new(self.re[j], self.im[j])
    }

    /// Each lane times `base`.
    #[inline(always)]
    pub fn times(&self, base: Complex64) -> Lanes {
        self.mul(&Lanes::splat(base))
    }

    /// Lane by lane, self × other.
    #[inline(always)]
    pub fn mul(&self, other: &Lanes) -> Lanes {
        let mut product = *self;
        for j in 0..LANES {
            product.re[j] = self.re[j] * other.re[j] - self.im[j] * other.im[j];
            product.im[j] = self.re[j] * other.im[j] + self.im[j] * other.re[j];
        }
        product
    }

    /// Lane by lane, self + other.
    #[inline(always)]
    pub fn add(&self, other: &Lanes) -> Lanes {
        let mut sum = *self;
        for j in 0..LANES {
            sum.re[j] = self.re[j] + other.re[j];
            sum.im[j] = self.im[j] + other.im[j];
        }
        sum
    }

    /// Lane by lane, 1 − self.
    #[inline(always)]
    pub fn subtracted_from_one(&self) -> Lanes {
        let mut difference = *self;
        for j in 0..LANES {
            difference.re[j] = 1.0 - self.re[j];
            difference.im[j] = 0.0 - self.im[j];
        }
        difference
    }

    /// Lane by lane, self / other.
    #[inline(always)]
    pub fn div(&self, other: &Lanes) -> Lanes {
        let mut quotient = *self;
        for j in 0..LANES {
            let norm_sqr = other.re[j] * other.re[j] + other.im[j] * other.im[j];
            let re = self.re[j] * other.re[j] + self.im[j] * other.im[j];
            let im = self.im[j] * other.re[j] - self.re[j] * other.im[j];
            quotient.re[j] = re / norm_sqr;
            quotient.im[j] = im / norm_sqr;
        }
        quotient
    }

    /// Lane by lane, a / self for a real a.
    #[inline(always)]
    pub fn divide(&self, a: f64) -> Lanes {
        let mut quotient = *self;
        for j in 0..LANES {
            let norm_sqr = self.re[j] * self.re[j] + self.im[j] * self.im[j];
            quotient.re[j] = a * self.re[j] / norm_sqr;
            quotient.im[j] = 0.0 - a * self.im[j] / norm_sqr;
        }
        quotient
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_compute_as_num_complex_does() {
        let a = Lanes::of(|j| Complex64::new(1.5 - j as f64, 0.25 * j as f64 + 0.1));
        let b = Lanes::of(|j| Complex64::new(-0.3 + j as f64 * j as f64, 2.0 - j as f64));
        for j in 0..LANES {
            let (x, y) = (a.get(j), b.get(j));
            assert_eq!(a.mul(&b).get(j), x * y);
            assert_eq!(a.add(&b).get(j), x + y);
            assert_eq!(a.div(&b).get(j), x / y);
            assert_eq!(b.divide(3.0).get(j), 3.0 / y);
            assert_eq!(a.times(y).get(j), x * y);
            assert_eq!(a.subtracted_from_one().get(j), 1.0 - x);
        }
    }
}
