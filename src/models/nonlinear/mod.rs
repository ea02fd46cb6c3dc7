//! Nonlinear suspension elements of section 26.7 and the quarter cars that carry them
//! (issue 11): asymmetric, progressive and measured shock absorbers, Coulomb friction,
//! progressive stops and a tire that can leave the road. Plain physics, no FMI types: the
//! quarter car is an `OdeModel` with switching functions, integrated with event location by
//! `crate::integrate::events`.

pub mod contact;
pub mod damper;
pub mod friction;
pub mod half_car;
mod half_car_modes;
mod output_bounds;
pub mod quarter_car;
pub mod stops;

pub use contact::UnilateralTire;
pub use damper::{Damper, DamperTable};
pub use friction::Coulomb;
pub use output_bounds::OUTPUT_BOUND;
pub use quarter_car::{NonlinearQuarterCar, Output, Suspension, Wheel};
pub use stops::{Stop, Stops};
