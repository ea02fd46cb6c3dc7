//! The bare physics step in Rust: `ExactStepper::advance` on QuarterCar2DOF (Example 26.3).

use std::hint::black_box;

use nalgebra::DVector;
use ride_comfort::linear::{augmented_matrix, ExactStepper};
use ride_comfort::models::quarter_car::QuarterCar2Dof;

pub struct Bare {
    stepper: ExactStepper,
    x: DVector<f64>,
}

impl Bare {
    pub fn new() -> Bare {
        let system = QuarterCar2Dof::example_26_3().system();
        let space = system.state_space();
        let states = space.a.nrows();
        Bare {
            stepper: ExactStepper::new(augmented_matrix(&space), states),
            x: DVector::zeros(states),
        }
    }

    /// `steps` steps of step size `dt(k)` with a road line h = 10 mm, h' = 0.08 m/s.
    pub fn run(&mut self, steps: usize, dt: impl Fn(usize) -> f64) {
        let (h, r) = ([0.01], [0.08]);
        for k in 0..steps {
            self.stepper
                .advance(&mut self.x, black_box(&h), black_box(&r), dt(k));
        }
        black_box(&self.x);
    }
}
