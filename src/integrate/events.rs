//! Event location for hybrid models (switching dampers, stick-slip friction, stops, a tire that
//! leaves the road), on the one [`Dopri5`] of this module.
//!
//! The model stores its discrete mode in state components with derivative 0 and gives
//! switching functions g_i(t, x), positive while the mode holds ([`OdeModel::switching`]).
//! Between events the right-hand side is the mode's smooth formula (continued a little beyond
//! its region during the trial stages of a step), so the integrator never steps across a
//! discontinuity of the derivatives:
//! - after every accepted step each g_i is sampled on the continuous extension at
//!   [`SAMPLES`] points of the step (a switching function that goes negative and comes back
//!   inside one step is caught unless both crossings fall between two samples);
//! - the first crossing is bracketed between a sample with g_i >= 0 and the next with g_i < 0
//!   and located by the Illinois variant of regula falsi on the continuous extension to
//!   [`ROOT_TOLERANCE`] (relative to |t| far from 0); the event time is the bracket end where
//!   g_i < 0 (just inside the next mode);
//! - the integration stops there ([`Verdict::StopAt`]), the model switches its mode
//!   ([`OdeModel::switch`]) and the integration restarts from the event with a fresh first
//!   stage (the step size is kept).
//!
//! A mode that switches more than [`MAX_EVENTS`] times in one call is an error (chattering or
//! a Zeno sequence), and so are more than `MAX_STEPS` accepted steps in one call over all its
//! events (the step budget of a plain integration): never a silent answer.

use super::dopri5::{DenseOutput, Dopri5, IntegrationError, Verdict, MAX_STEPS};
use super::model::{OdeModel, Road};

/// Samples of the switching functions per accepted step.
pub const SAMPLES: usize = 4;
/// Width \[s\] of the final bracket of an event time (near t = 0; 4 ulp of t beyond).
pub const ROOT_TOLERANCE: f64 = 1e-12;
/// Most mode switches in one call.
pub const MAX_EVENTS: usize = 100_000;
/// Most regula-falsi iterations for one root (bisection is ~45 at ROOT_TOLERANCE).
const MAX_ROOT_ITERATIONS: usize = 200;

/// Why a hybrid integration stopped early. The state is left at the last accepted point.
#[derive(Clone, Debug, PartialEq)]
pub enum HybridError {
    Integration(IntegrationError),
    /// More than [`MAX_EVENTS`] switches in one call, the last at `t`.
    Chattering {
        t: f64,
    },
}

impl std::fmt::Display for HybridError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Integration(e) => e.fmt(f),
            Self::Chattering { t } => write!(
                f,
                "more than {MAX_EVENTS} mode switches in one step (chattering), the last at t = {t}"
            ),
        }
    }
}

impl From<IntegrationError> for HybridError {
    fn from(e: IntegrationError) -> Self {
        HybridError::Integration(e)
    }
}

/// The road line u(tau) = u0 + r (tau - t0) of one call.
struct Line<'a> {
    road: &'a Road<'a>,
    t0: f64,
}

impl Line<'_> {
    fn at(&self, tau: f64, u: &mut [f64]) {
        for (j, u) in u.iter_mut().enumerate() {
            *u = self.road.value[j] + self.road.slope[j] * (tau - self.t0);
        }
    }
}

/// Scratch space of [`integrate_hybrid`], kept in the [`Dopri5`] between calls so that a call
/// allocates nothing once the sizes are known.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    x: Vec<f64>,
    u: Vec<f64>,
    u_rhs: Vec<f64>,
    g: Vec<f64>,
    g_before: Vec<f64>,
}

impl Scratch {
    fn fit(&mut self, n: usize, m: usize, switches: usize) {
        self.x.resize(n, 0.0);
        self.u.resize(m, 0.0);
        self.u_rhs.resize(m, 0.0);
        self.g.resize(switches, 0.0);
        self.g_before.resize(switches, 0.0);
    }
}

/// The event search, on the scratch space.
struct Locator<'a, M: OdeModel> {
    model: &'a M,
    line: &'a Line<'a>,
    x: &'a mut [f64],
    u: &'a mut [f64],
    g: &'a mut [f64],
    g_before: &'a mut [f64],
}

impl<M: OdeModel> Locator<'_, M> {
    /// g(t) on the continuous extension into `self.g`.
    fn sample(&mut self, d: &DenseOutput, t: f64) {
        d.at(t, self.x);
        self.line.at(t, self.u);
        let road = Road {
            value: self.u,
            slope: self.line.road.slope,
        };
        self.model.switching(t, self.x, &road, self.g);
    }

    fn switching_function(&mut self, d: &DenseOutput, i: usize, t: f64) -> f64 {
        self.sample(d, t);
        self.g[i]
    }

    /// The earliest (switch, event time) inside the step `d`, if any.
    fn first_crossing(&mut self, d: &DenseOutput) -> Option<(usize, f64)> {
        let mut a = d.t0;
        // The step starts where the previous one ended or at an event: in the mode.
        self.g_before.fill(0.0);
        for k in 1..=SAMPLES {
            let b = if k == SAMPLES {
                d.t0 + d.h
            } else {
                d.t0 + d.h * k as f64 / SAMPLES as f64
            };
            self.sample(d, b);
            let mut first: Option<(usize, f64)> = None;
            for i in 0..self.g.len() {
                if self.g[i] < 0.0 && self.g_before[i] >= 0.0 {
                    let (gi, ga) = (self.g[i], self.g_before[i]);
                    let te = self.root(d, i, (a, ga), (b, gi));
                    if first.is_none_or(|(_, t)| te < t) {
                        first = Some((i, te));
                    }
                    self.sample(d, b);
                }
            }
            if first.is_some() {
                return first;
            }
            self.g_before.copy_from_slice(self.g);
            a = b;
        }
        None
    }

    /// Illinois regula falsi on [a, b] with g(a) >= 0 > g(b); returns the end with g < 0.
    fn root(&mut self, d: &DenseOutput, i: usize, a: (f64, f64), b: (f64, f64)) -> f64 {
        let ((mut a, mut ga), (mut b, mut gb)) = (a, b);
        let mut side = 0i8;
        for _ in 0..MAX_ROOT_ITERATIONS {
            let width = ROOT_TOLERANCE.max(4.0 * f64::EPSILON * b.abs());
            if b - a <= width {
                break;
            }
            let mut m = if ga - gb > 0.0 {
                b - gb * (b - a) / (gb - ga)
            } else {
                0.5 * (a + b)
            };
            // Keep m strictly inside, away from the ends by a part of the tolerance.
            let margin = 0.25 * width;
            if !(m > a + margin && m < b - margin) {
                m = 0.5 * (a + b);
            }
            let gm = self.switching_function(d, i, m);
            if gm < 0.0 {
                (b, gb) = (m, gm);
                if side == -1 {
                    ga *= 0.5;
                }
                side = -1;
            } else {
                (a, ga) = (m, gm);
                if side == 1 {
                    gb *= 0.5;
                }
                side = 1;
            }
        }
        b
    }
}

/// Integrates the hybrid `model` from t0 to t1 with road lines u0 + r (tau - t0), locating
/// every switch (module documentation); the model's held components (`OdeModel::held`) are
/// held. Returns the number of switches.
pub fn integrate_hybrid<M: OdeModel>(
    solver: &mut Dopri5,
    model: &M,
    t0: f64,
    t1: f64,
    x: &mut [f64],
    road: &Road,
) -> Result<usize, HybridError> {
    solver.hold(model.held());
    let mut scratch = std::mem::take(&mut solver.events);
    scratch.fit(x.len(), road.value.len(), model.switches());
    let result = integrate_on(solver, &mut scratch, model, t0, t1, x, road);
    solver.events = scratch;
    result
}

fn integrate_on<M: OdeModel>(
    solver: &mut Dopri5,
    scratch: &mut Scratch,
    model: &M,
    t0: f64,
    t1: f64,
    x: &mut [f64],
    road: &Road,
) -> Result<usize, HybridError> {
    let line = Line { road, t0 };
    model.make_consistent(t0, x, road);
    let Scratch {
        x: xs,
        u: us,
        u_rhs: u,
        g,
        g_before,
    } = scratch;
    let mut locator = Locator {
        model,
        line: &line,
        x: xs,
        u: us,
        g,
        g_before,
    };
    let (mut t, mut events) = (t0, 0);
    let budget = solver.stats.accepted + MAX_STEPS;
    while t < t1 {
        if solver.stats.accepted > budget {
            return Err(IntegrationError::TooManySteps { t }.into());
        }
        let f = |tau: f64, x: &[f64], dx: &mut [f64]| {
            line.at(tau, u);
            let road = Road {
                value: u,
                slope: road.slope,
            };
            model.derivatives(tau, x, &road, dx);
        };
        let mut found = None;
        let observer = |d: &DenseOutput| match locator.first_crossing(d) {
            Some((i, te)) => {
                found = Some(i);
                Verdict::StopAt(te)
            }
            None => Verdict::Continue,
        };
        let end = solver.integrate_observed(f, t, t1, x, observer)?;
        if let Some(i) = found {
            events += 1;
            if events > MAX_EVENTS {
                return Err(HybridError::Chattering { t: end });
            }
            line.at(end, u);
            let here = Road {
                value: u,
                slope: road.slope,
            };
            model.switch(i, end, x, &here);
        }
        t = end;
    }
    Ok(events)
}
