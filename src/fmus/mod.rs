//! Per-model bindings between the physics (`models`) and the generic FMI layer (`fmi2`): which
//! variable is which parameter, state or observation. One small file per FMU.

pub mod linear_slave;
pub mod quarter_car_1dof;
pub mod quarter_car_2dof;

pub use linear_slave::{LinearBinding, LinearSetup, LinearSlave};

/// The slave types exported by the cdylib crates in `fmus/`.
pub type QuarterCar1DOF = LinearSlave<quarter_car_1dof::QuarterCar1DofFmu>;
pub type QuarterCar2DOF = LinearSlave<quarter_car_2dof::QuarterCar2DofFmu>;
pub mod half_car_common;
pub mod half_car_pitch_2dof;
pub mod half_car_pitch_4dof;
pub type HalfCarPitch2DOF = LinearSlave<half_car_pitch_2dof::HalfCarPitch2DofFmu>;
pub type HalfCarPitch4DOF = LinearSlave<half_car_pitch_4dof::HalfCarPitch4DofFmu>;
