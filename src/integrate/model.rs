//! What a model integrated by an ODE slave provides (plain physics, no FMI types).

/// The road inputs at one time: values u_j and slopes r_j = du_j/dt (constant over a step).
#[derive(Clone, Copy, Debug)]
pub struct Road<'a> {
    pub value: &'a [f64],
    pub slope: &'a [f64],
}

/// A model x' = f(t, x, u, u') with outputs y = g(t, x, u, u'); t is the time since
/// initialization.
///
/// A model with switching (a hybrid model, [`crate::integrate::events`]) keeps its discrete
/// mode in state components whose derivative is 0 (the integrator leaves them bit for bit
/// unchanged) and declares `switches() > 0` switching functions; the default is a smooth model.
pub trait OdeModel: 'static {
    /// Names an output (an enum, usually).
    type Output: Copy + 'static;
    fn dimension(&self) -> usize;
    /// Typical magnitude of each state (absolute tolerance = rtol * nominal).
    fn nominal(&self) -> Vec<f64>;
    fn derivatives(&self, t: f64, x: &[f64], road: &Road, dx: &mut [f64]);
    fn output(&self, output: Self::Output, t: f64, x: &[f64], road: &Road) -> f64;
    /// Exact `order`-th time derivative of an output along the trajectory, with the road
    /// moving along its lines (u'' = 0). `None`: the slave uses central differences.
    fn output_derivative(
        &self,
        _output: Self::Output,
        _order: u32,
        _t: f64,
        _x: &[f64],
        _road: &Road,
    ) -> Option<f64> {
        None
    }
    /// Components [start, end) whose derivative is 0 in every state (the stored mode of a
    /// hybrid model): the event-locating integration holds them instead of integrating them
    /// (`dopri5::Held`; the same result, less work). Default: none.
    fn held(&self) -> std::ops::Range<usize> {
        0..0
    }
    /// Number of switching functions (0: a smooth model, integrated without event location).
    fn switches(&self) -> usize {
        0
    }
    /// g_i(t, x) for the mode stored in x: positive while that mode holds; the mode ends where
    /// one reaches 0 from above.
    fn switching(&self, _t: f64, _x: &[f64], _road: &Road, _g: &mut [f64]) {}
    /// Switching function `i` reached 0 at (t, x): store the next mode in x (and project the
    /// state onto the new mode's constraint, if it has one).
    fn switch(&self, _i: usize, _t: f64, _x: &mut [f64], _road: &Road) {}
    /// Makes the mode stored in x consistent with (t, x) and the road (at initialization, at a
    /// restored state and at each communication point, where the road slope may jump); a mode
    /// that still holds is kept.
    fn make_consistent(&self, _t: f64, _x: &mut [f64], _road: &Road) {}
}
