//! The dimensions of a model for the collocation substep: at run time, or as constants
//! (the loops then unrolled, the bounds checks folded).

/// The dimensions of a model: at run time ([`Runtime`]) or as constants ([`Fixed`], for
/// [`ExponentialStepper::step_fixed`]).
pub(super) trait Dims: Copy {
    /// States.
    fn n(self) -> usize;
    /// Road inputs.
    fn m(self) -> usize;
    /// Remainder components.
    fn q(self) -> usize;
}

#[derive(Clone, Copy)]
pub(super) struct Runtime {
    pub(super) n: usize,
    pub(super) m: usize,
    pub(super) q: usize,
}

impl Dims for Runtime {
    fn n(self) -> usize {
        self.n
    }
    fn m(self) -> usize {
        self.m
    }
    fn q(self) -> usize {
        self.q
    }
}

#[derive(Clone, Copy)]
pub(super) struct Fixed<const N: usize, const U: usize, const Q: usize>;

impl<const N: usize, const U: usize, const Q: usize> Dims for Fixed<N, U, Q> {
    #[inline(always)]
    fn n(self) -> usize {
        N
    }
    #[inline(always)]
    fn m(self) -> usize {
        U
    }
    #[inline(always)]
    fn q(self) -> usize {
        Q
    }
}
