//! The analysis library against independent paths: the direct second-order frequency response
//! against the state-space one of `linear::OutputRow` for every model, the massless-axle
//! (Eq. 26.128) treatment against the limit of a tiny inertia, the hooks and the damping scale.

use std::f64::consts::PI;

mod common;

use common::analysis::{class_c, model};

use ride_comfort::analysis::modes::poles;
use ride_comfort::analysis::response::harmonic;
use ride_comfort::analysis::sweep::{
    damping_sweep, log_space, optimum_scale, with_damping_scale, SweepPoint,
};
use ride_comfort::analysis::{model_ids, rms, Hooks, Model, RoadCase, RELATIVE_TOLERANCE};
use ride_comfort::linear::OutputRow;

/// The track [m] of the road cases (RoadProfile's default).
const TRACK: f64 = 1.48;

/// Every packaged vehicle can be analysed (the list comes from the generated descriptions).
#[test]
fn every_vehicle_is_analysed() {
    let vehicles: Vec<&str> = ride_comfort::generated::ALL
        .iter()
        .map(|d| d.model_identifier)
        .filter(|id| *id != "RoadProfile")
        .collect();
    assert_eq!(model_ids(), vehicles);
    assert_eq!(vehicles.len(), 9);
}

/// Roll3DOF with positive unsprung inertias (its linear, exactly stepped form).
fn roll3_with_inertia(j: f64) -> Model {
    model(
        "Roll3DOF",
        &[
            ("front.unsprung_roll_inertia", j),
            ("rear.unsprung_roll_inertia", j),
        ],
    )
}

fn every_model() -> Vec<Model> {
    let mut all: Vec<Model> = model_ids()
        .iter()
        .filter(|id| **id != "Roll3DOF")
        .map(|id| model(id, &[]))
        .collect();
    all.push(roll3_with_inertia(8.0));
    all
}

/// For every model with a positive definite mass matrix, every output and input, at
/// frequencies from 0.05 to 200 Hz: (K + iωC − ω²M)⁻¹ and the observation equal
/// C_x (iω − A)⁻¹ B + D_h + iω D_r of the FMU's first-order form. Tolerance: round-off of two
/// LU solves of systems with condition numbers up to ~1e8 (tire modes), 1e-8 relative to the
/// largest response of that output over the frequencies.
#[test]
fn direct_response_equals_state_space_response() {
    for m in every_model() {
        let space = m.system.state_space();
        for k in 0..m.outputs.len() {
            let row = OutputRow::new(&m.system, &space, &m.outputs[k].observation);
            let mut pairs = Vec::new();
            for f in [0.05, 0.7, 1.3, 4.0, 11.0, 35.0, 88.0, 200.0] {
                let w = 2.0 * PI * f;
                let h = harmonic(&m, w).unwrap();
                for j in 0..m.system.inputs() {
                    pairs.push((h.outputs[(k, j)], row.frequency_response(&space, j, w)));
                }
            }
            let scale = pairs.iter().map(|p| p.1.norm()).fold(0.0, f64::max);
            for (direct, state_space) in pairs {
                assert!(
                    (direct - state_space).norm() <= 1e-8 * scale.max(1e-300),
                    "{} {}: {direct} vs {state_space}",
                    m.id,
                    m.outputs[k].name
                );
            }
        }
    }
}

/// Roll3DOF with massless axles (the default, Eq. 26.128) is the limit J_xi → 0 of the
/// model with inertia: responses agree to O(J ω²/χ) and the slow poles to O(J).
#[test]
fn massless_axles_are_the_limit_of_a_tiny_inertia() {
    let massless = model("Roll3DOF", &[]);
    let tiny = roll3_with_inertia(1e-6);
    assert!(massless.notes.iter().any(|n| n.contains("Eq. 26.128")));
    for f in [0.3, 1.0, 3.0, 10.0] {
        let (a, b) = (
            harmonic(&massless, 2.0 * PI * f).unwrap(),
            harmonic(&tiny, 2.0 * PI * f).unwrap(),
        );
        for k in 0..massless.outputs.len() {
            let name = massless.outputs[k].name;
            let Some(kt) = tiny.output_index(name) else {
                continue;
            };
            for j in 0..2 {
                let (x, y) = (a.outputs[(k, j)], b.outputs[(kt, j)]);
                assert!(
                    (x - y).norm() <= 1e-5 * x.norm().max(1e-9),
                    "{name} at {f} Hz: {x} vs {y}"
                );
            }
        }
    }
    let (p0, p1) = (
        poles(&massless.system).unwrap(),
        poles(&tiny.system).unwrap(),
    );
    // The massless model has 2 + 1 + 1 poles; the tiny-inertia one adds two fast ones.
    assert_eq!(p0.len(), 3);
    for (x, y) in p0.iter().zip(&p1) {
        let rel = (x.natural_frequency_hz - y.natural_frequency_hz).abs() / x.natural_frequency_hz;
        assert!(rel < 1e-5, "{x:?} vs {y:?}");
    }
}

/// The weighting hook weights exactly the outputs it names (every other output has no a_w) and
/// leaves the unweighted values as they are; the coherence hook scales the slope PSD of the roll
/// models by (1 − γ).
#[test]
fn hooks() {
    use ride_comfort::analysis::iso::assigned_weighting;
    let m = model("HalfCarPitch4DOF", &[]);
    let case = class_c(&m, 25.0, TRACK);
    let hooks = Hooks {
        weighting: Some(&assigned_weighting),
        ..Hooks::default()
    };
    let values = rms(&m, &case, &hooks, RELATIVE_TOLERANCE).unwrap();
    for (k, o) in m.outputs.iter().enumerate() {
        let expected = assigned_weighting(o.name);
        assert_eq!(values.weighting[k], expected, "{}", o.name);
        assert_eq!(
            values.weighted[k].is_some(),
            expected.is_some(),
            "{}",
            o.name
        );
    }
    let unweighted = rms(&m, &case, &Hooks::default(), RELATIVE_TOLERANCE).unwrap();
    assert!(unweighted.weighted.iter().all(Option::is_none));
    // The same unweighted values (the extra weighted components refine the panels differently).
    // (Outputs of the nonlinear variant only, e.g. the stop forces, are 0 in both.)
    for (a, b) in unweighted.rms.iter().zip(&values.rms) {
        assert!(
            a == b || (a / b - 1.0).abs() < RELATIVE_TOLERANCE,
            "{a} vs {b}"
        );
    }
    let roll = model("Roll1DOF", &[]);
    let case = class_c(&roll, 25.0, TRACK);
    let half = |_n: f64| 0.5;
    let with = rms(
        &roll,
        &case,
        &Hooks {
            coherence: Some(&half),
            ..Hooks::default()
        },
        RELATIVE_TOLERANCE,
    )
    .unwrap();
    let without = rms(&roll, &case, &Hooks::default(), RELATIVE_TOLERANCE).unwrap();
    for k in 0..roll.outputs.len() {
        if without.rms[k] == 0.0 {
            continue; // passenger.vertical_acceleration: no first-order response at offset 0
        }
        let ratio = with.rms[k] / without.rms[k];
        assert!(
            (ratio - 0.5f64.sqrt()).abs() < 1e-6,
            "{}",
            roll.outputs[k].name
        );
    }
}

/// The r.m.s. integral meets its tolerance: the estimated error is below it and a 100 times
/// tighter tolerance changes the mean squares by less than it.
#[test]
fn integration_accuracy() {
    for m in every_model() {
        let case = class_c(&m, 30.0, TRACK);
        let a = rms(&m, &case, &Hooks::default(), RELATIVE_TOLERANCE).unwrap();
        let b = rms(&m, &case, &Hooks::default(), RELATIVE_TOLERANCE / 100.0).unwrap();
        assert!(a.converged && b.converged, "{}", m.id);
        for k in 0..m.outputs.len() {
            let (x, y) = (a.rms[k].powi(2), b.rms[k].powi(2));
            assert!(
                (x - y).abs() <= RELATIVE_TOLERANCE * y.max(1e-300),
                "{} {}",
                m.id,
                m.outputs[k].name
            );
            assert!(a.mean_square_error[k] <= RELATIVE_TOLERANCE * x.max(1e-300));
        }
    }
}

/// Scaling the dampers to the optimum gives the FMU's own c/c_opt = 1 (Eqs. 26.12, 26.29,
/// 26.121); where it lies against the comfort and road-holding minima (Remark 26.5) is
/// comfort_minimum_lies_below_the_optimum_damping.
#[test]
fn optimum_damping_scale() {
    for id in [
        "QuarterCar1DOF",
        "QuarterCar2DOF",
        "QuarterCar3DOF",
        "Roll1DOF",
    ] {
        let m = model(id, &[]);
        let s = optimum_scale(&m).unwrap();
        let at = with_damping_scale(&m, s).unwrap();
        let ratio = at
            .calculated("damping_to_optimum_ratio")
            .or_else(|| at.calculated("roll_damping_to_optimum_ratio"))
            .unwrap_or_else(|| {
                at.value("damping_coefficient").unwrap() / at.calculated("optimum_damping").unwrap()
            });
        assert!((ratio - 1.0).abs() < 1e-12, "{id}: {ratio}");
    }
    assert!(with_damping_scale(&model("QuarterCar2DOF", &[]), -1.0)
        .unwrap_err()
        .contains("damping_coefficient"));
}

/// The damping scales of the least comfort and the least (first) road-holding r.m.s. over a
/// log sweep of 121 points, x0.05..x20.
fn minimising_scales(m: &Model, road: &RoadCase) -> (f64, f64) {
    let scales = log_space(0.05, 20.0, 121);
    let tol = RELATIVE_TOLERANCE;
    let points = damping_sweep(m, road, &scales, &Hooks::default(), tol, &mut |_, _| {}).unwrap();
    let least = |key: &dyn Fn(&SweepPoint) -> f64| {
        let best = points
            .iter()
            .min_by(|a, b| key(a).total_cmp(&key(b)))
            .unwrap();
        assert!(
            best.x > scales[0] && best.x < scales[120],
            "minimum at the sweep's end"
        );
        best.x
    };
    (least(&|p| p.comfort_rms), least(&|p| p.road_holding_rms[0]))
}

/// Remark 26.5, first half: the comfort optimum (least r.m.s. of the comfort output) needs
/// less damping than the optimum of Eq. 26.29 (Eq. 26.121 for roll), asserted for every model
/// that has one (class C, 20 m/s; minima on a sweep of 121 log-spaced scales, 5 % apart, so
/// "less" is by a step at least). For the two-mass quarter cars the comfort minimum also lies
/// below the road-holding one (Fig. 26.17). The second half, "road holding wants more damping
/// than the optimum", does not hold on this road: QuarterCar2DOF's tire-load minimum is at
/// x0.74 of its optimum, so it is not asserted. The one-mass QuarterCar1DOF's tire load is
/// m_s times its body acceleration: one minimum. The models without an optimum are the half
/// cars, QuarterCarTire and QuarterCarAbsorber (the chapter defines Eq. 26.29 for the quarter car).
#[test]
fn comfort_minimum_lies_below_the_optimum_damping() {
    let mut without = Vec::new();
    for id in model_ids() {
        let m = model(id, &[]);
        let Some(optimum) = optimum_scale(&m) else {
            without.push(id);
            continue;
        };
        let (comfort, holding) = minimising_scales(&m, &class_c(&m, 20.0, TRACK));
        println!(
            "{id}: comfort minimum x{comfort:.3}, optimum x{optimum:.3}, road holding minimum x{holding:.3}"
        );
        assert!(comfort < optimum, "{id}: {comfort} {optimum}");
        match id {
            "QuarterCar2DOF" | "QuarterCar3DOF" => assert!(comfort < holding, "{id}"),
            "QuarterCar1DOF" => assert_eq!(comfort, holding),
            _ => {}
        }
    }
    without.sort();
    assert_eq!(
        without,
        [
            "HalfCarPitch2DOF",
            "HalfCarPitch4DOF",
            "QuarterCarAbsorber",
            "QuarterCarTire"
        ]
    );
}
