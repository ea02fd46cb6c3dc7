//! The two refinements of the response spectra the CLI applies (`analysis::iso`): the ISO 2631-1
//! weighted r.m.s. a_w = √∫|W|²|H|²S dω of each weighted output against quadratures written
//! here, and the isotropic left/right coherence in the slope PSD of the roll models against a
//! numerical integral of the isotropic road's definition.

use std::f64::consts::PI;

mod common;

use common::analysis::{class_c, model, simpson_ln};
use ride_comfort::analysis::iso::assigned_weighting;
use ride_comfort::analysis::response::harmonic;
use ride_comfort::analysis::{rms, Complex, Hooks, RoadCase, RELATIVE_TOLERANCE};
use ride_comfort::comfort::Weighting;
use ride_comfort::road::RoadSpectrum;

/// QuarterCar1DOF (Example 26.1's car, non-default damping) on class C at 20 and 35 m/s: the
/// library's a_rms and a_w of body.a equal √∫|H|²S dω and √∫|Wk|²|H|²S dω with the closed-form
/// body inertance H = −ω²(K + iωc)/(K − ω²m + iωc), S = 2πcVω⁻² (Eq. 26.30, errata) and
/// |Wk| from `Weighting::magnitude` (ISO 2631-1 Annex A), by a Simpson rule of 4e5 panels in
/// ln ω (error ~ h⁴ f'''' ~ 1e-14 relative): 1e-7 relative, the library's 1e-8 on the mean
/// square plus margin. Sanity: |Wk| ≤ 1.06 everywhere (1.0545 near 6 Hz), and a 1-DOF car's body acceleration
/// lives near its 1.6 Hz mode where |Wk| ≈ 0.5, so a_w < a_rms; the ratio lies between
/// the smallest and largest |Wk| over the band (0.25-100 Hz at 25 m/s).
#[test]
fn quarter_car_a_w_equals_an_independent_quadrature() {
    let (m_s, k, c) = (250.0, 25_000.0, 1800.0);
    let m = model("QuarterCar1DOF", &[("damping_coefficient", c)]);
    assert_eq!(m.value("sprung_mass"), Some(m_s));
    assert_eq!(m.value("spring_stiffness"), Some(k));
    let hooks = Hooks {
        weighting: Some(&assigned_weighting),
        ..Hooks::default()
    };
    let max_wk = (0..20_000)
        .map(|i| Weighting::Wk.magnitude(0.01 * 1.0005f64.powi(i)))
        .fold(0.0, f64::max);
    assert!(max_wk < 1.06, "max |Wk| = {max_wk}");
    for speed in [20.0, 35.0] {
        let case = class_c(&m, speed, 1.48);
        let values = rms(&m, &case, &hooks, RELATIVE_TOLERANCE).unwrap();
        let body = m.output_index("body.a").unwrap();
        let (a_rms, a_w) = (values.rms[body], values.weighted[body].unwrap());
        let coefficient = case.spectrum.coefficient;
        let inertance = |w: f64| {
            let num = Complex::new(k, w * c) * (-w * w);
            (num / Complex::new(k - w * w * m_s, w * c)).norm_sqr()
        };
        let road = |w: f64| 2.0 * PI * coefficient * speed / (w * w);
        let band = case.omega_band();
        let plain = simpson_ln(|w| inertance(w) * road(w), band, 400_000).sqrt();
        let weighted = simpson_ln(
            |w| Weighting::Wk.magnitude(w / (2.0 * PI)).powi(2) * inertance(w) * road(w),
            band,
            400_000,
        )
        .sqrt();
        assert!((a_rms / plain - 1.0).abs() < 1e-7, "{a_rms} vs {plain}");
        assert!((a_w / weighted - 1.0).abs() < 1e-7, "{a_w} vs {weighted}");
        let (f1, f2) = (band.0 / (2.0 * PI), band.1 / (2.0 * PI));
        let grid: Vec<f64> = (0..=2000)
            .map(|i| Weighting::Wk.magnitude(f1 * (f2 / f1).powf(i as f64 / 2000.0)))
            .collect();
        let (lo, hi) = grid
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
        let ratio = a_w / a_rms;
        assert!(
            ratio < 1.0 && ratio > lo && ratio < hi,
            "{ratio} ({lo}, {hi})"
        );
    }
}

/// HalfCarPitch4DOF: every output gets its issue-10 weighting (seat.a and body.a Wk,
/// body.pitch_acceleration We, nothing else), and each a_w equals the quadrature here of
/// |W|²|H_front + H_rear e^{−iωl/V}|² S over the band (the profile met by the rear axle l/V
/// later, Eq. 26.95), with the library's harmonic H: 1e-7 relative. We falls as 1/f above
/// 1 Hz, so the pitch a_w is well below its r.m.s.
#[test]
fn half_car_a_w_per_output_equals_an_independent_quadrature() {
    let m = model("HalfCarPitch4DOF", &[]);
    let case = class_c(&m, 25.0, 1.48);
    let hooks = Hooks {
        weighting: Some(&assigned_weighting),
        ..Hooks::default()
    };
    let values = rms(&m, &case, &hooks, RELATIVE_TOLERANCE).unwrap();
    let expected = [
        ("seat.a", Weighting::Wk),
        ("body.a", Weighting::Wk),
        ("body.pitch_acceleration", Weighting::We),
    ];
    for (k, o) in m.outputs.iter().enumerate() {
        let w = expected.iter().find(|e| e.0 == o.name).map(|e| e.1);
        assert_eq!(values.weighting[k], w, "{}", o.name);
    }
    let tau = case.wheelbase / case.speed;
    assert!(
        tau > 0.05,
        "the half car's own wheelbase: {}",
        case.wheelbase
    );
    for (name, w) in expected {
        let k = m.output_index(name).unwrap();
        let integrand = |omega: f64| {
            let h = harmonic(&m, omega).unwrap();
            let profile =
                h.outputs[(k, 0)] + h.outputs[(k, 1)] * Complex::from_polar(1.0, -omega * tau);
            w.magnitude(omega / (2.0 * PI)).powi(2)
                * profile.norm_sqr()
                * case.spectrum.temporal_psd_rad(omega, case.speed)
        };
        let a_w = simpson_ln(integrand, case.omega_band(), 200_000).sqrt();
        let got = values.weighted[k].unwrap();
        assert!((got / a_w - 1.0).abs() < 1e-7, "{name}: {got} vs {a_w}");
    }
    let pitch = m.output_index("body.pitch_acceleration").unwrap();
    assert!(values.weighted[pitch].unwrap() < 0.5 * values.rms[pitch]);
}

/// γ(z) of the isotropic road for the ISO exponent w = 2 from its definition: the 2-D
/// spectrum ∝ |κ|^{−(w+1)} = (n² + m²)^{−3/2} integrated along the transverse wavenumber m
/// with and without the phase of the track distance B, γ = ∫(n²+m²)^{−3/2} cos(2πmB) dm /
/// ∫(n²+m²)^{−3/2} dm = ∫₀^∞ cos(z s)(1 + s²)^{−3/2} ds, z = 2πnB (m = n s). Simpson with
/// h = 0.004 to s = 2000 (the tail is below 1/(2·2000²) = 1.25e-7).
fn gamma_by_quadrature(z: f64) -> f64 {
    let (end, panels) = (2000.0, 500_000);
    let h = end / panels as f64;
    let f = |s: f64| (z * s).cos() / (1.0 + s * s).powf(1.5);
    let mut sum = f(0.0) + f(end);
    for i in 1..panels {
        sum += f(h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

/// The slope input of the roll models. Two tracks t apart with equal PSDs S and
/// cross-spectrum S_LR = γ S (real: the isotropic road, Dodds & Robson 1973): the slope
/// α = (h_L − h_R)/t has the autocorrelation (R_LL + R_RR − R_LR − R_RL)/t², so
/// S_α = (S + S − 2 Re S_LR)/t² = 2S(1 − γ)/t². `RoadCase::input_psd` with the CLI's isotropic
/// coherence equals this with γ from the quadrature above, at spatial frequencies where z runs
/// from 0.01 to 15, to 2e-6 of 2S/t² (the quadrature's tail and step).
#[test]
fn slope_psd_is_two_s_one_minus_gamma_over_t_squared() {
    let m = model("Roll1DOF", &[]);
    for track in [1.2, 1.48, 1.9] {
        let case = class_c(&m, 20.0, track);
        let coherence = |n: f64| case.isotropic_coherence(n);
        let hooks = Hooks {
            coherence: Some(&coherence),
            ..Hooks::default()
        };
        for z in [0.01, 0.1, 0.5, 1.0, 2.0, 4.0, 8.0, 15.0] {
            let n = z / (2.0 * PI * track);
            let omega = 2.0 * PI * n * case.speed;
            let s = case.spectrum.temporal_psd_rad(omega, case.speed);
            let expected = 2.0 * s * (1.0 - gamma_by_quadrature(z)) / (track * track);
            let got = case.input_psd(&m, omega, &hooks);
            let scale = 2.0 * s / (track * track);
            assert!(
                (got - expected).abs() < 2e-6 * scale,
                "t = {track}, z = {z}: {got} vs {expected}"
            );
        }
    }
}

/// Roll1DOF and Roll3DOF on class C at 20 m/s with the isotropic coherence: every r.m.s. is
/// finite; the passenger's a_rms is below the one with independent tracks (1 − γ < 1) and
/// changes with the track (more than 2 % between 1.2, 1.48 and 1.9 m); the rear axle's
/// slope is the front's l/V later, so the weighted a_w (Wd), which lives at the roll mode,
/// depends on the wheelbase too (the unweighted one is dominated by the band's upper end, where
/// the tracks are independent and the delay averages out).
#[test]
fn roll_rms_with_the_coherence_is_finite_and_depends_on_the_track() {
    for id in ["Roll1DOF", "Roll3DOF"] {
        let m = model(id, &[]);
        let passenger = m.output_index("passenger.lateral_acceleration").unwrap();
        let mut last: Option<f64> = None;
        for track in [1.2, 1.48, 1.9] {
            let case = class_c(&m, 20.0, track);
            let coherence = |n: f64| case.isotropic_coherence(n);
            let hooks = Hooks {
                coherence: Some(&coherence),
                weighting: Some(&assigned_weighting),
            };
            let with = rms(&m, &case, &hooks, RELATIVE_TOLERANCE).unwrap();
            let without = rms(&m, &case, &Hooks::default(), RELATIVE_TOLERANCE).unwrap();
            assert!(with.converged && with.rms.iter().all(|r| r.is_finite()));
            let a = with.rms[passenger];
            assert!(a > 0.0 && a < without.rms[passenger], "{id} t = {track}");
            assert_eq!(with.weighting[passenger], Some(Weighting::Wd));
            if let Some(before) = last {
                assert!((a / before - 1.0).abs() > 0.02, "{id}: {a} vs {before}");
            }
            last = Some(a);
            let longer = RoadCase {
                wheelbase: 3.5,
                ..case
            };
            let other = rms(&m, &longer, &hooks, RELATIVE_TOLERANCE).unwrap();
            let weighted = |v: &ride_comfort::analysis::RmsValues| v.weighted[passenger].unwrap();
            assert!(
                (weighted(&other) / weighted(&with) - 1.0).abs() > 0.02,
                "{id}: wheelbase"
            );
        }
    }
}

/// The spectrum's branch picks the exponent of the coherence (two-slope roads, Eq. 26.2).
#[test]
fn coherence_uses_the_local_exponent() {
    let m = model("Roll1DOF", &[]);
    let case = RoadCase {
        spectrum: RoadSpectrum::two_slope(4e-6, 2.0, 0.5, 1.5),
        ..class_c(&m, 20.0, 1.5)
    };
    let iso = |w: f64, n: f64| ride_comfort::road::coherence::isotropic(w, n, 1.5);
    assert_eq!(case.isotropic_coherence(0.2), iso(2.0, 0.2));
    assert_eq!(case.isotropic_coherence(0.8), iso(1.5, 0.8));
}
