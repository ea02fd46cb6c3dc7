//! Comfort and road figures computed inside the exact step: the ISO 2631-1 frequency
//! weightings as continuous filters ([`weighting`]), appended to a linear model's state
//! ([`system`]), the statistics a_w, MTVV, VDV, MSDV, crest factor, r.m.s., min, max and
//! ∫|a| exact over each step ([`stepper`], [`statistics`]), and the International Roughness
//! Index ([`iri`]).
//!
//! Wiring into a linear FMU (x' = A x + B h of `linear::StateSpace`, outputs
//! `linear::OutputRow`):
//!
//! 1. one [`Channel`] per figure: `OutputRow::augmented()` of the observed output (row over
//!    z = [x; h; r]) with `Some(Weighting::Wk)` etc., or `None` for a plain signal (r.m.s.,
//!    min, max, ∫|ż_s − ż_u| dt);
//! 2. `WeightedSystem::new(&space.a, &space.b, &channels)` and `ComfortStepper::new(..)`
//!    replace `ExactStepper`: the stepper advances [x; f] (`extend_state(x)` puts the filters
//!    at rest) with the same (h, r, dt) and adds the step to a [`Statistics`];
//! 3. outputs: the weighted signal now is `system().signal(k, state, h, r)`; the figures are
//!    `Statistics::rms`, `running_rms`, `mtvv`, `vdv`, `msdv`, `crest_factor`, `peak`,
//!    `abs_integral`, `channels[k].max`/`min`;
//! 4. FMU state: [x; f] and `Statistics::to_vec()` (restored with `from_slice`), bit for bit;
//!    reset: `extend_state(x0)` and `ComfortStepper::statistics()`.
//!
//! A binding declares its channels and figures in a [`ComfortSpec`] ([`figure`]); for a model
//! stepped by an integrator (`integrate::OdeModel`), [`WithComfort`] ([`ode`]) appends the
//! filters and accumulators to the ODE state instead.

mod exact;
pub mod figure;
pub mod iri;
pub mod ode;
pub mod statistics;
pub mod stepper;
pub mod system;
pub mod weighting;

pub use figure::{ComfortSpec, Figure};
pub use ode::{ComfortOutput, WithComfort};
pub use statistics::{ChannelStatistics, Statistics, RUNNING_TIME};
pub use stepper::ComfortStepper;
pub use system::{Channel, WeightedSystem};
pub use weighting::{Filter, Weighting};
