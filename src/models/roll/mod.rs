//! Roll motion (section 26.6): one degree of freedom (Eq. 26.119, nonlinear) and three degrees
//! of freedom with unsprung masses and tires (Eqs. 26.127, 26.128).

pub mod axle;
pub mod one_dof;
pub mod passenger;
pub mod split;
pub mod three_dof;

pub use axle::{AxleRoll, TireRoll};
pub use one_dof::{Roll1Dof, RollOutput};
pub use passenger::Passenger;
pub use three_dof::{Roll3Dof, Roll3DofOutput};
