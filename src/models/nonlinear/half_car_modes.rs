//! [`NonlinearHalfCar`] as a hybrid `OdeModel`: four switching functions per axle, as the
//! quarter car's (damper velocity sign where the characteristic has a kink or friction acts,
//! the end of a stick, bump and rebound stop contact, tire contact lost and regained), and its
//! outputs.

use super::half_car::{
    airborne, mode, wheel, NonlinearHalfCar, Output, BUMP, CONTACT, DIMENSION, DISSIPATED, REBOUND,
    SIDE, STICK, THETA, THETA_RATE, V_S, Z_S,
};
use super::quarter_car::{bit, flag};
use crate::integrate::{OdeModel, Road};

/// Switching functions of axle j: 4 j + these.
const SLIDE: usize = 0;
const BUMP_STOP: usize = 1;
const REBOUND_STOP: usize = 2;
const TIRE: usize = 3;
const PER_AXLE: usize = 4;

impl NonlinearHalfCar {
    /// The output `output` in the mode of x.
    fn evaluate(&self, output: Output, x: &[f64], road: &Road) -> f64 {
        let k = self.both(x, road);
        let forces = || self.forces(&k, x);
        let acc = || self.accelerations(&forces());
        match output {
            Output::State(i) => x[i],
            Output::HeaveAcceleration => acc()[0],
            Output::PitchAcceleration => acc()[1],
            Output::PointDisplacement(p) => x[Z_S] - p * x[THETA],
            Output::PointVelocity(p) => x[V_S] - p * x[THETA_RATE],
            Output::PointAcceleration(p) => {
                let a = acc();
                a[0] - p * a[1]
            }
            Output::WheelAcceleration(j) => acc()[wheel(j)],
            Output::Deflection(j) => k[j].d,
            Output::DeflectionRate(j) => k[j].v,
            Output::SuspensionForce(j) => forces().suspension[j],
            Output::StopForce(j) => {
                let stops = &self.axles[j].suspension.stops;
                stops.force(k[j].d, flag(x[mode(j, BUMP)]), flag(x[mode(j, REBOUND)]))
            }
            Output::FrictionForce(j) => forces().friction[j],
            Output::Sticking(j) => bit(flag(x[mode(j, STICK)])),
            Output::TireDeflection(j) => k[j].tire_d,
            Output::TireForce(j) => self.tire_force(j, &k[j], x),
            Output::TireTotalForce(j) => {
                self.axles[j].tire.static_load + self.tire_force(j, &k[j], x)
            }
            Output::Airborne(j) => bit(!self.in_contact(j, x)),
        }
    }

    /// The damper velocity sign matters (a kink, or friction).
    fn slides(&self, j: usize) -> bool {
        let s = &self.axles[j].suspension;
        s.damper.kinked() || s.friction.active()
    }

    /// The friction force axle j needs to stick, with the other axle in its mode.
    fn required_friction(&self, j: usize, x: &[f64], road: &Road) -> f64 {
        let mut stick = self.sticking(x);
        stick[j] = true;
        self.forces_with(&self.both(x, road), x, stick).friction[j]
    }

    /// Axle j's relative velocity reached 0 while slipping on the other side: stick if its
    /// friction can hold (with the other axle's stick, if any, still holding), else slip on
    /// `side`.
    fn at_zero_velocity(&self, j: usize, x: &mut [f64], road: &Road, side: f64) {
        x[mode(j, STICK)] = 0.0;
        let friction = self.axles[j].suspension.friction;
        if !friction.holds(self.required_friction(j, x, road)) {
            x[mode(j, SIDE)] = side;
            return;
        }
        x[mode(j, STICK)] = 1.0;
        let o = 1 - j;
        if flag(x[mode(o, STICK)]) {
            let needed = self.required_friction(o, x, road);
            if !self.axles[o].suspension.friction.holds(needed) {
                x[mode(o, STICK)] = 0.0;
                x[mode(o, SIDE)] = needed.signum();
            }
        }
        self.lock(x, road);
    }

    /// Makes axle j's stick/slip mode consistent (as the quarter car's).
    fn consistent_slide(&self, j: usize, x: &mut [f64], road: &Road) {
        let v = self.kinematics(j, x, road).v;
        if !self.slides(j) {
            x[mode(j, STICK)] = 0.0;
        } else if flag(x[mode(j, STICK)]) {
            // d_j' is state only (no road rate): a stick that still holds stays, its round-off
            // drift projected away; one that no longer holds slips the way it is pushed.
            let needed = self.required_friction(j, x, road);
            if self.axles[j].suspension.friction.holds(needed) {
                self.lock(x, road);
            } else {
                x[mode(j, STICK)] = 0.0;
                x[mode(j, SIDE)] = needed.signum();
            }
        } else if v == 0.0 {
            let side = self.required_friction(j, x, road).signum();
            self.at_zero_velocity(j, x, road, if side == 0.0 { 1.0 } else { side });
        } else {
            x[mode(j, SIDE)] = v.signum();
        }
    }
}

impl OdeModel for NonlinearHalfCar {
    type Output = Output;

    fn dimension(&self) -> usize {
        DIMENSION
    }

    /// 10 cm, 0.1 rad, 1 m/s, 1 rad/s, 1 J, 1 s, and the modes (never in error).
    fn nominal(&self) -> Vec<f64> {
        let mut n = vec![1.0; DIMENSION];
        n[..4].fill(0.1);
        n
    }

    fn derivatives(&self, _t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        let k = self.both(x, road);
        let a = self.accelerations(&self.forces(&k, x));
        dx.fill(0.0);
        dx[..4].copy_from_slice(&x[4..8]);
        dx[4..8].copy_from_slice(&a);
        dx[DISSIPATED] = self.dissipation(&k, x);
        for j in 0..2 {
            dx[airborne(j)] = bit(!self.in_contact(j, x));
        }
    }

    fn output(&self, output: Output, _t: f64, x: &[f64], road: &Road) -> f64 {
        self.evaluate(output, x, road)
    }

    /// Both axles' modes.
    fn held(&self) -> std::ops::Range<usize> {
        mode(0, 0)..DIMENSION
    }

    fn switches(&self) -> usize {
        2 * PER_AXLE
    }

    fn switching(&self, _t: f64, x: &[f64], road: &Road, g: &mut [f64]) {
        g.fill(1.0);
        let engaged = |on: bool, e: f64| if on { e } else { -e };
        for j in 0..2 {
            let k = self.kinematics(j, x, road);
            let (a, base) = (&self.axles[j], PER_AXLE * j);
            let s = &a.suspension;
            if self.slides(j) {
                g[base + SLIDE] = if flag(x[mode(j, STICK)]) {
                    s.friction.margin(self.required_friction(j, x, road))
                } else {
                    x[mode(j, SIDE)] * k.v
                };
            }
            if let Some(stop) = &s.stops.bump {
                g[base + BUMP_STOP] = engaged(flag(x[mode(j, BUMP)]), stop.penetration(k.d));
            }
            if let Some(stop) = &s.stops.rebound {
                let e = stop.penetration(-k.d);
                g[base + REBOUND_STOP] = engaged(flag(x[mode(j, REBOUND)]), e);
            }
            if a.unilateral {
                let push = a.tire.would_push(k.tire_d, k.tire_v);
                g[base + TIRE] = engaged(flag(x[mode(j, CONTACT)]), push);
            }
        }
    }

    fn switch(&self, i: usize, _t: f64, x: &mut [f64], road: &Road) {
        let j = i / PER_AXLE;
        match i % PER_AXLE {
            SLIDE if flag(x[mode(j, STICK)]) => {
                let needed = self.required_friction(j, x, road);
                x[mode(j, STICK)] = 0.0;
                x[mode(j, SIDE)] = needed.signum();
            }
            SLIDE => {
                let side = -x[mode(j, SIDE)];
                self.at_zero_velocity(j, x, road, side);
            }
            BUMP_STOP => x[mode(j, BUMP)] = 1.0 - x[mode(j, BUMP)],
            REBOUND_STOP => x[mode(j, REBOUND)] = 1.0 - x[mode(j, REBOUND)],
            _ => x[mode(j, CONTACT)] = 1.0 - x[mode(j, CONTACT)],
        }
    }

    fn make_consistent(&self, _t: f64, x: &mut [f64], road: &Road) {
        for j in 0..2 {
            for k in [SIDE, STICK, BUMP, REBOUND, CONTACT] {
                let m = &mut x[mode(j, k)];
                if !m.is_finite() {
                    *m = 1.0;
                }
                *m = match k {
                    SIDE if *m < 0.0 => -1.0,
                    SIDE => 1.0,
                    _ => bit(flag(*m)),
                };
            }
        }
        let mut g = [0.0; 2 * PER_AXLE];
        self.switching(0.0, x, road, &mut g);
        for j in 0..2 {
            for s in [TIRE, BUMP_STOP, REBOUND_STOP] {
                if g[PER_AXLE * j + s] < 0.0 {
                    self.switch(PER_AXLE * j + s, 0.0, x, road);
                }
            }
        }
        for j in 0..2 {
            self.consistent_slide(j, x, road);
        }
    }
}
