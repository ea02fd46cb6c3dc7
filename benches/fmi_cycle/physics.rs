//! The bare physics step in Rust: `ExactStepper::advance` on QuarterCar2DOF (Example 26.3).

use std::hint::black_box;

use nalgebra::DVector;
use ride_comfort::linear::{augmented_matrix, ExactStepper};
use ride_comfort::models::quarter_car::QuarterCar2Dof;

use crate::cycle::{alternating, DT};
use crate::timing::{repeat, Sample};

pub struct BareFigures {
    pub fixed: Sample,
    pub variable: Sample,
}

pub fn measure(steps: usize, reps: usize) -> BareFigures {
    let system = QuarterCar2Dof::example_26_3().system();
    let space = system.state_space();
    let mut stepper = ExactStepper::new(augmented_matrix(&space), space.a.nrows());
    let mut x = DVector::zeros(space.a.nrows());
    let (h, r) = ([0.01], [0.08]);
    let mut run = |n: usize, dt: fn(usize) -> f64| {
        for k in 0..n {
            stepper.advance(&mut x, black_box(&h), black_box(&r), dt(k));
        }
        black_box(&x);
    };
    let fixed = repeat(reps, steps, |n| run(n, |_| DT));
    let variable = repeat(reps, steps, |n| run(n, alternating));
    BareFigures { fixed, variable }
}
