//! The vehicle on the road: travelled distance, axles behind the first, two wheel tracks.
//!
//! The speed is linear over a step, V(τ) = V₀ + a(τ − t), so the distance advances exactly by
//! V₀Δt + aΔt²/2. Every wheel reads the profile at x − offset (offset of its axle behind the
//! first), so the rear axle sees exactly what the front saw one wheelbase earlier, whatever the
//! speed history. Time derivatives follow from the chain rule with dx/dt = V, dV/dt = a:
//! ḣ = V h', ḧ = a h' + V² h'', h⃛ = 3aV h'' + V³ h'''.

use super::jet::Jet;
use super::profile::Profile;

/// Up to four axles.
pub const MAX_AXLES: usize = 4;

#[derive(Clone)]
pub struct Drive {
    pub profile: Profile,
    /// Distance travelled by the first axle \[m\].
    pub distance: f64,
    /// Offsets of the axles behind the first \[m\]; `offsets[0]` is 0.
    pub offsets: [f64; MAX_AXLES],
    /// Distance between the tracks \[m\], for the transverse slope.
    pub track_width: f64,
}

/// Height of one point and its time derivatives at speed V and acceleration a.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    pub h: f64,
    /// ḣ = V h'
    pub h_dot: f64,
    /// ḧ = a h' + V² h''
    pub h_ddot: f64,
    /// h⃛ = 3aV h'' + V³ h'''
    pub h_dddot: f64,
}

impl Motion {
    pub fn from_jet(j: Jet, speed: f64, acceleration: f64) -> Motion {
        let [h, d1, d2, d3] = j.0;
        Motion {
            h,
            h_dot: speed * d1,
            h_ddot: acceleration * d1 + speed * speed * d2,
            h_dddot: 3.0 * acceleration * speed * d2 + speed * speed * speed * d3,
        }
    }

    /// The k-th time derivative (0..=3).
    pub fn order(&self, k: u32) -> f64 {
        [self.h, self.h_dot, self.h_ddot, self.h_dddot][k.min(3) as usize]
    }
}

impl Drive {
    pub fn new(mut profile: Profile, offsets: [f64; MAX_AXLES], track_width: f64) -> Drive {
        if let Profile::Random(road) = &mut profile {
            road.reserve_span(offsets.iter().fold(0.0, |a: f64, b| a.max(*b)));
        }
        Drive {
            profile,
            distance: 0.0,
            offsets,
            track_width,
        }
    }

    /// Moves on by `dt` at the speed `speed` + `acceleration`·τ. Refuses a speed that would
    /// become negative within the step (the road is driven forwards only).
    pub fn advance(&mut self, speed: f64, acceleration: f64, dt: f64) -> Result<(), String> {
        let end = speed + acceleration * dt;
        if speed < 0.0 || end < -1e-12 * speed.abs().max(1.0) {
            return Err(format!(
                "the vehicle speed must not be negative: {speed} m/s at the step's start, {end} m/s at its end"
            ));
        }
        self.distance += speed * dt + 0.5 * acceleration * dt * dt;
        Ok(())
    }

    /// Jet of the wheel on `axle` and `track` (0 left, 1 right) at the current distance.
    pub fn wheel(&mut self, axle: usize, track: usize) -> Jet {
        let x = self.distance - self.offsets[axle];
        self.profile.jet(track, x)
    }

    /// Jets of both wheels of `axle` (left, right) at the current distance.
    pub fn wheels(&mut self, axle: usize) -> [Jet; 2] {
        let x = self.distance - self.offsets[axle];
        self.profile.jets(x)
    }

    /// (centreline height, transverse slope α = (h_left − h_right)/track) jets of `axle`.
    pub fn axle(&mut self, axle: usize) -> (Jet, Jet) {
        let [left, right] = self.wheels(axle);
        self.centre_and_slope(left, right)
    }

    /// (centreline height, transverse slope) from the jets of the two wheels of an axle.
    pub fn centre_and_slope(&self, left: Jet, right: Jet) -> (Jet, Jet) {
        let centre = (left + right).scale(0.5);
        let alpha = if self.track_width > 0.0 {
            (left - right).scale(1.0 / self.track_width)
        } else {
            Jet::ZERO
        };
        (centre, alpha)
    }
}
