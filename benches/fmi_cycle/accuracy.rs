//! Accuracy per cost: QuarterCar2DOF (Example 26.3) over a piecewise-linear road through the FMU
//! at 10 ms, against the analytic solution and against a classical RK4 of Eq. 26.22.

use std::ffi::CString;
use std::hint::black_box;
use std::time::Instant;

use nalgebra::{DMatrix, DVector};

use crate::fmu::{Fmu, OK};

/// Example 26.3: m_s, m_u [kg], K, P [N/m], c, c_p [N s/m].
const MS: f64 = 250.0;
const MU: f64 = 25.0;
const K: f64 = 25e3;
const C: f64 = 2150.0;
const P: f64 = 100e3;
const CP: f64 = 0.0;

/// Communication step and road grid [s], simulated time of one pass over the road [s].
pub const GRID: f64 = 0.01;
const SEGMENTS: usize = 200;

/// Road knots (t [s], h [m]) on the 10 ms grid: a 0.1 m trapezoidal bump (the height of the
/// Example 26.2 obstacle), a 0.05 m dip and a 0.1 m step-like ramp back down; 0 at both ends.
const KNOTS: &[(f64, f64)] = &[
    (0.0, 0.0),
    (0.10, 0.0),
    (0.15, 0.1),
    (0.25, 0.1),
    (0.30, 0.0),
    (0.60, 0.0),
    (0.62, -0.05),
    (0.70, -0.05),
    (0.72, 0.0),
    (1.00, 0.0),
    (1.03, 0.1),
    (1.40, 0.1),
    (1.41, 0.0),
    (2.00, 0.0),
];

/// Road heights at the grid points.
pub struct Road(Vec<f64>);

impl Road {
    pub fn new() -> Road {
        let height = |t: f64| {
            let i = KNOTS.windows(2).position(|w| t <= w[1].0 + 1e-12).unwrap();
            let ((t0, h0), (t1, h1)) = (KNOTS[i], KNOTS[i + 1]);
            h0 + (h1 - h0) * (t - t0) / (t1 - t0)
        };
        Road((0..=SEGMENTS).map(|k| height(k as f64 * GRID)).collect())
    }

    /// Height at grid point k and slope of segment k.
    fn segment(&self, k: usize) -> (f64, f64) {
        (self.0[k], (self.0[k + 1] - self.0[k]) / GRID)
    }
}

/// q'' of Eq. 26.22 for q = [z_s, z_u].
fn acceleration(q: [f64; 2], v: [f64; 2], h: f64, hd: f64) -> [f64; 2] {
    let suspension = K * (q[1] - q[0]) + C * (v[1] - v[0]);
    let tire = P * (h - q[1]) + CP * (hd - v[1]);
    // Multiplications by the inverse masses: no division on the RK4's critical path.
    const INV_MS: f64 = 1.0 / MS;
    const INV_MU: f64 = 1.0 / MU;
    [suspension * INV_MS, (tire - suspension) * INV_MU]
}

/// Classical RK4 over one pass at step `dt` (dividing the grid), with h(t) and h'(t) evaluated
/// at each stage on the road segment being crossed (a stage at the segment's end takes its
/// left limit: h is continuous there); [z_s, z_u] at every grid point.
fn rk4(road: &Road, dt: f64) -> Vec<[f64; 2]> {
    let per_segment = (GRID / dt).round() as usize;
    let (mut q, mut v) = ([0.0; 2], [0.0; 2]);
    let mut out = Vec::with_capacity(SEGMENTS + 1);
    out.push(q);
    let add = |a: [f64; 2], b: [f64; 2], s: f64| [a[0] + s * b[0], a[1] + s * b[1]];
    for k in 0..SEGMENTS {
        let (h0, hd) = road.segment(k);
        for i in 0..per_segment {
            let s = i as f64 * dt;
            let f = |s: f64, q: [f64; 2], v: [f64; 2]| (v, acceleration(q, v, h0 + hd * s, hd));
            let (k1q, k1v) = f(s, q, v);
            let (k2q, k2v) = f(s + dt / 2.0, add(q, k1q, dt / 2.0), add(v, k1v, dt / 2.0));
            let (k3q, k3v) = f(s + dt / 2.0, add(q, k2q, dt / 2.0), add(v, k2v, dt / 2.0));
            let (k4q, k4v) = f(s + dt, add(q, k3q, dt), add(v, k3v, dt));
            for j in 0..2 {
                q[j] += dt / 6.0 * (k1q[j] + 2.0 * k2q[j] + 2.0 * k3q[j] + k4q[j]);
                v[j] += dt / 6.0 * (k1v[j] + 2.0 * k2v[j] + 2.0 * k3v[j] + k4v[j]);
            }
        }
        out.push(q);
    }
    out
}

/// Analytic solution at the grid points: on each segment the road is a line, so
/// z = [q; q'; h; h'] obeys z' = A z exactly with h'' = 0, and z(t + GRID) = exp(A GRID) z(t).
fn analytic(road: &Road) -> Vec<[f64; 2]> {
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(6, 6, &[
        0.0, 0.0, 1.0, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
        -K / MS, K / MS, -C / MS, C / MS, 0.0, 0.0,
        K / MU, -(K + P) / MU, C / MU, -(C + CP) / MU, P / MU, CP / MU,
        0.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ]);
    let phi = (a * GRID).exp();
    let mut z = DVector::zeros(6);
    let mut out = vec![[0.0; 2]];
    for k in 0..SEGMENTS {
        let (h, r) = road.segment(k);
        z[4] = h;
        z[5] = r;
        z = &phi * &z;
        out.push([z[0], z[1]]);
    }
    out
}

/// Largest error over z_s and z_u, each relative to its peak.
fn relative_error(y: &[[f64; 2]], reference: &[[f64; 2]]) -> f64 {
    (0..2)
        .map(|i| {
            let peak = reference.iter().map(|r| r[i].abs()).fold(0.0, f64::max);
            let error = y
                .iter()
                .zip(reference)
                .map(|(a, b)| (a[i] - b[i]).abs())
                .fold(0.0, f64::max);
            error / peak
        })
        .fold(0.0, f64::max)
}

pub struct AccuracyFigures {
    pub peak_body: f64,
    pub fmu_error: f64,
    pub fmu_ns_per_second: f64,
    pub rk4_step: f64,
    pub rk4_error: f64,
    pub rk4_ns_per_second: f64,
}

/// The master over `passes` passes of the road: [z_s, z_u] at the grid points of the first.
fn drive(fmu: &Fmu, road: &Road, passes: usize) -> Vec<[f64; 2]> {
    drive_at(fmu, road, passes, 1)
}

/// Largest error of body.z and wheel.z at the 10 ms points, relative to each peak, of `fmu`
/// driven at communication steps of 10 ms / `substeps`: the road height at each step's start
/// and, where the FMU has the input road.h_dot, its slope (the hand-written C FMU has no rate
/// input: it holds the height over the step, as a master without slopes does).
pub fn step_error(fmu: &Fmu, substeps: usize) -> f64 {
    let road = Road::new();
    relative_error(&drive_at(fmu, &road, 1, substeps), &analytic(&road))
}

/// `drive` with `substeps` communication steps per 10 ms road segment; the parameters and the
/// rate input only where the FMU has them.
fn drive_at(fmu: &Fmu, road: &Road, passes: usize, substeps: usize) -> Vec<[f64; 2]> {
    let parameters = [
        ("sprung_mass", MS),
        ("unsprung_mass", MU),
        ("spring_stiffness", K),
        ("damping_coefficient", C),
        ("tire_stiffness", P),
        ("tire_damping", CP),
    ]
    .into_iter()
    .filter_map(|(name, value)| Some((fmu.vr(name)?, value)))
    .collect::<Vec<_>>();
    let c = fmu.start_with(&CString::new("accuracy").unwrap(), &parameters);
    let inputs: Vec<u32> = ["road.h", "road.h_dot"]
        .iter()
        .filter_map(|n| fmu.vr(n))
        .collect();
    let dt = GRID / substeps as f64;
    let outputs = [fmu.vr("body.z").unwrap(), fmu.vr("wheel.z").unwrap()];
    let api = &fmu.api;
    let mut y = vec![[0.0; 2]];
    let mut t = 0.0;
    for pass in 0..passes {
        for k in 0..SEGMENTS {
            let (h0, r) = road.segment(k);
            let mut out = [0.0; 2];
            for i in 0..substeps {
                let h = h0 + r * (i as f64 * dt);
                unsafe {
                    let s1 = (api.set_real)(c, inputs.as_ptr(), inputs.len(), [h, r].as_ptr());
                    let s2 = (api.do_step)(c, t, dt, 1);
                    let s3 = (api.get_real)(c, outputs.as_ptr(), 2, out.as_mut_ptr());
                    assert_eq!(s1 | s2 | s3, OK);
                }
                t += dt;
            }
            if pass == 0 {
                y.push(out);
            }
            black_box(&out);
        }
    }
    unsafe { (api.free_instance)(c) };
    y
}

/// Minimum over `reps` of the ns per simulated second of `body`, which simulates `seconds`.
fn cost(reps: usize, seconds: f64, mut body: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let start = Instant::now();
            body();
            start.elapsed().as_nanos() as f64 / seconds
        })
        .fold(f64::INFINITY, f64::min)
}

pub fn measure(fmu: &Fmu, reps: usize) -> AccuracyFigures {
    let road = Road::new();
    let reference = analytic(&road);
    let peak_body = reference.iter().map(|r| r[0].abs()).fold(0.0, f64::max);
    let fmu_error = relative_error(&drive(fmu, &road, 1), &reference);
    // 50 passes (100 s simulated) per timing: instantiation and the one matrix exponential
    // are then a negligible part, as in a real simulation.
    let passes = 50;
    let seconds = passes as f64 * SEGMENTS as f64 * GRID;
    let fmu_ns_per_second = cost(reps, seconds, || {
        black_box(drive(fmu, &road, passes));
    });
    // The largest RK4 step that keeps the kinks of the road on step boundaries (10 ms / k)
    // and reaches 1e-9 of the peak: k = 1, 2, 3, ... until it does.
    let (mut rk4_step, mut rk4_error, mut substeps) = (GRID, f64::INFINITY, 0);
    while rk4_error >= 1e-9 {
        substeps += 1;
        rk4_step = GRID / substeps as f64;
        rk4_error = relative_error(&rk4(&road, rk4_step), &reference);
    }
    let one_pass = SEGMENTS as f64 * GRID;
    let rk4_ns_per_second = cost(reps, one_pass, || {
        black_box(rk4(&road, rk4_step));
    });
    AccuracyFigures {
        peak_body,
        fmu_error,
        fmu_ns_per_second,
        rk4_step,
        rk4_error,
        rk4_ns_per_second,
    }
}
