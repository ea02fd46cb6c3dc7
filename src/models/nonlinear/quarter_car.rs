//! The quarter car of Eq. 26.7 (no wheel) or Eq. 26.22 (with the wheel and the kinematics of
//! Eqs. 26.56, 26.60, 26.65) with the nonlinear elements of section 26.7 (Eq. 26.132 and the
//! nonlinear terms of Eq. 26.152) as a hybrid `OdeModel`.
//!
//! Coordinates are displacements from static equilibrium, as in the linear models. The
//! suspension deflection d is positive in jounce: d = h - z (one DOF, rigid tire) or
//! d = z_u - z_s (two DOF); its force F (positive in compression, pushing the body up) is
//! K gamma d + tau F_d(tau d') + stops(d) + friction, with tau = sqrt(delta): the damper moves
//! tau times the wheel travel, so a linear damper gives the wheel damping c delta of Eq. 26.65.
//!
//! State [z_s, z_s', z_u, z_u', E, t_air, side, stick, bump, rebound, contact]: E the energy
//! dissipated by damper, friction and tire damping, t_air the time without tire contact, then
//! the mode (derivatives 0), last the damper's segment between the kinks of its characteristic
//! (table points, blow-off velocity): each kink is an event, so the integrator never steps
//! across a discontinuity of dF/dv. With one DOF z_u, z_u' stay 0 (the road is the wheel).
//!
//! Stick (friction holds): the relative velocity is 0 and the reduced system moves as one body,
//! (m_s + m_u) a = F_z (the kinematic coupling beta does not act on a rigid heave), or for one
//! DOF the body follows the road; it ends where the friction force it needs exceeds F_f, so the
//! model never chatters between stick and slip.

use super::contact::UnilateralTire;
use super::damper::Damper;
use super::friction::Coulomb;
use super::stops::Stops;
use crate::integrate::{OdeModel, Road};
use crate::models::checks::{non_negative, positive};

/// State layout (module documentation).
pub const Z_S: usize = 0;
pub const V_S: usize = 1;
pub const Z_U: usize = 2;
pub const V_U: usize = 3;
pub const DISSIPATED: usize = 4;
pub const AIRBORNE: usize = 5;
pub const SIDE: usize = 6;
pub const STICK: usize = 7;
pub const BUMP: usize = 8;
pub const REBOUND: usize = 9;
pub const CONTACT: usize = 10;
/// The damper's segment between its kinks (`Damper::segment_of`).
pub const SEGMENT: usize = 11;
pub const DIMENSION: usize = 12;

/// Switching functions.
const SLIDE: usize = 0;
const BUMP_STOP: usize = 1;
const REBOUND_STOP: usize = 2;
const TIRE: usize = 3;
/// The damper velocity reaches the kink below / above its segment.
const KINK_BELOW: usize = 4;
const KINK_ABOVE: usize = 5;
const SWITCHES: usize = 6;

/// The suspension between body and wheel (or road), reduced to the wheel.
#[derive(Clone, Debug, PartialEq)]
pub struct Suspension {
    /// K gamma \[N/m\] (Eq. 26.60).
    pub wheel_rate: f64,
    /// The shock absorber on its own velocity.
    pub damper: Damper,
    /// tau = sqrt(delta): damper velocity over wheel travel velocity (Eq. 26.64).
    pub damper_ratio: f64,
    pub stops: Stops,
    pub friction: Coulomb,
}

/// The unsprung mass and tire of the two-DOF car.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wheel {
    /// m_u \[kg\]
    pub mass: f64,
    /// beta (Eq. 26.55)
    pub beta: f64,
    pub tire: UnilateralTire,
    /// False: the tire also pulls (the chapter's linear tire; W plays no part).
    pub unilateral: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub struct NonlinearQuarterCar {
    /// m_s \[kg\]
    pub sprung_mass: f64,
    pub suspension: Suspension,
    /// None: Eq. 26.7, the suspension on the road.
    pub wheel: Option<Wheel>,
}

/// What the car reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Output {
    State(usize),
    BodyAcceleration,
    WheelAcceleration,
    Deflection,
    DeflectionRate,
    SpringForce,
    DamperForce,
    StopForce,
    FrictionForce,
    /// The dynamic tire force F_z (one DOF: the road load m z'').
    TireForce,
    TireDeflection,
    /// W + `TireForce`, W the static load given (the tire's, (m_s + m_u) g, or m_s g on the
    /// road with one DOF): 0 in the air (the airborne tire's force is -W: pass the tire's own
    /// W), negative where a bilateral tire pulls.
    TireTotalForce(f64),
    /// 1 in the air.
    Airborne,
    Sticking,
}

/// Deflection, its rate and the tire's (h - z_u, h' - z_u') at one point.
#[derive(Clone, Copy, Debug)]
pub(super) struct Kinematics {
    pub d: f64,
    pub v: f64,
    pub tire_d: f64,
    pub tire_v: f64,
}

/// A mode component of the state as a flag (stored as 0 or 1).
pub(super) fn flag(x: f64) -> bool {
    x > 0.5
}

/// A flag as a mode component or a Boolean output value.
pub(super) fn bit(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

impl NonlinearQuarterCar {
    pub fn validate(&self) -> Result<(), String> {
        positive("sprung_mass", self.sprung_mass)?;
        let s = &self.suspension;
        non_negative("spring_stiffness", s.wheel_rate)?;
        positive("kinematics.delta", s.damper_ratio * s.damper_ratio)?;
        s.damper.validate()?;
        s.stops.validate()?;
        s.friction.validate()?;
        if let Some(w) = &self.wheel {
            positive("unsprung_mass", w.mass)?;
            non_negative("kinematics.beta", w.beta)?;
            w.tire.validate()?;
        }
        Ok(())
    }

    /// Initial state from positions and velocities, with a consistent mode.
    pub fn initial_state(&self, q: [f64; 2], qdot: [f64; 2], road: &Road) -> Vec<f64> {
        let mut x = vec![0.0; DIMENSION];
        x[Z_S] = q[0];
        x[V_S] = qdot[0];
        if self.wheel.is_some() {
            x[Z_U] = q[1];
            x[V_U] = qdot[1];
        }
        x[SIDE] = 1.0;
        x[CONTACT] = 1.0;
        self.make_consistent(0.0, &mut x, road);
        x
    }

    pub(super) fn kinematics(&self, x: &[f64], road: &Road) -> Kinematics {
        let (h, hd) = (road.value[0], road.slope[0]);
        match self.wheel {
            None => Kinematics {
                d: h - x[Z_S],
                v: hd - x[V_S],
                tire_d: 0.0,
                tire_v: 0.0,
            },
            Some(_) => Kinematics {
                d: x[Z_U] - x[Z_S],
                v: x[V_U] - x[V_S],
                tire_d: h - x[Z_U],
                tire_v: hd - x[V_U],
            },
        }
    }

    /// tau F_d(tau v) in the mode of x (branch and segment).
    pub(super) fn damper_force(&self, v: f64, x: &[f64]) -> f64 {
        let tau = self.suspension.damper_ratio;
        tau * self
            .suspension
            .damper
            .force_in(tau * v, x[SIDE], x[SEGMENT] as usize)
    }

    /// (g below, g above) of the damper's segment in x: its velocity above the kink below and
    /// below the kink above (1 where the segment is open).
    fn segment_margins(&self, k: &Kinematics, x: &[f64]) -> (f64, f64) {
        let damper = &self.suspension.damper;
        // (clamped: a restored state may hold anything)
        let j = (x[SEGMENT] as usize).min(damper.kinks());
        let u = self.suspension.damper_ratio * k.v;
        let below = if j > 0 { u - damper.kink(j - 1) } else { 1.0 };
        let above = if j < damper.kinks() {
            damper.kink(j) - u
        } else {
            1.0
        };
        (below, above)
    }

    /// Spring, stops and damper (no friction) in the mode of x.
    fn elastic_and_damper(&self, k: &Kinematics, x: &[f64]) -> f64 {
        let s = &self.suspension;
        s.wheel_rate * k.d
            + s.stops.force(k.d, flag(x[BUMP]), flag(x[REBOUND]))
            + self.damper_force(k.v, x)
    }

    /// Dynamic tire force (0 with one DOF).
    fn tire_force(&self, k: &Kinematics, x: &[f64]) -> f64 {
        self.wheel.map_or(0.0, |w| {
            w.tire
                .force(!w.unilateral || flag(x[CONTACT]), k.tire_d, k.tire_v)
        })
    }

    /// The dynamic load on the road: the tire force F_z, or with one DOF the suspension's.
    pub(super) fn road_load(&self, k: &Kinematics, x: &[f64]) -> f64 {
        match self.wheel {
            None => self.suspension_force(k, x),
            Some(_) => self.tire_force(k, x),
        }
    }

    /// The suspension force that keeps the relative velocity 0 (stick): m_s F_z / (m_s + m_u),
    /// or 0 with one DOF (the body moves with the road, h'' = 0).
    fn locked_force(&self, k: &Kinematics, x: &[f64]) -> f64 {
        match self.wheel {
            None => 0.0,
            Some(w) => self.sprung_mass * self.tire_force(k, x) / (self.sprung_mass + w.mass),
        }
    }

    /// Friction force needed to stick: the locked force minus spring, stops and damper at v = 0.
    fn required_friction(&self, k: &Kinematics, x: &[f64]) -> f64 {
        let at_rest = Kinematics { v: 0.0, ..*k };
        self.locked_force(k, x) - self.elastic_and_damper(&at_rest, x)
    }

    /// Friction force in the mode of x.
    pub(super) fn friction_force(&self, k: &Kinematics, x: &[f64]) -> f64 {
        if flag(x[STICK]) {
            self.required_friction(k, x)
        } else {
            self.suspension.friction.slip_force(x[SIDE])
        }
    }

    /// Total suspension force F.
    fn suspension_force(&self, k: &Kinematics, x: &[f64]) -> f64 {
        self.elastic_and_damper(k, x) + self.friction_force(k, x)
    }

    /// (z_s'', z_u'') in the mode of x.
    pub(super) fn accelerations(&self, k: &Kinematics, x: &[f64]) -> (f64, f64) {
        let ms = self.sprung_mass;
        match self.wheel {
            None if flag(x[STICK]) => (0.0, 0.0),
            None => (self.suspension_force(k, x) / ms, 0.0),
            Some(w) => {
                let ft = self.tire_force(k, x);
                if flag(x[STICK]) {
                    let a = ft / (ms + w.mass);
                    return (a, a);
                }
                let f = self.suspension_force(k, x);
                let (mu, b) = (w.mass, w.beta);
                // Eq. 26.56 with the errata's off-diagonal -m_u beta, M a = [F, F_z - F],
                // solved in closed form; det M = m_u (m_s (1 + beta) + m_u beta) > 0, written
                // without the cancellation of m11 m22 - m12^2 at large beta.
                let (m11, m12, m22) = (ms + mu * b, -mu * b, mu * (1.0 + b));
                let det = mu * (ms * (1.0 + b) + mu * b);
                if det == 0.0 {
                    return (0.0, 0.0);
                }
                let (r0, r1) = (f, ft - f);
                ((m22 * r0 - m12 * r1) / det, (m11 * r1 - m12 * r0) / det)
            }
        }
    }

    /// Power dissipated by damper, friction and tire damping.
    fn dissipation(&self, k: &Kinematics, x: &[f64]) -> f64 {
        let suspension = if flag(x[STICK]) {
            0.0
        } else {
            (self.damper_force(k.v, x) + self.suspension.friction.slip_force(x[SIDE])) * k.v
        };
        let tire = self.wheel.map_or(0.0, |w| {
            let contact = !w.unilateral || flag(x[CONTACT]);
            bit(contact) * w.tire.damping * k.tire_v * k.tire_v
        });
        suspension + tire
    }

    fn slides(&self) -> bool {
        self.suspension.damper.kinked() || self.suspension.friction.active()
    }

    /// Keeps the damper segment of x while the damper velocity is in it (at a kink both are
    /// right), else takes the velocity's own.
    fn consistent_segment(&self, x: &mut [f64], road: &Road) {
        let damper = &self.suspension.damper;
        let j = x[SEGMENT];
        let k = self.kinematics(x, road);
        if j.is_finite() && j >= 0.0 && j.fract() == 0.0 && j as usize <= damper.kinks() {
            let (below, above) = self.segment_margins(&k, x);
            if below >= 0.0 && above >= 0.0 {
                return;
            }
        }
        x[SEGMENT] = damper.segment_of(self.suspension.damper_ratio * k.v) as f64;
    }

    /// Enters the mode at v = 0: stick if friction can hold, else slip on `side`.
    fn at_zero_velocity(&self, x: &mut [f64], road: &Road, side: f64) {
        x[STICK] = 0.0;
        let k = self.kinematics(x, road);
        if self
            .suspension
            .friction
            .holds(self.required_friction(&k, x))
        {
            x[STICK] = 1.0;
            self.lock(x, road);
        } else {
            x[SIDE] = side;
        }
    }

    /// Projects the velocities on the stick constraint (relative velocity exactly 0), keeping
    /// the momentum of the heave m_s z_s' + m_u z_u' (the row sums of M q').
    fn lock(&self, x: &mut [f64], road: &Road) {
        match self.wheel {
            None => x[V_S] = road.slope[0],
            Some(w) => {
                let v = (self.sprung_mass * x[V_S] + w.mass * x[V_U]) / (self.sprung_mass + w.mass);
                x[V_S] = v;
                x[V_U] = v;
            }
        }
    }

    /// Mechanical energy: kinetic, spring, stops and (bilateral) tire; with the coordinates
    /// from static equilibrium, for the energy balance.
    pub fn mechanical_energy(&self, x: &[f64], road: &Road) -> f64 {
        let k = self.kinematics(x, road);
        let s = &self.suspension;
        let potential = 0.5 * s.wheel_rate * k.d * k.d + s.stops.energy(k.d);
        match self.wheel {
            None => 0.5 * self.sprung_mass * x[V_S] * x[V_S] + potential,
            Some(w) => {
                let (ms, mu, b) = (self.sprung_mass, w.mass, w.beta);
                let (vs, vu) = (x[V_S], x[V_U]);
                let kinetic = 0.5 * (ms * vs * vs + mu * vu * vu + mu * b * (vu - vs).powi(2));
                kinetic + potential + 0.5 * w.tire.stiffness * k.tire_d * k.tire_d
            }
        }
    }
}

impl OdeModel for NonlinearQuarterCar {
    type Output = Output;

    fn dimension(&self) -> usize {
        DIMENSION
    }

    fn nominal(&self) -> Vec<f64> {
        // 10 cm, 1 m/s, 1 J, 1 s, and the mode (never in error).
        vec![0.1, 1.0, 0.1, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
    }

    fn derivatives(&self, _t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        let k = self.kinematics(x, road);
        let (a_s, a_u) = self.accelerations(&k, x);
        dx.fill(0.0);
        dx[Z_S] = x[V_S];
        dx[V_S] = a_s;
        if self.wheel.is_some() {
            dx[Z_U] = x[V_U];
            dx[V_U] = a_u;
        }
        dx[DISSIPATED] = self.dissipation(&k, x);
        dx[AIRBORNE] = 1.0 - bit(flag(x[CONTACT]));
    }

    fn output(&self, output: Output, _t: f64, x: &[f64], road: &Road) -> f64 {
        let k = self.kinematics(x, road);
        match output {
            Output::State(i) => x[i],
            Output::BodyAcceleration => self.accelerations(&k, x).0,
            Output::WheelAcceleration => self.accelerations(&k, x).1,
            Output::Deflection => k.d,
            Output::DeflectionRate => k.v,
            Output::SpringForce => self.suspension.wheel_rate * k.d,
            Output::DamperForce if flag(x[STICK]) => 0.0,
            Output::DamperForce => self.damper_force(k.v, x),
            Output::StopForce => {
                let s = &self.suspension.stops;
                s.force(k.d, flag(x[BUMP]), flag(x[REBOUND]))
            }
            Output::FrictionForce => self.friction_force(&k, x),
            Output::TireForce => self.road_load(&k, x),
            Output::TireDeflection => k.tire_d,
            Output::TireTotalForce(load) => load + self.road_load(&k, x),
            Output::Airborne => 1.0 - bit(flag(x[CONTACT])),
            Output::Sticking => bit(flag(x[STICK])),
        }
    }

    /// The mode: side, stick, stops, contact and the damper segment.
    fn held(&self) -> std::ops::Range<usize> {
        SIDE..DIMENSION
    }

    fn switches(&self) -> usize {
        SWITCHES
    }

    fn switching(&self, _t: f64, x: &[f64], road: &Road, g: &mut [f64]) {
        let k = self.kinematics(x, road);
        let s = &self.suspension;
        g.fill(1.0);
        if self.slides() {
            g[SLIDE] = if flag(x[STICK]) {
                s.friction.margin(self.required_friction(&k, x))
            } else {
                x[SIDE] * k.v
            };
        }
        let engaged = |on: bool, e: f64| if on { e } else { -e };
        if let Some(stop) = &s.stops.bump {
            g[BUMP_STOP] = engaged(flag(x[BUMP]), stop.penetration(k.d));
        }
        if let Some(stop) = &s.stops.rebound {
            g[REBOUND_STOP] = engaged(flag(x[REBOUND]), stop.penetration(-k.d));
        }
        if let Some(w) = self.wheel.filter(|w| w.unilateral) {
            g[TIRE] = engaged(flag(x[CONTACT]), w.tire.would_push(k.tire_d, k.tire_v));
        }
        if s.damper.kinks() > 0 {
            (g[KINK_BELOW], g[KINK_ABOVE]) = self.segment_margins(&k, x);
        }
    }

    fn switch(&self, i: usize, _t: f64, x: &mut [f64], road: &Road) {
        match i {
            SLIDE if flag(x[STICK]) => {
                let k = self.kinematics(x, road);
                x[STICK] = 0.0;
                x[SIDE] = self.required_friction(&k, x).signum();
            }
            SLIDE => {
                let side = -x[SIDE];
                self.at_zero_velocity(x, road, side);
            }
            BUMP_STOP => x[BUMP] = 1.0 - x[BUMP],
            REBOUND_STOP => x[REBOUND] = 1.0 - x[REBOUND],
            KINK_BELOW => x[SEGMENT] -= 1.0,
            KINK_ABOVE => x[SEGMENT] += 1.0,
            _ => x[CONTACT] = 1.0 - x[CONTACT],
        }
    }

    fn make_consistent(&self, _t: f64, x: &mut [f64], road: &Road) {
        for i in [SIDE, STICK, BUMP, REBOUND, CONTACT] {
            if !x[i].is_finite() {
                x[i] = 1.0;
            }
        }
        x[SIDE] = if x[SIDE] < 0.0 { -1.0 } else { 1.0 };
        for i in [STICK, BUMP, REBOUND, CONTACT] {
            x[i] = bit(flag(x[i]));
        }
        self.consistent_segment(x, road);
        let mut g = [0.0; SWITCHES];
        self.switching(0.0, x, road, &mut g);
        for i in [TIRE, BUMP_STOP, REBOUND_STOP] {
            if g[i] < 0.0 {
                self.switch(i, 0.0, x, road);
            }
        }
        let k = self.kinematics(x, road);
        if !self.slides() {
            x[STICK] = 0.0;
        } else if flag(x[STICK]) {
            // The road slope may have jumped (one DOF), or the tire force with it.
            if k.v != 0.0 || g[SLIDE] < 0.0 {
                x[STICK] = 0.0;
                let side = if k.v != 0.0 {
                    k.v.signum()
                } else {
                    self.required_friction(&k, x).signum()
                };
                x[SIDE] = side;
            }
        } else if k.v == 0.0 {
            let side = self.required_friction(&k, x).signum();
            self.at_zero_velocity(x, road, if side == 0.0 { 1.0 } else { side });
        } else {
            x[SIDE] = k.v.signum();
        }
    }
}
