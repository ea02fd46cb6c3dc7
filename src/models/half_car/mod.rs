//! Half-car heave-pitch models (section 26.5): the beam on two elastic, damped supports
//! (Eq. 26.66, with the interconnection of Eqs. 26.114-26.118) and the four-degree-of-freedom
//! model with tire compliance (Eq. 26.112).
//!
//! Sign conventions (Eq. 26.67): Z_s up, theta positive when the rear rises (nose down), so the
//! attachment points move by Z_A = Z_s - a theta (front) and Z_B = Z_s + b theta (rear). A point
//! at longitudinal distance x from the centre of mass, positive forward, moves by Z_s - x theta.

pub mod body;
pub mod four_dof;
pub mod modes;
pub mod summary;
pub mod two_dof;

pub use body::{AxleSuspension, BeamMotion, PitchBody};
pub use four_dof::{Axle, HalfCar4Dof};
pub use modes::{BodyModes, OlleyCriteria};
pub use summary::HalfCarSummary;
pub use two_dof::{HalfCar2Dof, Interconnection};
