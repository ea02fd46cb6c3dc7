//! One adapter for every linear model: a [`LinearBinding`] says how the variables of one FMU map
//! to a [`SecondOrderSystem`] and its observations; [`LinearSlave`] does the rest (exact
//! stepping, outputs, their derivatives, partial derivatives, state).

use std::cell::OnceCell;
use std::marker::PhantomData;

use nalgebra::DVector;

use super::comfort_outputs::{ComfortRun, ComfortSpec, Figure};
use crate::fmi2::description::{Causality, ModelDescription};
use crate::fmi2::slave::{Inputs, LineSlots, Slave, Values};
use crate::linear::kernel::{dispatch, dot, Kernel, MAX_WIDTH};
use crate::linear::{
    augmented_matrix, ExactStepper, Observation, OutputRow, RowScratch, SecondOrderSystem,
    StateSpace,
};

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
    comfort: ComfortSpec,
}

impl LinearSetup {
    pub fn new(system: SecondOrderSystem) -> Self {
        let n = system.dofs();
        LinearSetup {
            system,
            // Room for the largest model's outputs and states (about 60): no regrowth.
            outputs: Vec::with_capacity(64),
            q0: DVector::zeros(n),
            qdot0: DVector::zeros(n),
            calculated: Vec::new(),
            comfort: ComfortSpec::default(),
        }
    }

    /// The comfort statistics outputs (computed when `spec.enabled`).
    pub fn comfort(mut self, spec: ComfortSpec) -> Self {
        self.comfort = spec;
        self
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

    /// Outputs and locals as (value reference, observation), in the order declared (for the
    /// frequency-domain analysis, `crate::analysis`).
    pub fn outputs(&self) -> &[(u32, Observation)] {
        &self.outputs
    }

    /// Calculated parameters as (value reference, value).
    pub fn calculated_values(&self) -> &[(u32, f64)] {
        &self.calculated
    }
}

pub struct LinearSlave<B: LinearBinding> {
    /// Output rows over z = [x; h; r], row-major, `width` values each: every output (order 0).
    rows: Vec<f64>,
    /// The rows of their first and second time derivatives, `outputs` rows per order, formed
    /// on the first fmi2GetRealOutputDerivatives (most masters never ask: 2/3 of the rows'
    /// memory per instance, issue 13).
    derivative_rows: OnceCell<Vec<f64>>,
    outputs: usize,
    /// Row of each value reference (dense; `NO_ROW` where no output, `COMFORT_ROW` for a
    /// comfort output).
    row_of_vr: Box<[u8]>,
    width: usize,
    /// Largest sum of |row entries| over the outputs' rows (order 0), or infinity: with
    /// sum |z_i| <= m every output is at most `output_bound * m` in magnitude.
    output_bound: f64,
    /// Slots of each road input (height and rate), in the order of `B::road()`.
    road: Vec<LineSlots>,
    calculated: Box<[(u32, f64)]>,
    stepper: ExactStepper,
    /// The figure behind each comfort output and the statistics, when `comfort.enabled`:
    /// then they advance the state in place of `stepper`. With the statistics off the
    /// outputs are 0 (`COMFORT_ROW` tells them) and nothing is kept (issue 13).
    comfort_figures: Box<[(u32, usize, Figure)]>,
    comfort: Option<Box<ComfortRun>>,
    x: DVector<f64>,
    /// Whether the step just taken showed every output finite at its end (the bound of
    /// `outputs_surely_finite`, formed in `step`).
    stepped_finite: bool,
    _binding: PhantomData<B>,
}

const NO_ROW: u8 = u8::MAX;

/// The row index of a comfort output: no row (past every row and derivative row, since there
/// are at most `MAX_ROWS`), so [`LinearSlave::comfort_value`] answers for it.
const COMFORT_ROW: u8 = u8::MAX - 1;

/// Most distinct output rows: with `COMFORT_ROW` above twice this, the index of a comfort
/// output is past every packed row of every order (the largest model has about 30).
const MAX_ROWS: usize = (COMFORT_ROW as usize - 1) / 2;

/// Most road inputs a linear model may have (the half and roll cars have two; the built-in
/// road serves at most four).
const MAX_ROAD_INPUTS: usize = 4;

/// Output derivatives served from precomputed rows (maxOutputDerivativeOrder); higher orders
/// are formed on demand.
const PACKED_ORDERS: u32 = 2;

/// Largest balanced 1-norm of the state matrix A [1/s] accepted at configuration: far above
/// any vehicle (a 1 g mass on 1 GN/m is 1e6 rad/s, the XML limits), and low enough that
/// every step up to MAX_EXPONENT_NORM / MAX_RATE (~4800 s) has a computable exponential.
const MAX_RATE: f64 = 1e12;

/// z = [x; h; r] of the slave's state and road lines, gathered by the kernel (its sizes
/// constants for the models' sizes), then `work(z, width)`: the one evaluation path of every
/// output, local and output derivative.
struct OnZ<'a, B: LinearBinding, W> {
    slave: &'a LinearSlave<B>,
    inputs: &'a Inputs<'a>,
    work: W,
}

impl<B: LinearBinding, T, W: FnOnce(&[f64], usize) -> T> Kernel for OnZ<'_, B, W> {
    type Output = T;
    #[inline(always)]
    fn state(&self) -> &[f64] {
        self.slave.x.as_slice()
    }
    #[inline(always)]
    fn inputs(&self) -> usize {
        self.slave.road.len()
    }
    #[inline(always)]
    fn road(&self, j: usize) -> (f64, f64) {
        self.inputs.line_at(self.slave.road[j])
    }
    #[inline(always)]
    fn body(self, z: &[f64], _states: usize, width: usize) -> T {
        (self.work)(z, width)
    }
}

/// Outputs whose bound `output_bound * sum |z_i|` stays below this are finite: the dot
/// products' round-off (a factor 1 + width * 2^-53) cannot carry them to f64::MAX.
const FINITE_BOUND: f64 = 1e300;

/// Largest sum of |entries| over the first `outputs` rows of `width` (infinity if not finite).
fn row_bound(rows: &[f64], outputs: usize, width: usize) -> f64 {
    let bound = rows
        .chunks_exact(width)
        .take(outputs)
        .map(|row| row.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    match bound.is_finite() && rows.iter().all(|v| v.is_finite()) {
        true => bound,
        false => f64::INFINITY,
    }
}

impl<B: LinearBinding> LinearSlave<B> {
    /// The row of `vr`'s `order`-th time derivative over z = [x; h; r].
    fn row(&self, vr: u32, order: u32) -> Option<&[f64]> {
        self.row_of_width(vr, order, self.width)
    }

    /// `row` with `width` = self.width given (a constant in the kernel: no multiply by a
    /// run-time width, the slice length known).
    #[inline(always)]
    fn row_of_width(&self, vr: u32, order: u32, width: usize) -> Option<&[f64]> {
        let row = *self.row_of_vr.get(vr as usize)?;
        if row == NO_ROW || order > PACKED_ORDERS {
            return None;
        }
        if order == 0 {
            let start = row as usize * width;
            return self.rows.get(start..start + width);
        }
        let start = ((order as usize - 1) * self.outputs + row as usize) * width;
        self.derivative_rows().get(start..start + width)
    }

    /// The derivative rows (orders 1 to `PACKED_ORDERS`), formed once: y^(k) = w A_aug^k z
    /// with r constant over the line, each order from the one before.
    #[cold]
    fn derivative_rows(&self) -> &[f64] {
        self.derivative_rows.get_or_init(|| {
            let augmented = self.stepper.augmented();
            let mut order: Vec<DVector<f64>> = self
                .rows
                .chunks_exact(self.width)
                .map(DVector::from_column_slice)
                .collect();
            let mut rows = Vec::with_capacity(self.rows.len() * PACKED_ORDERS as usize);
            for _ in 0..PACKED_ORDERS {
                order = order.iter().map(|w| augmented.tr_mul(w)).collect();
                order
                    .iter()
                    .for_each(|w| rows.extend_from_slice(w.as_slice()));
            }
            rows
        })
    }

    /// Whether every output row is finite with the current state and the road `lines`
    /// (h_j, r_j): bounded by `output_bound * sum |z_i|` over z = [x; h; r] (the sum is at
    /// least the largest entry, and NaN or infinite if one is).
    #[inline]
    fn bounded_with(&self, lines: impl Iterator<Item = (f64, f64)>) -> bool {
        let x: f64 = self.x.as_slice().iter().map(|v| v.abs()).sum();
        self.bounded_by(x, lines)
    }

    /// [`Self::bounded_with`] with sum |x_i| given (`state_sum`, formed by the step).
    #[inline(always)]
    fn bounded_by(&self, state_sum: f64, lines: impl Iterator<Item = (f64, f64)>) -> bool {
        let z = lines.fold(state_sum, |s, (h, r)| s + h.abs() + r.abs());
        z.is_finite() && z * self.output_bound <= FINITE_BOUND
    }

    /// Comfort output `vr` with z = [x; h; r] (`width` long); 0 when the statistics are off.
    fn comfort_value(&self, vr: u32, z: &[f64], width: usize) -> Option<f64> {
        if !self.is_comfort_output(vr) {
            return None;
        }
        let Some(run) = &self.comfort else {
            return Some(0.0);
        };
        let (_, k, figure) = *self.comfort_figures.iter().find(|f| f.0 == vr)?;
        let (n, m) = (self.x.len(), self.road.len());
        let z = &z[..width];
        Some(run.value(k, figure, &self.x, &z[n..n + m], &z[n + m..n + 2 * m]))
    }

    /// Whether `vr` reports a comfort statistic.
    fn is_comfort_output(&self, vr: u32) -> bool {
        self.row_of_vr.get(vr as usize) == Some(&COMFORT_ROW)
    }

    /// `work(z, width)` on z = [x; h; r] with the road lines of `inputs` ([`OnZ`]).
    #[inline(always)]
    fn on_z<T>(&self, inputs: &Inputs, work: impl FnOnce(&[f64], usize) -> T) -> T {
        dispatch(OnZ {
            slave: self,
            inputs,
            work,
        })
    }

    /// Outputs `vrs` (their `order`-th derivatives) into `out`; false if one is no output.
    #[inline(always)]
    fn evaluate_order(&self, order: u32, vrs: &[u32], inputs: &Inputs, out: &mut [f64]) -> bool {
        self.on_z(inputs, |z, width| {
            for (vr, out) in vrs.iter().zip(out) {
                match self.row_of_width(*vr, order, width) {
                    Some(row) => *out = dot(row, z, width),
                    None if order == 0 => match self.comfort_value(*vr, z, width) {
                        Some(value) => *out = value,
                        None => return false,
                    },
                    None => return false,
                }
            }
            true
        })
    }

    /// Output rows over z (each output; the derivative orders come later, from
    /// [`Self::derivative_rows`]), and the row index of each value reference (`COMFORT_ROW`
    /// for the comfort outputs that are no row).
    fn pack_rows(setup: &LinearSetup, space: &StateSpace) -> Result<PackedRows, String> {
        let figures = setup.comfort.figures.iter().map(|f| f.0);
        let vrs = setup.outputs.iter().map(|(vr, _)| *vr).chain(figures);
        let max_vr = vrs.max().unwrap_or(0);
        let mut row_of_vr = vec![NO_ROW; max_vr as usize + 1];
        for (vr, _, _) in &setup.comfort.figures {
            row_of_vr[*vr as usize] = COMFORT_ROW;
        }
        // Every row in one buffer, in the order each value reference is first declared (no
        // allocation per output, issue 13).
        let (n, m) = (setup.system.dofs(), setup.system.inputs());
        let width = 2 * n + 2 * m;
        let mut vrs: Vec<u32> = Vec::with_capacity(setup.outputs.len());
        let mut rows = vec![0.0; setup.outputs.len() * width];
        let mut scratch = RowScratch::default();
        for (vr, observation) in &setup.outputs {
            // A value reference declared twice: the later observation wins, as before.
            let k = vrs.iter().position(|v| v == vr).unwrap_or_else(|| {
                vrs.push(*vr);
                vrs.len() - 1
            });
            let row = &mut rows[k * width..(k + 1) * width];
            OutputRow::augmented_row_into(&setup.system, space, observation, &mut scratch, row);
        }
        // Outputs with the same row (the zero rows of the switched-off nonlinear elements,
        // a state that is also an output) share it: less memory per instance (issue 13). The
        // distinct rows are moved to the front, in order.
        // Equal rows have their non-zero entries (NaN counts) at the same places: the first
        // one's place and their count, compared first, spare most full comparisons.
        let signature = |row: &[f64]| {
            let first = row.iter().position(|v| *v != 0.0);
            (first, row.iter().filter(|v| **v != 0.0).count())
        };
        let mut signatures = Vec::with_capacity(vrs.len());
        let mut distinct = 0;
        for (k, vr) in vrs.iter().enumerate() {
            let row = k * width..(k + 1) * width;
            let key = signature(&rows[row.clone()]);
            let index = (0..distinct)
                .position(|b| {
                    signatures[b] == key && rows[b * width..(b + 1) * width] == rows[row.clone()]
                })
                .unwrap_or_else(|| {
                    rows.copy_within(row, distinct * width);
                    signatures.push(key);
                    distinct += 1;
                    distinct - 1
                });
            row_of_vr[*vr as usize] = index as u8;
        }
        if distinct > MAX_ROWS {
            return Err(format!(
                "the model has {distinct} distinct outputs, more than the {MAX_ROWS} supported"
            ));
        }
        // Kept per instance: a block of exactly the distinct rows (a shrinking realloc may
        // keep the larger block).
        Ok(PackedRows {
            rows: rows[..distinct * width].to_vec(),
            outputs: distinct,
            row_of_vr: row_of_vr.into_boxed_slice(),
        })
    }
}

/// What [`LinearSlave::pack_rows`] gives: the rows, how many, the row of each value reference.
struct PackedRows {
    rows: Vec<f64>,
    outputs: usize,
    row_of_vr: Box<[u8]>,
}

/// Checks that the first-order form is finite and its rates below [`MAX_RATE`].
/// The stepper, built once, is the one the slave keeps.
fn check_state_space(space: &StateSpace) -> Result<ExactStepper, String> {
    let (a, b) = (&space.a, &space.b);
    if a.iter().chain(b.iter()).any(|v| !v.is_finite()) {
        return Err("the system matrix non-finite".into());
    }
    let stepper = ExactStepper::new(augmented_matrix(space), a.nrows());
    // The balanced norm of A for a unit step (the exponent of a 1 s step).
    match stepper.exponent_norm(1.0) {
        Some(norm) if norm <= MAX_RATE => Ok(stepper),
        norm => Err(format!(
            "the system's fastest rate ||A|| = {:e} 1/s, above {MAX_RATE:e} 1/s: its matrix \
             exponential cannot be formed for useful steps",
            norm.unwrap_or(f64::INFINITY)
        )),
    }
}

/// The first-order form of a valid system whose exponential can be formed and its stepper, or
/// what is wrong with it (a phrase to follow "makes").
fn checked_space(system: &SecondOrderSystem) -> Result<(StateSpace, ExactStepper), String> {
    system
        .validate()
        .map_err(|why| format!("the model invalid ({why})"))?;
    let space = system.state_space();
    let stepper = check_state_space(&space)?;
    Ok((space, stepper))
}

/// Whether the values give a model that configures (for [`culprits`]).
fn configures<B: LinearBinding>(values: &Values) -> bool {
    B::build(values).is_ok_and(|setup| checked_space(&setup.system).is_ok())
}

/// Names the parameters behind a failed [`check_state_space`] and the verb that goes with
/// them: each changed Real parameter that, put back to its start value, makes the check pass;
/// else all changed ones.
fn culprits<B: LinearBinding>(values: &Values) -> (String, &'static str) {
    let d = values.description;
    let changed: Vec<usize> = (0..d.variables.len())
        .filter(|&i| {
            let v = &d.variables[i];
            v.causality == Causality::Parameter
                && v.start
                    .is_some_and(|s| s.to_bits() != values.values[i].to_bits())
        })
        .collect();
    let describe = |i: &usize| {
        let v = &d.variables[*i];
        format!("{} = {:e} {}", v.name, values.values[*i], v.unit)
    };
    let single: Vec<String> = changed
        .iter()
        .filter(|&&i| {
            let mut trial = values.values.to_vec();
            trial[i] = d.variables[i].start.unwrap_or(trial[i]);
            let trial = Values {
                description: d,
                values: &trial,
                strings: values.strings,
                resources: values.resources,
            };
            configures::<B>(&trial)
        })
        .map(describe)
        .collect();
    match single.len() {
        0 => {
            let all: Vec<String> = changed.iter().map(describe).collect();
            (format!("the parameters {}", all.join(", ")), "make")
        }
        1 => (single.concat(), "makes"),
        _ => (single.join(" or "), "makes"),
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
        let figures = setup.comfort.figures.iter().map(|f| f.0);
        B::description().check_evaluated(setup.outputs.iter().map(|(vr, _)| *vr).chain(figures))?;
        let (space, stepper) = match checked_space(&setup.system) {
            Ok(checked) => checked,
            Err(why) => {
                let (who, verb) = culprits::<B>(values);
                return Err(format!("{who} {verb} {why}"));
            }
        };
        let width = space.a.nrows() + 2 * space.b.ncols();
        if width > MAX_WIDTH {
            return Err(format!(
                "the model has {width} states and inputs, more than the {MAX_WIDTH} supported"
            ));
        }
        let h0 = DVector::from_iterator(
            B::road().len(),
            B::road().iter().map(|(h, _)| values.get(*h)),
        );
        let x = setup.system.state_from(&setup.q0, &setup.qdot0, &h0);
        if x.iter().any(|v| !v.is_finite()) {
            return Err(
                "the initial state (state start values and road inputs) is not finite".into(),
            );
        }
        let PackedRows {
            rows,
            outputs,
            row_of_vr,
        } = Self::pack_rows(&setup, &space)?;
        let (comfort, comfort_figures) = match setup.comfort.enabled {
            true => (
                Some(Box::new(ComfortRun::new(
                    &setup.comfort,
                    &setup.system,
                    &space,
                )?)),
                setup.comfort.figures.into_boxed_slice(),
            ),
            false => (None, Box::default()),
        };
        let m = setup.system.inputs();
        if m > MAX_ROAD_INPUTS {
            return Err(format!(
                "the model has {m} road inputs, more than the {MAX_ROAD_INPUTS} supported"
            ));
        }
        Ok(LinearSlave {
            output_bound: row_bound(&rows, outputs, width),
            rows,
            derivative_rows: OnceCell::new(),
            outputs,
            row_of_vr,
            width,
            road: B::road()
                .iter()
                .map(|(h, rate)| values.line_slots(*h, *rate))
                .collect(),
            calculated: setup.calculated.into_boxed_slice(),
            stepper,
            comfort_figures,
            comfort,
            x,
            stepped_finite: false,
            _binding: PhantomData,
        })
    }

    fn take_calculated_parameters(&mut self) -> Vec<(u32, f64)> {
        std::mem::take(&mut self.calculated).into_vec()
    }

    /// One output: its row found once, then the same dot product over z as `evaluate_into`'s
    /// (so the same bits).
    #[inline(always)]
    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        let Some(row) = self.row(vr, 0) else {
            let mut out = [0.0];
            return self
                .evaluate_order(0, &[vr], inputs, &mut out)
                .then_some(out[0]);
        };
        Some(self.on_z(inputs, |z, width| dot(row, z, width)))
    }

    fn evaluate_into(&self, vrs: &[u32], inputs: &Inputs, out: &mut [f64]) -> bool {
        self.evaluate_order(0, vrs, inputs, out)
    }

    /// Every output is a row . z: bounded by `output_bound * sum |z_i|`. The comfort
    /// statistics are not rows: when they are on, the layer evaluates the outputs.
    #[inline]
    fn outputs_surely_finite(&self, inputs: &Inputs) -> bool {
        if self.comfort.is_some() {
            return false;
        }
        self.bounded_with(self.road.iter().map(|slots| inputs.line_at(*slots)))
    }

    #[inline]
    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        // The road lines on the stack (no per-instance buffers).
        let (mut h, mut r) = ([0.0; MAX_ROAD_INPUTS], [0.0; MAX_ROAD_INPUTS]);
        let m = self.road.len().min(MAX_ROAD_INPUTS);
        for (j, slots) in self.road[..m].iter().enumerate() {
            (h[j], r[j]) = inputs.line_at(*slots);
        }
        let (h, r) = (&h[..m], &r[..m]);
        // A transaction: the state changes only when the step succeeds.
        self.stepped_finite = false;
        let state_sum = match &mut self.comfort {
            None => self.stepper.advance_summed(&mut self.x, h, r, dt)?,
            Some(run) => return run.advance(&mut self.x, h, r, dt),
        };
        // The outputs' bound at the step's end, with the inputs where the layer moves them.
        let ends = self.road[..m]
            .iter()
            .map(|slots| inputs.line_at_end(*slots, dt));
        self.stepped_finite = self.bounded_by(state_sum, ends);
        Ok(())
    }

    #[inline]
    fn stepped_outputs_surely_finite(&self) -> bool {
        self.stepped_finite
    }

    /// Without the comfort statistics, the exact stepper keeps the state before its step.
    #[inline]
    fn undoes_steps(&self) -> bool {
        self.comfort.is_none()
    }

    fn undo_step(&mut self) {
        debug_assert!(self.comfort.is_none(), "undo_step only when undoes_steps");
        self.stepper.undo(&mut self.x);
        self.stepped_finite = false;
    }

    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64> {
        let mut out = [0.0];
        if order <= PACKED_ORDERS {
            return self
                .evaluate_order(order, &[vr], inputs, &mut out)
                .then_some(out[0]);
        }
        // Beyond the packed orders (not served by the FMI layer): y^(k) = w A_aug^k z.
        let mut w = DVector::from_column_slice(self.row(vr, PACKED_ORDERS)?);
        for _ in PACKED_ORDERS..order {
            w = self.stepper.augmented().tr_mul(&w);
        }
        let z = DVector::from_iterator(
            self.width,
            (0..self.width).map(|k| match k.checked_sub(self.x.len()) {
                None => self.x[k],
                Some(j) if j < self.road.len() => inputs.line_at(self.road[j]).0,
                Some(j) => inputs.line_at(self.road[j - self.road.len()]).1,
            }),
        );
        Some(w.dot(&z))
    }

    fn partial_derivative(&self, unknown: u32, known: u32, inputs: &Inputs) -> Option<f64> {
        if self.is_comfort_output(unknown) {
            // Statistics of the past, and a_w through strictly proper filters (W_k: d = 0).
            return Some(0.0);
        }
        let row = self.row(unknown, 0)?;
        let (nx, m) = (self.x.len(), B::road().len());
        let mut partial = 0.0;
        for (j, (h, _)) in B::road().iter().enumerate() {
            if *h == known {
                partial += row[nx + j];
            }
            partial += row[nx + m + j] * inputs.slope_sensitivity(*h, known);
        }
        Some(partial)
    }

    fn save_state(&self) -> Vec<f64> {
        let mut out = Vec::new();
        self.save_state_into(&mut out);
        out
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        // The buffer is kept between steps: no allocation on the hot path.
        out.clear();
        out.extend_from_slice(self.x.as_slice());
        if let Some(run) = &self.comfort {
            run.save_into(out);
        }
    }

    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        let n = self.x.len();
        let extra = self.comfort.as_ref().map_or(0, |run| run.saved_len());
        if state.len() != n + extra || state[..n].iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "expected {} finite state values, got {}",
                n + extra,
                state.len()
            ));
        }
        if let Some(run) = &mut self.comfort {
            run.restore(&state[n..])?;
        }
        self.x.copy_from_slice(&state[..n]);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmus::quarter_car_2dof::QuarterCar2DofFmu;
    use crate::generated::QuarterCar2DOF::{vr, DESCRIPTION};

    /// The values of `start` as a binding sees them.
    fn view(start: &[f64]) -> Values<'_> {
        Values {
            description: &DESCRIPTION,
            values: start,
            strings: &[],
            resources: None,
        }
    }

    /// QuarterCar2DOF's start values and its linear slave configured from them.
    fn configured_at_start() -> (Vec<f64>, LinearSlave<QuarterCar2DofFmu>) {
        let start = DESCRIPTION.start_values();
        let slave = LinearSlave::configure(&view(&start), None).unwrap();
        (start, slave)
    }

    /// The packed output rows give what `OutputRow::value` gives for every output and local,
    /// for a state away from rest and a road line given by its rate input and, after that, by
    /// an input derivative. Tolerance: round-off of a 6-term dot product of O(1e5) terms.
    #[test]
    fn packed_rows_evaluate_as_output_rows() {
        let (start, mut slave) = configured_at_start();
        slave.x.copy_from_slice(&[0.01, -0.02, 3.0, -0.4]);
        let setup = QuarterCar2DofFmu::build(&view(&start)).unwrap();
        let space = setup.system.state_space();
        let mut current = start.clone();
        let h = DESCRIPTION.slot(vr::ROAD_H).unwrap();
        current[h] = 0.03;
        current[DESCRIPTION.slot(vr::ROAD_H_DOT).unwrap()] = 0.5;
        let mut derivatives = vec![None; start.len()];
        for (slope, derivative) in [(0.5, None), (-1.5, Some(-1.5))] {
            derivatives[h] = derivative;
            let inputs = Inputs {
                description: &DESCRIPTION,
                values: &current,
                derivatives: &derivatives,
                rate_of: QuarterCar2DofFmu::road(),
            };
            for (output, observation) in &setup.outputs {
                let row = OutputRow::new(&setup.system, &space, observation);
                let expected = row.value(&slave.x, &[0.03], &[slope]);
                let got = slave.evaluate(*output, &inputs).unwrap();
                assert!((got - expected).abs() <= 1e-12 * expected.abs().max(1.0));
                let partial = slave.partial_derivative(*output, vr::ROAD_H, &inputs);
                assert_eq!(partial, Some(row.h[0]));
            }
        }
    }

    /// One output read alone gives the same bits as the same output read with all the others
    /// (the single-row kernel and `evaluate_order` sum in the same order), for a state away
    /// from rest and road lines from the rate inputs, then from an input derivative, with one
    /// road input (QuarterCar2DOF) and two (HalfCarPitch2DOF).
    #[test]
    fn one_output_alone_reads_the_same_bits_as_all_at_once() {
        fn check<B: LinearBinding>() {
            let description = B::description();
            let slot = |vr: u32| description.slot(vr).unwrap();
            let mut current = description.start_values();
            let values = Values {
                description,
                values: &current,
                strings: &[],
                resources: None,
            };
            let mut slave = LinearSlave::<B>::configure(&values, None).unwrap();
            for (i, x) in slave.x.iter_mut().enumerate() {
                *x = 0.013 * (i as f64 + 1.0) * if i % 2 == 0 { 1.0 } else { -1.0 };
            }
            for (k, &(h, rate)) in B::road().iter().enumerate() {
                current[slot(h)] = 0.021 + 0.01 * k as f64;
                current[slot(rate)] = -0.37 + 0.2 * k as f64;
            }
            let mut derivatives = vec![None; description.input_slots()];
            for derivative in [None, Some(1.25)] {
                derivatives[slot(B::road()[0].0)] = derivative;
                let inputs = Inputs {
                    description,
                    values: &current,
                    derivatives: &derivatives,
                    rate_of: B::road(),
                };
                let vrs: Vec<u32> = description
                    .variables
                    .iter()
                    .map(|v| v.value_reference)
                    .filter(|vr| slave.evaluate(*vr, &inputs).is_some())
                    .collect();
                assert!(vrs.len() > 10, "{} outputs", vrs.len());
                let mut all = vec![0.0; vrs.len()];
                assert!(slave.evaluate_into(&vrs, &inputs, &mut all));
                for (vr, y) in vrs.iter().zip(&all) {
                    let alone = slave.evaluate(*vr, &inputs).map(f64::to_bits);
                    assert_eq!(alone, Some(y.to_bits()), "value reference {vr}");
                }
            }
        }
        check::<QuarterCar2DofFmu>();
        check::<crate::fmus::half_car_pitch_2dof::HalfCarPitch2DofFmu>();
    }

    /// A step reports the outputs' bound at its end and can be undone: back to the state before
    /// it bit for bit. An ordinary state is surely finite after the step; a state of 1e306
    /// (outputs like body.a = -k/m z_s, with k/m of order 1e2, would overflow) is not shown
    /// finite, so the layer checks every output.
    #[test]
    fn a_step_bounds_its_outputs_and_is_undone_bit_for_bit() {
        let (start, mut slave) = configured_at_start();
        assert!(slave.undoes_steps());
        let derivatives = vec![None; DESCRIPTION.input_slots()];
        let inputs = Inputs {
            description: &DESCRIPTION,
            values: &start,
            derivatives: &derivatives,
            rate_of: QuarterCar2DofFmu::road(),
        };
        for (x0, surely) in [
            ([0.01, -0.02, 3.0, -0.4], true),
            ([1e306, 0.0, 0.0, 0.0], false),
        ] {
            slave.x.copy_from_slice(&x0);
            slave.step(1e-3, &inputs).unwrap();
            assert_ne!(slave.x.as_slice(), &x0, "the step moved the state");
            assert_eq!(slave.stepped_outputs_surely_finite(), surely, "{x0:?}");
            slave.undo_step();
            let bits: Vec<u64> = slave.x.iter().map(|v| v.to_bits()).collect();
            assert_eq!(bits, x0.map(f64::to_bits), "undone");
        }
    }

    /// The derivative rows, formed on first use: d/dt body.z = body.v and d/dt body.v = body.a
    /// (the kinematics of the state, Eq. 26.22), d^2/dt^2 body.z = body.a, for a state away
    /// from rest and a moving road; unchanged when asked again. Tolerance: round-off of dot
    /// products of O(1e4) terms.
    #[test]
    fn derivative_rows_formed_on_demand_follow_the_kinematics() {
        let (start, mut slave) = configured_at_start();
        slave.x.copy_from_slice(&[0.01, -0.02, 0.3, -0.4]);
        let mut current = start.clone();
        current[DESCRIPTION.slot(vr::ROAD_H).unwrap()] = 0.03;
        current[DESCRIPTION.slot(vr::ROAD_H_DOT).unwrap()] = 0.5;
        let derivatives = vec![None; start.len()];
        let inputs = Inputs {
            description: &DESCRIPTION,
            values: &current,
            derivatives: &derivatives,
            rate_of: QuarterCar2DofFmu::road(),
        };
        assert!(
            slave.derivative_rows.get().is_none(),
            "not formed before use"
        );
        let value = |vr: u32| slave.evaluate(vr, &inputs).unwrap();
        let derivative = |vr: u32, k: u32| slave.output_derivative(vr, k, &inputs).unwrap();
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
        for _ in 0..2 {
            assert!(close(derivative(vr::BODY_Z, 1), value(vr::BODY_V)));
            assert!(close(derivative(vr::BODY_V, 1), value(vr::BODY_A)));
            assert!(close(derivative(vr::BODY_Z, 2), value(vr::BODY_A)));
            assert!(close(derivative(vr::WHEEL_Z, 1), value(vr::WHEEL_V)));
        }
        assert!(slave.derivative_rows.get().is_some());
    }

    /// The bound after a step: for ordinary states it shows every output finite (so the layer
    /// skips evaluating them); it never claims so when an output is not finite (states up to
    /// 1e305, which overflow some outputs, an infinite and a NaN state entry); when it declines,
    /// the outputs are evaluated as before.
    #[test]
    fn the_output_bound_never_calls_a_non_finite_output_finite() {
        let (start, mut slave) = configured_at_start();
        let derivatives = vec![None; start.len()];
        let inputs = Inputs {
            description: &DESCRIPTION,
            values: &start,
            derivatives: &derivatives,
            rate_of: QuarterCar2DofFmu::road(),
        };
        let computed: Vec<u32> = DESCRIPTION
            .variables
            .iter()
            .filter(|v| v.kind == crate::fmi2::description::Kind::Real)
            .filter(|v| matches!(v.causality, Causality::Output | Causality::Local))
            .map(|v| v.value_reference)
            .collect();
        let mut shown = Vec::new();
        for scale in [
            1e-3,
            1.0,
            1e100,
            1e280,
            1e290,
            1e296,
            1e300,
            1e305,
            f64::INFINITY,
            f64::NAN,
        ] {
            slave
                .x
                .copy_from_slice(&[scale, -0.5 * scale, 2.0 * scale, scale]);
            let mut out = vec![0.0; computed.len()];
            let evaluated = slave.evaluate_into(&computed, &inputs, &mut out);
            let all_finite = evaluated && out.iter().all(|y| y.is_finite());
            let claimed = slave.outputs_surely_finite(&inputs);
            assert!(!claimed || all_finite, "state scale {scale:e}");
            shown.push(claimed);
        }
        assert_eq!(&shown[..4], &[true; 4], "ordinary states are shown finite");
        assert_eq!(&shown[7..], &[false; 3]);
    }

    /// Parameters that make the first-order form non-finite or too fast for the exponential
    /// (issue 8: they hung fmi2DoStep) are refused at configuration, naming the parameter
    /// with its value and unit; the XML limits (min/max) refuse them earlier, so these values
    /// are set here behind the layer's back.
    #[test]
    fn configuration_refuses_and_names_parameters_that_break_the_exponential() {
        use crate::fmus::quarter_car_1dof::QuarterCar1DofFmu;
        use crate::generated::QuarterCar1DOF as qc1;
        let d = &qc1::DESCRIPTION;
        for (vr, value, expected) in [
            (
                qc1::vr::SPRUNG_MASS,
                1e-300,
                "sprung_mass = 1e-300 kg makes",
            ),
            (
                qc1::vr::SPRING_STIFFNESS,
                1e100,
                "spring_stiffness = 1e100 N/m makes",
            ),
            (
                qc1::vr::DAMPING_COEFFICIENT,
                1e300,
                "damping_coefficient = 1e300 N.s/m makes",
            ),
        ] {
            let mut current = d.start_values();
            current[d.slot(vr).unwrap()] = value;
            let values = Values {
                description: d,
                values: &current,
                strings: &[],
                resources: None,
            };
            let refused = LinearSlave::<QuarterCar1DofFmu>::configure(&values, None);
            let message = refused.err().expect("refused");
            assert!(message.starts_with(expected), "{message}");
        }
    }
}

#[cfg(test)]
mod comfort_tests {
    use super::*;
    use crate::fmus::quarter_car_1dof::QuarterCar1DofFmu;
    use crate::generated::QuarterCar1DOF::{vr, DESCRIPTION};

    fn slave(enabled: bool, stiffness: f64) -> LinearSlave<QuarterCar1DofFmu> {
        let mut current = DESCRIPTION.start_values();
        current[DESCRIPTION.slot(vr::COMFORT_ENABLED).unwrap()] = f64::from(u8::from(enabled));
        current[DESCRIPTION.slot(vr::SPRING_STIFFNESS).unwrap()] = stiffness;
        let values = Values {
            description: &DESCRIPTION,
            values: &current,
            strings: &[],
            resources: None,
        };
        LinearSlave::<QuarterCar1DofFmu>::configure(&values, None).unwrap()
    }

    /// The FMU state grows by the filter states and the accumulators only when enabled; a
    /// state of the wrong length or with NaN accumulators is refused and changes nothing.
    #[test]
    fn comfort_state_is_checked() {
        let (off, mut on) = (slave(false, 25e3), slave(true, 25e3));
        assert_eq!(off.save_state().len(), 2);
        let saved = on.save_state();
        assert!(saved.len() > 2 + 5 * 7);
        assert!(on.restore_state(&saved[..2]).is_err());
        let mut bad = saved.clone();
        *bad.last_mut().unwrap() = f64::NAN;
        assert!(on.restore_state(&bad).is_err());
        assert_eq!(on.save_state(), saved);
        assert!(on.restore_state(&saved).is_ok());
    }

    /// With the statistics off nothing of them is kept (issue 13), and every comfort output
    /// still reads 0 with partial derivatives 0 and no time derivative (as when the figures
    /// were kept); a parameter is still no output. On, the figures are kept and read.
    #[test]
    fn comfort_outputs_off_read_zero_and_keep_nothing() {
        let (off, on) = (slave(false, 25e3), slave(true, 25e3));
        assert!(off.comfort.is_none() && off.comfort_figures.is_empty());
        assert!(!on.comfort_figures.is_empty());
        let mut current = DESCRIPTION.start_values();
        current[DESCRIPTION.slot(vr::ROAD_H).unwrap()] = 0.02;
        current[DESCRIPTION.slot(vr::ROAD_H_DOT).unwrap()] = -0.3;
        let derivatives = vec![None; current.len()];
        let inputs = Inputs {
            description: &DESCRIPTION,
            values: &current,
            derivatives: &derivatives,
            rate_of: QuarterCar1DofFmu::road(),
        };
        for output in [
            vr::COMFORT_BODY_A_W_RMS,
            vr::COMFORT_BODY_MTVV,
            vr::TIRE_LOAD_MIN,
        ] {
            assert_eq!(off.evaluate(output, &inputs).map(f64::to_bits), Some(0));
            assert_eq!(
                off.partial_derivative(output, vr::ROAD_H, &inputs),
                Some(0.0)
            );
            assert_eq!(off.output_derivative(output, 1, &inputs), None);
            assert_eq!(off.output_derivative(output, 2, &inputs), None);
            assert!(on.evaluate(output, &inputs).is_some_and(f64::is_finite));
        }
        assert_eq!(off.evaluate(vr::SPRING_STIFFNESS, &inputs), None);
        assert_eq!(on.evaluate(vr::SPRING_STIFFNESS, &inputs), None);
    }

    /// Non-finite road inputs, bad steps, and steps far too long for a stiff model (1e9 N/m on
    /// 250 kg: ρ ~ 2e3 1/s, so 1e3 s needs ~2e6 sub-intervals) are refused, state unchanged.
    #[test]
    fn comfort_step_refuses_and_keeps_the_state() {
        let mut on = slave(true, 1e9);
        let saved = on.save_state();
        let run = on.comfort.as_mut().unwrap();
        let mut x = on.x.clone();
        assert!(run.advance(&mut x, &[f64::NAN], &[0.0], 1e-3).is_err());
        assert!(run.advance(&mut x, &[0.0], &[f64::INFINITY], 1e-3).is_err());
        assert!(run.advance(&mut x, &[0.0], &[0.0], -1.0).is_err());
        assert!(run.advance(&mut x, &[0.0], &[0.0], 1e3).is_err());
        assert_eq!(x, on.x);
        assert_eq!(on.save_state(), saved);
    }
}
