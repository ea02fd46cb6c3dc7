//! Per-model bindings between the physics (`models`) and the generic FMI layer (`fmi2`): which
//! variable is which parameter, state or observation. One small file per FMU.

pub mod linear_slave;
pub mod quarter_car_1dof;
pub mod quarter_car_2dof;

pub use linear_slave::{LinearBinding, LinearSetup, LinearSlave};

/// The slave types exported by the cdylib crates in `fmus/`.
pub type QuarterCar1DOF = LinearSlave<quarter_car_1dof::QuarterCar1DofFmu>;
pub type QuarterCar2DOF = LinearSlave<quarter_car_2dof::QuarterCar2DofFmu>;
pub mod either_slave;
pub mod ode_slave;
pub mod roll_1dof;
pub mod roll_3dof;
pub type Roll1DOF = ode_slave::OdeSlave<roll_1dof::Roll1DofFmu>;
pub type Roll3DOF = either_slave::EitherSlave<
    LinearSlave<roll_3dof::Roll3DofLinearFmu>,
    ode_slave::OdeSlave<roll_3dof::Roll3DofReducedFmu>,
    roll_3dof::HasUnsprungInertia,
>;
