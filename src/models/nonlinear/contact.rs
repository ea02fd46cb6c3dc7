//! The unilateral tire (section 26.4.1, remarks after Eq. 26.18: "the road-wheel constraint is
//! unilateral"): the tire pushes but never pulls.
//!
//! In the coordinates of the linear models (displacements from static equilibrium) the tire
//! carries the static load W = (m_s + m_u) g plus the dynamic force F_z = P (h - z_u) +
//! c_p (h' - z_u') (Eq. 26.25). The total W + F_z would be negative when the wheel leaves the
//! road: then the tire force is 0, i.e. the dynamic force is -W, until W + F_z (the force the
//! tire would exert) is positive again. Gravity and W enter only through this element, so with
//! it off the model is exactly the chapter's linear one.

use crate::models::checks::{non_negative, positive};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnilateralTire {
    /// P \[N/m\]
    pub stiffness: f64,
    /// c_p \[N s/m\]
    pub damping: f64,
    /// W = (m_s + m_u) g \[N\]: the static load.
    pub static_load: f64,
}

impl UnilateralTire {
    pub fn validate(&self) -> Result<(), String> {
        positive("tire_stiffness", self.stiffness)?;
        non_negative("tire_damping", self.damping)?;
        non_negative("gravity", self.static_load)
    }

    /// F_z = P (h - z_u) + c_p (h' - z_u'), Eq. 26.25.
    pub fn dynamic(&self, deflection: f64, rate: f64) -> f64 {
        self.stiffness * deflection + self.damping * rate
    }

    /// W + F_z: the total force the tire exerts while in contact, and would exert if the wheel
    /// were on the road (the switching function of both modes).
    pub fn would_push(&self, deflection: f64, rate: f64) -> f64 {
        self.static_load + self.dynamic(deflection, rate)
    }

    /// The dynamic force in contact (F_z) or airborne (-W).
    pub fn force(&self, contact: bool, deflection: f64, rate: f64) -> f64 {
        if contact {
            self.dynamic(deflection, rate)
        } else {
            -self.static_load
        }
    }
}
