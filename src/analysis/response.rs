//! Frequency responses of every output to each road input, computed directly from the
//! second-order form: (K + iωC − ω²M) Q = F_h + iω F_ḣ for a unit harmonic input, then
//! y = a·Q + iω b·Q − ω² c·Q + d + iω e for the observation y = a·q + b·q' + c·q'' + d·h + e·h'.
//! (No M⁻¹ is needed, so a coordinate without inertia, Eq. 26.128, is handled as well.)
//!
//! The road seen by the axles of a car at speed V: the front input h, the rear input
//! h·e^{−iωl/V} (Eq. 26.95; errata for the sign of Eq. 26.96).

use nalgebra::{DMatrix, DVector};

use super::model::{Model, RoadInputs};

pub type Complex = nalgebra::Complex<f64>;

/// Steady-state complex amplitudes for one frequency: `outputs[(k, j)]` is output k per unit
/// harmonic input j (all other inputs zero).
pub struct Harmonic {
    pub omega: f64,
    /// Coordinates per unit input (n × m).
    pub coordinates: DMatrix<Complex>,
    /// Outputs per unit input (outputs × m).
    pub outputs: DMatrix<Complex>,
}

fn c(x: f64) -> Complex {
    Complex::new(x, 0.0)
}

/// (K + iωC − ω²M)⁻¹ (F_h + iωF_ḣ) and every output, at circular frequency `omega` [rad/s].
pub fn harmonic(model: &Model, omega: f64) -> Result<Harmonic, String> {
    let s = &model.system;
    let (n, m) = (s.dofs(), s.inputs());
    let iw = Complex::new(0.0, omega);
    let w2 = omega * omega;
    let dynamic = DMatrix::from_fn(n, n, |r, k| {
        c(s.stiffness[(r, k)] - w2 * s.mass[(r, k)]) + iw * s.damping[(r, k)]
    });
    let force = DMatrix::from_fn(n, m, |r, j| {
        c(s.input_stiffness[(r, j)]) + iw * s.input_damping[(r, j)]
    });
    let coordinates = dynamic.lu().solve(&force).ok_or_else(|| {
        format!(
            "the undamped system resonates at {:.6} rad/s: no steady state",
            omega
        )
    })?;
    let dense: Vec<_> = model
        .outputs
        .iter()
        .map(|o| o.observation.dense())
        .collect();
    let outputs = DMatrix::from_fn(model.outputs.len(), m, |k, j| {
        let o = &dense[k];
        let q = coordinates.column(j);
        let dot = |a: &DVector<f64>| -> Complex { (0..n).map(|i| q[i] * a[i]).sum() };
        dot(&o.q) + iw * dot(&o.qdot) - dot(&o.qddot) * w2 + o.h[j] + iw * o.hdot[j]
    });
    Ok(Harmonic {
        omega,
        coordinates,
        outputs,
    })
}

/// Where the road inputs of a car come from: one profile, met by the rear axle `delay` later.
#[derive(Clone, Copy, Debug)]
pub struct AxleDelay {
    /// τ = l/V \[s\] (Eq. 26.95); 0 for a quarter car.
    pub delay: f64,
}

impl AxleDelay {
    /// τ = l/V for the model's wheelbase `wheelbase` at speed `speed`.
    pub fn new(wheelbase: f64, speed: f64) -> Self {
        AxleDelay {
            delay: wheelbase / speed,
        }
    }

    /// Factor of input j for the common profile: 1 at the front, e^{−iωτ} at the rear.
    pub fn weights(&self, inputs: usize, omega: f64) -> Vec<Complex> {
        (0..inputs)
            .map(|j| {
                if j == 0 {
                    c(1.0)
                } else {
                    Complex::from_polar(1.0, -omega * self.delay)
                }
            })
            .collect()
    }
}

impl Harmonic {
    /// Output k per unit amplitude of the one road profile (front h, rear h e^{−iωτ}).
    pub fn to_profile(&self, k: usize, delay: &AxleDelay) -> Complex {
        let w = delay.weights(self.outputs.ncols(), self.omega);
        (0..w.len()).map(|j| self.outputs[(k, j)] * w[j]).sum()
    }

    /// Every output per unit amplitude of the profile.
    pub fn all_to_profile(&self, delay: &AxleDelay) -> Vec<Complex> {
        (0..self.outputs.nrows())
            .map(|k| self.to_profile(k, delay))
            .collect()
    }
}

/// The wheelbase \[m\] for the delay: the half cars' calculated `wheelbase`; for the roll
/// models (no wheelbase variable) `fallback`; 0 for a quarter car.
pub fn wheelbase(model: &Model, fallback: f64) -> f64 {
    match model.road {
        RoadInputs::Height => 0.0,
        _ => model.calculated("wheelbase").unwrap_or(fallback),
    }
}
