//! Stepping the packaged FMUs through the `fmi` crate: the Example 26.2 bump against an
//! independent integration, exactness of one large step, and independence of instances.

mod common;

use common::*;
use fmi::fmi2::instance::Common;

/// Example 26.2 bump, Eqs. 26.19-26.21: h0 = 0.1 m, 0.3 m long, V = 30 m/s, from t = 0.
const H0: f64 = 0.1;
const LENGTH: f64 = 0.3;
const SPEED: f64 = 30.0;

fn bump(t: f64) -> (f64, f64) {
    bump_piece(t, (0.0..=LENGTH / SPEED).contains(&t))
}

/// The bump's formula (`on` = true) or the flat road, regardless of t: lets the reference keep
/// the kinks at t = 0 and t = x2/V on step boundaries.
fn bump_piece(t: f64, on: bool) -> (f64, f64) {
    if !on {
        return (0.0, 0.0);
    }
    let duration = LENGTH / SPEED;
    let phase = std::f64::consts::PI * t / duration;
    (
        H0 * phase.sin(),
        std::f64::consts::PI * SPEED * H0 / LENGTH * phase.cos(),
    )
}

/// Independent solution of Eq. 26.7 (m z'' + c z' + K z = c h' + K h) with the analytic bump:
/// classical RK4 with 100 substeps between samples (1-2 us), whose error (~(w dt)^4) is far
/// below the FMU's discretisation error of the road. The sample grid contains the kinks of the
/// road, and each sample interval uses one piece of it (RK4 across a kink is first order).
fn reference_1dof(samples: &[f64]) -> Vec<f64> {
    let (m, k, c) = (250.0, 25e3, 2150.0);
    let (mut z, mut v) = (0.0, 0.0);
    let mut out = vec![0.0];
    for pair in samples.windows(2) {
        let on = bump(0.5 * (pair[0] + pair[1])) != (0.0, 0.0);
        let f = |t: f64, z: f64, v: f64| {
            let (h, hd) = bump_piece(t, on);
            (v, (c * (hd - v) + k * (h - z)) / m)
        };
        let n = 100;
        let dt = (pair[1] - pair[0]) / n as f64;
        for i in 0..n {
            let t = pair[0] + i as f64 * dt;
            let (k1z, k1v) = f(t, z, v);
            let (k2z, k2v) = f(t + dt / 2.0, z + dt / 2.0 * k1z, v + dt / 2.0 * k1v);
            let (k3z, k3v) = f(t + dt / 2.0, z + dt / 2.0 * k2z, v + dt / 2.0 * k2v);
            let (k4z, k4v) = f(t + dt, z + dt * k3z, v + dt * k3v);
            z += dt / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
            v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        out.push(z);
    }
    out
}

/// QuarterCar1DOF over the bump with the road as chords between communication points.
fn fmu_1dof(dt: f64, t_end: f64) -> (Vec<f64>, Vec<f64>) {
    let import = import("QuarterCar1DOF");
    let mut instance = start(&import, "bump", &[]);
    let (h, hd, z) = (
        vr(&import, "road.h"),
        vr(&import, "road.h_dot"),
        vr(&import, "body.z"),
    );
    let steps = (t_end / dt).round() as usize;
    let (mut times, mut out) = (vec![0.0], vec![0.0]);
    for i in 0..steps {
        let (t0, t1) = (i as f64 * dt, (i + 1) as f64 * dt);
        let (h0, h1) = (bump(t0).0, bump(t1).0);
        instance.set_real(&[h, hd], &[h0, (h1 - h0) / dt]).unwrap();
        step(&instance, t0, dt);
        times.push(t1);
        out.push(get(&mut instance, &[z])[0]);
    }
    (times, out)
}

#[test]
fn example_26_2_bump_matches_an_independent_integration() {
    let t_end = 0.3;
    let mut errors = Vec::new();
    for dt in [2e-4, 1e-4] {
        let (times, z) = fmu_1dof(dt, t_end);
        let reference = reference_1dof(&times);
        let error = z
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let peak = z.iter().cloned().fold(0.0, f64::max);
        // Example 26.2: "maximum displacement of 6 mm (6% of the bump)"
        assert!((5.5e-3..6.5e-3).contains(&peak), "peak {peak}");
        errors.push(error);
    }
    // chord interpolation of the road: error O(dt^2) -> about 4x smaller at half the step
    assert!(errors[1] < 1e-6, "error {errors:?}");
    assert!(errors[0] / errors[1] > 3.0, "not second order: {errors:?}");
}

/// Names of the height-like inputs and their rate inputs (`x` and `x_dot`).
fn input_pairs(import: &fmi::fmi2::import::Fmi2Import) -> Vec<(u32, Option<u32>)> {
    let vars = &fmi::traits::FmiImport::model_description(import)
        .model_variables
        .variables;
    let inputs: Vec<_> = vars
        .iter()
        .filter(|v| v.causality == fmi::fmi2::schema::Causality::Input)
        .collect();
    inputs
        .iter()
        .filter(|v| !v.name.ends_with("_dot"))
        .map(|v| {
            let rate = inputs.iter().find(|r| r.name == format!("{}_dot", v.name));
            (v.value_reference, rate.map(|r| r.value_reference))
        })
        .collect()
}

fn outputs(import: &fmi::fmi2::import::Fmi2Import) -> Vec<u32> {
    fmi::traits::FmiImport::model_description(import)
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality == fmi::fmi2::schema::Causality::Output)
        .filter(|v| matches!(v.elem, fmi::fmi2::schema::ScalarVariableElement::Real(_)))
        .map(|v| v.value_reference)
        .collect()
}

/// Drives the first input with a ramp (rate 0.01 per second) for 1 s in `n` steps.
fn ramp_run(model: &str, n: usize) -> Vec<f64> {
    let import = import(model);
    let mut instance = start(&import, "ramp", &[]);
    let (value, rate) = input_pairs(&import)[0];
    let rate = rate.expect("a rate input");
    instance.set_real(&[value, rate], &[0.0, 0.01]).unwrap();
    let dt = 1.0 / n as f64;
    for i in 0..n {
        step(&instance, i as f64 * dt, dt);
    }
    get(&mut instance, &outputs(&import))
}

#[test]
fn one_large_step_equals_a_thousand_small_ones() {
    for model in all_models() {
        let one = ramp_run(model, 1);
        let many = ramp_run(model, 1000);
        let scale = many.iter().fold(1e-3, |m: f64, v| m.max(v.abs()));
        // exact stepping: round-off only; error-controlled integration: its tolerance
        let tolerance = if INTEGRATED.contains(&model) {
            1e-6
        } else {
            1e-10
        };
        for (a, b) in one.iter().zip(&many) {
            assert!((a - b).abs() <= tolerance * scale, "{model}: {a} vs {b}");
        }
    }
}

#[test]
fn instances_of_different_fmus_do_not_interfere() {
    let models = all_models();
    let alone: Vec<Vec<f64>> = models.iter().map(|m| ramp_run(m, 50)).collect();
    let imports: Vec<_> = models.iter().map(|m| import(m)).collect();
    let mut instances: Vec<_> = imports.iter().map(|i| start(i, "together", &[])).collect();
    for (import, instance) in imports.iter().zip(&mut instances) {
        let (value, rate) = input_pairs(import)[0];
        instance
            .set_real(&[value, rate.unwrap()], &[0.0, 0.01])
            .unwrap();
    }
    let dt = 1.0 / 50.0;
    for i in 0..50 {
        for instance in &instances {
            step(instance, i as f64 * dt, dt);
        }
    }
    for ((import, instance), expected) in imports.iter().zip(&mut instances).zip(&alone) {
        assert_eq!(&get(instance, &outputs(import)), expected);
        instance.terminate().unwrap();
    }
}
