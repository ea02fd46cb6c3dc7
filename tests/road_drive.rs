//! The vehicle on the road: distance integrated exactly for a speed linear over each step, the
//! rear axle one wheelbase behind in distance whatever the speed history, the chain rule for
//! the time derivatives, the deterministic profiles of the chapter.

use ride_comfort::road::{
    Bump, ClassLevel, Drive, Motion, Profile, Ramp, RandomRoad, RandomRoadSpec, RoadClass,
    SpatialBand,
};

fn random_profile(seed: u64) -> Profile {
    Profile::Random(Box::new(
        RandomRoad::new(RandomRoadSpec {
            spectrum: RoadClass::D.spectrum(ClassLevel::Upper).unwrap(),
            band: SpatialBand::default(),
            seed,
            track_width: 1.6,
        })
        .unwrap(),
    ))
}

/// V(t) = 8 + 3t − 0.9t² is not linear; steps of varying size with the speed linear over each
/// (the chord of V) give the exact integral of the chords; against the closed form of the
/// piecewise-linear speed, round-off only (1e-12 m over 60 m).
#[test]
fn distance_is_exact_for_piecewise_linear_speed() {
    let speed = |t: f64| 8.0 + 3.0 * t - 0.9 * t * t;
    let mut drive = Drive::new(Profile::Flat, [0.0; 4], 1.5);
    let (mut t, mut exact) = (0.0, 0.0);
    let steps = [0.013, 0.2, 0.0007, 0.5, 0.05, 1.1];
    for (i, &dt) in steps.iter().cycle().take(30).enumerate() {
        if t + dt > 4.0 {
            break;
        }
        let (v0, v1) = (speed(t), speed(t + dt));
        drive.advance(v0, (v1 - v0) / dt, dt).unwrap();
        exact += 0.5 * (v0 + v1) * dt; // trapezoid = exact integral of the chord
        t += dt;
        assert!(
            (drive.distance - exact).abs() < 1e-12 * exact.max(1.0),
            "step {i}"
        );
    }
    assert!(drive.advance(-1.0, 0.0, 0.1).is_err());
    assert!(drive
        .advance(1.0, -20.0, 0.1)
        .unwrap_err()
        .contains("negative"));
}

/// The rear axle (2.7 m behind) sees exactly the front's profile one wheelbase later in
/// distance while the speed changes: what the rear (and the fourth axle, 5 m behind) met at the
/// drive's distances D_i is, bit for bit, what the front meets at D_i − l.
#[test]
fn rear_axle_sees_the_front_one_wheelbase_later() {
    let wheelbase = 2.7;
    let mut drive = Drive::new(random_profile(4), [0.0, wheelbase, 4.1, 5.0], 1.6);
    let mut rear = Vec::new();
    let (mut v, mut t) = (2.0f64, 0.0f64);
    while t < 6.0 {
        let (dt, a) = (0.037, 4.0 * (t * 3.0).cos());
        drive.advance(v, a, dt).unwrap();
        v += a * dt;
        t += dt;
        rear.push((
            drive.distance,
            drive.wheel(1, 0),
            drive.wheel(1, 1),
            drive.wheel(3, 0),
        ));
    }
    for &(d, left, right, fourth) in &rear {
        let mut probe = drive.clone();
        probe.distance = d - wheelbase;
        assert_eq!(probe.wheel(0, 0), left, "left at {d}");
        assert_eq!(probe.wheel(0, 1), right, "right at {d}");
        probe.distance = d - 5.0;
        assert_eq!(probe.wheel(0, 0), fourth, "fourth axle at {d}");
    }
}

/// ḣ = V h' and the higher orders against finite differences in time of a drive at
/// V = 14 + 2.5 t (constant acceleration): central differences over ±1e-6 s, i.e. ±1.7e-5 m
/// (truncation V h''' δx²/6 ≈ 1e-7 m/s in ḣ for |h'''| ≈ 150 m⁻² of this class D road,
/// round-off ~1e-16·|h|/δt ≈ 1e-12; bounds 1e-6 relative to the scale of each derivative, the
/// scale of ḣ at least 1 m/s: 10 times the truncation).
#[test]
fn time_derivatives_follow_the_chain_rule() {
    let profile = random_profile(9);
    let (v0, a) = (14.0, 2.5);
    let at = |t: f64| {
        let mut d = Drive::new(profile.clone(), [0.0; 4], 1.6);
        d.distance = 100.0 + v0 * t + 0.5 * a * t * t;
        Motion::from_jet(d.wheel(0, 0), v0 + a * t, a)
    };
    let t = 1.3;
    let dt = 1e-6;
    let (m, c, p) = (at(t - dt), at(t), at(t + dt));
    let fd = |f: fn(&Motion) -> f64| (f(&p) - f(&m)) / (2.0 * dt);
    let h_dot = fd(|m| m.h);
    let h_ddot = fd(|m| m.h_dot);
    let h_dddot = fd(|m| m.h_ddot);
    assert!(
        (h_dot - c.h_dot).abs() < 1e-6 * c.h_dot.abs().max(1.0),
        "{h_dot} {}",
        c.h_dot
    );
    assert!((h_ddot - c.h_ddot).abs() < 1e-5 * c.h_ddot.abs().max(10.0));
    // h⃛ of the quintic interpolant is piecewise quadratic, continuous only to the
    // interpolation error: a looser bound, 1 % of its scale.
    assert!((h_dddot - c.h_dddot).abs() < 1e-2 * c.h_dddot.abs().max(1000.0));
}

/// Example 26.2's bump (h₀ = 0.1 m, x₂ − x₁ = 0.3 m) at 30 m/s: Eq. 26.19 and its time rate
/// πVh₀/ℓ cos(...) at the start.
#[test]
fn bump_of_example_26_2() {
    let bump = Bump {
        height: 0.1,
        length: 0.3,
        position: 3.0,
    };
    bump.validate().unwrap();
    let mut drive = Drive::new(Profile::Bump(bump), [0.0, 2.5, 0.0, 0.0], 1.5);
    drive.distance = 3.15;
    let top = Motion::from_jet(drive.wheel(0, 1), 30.0, 0.0);
    assert!((top.h - 0.1).abs() < 1e-15 && top.h_dot.abs() < 1e-12);
    drive.distance = 3.0;
    let start = Motion::from_jet(drive.wheel(0, 0), 30.0, 0.0);
    let rate = std::f64::consts::PI * 30.0 * 0.1 / 0.3;
    assert!((start.h_dot - rate).abs() < 1e-12 * rate);
    drive.distance = 3.0 + 2.5 + 0.15; // the rear axle on the top
    assert!((drive.wheel(1, 0).value() - 0.1).abs() < 1e-15);
    assert_eq!(drive.wheel(0, 0).value(), 0.0);
    assert!(Bump {
        length: 0.0,
        ..bump
    }
    .validate()
    .is_err());
}

/// Example 26.11's ramp: α_t = 5° over l_r = 10 m at 30 m/s, wheelbase l = 2.8 m; with the
/// front axle on the ramp's start at t = 0, Eq. 26.125 with errata: α₁ = α_t tV/l_r on
/// 0 < t < l_r/V, α₂ starts at l/V and ends at (l_r + l)/V; α̇ = α_t V/l_r on the ramp, 0 after.
#[test]
fn ramp_of_example_26_11() {
    let (alpha_t, l_r, speed, l) = (5f64.to_radians(), 10.0, 30.0, 2.8);
    let ramp = Ramp {
        slope: alpha_t,
        length: l_r,
        position: 0.0,
        track_width: 1.5,
    };
    ramp.validate().unwrap();
    let mut drive = Drive::new(Profile::Ramp(ramp), [0.0, l, 0.0, 0.0], 1.5);
    for t in [-0.05, 0.02, 0.1, 0.2, 0.3, 0.4, 0.5] {
        drive.distance = speed * t;
        let on = |t: f64| (t * speed / l_r).clamp(0.0, 1.0);
        let rate = |t: f64| {
            if t > 0.0 && t < l_r / speed {
                alpha_t * speed / l_r
            } else {
                0.0
            }
        };
        let (_, a1) = drive.axle(0);
        let (_, a2) = drive.axle(1);
        let (m1, m2) = (
            Motion::from_jet(a1, speed, 0.0),
            Motion::from_jet(a2, speed, 0.0),
        );
        assert!((m1.h - alpha_t * on(t)).abs() < 1e-15, "α₁({t})");
        assert!(
            (m2.h - alpha_t * on(t - l / speed)).abs() < 1e-15,
            "α₂({t})"
        );
        assert!((m1.h_dot - rate(t)).abs() < 1e-12, "α̇₁({t})");
        assert!((m2.h_dot - rate(t - l / speed)).abs() < 1e-12, "α̇₂({t})");
    }
    assert!(Ramp {
        track_width: 0.0,
        ..ramp
    }
    .validate()
    .is_err());
}
