//! Every output of every linear FMU, evaluated by its configured slave, against two evaluations
//! written here from the observation's terms alone (issue 13: observations without heap
//! vectors, rows formed into one buffer, must give the same outputs):
//! - the dense weights accumulated from the terms (a coordinate's terms summed in order, from
//!   0), turned into the row over z = [x; h; r] by the operations the rows were always formed
//!   with, and dotted with z in the slave's order: the same bits;
//! - the physics: q, q' = w + M^-1 F_hdot h and q'' = M^-1 (F_h h + F_hdot r - C q' - K q)
//!   from the state, each term weighted: the same value within round-off.
//!
//! Away from the easy case: every Real parameter 10 % off its start, the seat ahead of the
//! centre of mass, Roll3DOF's unsprung roll inertia non-zero, a state with every entry non-zero, road heights and rates non-zero.

use nalgebra::DVector;

use super::half_car_pitch_2dof::HalfCarPitch2DofFmu;
use super::half_car_pitch_4dof::HalfCarPitch4DofFmu;
use super::linear_slave::{LinearBinding, LinearSlave};
use super::quarter_car_1dof::QuarterCar1DofFmu;
use super::quarter_car_2dof::QuarterCar2DofFmu;
use super::quarter_car_3dof::QuarterCar3DofFmu;
use super::quarter_car_absorber::QuarterCarAbsorberFmu;
use super::quarter_car_tire::QuarterCarTireFmu;
use super::roll_3dof::Roll3DofLinearFmu;
use crate::fmi2::description::{Causality, Kind};
use crate::fmi2::slave::{Inputs, Slave, Values};
use crate::linear::observation::{Coordinate, Observation};
use crate::linear::SecondOrderSystem;

/// The dense weights (q, q', q'', h, h') accumulated from the terms, independently of
/// `Observation::dense`.
fn dense(o: &Observation, n: usize, m: usize) -> [DVector<f64>; 5] {
    let mut w = [n, n, n, m, m].map(DVector::<f64>::zeros);
    for t in o.terms() {
        let k = match t.kind {
            Coordinate::Q => 0,
            Coordinate::Qd => 1,
            Coordinate::Qdd => 2,
            Coordinate::H => 3,
            Coordinate::Hd => 4,
        };
        w[k][t.index as usize] += t.weight;
    }
    w
}

/// The row over z = [x; h; r] from the dense weights, by the operations (and their order)
/// the rows have been formed with: q'' through M^-1, q' = w + M^-1 F_hdot h.
fn row(system: &SecondOrderSystem, o: &Observation) -> DVector<f64> {
    let space = system.state_space();
    let (n, m) = (system.dofs(), system.inputs());
    let [q, qdot, qddot, h, hdot] = dense(o, n, m);
    let mut x = DVector::zeros(2 * n);
    let (mut dh, mut dr) = (h, hdot);
    x.rows_mut(0, n).zip_apply(&q, |a, b| *a += b);
    let velocity = |x: &mut DVector<f64>, dh: &mut DVector<f64>, b: &DVector<f64>| {
        if b.iter().any(|v| *v != 0.0) {
            x.rows_mut(n, n).zip_apply(b, |a, b| *a += b);
            *dh += space.mass_inverse_input_damping.tr_mul(b);
        }
    };
    velocity(&mut x, &mut dh, &qdot);
    if qddot.iter().any(|v| *v != 0.0) {
        let g = space.mass_inverse.tr_mul(&qddot);
        x.rows_mut(0, n)
            .zip_apply(&(-system.stiffness.tr_mul(&g)), |a, b| *a += b);
        velocity(&mut x, &mut dh, &(-system.damping.tr_mul(&g)));
        dh += system.input_stiffness.tr_mul(&g);
        dr += system.input_damping.tr_mul(&g);
    }
    DVector::from_iterator(2 * n + 2 * m, x.iter().chain(&dh).chain(&dr).copied())
}

/// The output from the physics: each term times its coordinate, and the same with every
/// product in magnitude (the scale of the round-off, cancellations included).
fn physical(
    system: &SecondOrderSystem,
    o: &Observation,
    x: &[f64],
    h: &[f64],
    r: &[f64],
) -> (f64, f64) {
    let space = system.state_space();
    let n = system.dofs();
    let coordinates = |x: &[f64], h: &[f64], r: &[f64], abs: fn(f64) -> f64| {
        let a = |v: &nalgebra::DMatrix<f64>| v.map(abs);
        let (hv, rv) = (DVector::from_column_slice(h), DVector::from_column_slice(r));
        let q = DVector::from_column_slice(&x[..n]);
        let w = DVector::from_column_slice(&x[n..]);
        let qdot = w + a(&space.mass_inverse_input_damping) * &hv;
        let (c, k) = (a(&system.damping), a(&system.stiffness));
        let (c, k) = match abs(-1.0) {
            1.0 => (c, k),
            _ => (-c, -k),
        };
        let force =
            a(&system.input_stiffness) * &hv + a(&system.input_damping) * &rv + c * &qdot + k * &q;
        let qddot = a(&space.mass_inverse) * force;
        (q, qdot, qddot)
    };
    let value = |t: &crate::linear::observation::Term,
                 c: &(DVector<f64>, DVector<f64>, DVector<f64>),
                 h: &[f64],
                 r: &[f64]| {
        let i = t.index as usize;
        match t.kind {
            Coordinate::Q => c.0[i],
            Coordinate::Qd => c.1[i],
            Coordinate::Qdd => c.2[i],
            Coordinate::H => h[i],
            Coordinate::Hd => r[i],
        }
    };
    let exact = coordinates(x, h, r, |v| v);
    let abs = |v: &[f64]| v.iter().map(|v| v.abs()).collect::<Vec<f64>>();
    let (xa, ha, ra) = (abs(x), abs(h), abs(r));
    let magnitude = coordinates(&xa, &ha, &ra, f64::abs);
    let y = o.terms().map(|t| t.weight * value(t, &exact, h, r)).sum();
    let scale = o
        .terms()
        .map(|t| (t.weight * value(t, &magnitude, &ha, &ra)).abs())
        .sum();
    (y, scale)
}

/// Every output of binding `B` (the last declaration of a value reference wins).
fn check<B: LinearBinding>() {
    let d = B::description();
    let mut current = d.start_values();
    for (slot, v) in d.variables.iter().enumerate() {
        let real_parameter = v.kind == Kind::Real && v.causality == Causality::Parameter;
        if real_parameter && v.start.is_some_and(|s| s != 0.0) {
            current[slot] *= 1.1;
        }
        match v.name {
            "seat.position" => current[slot] = 0.35,
            // Roll3DOF's linear form needs the unsprung roll inertia (Eq. 26.127).
            "front.unsprung_roll_inertia" | "rear.unsprung_roll_inertia" => current[slot] = 12.0,
            _ => {}
        }
    }
    for (j, (h, rate)) in B::road().iter().enumerate() {
        current[d.slot(*h).unwrap()] = 0.02 * (j as f64 + 1.0);
        current[d.slot(*rate).unwrap()] = 0.1 * j as f64 - 0.3;
    }
    let values = Values {
        description: d,
        values: &current,
        strings: &[],
        resources: None,
    };
    let setup = B::build(&values).unwrap();
    let mut slave = LinearSlave::<B>::configure(&values, None).unwrap();
    let system = &setup.system;
    let (n, m) = (system.dofs(), system.inputs());
    let x: Vec<f64> = (0..2 * n)
        .map(|k| 0.01 * (k as f64 + 1.0) * if k % 2 == 0 { 1.0 } else { -1.5 })
        .collect();
    slave.restore_state(&x).unwrap();
    let h: Vec<f64> = (0..m).map(|j| 0.02 * (j as f64 + 1.0)).collect();
    let r: Vec<f64> = (0..m).map(|j| 0.1 * j as f64 - 0.3).collect();
    let derivatives = vec![None; d.input_slots()];
    let inputs = Inputs {
        description: d,
        values: &current,
        derivatives: &derivatives,
        rate_of: B::road(),
    };
    let outputs = setup.outputs();
    for (k, (vr, o)) in outputs.iter().enumerate() {
        if outputs[k + 1..].iter().any(|(later, _)| later == vr) {
            continue;
        }
        let w = row(system, o);
        // The slave's order: the state part, then the heights, then the rates.
        let mut expected = (0..2 * n).fold(0.0, |s, i| s + w[i] * x[i]);
        for j in 0..m {
            expected += w[2 * n + j] * h[j];
        }
        for j in 0..m {
            expected += w[2 * n + m + j] * r[j];
        }
        let got = slave.evaluate(*vr, &inputs).unwrap();
        let name = d.variable(*vr).unwrap().name;
        assert_eq!(
            got.to_bits(),
            expected.to_bits(),
            "{name}: {got} {expected}"
        );
        // Round-off: a few ulps of the largest intermediate, over ~20 products and M^-1.
        let (y, scale) = physical(system, o, &x, &h, &r);
        assert!(
            (got - y).abs() <= 1e-12 * scale.max(1e-300),
            "{name}: {got} {y}"
        );
    }
}

#[test]
fn every_linear_output_is_its_terms_evaluated() {
    check::<QuarterCar1DofFmu>();
    check::<QuarterCar2DofFmu>();
    check::<QuarterCar3DofFmu>();
    check::<QuarterCarAbsorberFmu>();
    check::<QuarterCarTireFmu>();
    check::<HalfCarPitch2DofFmu>();
    check::<HalfCarPitch4DofFmu>();
    check::<Roll3DofLinearFmu>();
}
