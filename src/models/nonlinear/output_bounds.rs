//! Whether every output of a nonlinear car is certainly finite in a state, from the few
//! intermediate values they are all built from, computed once (the FMI layer's check after
//! every step: without it the layer evaluates each output on its own).
//!
//! Every output of [`NonlinearQuarterCar`] and [`NonlinearHalfCar`] is one of: a state, a
//! deflection or its rate (the tire's too), a force of the mode (spring, damper, stops,
//! friction, tire, suspension), an acceleration, a 0/1 flag; or the sum of a static load W and
//! a tire force (`TireTotalForce`), or a body point's x_s - p theta (and its rates). With each
//! of those values, the road and the parameters W, p at most [`OUTPUT_BOUND`] = 1e150 in
//! magnitude, a sum is below 2e150 and x_s - p theta below 1e300: finite.

use super::half_car::{mode, NonlinearHalfCar, BUMP, REBOUND};
use super::quarter_car::{self as qc, NonlinearQuarterCar};
use crate::integrate::Road;

/// Bound of the values the outputs are built from (module documentation).
pub const OUTPUT_BOUND: f64 = 1e150;

fn bounded<'a>(values: impl IntoIterator<Item = &'a f64>) -> bool {
    values.into_iter().all(|v| v.abs() <= OUTPUT_BOUND)
}

fn bounded_road(x: &[f64], road: &Road) -> bool {
    bounded(x) && bounded(road.value) && bounded(road.slope)
}

impl NonlinearQuarterCar {
    /// Whether every output is certainly finite in state `x` on `road`, its static loads W at
    /// most [`OUTPUT_BOUND`] (module documentation).
    pub fn outputs_bounded(&self, x: &[f64], road: &Road) -> bool {
        if !bounded_road(x, road) {
            return false;
        }
        let k = self.kinematics(x, road);
        let s = &self.suspension;
        let stuck = x[qc::STICK] > 0.5;
        let (a_s, a_u) = self.accelerations(&k, x);
        let damper = if stuck {
            0.0
        } else {
            self.damper_force(k.v, x)
        };
        let stop = s.stops.force(k.d, x[qc::BUMP] > 0.5, x[qc::REBOUND] > 0.5);
        bounded(&[
            k.d,
            k.v,
            k.tire_d,
            k.tire_v,
            s.wheel_rate * k.d,
            damper,
            stop,
            self.friction_force(&k, x),
            self.road_load(&k, x),
            a_s,
            a_u,
        ])
    }
}

impl NonlinearHalfCar {
    /// Whether every output is certainly finite in state `x` on `road`, its body points p at
    /// most [`OUTPUT_BOUND`] from the centre of mass (module documentation).
    pub fn outputs_bounded(&self, x: &[f64], road: &Road) -> bool {
        if !bounded_road(x, road) {
            return false;
        }
        let k = self.both(x, road);
        let f = self.forces(&k, x);
        let a = self.accelerations(&f);
        let stop = |j: usize| {
            let stops = &self.axles[j].suspension.stops;
            stops.force(k[j].d, x[mode(j, BUMP)] > 0.5, x[mode(j, REBOUND)] > 0.5)
        };
        (0..2).all(|j| {
            let kj = &k[j];
            bounded(&[kj.d, kj.v, kj.tire_d, kj.tire_v, stop(j)])
                && bounded(&[self.axles[j].tire.static_load])
        }) && bounded(&f.suspension)
            && bounded(&f.friction)
            && bounded(&f.tire)
            && bounded(&a)
    }
}
