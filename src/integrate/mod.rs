//! Error-controlled explicit Runge-Kutta integration for nonlinear models (plain Rust, no FMI).
//!
//! [`Dopri5`] is the Dormand-Prince 5(4) pair (Hairer, Norsett & Wanner, Solving ODEs I, II.4-5):
//! seven stages with FSAL (the last stage is the first of the next step), local extrapolation
//! (the solution advances with the 5th-order weights), a PI step-size controller on the 4th-order
//! error estimate, mixed absolute/relative tolerances and a 4th-order continuous extension
//! ([`DenseOutput`]) so that events can be located inside a step. The integrator keeps its step
//! size across calls, so cutting an integration into pieces changes the result only within the
//! tolerance, and every call ends exactly on its end time.
//!
//! [`ExponentialStepper`] steps semi-linear models x' = A x + B u + N(x) (the roll models):
//! the linear part exactly, the small remainder N by exponential Gauss collocation
//! (`exponential`).

mod control;
mod dopri5;
pub mod events;
pub mod exponential;
mod model;
mod tableau;

pub use control::Tolerances;
pub use dopri5::{DenseOutput, Dopri5, IntegrationError, Stats, Verdict};
pub use events::{integrate_hybrid, HybridError};
pub use exponential::{ExponentialError, ExponentialStepper, SemiLinear};
pub use model::{OdeModel, Road};

#[cfg(test)]
mod tests;
