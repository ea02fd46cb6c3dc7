//! A lazily generated ISO 8608 random road on two tracks.
//!
//! Method (documented in docs/road.md):
//! - The band [n_low, n_high] is split into m = ⌈log₂(n_high/n_low)⌉ sub-bands of equal ratio
//!   r = (n_high/n_low)^(1/m) ≤ 2. Each sub-band [e_j, e_{j+1}] is realised on its own: its own
//!   sample spacing Δx_j = 1/(4 e_{j+1}) and segment length L_j = N Δx_j = 64/e_{j+1} ≥ 32/e_j
//!   with N = 256 samples (32 bins of 1/L_j per octave), so that every sub-band needs only N
//!   samples per segment whatever the band's width. The road is the sum of the sub-bands (independent random
//!   numbers: their PSDs add up to the band's).
//! - A sub-band is cut into overlapping segments of length L, one every L/2. Segment s is a
//!   periodic realisation Σ_k (a_k cos 2π n_k ξ + b_k sin 2π n_k ξ) on the bins n_k = k/L, with
//!   a_k, b_k independent normal numbers keyed by (seed, sub-band and track, s, k)
//!   (counter-based, `rng`), of variance σ_k² = ∫ S̄(n) dn over the bin
//!   [n_k − 1/2L, n_k + 1/2L] ∩ sub-band (Eq. 26.1, `spectrum`). Outside the sub-band the
//!   amplitudes are zero: Σ σ_k² over all sub-bands is the variance of the band exactly
//!   (`RoadSpectrum::variance`).
//! - The right track's amplitudes are γ_k·(left) + √(1 − γ_k²)·(independent), with γ the
//!   isotropic-road coherence (`coherence`), so the cross-spectrum is γ S̄.
//! - Height, slope and curvature are sampled by three inverse FFTs (the exact derivatives of the
//!   series) at Δx and interpolated by quintic Hermite polynomials (C², height, slope and
//!   curvature exact at the samples).
//! - At any x two segments overlap; the sub-band is cos θ·(older) + sin θ·(newer),
//!   θ = π/2·q(u) with u ∈ [0, 1) across the overlap and q the C² smoothstep 10u³ − 15u⁴ + 6u⁵.
//!   cos² + sin² = 1 keeps the variance at every point; the slow modulation only decorrelates
//!   lags comparable to L/2 (16 or more wavelengths of the sub-band's lowest frequency). The road is C²
//!   everywhere.
//! - Segments are generated when first needed and kept in a cache per sub-band (the two that
//!   overlap at any x and one more, plus room for axles behind each other, `reserve_span`):
//!   memory is bounded (Σ capacity·2·N·3 numbers: 0.37 MB for the default band and one axle,
//!   0.49 MB for two axles 2.66 m apart, was 12.6 MB with one band on 65536 samples) and the
//!   cost per metre does not depend on the distance driven. Every value is a pure function of
//!   (parameters, seed, x): the same bits whatever the order of evaluation.

use super::coherence;
use super::fft::{inverse_dft, Complex};
use super::jet::Jet;
use super::rng::normal_pair;
use super::spectrum::{RoadSpectrum, SpatialBand};
use std::f64::consts::PI;
use std::sync::Arc;

/// Segments kept in memory per sub-band when all the wheels are at one x: the two that overlap
/// there, and one more (see `reserve_span` for axles behind each other).
const CACHE: usize = 3;
/// Most segments kept per sub-band, whatever the span of the axles.
const MAX_CACHE: usize = 64;
/// Samples per segment: 32 bins of 1/L per octave (L = 64/e_{j+1}), so that the realised PSD is
/// smooth on the scale of a third of an octave.
const SAMPLES: usize = 256;
/// Samples per shortest wavelength of a sub-band (quintic Hermite with exact h, h', h'': the
/// height is interpolated to 3e-4 of the amplitude of a component at e_{j+1}).
const PER_WAVELENGTH: f64 = 4.0;
/// At most this many sub-bands (a band ratio n_high/n_low up to 2²⁰).
const MAX_SUB_BANDS: usize = 20;

/// The parameters of a random road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomRoadSpec {
    pub spectrum: RoadSpectrum,
    pub band: SpatialBand,
    pub seed: u64,
    /// Distance between the left and right wheel tracks \[m\] (0: identical tracks).
    pub track_width: f64,
}

/// Samples of one segment: per track, (h, h', h'') at each of the N points.
struct Segment {
    tracks: [Vec<[f64; 3]>; 2],
}

/// One sub-band of the road: its spectrum per bin, and the cache of generated segments.
#[derive(Clone)]
struct SubBand {
    /// Streams 2·stream and 2·stream + 1 of the random numbers (left and right track).
    stream: u64,
    dx: f64,
    /// (σ_k, γ_k) per bin k = 0..N/2.
    bins: Vec<(f64, f64)>,
    cache: Vec<(i64, Arc<Segment>)>,
    /// Segments kept at most.
    capacity: usize,
}

/// The road: the sum of its sub-bands.
#[derive(Clone)]
pub struct RandomRoad {
    spec: RandomRoadSpec,
    bands: Vec<SubBand>,
}

impl std::fmt::Debug for RandomRoad {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.debug_struct("RandomRoad")
            .field("spec", &self.spec)
            .field("sub_bands", &self.bands.len())
            .finish()
    }
}

impl RandomRoad {
    pub fn new(spec: RandomRoadSpec) -> Result<RandomRoad, String> {
        spec.spectrum.validate()?;
        spec.band.validate()?;
        if !(spec.track_width.is_finite() && spec.track_width >= 0.0) {
            return Err(format!(
                "the track width must be finite and not negative, got {} m",
                spec.track_width
            ));
        }
        let ratio = spec.band.high / spec.band.low;
        let count = libm::ceil(libm::log2(ratio) - 1e-12).max(1.0);
        if count > MAX_SUB_BANDS as f64 {
            return Err(format!(
                "the spatial band [{}, {}] cycles/m is too wide: at most a ratio of 2^{MAX_SUB_BANDS} between its ends",
                spec.band.low, spec.band.high
            ));
        }
        let count = count as usize;
        let edge = |j: usize| match j {
            0 => spec.band.low,
            j if j == count => spec.band.high,
            j => spec.band.low * libm::pow(ratio, j as f64 / count as f64),
        };
        let bands = (0..count)
            .map(|j| {
                let band = SpatialBand {
                    low: edge(j),
                    high: edge(j + 1),
                };
                let dx = 1.0 / (PER_WAVELENGTH * band.high);
                SubBand {
                    stream: j as u64,
                    dx,
                    bins: bin_table(&spec, band, SAMPLES as f64 * dx, SAMPLES),
                    cache: Vec::with_capacity(CACHE),
                    capacity: CACHE,
                }
            })
            .collect();
        Ok(RandomRoad { spec, bands })
    }

    pub fn spec(&self) -> &RandomRoadSpec {
        &self.spec
    }

    /// The longest segment length L \[m\] (the lowest sub-band's; the others join elsewhere).
    pub fn segment_length(&self) -> f64 {
        self.bands[0].length()
    }

    /// Keeps enough segments for wheels spread over `span` metres (the axles' offsets) to be
    /// read one after the other without generating a segment twice: ⌈span/(L/2)⌉ + 3 per
    /// sub-band, at most `MAX_CACHE`.
    pub fn reserve_span(&mut self, span: f64) {
        for band in &mut self.bands {
            let extra = (span.max(0.0) / (band.length() / 2.0)).ceil();
            band.capacity = (CACHE as f64 + extra).min(MAX_CACHE as f64) as usize;
        }
    }

    /// Number of sub-bands.
    pub fn sub_bands(&self) -> usize {
        self.bands.len()
    }

    /// Σ σ_k²: the variance the synthesis realises \[m²\].
    pub fn synthesised_variance(&self) -> f64 {
        self.bands
            .iter()
            .flat_map(|b| b.bins.iter())
            .map(|(s, _)| s * s)
            .sum()
    }

    /// Bytes of road samples in memory now, and at most (every cache full).
    pub fn cache_bytes(&self) -> (usize, usize) {
        let segment = 2 * SAMPLES * std::mem::size_of::<[f64; 3]>();
        let now = self.bands.iter().map(|b| b.cache.len()).sum::<usize>();
        let most = self.bands.iter().map(|b| b.capacity).sum::<usize>();
        (now * segment, most * segment)
    }

    /// Height and its x-derivatives on track `track` (0 left, 1 right) at distance `x` \[m\].
    pub fn jet(&mut self, track: usize, x: f64) -> Jet {
        self.jets(x)[track]
    }

    /// The jets of both tracks at `x` (one look-up of the segments for both).
    pub fn jets(&mut self, x: f64) -> [Jet; 2] {
        let seed = self.spec.seed;
        let mut sum = [Jet::ZERO; 2];
        for band in &mut self.bands {
            let [left, right] = band.jets(seed, x);
            sum = [sum[0] + left, sum[1] + right];
        }
        sum
    }
}

impl SubBand {
    fn length(&self) -> f64 {
        SAMPLES as f64 * self.dx
    }

    fn jets(&mut self, seed: u64, x: f64) -> [Jet; 2] {
        let half = self.length() / 2.0;
        let interval = (x / half).floor();
        let k = interval as i64;
        let u = x / half - interval;
        let older = self.segment(seed, k - 1);
        let newer = self.segment(seed, k);
        let (cos, sin) = fade_angle(u, half).cos_sin();
        let (local_old, local_new) = (x - (k - 1) as f64 * half, x - k as f64 * half);
        [0, 1].map(|track| {
            let a = self.interpolate(&older, track, local_old);
            let b = self.interpolate(&newer, track, local_new);
            cos * a + sin * b
        })
    }

    /// Quintic Hermite interpolation in segment `seg` at local coordinate `local` ∈ [0, L).
    fn interpolate(&self, seg: &Segment, track: usize, local: f64) -> Jet {
        let xi = (local / self.dx).max(0.0);
        let j = (xi.floor() as usize).min(SAMPLES - 1);
        let t = xi - j as f64;
        let data = &seg.tracks[track];
        let (p, q) = (data[j], data[(j + 1) % SAMPLES]);
        quintic(p, q, self.dx, t)
    }

    fn segment(&mut self, seed: u64, index: i64) -> Arc<Segment> {
        if let Some(pos) = self.cache.iter().position(|(i, _)| *i == index) {
            if pos + 1 != self.cache.len() {
                let entry = self.cache.remove(pos);
                self.cache.push(entry);
            }
        } else {
            if self.cache.len() >= self.capacity {
                self.cache.remove(0);
            }
            let seg = Arc::new(self.generate(seed, index));
            self.cache.push((index, seg));
        }
        self.cache.last().unwrap().1.clone()
    }

    /// Segment `index`: random amplitudes, then h, h', h'' by inverse FFTs, both tracks in one
    /// complex transform (left in the real part, right in the imaginary part).
    fn generate(&self, seed: u64, index: i64) -> Segment {
        let n = SAMPLES;
        let length = self.length();
        let (left_stream, right_stream) = (2 * self.stream, 2 * self.stream + 1);
        let mut spectrum = vec![((0.0, 0.0), (0.0, 0.0)); n / 2];
        for (k, &(sigma, gamma)) in self.bins.iter().enumerate().skip(1) {
            if sigma == 0.0 {
                continue;
            }
            let (a, b) = normal_pair(seed, left_stream, index, k as u64);
            let (c, d) = normal_pair(seed, right_stream, index, k as u64);
            let mix = (1.0 - gamma * gamma).max(0.0).sqrt();
            // one-sided coefficient C = (a − i b)σ of Re Σ C e^{+i2πkj/N}
            let left = (sigma * a, -sigma * b);
            let right = (
                sigma * (gamma * a + mix * c),
                -sigma * (gamma * b + mix * d),
            );
            spectrum[k] = (left, right);
        }
        // The three transforms in three zeroed blocks of one buffer, then both tracks' samples
        // written once (no zeroed copies to fill in: set-up, issue 13).
        let mut samples = vec![(0.0, 0.0); 3 * n];
        for (order, buffer) in samples.chunks_exact_mut(n).enumerate() {
            for (k, &(left, right)) in spectrum.iter().enumerate().skip(1) {
                let w = 2.0 * PI * k as f64 / length;
                let factor = [(1.0, 0.0), (0.0, w), (-w * w, 0.0)][order];
                let (l, r) = (cmul(left, factor), cmul(right, factor));
                // Hermitian halves of each real signal, x + i y packed in one transform
                let (lh, rh) = ((l.0 / 2.0, l.1 / 2.0), (r.0 / 2.0, r.1 / 2.0));
                buffer[k] = (lh.0 - rh.1, lh.1 + rh.0);
                buffer[n - k] = (lh.0 + rh.1, -lh.1 + rh.0);
            }
            inverse_dft(buffer);
        }
        let (h, rest) = samples.split_at(n);
        let (slope, curvature) = rest.split_at(n);
        let track = |part: fn(&Complex) -> f64| -> Vec<[f64; 3]> {
            (0..n)
                .map(|j| [part(&h[j]), part(&slope[j]), part(&curvature[j])])
                .collect()
        };
        Segment {
            tracks: [track(|v| v.0), track(|v| v.1)],
        }
    }
}

fn cmul(a: Complex, b: Complex) -> Complex {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

/// (σ_k, γ_k) for the bins k = 0..N/2 of a segment of length `length`, within `band`.
fn bin_table(
    spec: &RandomRoadSpec,
    band: SpatialBand,
    length: f64,
    samples: usize,
) -> Vec<(f64, f64)> {
    let dn = 1.0 / length;
    (0..samples / 2)
        .map(|k| {
            let centre = k as f64 * dn;
            let low = (centre - dn / 2.0).max(band.low);
            let high = (centre + dn / 2.0).min(band.high);
            if k == 0 || high <= low {
                return (0.0, 0.0);
            }
            let variance = spec.spectrum.variance(SpatialBand { low, high });
            let w = if centre <= spec.spectrum.break_frequency {
                spec.spectrum.exponent
            } else {
                spec.spectrum.high_exponent
            };
            let gamma = coherence::isotropic(w, centre, spec.track_width);
            (variance.sqrt(), gamma)
        })
        .collect()
}

/// θ(x) = π/2·q(u), u = (x − x_k)/half, as a jet in x.
fn fade_angle(u: f64, half: f64) -> Jet {
    let q = [
        u * u * u * (10.0 + u * (-15.0 + 6.0 * u)),
        30.0 * u * u * (1.0 + u * (-2.0 + u)),
        60.0 * u * (1.0 + u * (-3.0 + 2.0 * u)),
        60.0 + u * (-360.0 + 360.0 * u),
    ];
    let k = PI / 2.0;
    Jet([
        k * q[0],
        k * q[1] / half,
        k * q[2] / (half * half),
        k * q[3] / (half * half * half),
    ])
}

/// Quintic Hermite on one interval of length `dx` between samples p, q = (h, h', h''), at
/// fraction `t` ∈ [0, 1]; returns h and its first three x-derivatives.
pub fn quintic(p: [f64; 3], q: [f64; 3], dx: f64, t: f64) -> Jet {
    let (p0, m0, a0) = (p[0], p[1] * dx, p[2] * dx * dx);
    let (p1, m1, a1) = (q[0], q[1] * dx, q[2] * dx * dx);
    let d = p1 - p0;
    let c = [
        p0,
        m0,
        a0 / 2.0,
        10.0 * d - 6.0 * m0 - 4.0 * m1 - (3.0 * a0 - a1) / 2.0,
        -15.0 * d + 8.0 * m0 + 7.0 * m1 + (3.0 * a0 - 2.0 * a1) / 2.0,
        6.0 * d - 3.0 * (m0 + m1) - (a0 - a1) / 2.0,
    ];
    let v = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    let v1 = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
    let v2 = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
    let v3 = 6.0 * c[3] + t * (24.0 * c[4] + t * 60.0 * c[5]);
    Jet([v, v1 / dx, v2 / (dx * dx), v3 / (dx * dx * dx)])
}
