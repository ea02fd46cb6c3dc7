//! The chapter's physics, in its notation and SI units. No FMI types, no `unsafe`.

pub mod checks;
pub mod half_car;
pub mod nonlinear;
pub mod quarter_car;
pub mod roll;
