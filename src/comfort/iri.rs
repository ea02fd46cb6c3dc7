//! The International Roughness Index (section 26.4.3, Eq. 26.34 with |ż_s − ż_u|, errata) as
//! ASTM E1926 computes it from a longitudinal profile sampled at a spacing dx:
//!
//! - the golden car (K/m_s = 63.3 s⁻², P/m_s = 653 s⁻², m_u/m_s = 0.15, c/m_s = 6 s⁻¹) runs
//!   at the simulated speed V = 80 km/h whatever the vehicle's speed;
//! - the profile is smoothed by a moving average of base length 250 mm and converted to slope
//!   in one go: s_i = (h_{i+k} − h_i)/(k dx), k = max(1, round(0.25/dx));
//! - the car is driven by the slope (a linear system driven by the slope has the slopes of the
//!   elevation-driven states as states: Z₁ − Z₃ = (ż_s − ż_u)/V), initialised with the
//!   average slope of the first 11 m, Z = [s₁₁, 0, s₁₁, 0] with s₁₁ = (h(11 m) − h(0))/11;
//! - each sample interval (dt = dx/V) advances Z ← S Z + P s_i with the slope held over the
//!   interval, S = exp(A dt), P = ∫₀^dt exp(A u) du B: the exact (matrix exponential)
//!   discretisation; the index is the mean of |Z₁ − Z₃| over the steps, in m/km.
//!
//! [`IriMeter`] takes the samples one at a time (as a vehicle advances): it keeps the first
//! 11 m until it can initialise, then only the last k samples, and its whole state is a
//! `Vec<f64>`.

use nalgebra::{DMatrix, DVector};
use std::collections::VecDeque;

/// The golden car, per unit sprung mass (section 26.4.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoldenCar {
    /// K/m_s [s⁻²]
    pub suspension_stiffness: f64,
    /// P/m_s [s⁻²]
    pub tire_stiffness: f64,
    /// m_u/m_s
    pub mass_ratio: f64,
    /// c/m_s [s⁻¹]
    pub damping: f64,
}

/// The golden car of section 26.4.3 and ASTM E1926.
pub const GOLDEN_CAR: GoldenCar = GoldenCar {
    suspension_stiffness: 63.3,
    tire_stiffness: 653.0,
    mass_ratio: 0.15,
    damping: 6.0,
};

/// The simulated speed of the IRI [m/s] (80 km/h).
pub const IRI_SPEED: f64 = 80.0 / 3.6;

/// Base length of the moving average \[m\] (ASTM E1926).
pub const BASE_LENGTH: f64 = 0.25;

/// Length over which the initial slope is averaged \[m\] (ASTM E1926).
pub const INITIAL_LENGTH: f64 = 11.0;

impl GoldenCar {
    /// x' = A x + B u for x = [z_s, ż_s, z_u, ż_u] and road input u (Eq. 26.22 with c_p = 0).
    pub fn state_space(&self) -> (DMatrix<f64>, DVector<f64>) {
        let (k, p, mu, c) = (
            self.suspension_stiffness,
            self.tire_stiffness,
            self.mass_ratio,
            self.damping,
        );
        #[rustfmt::skip]
        let a = DMatrix::from_row_slice(4, 4, &[
            0.0, 1.0, 0.0, 0.0,
            -k, -c, k, c,
            0.0, 0.0, 0.0, 1.0,
            k / mu, c / mu, -(k + p) / mu, -c / mu,
        ]);
        let b = DVector::from_vec(vec![0.0, 0.0, 0.0, p / mu]);
        (a, b)
    }

    /// (S, P) for the input held over `dt`: exp([A B; 0 0] dt) = [S P; 0 1].
    pub fn discretise(&self, dt: f64) -> ([[f64; 4]; 4], [f64; 4]) {
        let (a, b) = self.state_space();
        let mut augmented = DMatrix::zeros(5, 5);
        augmented.view_mut((0, 0), (4, 4)).copy_from(&a);
        augmented.view_mut((0, 4), (4, 1)).copy_from(&b);
        let e = super::exact::exponential(&augmented, dt);
        let s = std::array::from_fn(|i| std::array::from_fn(|j| e[(i, j)]));
        (s, std::array::from_fn(|i| e[(i, 4)]))
    }
}

/// The IRI of a profile accumulated sample by sample (module documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct IriMeter {
    spacing: f64,
    base: usize,
    initial: usize,
    transition: [[f64; 4]; 4],
    input: [f64; 4],
    state: [f64; 4],
    /// Samples from index `first` on: before initialisation all of them, then the last `base`.
    samples: VecDeque<f64>,
    first: usize,
    /// Samples received.
    received: usize,
    /// Index i of the next slope s_i to apply (from 1; s_0 only defines the start).
    next_slope: usize,
    initialised: bool,
    /// Σ |Z₁ − Z₃| and the number of terms.
    sum: f64,
    steps: usize,
}

impl IriMeter {
    /// A meter for samples `spacing` \[m\] apart (at most 0.25 m, ASTM E1926's limit for the
    /// moving average; up to 11 m is accepted, the smoothing then being one sample).
    pub fn new(spacing: f64) -> Result<IriMeter, String> {
        if !(spacing.is_finite() && spacing > 0.0 && spacing <= INITIAL_LENGTH) {
            return Err(format!(
                "the profile spacing must be in (0, {INITIAL_LENGTH}] m, got {spacing}"
            ));
        }
        let (transition, input) = GOLDEN_CAR.discretise(spacing / IRI_SPEED);
        Ok(IriMeter {
            spacing,
            base: ((BASE_LENGTH / spacing).round() as usize).max(1),
            initial: (INITIAL_LENGTH / spacing).round() as usize,
            transition,
            input,
            state: [0.0; 4],
            samples: VecDeque::new(),
            first: 0,
            received: 0,
            next_slope: 1,
            initialised: false,
            sum: 0.0,
            steps: 0,
        })
    }

    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// The moving-average base in samples, k.
    pub fn base(&self) -> usize {
        self.base
    }

    /// The IRI so far [m/km]; 0 until the first step (11 m plus one base length of profile).
    pub fn iri(&self) -> f64 {
        if self.steps == 0 {
            0.0
        } else {
            1000.0 * self.sum / self.steps as f64
        }
    }

    /// Length of profile evaluated \[m\] (steps × dx).
    pub fn evaluated_length(&self) -> f64 {
        self.steps as f64 * self.spacing
    }

    fn sample(&self, i: usize) -> f64 {
        self.samples[i - self.first]
    }

    /// Adds the next profile sample h \[m\] (one spacing after the previous one).
    pub fn push(&mut self, h: f64) {
        self.samples.push_back(h);
        self.received += 1;
        if !self.initialised {
            if self.received <= self.initial.max(self.base) {
                return;
            }
            let s11 = (self.sample(self.initial) - self.sample(0)) / INITIAL_LENGTH;
            self.state = [s11, 0.0, s11, 0.0];
            self.initialised = true;
        }
        while self.next_slope + self.base < self.received {
            self.step();
        }
        // Keep s_i's samples h_i .. h_{i+k−1} for the next slope.
        while self.first < self.next_slope {
            self.samples.pop_front();
            self.first += 1;
        }
    }

    /// Applies slope s_i, i = `next_slope`.
    fn step(&mut self) {
        let i = self.next_slope;
        let slope =
            (self.sample(i + self.base) - self.sample(i)) / (self.base as f64 * self.spacing);
        let z = self.state;
        for (j, out) in self.state.iter_mut().enumerate() {
            let row = &self.transition[j];
            *out = row.iter().zip(&z).map(|(a, b)| a * b).sum::<f64>() + self.input[j] * slope;
        }
        self.sum += (self.state[0] - self.state[2]).abs();
        self.steps += 1;
        self.next_slope += 1;
    }

    /// The whole state as numbers (FMU state): counters, the car, the sums, the samples kept.
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(self.state_len());
        self.save_into(&mut v);
        v
    }

    /// How many numbers [`IriMeter::to_vec`] gives.
    pub fn state_len(&self) -> usize {
        11 + self.samples.len()
    }

    /// [`IriMeter::to_vec`] appended to `out` (no allocation once `out` has room).
    pub fn save_into(&self, out: &mut Vec<f64>) {
        out.extend([
            self.spacing,
            self.first as f64,
            self.received as f64,
            self.next_slope as f64,
            f64::from(u8::from(self.initialised)),
            self.sum,
            self.steps as f64,
        ]);
        out.extend(self.state);
        out.extend(self.samples.iter());
    }

    /// The inverse of [`IriMeter::to_vec`].
    pub fn from_slice(v: &[f64]) -> Result<IriMeter, String> {
        if v.len() < 11 {
            return Err("an IRI state has at least 11 numbers".into());
        }
        let count = |x: f64| -> Result<usize, String> {
            (x >= 0.0 && x.fract() == 0.0 && x < 1e15)
                .then_some(x as usize)
                .ok_or_else(|| format!("not a count: {x}"))
        };
        let mut meter = IriMeter::new(v[0])?;
        meter.first = count(v[1])?;
        meter.received = count(v[2])?;
        meter.next_slope = count(v[3])?;
        meter.initialised = v[4] != 0.0;
        meter.sum = v[5];
        meter.steps = count(v[6])?;
        meter.state = [v[7], v[8], v[9], v[10]];
        meter.samples = v[11..].iter().copied().collect();
        let consistent = meter.first + meter.samples.len() == meter.received
            && meter.first <= meter.next_slope
            && meter.next_slope <= meter.received.max(1)
            && (meter.initialised || (meter.first == 0 && meter.steps == 0));
        if !consistent {
            return Err("the IRI state's sample buffer does not match its counters".into());
        }
        Ok(meter)
    }
}

/// The IRI [m/km] of a whole profile sampled `spacing` \[m\] apart (ASTM E1926).
pub fn iri(profile: &[f64], spacing: f64) -> Result<f64, String> {
    let mut meter = IriMeter::new(spacing)?;
    profile.iter().for_each(|h| meter.push(*h));
    Ok(meter.iri())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flat but inclined road has IRI 0 (the initial slope is the road's; 1e-12: round-off).
    #[test]
    fn a_constant_slope_has_no_roughness() {
        let profile: Vec<f64> = (0..2000).map(|i| 0.5 + 0.03 * i as f64 * 0.05).collect();
        assert!(iri(&profile, 0.05).unwrap().abs() < 1e-12);
    }

    /// Fed in pieces with a save/restore in the middle, bit for bit the same as in one go.
    #[test]
    fn incremental_with_save_restore_equals_batch() {
        let profile: Vec<f64> = (0..3000).map(|i| (i as f64 * 0.37).sin() * 1e-3).collect();
        let batch = iri(&profile, 0.1).unwrap();
        let mut meter = IriMeter::new(0.1).unwrap();
        profile[..57].iter().for_each(|h| meter.push(*h));
        let mut meter = IriMeter::from_slice(&meter.to_vec()).unwrap();
        profile[57..1500].iter().for_each(|h| meter.push(*h));
        let mut meter = IriMeter::from_slice(&meter.to_vec()).unwrap();
        profile[1500..].iter().for_each(|h| meter.push(*h));
        assert_eq!(meter.iri().to_bits(), batch.to_bits());
        assert!(
            meter.to_vec().len() < 20,
            "bounded memory after initialisation"
        );
        assert!(IriMeter::new(0.0).is_err() && IriMeter::new(f64::NAN).is_err());
        assert!(IriMeter::from_slice(&[0.1; 5]).is_err());
        // Counters that do not match the buffer are refused (no out-of-range index later).
        let mut bad = meter.to_vec();
        bad[3] = bad[1] - 1.0;
        assert!(IriMeter::from_slice(&bad).is_err());
        let mut bad = meter.to_vec();
        bad[2] += 1.0;
        assert!(IriMeter::from_slice(&bad).is_err());
        let fresh = IriMeter::new(0.1).unwrap();
        assert_eq!(IriMeter::from_slice(&fresh.to_vec()).unwrap(), fresh);
    }
}
