//! The road profiles, all defined in distance x \[m\] along the road, on two tracks (0 left,
//! 1 right), as jets (h and its x-derivatives).

use super::jet::Jet;
use super::measured::MeasuredProfile;
use super::random::RandomRoad;
use std::f64::consts::PI;

/// A profile the vehicle drives over.
#[derive(Clone)]
pub enum Profile {
    /// A level road.
    Flat,
    /// ISO 8608 random road (Eq. 26.1), see `random`.
    Random(Box<RandomRoad>),
    /// Half-sine bump on both tracks, Eq. 26.19: h = h₀ sin[π(x − x₁)/(x₂ − x₁)] on [x₁, x₂].
    Bump(Bump),
    /// Ramp to a transverse slope (Example 26.11, Eqs. 26.125–26.126 with errata): the slope
    /// α rises linearly from 0 to α_t over `length`; the tracks are at ±α·track/2.
    Ramp(Ramp),
    /// h = A sin(2π x/λ) on both tracks.
    Harmonic { amplitude: f64, wavelength: f64 },
    /// A measured profile from a CSV file.
    Measured(Box<MeasuredProfile>),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bump {
    pub height: f64,
    pub length: f64,
    /// x₁, where the bump starts \[m\]
    pub position: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ramp {
    /// α_t \[rad\]
    pub slope: f64,
    /// l_r \[m\]
    pub length: f64,
    /// where the ramp starts \[m\]
    pub position: f64,
    /// distance between the tracks \[m\]
    pub track_width: f64,
}

impl Bump {
    pub fn validate(&self) -> Result<(), String> {
        positive("bump.length", self.length)?;
        finite("bump.height", self.height)?;
        finite("bump.position", self.position)
    }

    /// Eq. 26.19 and its derivatives (one-sided at the ends: the jet of the interval [x₁, x₂)).
    pub fn jet(&self, x: f64) -> Jet {
        let u = (x - self.position) / self.length;
        if !(0.0..1.0).contains(&u) {
            return Jet::ZERO;
        }
        let k = PI / self.length;
        let (s, c) = (libm::sin(PI * u), libm::cos(PI * u));
        let h = self.height;
        Jet([h * s, h * k * c, -h * k * k * s, -h * k * k * k * c])
    }
}

impl Ramp {
    pub fn validate(&self) -> Result<(), String> {
        positive("ramp.length", self.length)?;
        finite("ramp.slope", self.slope)?;
        finite("ramp.position", self.position)?;
        if !(self.track_width.is_finite() && self.track_width > 0.0) {
            return Err(format!(
                "a ramp to a transverse slope needs a positive track width, got {} m",
                self.track_width
            ));
        }
        Ok(())
    }

    /// α(x) of Eq. 26.125 in distance, with dα/dx (Eq. 26.126, errata: 0 after the ramp).
    pub fn slope_at(&self, x: f64) -> (f64, f64) {
        let u = (x - self.position) / self.length;
        if u < 0.0 {
            (0.0, 0.0)
        } else if u < 1.0 {
            (self.slope * u, self.slope / self.length)
        } else {
            (self.slope, 0.0)
        }
    }

    pub fn jet(&self, track: usize, x: f64) -> Jet {
        let (alpha, rate) = self.slope_at(x);
        let side = if track == 0 { 0.5 } else { -0.5 } * self.track_width;
        Jet([side * alpha, side * rate, 0.0, 0.0])
    }
}

impl Profile {
    /// The shortest wavelength the profile contains \[m\] (infinite for a flat road): the band's
    /// upper end of a random road, a bump's 2·length (a half sine), a ramp's length (its kinks),
    /// twice the smallest spacing of a measured profile (its Nyquist wavelength).
    pub fn shortest_wavelength(&self) -> f64 {
        match self {
            Profile::Flat => f64::INFINITY,
            Profile::Random(road) => 1.0 / road.spec().band.high,
            Profile::Bump(bump) => 2.0 * bump.length,
            Profile::Ramp(ramp) => ramp.length,
            Profile::Harmonic { wavelength, .. } => *wavelength,
            Profile::Measured(m) => 2.0 * m.smallest_spacing(),
        }
    }

    /// The jets of both tracks at `x`.
    pub fn jets(&mut self, x: f64) -> [Jet; 2] {
        match self {
            Profile::Random(road) => road.jets(x),
            _ => [self.jet(0, x), self.jet(1, x)],
        }
    }

    pub fn jet(&mut self, track: usize, x: f64) -> Jet {
        match self {
            Profile::Flat => Jet::ZERO,
            Profile::Random(road) => road.jet(track, x),
            Profile::Bump(bump) => bump.jet(x),
            Profile::Ramp(ramp) => ramp.jet(track, x),
            Profile::Harmonic {
                amplitude,
                wavelength,
            } => {
                let k = 2.0 * PI / *wavelength;
                let (s, c) = (libm::sin(k * x), libm::cos(k * x));
                Jet([s, k * c, -k * k * s, -k * k * k * c]).scale(*amplitude)
            }
            Profile::Measured(m) => m.jet(track, x),
        }
    }
}

pub fn positive(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(format!("{name} must be positive and finite, got {v}"))
    }
}

pub fn finite(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(format!("{name} must be finite, got {v}"))
    }
}
