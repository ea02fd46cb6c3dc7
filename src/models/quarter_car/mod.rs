//! Quarter-car models (section 26.4).

pub mod kinematics;
pub mod one_dof;
pub mod two_dof;

pub use kinematics::{SuspensionKinematics, TrailingArm};
pub use one_dof::QuarterCar1Dof;
pub use two_dof::QuarterCar2Dof;
pub mod absorber;
pub mod links;
pub mod three_dof;
pub use absorber::QuarterCarAbsorber;
pub use three_dof::QuarterCar3Dof;
pub mod tire;
pub use tire::QuarterCarTire;
