//! Comfort statistics of a model stepped by an integrator (issue 10: "for the nonlinear models
//! use the same integrator as the model"): [`WithComfort`] appends the ISO 2631-1 filter states
//! and the accumulators of [`ChannelStatistics`] to the model's ODE state, so the model's own
//! error-controlled integrator advances them with it, and they are in the state the FMU saves.
//!
//! Per channel a (a model output, optionally weighted: a_w = c·f + d a_raw, f' = A_f f + b_f
//! a_raw) the accumulators follow
//! - (∫a²)' = a², (∫a⁴)' = a⁴, (∫|a|)' = |a| (within the integrator's tolerance);
//! - the running mean square E' = (a² − E)/τ (ISO 2631-1 §6.3.1, exponential form, τ = 1 s);
//! - the extremes as trackers: M' = max(v', 0) + (v − M)/τ_c while v ≥ M, else 0, for v = E
//!   (MTVV), a (max) and −a (min). With the derivative of v known (a' = c·f' + d a_raw', E'
//!   above) M follows v while v rises above its past maximum: the maxima are those of the
//!   integrated solution, not sampled at communication points. The switch makes M'
//!   discontinuous where v crosses M, which a Runge-Kutta step integrates to first order only
//!   (and its embedded error estimate may not see): the term (v − M)/τ_c, zero at the switch,
//!   closes the gap left there within a few τ_c = [`CATCH_UP`] while v keeps rising (a
//!   stiffness of 1/τ_c only while it does). Only the trackers a figure needs run (else their
//!   derivative is 0), likewise ∫|a|.
//! - Jumps: a signal that jumps at a communication point (a road rate through a damper, not
//!   filtered) is tracked from its value after the jump: the integrator sees no jump. Models
//!   with switching (the nonlinear quarter cars) call `make_consistent` there, which takes the
//!   new value into the extremes; smooth models (the roll models) do not (their extremes miss a
//!   jump's first value). Weighted signals (every filter here is strictly proper) are continuous.
//!
//! The error norm of the integrator is the r.m.s. over every state: the appended states dilute
//! the model's share (the model's own states are integrated slightly less tightly than without
//! the statistics, by at most √(dim/ dim x) in the norm). Nominal magnitudes of the appended
//! states: 1 in SI units.
//!
//! Disabled ([`ComfortSpec::enabled`] false): the model alone, every figure 0.

use super::figure::{ComfortSpec, Figure};
use super::statistics::{ChannelStatistics, FIELDS, RUNNING_TIME};
use super::weighting::{Filter, Weighting};
use crate::integrate::{OdeModel, Road};

/// Accumulators per channel (the order of [`ChannelStatistics`]).
const ACCUMULATORS: usize = FIELDS;
/// Time step \[s\] of the central difference of an unweighted output along the flow when the
/// model gives no exact derivative (as the ODE slave's, relative error ~ (e ω)² / 6).
const FLOW_STEP: f64 = 1e-6;

/// An output of the wrapped model or a comfort figure of channel k.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ComfortOutput<O> {
    Model(O),
    Figure(usize, Figure),
}

/// Which accumulators of a channel some figure reads.
#[derive(Clone, Copy, Debug, Default)]
struct Needs {
    extremes: bool,
    running_max: bool,
    abs: bool,
}

#[derive(Clone, Debug)]
struct Tracked<O> {
    output: O,
    filter: Option<Filter>,
    /// Offset of the filter states in the full state.
    offset: usize,
    needs: Needs,
}

/// `model` with the comfort channels of a [`ComfortSpec`] over its outputs (module
/// documentation).
#[derive(Clone)]
pub struct WithComfort<M: OdeModel> {
    pub model: M,
    channels: Vec<Tracked<M::Output>>,
    /// dim x of the model, and where the accumulators start.
    model_states: usize,
    accumulators: usize,
}

/// Time constant τ_c \[s\] with which a tracked maximum closes a gap to the signal above it
/// (module documentation).
pub const CATCH_UP: f64 = 0.01;

/// The rate of a tracked maximum m of v (module documentation).
fn tracker(v: f64, m: f64, dv: f64) -> f64 {
    if v >= m {
        dv.max(0.0) + (v - m) / CATCH_UP
    } else {
        0.0
    }
}

impl<M: OdeModel> WithComfort<M> {
    pub fn new(model: M, spec: &ComfortSpec<M::Output>) -> WithComfort<M> {
        let n = model.dimension();
        let mut offset = n;
        let mut channels = Vec::new();
        for (k, (output, weighting)) in spec.channels.iter().enumerate() {
            if !spec.enabled {
                break;
            }
            let filter = weighting.map(Weighting::filter);
            let mut needs = Needs::default();
            for (_, _, figure) in spec.figures.iter().filter(|f| f.1 == k) {
                needs.extremes |= figure.needs_extremes();
                needs.running_max |= *figure == Figure::Mtvv;
                needs.abs |= *figure == Figure::AbsIntegral;
            }
            channels.push(Tracked {
                output: *output,
                offset,
                needs,
                filter,
            });
            offset += channels[k].filter.as_ref().map_or(0, Filter::order);
        }
        WithComfort {
            model,
            channels,
            model_states: n,
            accumulators: offset,
        }
    }

    /// The model's initial state x0 extended: filters at rest, accumulators 0, extremes at the
    /// signal's initial value (the road at the start given).
    pub fn initial_state(&self, x0: &[f64], road: &Road) -> Vec<f64> {
        let mut x = x0.to_vec();
        x.resize(self.dimension(), 0.0);
        for k in 0..self.channels.len() {
            let a = self.signal(k, 0.0, &x, road);
            let base = self.accumulators + ACCUMULATORS * k;
            x[base + 4] = a;
            x[base + 5] = a;
        }
        x
    }

    /// Channel `k`'s accumulators in the state `x`.
    fn statistics(&self, k: usize, x: &[f64]) -> ChannelStatistics {
        let base = self.accumulators + ACCUMULATORS * k;
        ChannelStatistics::from_array(&x[base..base + ACCUMULATORS])
    }

    /// Channel `k`'s (weighted) signal.
    fn signal(&self, k: usize, t: f64, x: &[f64], road: &Road) -> f64 {
        let c = &self.channels[k];
        let raw = self
            .model
            .output(c.output, t, &x[..self.model_states], road);
        match &c.filter {
            Some(f) => f.output(&x[c.offset..c.offset + f.order()], raw),
            None => raw,
        }
    }

    /// d a_raw / dt along the flow: the model's exact derivative, else a central difference.
    fn raw_rate(&self, o: M::Output, t: f64, x: &[f64], road: &Road, dx: &[f64]) -> f64 {
        if let Some(d) = self.model.output_derivative(o, 1, t, x, road) {
            return d;
        }
        let at = |e: f64| {
            let xs: Vec<f64> = x.iter().zip(dx).map(|(x, d)| x + e * d).collect();
            let us: Vec<f64> = road
                .value
                .iter()
                .zip(road.slope)
                .map(|(u, r)| u + e * r)
                .collect();
            let moved = Road {
                value: &us,
                slope: road.slope,
            };
            self.model.output(o, t + e, &xs, &moved)
        };
        (at(FLOW_STEP) - at(-FLOW_STEP)) / (2.0 * FLOW_STEP)
    }

    /// The derivatives of channel `k`'s filter states and accumulators.
    fn channel_derivatives(&self, k: usize, t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        let n = self.model_states;
        let c = &self.channels[k];
        let raw = self.model.output(c.output, t, &x[..n], road);
        let (a, da) = match &c.filter {
            Some(f) => {
                let span = c.offset..c.offset + f.order();
                f.derivative(&x[span.clone()], raw, &mut dx[span.clone()]);
                let a = f.output(&x[span.clone()], raw);
                let mut da: f64 = f.c.iter().zip(&dx[span]).map(|(c, d)| c * d).sum();
                if f.d != 0.0 && c.needs.extremes {
                    da += f.d * self.raw_rate(c.output, t, &x[..n], road, &dx[..n]);
                }
                (a, da)
            }
            None if c.needs.extremes => {
                let rate = self.raw_rate(c.output, t, &x[..n], road, &dx[..n]);
                (raw, rate)
            }
            None => (raw, 0.0),
        };
        let s = self.statistics(k, x);
        let de = (a * a - s.running_mean_square) / RUNNING_TIME;
        let base = self.accumulators + ACCUMULATORS * k;
        let out = &mut dx[base..base + ACCUMULATORS];
        out[0] = a * a;
        out[1] = a.powi(4);
        out[2] = de;
        out[3] = match c.needs.running_max {
            true => tracker(s.running_mean_square, s.max_running_mean_square, de),
            false => 0.0,
        };
        (out[4], out[5]) = match c.needs.extremes {
            true => (tracker(a, s.max, da), -tracker(-a, -s.min, -da)),
            false => (0.0, 0.0),
        };
        out[6] = if c.needs.abs { a.abs() } else { 0.0 };
    }
}

impl<M: OdeModel> OdeModel for WithComfort<M> {
    type Output = ComfortOutput<M::Output>;

    fn dimension(&self) -> usize {
        self.accumulators + ACCUMULATORS * self.channels.len()
    }

    fn nominal(&self) -> Vec<f64> {
        let mut nominal = self.model.nominal();
        nominal.resize(self.dimension(), 1.0);
        nominal
    }

    fn derivatives(&self, t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        let n = self.model_states;
        self.model.derivatives(t, &x[..n], road, &mut dx[..n]);
        for k in 0..self.channels.len() {
            self.channel_derivatives(k, t, x, road, dx);
        }
    }

    /// The model's held mode (inside its own part of the state).
    fn held(&self) -> std::ops::Range<usize> {
        self.model.held()
    }

    /// The model's switching, on its own part of the state: the filters and accumulators are
    /// smooth, and a switch leaves them as they are.
    fn switches(&self) -> usize {
        self.model.switches()
    }

    fn switching(&self, t: f64, x: &[f64], road: &Road, g: &mut [f64]) {
        self.model.switching(t, &x[..self.model_states], road, g)
    }

    fn switch(&self, i: usize, t: f64, x: &mut [f64], road: &Road) {
        self.model.switch(i, t, &mut x[..self.model_states], road)
    }

    /// Also, at a communication point, where a signal may jump (module documentation), the
    /// extremes take in the signal's new value, as the exact path's do.
    fn make_consistent(&self, t: f64, x: &mut [f64], road: &Road) {
        self.model
            .make_consistent(t, &mut x[..self.model_states], road);
        for k in 0..self.channels.len() {
            if self.channels[k].needs.extremes {
                let a = self.signal(k, t, x, road);
                let base = self.accumulators + ACCUMULATORS * k;
                x[base + 4] = x[base + 4].max(a);
                x[base + 5] = x[base + 5].min(a);
            }
        }
    }

    fn output(&self, output: Self::Output, t: f64, x: &[f64], road: &Road) -> f64 {
        match output {
            ComfortOutput::Model(o) => self.model.output(o, t, &x[..self.model_states], road),
            ComfortOutput::Figure(k, _) if k >= self.channels.len() => 0.0,
            ComfortOutput::Figure(k, figure) => {
                let s = self.statistics(k, x);
                figure.value_of(t, &s, || self.signal(k, t, x, road))
            }
        }
    }

    fn output_derivative(
        &self,
        output: Self::Output,
        order: u32,
        t: f64,
        x: &[f64],
        road: &Road,
    ) -> Option<f64> {
        match output {
            ComfortOutput::Model(o) => {
                let x = &x[..self.model_states];
                self.model.output_derivative(o, order, t, x, road)
            }
            ComfortOutput::Figure(..) => None,
        }
    }
}
