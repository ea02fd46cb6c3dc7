//! The half car of Eq. 26.112 (heave Z_s, pitch theta, the unsprung masses Z_1 front and Z_2
//! rear with tire compliance) with the nonlinear elements of section 26.7 on each axle: the
//! damper characteristic, Coulomb friction, progressive stops (a [`Suspension`] per axle) and
//! a tire that can leave the road ([`UnilateralTire`], with tire damping).
//!
//! Coordinates as the linear `HalfCar4Dof`: displacements from static equilibrium, theta
//! positive when the rear rises, axle j at x_j ahead of the centre of mass (x_1 = a,
//! x_2 = -b), so its body point moves by Z_s - x_j theta (Eq. 26.67). The deflection
//! d_j = Z_j - Z_s + x_j theta is positive in jounce; the suspension force F_j (positive in
//! compression) pushes the body up at x_j and the wheel down; the tire pushes the wheel up with
//! the dynamic force T_j = 2P_j (h_j - Z_j) + 2c_pj (h_j' - Z_j') (Eq. 26.25 per axle: two
//! tires). Then
//!   m_s Z_s'' = F_1 + F_2,  J theta'' = -x_1 F_1 - x_2 F_2,  m_j Z_j'' = T_j - F_j,
//! which with F_j = K_j d_j + c_j d_j' is Eq. 26.112.
//!
//! Stick (friction holds axle i): d_i'' = 0, i.e. sum_j G_ij F_j = T_i / m_i with
//! G_ij = delta_ij / m_i + 1/m_s + x_i x_j / J (the inverse mass seen by two suspensions).
//! For the sticking axles this is a 1x1 or 2x2 linear system in their suspension forces; the
//! friction force is what remains after spring, stops and damper, and the stick ends where its
//! magnitude exceeds F_f (a switching function): no chattering.
//!
//! State [q (4), q' (4), E, t_air front, t_air rear, mode front (5), mode rear (5)], a mode
//! being [side, stick, bump, rebound, contact] as in the quarter car; E the energy dissipated by
//! dampers, friction and tire damping. The `OdeModel` is in `half_car_modes.rs`.

use nalgebra::{Matrix2, Vector2};

use super::contact::UnilateralTire;
use super::quarter_car::{flag, Suspension};
use crate::integrate::Road;
use crate::models::checks::{non_negative, positive};
use crate::models::half_car::PitchBody;

/// State layout (module documentation).
pub const Z_S: usize = 0;
pub const THETA: usize = 1;
pub const V_S: usize = 4;
pub const THETA_RATE: usize = 5;
pub const DISSIPATED: usize = 8;
pub const DIMENSION: usize = 21;
/// Mode components, offsets in an axle's mode.
pub const SIDE: usize = 0;
pub const STICK: usize = 1;
pub const BUMP: usize = 2;
pub const REBOUND: usize = 3;
pub const CONTACT: usize = 4;

/// Z_j: the unsprung mass of axle j (0 front, 1 rear).
pub const fn wheel(j: usize) -> usize {
    2 + j
}
/// Z_j'.
pub const fn wheel_rate(j: usize) -> usize {
    6 + j
}
/// Time without tire contact of axle j.
pub const fn airborne(j: usize) -> usize {
    9 + j
}
/// Mode component `k` of axle j.
pub const fn mode(j: usize, k: usize) -> usize {
    11 + 5 * j + k
}

/// One axle: the suspension (at the wheel), the unsprung mass and the axle's two tires.
#[derive(Clone, Debug, PartialEq)]
pub struct NonlinearAxle {
    pub suspension: Suspension,
    /// m_j \[kg\], whole axle.
    pub unsprung_mass: f64,
    /// Both tires: stiffness 2P_j, damping 2c_pj, static load W_j of the axle.
    pub tire: UnilateralTire,
    /// False: the tire also pulls (the chapter's linear tire).
    pub unilateral: bool,
}

#[derive(Clone, Debug)]
pub struct NonlinearHalfCar {
    pub body: PitchBody,
    /// Front, rear.
    pub axles: [NonlinearAxle; 2],
}

/// What the car reports; `j` is the axle (0 front, 1 rear), `x` a position ahead of the centre
/// of mass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Output {
    State(usize),
    HeaveAcceleration,
    PitchAcceleration,
    PointDisplacement(f64),
    PointVelocity(f64),
    PointAcceleration(f64),
    WheelAcceleration(usize),
    Deflection(usize),
    DeflectionRate(usize),
    /// F_j: spring, damper, stops and friction.
    SuspensionForce(usize),
    StopForce(usize),
    FrictionForce(usize),
    Sticking(usize),
    TireDeflection(usize),
    /// The dynamic tire force T_j (-W_j in the air).
    TireForce(usize),
    /// W_j + T_j: 0 in the air, negative when the bilateral tire pulls.
    TireTotalForce(usize),
    Airborne(usize),
}

/// The signals of the half cars' comfort channels (`half_car_comfort!` names them so).
impl Output {
    pub fn heave_acceleration() -> Output {
        Output::HeaveAcceleration
    }
    pub fn pitch_acceleration() -> Output {
        Output::PitchAcceleration
    }
    pub fn point_acceleration(x: f64) -> Output {
        Output::PointAcceleration(x)
    }
}

/// Deflection, its rate and the tire's (h - Z_j, h' - Z_j') of one axle.
#[derive(Clone, Copy, Debug)]
pub(super) struct Kinematics {
    pub d: f64,
    pub v: f64,
    pub tire_d: f64,
    pub tire_v: f64,
}

/// Suspension forces F_j, friction forces and dynamic tire forces T_j in one mode.
#[derive(Clone, Copy, Debug)]
pub(super) struct Forces {
    pub suspension: [f64; 2],
    pub friction: [f64; 2],
    pub tire: [f64; 2],
}

impl NonlinearHalfCar {
    pub fn validate(&self) -> Result<(), String> {
        self.body.validate()?;
        for (j, axle) in ["front", "rear"].iter().enumerate() {
            let a = &self.axles[j];
            let s = &a.suspension;
            let named = |e: String| on_axle(&e, axle);
            non_negative(&format!("{axle}.spring_stiffness"), s.wheel_rate)?;
            positive("damper ratio", s.damper_ratio)?;
            s.damper.validate().map_err(named)?;
            s.stops.validate().map_err(named)?;
            s.friction.validate().map_err(named)?;
            positive(&format!("{axle}.unsprung_mass"), a.unsprung_mass)?;
            a.tire.validate().map_err(named)?;
        }
        Ok(())
    }

    /// x_j: the axle's position ahead of the centre of mass.
    pub fn position(&self, j: usize) -> f64 {
        [self.body.front_distance, -self.body.rear_distance][j]
    }

    /// Initial state from q = [Z_s, theta, Z_1, Z_2] and q', with a consistent mode.
    pub fn initial_state(&self, q: [f64; 4], qdot: [f64; 4], road: &Road) -> Vec<f64> {
        let mut x = vec![0.0; DIMENSION];
        x[..4].copy_from_slice(&q);
        x[4..8].copy_from_slice(&qdot);
        for j in 0..2 {
            x[mode(j, SIDE)] = 1.0;
            x[mode(j, CONTACT)] = 1.0;
        }
        crate::integrate::OdeModel::make_consistent(self, 0.0, &mut x, road);
        x
    }

    pub(super) fn kinematics(&self, j: usize, x: &[f64], road: &Road) -> Kinematics {
        let p = self.position(j);
        Kinematics {
            d: x[wheel(j)] - x[Z_S] + p * x[THETA],
            v: x[wheel_rate(j)] - x[V_S] + p * x[THETA_RATE],
            tire_d: road.value[j] - x[wheel(j)],
            tire_v: road.slope[j] - x[wheel_rate(j)],
        }
    }

    pub(super) fn both(&self, x: &[f64], road: &Road) -> [Kinematics; 2] {
        [self.kinematics(0, x, road), self.kinematics(1, x, road)]
    }

    /// tau F_d(tau v) of axle j on branch `side`.
    pub(super) fn damper_force(&self, j: usize, v: f64, side: f64) -> f64 {
        let s = &self.axles[j].suspension;
        s.damper_ratio * s.damper.force(s.damper_ratio * v, side)
    }

    /// Spring, stops and damper of axle j (no friction) in the mode of x.
    pub(super) fn elastic_and_damper(&self, j: usize, k: &Kinematics, x: &[f64]) -> f64 {
        let s = &self.axles[j].suspension;
        s.wheel_rate * k.d
            + s.stops
                .force(k.d, flag(x[mode(j, BUMP)]), flag(x[mode(j, REBOUND)]))
            + self.damper_force(j, k.v, x[mode(j, SIDE)])
    }

    pub(super) fn in_contact(&self, j: usize, x: &[f64]) -> bool {
        !self.axles[j].unilateral || flag(x[mode(j, CONTACT)])
    }

    /// T_j: the dynamic tire force of axle j.
    pub(super) fn tire_force(&self, j: usize, k: &Kinematics, x: &[f64]) -> f64 {
        let t = &self.axles[j].tire;
        t.force(self.in_contact(j, x), k.tire_d, k.tire_v)
    }

    /// G = C M^-1 C^T of both axles' suspension coordinates (the entries of `inverse_mass`).
    fn inverse_mass_matrix(&self) -> Matrix2<f64> {
        Matrix2::from_fn(|i, j| self.inverse_mass(i, j))
    }

    /// G_ij = delta_ij / m_i + 1/m_s + x_i x_j / J (module documentation).
    fn inverse_mass(&self, i: usize, j: usize) -> f64 {
        let own = if i == j {
            1.0 / self.axles[i].unsprung_mass
        } else {
            0.0
        };
        own + 1.0 / self.body.sprung_mass
            + self.position(i) * self.position(j) / self.body.pitch_inertia
    }

    /// The forces with the axles in `stick` held (module documentation).
    pub(super) fn forces_with(&self, k: &[Kinematics; 2], x: &[f64], stick: [bool; 2]) -> Forces {
        let tire = [self.tire_force(0, &k[0], x), self.tire_force(1, &k[1], x)];
        let mut suspension = [0.0; 2];
        let mut at_rest = [0.0; 2];
        for j in 0..2 {
            let friction = &self.axles[j].suspension.friction;
            if stick[j] {
                at_rest[j] = self.elastic_and_damper(j, &Kinematics { v: 0.0, ..k[j] }, x);
            }
            suspension[j] =
                self.elastic_and_damper(j, &k[j], x) + friction.slip_force(x[mode(j, SIDE)]);
        }
        let rhs = |i: usize| tire[i] / self.axles[i].unsprung_mass;
        match stick {
            [false, false] => {}
            [true, true] => {
                let f = self
                    .inverse_mass_matrix()
                    .lu()
                    .solve(&Vector2::new(rhs(0), rhs(1)));
                let f = f.unwrap_or_default();
                suspension = [f[0], f[1]];
            }
            _ => {
                let (i, o) = if stick[0] { (0, 1) } else { (1, 0) };
                suspension[i] =
                    (rhs(i) - self.inverse_mass(i, o) * suspension[o]) / self.inverse_mass(i, i);
            }
        }
        let mut friction = [0.0; 2];
        for j in 0..2 {
            friction[j] = if stick[j] {
                suspension[j] - at_rest[j]
            } else {
                self.axles[j]
                    .suspension
                    .friction
                    .slip_force(x[mode(j, SIDE)])
            };
        }
        Forces {
            suspension,
            friction,
            tire,
        }
    }

    pub(super) fn sticking(&self, x: &[f64]) -> [bool; 2] {
        [flag(x[mode(0, STICK)]), flag(x[mode(1, STICK)])]
    }

    /// The forces in the mode of x.
    pub(super) fn forces(&self, k: &[Kinematics; 2], x: &[f64]) -> Forces {
        self.forces_with(k, x, self.sticking(x))
    }

    /// q'' = [Z_s'', theta'', Z_1'', Z_2''] from the forces.
    pub(super) fn accelerations(&self, f: &Forces) -> [f64; 4] {
        let [f1, f2] = f.suspension;
        let (ms, jy) = (self.body.sprung_mass, self.body.pitch_inertia);
        [
            (f1 + f2) / ms,
            -(self.position(0) * f1 + self.position(1) * f2) / jy,
            (f.tire[0] - f1) / self.axles[0].unsprung_mass,
            (f.tire[1] - f2) / self.axles[1].unsprung_mass,
        ]
    }

    /// Power dissipated by dampers, friction and tire damping.
    pub(super) fn dissipation(&self, k: &[Kinematics; 2], x: &[f64]) -> f64 {
        let mut p = 0.0;
        for (j, k) in k.iter().enumerate() {
            if !flag(x[mode(j, STICK)]) {
                let side = x[mode(j, SIDE)];
                let friction = self.axles[j].suspension.friction.slip_force(side);
                p += (self.damper_force(j, k.v, side) + friction) * k.v;
            }
            if self.in_contact(j, x) {
                p += self.axles[j].tire.damping * k.tire_v * k.tire_v;
            }
        }
        p
    }

    /// Projects q' on the constraints of the sticking axles (their d_j' exactly 0), in the
    /// metric of the kinetic energy: q' -= M^-1 C^T G_SS^-1 C q' (G = C M^-1 C^T, module
    /// documentation), which keeps the momenta the constraint forces do not act on.
    pub(super) fn lock(&self, x: &mut [f64], road: &Road) {
        let stick = self.sticking(x);
        let k = self.both(x, road);
        let lambda = match stick {
            [false, false] => return,
            [true, true] => {
                let l = self
                    .inverse_mass_matrix()
                    .lu()
                    .solve(&Vector2::new(k[0].v, k[1].v));
                let l = l.unwrap_or_default();
                [l[0], l[1]]
            }
            _ => {
                let i = if stick[0] { 0 } else { 1 };
                let mut l = [0.0; 2];
                l[i] = k[i].v / self.inverse_mass(i, i);
                l
            }
        };
        // C^T lambda on q = [Z_s, theta, Z_1, Z_2]: row j of C is [-1, x_j, e_j].
        let (ms, jy) = (self.body.sprung_mass, self.body.pitch_inertia);
        x[V_S] += (lambda[0] + lambda[1]) / ms;
        x[THETA_RATE] -= (self.position(0) * lambda[0] + self.position(1) * lambda[1]) / jy;
        for j in 0..2 {
            x[wheel_rate(j)] -= lambda[j] / self.axles[j].unsprung_mass;
        }
    }

    /// Mechanical energy: kinetic, springs, stops and (bilateral) tires, in the coordinates
    /// from static equilibrium, for the energy balance.
    pub fn mechanical_energy(&self, x: &[f64], road: &Road) -> f64 {
        let b = &self.body;
        let mut e =
            0.5 * (b.sprung_mass * x[V_S].powi(2) + b.pitch_inertia * x[THETA_RATE].powi(2));
        for (j, k) in self.both(x, road).iter().enumerate() {
            let a = &self.axles[j];
            let s = &a.suspension;
            e += 0.5 * a.unsprung_mass * x[wheel_rate(j)].powi(2);
            e += 0.5 * s.wheel_rate * k.d * k.d + s.stops.energy(k.d);
            e += 0.5 * a.tire.stiffness * k.tire_d * k.tire_d;
        }
        e
    }
}

/// A quarter-car element's message with the axle in the variable names.
fn on_axle(message: &str, axle: &str) -> String {
    message
        .replace(
            "damping_coefficient",
            &format!("{axle}.damping_coefficient"),
        )
        .replace("damper.", &format!("damper.{axle}."))
        .replace("friction.force", &format!("friction.{axle}.force"))
        .replace("bump_stop.", &format!("bump_stop.{axle}."))
        .replace("rebound_stop.", &format!("rebound_stop.{axle}."))
        .replace("tire_stiffness", &format!("{axle}.tire_stiffness"))
        .replace("tire_damping", &format!("{axle}.tire_damping"))
}
