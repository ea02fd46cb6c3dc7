//! One adapter for every linear model: a [`LinearBinding`] says how the variables of one FMU map
//! to a [`SecondOrderSystem`] and its observations; [`LinearSlave`] does the rest (exact
//! stepping, outputs, their derivatives, partial derivatives, state).

use std::marker::PhantomData;

use nalgebra::{DMatrix, DVector};

use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::{Inputs, Slave, Values};
use crate::linear::{augmented_matrix, ExactStepper, Observation, OutputRow, SecondOrderSystem};

/// What one linear FMU declares.
pub trait LinearBinding: 'static {
    fn description() -> &'static ModelDescription;
    /// Road inputs in the order of the system's input columns: (height vr, rate vr).
    fn road() -> &'static [(u32, u32)];
    /// The model for the current variable values.
    fn build(values: &Values) -> Result<LinearSetup, String>;
}

/// A linear model as an FMU sees it.
pub struct LinearSetup {
    pub system: SecondOrderSystem,
    /// Outputs and locals, by value reference.
    outputs: Vec<(u32, Observation)>,
    /// Initial q and q' (from the start values of the state outputs).
    q0: DVector<f64>,
    qdot0: DVector<f64>,
    calculated: Vec<(u32, f64)>,
}

impl LinearSetup {
    pub fn new(system: SecondOrderSystem) -> Self {
        let n = system.dofs();
        LinearSetup {
            system,
            outputs: Vec::new(),
            q0: DVector::zeros(n),
            qdot0: DVector::zeros(n),
            calculated: Vec::new(),
        }
    }

    /// Output `vr` is `observation`.
    pub fn output(mut self, vr: u32, observation: Observation) -> Self {
        self.outputs.push((vr, observation));
        self
    }

    /// Coordinate `i` is a state whose displacement and velocity are the outputs `z_vr`, `v_vr`,
    /// with their start values as initial conditions.
    pub fn state(mut self, i: usize, z_vr: u32, v_vr: u32, values: &Values) -> Self {
        let (n, m) = (self.system.dofs(), self.system.inputs());
        self.q0[i] = values.get(z_vr);
        self.qdot0[i] = values.get(v_vr);
        self.outputs.push((z_vr, Observation::zero(n, m).q(i, 1.0)));
        self.outputs
            .push((v_vr, Observation::zero(n, m).qd(i, 1.0)));
        self
    }

    pub fn calculated(mut self, vr: u32, value: f64) -> Self {
        self.calculated.push((vr, value));
        self
    }
}

pub struct LinearSlave<B: LinearBinding> {
    /// Output rows by value reference (dense; `None` where no output).
    rows: Vec<Option<OutputRow>>,
    calculated: Vec<(u32, f64)>,
    augmented: DMatrix<f64>,
    stepper: ExactStepper,
    x: DVector<f64>,
    h: Vec<f64>,
    r: Vec<f64>,
    _binding: PhantomData<B>,
}

impl<B: LinearBinding> LinearSlave<B> {
    fn row(&self, vr: u32) -> Option<&OutputRow> {
        self.rows.get(vr as usize)?.as_ref()
    }

    /// Road heights and slopes at the current time.
    fn road(&self, inputs: &Inputs) -> (Vec<f64>, Vec<f64>) {
        B::road()
            .iter()
            .map(|(h, _)| (inputs.value(*h), inputs.slope(*h)))
            .unzip()
    }

    fn load_road(&mut self, inputs: &Inputs) {
        for (j, (h, _)) in B::road().iter().enumerate() {
            self.h[j] = inputs.value(*h);
            self.r[j] = inputs.slope(*h);
        }
    }

    /// z = [x; h; r]
    fn augmented_state(&self, inputs: &Inputs) -> DVector<f64> {
        let (h, r) = self.road(inputs);
        let data = self.x.iter().chain(&h).chain(&r).copied();
        DVector::from_iterator(self.x.len() + 2 * h.len(), data)
    }
}

impl<B: LinearBinding> Slave for LinearSlave<B> {
    fn description() -> &'static ModelDescription {
        B::description()
    }

    fn rate_inputs() -> &'static [(u32, u32)] {
        B::road()
    }

    fn configure(values: &Values, _tolerance: Option<f64>) -> Result<Self, String> {
        let setup = B::build(values)?;
        setup.system.validate()?;
        let space = setup.system.state_space();
        let h0 = DVector::from_iterator(
            B::road().len(),
            B::road().iter().map(|(h, _)| values.get(*h)),
        );
        let x = setup.system.state_from(&setup.q0, &setup.qdot0, &h0);
        let max_vr = setup.outputs.iter().map(|(vr, _)| *vr).max().unwrap_or(0);
        let mut rows = vec![None; max_vr as usize + 1];
        for (vr, observation) in &setup.outputs {
            rows[*vr as usize] = Some(OutputRow::new(&setup.system, &space, observation));
        }
        let augmented = augmented_matrix(&space);
        let m = setup.system.inputs();
        Ok(LinearSlave {
            rows,
            calculated: setup.calculated,
            stepper: ExactStepper::new(augmented.clone(), x.len()),
            augmented,
            x,
            h: vec![0.0; m],
            r: vec![0.0; m],
            _binding: PhantomData,
        })
    }

    fn calculated_parameters(&self) -> Vec<(u32, f64)> {
        self.calculated.clone()
    }

    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        let row = self.row(vr)?;
        let (h, r) = self.road(inputs);
        Some(row.value(&self.x, &h, &r))
    }

    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        self.load_road(inputs);
        self.stepper.advance(&mut self.x, &self.h, &self.r, dt);
        if self.x.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err("the state is no longer finite".into())
        }
    }

    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64> {
        // y^(k) = w A_aug^k z with z = [x; h; r] (r constant over the line).
        let mut w = self.row(vr)?.augmented().transpose();
        for _ in 0..order {
            w = &w * &self.augmented;
        }
        Some((w * self.augmented_state(inputs))[(0, 0)])
    }

    fn partial_derivative(&self, unknown: u32, known: u32, inputs: &Inputs) -> Option<f64> {
        let row = self.row(unknown)?;
        let mut partial = 0.0;
        for (j, (h, _)) in B::road().iter().enumerate() {
            if *h == known {
                partial += row.h[j];
            }
            partial += row.r[j] * inputs.slope_sensitivity(*h, known);
        }
        Some(partial)
    }

    fn save_state(&self) -> Vec<f64> {
        self.x.as_slice().to_vec()
    }

    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        if state.len() != self.x.len() || state.iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "expected {} finite state values, got {}",
                self.x.len(),
                state.len()
            ));
        }
        self.x.copy_from_slice(state);
        Ok(())
    }
}
