//! What a model integrated by an ODE slave provides (plain physics, no FMI types).

/// The road inputs at one time: values u_j and slopes r_j = du_j/dt (constant over a step).
#[derive(Clone, Copy, Debug)]
pub struct Road<'a> {
    pub value: &'a [f64],
    pub slope: &'a [f64],
}

/// A model x' = f(t, x, u, u') with outputs y = g(t, x, u, u'); t is the time since
/// initialization.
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
}
