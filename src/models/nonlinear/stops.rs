//! Progressive bump and rebound stops (section 26.7: the travel of a real suspension is limited
//! by elastomer stops whose stiffness grows with compression).
//!
//! Beyond its clearance a stop adds F = k e^2 (e: travel beyond the clearance, k \[N/m^2\]): the
//! force and its slope are both 0 at first contact (no jump of stiffness) and the stiffness 2 k e
//! grows with e. The potential energy of the stop is k e^3 / 3.

use crate::models::checks::{non_negative, positive};

/// One stop acting beyond `clearance` of travel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stop {
    /// Travel at first contact \[m\].
    pub clearance: f64,
    /// k \[N/m^2\]
    pub stiffness: f64,
}

impl Stop {
    pub fn validate(&self, name: &str) -> Result<(), String> {
        non_negative(&format!("{name}.clearance"), self.clearance)?;
        positive(&format!("{name}.stiffness"), self.stiffness)
    }

    /// Travel beyond the clearance (negative before contact): the switching function.
    pub fn penetration(&self, travel: f64) -> f64 {
        travel - self.clearance
    }

    /// k e |e| on the engaged branch, continued smoothly (C1) through e = 0.
    pub fn force(&self, travel: f64) -> f64 {
        let e = self.penetration(travel);
        self.stiffness * e * e.abs()
    }

    /// Potential energy k e^3 / 3 beyond the clearance, 0 before.
    pub fn energy(&self, travel: f64) -> f64 {
        let e = self.penetration(travel).max(0.0);
        self.stiffness * e.powi(3) / 3.0
    }
}

/// The stops of one suspension, on its deflection d (positive in jounce): the bump stop acts
/// when d > its clearance (pushing, F > 0), the rebound stop when -d > its clearance (pulling).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stops {
    pub bump: Option<Stop>,
    pub rebound: Option<Stop>,
}

impl Stops {
    pub fn validate(&self) -> Result<(), String> {
        if let Some(s) = &self.bump {
            s.validate("bump_stop")?;
        }
        if let Some(s) = &self.rebound {
            s.validate("rebound_stop")?;
        }
        Ok(())
    }

    /// Force on deflection `d` with the bump (rebound) stop engaged when `bump` (`rebound`).
    pub fn force(&self, d: f64, bump: bool, rebound: bool) -> f64 {
        let mut f = 0.0;
        if let (Some(s), true) = (&self.bump, bump) {
            f += s.force(d);
        }
        if let (Some(s), true) = (&self.rebound, rebound) {
            f -= s.force(-d);
        }
        f
    }

    pub fn energy(&self, d: f64) -> f64 {
        self.bump.map_or(0.0, |s| s.energy(d)) + self.rebound.map_or(0.0, |s| s.energy(-d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// F = -dU/dd on both stops, and nothing between them.
    #[test]
    fn force_is_the_energy_gradient() {
        let stops = Stops {
            bump: Some(Stop {
                clearance: 0.05,
                stiffness: 2e6,
            }),
            rebound: Some(Stop {
                clearance: 0.08,
                stiffness: 5e6,
            }),
        };
        for d in [-0.12, -0.09, 0.0, 0.06, 0.1] {
            let eps = 1e-7;
            let grad = (stops.energy(d + eps) - stops.energy(d - eps)) / (2.0 * eps);
            let f = stops.force(d, d > 0.05, -d > 0.08);
            assert!(
                (f - grad).abs() < 1e-6 * f.abs().max(1.0),
                "d {d}: {f} {grad}"
            );
        }
        assert_eq!(stops.force(0.0, false, false), 0.0);
        assert!((stops.force(0.1, true, false) - 2e6 * 0.05f64.powi(2)).abs() < 1e-9);
    }
}
