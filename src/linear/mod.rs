//! Linear models: second-order form, outputs, exact stepping.

pub mod exact_step;
pub mod kernel;
pub mod observation;
pub mod output_row;
pub mod second_order;

pub use exact_step::ExactStepper;
pub use observation::{augmented_matrix, Observation};
pub use output_row::{OutputRow, RowScratch};
pub use second_order::{SecondOrderSystem, StateSpace};
