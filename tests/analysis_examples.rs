//! The frequency-domain analysis (`ride_comfort::analysis`) against the chapter's worked
//! examples (with the errata), Example 26.9's wheelbase filtering, Fig. 26.16's √V law and the
//! closed-form ends of Fig. 26.17's trade-off curve.

use std::f64::consts::PI;

mod common;

use common::analysis::{model, road_case};
use ride_comfort::analysis::modes::{poles, undamped_modes};
use ride_comfort::analysis::response::harmonic;
use ride_comfort::analysis::{rms, Hooks, Model, RoadCase, RELATIVE_TOLERANCE};
use ride_comfort::road::{RoadSpectrum, SpatialBand};

/// Eq. 26.1 with n = 2, coefficient `c` [m²/(cycles/m)], at `speed`, band 0.01-10 cycles/m.
fn road(m: &Model, c: f64, speed: f64) -> RoadCase {
    road_case(m, RoadSpectrum::single(c, 2.0), speed, 1.48)
}

fn rms_of(m: &Model, case: &RoadCase, output: &str) -> f64 {
    let values = rms(m, case, &Hooks::default(), RELATIVE_TOLERANCE).unwrap();
    assert!(values.converged);
    values.rms[m.output_index(output).unwrap()]
}

/// The B/C boundary of Examples 26.1-26.6 (c = 1.28e-6) at 30 m/s.
fn chapter_a_rms(m: &Model) -> f64 {
    rms_of(m, &road(m, 1.28e-6, 30.0), "body.a")
}

fn undamped_hz(m: &Model) -> Vec<f64> {
    undamped_modes(&m.system)
        .unwrap()
        .iter()
        .map(|x| x.frequency_hz)
        .collect()
}

/// |x − printed| within half a unit of the last printed digit.
fn printed(x: f64, value: f64, digit: f64, what: &str) {
    assert!(
        (x - value).abs() <= 0.5 * digit,
        "{what}: {x} is not {value} to ±{}",
        0.5 * digit
    );
}

fn rad_s(hz: f64) -> f64 {
    2.0 * PI * hz
}

#[test]
fn example_26_1() {
    let m = model("QuarterCar1DOF", &[]);
    printed(undamped_hz(&m)[0], 1.59, 0.01, "natural frequency [Hz]");
    printed(
        rad_s(undamped_hz(&m)[0]),
        10.0,
        0.1,
        "natural frequency [rad/s]",
    );
    printed(chapter_a_rms(&m), 5.84, 0.01, "a_rms [m/s2]");
    // Damping ratio and damped frequency of the pole: c/(2 sqrt(Km)), w sqrt(1 - zeta²).
    let p = &poles(&m.system).unwrap()[0];
    let zeta = 2150.0 / (2.0 * (25e3f64 * 250.0).sqrt());
    assert!((p.damping_ratio.unwrap() - zeta).abs() < 1e-12);
    let damped = 10.0 * (1.0 - zeta * zeta).sqrt() / (2.0 * PI);
    assert!((p.damped_frequency_hz - damped).abs() < 1e-12);
}

#[test]
fn example_26_3() {
    let m = model("QuarterCar2DOF", &[]);
    let f = undamped_hz(&m);
    printed(rad_s(f[0]), 8.93, 0.01, "w1 [rad/s]");
    printed(rad_s(f[1]), 70.85, 0.01, "w2 [rad/s]");
    printed(f[0], 1.421, 0.001, "f1 [Hz]");
    printed(f[1], 11.28, 0.01, "f2 [Hz]");
    printed(chapter_a_rms(&m), 1.34, 0.01, "a_rms [m/s2]");
}

/// Example 26.4 with m_s = 240 kg (errata).
#[test]
fn example_26_4() {
    let m = model("QuarterCar3DOF", &[("sprung_mass", 240.0)]);
    let f = undamped_hz(&m);
    for (got, (w, hz)) in f.iter().zip([(8.30, 1.32), (59.68, 9.50), (130.28, 20.73)]) {
        printed(rad_s(*got), w, 0.01, "w [rad/s]");
        printed(*got, hz, 0.01, "f [Hz]");
    }
    printed(chapter_a_rms(&m), 1.21, 0.01, "a_rms [m/s2]");
}

/// Example 26.5 (m_u = 22 kg, errata: the FMU's defaults).
#[test]
fn example_26_5() {
    let m = model("QuarterCarTire", &[]);
    let f = undamped_hz(&m);
    for (got, (w, hz)) in f
        .iter()
        .zip([(8.93, 1.42), (72.97, 11.61), (553.74, 88.13)])
    {
        printed(rad_s(*got), w, 0.01, "w [rad/s]");
        printed(*got, hz, 0.01, "f [Hz]");
    }
    printed(chapter_a_rms(&m), 1.36, 0.01, "a_rms [m/s2]");
}

fn trailing_arm(gamma: f64, delta: f64) -> Model {
    model(
        "QuarterCar2DOF",
        &[
            ("kinematics.beta", 1.0 / 3.0),
            ("kinematics.gamma", gamma),
            ("kinematics.delta", delta),
            ("spring_stiffness", 700e3),
            ("damping_coefficient", 19350.0),
        ],
    )
}

/// Example 26.6: the printed 1.34 m/s² follows from the slipped γ = 0.0364, δ = 0.111 and
/// the printed +m_u β of the mass matrix (chapter notes); with the correct kinematics (γ = 0.0533, δ = 0.120) the analysis equals an
/// independent computation from Eqs. 26.60 and 26.65 written out here and the model's mass
/// matrix (Eq. 26.56, whose off-diagonal sign another branch corrects per the errata: 1.553
/// m/s² with +m_u β, 1.516 with −m_u β), integrated by a plain trapezoid rule on 400 000
/// log-spaced points.
#[test]
fn example_26_6() {
    // The printed 1.34 m/s² was computed with the slipped γ, δ and the printed mass matrix,
    // whose off-diagonal has the wrong sign (+m_u β; the model uses Eq. 26.53's −m_u β).
    let mut slipped = trailing_arm(0.0364, 0.111);
    let off_diagonal = slipped.system.mass[(0, 1)];
    assert!(off_diagonal < 0.0, "the model's off-diagonal is −m_u β");
    slipped.system.mass[(0, 1)] = -off_diagonal;
    slipped.system.mass[(1, 0)] = -off_diagonal;
    printed(chapter_a_rms(&slipped), 1.34, 0.01, "a_rms, slipped");
    let correct = trailing_arm(0.0533, 0.120);
    let got = chapter_a_rms(&correct);
    let mass = &correct.system.mass;
    let (ms, mu, beta) = (250.0, 25.0, 1.0 / 3.0);
    assert!((mass[(0, 0)] - (ms + mu * beta)).abs() < 1e-12);
    assert!((mass[(1, 1)] - mu * (1.0 + beta)).abs() < 1e-12);
    assert!((mass[(0, 1)].abs() - mu * beta).abs() < 1e-12);
    let (k, c, p) = (700e3 * 0.0533, 19350.0 * 0.120, 100e3);
    let inertance2 = |w: f64| {
        // K = [k, −k; −k, k+P], C = [c, −c; −c, c] (Eqs. 26.60, 26.65), input P h on the wheel
        type Cx = nalgebra::Complex<f64>;
        let iw = Cx::new(0.0, w);
        let a11 = Cx::from(k - w * w * mass[(0, 0)]) + iw * c;
        let a12 = Cx::from(-k - w * w * mass[(0, 1)]) - iw * c;
        let a22 = Cx::from(k + p - w * w * mass[(1, 1)]) + iw * c;
        let zs = -a12 * p / (a11 * a22 - a12 * a12);
        (zs * w * w).norm_sqr()
    };
    let (w1, w2) = (2.0 * PI * 0.01 * 30.0, 2.0 * PI * 10.0 * 30.0);
    let n = 400_000;
    let (u1, u2) = (w1.ln(), w2.ln());
    let du = (u2 - u1) / n as f64;
    let s_road = |w: f64| 2.0 * PI * 1.28e-6 * 30.0 / (w * w);
    let integral: f64 = (0..=n)
        .map(|i| {
            let w = (u1 + du * i as f64).exp();
            let end = if i == 0 || i == n { 0.5 } else { 1.0 };
            end * inertance2(w) * s_road(w) * w * du
        })
        .sum();
    // Trapezoid error at this spacing: below 1e-7 relative (smooth integrand in ln w).
    assert!(
        (got - integral.sqrt()).abs() <= 1e-6 * got,
        "{got} vs {}",
        integral.sqrt()
    );
    assert!(got > 1.5 && got < 1.6, "correct kinematics a_rms {got}");
}

/// Example 26.7: 1.36 and 1.62 Hz, eigenvectors {1, −0.32} and {0.44, 1} in (Z_s, θ)
/// (errata), largest component 1.
#[test]
fn example_26_7_modes() {
    let m = model("HalfCarPitch2DOF", &[]);
    assert_eq!(m.coordinates, ["body.z", "body.pitch"]);
    let modes = undamped_modes(&m.system).unwrap();
    for (mode, (f, shape)) in modes
        .iter()
        .zip([(1.36, [1.0, -0.32]), (1.62, [0.44, 1.0])])
    {
        printed(mode.frequency_hz, f, 0.01, "frequency [Hz]");
        printed(mode.shape[0], shape[0], 0.01, "Z_s component");
        printed(mode.shape[1], shape[1], 0.01, "theta component");
    }
}

/// Example 26.9: the uncoupled half car (a = b = l/2, mean K and c, J_y = m a b) at 100 km/h.
/// Its bounce response is Eq. 26.108 and its pitch response Eq. 26.110 with the errata
/// (4a⁴c² and a factor 1/a) exactly; bounce vanishes where l is an odd multiple of λ/2
/// (5.22 Hz, 15.66 Hz), pitch where l is a multiple of λ (10.44 Hz).
#[test]
fn example_26_9_wheelbase_filtering() {
    let (m_s, l) = (1080.0, 2.66);
    let (a, k1, c1) = (l / 2.0, (45e3 + 38e3) / 2.0, (3818.4 + 2865.0) / 2.0);
    let j = m_s * a * a;
    let car = model(
        "HalfCarPitch2DOF",
        &[
            ("front.axle_distance", a),
            ("rear.axle_distance", a),
            ("front.spring_stiffness", k1),
            ("rear.spring_stiffness", k1),
            ("front.damping_coefficient", c1),
            ("rear.damping_coefficient", c1),
            ("pitch_inertia", j),
        ],
    );
    let speed = 100.0 / 3.6;
    let case = road(&car, 1e-6, speed);
    let delay = case.delay(&car);
    let (zk, tk) = (
        car.output_index("body.z").unwrap(),
        car.output_index("body.pitch").unwrap(),
    );
    let response = |f: f64| {
        let h = harmonic(&car, 2.0 * PI * f).unwrap();
        (
            h.to_profile(zk, &delay).norm(),
            h.to_profile(tk, &delay).norm(),
        )
    };
    let tau = l / speed;
    for f in [0.3, 1.0, 1.4, 2.5, 4.0, 7.0, 12.0] {
        let w: f64 = 2.0 * PI * f;
        let (cos, kc) = ((w * tau).cos(), k1 * k1 + c1 * c1 * w * w);
        let bounce = (4.0 * kc / ((2.0 * k1 - m_s * w * w).powi(2) + 4.0 * c1 * c1 * w * w)).sqrt()
            * ((1.0 + cos) / 2.0).sqrt();
        let pitch_den = (2.0 * a * a * k1 - j * w * w).powi(2) + 4.0 * a.powi(4) * c1 * c1 * w * w;
        let pitch = (4.0 * a * a * kc / pitch_den).sqrt() * ((1.0 - cos) / 2.0).sqrt();
        let (z, t) = response(f);
        assert!(
            (z - bounce).abs() <= 1e-10 * bounce.max(1e-3),
            "{f} Hz bounce"
        );
        assert!((t - pitch).abs() <= 1e-10 * pitch.max(1e-3), "{f} Hz pitch");
    }
    // The zeros, to the printed digits, and that they are zeros (round-off of |H| ~ 1).
    let zero = |f: f64| f.abs() < 1e-12;
    let (bounce_zero, pitch_zero) = (speed / (2.0 * l), speed / l);
    printed(bounce_zero, 5.22, 0.01, "bounce zero [Hz]");
    printed(3.0 * bounce_zero, 15.66, 0.01, "second bounce zero [Hz]");
    printed(pitch_zero, 10.44, 0.01, "pitch zero [Hz]");
    assert!(response(bounce_zero).0 < 1e-12 && response(3.0 * bounce_zero).0 < 1e-12);
    assert!(response(pitch_zero).1 < 1e-12 && !zero(response(pitch_zero).0));
    // With the actual parameters the bounce response never vanishes but dips near 5 Hz.
    let actual = model("HalfCarPitch2DOF", &[]);
    let case = road(&actual, 1e-6, speed);
    let delay = case.delay(&actual);
    let k = actual.output_index("body.z").unwrap();
    let grid: Vec<f64> = (0..=400).map(|i| 3.0 + 4.0 * i as f64 / 400.0).collect();
    let values: Vec<f64> = grid
        .iter()
        .map(|f| {
            harmonic(&actual, 2.0 * PI * f)
                .unwrap()
                .to_profile(k, &delay)
                .norm()
        })
        .collect();
    let (i_min, v_min) = values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .unwrap();
    assert!(
        *v_min > 1e-4 && (4.5..5.8).contains(&grid[i_min]),
        "dip {v_min} at {}",
        grid[i_min]
    );
}

/// Fig. 26.16: a_rms grows with V. On the n = 2 spectrum (white road velocity) a_rms = √(cV)
/// times a constant once the band covers the whole response: with a band of 1e-5..1e4
/// cycles/m (ω₁ below 1e-3 rad/s, ω₂ above 3e5 rad/s at every speed) a_rms/√V is constant to
/// 1e-6; with the chapter's band it still is to 2 % between 10 and 50 m/s.
#[test]
fn fig_26_16_root_speed_law() {
    let m = model("QuarterCar2DOF", &[]);
    let wide = SpatialBand {
        low: 1e-5,
        high: 1e4,
    };
    let ratio = |v: f64, band: SpatialBand| {
        let case = RoadCase {
            band,
            ..road(&m, 2.56e-6, v)
        };
        rms_of(&m, &case, "body.a") / v.sqrt()
    };
    let reference = ratio(25.0, wide);
    let mut last = 0.0;
    for v in [10.0, 20.0, 30.0, 40.0, 50.0] {
        assert!(
            (ratio(v, wide) - reference).abs() <= 1e-6 * reference,
            "{v} m/s"
        );
        let chapter = ratio(v, SpatialBand::default());
        assert!(
            (chapter - reference).abs() <= 0.02 * reference,
            "{v} m/s: {chapter}"
        );
        let a = chapter * v.sqrt();
        assert!(a > last);
        last = a;
    }
}

/// The ends of Fig. 26.17's curve (its car: m_s = 238, m_u = 38 kg, K = 15.7 kN/m,
/// P = 135 kN/m, 30 m/s). Both ends diverge; their closed forms:
/// - c → 0: each undamped mode k (mass-normalised φ_k, ω_k) is a resonance of damping
///   ζ_k = c (φ_k,s − φ_k,u)²/(2ω_k) forced by P φ_k,u h, so
///   ⟨y²⟩ ≈ Σ_k g_k² (P φ_k,u)² S(ω_k) π/(4 ζ_k ω_k³), g = ω_k² φ_k,s for the body
///   acceleration and P φ_k,u for the tire load;
/// - c → ∞: the rigid car m_T = m_s + m_u on the tire, ω₀² = P/m_T, damped by the nearly
///   locked damper with ζ = m_s² ω₀/(2 m_T c), forced by (P/m_T) h:
///   ⟨a²⟩ ≈ ω₀⁴ (P/m_T)² S(ω₀) π/(4ζω₀³), ⟨F_z²⟩ ≈ P² (P/m_T)² S(ω₀) π/(4ζω₀³).
///
/// The neglected parts (response off the resonances, variation of S across a peak) are of
/// relative order ζ (1e-4 here): 1e-2 is a safe tolerance.
#[test]
fn fig_26_17_trade_off_ends() {
    let (ms, mu, k, p) = (238.0, 38.0, 15.7e3, 135e3);
    let car = |c: f64| {
        model(
            "QuarterCar2DOF",
            &[
                ("sprung_mass", ms),
                ("unsprung_mass", mu),
                ("spring_stiffness", k),
                ("tire_stiffness", p),
                ("damping_coefficient", c),
            ],
        )
    };
    let s = |w: f64| 2.0 * PI * 1.28e-6 * 30.0 / (w * w);
    let mean_squares = |c: f64| {
        let m = car(c);
        let case = road(&m, 1.28e-6, 30.0);
        let (a, f) = (rms_of(&m, &case, "body.a"), rms_of(&m, &case, "tire.force"));
        (a * a, f * f)
    };
    // c → 0
    let c = 0.5;
    let undamped = car(0.0);
    let (omegas, shapes) = undamped.system.undamped_modes();
    let (mut a2, mut f2) = (0.0, 0.0);
    for (i, w) in omegas.iter().enumerate() {
        let (phs, phu) = (shapes[(0, i)], shapes[(1, i)]);
        let zeta = c * (phs - phu).powi(2) / (2.0 * w);
        let peak = (p * phu).powi(2) * s(*w) * PI / (4.0 * zeta * w.powi(3));
        a2 += (w * w * phs).powi(2) * peak;
        f2 += (p * phu).powi(2) * peak;
    }
    let (a2_num, f2_num) = mean_squares(c);
    assert!(
        (a2_num / a2 - 1.0).abs() < 1e-2,
        "c -> 0: a {a2_num} vs {a2}"
    );
    assert!(
        (f2_num / f2 - 1.0).abs() < 1e-2,
        "c -> 0: F {f2_num} vs {f2}"
    );
    // c → ∞
    let c = 1e7;
    let mt = ms + mu;
    let w0 = (p / mt).sqrt();
    let zeta = ms * ms * w0 / (2.0 * mt * c);
    let peak = (p / mt).powi(2) * s(w0) * PI / (4.0 * zeta * w0.powi(3));
    let (a2_num, f2_num) = mean_squares(c);
    assert!(
        (a2_num / (w0.powi(4) * peak) - 1.0).abs() < 1e-2,
        "c -> inf: a"
    );
    assert!((f2_num / (p * p * peak) - 1.0).abs() < 1e-2, "c -> inf: F");
    // Between the ends each has an interior minimum (Fig. 26.17), comfort's at a lower damping
    // than road holding's (Remark 26.5).
    let grid: Vec<f64> = (0..=60).map(|i| 300.0 * 1.05f64.powi(i)).collect();
    let values: Vec<(f64, f64)> = grid.iter().map(|c| mean_squares(*c)).collect();
    let argmin = |key: fn(&(f64, f64)) -> f64| {
        (0..values.len())
            .min_by(|&i, &j| key(&values[i]).total_cmp(&key(&values[j])))
            .unwrap()
    };
    let (ia, i_f) = (argmin(|v| v.0), argmin(|v| v.1));
    assert!(
        0 < ia && ia < i_f && i_f < grid.len() - 1,
        "{} {}",
        grid[ia],
        grid[i_f]
    );
}

/// Example 26.6's natural frequencies. The chapter prints none for this example, only the
/// mass matrix (258.33, 8.33; 8.33, 33.33 kg, the off-diagonal's sign per the errata) and the
/// remark that K and c were chosen so that K γ and c δ are "practically identical" to
/// Example 26.3's K = 25 kN/m, c = 2150 Ns/m (true of the printed, slipped γ = 0.0364,
/// δ = 0.111: 25.48 kN/m, 2148 Ns/m). Checked: the printed matrix to half a unit of its digit,
/// the reduced K γ and c δ, and the undamped frequencies of both kinematics against the closed
/// form of det(K − ω² M) = 0 for two coordinates (1e-9: a quadratic's roots in doubles), with
/// K = [Kγ, −Kγ; −Kγ, Kγ + P] (Eq. 26.60); with the slipped values the body mode within 3 %
/// of Example 26.3's 1.421 Hz, the wheel hop well below its 11.28 Hz (M22 = 33.33 kg, not 25).
#[test]
fn example_26_6_natural_frequencies() {
    let closed_form = |m: &Model, k_gamma: f64| {
        let mass = &m.system.mass;
        let (m11, m12, m22) = (mass[(0, 0)], mass[(0, 1)], mass[(1, 1)]);
        let (k11, k12, k22) = (k_gamma, -k_gamma, k_gamma + 100e3);
        let a = m11 * m22 - m12 * m12;
        let b = -(k11 * m22 + k22 * m11 - 2.0 * k12 * m12);
        let c = k11 * k22 - k12 * k12;
        let root = (b * b - 4.0 * a * c).sqrt();
        [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)].map(|w2| w2.sqrt() / (2.0 * PI))
    };
    for (gamma, delta, slipped) in [(0.0533, 0.120, false), (0.0364, 0.111, true)] {
        let m = trailing_arm(gamma, delta);
        let mass = &m.system.mass;
        printed(mass[(0, 0)], 258.33, 0.01, "M11 [kg]");
        printed(-mass[(0, 1)], 8.33, 0.01, "-M12 [kg]");
        printed(mass[(1, 1)], 33.33, 0.01, "M22 [kg]");
        let k_gamma = m.system.stiffness[(0, 0)];
        assert!(
            (k_gamma - 700e3 * gamma).abs() < 1e-9 * k_gamma,
            "K gamma {k_gamma}"
        );
        let c_delta = m.system.damping[(0, 0)];
        assert!(
            (c_delta - 19350.0 * delta).abs() < 1e-9 * c_delta,
            "c delta {c_delta}"
        );
        let f = undamped_hz(&m);
        let expected = closed_form(&m, k_gamma);
        for (got, want) in f.iter().zip(expected) {
            assert!((got - want).abs() < 1e-9 * want, "{got} vs {want} Hz");
        }
        if slipped {
            assert!((k_gamma / 25e3 - 1.0).abs() < 0.02 && (c_delta / 2150.0 - 1.0).abs() < 0.02);
            // The body mode stays near Example 26.3's 1.421 Hz (M11 is 3 % above m_s); the
            // wheel hop falls from 11.28 Hz to sqrt(M22 / m_u) less: the arm's inertia.
            assert!((f[0] / 1.421 - 1.0).abs() < 0.03, "{} Hz", f[0]);
            assert!(
                f[1] < 11.28 * (25.0 / 33.33f64).sqrt() * 1.05,
                "{} Hz",
                f[1]
            );
        }
    }
}
