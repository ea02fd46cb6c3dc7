//! RoadProfile's IRI outputs (issue 10): the International Roughness Index of the profile
//! produced so far under the first axle's two wheels, by the golden car of section 26.4.3 at
//! 80 km/h on the profile in distance, whatever the vehicle's speed (ASTM E1926 as
//! `comfort::iri::IriMeter` computes it), in m/km.
//!
//! The profile is sampled every `spacing` metres from the start distance, x_i = x₀ + i·dx (no
//! accumulated rounding), as the vehicle passes each sample; the meters' state is part of the
//! FMU state.

use crate::comfort::iri::IriMeter;
use crate::road::Profile;

/// Most profile samples one step may add (10 km of road at the default 50 mm).
pub const MAX_SAMPLES: f64 = 2e5;

/// The two meters and the index of the next sample.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadIri {
    start: f64,
    spacing: f64,
    next: u64,
    meters: [IriMeter; 2],
}

impl RoadIri {
    pub fn new(start: f64, spacing: f64) -> Result<RoadIri, String> {
        let meter = IriMeter::new(spacing).map_err(|e| format!("iri.sample_spacing: {e}"))?;
        Ok(RoadIri {
            start,
            spacing,
            next: 0,
            meters: [meter.clone(), meter],
        })
    }

    /// Feeds every sample up to `distance` (the first axle's) from `profile`; refuses to take
    /// more than `MAX_SAMPLES` at once (a non-finite or absurdly long step).
    pub fn advance(&mut self, profile: &mut Profile, distance: f64) -> Result<(), String> {
        let pending = (distance - self.start) / self.spacing - self.next as f64;
        if pending.is_nan() || pending >= MAX_SAMPLES {
            return Err(format!(
                "the step reaches {distance} m: more than {MAX_SAMPLES} IRI samples of {} m at once; take a shorter communication step",
                self.spacing
            ));
        }
        loop {
            let x = self.start + self.next as f64 * self.spacing;
            if x > distance {
                return Ok(());
            }
            let [left, right] = profile.jets(x);
            self.meters[0].push(left.value());
            self.meters[1].push(right.value());
            self.next += 1;
        }
    }

    /// IRI so far on track 0 (left) or 1 (right) \[m/km\].
    pub fn iri(&self, track: usize) -> f64 {
        self.meters[track].iri()
    }

    /// The state as numbers: the next index, the length of the left meter's state, then both.
    pub fn save_into(&self, out: &mut Vec<f64>) {
        out.push(self.next as f64);
        out.push(self.meters[0].state_len() as f64);
        self.meters[0].save_into(out);
        self.meters[1].save_into(out);
    }

    /// The inverse of [`RoadIri::save_into`].
    pub fn restore(&mut self, state: &[f64]) -> Result<(), String> {
        let bad = || format!("not an IRI state: {} numbers", state.len());
        let [next, len, rest @ ..] = state else {
            return Err(bad());
        };
        let (next, len) = (*next, *len);
        let whole = |v: f64| v.is_finite() && v >= 0.0 && v.fract() == 0.0;
        if !(whole(next) && whole(len)) || len as usize > rest.len() {
            return Err(bad());
        }
        let (left, right) = rest.split_at(len as usize);
        let meters = [IriMeter::from_slice(left)?, IriMeter::from_slice(right)?];
        if meters.iter().any(|m| m.spacing() != self.spacing) {
            return Err("the IRI state was saved with another sample spacing".into());
        }
        self.meters = meters;
        self.next = next as u64;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{ClassLevel, RandomRoad, RandomRoadSpec, RoadClass, SpatialBand};
    use nalgebra::Complex;
    use std::f64::consts::PI;

    const V: f64 = 80.0 / 3.6;
    const GOLDEN: (f64, f64, f64, f64) = (63.3, 653.0, 0.15, 6.0); // K, P, mu, c per unit m_s

    /// IRI [m/km] of the first `length` metres of `profile`, left track, sampled at `dx`.
    fn meter_iri(profile: &mut Profile, length: f64, dx: f64) -> f64 {
        let mut iri = RoadIri::new(0.0, dx).unwrap();
        iri.advance(profile, length).unwrap();
        iri.iri(0)
    }

    /// (z_s − z_u) of the golden car per unit road input at ω (Eq. 26.22, per unit sprung
    /// mass): (−ω² + icω + K) z_s = (icω + K) z_u, (−μω² + icω + K + P) z_u − (icω + K) z_s = P u.
    fn relative_displacement(omega: f64) -> Complex<f64> {
        let (k, p, mu, c) = GOLDEN;
        let coupling = Complex::new(k, c * omega);
        let body = Complex::new(k - omega * omega, c * omega);
        let wheel = Complex::new(k + p - mu * omega * omega, c * omega);
        let zu = Complex::new(p, 0.0) / (wheel - coupling * coupling / body);
        coupling / body * zu - zu
    }

    /// A sine h = A sin(2πx/λ): the moving average over B = 0.25 m turns it into the slope of
    /// amplitude A|e^{iνB} − 1|/B (ν = 2π/λ), which the car turns into (ż_s − ż_u)/V of
    /// amplitude |G(νV)| times that; the mean of |R sin| is 2R/π. Within 0.5 % on 4 km at
    /// 50 mm (wavelengths on both sides of the golden car's 1.4 and 11 Hz modes at 80 km/h,
    /// incommensurate with the spacing so that the sampling of |·| does not bias the mean).
    #[test]
    fn harmonic_profile_matches_the_closed_form() {
        let (amplitude, dx, base) = (0.005, 0.05, 0.25);
        for wavelength in [1.37, 2.53, 8.11, 20.3] {
            let mut profile = Profile::Harmonic {
                amplitude,
                wavelength,
            };
            let value = meter_iri(&mut profile, 4000.0, dx);
            let nu = 2.0 * PI / wavelength;
            let slope = amplitude * (Complex::from_polar(1.0, nu * base) - 1.0).norm() / base;
            let exact = 1000.0 * 2.0 / PI * relative_displacement(nu * V).norm() * slope;
            let err = (value - exact).abs() / exact;
            eprintln!("harmonic λ = {wavelength} m: IRI {value:.4} m/km, closed form {exact:.4}");
            assert!(
                err < 5e-3,
                "λ = {wavelength} m: {value} vs {exact} m/km ({err:e})"
            );
        }
    }

    fn class_road(class: RoadClass, seed: u64) -> Profile {
        Profile::Random(Box::new(
            RandomRoad::new(RandomRoadSpec {
                spectrum: class.spectrum(ClassLevel::Mean).unwrap(),
                band: SpatialBand::default(),
                seed,
                track_width: 1.5,
            })
            .unwrap(),
        ))
    }

    /// ASTM E1926 written out again: samples every dx, slope of the 250 mm moving average
    /// s_i = (h_{i+k} − h_i)/(k dx), the golden car driven by the slope held over each sample
    /// interval, integrated by classical RK4 (10 steps per interval; ω_max dt = 0.016), started
    /// at Z = [s₁₁, 0, s₁₁, 0] with the 11 m slope, IRI = 1000·mean |Z₁ − Z₃|.
    fn direct_astm(profile: &mut Profile, length: f64, dx: f64) -> f64 {
        let n = (length / dx).round() as usize;
        let h: Vec<f64> = (0..=n)
            .map(|i| profile.jet(0, i as f64 * dx).value())
            .collect();
        let k = (0.25 / dx).round() as usize;
        let first = (11.0 / dx).round() as usize;
        let s11 = (h[first] - h[0]) / 11.0;
        let (kk, p, mu, c) = GOLDEN;
        let f = |z: [f64; 4], s: f64| {
            [
                z[1],
                -kk * z[0] - c * z[1] + kk * z[2] + c * z[3],
                z[3],
                (kk * z[0] + c * z[1] - (kk + p) * z[2] - c * z[3] + p * s) / mu,
            ]
        };
        let add = |a: [f64; 4], b: [f64; 4], t: f64| std::array::from_fn(|j| a[j] + t * b[j]);
        let mut z = [s11, 0.0, s11, 0.0];
        let dt = dx / V / 10.0;
        let (mut sum, mut count) = (0.0, 0);
        for i in 1..(n - k) {
            let s = (h[i + k] - h[i]) / (k as f64 * dx);
            for _ in 0..10 {
                let k1 = f(z, s);
                let k2 = f(add(z, k1, dt / 2.0), s);
                let k3 = f(add(z, k2, dt / 2.0), s);
                let k4 = f(add(z, k3, dt), s);
                z = std::array::from_fn(|j| {
                    z[j] + dt / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j])
                });
            }
            sum += (z[0] - z[2]).abs();
            count += 1;
        }
        1000.0 * sum / count as f64
    }

    /// A class C random road (this crate's generator) over 2 km at 50 mm: the meter against
    /// the direct evaluation within 1 % (they differ by the discretisation, exact against RK4,
    /// to ~1e-9, and by one sample at the ends).
    #[test]
    fn random_profile_matches_a_direct_evaluation() {
        let dx = 0.05;
        let value = meter_iri(&mut class_road(RoadClass::C, 5), 2000.0, dx);
        let direct = direct_astm(&mut class_road(RoadClass::C, 5), 2000.0, dx);
        let err = (value - direct).abs() / direct;
        eprintln!("class C: IRI {value:.4} m/km, direct ASTM {direct:.4}");
        assert!(err < 1e-2, "{value} vs {direct} m/km ({err:e})");
    }

    /// ISO classes A-D (geometric mean of Table 26.1) on 1 km: each doubles the one before (the
    /// same seed scales every amplitude by exactly 2 and the algorithm is positively
    /// homogeneous: to 1e-9) and they fall in the World Bank scale's usual ranges as quoted in
    /// tests/comfort_iri.rs: A in [1, 3.5], B in [2, 6], C in [4, 11], D in [8, 20] m/km.
    #[test]
    fn iso_classes_have_their_usual_roughness() {
        let ranges = [(1.0, 3.5), (2.0, 6.0), (4.0, 11.0), (8.0, 20.0)];
        let mut previous: Option<f64> = None;
        for (class, (low, high)) in RoadClass::ALL.iter().zip(ranges) {
            let value = meter_iri(&mut class_road(*class, 2), 1000.0, 0.05);
            eprintln!("class {class:?}: IRI {value:.3} m/km");
            assert!(value > low && value < high, "{class:?}: IRI {value} m/km");
            if let Some(p) = previous {
                assert!(
                    (value / p - 2.0).abs() < 1e-9,
                    "{class:?}: {value} after {p}"
                );
            }
            previous = Some(value);
        }
    }

    /// Fed in two pieces with a save and restore between, bit for bit one go.
    #[test]
    fn state_round_trip() {
        let mut road = class_road(RoadClass::B, 9);
        let mut one = RoadIri::new(3.0, 0.05).unwrap();
        one.advance(&mut road, 400.0).unwrap();
        let mut first = RoadIri::new(3.0, 0.05).unwrap();
        first.advance(&mut road, 123.4).unwrap();
        let mut saved = Vec::new();
        first.save_into(&mut saved);
        let mut second = RoadIri::new(3.0, 0.05).unwrap();
        second.restore(&saved).unwrap();
        second.advance(&mut road, 400.0).unwrap();
        assert_eq!(one, second);
        let e = second.advance(&mut road, f64::INFINITY).unwrap_err();
        assert!(e.contains("shorter communication step"), "{e}");
        assert!(second.advance(&mut road, 1e9).is_err());
        assert_eq!(one, second, "a refused advance changes nothing");
        assert!(second.restore(&saved[..5]).is_err());
        assert!(RoadIri::new(0.0, 0.0).is_err());
    }
}
