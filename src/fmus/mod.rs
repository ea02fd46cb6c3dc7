//! Per-model bindings between the physics (`models`) and the generic FMI layer (`fmi2`): which
//! variable is which parameter, state or observation. One small file per FMU.
//!
//! Adapters, one per kind of model: `linear_slave` (exact stepping), `ode_slave`
//! (error-controlled integration), `either_slave` (one of two, chosen from the parameters).

pub mod comfort_outputs;
pub mod either_slave;
#[cfg(test)]
mod linear_rows_tests;
pub mod linear_slave;
pub mod ode_slave;

pub mod half_car_common;
pub mod half_car_pitch_2dof;
pub mod half_car_pitch_4dof;
pub mod half_car_pitch_4dof_nonlinear;
mod nonlinear_elements;
pub mod quarter_car_1dof;
pub mod quarter_car_2dof;
pub mod quarter_car_3dof;
pub mod quarter_car_absorber;
pub mod quarter_car_nonlinear;
pub mod quarter_car_tire;
pub mod road_geometry;
pub mod road_iri;
pub mod road_profile;
pub mod road_source;
pub mod roll_1dof;
pub mod roll_3dof;
pub mod static_load;

pub use linear_slave::{LinearBinding, LinearSetup, LinearSlave};
use ode_slave::OdeSlave;
use road_geometry as geometry;
use road_source::RoadSourced;

// The slave types exported by the cdylib crates in `fmus/`; every vehicle with the built-in road.
pub type QuarterCar1DOF = RoadSourced<
    either_slave::EitherSlave<
        quarter_car_nonlinear::one_dof::Linear,
        OdeSlave<quarter_car_nonlinear::one_dof::QuarterCar1DofNonlinear>,
        quarter_car_nonlinear::one_dof::AllLinear,
    >,
    geometry::QuarterCar1DofRoad,
>;
pub type QuarterCar2DOF = RoadSourced<
    either_slave::EitherSlave<
        quarter_car_nonlinear::two_dof::Linear,
        OdeSlave<quarter_car_nonlinear::two_dof::QuarterCar2DofNonlinear>,
        quarter_car_nonlinear::two_dof::AllLinear,
    >,
    geometry::QuarterCar2DofRoad,
>;
pub type HalfCarPitch2DOF = RoadSourced<
    LinearSlave<half_car_pitch_2dof::HalfCarPitch2DofFmu>,
    geometry::HalfCarPitch2DofRoad,
>;
pub type HalfCarPitch4DOF = RoadSourced<
    either_slave::EitherSlave<
        half_car_pitch_4dof::WithStaticLoads,
        OdeSlave<half_car_pitch_4dof_nonlinear::HalfCarPitch4DofNonlinear>,
        half_car_pitch_4dof_nonlinear::AllLinear,
    >,
    geometry::HalfCarPitch4DofRoad,
>;
pub type QuarterCar3DOF =
    RoadSourced<LinearSlave<quarter_car_3dof::QuarterCar3DofFmu>, geometry::QuarterCar3DofRoad>;
pub type QuarterCarAbsorber = RoadSourced<
    LinearSlave<quarter_car_absorber::QuarterCarAbsorberFmu>,
    geometry::QuarterCarAbsorberRoad,
>;
pub type QuarterCarTire =
    RoadSourced<LinearSlave<quarter_car_tire::QuarterCarTireFmu>, geometry::QuarterCarTireRoad>;
pub type RoadProfile = road_profile::RoadProfileFmu;
pub type Roll1DOF = RoadSourced<OdeSlave<roll_1dof::Roll1DofFmu>, geometry::Roll1DofRoad>;
pub type Roll3DOF = RoadSourced<
    either_slave::EitherSlave<
        LinearSlave<roll_3dof::Roll3DofLinearFmu>,
        OdeSlave<roll_3dof::Roll3DofReducedFmu>,
        roll_3dof::HasUnsprungInertia,
    >,
    geometry::Roll3DofRoad,
>;
