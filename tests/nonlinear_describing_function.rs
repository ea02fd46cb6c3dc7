//! Issue 11: the first-harmonic (describing-function) solution of Eqs. 26.141–26.150 (errata),
//! `ride_comfort::analysis::describing_function`, against the steady state of the time-domain
//! FMU: QuarterCar1DOF with the bilinear damper of Eq. 26.131 (`damper.kind` = 1), integrated
//! with event location, driven through the `fmi` crate by a sine road h = h_0 sin ωt (the master
//! sets the chord of each 0.1 ms step: input error ~ (ω dt)²/6 ≤ 3e-6 at 5 Hz).
//!
//! - μ = 0 on the nonlinear path: the describing function is the linear response, and the FMU's
//!   first harmonic equals it to 5e-6 (integration at rtol 1e-10 plus the chord; seen: 8e-9 at
//!   0.5 Hz to 5e-7 at 4 Hz).
//! - μ = 0.3846 (Fig. 26.41a): the first harmonic is an approximation; against an exact
//!   event-located integration its amplitude error was ≤ 1.1 %, the full complex harmonic's
//!   ≤ 2.5 % and the centre's ≤ 2.9 % (tests/analysis_describing_function.rs). Bounds here: 2 %,
//!   4 % and 5 % (of the centre shift).
//!
//! The first harmonic of the FMU's body.z over the last period: b = (2/N) Σ z sin ωt,
//! a = (2/N) Σ z cos ωt, so z ≈ z_0 + Im(X e^{iωt}) with X = b + i a, z_0 the mean.

mod common;

use fmi::fmi2::instance::{CoSimulation, Common};
use ride_comfort::analysis::describing_function::NonlinearQuarterCar;
use ride_comfort::analysis::Complex;

const SPRUNG_MASS: f64 = 250.0;
const SPRING_STIFFNESS: f64 = 25_000.0;
const DAMPING: f64 = 1_500.0;
const H0: f64 = 0.05;
const DT: f64 = 1e-4;

/// (X, z_0) of body.z in the steady state of the FMU under h_0 sin(2π f t).
fn fmu_first_harmonic(mu: f64, f: f64) -> (Complex, f64) {
    let import = common::import("QuarterCar1DOF");
    let vr = |name| common::vr(&import, name);
    let mut car = import
        .instantiate_cs("df", false, false)
        .expect("instantiate");
    car.setup_experiment(Some(1e-10), 0.0, None).expect("setup");
    car.set_integer(&[vr("damper.kind")], &[1]).expect("kind");
    let names = [
        "sprung_mass",
        "spring_stiffness",
        "damping_coefficient",
        "damper.asymmetry",
    ];
    let values = [SPRUNG_MASS, SPRING_STIFFNESS, DAMPING, mu];
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    car.set_real(&vrs, &values).expect("parameters");
    car.enter_initialization_mode().expect("enter");
    car.exit_initialization_mode().expect("exit");
    let (road, body) = ([vr("road.h"), vr("road.h_dot")], [vr("body.z")]);
    let omega = 2.0 * std::f64::consts::PI * f;
    let period = (1.0 / (f * DT)).round() as usize; // f chosen so that 1/f is a multiple of DT
    let settle = period * (8.0 * f).ceil() as usize; // ≥ 8 s: the free motion decays by e^-24 (ζω = 3 /s)
    let h = |k: usize| H0 * (omega * k as f64 * DT).sin();
    let (mut sum, mut b, mut a) = (0.0, 0.0, 0.0);
    for k in 0..settle + period {
        let slope = (h(k + 1) - h(k)) / DT;
        car.set_real(&road, &[h(k), slope]).expect("road");
        car.do_step(k as f64 * DT, DT, true).expect("doStep");
        if k + 1 >= settle {
            let z = common::get(&mut car, &body)[0];
            let t = (k + 1) as f64 * DT;
            if k + 1 < settle + period {
                sum += z;
                b += z * (omega * t).sin();
                a += z * (omega * t).cos();
            }
        }
    }
    let n = period as f64;
    (Complex::new(2.0 * b / n, 2.0 * a / n), sum / n)
}

fn describing(mu: f64) -> NonlinearQuarterCar {
    NonlinearQuarterCar {
        sprung_mass: SPRUNG_MASS,
        spring_stiffness: SPRING_STIFFNESS,
        damping_coefficient: DAMPING,
        asymmetry: mu,
        friction_force: 0.0,
        wheel: None,
    }
}

#[test]
fn without_asymmetry_the_fmu_steady_state_is_the_describing_function() {
    for f in [0.5, 1.25, 4.0] {
        let expected = describing(0.0).first_harmonic(H0, f).unwrap();
        let (x, z0) = fmu_first_harmonic(0.0, f);
        let error = (x - expected.body).norm() / expected.body.norm();
        assert!(
            error < 5e-6,
            "{f} Hz: FMU {x} against {} ({error:e})",
            expected.body
        );
        assert!(z0.abs() < 2e-5 * H0, "{f} Hz: centre {z0}");
    }
}

#[test]
fn bilinear_damper_steady_state_agrees_with_the_first_harmonic() {
    let mu = 0.3846;
    for f in [0.5, 1.25, 4.0] {
        let df = describing(mu).first_harmonic(H0, f).unwrap();
        let (x, z0) = fmu_first_harmonic(mu, f);
        let amplitude = (x.norm() - df.body.norm()).abs() / df.body.norm();
        let harmonic = (x - df.body).norm() / df.body.norm();
        assert!(
            amplitude < 0.02,
            "{f} Hz: |X| {} against {} ({amplitude:e})",
            x.norm(),
            df.body.norm()
        );
        assert!(
            harmonic < 0.04,
            "{f} Hz: X {x} against {} ({harmonic:e})",
            df.body
        );
        let shift = df.extension_offset;
        assert!(
            shift != 0.0,
            "{f} Hz: the asymmetric damper shifts the centre (Eq. 26.143)"
        );
        assert!(
            (z0 - shift).abs() < 0.05 * shift.abs(),
            "{f} Hz: centre {z0} against {shift}"
        );
    }
}
