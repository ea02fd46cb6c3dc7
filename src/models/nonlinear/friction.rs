//! Dry (Coulomb) friction in the suspension (section 26.7.1, Example 26.13): a force of
//! magnitude F_f opposing the relative motion while the suspension slips; while it sticks the
//! friction force is whatever keeps the relative velocity 0, as long as its magnitude stays
//! within F_f.

use crate::models::checks::non_negative;

/// Coulomb friction of magnitude `force` \[N\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coulomb {
    pub force: f64,
}

/// Example 26.13: f_o = 60 sgn(z') N.
pub const EXAMPLE_26_13: Coulomb = Coulomb { force: 60.0 };

impl Coulomb {
    pub fn validate(&self) -> Result<(), String> {
        non_negative("friction.force", self.force)
    }

    pub fn active(&self) -> bool {
        self.force > 0.0
    }

    /// The force while slipping with velocity sign `side` (+1 jounce): F_f sgn(v), positive in
    /// compression like the damper's.
    pub fn slip_force(&self, side: f64) -> f64 {
        self.force * side
    }

    /// The suspension can stick when the friction force it needs, `required`, is within F_f.
    pub fn holds(&self, required: f64) -> bool {
        self.active() && required.abs() <= self.force
    }

    /// Switching function in stick: F_f - |required| (the stick ends where it reaches 0).
    pub fn margin(&self, required: f64) -> f64 {
        self.force - required.abs()
    }
}
