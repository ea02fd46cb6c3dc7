//! The built-in road against the wrapped slave driven by hand (as a RoadProfile master would),
//! off by default bit for bit, the rear axle one wheelbase behind, FMU state, refusals.

use super::*;
use crate::fmi2::slave::Slave;
use crate::fmus::{HalfCarPitch4DOF, QuarterCar2DOF, Roll3DOF};
use crate::generated::QuarterCar2DOF as qc;
use crate::road::{ClassLevel, Profile, RandomRoad, RandomRoadSpec, RoadClass, SpatialBand};

/// Start values of `S`, with `set` applied, and a String table.
fn values<S: Slave>(set: &[(u32, f64)]) -> (Vec<f64>, Vec<(u32, String)>) {
    let d = S::description();
    let mut v = d.start_values();
    for &(vr, x) in set {
        v[d.slot(vr).unwrap()] = x;
    }
    let strings = d
        .string_starts
        .iter()
        .map(|(vr, s)| (*vr, s.to_string()))
        .collect();
    (v, strings)
}

fn configure<S: Slave>(set: &[(u32, f64)]) -> Result<(S, Vec<f64>), String> {
    let (v, strings) = values::<S>(set);
    let view = Values {
        description: S::description(),
        values: &v,
        strings: &strings,
        resources: None,
    };
    S::configure(&view, None).map(|s| (s, v))
}

fn inputs<'a, S: Slave>(v: &'a [f64], d: &'a [Option<f64>]) -> Inputs<'a> {
    Inputs {
        description: S::description(),
        values: v,
        derivatives: d,
        rate_of: S::rate_inputs(),
    }
}

const CLASS_C: [(u32, f64); 3] = [
    (vr::ROAD_SOURCE, 1.0),
    (vr::ROAD_RANDOM_CLASS, 2.0),
    (vr::ROAD_SPEED, 20.0),
];

/// Off (the default), the wrapper is the wrapped slave: same outputs, bit for bit, with the
/// master's inputs.
#[test]
fn off_by_default_bit_for_bit() {
    let (mut wrapped, mut v) = configure::<QuarterCar2DOF>(&[]).unwrap();
    let (mut bare, _) = configure::<LinearSlave2>(&[]).unwrap();
    let d = vec![None; v.len()];
    let (h, rate) = (qc::vr::ROAD_H, qc::vr::ROAD_H_DOT);
    let slot = |vr| qc::DESCRIPTION.slot(vr).unwrap();
    for k in 0..50 {
        v[slot(h)] = 0.01 * (k as f64 * 0.3).sin();
        v[slot(rate)] = 0.2 * (k as f64 * 0.3).cos();
        let i = inputs::<QuarterCar2DOF>(&v, &d);
        wrapped.step(1e-3, &i).unwrap();
        bare.step(1e-3, &i).unwrap();
        for out in [qc::vr::BODY_A, qc::vr::TIRE_FORCE, qc::vr::BODY_Z] {
            let (a, b) = (wrapped.evaluate(out, &i), bare.evaluate(out, &i));
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
        }
    }
}

type LinearSlave2 = crate::fmus::LinearSlave<crate::fmus::quarter_car_2dof::QuarterCar2DofFmu>;

/// Class C at 20 m/s, communication step 1 ms (7 substeps of ≤ 3.1 mm = 0.1 m/32): the
/// built-in road against the bare slave driven over the same road by a master at a
/// 0.05 ms step with tangent lines (h, V h'), as RoadProfile → QuarterCar2DOF: both converge to
/// the exact response; their difference is the reference's first-order hold error, O(V Δt h'')
/// in the road rate. Measured 3e-5 and 4e-6 relative r.m.s. (body acceleration, tire force); tolerance 1e-3.
#[test]
fn built_in_road_equals_a_fine_co_simulation() {
    let (mut wrapped, v) = configure::<QuarterCar2DOF>(&CLASS_C).unwrap();
    let (mut bare, mut vb) = configure::<LinearSlave2>(&[]).unwrap();
    let mut drive = Drive::new(
        Profile::Random(Box::new(
            RandomRoad::new(RandomRoadSpec {
                spectrum: RoadClass::C.spectrum(ClassLevel::Mean).unwrap(),
                band: SpatialBand::default(),
                seed: 1,
                track_width: 1.5,
            })
            .unwrap(),
        )),
        [0.0; MAX_AXLES],
        1.5,
    );
    let d = vec![None; v.len()];
    let slot = |vr| qc::DESCRIPTION.slot(vr).unwrap();
    let (fine, ratio, speed) = (5e-5, 20, 20.0);
    let outputs = [qc::vr::BODY_A, qc::vr::TIRE_FORCE];
    let (mut err, mut norm) = ([0.0; 2], [0.0; 2]);
    for step in 0..2000 {
        for _ in 0..ratio {
            let j = drive.wheel(0, 0);
            vb[slot(qc::vr::ROAD_H)] = j.0[0];
            vb[slot(qc::vr::ROAD_H_DOT)] = speed * j.0[1];
            bare.step(fine, &inputs::<LinearSlave2>(&vb, &d)).unwrap();
            drive.advance(speed, 0.0, fine).unwrap();
        }
        wrapped
            .step(fine * ratio as f64, &inputs::<QuarterCar2DOF>(&v, &d))
            .unwrap();
        if step < 200 {
            continue; // the same start, but let the transient of both settle
        }
        let j = drive.wheel(0, 0);
        vb[slot(qc::vr::ROAD_H)] = j.0[0];
        vb[slot(qc::vr::ROAD_H_DOT)] = speed * j.0[1];
        for (k, out) in outputs.iter().enumerate() {
            let a = wrapped
                .evaluate(*out, &inputs::<QuarterCar2DOF>(&v, &d))
                .unwrap();
            let b = bare
                .evaluate(*out, &inputs::<LinearSlave2>(&vb, &d))
                .unwrap();
            err[k] += (a - b).powi(2);
            norm[k] += b * b;
        }
    }
    for k in 0..2 {
        let relative = (err[k] / norm[k]).sqrt();
        eprintln!("output {k}: relative r.m.s. difference {relative:.2e}");
        assert!(
            relative < 1e-3,
            "output {k}: relative r.m.s. difference {relative}"
        );
    }
}

/// The half car's rear input is the front's one wheelbase (a + b) earlier in distance, on the
/// centreline.
#[test]
fn rear_axle_sees_the_front_one_wheelbase_later() {
    use crate::generated::HalfCarPitch4DOF::vr as hv;
    let (mut car, v) = configure::<HalfCarPitch4DOF>(&CLASS_C).unwrap();
    let wheelbase = v[slot4(hv::FRONT_AXLE_DISTANCE)] + v[slot4(hv::REAR_AXLE_DISTANCE)];
    let d = vec![None; v.len()];
    let dt = 1e-3;
    let mut front = Vec::new();
    for _ in 0..1000 {
        let road = car.road.as_ref().unwrap();
        front.push((road.drive.distance, road.current[0], road.current[1]));
        car.step(dt, &inputs::<HalfCarPitch4DOF>(&v, &d)).unwrap();
    }
    // at 20 m/s and 1 ms a step is 2 cm: the wheelbase is `lag` steps when it is a multiple
    let lag = (wheelbase / 0.02).round() as usize;
    assert!((lag as f64 * 0.02 - wheelbase).abs() < 1e-9, "{wheelbase}");
    for i in lag..front.len() {
        let (x, _, rear) = front[i];
        let (x0, ahead, _) = front[i - lag];
        // the distances are sums of steps: x − l and x₀ differ by round-off (1e-12 m), which
        // moves h by |h'|·1e-12 (|h'| < 1) and V h' by V |h''|·1e-12 (|h''| < 100 m⁻¹)
        let shift = x - wheelbase - x0;
        assert!(shift.abs() < 1e-12, "{shift}");
        assert!((rear.0 - ahead.0).abs() <= 1e-12, "{i}: {rear:?} {ahead:?}");
        assert!(
            (rear.1 - ahead.1).abs() <= 20.0 * 100.0 * 1e-12,
            "{i}: {rear:?} {ahead:?}"
        );
    }
}

fn slot4(vr: u32) -> usize {
    crate::generated::HalfCarPitch4DOF::DESCRIPTION
        .slot(vr)
        .unwrap()
}

/// A state saved mid-run and restored into a fresh slave continues bit for bit (Roll3DOF:
/// the ODE path with the wrapper's distance appended).
#[test]
fn restored_state_continues_bit_for_bit() {
    use crate::generated::Roll3DOF::vr as rv;
    let (mut a, v) = configure::<Roll3DOF>(&CLASS_C).unwrap();
    let d = vec![None; v.len()];
    let i = inputs::<Roll3DOF>(&v, &d);
    for _ in 0..300 {
        a.step(2e-3, &i).unwrap();
    }
    let state = a.save_state();
    let (mut b, _) = configure::<Roll3DOF>(&CLASS_C).unwrap();
    b.restore_state(&state).unwrap();
    for _ in 0..300 {
        a.step(2e-3, &i).unwrap();
        b.step(2e-3, &i).unwrap();
        let (x, y) = (
            a.evaluate(rv::BODY_ROLL, &i).unwrap(),
            b.evaluate(rv::BODY_ROLL, &i).unwrap(),
        );
        assert_eq!(x.to_bits(), y.to_bits());
    }
    assert!(
        a.evaluate(rv::BODY_ROLL, &i).unwrap() != 0.0,
        "the road moved the car"
    );
}

/// Bad road parameters are refused with a message naming them.
#[test]
fn bad_road_parameters_are_refused() {
    let bad = |extra: &[(u32, f64)]| {
        let mut set = CLASS_C.to_vec();
        set.extend_from_slice(extra);
        match configure::<QuarterCar2DOF>(&set) {
            Ok(_) => panic!("{extra:?} accepted"),
            Err(e) => e,
        }
    };
    assert!(bad(&[(vr::ROAD_RANDOM_BAND_LOW, 0.0)]).contains("road.random"));
    assert!(bad(&[(vr::ROAD_RANDOM_BAND_HIGH, 0.001)]).contains("band"));
    let e = bad(&[(vr::ROAD_SOURCE, 2.0), (vr::ROAD_BUMP_LENGTH, 0.0)]);
    assert!(e.contains("road.bump.length"), "{e}");
    let e = bad(&[(vr::ROAD_SOURCE, 5.0)]);
    assert!(e.contains("road.measured.file"), "{e}");
    let e = bad(&[
        (vr::ROAD_SOURCE, 1.0),
        (vr::ROAD_RANDOM_CLASS, 0.0),
        (vr::ROAD_RANDOM_CLASS_LEVEL, 0.0),
    ]);
    assert!(e.contains("no Lower bound"), "{e}");
    // a step far too long for the road's resolution
    let (mut car, v) = configure::<QuarterCar2DOF>(&CLASS_C).unwrap();
    let d = vec![None; v.len()];
    let e = car
        .step(1e4, &inputs::<QuarterCar2DOF>(&v, &d))
        .unwrap_err();
    assert!(e.contains("shorter communication step"), "{e}");
}
