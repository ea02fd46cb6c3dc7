//! Spring-damper links between two coordinates of a quarter-car (Eqs. 26.35, 26.38): their
//! deflection, deflection rate and forces as observations, positive in compression.

use crate::linear::Observation;

/// A spring k and damper c (one road input) between coordinate `upper` (body side) and `lower` (road side).
#[derive(Clone, Copy, Debug)]
pub struct Link {
    pub dofs: usize,
    pub upper: usize,
    pub lower: usize,
    pub stiffness: f64,
    pub damping: f64,
}

impl Link {
    fn zero(&self) -> Observation {
        Observation::zero(self.dofs, 1)
    }

    /// q_lower - q_upper: positive in compression.
    pub fn deflection(&self) -> Observation {
        self.zero().q(self.lower, 1.0).q(self.upper, -1.0)
    }

    /// q'_lower - q'_upper
    pub fn deflection_rate(&self) -> Observation {
        self.zero().qd(self.lower, 1.0).qd(self.upper, -1.0)
    }

    /// k (q_lower - q_upper)
    pub fn spring_force(&self) -> Observation {
        let k = self.stiffness;
        self.zero().q(self.lower, k).q(self.upper, -k)
    }

    /// c (q'_lower - q'_upper)
    pub fn damper_force(&self) -> Observation {
        let c = self.damping;
        self.zero().qd(self.lower, c).qd(self.upper, -c)
    }

    /// k (q_lower - q_upper) + c (q'_lower - q'_upper)
    pub fn force(&self) -> Observation {
        let c = self.damping;
        self.spring_force().qd(self.lower, c).qd(self.upper, -c)
    }
}

/// The tire between coordinate `dof` and road input 0: P (h - q) + c_p (h' - q').
#[derive(Clone, Copy, Debug)]
pub struct Contact {
    pub dofs: usize,
    pub dof: usize,
    pub stiffness: f64,
    pub damping: f64,
}

impl Contact {
    /// h - q: positive in compression.
    pub fn deflection(&self) -> Observation {
        Observation::zero(self.dofs, 1).h(0, 1.0).q(self.dof, -1.0)
    }

    /// P (h - q) + c_p (h' - q') (Eq. 26.25 with tire damping).
    pub fn force(&self) -> Observation {
        let (p, cp) = (self.stiffness, self.damping);
        Observation::zero(self.dofs, 1)
            .h(0, p)
            .q(self.dof, -p)
            .hd(0, cp)
            .qd(self.dof, -cp)
    }
}
