//! Roll3Dof against Example 26.12 and the printed reduced form Eq. 26.128.

use super::*;
use nalgebra::{dvector, DVector};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Example 26.12: chi_p1 = chi_p2 = P t^2 / 2 = 136.9 kNm/rad (errata: the printed chi_1, chi_2
/// are the tire roll stiffnesses).
#[test]
fn example_26_12_tire_roll_stiffness() {
    let car = Roll3Dof::example_26_12();
    for t in car.tires {
        assert!(
            close(t.roll_stiffness(), 136.9e3, 50.0),
            "{}",
            t.roll_stiffness()
        );
    }
    car.validate().unwrap();
}

/// With J_x1 = J_x2 = 0 and G_p = 0 the first-order model reproduces Eq. 26.128 as printed:
/// [v_phi', phi', phi_1', phi_2'] = A [v_phi, phi, phi_1, phi_2] + B [alpha_1, alpha_2].
#[test]
fn reduced_form_is_eq_26_128() {
    let car = Roll3Dof::example_26_12();
    let (j, mgh) = (car.body.roll_inertia, car.body.overturning_stiffness());
    let [c1, c2] = car.body.axles.map(|a| a.roll_stiffness());
    let [g1, g2] = car.body.axles.map(|a| a.roll_damping());
    let [p1, p2] = car.tires.map(|t| t.roll_stiffness());
    let a = nalgebra::dmatrix![
        0.0, mgh / j, -p1 / j, -p2 / j;
        1.0, 0.0, 0.0, 0.0;
        1.0, c1 / g1, -(c1 + p1) / g1, 0.0;
        1.0, c2 / g2, 0.0, -(c2 + p2) / g2];
    let b = nalgebra::dmatrix![p1 / j, p2 / j; 0.0, 0.0; p1 / g1, 0.0; 0.0, p2 / g2];
    let (v, phi, phi1, phi2) = (0.3, 0.05, 0.02, -0.01);
    let alpha = [0.04, 0.07];
    let printed: DVector<f64> =
        &a * dvector![v, phi, phi1, phi2] + &b * dvector![alpha[0], alpha[1]];
    let x = car.state_from([phi, phi1, phi2], [v, 0.0, 0.0], alpha);
    let road = Road {
        value: &alpha,
        slope: &[0.5, -0.2],
    };
    let k = car.kinematics(&x, &road);
    let scale = printed.amax();
    assert!(close(k.phi[1], phi1, 1e-15) && close(k.phi[2], phi2, 1e-15));
    assert!(close(k.rate[0], v, 1e-14));
    assert!(
        close(k.acceleration, printed[0], 1e-12 * scale),
        "{} {}",
        k.acceleration,
        printed[0]
    );
    assert!(close(k.rate[1], printed[2], 1e-12 * scale));
    assert!(close(k.rate[2], printed[3], 1e-12 * scale));
}

/// With unsprung inertia and tire damping, the first-order model and the second-order system
/// of Eq. 26.127 give the same accelerations: q'' = M^-1 (F_h h + F_hd h' - C q' - K q).
#[test]
fn first_order_model_matches_eq_26_127() {
    let mut car = Roll3Dof::example_26_12();
    car.tires[FRONT].unsprung_roll_inertia = 8.0;
    car.tires[REAR].unsprung_roll_inertia = 6.0;
    car.tires[FRONT].tire_damping = 300.0;
    car.tires[REAR].tire_damping = 200.0;
    let s = car.system();
    s.validate().unwrap();
    let (q, qd) = (dvector![0.05, 0.02, -0.01], dvector![0.3, -0.4, 0.2]);
    let (h, r) = (dvector![0.04, 0.07], dvector![0.5, -0.2]);
    let rhs =
        &s.input_stiffness * &h + &s.input_damping * &r - &s.damping * &qd - &s.stiffness * &q;
    let qdd = s.mass.clone().try_inverse().unwrap() * rhs;
    let x = car.state_from([q[0], q[1], q[2]], [qd[0], qd[1], qd[2]], [h[0], h[1]]);
    let road = Road {
        value: h.as_slice(),
        slope: r.as_slice(),
    };
    let mut dx = [0.0; 6];
    car.derivatives(0.0, &x, &road, &mut dx);
    let k = car.kinematics(&x, &road);
    for i in 0..3 {
        assert!(close(k.rate[i], qd[i], 1e-13));
    }
    assert!(close(k.acceleration, qdd[0], 1e-11 * qdd.amax()));
    // theta_i' = phi_i'; p_i' = J_xi phi_i'' + (G_i + G_pi) phi_i' - G_i phi' - G_pi alpha_i'
    for i in 0..2 {
        let (g, gp) = (
            car.body.axles[i].roll_damping(),
            car.tires[i].roll_damping(),
        );
        let j = car.tires[i].unsprung_roll_inertia;
        let expected = j * qdd[1 + i] + (g + gp) * qd[1 + i] - g * qd[0] - gp * r[i];
        assert!(close(dx[2 + 2 * i], qd[1 + i], 1e-13));
        assert!(close(
            dx[3 + 2 * i],
            expected,
            1e-10 * expected.abs().max(1.0)
        ));
    }
}

/// Undamped modes of Eq. 26.127: with light unsprung masses the body mode tends to the roll
/// frequency with the tires in series; with rigid tires to the 1-DOF 1.00 Hz (Example 26.11).
#[test]
fn body_roll_frequency_limits() {
    let mut car = Roll3Dof::example_26_12();
    car.tires[FRONT].unsprung_roll_inertia = 1e-3;
    car.tires[REAR].unsprung_roll_inertia = 1e-3;
    let f = car.system().natural_frequencies_hz();
    let expected = car.roll_frequency_with_tires();
    // unsprung modes near 2 kHz: the body mode is off by ~(J_x1 w^2 / chi) ~ 1e-6
    assert!(close(f[0], expected, 1e-5), "{} vs {}", f[0], expected);
    assert!(expected < car.body.roll_frequency(true));
    let mut rigid = car;
    rigid.tires[FRONT].tire_stiffness = 1e12;
    rigid.tires[REAR].tire_stiffness = 1e12;
    assert!(close(
        rigid.roll_frequency_with_tires(),
        car.body.roll_frequency(true),
        1e-6
    ));
}

/// A massless axle without any damping cannot be integrated: refused, naming the parameter.
#[test]
fn massless_undamped_axle_is_refused() {
    let mut car = Roll3Dof::example_26_12();
    car.body.axles[REAR].axle_damping = 0.0;
    let e = car.validate().unwrap_err();
    assert!(e.contains("rear.unsprung_roll_inertia"), "{e}");
}
