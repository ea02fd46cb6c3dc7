//! The sweeps of Figs. 26.16 and 26.17: r.m.s. values versus speed, and the comfort/road-holding
//! trade-off while the suspension damping varies (the dampers scaled together), with the
//! optimum of Eq. 26.29 (the FMU's calculated `damping_to_optimum_ratio`) marked.

use super::model::Model;
use super::params::Setting;
use super::spectral::{rms, Hooks, RoadCase};
use crate::fmi2::description::Causality;

/// Comfort and road-holding r.m.s. at one point of a sweep.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SweepPoint {
    /// The swept quantity: speed [m/s] or damping scale \[1\].
    pub x: f64,
    /// r.m.s. of the comfort output.
    pub comfort_rms: f64,
    /// Its ISO 2631-1 weighted r.m.s. a_w (with a weighting hook).
    pub comfort_weighted_rms: Option<f64>,
    /// r.m.s. of each road-holding output.
    pub road_holding_rms: Vec<f64>,
}

/// Progress of a sweep: (points done, points in all).
pub type Progress<'a> = &'a mut dyn FnMut(usize, usize);

fn point(
    model: &Model,
    road: &RoadCase,
    hooks: &Hooks,
    x: f64,
    tol: f64,
) -> Result<SweepPoint, String> {
    let values = rms(model, road, hooks, tol)?;
    let at = |name: &str| model.output_index(name).map(|k| values.rms[k]);
    let comfort = model.output_index(model.comfort_output());
    Ok(SweepPoint {
        x,
        comfort_rms: at(model.comfort_output()).unwrap_or(f64::NAN),
        comfort_weighted_rms: comfort.and_then(|k| values.weighted[k]),
        road_holding_rms: model
            .road_holding_outputs()
            .iter()
            .filter_map(|n| at(n))
            .collect(),
    })
}

/// r.m.s. versus speed (Fig. 26.16b).
pub fn speed_sweep(
    model: &Model,
    road: &RoadCase,
    speeds: &[f64],
    hooks: &Hooks,
    tol: f64,
    progress: Progress,
) -> Result<Vec<SweepPoint>, String> {
    let mut out = Vec::with_capacity(speeds.len());
    for (i, &speed) in speeds.iter().enumerate() {
        let case = RoadCase { speed, ..*road };
        out.push(point(model, &case, hooks, speed, tol)?);
        progress(i + 1, speeds.len());
    }
    Ok(out)
}

/// The suspension dampers: parameters named `*damping_coefficient` or `*axle_damping`.
pub fn damper_parameters(model: &Model) -> Vec<&'static str> {
    model
        .description
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .filter(|v| v.name.ends_with("damping_coefficient") || v.name.ends_with("axle_damping"))
        .map(|v| v.name)
        .collect()
}

/// The model with every damper scaled by `scale` (checked as any setting).
pub fn with_damping_scale(model: &Model, scale: f64) -> Result<Model, String> {
    let mut settings = Vec::new();
    for name in damper_parameters(model) {
        let value = model.value(name).expect("a described parameter");
        settings.push(Setting {
            name: name.to_string(),
            value: value * scale,
        });
    }
    let description = model.description;
    let values = super::params::apply(description, &model.values, &settings)?;
    Model::from_values(description, values)
}

/// The damping scale of the optimum (Eq. 26.29, Eq. 26.121 for roll): 1 / (c / c_opt) from the
/// FMU's calculated ratio, else c_opt / c from its calculated `optimum_damping`.
pub fn optimum_scale(model: &Model) -> Option<f64> {
    let from_ratio = ["damping_to_optimum_ratio", "roll_damping_to_optimum_ratio"]
        .iter()
        .find_map(|n| model.calculated(n))
        .map(|r| 1.0 / r);
    let from_optimum = || {
        let c = model.value("damping_coefficient")?;
        Some(model.calculated("optimum_damping")? / c)
    };
    from_ratio
        .or_else(from_optimum)
        .filter(|s| *s > 0.0 && s.is_finite())
}

/// What the chapter defines the optimum damping by, for `optimum_scale`'s model: Eq. 26.29
/// for the quarter cars, Eq. 26.121 for the roll models; for the others it defines none (and
/// no comfort/road-holding compromise either: Remark 26.5 only says comfort wants less damping
/// and road holding more), so none is marked.
pub fn optimum_basis(model: &Model) -> &'static str {
    if optimum_scale(model).is_none() {
        NO_OPTIMUM
    } else if model.calculated("roll_damping_to_optimum_ratio").is_some() {
        "Eq. 26.121 (roll)"
    } else {
        "Eq. 26.29 (quarter car)"
    }
}

/// `optimum_basis` of a model without an optimum.
pub const NO_OPTIMUM: &str =
    "none: Eq. 26.29 applies only to the quarter car (Eq. 26.121 to the roll models)";

/// The trade-off of Fig. 26.17: comfort versus road-holding r.m.s. for each damping scale.
pub fn damping_sweep(
    model: &Model,
    road: &RoadCase,
    scales: &[f64],
    hooks: &Hooks,
    tol: f64,
    progress: Progress,
) -> Result<Vec<SweepPoint>, String> {
    let mut out = Vec::with_capacity(scales.len());
    for (i, &scale) in scales.iter().enumerate() {
        let scaled = with_damping_scale(model, scale)?;
        out.push(point(&scaled, road, hooks, scale, tol)?);
        progress(i + 1, scales.len());
    }
    Ok(out)
}

/// `count` values from `low` to `high`, evenly spaced in log (count ≥ 2).
pub fn log_space(low: f64, high: f64, count: usize) -> Vec<f64> {
    let (a, b) = (low.ln(), high.ln());
    (0..count)
        .map(|i| (a + (b - a) * i as f64 / (count - 1) as f64).exp())
        .collect()
}
