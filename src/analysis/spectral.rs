//! Response PSDs on a road at speed V (Eq. 26.5) and r.m.s. values (Eqs. 26.6, 26.32, 26.33).
//!
//! S_r(ω) = |H(ω)|² S(ω) with S(ω) [m²/(rad/s)] the one-sided temporal PSD of the road
//! (`road::spectrum`, Eqs. 26.3, 26.30) and H the response to the one profile (front h, rear
//! h e^{−iωl/V}). r.m.s. = √∫ S_r dω over the spatial band [n₁, n₂] taken to time,
//! ω₁,₂ = 2π n₁,₂ V (Eq. 26.31), integrated by adaptive Simpson in ln ω with the resonances as
//! panel ends; each integral meets `relative_tolerance` by Richardson's error estimate.
//!
//! Hooks: the left/right coherence of the two wheel tracks and the ISO 2631-1 frequency
//! weighting of each output (`iso` has the ones the CLI uses). The roll models are driven by the
//! transverse slope α = (h_L − h_R)/t of two tracks t apart with equal PSDs S_L = S_R = S_h and
//! cross-spectrum S_LR = γ S_h (γ real for the isotropic road): S_α = (S_L + S_R − 2 Re S_LR)/t²
//! = 2 S_h (1 − γ)/t² (the PSD of a difference of two stationary processes; γ = 0 for
//! independent tracks, γ = 1 for a road without transverse slope). The half cars' axle input is
//! then the centreline (h_L + h_R)/2, with S = S_h (1 + γ)/2 by the same algebra. A weighted r.m.s. is
//! a_w = √∫ |W(ω/2π)|² |H(ω)|² S(ω) dω (ISO 2631-1 §6.1 in the frequency domain).

use std::f64::consts::PI;

use super::model::{Model, RoadInputs};
use super::modes::poles;
use super::response::{harmonic, AxleDelay};
use crate::comfort::Weighting;
use crate::road::{RoadSpectrum, SpatialBand};

/// The road and the speed.
#[derive(Clone, Copy, Debug)]
pub struct RoadCase {
    pub spectrum: RoadSpectrum,
    /// V [m/s]
    pub speed: f64,
    pub band: SpatialBand,
    /// l \[m\] for the rear-axle delay (ignored for a quarter car).
    pub wheelbase: f64,
    /// t \[m\]: track, for the slope seen by the roll models.
    pub track: f64,
}

/// The weighting of an output by its name (`iso::assigned_weighting`).
pub type WeightingOf = dyn Fn(&str) -> Option<Weighting>;

/// Optional refinements of the spectra (the hooks above); the default has none.
#[derive(Clone, Copy, Default)]
pub struct Hooks<'a> {
    /// γ(n) between the left and right tracks at spatial frequency n [cycles/m].
    pub coherence: Option<&'a dyn Fn(f64) -> f64>,
    /// The ISO 2631-1 weighting of the output called `name`, if it has one
    /// (`iso::assigned_weighting`).
    pub weighting: Option<&'a WeightingOf>,
}

impl RoadCase {
    pub fn validate(&self) -> Result<(), String> {
        self.spectrum.validate()?;
        self.band.validate()?;
        if !(self.speed.is_finite() && self.speed > 0.0) {
            return Err(format!("speed {} m/s must be positive", self.speed));
        }
        if !(self.track.is_finite() && self.track > 0.0) {
            return Err(format!("track {} m must be positive", self.track));
        }
        Ok(())
    }

    /// [ω₁, ω₂] [rad/s] (Eq. 26.31).
    pub fn omega_band(&self) -> (f64, f64) {
        self.band.circular_at(self.speed)
    }

    pub fn delay(&self, model: &Model) -> AxleDelay {
        match model.road {
            RoadInputs::Height => AxleDelay { delay: 0.0 },
            _ => AxleDelay::new(self.wheelbase, self.speed),
        }
    }

    /// One-sided PSD of the model's input profile [unit²/(rad/s)]: the height S_h (Eq. 26.30)
    /// under a quarter car; the transverse slope 2 S_h (1 − γ)/t² for the roll models (γ = 0
    /// without a coherence hook); for the half cars with a coherence hook the axle's centreline
    /// (h_L + h_R)/2, S_h (1 + γ)/2 (RoadProfile's `road.<axle>.h`), and without one a single
    /// track, S_h (the chapter's examples).
    pub fn input_psd(&self, model: &Model, omega: f64, hooks: &Hooks) -> f64 {
        let height = self.spectrum.temporal_psd_rad(omega, self.speed);
        let gamma = |f: &dyn Fn(f64) -> f64| f(omega / (2.0 * PI * self.speed));
        match (model.road, hooks.coherence) {
            (RoadInputs::AxleSlopes, c) => {
                2.0 * height * (1.0 - c.map_or(0.0, gamma)) / (self.track * self.track)
            }
            (RoadInputs::AxleHeights, Some(c)) => height * (1.0 + gamma(c)) / 2.0,
            _ => height,
        }
    }
}

/// The weighting of each output (None: unweighted or no weighting hook).
pub fn weightings(model: &Model, hooks: &Hooks) -> Vec<Option<Weighting>> {
    model
        .outputs
        .iter()
        .map(|o| hooks.weighting.and_then(|w| w(o.name)))
        .collect()
}

/// S_r(ω) of every output [unit²/(rad/s)] (Eq. 26.5).
pub fn response_psd(
    model: &Model,
    road: &RoadCase,
    omega: f64,
    hooks: &Hooks,
) -> Result<Vec<f64>, String> {
    let h = harmonic(model, omega)?;
    let s = road.input_psd(model, omega, hooks);
    Ok(h.all_to_profile(&road.delay(model))
        .iter()
        .map(|z| z.norm_sqr() * s)
        .collect())
}

/// r.m.s. values of every output on a road.
#[derive(Clone, Debug)]
pub struct RmsValues {
    /// Unweighted r.m.s. per output (model.outputs order).
    pub rms: Vec<f64>,
    /// The ISO 2631-1 weighting of each output (None: not weighted).
    pub weighting: Vec<Option<Weighting>>,
    /// Weighted r.m.s. a_w of each weighted output (None for the others).
    pub weighted: Vec<Option<f64>>,
    /// Estimated absolute error of each mean square (Richardson).
    pub mean_square_error: Vec<f64>,
    pub relative_tolerance: f64,
    pub evaluations: usize,
    /// Whether every panel met the tolerance within the refinement limit.
    pub converged: bool,
}

/// A pole whose damping ratio is at most this is undamped (round-off of the eigenvalues).
const UNDAMPED: f64 = 1e-10;

/// The default accuracy of the r.m.s. integrals: 1e-8 relative on each mean square.
pub const RELATIVE_TOLERANCE: f64 = 1e-8;

/// r.m.s. of every output over the band (Eqs. 26.6, 26.32, 26.33).
pub fn rms(
    model: &Model,
    road: &RoadCase,
    hooks: &Hooks,
    relative_tolerance: f64,
) -> Result<RmsValues, String> {
    road.validate()?;
    let n_out = model.outputs.len();
    let weighting = weightings(model, hooks);
    let weighted: Vec<(usize, Weighting)> = weighting
        .iter()
        .enumerate()
        .filter_map(|(k, w)| w.map(|w| (k, w)))
        .collect();
    // Integrand in u = ln ω: S_r(ω) ω, unweighted then weighted components (|W(f)|² S_r ω).
    let integrand = |u: f64| -> Result<Vec<f64>, String> {
        let omega = u.exp();
        let psd = response_psd(model, road, omega, hooks)?;
        let mut v: Vec<f64> = psd.iter().map(|s| s * omega).collect();
        for &(k, w) in &weighted {
            v.push(psd[k] * omega * w.magnitude(omega / (2.0 * PI)).powi(2));
        }
        Ok(v)
    };
    let (w1, w2) = road.omega_band();
    let mut breaks = vec![w1.ln(), w2.ln()];
    for p in poles(&model.system)? {
        let w = 2.0 * PI * p.damped_frequency_hz.max(p.natural_frequency_hz);
        if let Some(zeta) = p.damping_ratio.filter(|z| *z <= UNDAMPED) {
            if w > w1 && w < w2 {
                return Err(format!(
                    "the mode at {:.4} Hz has no damping (damping ratio {zeta:.1e}): its \
                     r.m.s. response to the road is unbounded",
                    p.damped_frequency_hz
                ));
            }
        }
        if w > w1 && w < w2 {
            breaks.push(w.ln());
        }
    }
    breaks.sort_by(f64::total_cmp);
    let result = integrate(&integrand, &breaks, relative_tolerance)?;
    let rms: Vec<f64> = result.values[..n_out].iter().map(|v| v.sqrt()).collect();
    let mut weighted_rms = vec![None; n_out];
    for (i, &(k, _)) in weighted.iter().enumerate() {
        weighted_rms[k] = Some(result.values[n_out + i].sqrt());
    }
    Ok(RmsValues {
        rms,
        weighting,
        weighted: weighted_rms,
        mean_square_error: result.errors[..n_out].to_vec(),
        relative_tolerance,
        evaluations: result.evaluations,
        converged: result.converged,
    })
}

struct Integral {
    values: Vec<f64>,
    errors: Vec<f64>,
    evaluations: usize,
    converged: bool,
}

type Integrand<'a> = dyn Fn(f64) -> Result<Vec<f64>, String> + 'a;

/// Panels per interval between break points before adaptation.
const START_PANELS: usize = 8;
const MAX_DEPTH: usize = 40;

/// ∫ f over [breaks[0], breaks[last]], every component to `rel` of its own magnitude.
fn integrate(f: &Integrand, breaks: &[f64], rel: f64) -> Result<Integral, String> {
    let mut panels = Vec::new();
    for w in breaks.windows(2) {
        let h = (w[1] - w[0]) / START_PANELS as f64;
        for i in 0..START_PANELS {
            panels.push((w[0] + h * i as f64, w[0] + h * (i + 1) as f64));
        }
    }
    let mut evaluations = 0;
    let mut eval = |u: f64| {
        evaluations += 1;
        f(u)
    };
    // A first Simpson pass gives each component's magnitude for its tolerance.
    let mut start = Vec::new();
    for &(a, b) in &panels {
        let (fa, fm, fb) = (eval(a)?, eval(0.5 * (a + b))?, eval(b)?);
        let s = simpson(&fa, &fm, &fb, b - a);
        start.push((a, b, fa, fm, fb, s));
    }
    let dim = start[0].5.len();
    let mut magnitude = vec![0.0; dim];
    for p in &start {
        magnitude
            .iter_mut()
            .zip(&p.5)
            .for_each(|(m, s)| *m += s.abs());
    }
    let total = breaks[breaks.len() - 1] - breaks[0];
    let tol: Vec<f64> = magnitude
        .iter()
        .map(|m| rel * m.max(f64::MIN_POSITIVE) / total)
        .collect();
    let mut acc = Accumulator {
        values: vec![0.0; dim],
        errors: vec![0.0; dim],
        converged: true,
    };
    for (a, b, fa, fm, fb, s) in start {
        refine(&mut eval, &tol, (a, b), [fa, fm, fb], s, 0, &mut acc)?;
    }
    Ok(Integral {
        values: acc.values,
        errors: acc.errors,
        evaluations,
        converged: acc.converged,
    })
}

struct Accumulator {
    values: Vec<f64>,
    errors: Vec<f64>,
    converged: bool,
}

fn simpson(fa: &[f64], fm: &[f64], fb: &[f64], h: f64) -> Vec<f64> {
    (0..fa.len())
        .map(|k| h / 6.0 * (fa[k] + 4.0 * fm[k] + fb[k]))
        .collect()
}

/// Adaptive Simpson on one panel; `tol` per unit length of u.
fn refine(
    eval: &mut impl FnMut(f64) -> Result<Vec<f64>, String>,
    tol: &[f64],
    (a, b): (f64, f64),
    [fa, fm, fb]: [Vec<f64>; 3],
    whole: Vec<f64>,
    depth: usize,
    acc: &mut Accumulator,
) -> Result<(), String> {
    let m = 0.5 * (a + b);
    let (fl, fr) = (eval(0.5 * (a + m))?, eval(0.5 * (m + b))?);
    let left = simpson(&fa, &fl, &fm, m - a);
    let right = simpson(&fm, &fr, &fb, b - m);
    let diff: Vec<f64> = (0..whole.len())
        .map(|k| left[k] + right[k] - whole[k])
        .collect();
    let ok = diff
        .iter()
        .zip(tol)
        .all(|(d, t)| d.abs() / 15.0 <= t * (b - a));
    if ok || depth >= MAX_DEPTH {
        acc.converged &= ok;
        for k in 0..whole.len() {
            acc.values[k] += left[k] + right[k] + diff[k] / 15.0;
            acc.errors[k] += diff[k].abs() / 15.0;
        }
        return Ok(());
    }
    refine(
        eval,
        tol,
        (a, m),
        [fa, fl, fm.clone()],
        left,
        depth + 1,
        acc,
    )?;
    refine(eval, tol, (m, b), [fm, fr, fb], right, depth + 1, acc)
}
