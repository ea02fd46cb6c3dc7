//! Quarter-car models (section 26.4).

pub mod kinematics;
pub mod one_dof;
pub mod two_dof;

pub use kinematics::{SuspensionKinematics, TrailingArm};
pub use one_dof::QuarterCar1Dof;
pub use two_dof::QuarterCar2Dof;
