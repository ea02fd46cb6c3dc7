//! The lazy random road against its specification: spectrum (Eq. 26.1, Table 26.1) by Welch's
//! method, variance = ∫ PSD over the band, isotropic left/right coherence, determinism whatever
//! the order of evaluation, independence of seeds, smoothness across segment boundaries, memory.

use ride_comfort::road::fft::inverse_dft;
use ride_comfort::road::{
    coherence, ClassLevel, Drive, Profile, RandomRoad, RandomRoadSpec, RoadClass, RoadSpectrum,
    SpatialBand,
};

const DX: f64 = 0.025; // sampling of the estimates: Nyquist 20 cycles/m, twice the band's top
const WELCH: usize = 16384; // 409.6 m per Welch segment: resolution 0.0024 cycles/m

fn spec(seed: u64) -> RandomRoadSpec {
    RandomRoadSpec {
        spectrum: RoadClass::C.spectrum(ClassLevel::Mean).unwrap(),
        band: SpatialBand::default(),
        seed,
        track_width: 1.5,
    }
}

/// Both tracks sampled every DX over [0, length).
fn sample(road: &mut RandomRoad, length: f64) -> [Vec<f64>; 2] {
    let n = (length / DX) as usize;
    let mut out = [Vec::with_capacity(n), Vec::with_capacity(n)];
    for i in 0..n {
        let x = i as f64 * DX;
        out[0].push(road.jet(0, x).value());
        out[1].push(road.jet(1, x).value());
    }
    out
}

/// Forward DFT X_k = Σ x_j e^{−2πi jk/N} by the conjugate of the inverse transform.
fn forward(data: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut x: Vec<(f64, f64)> = data.iter().map(|&(r, i)| (r, -i)).collect();
    inverse_dft(&mut x);
    x.into_iter().map(|(r, i)| (r, -i)).collect()
}

/// Welch estimates (Hann window, 50 % overlap), one-sided, per bin k/(WELCH·interval):
/// (S_LL, S_RR, Re S_LR) summed over segments, and the number of segments.
fn welch(tracks: &[Vec<f64>; 2], acc: &mut [(f64, f64, f64)], interval: f64) -> usize {
    let window: Vec<f64> = (0..WELCH)
        .map(|j| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * j as f64 / WELCH as f64).cos())
        .collect();
    let norm = 2.0 * interval / window.iter().map(|w| w * w).sum::<f64>();
    let mut count = 0;
    let mut start = 0;
    while start + WELCH <= tracks[0].len() {
        let packed: Vec<(f64, f64)> = (0..WELCH)
            .map(|j| {
                let w = window[j];
                (w * tracks[0][start + j], w * tracks[1][start + j])
            })
            .collect();
        let z = forward(&packed);
        for (k, a) in acc.iter_mut().enumerate().skip(1) {
            let (p, q) = (z[k], z[WELCH - k]);
            // unpack the two real transforms: L = (Z_k + conj Z_{N−k})/2, R = (Z_k − conj Z_{N−k})/2i
            let l = ((p.0 + q.0) / 2.0, (p.1 - q.1) / 2.0);
            let r = ((p.1 + q.1) / 2.0, (q.0 - p.0) / 2.0);
            a.0 += norm * (l.0 * l.0 + l.1 * l.1);
            a.1 += norm * (r.0 * r.0 + r.1 * r.1);
            a.2 += norm * (l.0 * r.0 + l.1 * r.1);
        }
        count += 1;
        start += WELCH / 2;
    }
    count
}

/// Welch spectra of two 20 km roads (seeds 11 and 12), averaged.
fn estimate() -> (Vec<(f64, f64, f64)>, usize) {
    estimate_of(spec(0).spectrum, &[11, 12], 20_000.0)
}

/// Welch spectra of roads of `spectrum`, one of `length` per seed, averaged.
fn estimate_of(
    spectrum: RoadSpectrum,
    seeds: &[u64],
    length: f64,
) -> (Vec<(f64, f64, f64)>, usize) {
    let mut acc = vec![(0.0, 0.0, 0.0); WELCH / 2];
    let mut count = 0;
    for &seed in seeds {
        let mut road = RandomRoad::new(RandomRoadSpec {
            spectrum,
            ..spec(seed)
        })
        .unwrap();
        count += welch(&sample(&mut road, length), &mut acc, DX);
    }
    for a in acc.iter_mut() {
        a.0 /= count as f64;
        a.1 /= count as f64;
        a.2 /= count as f64;
    }
    (acc, count)
}

/// Third-octave bands from 0.02 to 8 cycles/m (away from the band's edges, where the sharp cut
/// meets the window's leakage): bins inside [f, f·2^(1/3)).
fn bands() -> Vec<(usize, usize)> {
    let df = 1.0 / (WELCH as f64 * DX);
    let mut out = Vec::new();
    let mut f = 0.02;
    while f * 2f64.powf(1.0 / 3.0) <= 8.0 {
        let (a, b) = (
            (f / df).ceil() as usize,
            (f * 2f64.powf(1.0 / 3.0) / df) as usize,
        );
        if b > a {
            out.push((a, b));
        }
        f *= 2f64.powf(1.0 / 3.0);
    }
    out
}

/// PSD and coherence from one pair of long estimates (the expensive part, done once).
#[test]
fn spectrum_and_coherence_match_the_model() {
    let (acc, count) = estimate();
    let target = spec(0);
    let df = 1.0 / (WELCH as f64 * DX);
    for (a, b) in bands() {
        let bins = (b - a) as f64;
        // Each bin of a Welch average of K Hann segments at 50 % overlap is χ² with about
        // 2K·0.95 degrees of freedom; neighbouring Hann bins are correlated (about half as many
        // independent ones): relative standard error ≈ sqrt(2/(0.95 K·bins)). Tolerance: 4 of
        // them, plus 3 % for the Hann window's bias on a slope of n⁻² over a 2.4e-3 bin.
        let tolerance = 4.0 * (2.0 / (0.95 * count as f64 * bins)).sqrt() + 0.03;
        let (mut got, mut want, mut cross, mut model) = (0.0, 0.0, 0.0, 0.0);
        for (k, a) in acc.iter().enumerate().take(b).skip(a) {
            let n = k as f64 * df;
            got += 0.5 * (a.0 + a.1);
            want += target.spectrum.spatial_psd(n);
            cross += a.2 / (a.0 * a.1).sqrt();
            model += coherence::isotropic(2.0, n, target.track_width);
        }
        let ratio = got / want;
        assert!(
            (ratio - 1.0).abs() < tolerance,
            "PSD at {:.3} cycles/m: estimate/Eq. 26.1 = {ratio:.4}, tolerance {tolerance:.4}",
            a as f64 * df
        );
        // The coherence estimate's error is about (1 − γ²)/sqrt(dof) per bin; the same 4-sigma
        // budget, plus 0.02 for the bias of Welch coherence estimates (≈ 1/K).
        let (cross, model) = (cross / bins, model / bins);
        let tol = 4.0 * (1.0 - model * model) * (2.0 / (0.95 * count as f64 * bins)).sqrt() + 0.02;
        assert!(
            (cross - model).abs() < tol,
            "coherence at {:.3} cycles/m: {cross:.4} against the isotropic {model:.4} (tol {tol:.4})",
            a as f64 * df
        );
    }
}

/// The synthesis realises the band's variance exactly (Σσ² = ∫S̄ dn), and a long road's mean
/// square approaches it. The mean square of 2 × 20 km of a road dominated by 100 m waves has a
/// relative standard error of about sqrt(2/(2·length·Δn_eff)) with Δn_eff ≈ 0.01 cycles/m (the
/// equivalent bandwidth of c n⁻² on [0.01, 10]): 0.07; tolerance 4 of them.
#[test]
fn variance_is_the_integral_of_the_psd() {
    for spectrum in [
        RoadClass::C.spectrum(ClassLevel::Mean).unwrap(),
        RoadSpectrum::two_slope(1e-6, 2.0, 1.0 / 6.0, 1.37),
        RoadSpectrum::single(3e-6, 2.5),
    ] {
        let mut s = spec(3);
        s.spectrum = spectrum;
        let road = RandomRoad::new(s).unwrap();
        let exact = spectrum.variance(s.band);
        let realised = road.synthesised_variance();
        assert!((realised - exact).abs() < 1e-12 * exact, "{spectrum:?}");
    }
    let mut sum = 0.0;
    let mut n = 0;
    for seed in [21, 22] {
        // The left track only (the right one has the same variance, and sampling is the cost).
        let mut road = RandomRoad::new(spec(seed)).unwrap();
        let count = (20_000.0 / DX) as usize;
        sum += (0..count)
            .map(|i| road.jet(0, i as f64 * DX).value().powi(2))
            .sum::<f64>();
        n += count;
    }
    let mean_square = sum / n as f64;
    let exact = spec(0).spectrum.variance(SpatialBand::default());
    assert!(
        (mean_square / exact - 1.0).abs() < 0.28,
        "mean square {mean_square:e} against {exact:e}"
    );
}

/// Same seed, same bits, whatever the order the road is evaluated in; the cache is bounded.
#[test]
fn same_seed_same_road_in_any_order() {
    let xs: Vec<f64> = (0..4000).map(|i| i as f64 * 1.37 + 0.011).collect();
    let mut forward = RandomRoad::new(spec(5)).unwrap();
    let ahead: Vec<_> = xs.iter().map(|&x| forward.jet(1, x)).collect();
    let mut jumping = RandomRoad::new(spec(5)).unwrap();
    // visit far away first, then backwards
    jumping.jet(0, 1.0e6);
    for (x, want) in xs.iter().zip(&ahead).rev() {
        assert_eq!(jumping.jet(1, *x), *want, "x = {x}");
    }
    let mut other = RandomRoad::new(spec(6)).unwrap();
    assert_ne!(other.jet(0, 10.0), forward.jet(0, 10.0));
}

/// Different seeds give uncorrelated roads. The slope has a flat spectrum (n⁻² height), so its
/// samples over 20 km are nearly independent every 0.05 m: the correlation's standard error is
/// about 1/sqrt(400000) = 0.0016; bound 0.01. The heights, dominated by 100 m waves (about 400
/// independent values), bound 0.25 (5 standard errors).
#[test]
fn different_seeds_are_uncorrelated() {
    let (mut a, mut b) = (
        RandomRoad::new(spec(31)).unwrap(),
        RandomRoad::new(spec(32)).unwrap(),
    );
    let n = 400_000;
    let mut sums = [0.0f64; 6];
    for i in 0..n {
        let x = i as f64 * 0.05;
        let (ja, jb) = (a.jet(0, x), b.jet(0, x));
        sums[0] += ja.0[0] * jb.0[0];
        sums[1] += ja.0[0] * ja.0[0];
        sums[2] += jb.0[0] * jb.0[0];
        sums[3] += ja.0[1] * jb.0[1];
        sums[4] += ja.0[1] * ja.0[1];
        sums[5] += jb.0[1] * jb.0[1];
    }
    let height = sums[0] / (sums[1] * sums[2]).sqrt();
    let slope = sums[3] / (sums[4] * sums[5]).sqrt();
    assert!(height.abs() < 0.25, "height correlation {height}");
    assert!(slope.abs() < 0.01, "slope correlation {slope}");
}

/// C² everywhere: at the segment joins h, h', h'' agree from both sides, and h' and h'' are
/// the derivatives of h and h' (central differences, step ε = 1e-5 m: truncation error
/// h''' ε²/6 ≈ 1e-9 for |h'''| up to 60 m⁻², round-off 1e-16·|h|/ε ≈ 2e-13; bounds 1e-7 on
/// the slope, 1e-5 on the curvature).
#[test]
fn smooth_across_segment_joins() {
    let mut road = RandomRoad::new(spec(8)).unwrap();
    let half = road.segment_length() / 2.0;
    for k in 1..5 {
        let x = k as f64 * half;
        let (before, after) = (road.jet(0, x - 1e-9), road.jet(0, x + 1e-9));
        let scale = [1e-2, 1e-1, 10.0];
        for (order, scale) in scale.iter().enumerate() {
            let jump = (before.0[order] - after.0[order]).abs();
            assert!(jump < 1e-6 * scale, "order {order} jumps by {jump} at {x}");
        }
        for x in [x - 0.3, x + 0.1, x + 17.0] {
            let eps = 1e-5;
            let (m, p, c) = (road.jet(1, x - eps), road.jet(1, x + eps), road.jet(1, x));
            let slope = (p.0[0] - m.0[0]) / (2.0 * eps);
            let curvature = (p.0[1] - m.0[1]) / (2.0 * eps);
            assert!(
                (slope - c.0[1]).abs() < 1e-6 * 0.1,
                "slope at {x}: {slope} vs {}",
                c.0[1]
            );
            assert!(
                (curvature - c.0[2]).abs() < 1e-6 * 10.0,
                "curvature at {x}: {curvature} vs {}",
                c.0[2]
            );
        }
    }
}

/// Refusals: empty band, too wide a band, negative track, non-physical spectrum.
#[test]
fn bad_parameters_are_refused() {
    let mut s = spec(1);
    s.band = SpatialBand {
        low: 1.0,
        high: 0.5,
    };
    assert!(RandomRoad::new(s).unwrap_err().contains("band"));
    s.band = SpatialBand {
        low: 1e-5,
        high: 100.0,
    };
    assert!(RandomRoad::new(s).unwrap_err().contains("too wide"));
    let mut s = spec(1);
    s.track_width = -1.0;
    assert!(RandomRoad::new(s).unwrap_err().contains("track width"));
    let mut s = spec(1);
    s.spectrum = RoadSpectrum::single(-1.0, 2.0);
    assert!(RandomRoad::new(s).is_err());
}

/// The height seen in time at V = 12.5 m/s (sampled every 2 ms by a drive: the front-left
/// wheel) has the PSD S(f) = S̄(f/V)/V of Eq. 26.3, in third-octave bands 0.25–100 Hz (the
/// spatial bands above times V); 20 km of one seed: half the averages of the spatial test, the
/// same statistical budget.
#[test]
fn time_domain_psd_follows_eq_26_3() {
    let (speed, dt) = (12.5, 0.002);
    let road = RandomRoad::new(spec(41)).unwrap();
    let mut drive = Drive::new(Profile::Random(Box::new(road)), [0.0; 4], 1.5);
    let n = (20_000.0 / (speed * dt)) as usize;
    let mut tracks = [Vec::with_capacity(n), Vec::with_capacity(n)];
    for _ in 0..n {
        tracks[0].push(drive.wheel(0, 0).value());
        tracks[1].push(drive.wheel(0, 1).value());
        drive.advance(speed, 0.0, dt).unwrap();
    }
    let mut acc = vec![(0.0, 0.0, 0.0); WELCH / 2];
    let count = welch(&tracks, &mut acc, dt);
    let target = spec(0).spectrum;
    let df = 1.0 / (WELCH as f64 * dt);
    for (a, b) in bands() {
        let bins = (b - a) as f64;
        let tolerance = 4.0 * (2.0 / (0.95 * count as f64 * bins)).sqrt() + 0.03;
        let (mut got, mut want) = (0.0, 0.0);
        for (k, e) in acc.iter().enumerate().take(b).skip(a) {
            let f = k as f64 * df;
            got += 0.5 * (e.0 + e.1) / count as f64;
            want += target.temporal_psd_hz(f, speed);
        }
        let ratio = got / want;
        assert!(
            (ratio - 1.0).abs() < tolerance,
            "S(f) at {:.3} Hz: estimate/Eq. 26.3 = {ratio:.4}, tolerance {tolerance:.4}",
            a as f64 * df
        );
    }
}

/// Memory does not grow with distance and stays well under 1 MB (issue 9; one band on 65536
/// samples needed 12.6 MB): two axles 2.66 m apart over 2 km of the default band, in 10
/// octave sub-bands of 256 samples, 4 segments kept each (⌈2.66/(L/2)⌉ + 3 for the top one).
#[test]
fn memory_is_bounded_and_small() {
    let road = RandomRoad::new(spec(3)).unwrap();
    assert_eq!(road.sub_bands(), 10);
    let mut drive = Drive::new(Profile::Random(Box::new(road)), [0.0, 2.66, 0.0, 0.0], 1.5);
    let (mut peak, mut most) = (0, 0);
    for step in 0..200_000 {
        drive.distance = step as f64 * 0.01;
        for axle in 0..2 {
            drive.axle(axle);
        }
        if let Profile::Random(road) = &drive.profile {
            let (now, bound) = road.cache_bytes();
            assert!(now <= bound);
            (peak, most) = (peak.max(now), bound);
        }
    }
    let segment = 2 * 256 * 3 * 8;
    assert_eq!(most, 10 * 4 * segment);
    assert!(peak > 10 * 2 * segment && peak <= most, "{peak} bytes");
    eprintln!("road samples in memory: at most {most} bytes, {peak} used");
}

/// Welch's PSD and coherence for the other forms of Eq. 26.2: a single slope n = 2.5 and the
/// two-slope road (exponent 2 below 1/6 cycles/m, 1.37 above; the old ISO proposal). One
/// 16 km road of two seeds each (about 10 s for both). Same budget as
/// spectrum_and_coherence_match_the_model, with the Hann bias scaled to the local exponent w
/// (the window's bias on c n^-w grows as w(w + 1), 3 % at w = 2); the coherence against the
/// isotropic model with the local exponent (the two-slope branch of `coherence::isotropic`).
#[test]
fn other_exponents_and_the_two_slope_form_by_welch() {
    for spectrum in [
        RoadSpectrum::single(3e-6, 2.5),
        RoadSpectrum::two_slope(1e-6, 2.0, 1.0 / 6.0, 1.37),
    ] {
        let (acc, count) = estimate_of(spectrum, &[31, 32], 8_000.0);
        let df = 1.0 / (WELCH as f64 * DX);
        let local = |n: f64| {
            if n <= spectrum.break_frequency {
                spectrum.exponent
            } else {
                spectrum.high_exponent
            }
        };
        for (a, b) in bands() {
            let bins = (b - a) as f64;
            let w = local(a as f64 * df);
            let sigma = (2.0 / (0.95 * count as f64 * bins)).sqrt();
            let tolerance = 4.0 * sigma + 0.03 * w * (w + 1.0) / 6.0;
            let (mut got, mut want, mut cross, mut model) = (0.0, 0.0, 0.0, 0.0);
            for (k, e) in acc.iter().enumerate().take(b).skip(a) {
                let n = k as f64 * df;
                got += 0.5 * (e.0 + e.1);
                want += spectrum.spatial_psd(n);
                cross += e.2 / (e.0 * e.1).sqrt();
                model += coherence::isotropic(local(n), n, 1.5);
            }
            let ratio = got / want;
            assert!(
                (ratio - 1.0).abs() < tolerance,
                "{spectrum:?}: PSD at {:.3} cycles/m: estimate/Eq. 26.2 = {ratio:.4}, tolerance {tolerance:.4}",
                a as f64 * df
            );
            let (cross, model) = (cross / bins, model / bins);
            let tol = 4.0 * (1.0 - model * model) * sigma + 0.02;
            assert!(
                (cross - model).abs() < tol,
                "{spectrum:?}: coherence at {:.3} cycles/m: {cross:.4} against {model:.4} (tol {tol:.4})",
                a as f64 * df
            );
        }
    }
}
