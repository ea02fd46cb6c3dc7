//! The built-in road of the vehicle FMUs: `RoadSourced<S, G>` wraps any slave `S` (linear, ODE,
//! either) and, when the parameter `road.source` is not 0, drives its road inputs from a profile
//! of `crate::road` at the constant speed `road.speed`, with no master input at all. The road
//! parameters are declared once in modelDescription/fragments/road_source.xml; `G` says which
//! road inputs the model has and where its axles and tracks are (`road_geometry`).
//!
//! Over a communication step the road is not linear, but the wrapped slave takes its inputs as
//! lines. The step is cut into n equal substeps of travelled distance s ≤ λ_min/32 (λ_min: the
//! profile's shortest wavelength, `Profile::shortest_wavelength`), and over each substep the
//! slave sees the chord between the road's exact values at the substep's ends: a continuous,
//! piecewise-linear road. For a harmonic component of wavelength λ the chord departs from the
//! profile by at most 1 − cos(π s/λ) ≤ 1 − cos(π/32) = 0.48 % of its amplitude (at λ = λ_min;
//! ∝ (s/λ)² for longer waves), its slope on average over the substep is exact. Outputs are
//! evaluated with the exact road height and rate (V·dh/dx) at the current distance.
//!
//! When the source is on, the road inputs set by the master are ignored (the description of
//! each input says so) and the partial derivatives with respect to them are 0. The FMU state is
//! the wrapped slave's plus the travelled distance: the road is a pure function of the
//! parameters, the seed and the distance.

use std::cell::RefCell;
use std::marker::PhantomData;

use super::road_profile::{profile_from, ProfileVrs};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::{Inputs, Slave, Values};
use crate::generated::fragments::vr;
use crate::road::{Drive, Jet, MAX_AXLES};

/// At most this many road inputs (a quarter car has one, half and roll cars two).
const MAX_LINES: usize = 4;

/// Substeps per shortest wavelength of the profile (at least).
pub const SUBSTEPS_PER_WAVELENGTH: f64 = 32.0;
/// More substeps than this in one communication step are refused (a step far too long for the
/// road's resolution).
pub const MAX_SUBSTEPS: f64 = 1e5;

/// Where on the road a road input is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Point {
    /// The left wheel track under an axle (0 front, 1 rear).
    Left(usize),
    /// The centreline (h_left + h_right)/2 under an axle.
    Centre(usize),
    /// The transverse slope α = (h_left − h_right)/track under an axle.
    Alpha(usize),
}

/// What the built-in road needs to know of a model.
pub trait RoadGeometry: 'static {
    /// The model's road inputs: (input, the input that is its rate, where on the road).
    fn lines() -> &'static [(u32, u32, Point)];
    /// (wheelbase: the rear axle's distance behind the front, track width) \[m\], from the
    /// model's own parameters or the road's.
    fn layout(values: &Values) -> (f64, f64);
}

/// The built-in road's parameters (the generated fragment value references).
const BUILT_IN: ProfileVrs = ProfileVrs {
    random_explicit: vr::ROAD_RANDOM_EXPLICIT,
    random_c: vr::ROAD_RANDOM_C,
    random_n: vr::ROAD_RANDOM_N,
    random_class: vr::ROAD_RANDOM_CLASS,
    random_class_level: vr::ROAD_RANDOM_CLASS_LEVEL,
    random_two_slope: vr::ROAD_RANDOM_TWO_SLOPE,
    random_break_frequency: vr::ROAD_RANDOM_BREAK_FREQUENCY,
    random_high_n: vr::ROAD_RANDOM_HIGH_N,
    random_band_low: vr::ROAD_RANDOM_BAND_LOW,
    random_band_high: vr::ROAD_RANDOM_BAND_HIGH,
    random_seed: vr::ROAD_RANDOM_SEED,
    bump_height: vr::ROAD_BUMP_HEIGHT,
    bump_length: vr::ROAD_BUMP_LENGTH,
    bump_position: vr::ROAD_BUMP_POSITION,
    ramp_slope: vr::ROAD_RAMP_SLOPE,
    ramp_length: vr::ROAD_RAMP_LENGTH,
    ramp_position: vr::ROAD_RAMP_POSITION,
    harmonic_amplitude: vr::ROAD_HARMONIC_AMPLITUDE,
    harmonic_wavelength: vr::ROAD_HARMONIC_WAVELENGTH,
    measured_file: vr::ROAD_MEASURED_FILE,
    prefix: "road.",
};

/// The road under the model: the drive at constant speed and room for patched inputs.
struct BuiltIn {
    drive: Drive,
    speed: f64,
    /// Largest distance per substep \[m\].
    substep: f64,
    /// (slot of the input, slot of its rate input, point) per road input.
    slots: Vec<(usize, usize, Point)>,
    /// (height, rate V·dh/dx) of each road input at the current distance.
    current: [(f64, f64); MAX_LINES],
    /// The inputs as the wrapped slave sees them: the master's, road slots replaced.
    scratch: RefCell<(Vec<f64>, Vec<Option<f64>>)>,
}

/// A slave whose road inputs may come from the built-in road.
pub struct RoadSourced<S: Slave, G: RoadGeometry> {
    inner: S,
    road: Option<BuiltIn>,
    geometry: PhantomData<G>,
}

impl BuiltIn {
    fn new<G: RoadGeometry>(v: &Values) -> Result<BuiltIn, String> {
        let speed = v.get(vr::ROAD_SPEED);
        if !(speed.is_finite() && speed >= 0.0) {
            return Err(format!(
                "road.speed must be finite and not negative, got {speed} m/s"
            ));
        }
        let (wheelbase, track) = G::layout(v);
        if !(wheelbase.is_finite() && wheelbase >= 0.0) {
            return Err(format!(
                "the wheelbase must not be negative, got {wheelbase} m"
            ));
        }
        let kind = v.get(vr::ROAD_SOURCE) as i64;
        let profile = profile_from(v, &BUILT_IN, kind, track)?;
        let substep = profile.shortest_wavelength() / SUBSTEPS_PER_WAVELENGTH;
        let mut offsets = [0.0; MAX_AXLES];
        offsets[1] = wheelbase;
        let mut drive = Drive::new(profile, offsets, track);
        drive.distance = v.get(vr::ROAD_START_DISTANCE);
        let slot = |vr: u32| {
            v.description
                .slot(vr)
                .unwrap_or_else(|| panic!("road input {vr} is not in the model description"))
        };
        assert!(
            G::lines().len() <= MAX_LINES,
            "at most {MAX_LINES} road inputs"
        );
        let slots = G::lines()
            .iter()
            .map(|&(h, rate, point)| (slot(h), slot(rate), point))
            .collect();
        Ok(BuiltIn {
            drive,
            speed,
            substep,
            slots,
            current: [(0.0, 0.0); MAX_LINES],
            scratch: RefCell::new((v.values.to_vec(), vec![None; v.description.input_slots()])),
        })
    }

    /// The jet (d^k/dx^k) of `point` at distance `x`.
    fn jet(&mut self, point: Point, x: f64) -> Jet {
        self.drive.distance = x;
        match point {
            Point::Left(axle) => self.drive.wheel(axle, 0),
            Point::Centre(axle) => self.drive.axle(axle).0,
            Point::Alpha(axle) => self.drive.axle(axle).1,
        }
    }

    /// (height, rate V·dh/dx) of every road input at distance `x`, into `out`.
    fn lines_at(&mut self, x: f64, out: &mut [(f64, f64)]) {
        let saved = self.drive.distance;
        let count = self.slots.len();
        for (k, line) in out.iter_mut().enumerate().take(count) {
            let j = self.jet(self.slots[k].2, x);
            *line = (j.0[0], self.speed * j.0[1]);
        }
        self.drive.distance = saved;
    }

    /// The road inputs' lines at the current distance.
    fn refresh(&mut self) {
        let mut current = self.current;
        self.lines_at(self.drive.distance, &mut current);
        self.current = current;
    }

    /// Runs `f` on `inputs` with the road inputs on the lines `lines` (value, slope; the rate
    /// inputs hold the slopes), copied into the scratch.
    fn patched<T>(&self, inputs: &Inputs, lines: &[(f64, f64)], f: impl FnOnce(&Inputs) -> T) -> T {
        {
            let mut scratch = self.scratch.borrow_mut();
            let (values, derivatives) = &mut *scratch;
            values.copy_from_slice(inputs.values);
            for (slot, derivative) in derivatives.iter_mut().enumerate() {
                *derivative = inputs.derivative(slot);
            }
            for (&(h, rate, _), &(value, slope)) in self.slots.iter().zip(lines) {
                values[h] = value;
                values[rate] = slope;
                derivatives[h] = Some(slope);
            }
        }
        let scratch = self.scratch.borrow();
        f(&Inputs {
            description: inputs.description,
            values: &scratch.0,
            derivatives: &scratch.1,
            rate_of: inputs.rate_of,
        })
    }

    /// Number of substeps for a step of `dt`.
    fn substeps(&self, dt: f64) -> Result<usize, String> {
        let n = (self.speed * dt / self.substep).ceil().max(1.0);
        if n > MAX_SUBSTEPS {
            return Err(format!(
                "a step of {dt} s covers {} m of the built-in road, more than {MAX_SUBSTEPS} substeps of {} m (1/{SUBSTEPS_PER_WAVELENGTH} of its shortest wavelength): take a shorter communication step",
                self.speed * dt,
                self.substep
            ));
        }
        Ok(n as usize)
    }
}

impl<S: Slave, G: RoadGeometry> RoadSourced<S, G> {
    /// Runs `f` on the wrapped slave with the road inputs at the current distance (inlined:
    /// without the road, the common case, `f` is a direct call of the wrapped slave).
    #[inline(always)]
    fn with_road<T>(&self, inputs: &Inputs, f: impl FnOnce(&S, &Inputs) -> T) -> T {
        let Some(road) = &self.road else {
            return f(&self.inner, inputs);
        };
        road.patched(inputs, &road.current, |patched| f(&self.inner, patched))
    }

    /// Whether `known` is a road input the built-in road overrides.
    fn overridden(&self, known: u32) -> bool {
        self.road.is_some() && G::lines().iter().any(|&(h, r, _)| h == known || r == known)
    }

    /// n substeps, each on the chord of the road between its ends.
    fn substep(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        let road = self.road.as_mut().expect("called with the road on");
        let n = road.substeps(dt)?;
        let (start, speed, h) = (road.drive.distance, road.speed, dt / n as f64);
        let count = road.slots.len();
        let mut lines = road.current;
        let mut next = lines;
        for i in 1..=n {
            // the end of substep i, from the step's start (no accumulated rounding)
            let x = start + speed * (dt * i as f64 / n as f64);
            road.lines_at(x, &mut next);
            for k in 0..count {
                lines[k].1 = (next[k].0 - lines[k].0) / h;
            }
            let inner = &mut self.inner;
            road.patched(inputs, &lines, |patched| inner.step(h, patched))?;
            lines = next;
        }
        road.drive.distance = start + speed * dt;
        road.current = next;
        Ok(())
    }
}

impl<S: Slave, G: RoadGeometry> Slave for RoadSourced<S, G> {
    fn description() -> &'static ModelDescription {
        S::description()
    }

    fn rate_inputs() -> &'static [(u32, u32)] {
        S::rate_inputs()
    }

    /// With the road on, the wrapped slave is configured with the road inputs at the start
    /// distance (an ODE model takes its initial road slope from them).
    fn configure(values: &Values, tolerance: Option<f64>) -> Result<Self, String> {
        if values.get(vr::ROAD_SOURCE) == 0.0 {
            return Ok(RoadSourced {
                inner: S::configure(values, tolerance)?,
                road: None,
                geometry: PhantomData,
            });
        }
        let mut road = BuiltIn::new::<G>(values)?;
        road.refresh();
        let mut patched = values.values.to_vec();
        for (&(h, rate, _), &(value, slope)) in road.slots.iter().zip(&road.current) {
            patched[h] = value;
            patched[rate] = slope;
        }
        let view = Values {
            description: values.description,
            values: &patched,
            strings: values.strings,
            resources: values.resources,
        };
        Ok(RoadSourced {
            inner: S::configure(&view, tolerance)?,
            road: Some(road),
            geometry: PhantomData,
        })
    }

    fn take_calculated_parameters(&mut self) -> Vec<(u32, f64)> {
        self.inner.take_calculated_parameters()
    }

    #[inline(always)]
    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        // (not through `with_road`: its closure, called in two places, is not inlined;
        // measured: fmi2GetReal of QuarterCar2DOF 212 instructions this way, 230 through it)
        match &self.road {
            None => self.inner.evaluate(vr, inputs),
            Some(road) => road.patched(inputs, &road.current, |p| self.inner.evaluate(vr, p)),
        }
    }

    fn evaluate_into(&self, vrs: &[u32], inputs: &Inputs, out: &mut [f64]) -> bool {
        self.with_road(inputs, |s, i| s.evaluate_into(vrs, i, out))
    }

    fn outputs_surely_finite(&self, inputs: &Inputs) -> bool {
        self.with_road(inputs, |s, i| s.outputs_surely_finite(i))
    }

    #[inline(always)]
    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        match self.road {
            None => self.inner.step(dt, inputs),
            Some(_) => self.substep(dt, inputs),
        }
    }

    /// The wrapped slave's bound, without the built-in road (with it, the outputs see the
    /// road's exact values, not the inputs' lines).
    fn stepped_outputs_surely_finite(&self) -> bool {
        self.road.is_none() && self.inner.stepped_outputs_surely_finite()
    }

    /// Without the built-in road only (with it, the travelled distance is state too).
    fn undoes_steps(&self) -> bool {
        self.road.is_none() && self.inner.undoes_steps()
    }

    fn undo_step(&mut self) {
        self.inner.undo_step()
    }

    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64> {
        self.with_road(inputs, |s, i| s.output_derivative(vr, order, i))
    }

    /// 0 with respect to the road inputs the built-in road overrides.
    fn partial_derivative(&self, unknown: u32, known: u32, inputs: &Inputs) -> Option<f64> {
        let partial = self.with_road(inputs, |s, i| s.partial_derivative(unknown, known, i))?;
        Some(if self.overridden(known) { 0.0 } else { partial })
    }

    fn save_state(&self) -> Vec<f64> {
        let mut out = Vec::new();
        self.save_state_into(&mut out);
        out
    }

    /// The wrapped slave's state, then the travelled distance when the road is on.
    fn save_state_into(&self, out: &mut Vec<f64>) {
        self.inner.save_state_into(out);
        if let Some(road) = &self.road {
            out.push(road.drive.distance);
        }
    }

    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        let Some(road) = &mut self.road else {
            return self.inner.restore_state(state);
        };
        let Some((&distance, inner)) = state.split_last() else {
            return Err("a state with the built-in road ends with the travelled distance".into());
        };
        if !distance.is_finite() {
            return Err(format!("the travelled distance {distance} is not finite"));
        }
        self.inner.restore_state(inner)?;
        road.drive.distance = distance;
        road.refresh();
        Ok(())
    }
}

#[cfg(test)]
mod tests;
