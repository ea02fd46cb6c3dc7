//! One analysis of one model on one road: what the CLI prints as a table and as JSON
//! (schema `ride-comfort-analysis/1`, documented in the README).

use std::fmt::Write as _;

use serde::Serialize;

use super::iso::weighting_name;
use super::model::{Calculated, Model};
use super::modes::{poles, undamped_modes, Mode, Pole};
use super::spectral::{rms, Hooks, RoadCase};
use super::sweep::{
    damper_parameters, damping_sweep, optimum_basis, optimum_scale, speed_sweep, Progress,
    SweepPoint,
};

pub const SCHEMA: &str = "ride-comfort-analysis/1";
/// Standard gravity, for r.m.s. accelerations in g.
const G: f64 = 9.80665;

#[derive(Clone, Debug, Serialize)]
pub struct Parameter {
    pub name: &'static str,
    pub unit: &'static str,
    pub value: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct OutputRms {
    pub name: &'static str,
    pub unit: &'static str,
    pub rms: f64,
    /// The ISO 2631-1 weighting of this output ("Wk", "Wd", "We"), if it is weighted.
    pub weighting: Option<&'static str>,
    /// ISO 2631-1 weighted r.m.s. a_w, √∫|W|²|H|²S dω (weighted outputs only).
    pub weighted_rms: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct RoadReport {
    /// ISO 8608 class letter, if the spectrum is a class.
    pub class: Option<String>,
    /// c [m²/(cycles/m)] and exponent of Eq. 26.1.
    pub coefficient: f64,
    pub exponent: f64,
    pub speed: f64,
    /// Spatial band [cycles/m] and the temporal band [rad/s] at this speed (Eq. 26.31).
    pub band: [f64; 2],
    pub omega_band: [f64; 2],
    /// Wheelbase of the rear-axle delay \[m\] (two-axle models).
    pub wheelbase: Option<f64>,
    /// Track \[m\] between the two wheel tracks (two-axle models).
    pub track: Option<f64>,
    /// The left/right coherence of the two tracks (two-axle models): "isotropic" (the CLI's
    /// default) or "given" (a library hook), else "independent" for the roll models' slope and
    /// "single track" for the half cars' heights.
    pub coherence: Option<&'static str>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Integration {
    pub relative_tolerance: f64,
    pub evaluations: usize,
    pub converged: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct DampingSweep {
    /// The damper parameters scaled together.
    pub parameters: Vec<&'static str>,
    pub points: Vec<SweepPoint>,
    /// The point at the optimum damping (Eq. 26.29 or 26.121), if the model defines one.
    pub optimum: Option<SweepPoint>,
    /// Which equation `optimum` is by, or why there is none (`sweep::optimum_basis`).
    pub optimum_basis: &'static str,
}

#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub schema: &'static str,
    pub model: &'static str,
    pub notes: Vec<String>,
    pub parameters: Vec<Parameter>,
    pub calculated: Vec<Calculated>,
    pub road: RoadReport,
    /// The road inputs (heights or slopes), front first.
    pub inputs: Vec<&'static str>,
    pub coordinates: Vec<String>,
    pub modes: Vec<Mode>,
    pub poles: Vec<Pole>,
    pub comfort_output: &'static str,
    pub road_holding_outputs: Vec<&'static str>,
    pub rms: Vec<OutputRms>,
    pub integration: Integration,
    pub speed_sweep: Option<Vec<SweepPoint>>,
    pub damping_sweep: Option<DampingSweep>,
    /// Complex responses at requested frequencies (`--response-at`).
    pub frequency_response: Option<Vec<ResponseAt>>,
}

/// One output's steady-state complex amplitude [re, im] per unit input.
#[derive(Clone, Debug, Serialize)]
pub struct OutputResponse {
    pub name: &'static str,
    pub unit: &'static str,
    /// Per unit harmonic input j alone (inputs order).
    pub per_input: Vec<[f64; 2]>,
    /// Per unit amplitude of the one road profile (front h, rear h e^{-iwl/V}).
    pub to_profile: [f64; 2],
}

#[derive(Clone, Debug, Serialize)]
pub struct ResponseAt {
    pub frequency_hz: f64,
    pub outputs: Vec<OutputResponse>,
}

/// Every output's response at each frequency \[Hz\].
pub fn responses_at(
    model: &Model,
    road: &RoadCase,
    frequencies: &[f64],
) -> Result<Vec<ResponseAt>, String> {
    let delay = road.delay(model);
    frequencies
        .iter()
        .map(|&f| {
            let h = super::response::harmonic(model, 2.0 * std::f64::consts::PI * f)?;
            let outputs = model
                .outputs
                .iter()
                .enumerate()
                .map(|(k, o)| {
                    let p = h.to_profile(k, &delay);
                    OutputResponse {
                        name: o.name,
                        unit: o.unit,
                        per_input: (0..h.outputs.ncols())
                            .map(|j| [h.outputs[(k, j)].re, h.outputs[(k, j)].im])
                            .collect(),
                        to_profile: [p.re, p.im],
                    }
                })
                .collect();
            Ok(ResponseAt {
                frequency_hz: f,
                outputs,
            })
        })
        .collect()
}

/// What to sweep, if anything.
pub struct Sweeps {
    pub speeds: Vec<f64>,
    pub damping_scales: Vec<f64>,
}

fn parameters(model: &Model) -> Vec<Parameter> {
    use crate::fmi2::description::Causality;
    model
        .description
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| Parameter {
            name: v.name,
            unit: v.unit,
            value: model.value(v.name).unwrap_or(f64::NAN),
        })
        .collect()
}

/// The whole analysis.
pub fn analyze(
    model: &Model,
    road: &RoadCase,
    class: Option<String>,
    hooks: &Hooks,
    tol: f64,
    sweeps: Option<&Sweeps>,
    progress: Progress,
) -> Result<Report, String> {
    let values = rms(model, road, hooks, tol)?;
    let rms_list = model
        .outputs
        .iter()
        .enumerate()
        .map(|(k, o)| OutputRms {
            name: o.name,
            unit: o.unit,
            rms: values.rms[k],
            weighting: values.weighting[k].map(weighting_name),
            weighted_rms: values.weighted[k],
        })
        .collect();
    let two_axles = model.road != super::model::RoadInputs::Height;
    let slopes = model.road == super::model::RoadInputs::AxleSlopes;
    let (w1, w2) = road.omega_band();
    let mut report = Report {
        schema: SCHEMA,
        model: model.id,
        notes: model.notes.clone(),
        parameters: parameters(model),
        calculated: model.calculated.clone(),
        road: RoadReport {
            class,
            coefficient: road.spectrum.coefficient,
            exponent: road.spectrum.exponent,
            speed: road.speed,
            band: [road.band.low, road.band.high],
            omega_band: [w1, w2],
            wheelbase: two_axles.then_some(road.wheelbase),
            track: two_axles.then_some(road.track),
            coherence: two_axles.then_some(match (hooks.coherence, slopes) {
                (Some(_), _) => "given",
                (None, true) => "independent",
                (None, false) => "single track",
            }),
        },
        inputs: model.inputs.clone(),
        coordinates: model.coordinates.clone(),
        modes: undamped_modes(&model.system)?,
        poles: poles(&model.system)?,
        comfort_output: model.comfort_output(),
        road_holding_outputs: model.road_holding_outputs(),
        rms: rms_list,
        integration: Integration {
            relative_tolerance: values.relative_tolerance,
            evaluations: values.evaluations,
            converged: values.converged,
        },
        speed_sweep: None,
        damping_sweep: None,
        frequency_response: None,
    };
    if let Some(s) = sweeps {
        report.speed_sweep = Some(speed_sweep(model, road, &s.speeds, hooks, tol, progress)?);
        let points = damping_sweep(model, road, &s.damping_scales, hooks, tol, progress)?;
        let optimum = match optimum_scale(model) {
            Some(scale) => damping_sweep(model, road, &[scale], hooks, tol, &mut |_, _| {})?.pop(),
            None => None,
        };
        report.damping_sweep = Some(DampingSweep {
            parameters: damper_parameters(model),
            points,
            optimum,
            optimum_basis: optimum_basis(model),
        });
    }
    Ok(report)
}

impl Report {
    /// Undamped modes and damped poles, each in its own list (heavy damping reorders them, so
    /// they are not paired).
    fn write_modes(&self, t: &mut String) {
        let _ = writeln!(
            t,
            "\n undamped natural frequencies [Hz] (det(K - w^2 M) = 0):"
        );
        let list: Vec<String> = self
            .modes
            .iter()
            .map(|m| format!("{:.3}", m.frequency_hz))
            .collect();
        let _ = writeln!(t, "  {}", list.join(", "));
        let _ = writeln!(
            t,
            "\n pole | |lambda|/2pi [Hz] | damped [Hz] | damping ratio"
        );
        for (i, p) in self.poles.iter().enumerate() {
            match (p.damping_ratio, p.time_constant) {
                (Some(zeta), _) => {
                    let _ = writeln!(
                        t,
                        " {:>4} | {:>17.3} | {:>11.3} | {:>13.3}",
                        i + 1,
                        p.natural_frequency_hz,
                        p.damped_frequency_hz,
                        zeta
                    );
                }
                (None, tau) => {
                    let tau = tau.unwrap_or(f64::NAN);
                    let _ = writeln!(t, " {:>4} | real pole, time constant {tau:.4} s", i + 1);
                }
            }
        }
    }

    /// a_rms and a_w of the comfort output, then the other weighted outputs (pitch, roll).
    fn write_comfort(&self, t: &mut String) {
        let in_g = |v: f64, unit: &str| {
            if unit == "m/s2" {
                format!(" = {:.3} g", v / G)
            } else {
                String::new()
            }
        };
        if let Some(o) = self.rms_of(self.comfort_output) {
            let g = in_g(o.rms, o.unit);
            let _ = writeln!(t, " a_rms ({}) | {:.4} {}{g}", o.name, o.rms, o.unit);
            if let (Some(w), Some(aw)) = (o.weighting, o.weighted_rms) {
                let g = in_g(aw, o.unit);
                let _ = writeln!(
                    t,
                    " a_w ({}, ISO 2631-1 {w}) | {aw:.4} {}{g}",
                    o.name, o.unit
                );
            }
        }
        for o in self.rms.iter().filter(|o| o.name != self.comfort_output) {
            if let (Some(w), Some(aw), true) = (o.weighting, o.weighted_rms, o.rms > 0.0) {
                let _ = writeln!(
                    t,
                    " {} r.m.s. | {:.4} {}, a_w ({w}) {aw:.4} {}",
                    o.name, o.rms, o.unit, o.unit
                );
            }
        }
    }

    pub fn rms_of(&self, name: &str) -> Option<&OutputRms> {
        self.rms.iter().find(|o| o.name == name)
    }

    /// The short table the CLI prints.
    pub fn table(&self) -> String {
        let mut t = String::new();
        let r = &self.road;
        let class = r.class.as_deref().unwrap_or("custom");
        let _ = writeln!(t, "{}: road class {class} (c = {:.3e} m^2/(cycles/m), n = {}), V = {} m/s = {:.1} km/h, band {}-{} cycles/m",
            self.model, r.coefficient, r.exponent, r.speed, r.speed * 3.6, r.band[0], r.band[1]);
        for note in &self.notes {
            let _ = writeln!(t, "note: {note}");
        }
        self.write_modes(&mut t);
        let _ = writeln!(t, "\n output | r.m.s.");
        self.write_comfort(&mut t);
        for name in &self.road_holding_outputs {
            if let Some(o) = self.rms_of(name) {
                let _ = writeln!(t, " {} r.m.s. | {:.4} {}", o.name, o.rms, o.unit);
            }
        }
        for name in [
            "suspension.deflection",
            "suspension.front.deflection",
            "suspension.rear.deflection",
        ] {
            if let Some(o) = self.rms_of(name) {
                let _ = writeln!(t, " {} r.m.s. | {:.3} mm", o.name, o.rms * 1e3);
            }
        }
        let olley: Vec<&Calculated> = self
            .calculated
            .iter()
            .filter(|c| c.name.starts_with("olley."))
            .collect();
        if !olley.is_empty() {
            let _ = writeln!(t, "\n Olley's criteria (section 26.5.3)");
            for c in olley {
                let value = if c.unit.is_empty() {
                    (if c.value != 0.0 { "yes" } else { "no" }).to_string()
                } else {
                    format!("{:.3}", c.value)
                };
                let _ = writeln!(t, " {} | {value}", c.name);
            }
        }
        for name in [
            "optimum_damping",
            "damping_to_optimum_ratio",
            "optimum_roll_damping",
            "roll_damping_to_optimum_ratio",
            "bounce_node_position",
            "pitch_node_position",
        ] {
            if let Some(c) = self.calculated.iter().find(|c| c.name == name) {
                let _ = writeln!(t, " {} | {:.4} {}", c.name, c.value, c.unit);
            }
        }
        let i = &self.integration;
        let _ = writeln!(t, "\n(r.m.s. integrals: adaptive Simpson in ln(omega), relative tolerance {:.0e}, {} evaluations{})",
            i.relative_tolerance, i.evaluations, if i.converged { "" } else { ", NOT converged" });
        t
    }
}
