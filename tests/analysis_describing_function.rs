//! The first-harmonic solution of section 26.7.1 (`analysis::describing_function`) against the
//! linear frequency response of the FMUs' own models (μ = 0, F_f = 0: equal to round-off) and
//! against the periodic steady state of an independent time integration written here: classical
//! RK4 with a fixed step T/N of the nonlinear equations of motion, the switching instants
//! (relative velocity through zero, stick to slip) located inside the step by bisection on the
//! RK4 step length, Karnopp's stick phase exact (the suspension rigid while the friction force
//! it needs is below F_f), run from the first-harmonic state until two successive periods agree,
//! then the mean and the first harmonic by a DFT over the last period.

use std::f64::consts::PI;

use ride_comfort::analysis::describing_function::{FirstHarmonic, NonlinearQuarterCar, Wheel};
use ride_comfort::analysis::response::{harmonic, AxleDelay};
use ride_comfort::analysis::{Complex, Model, Setting};

/// Example 26.13: m_s = 240 kg, m_u = 25 kg, K = 20.8 kN/m, P = 125 kN/m, c = 1.8 kNs/m,
/// μ = 0.65, F_f = 60 N.
fn example_26_13() -> NonlinearQuarterCar {
    NonlinearQuarterCar {
        sprung_mass: 240.0,
        spring_stiffness: 20_800.0,
        damping_coefficient: 1800.0,
        asymmetry: 0.65,
        friction_force: 60.0,
        wheel: Some(Wheel {
            unsprung_mass: 25.0,
            tire_stiffness: 125_000.0,
        }),
    }
}

/// The one-DOF car of Example 26.1 with the bilinear absorber of Fig. 26.41a (μ = 0.3846).
fn one_dof(asymmetry: f64, friction_force: f64) -> NonlinearQuarterCar {
    NonlinearQuarterCar {
        sprung_mass: 250.0,
        spring_stiffness: 25_000.0,
        damping_coefficient: 1500.0,
        asymmetry,
        friction_force,
        wheel: None,
    }
}

fn model(id: &str, car: &NonlinearQuarterCar) -> Model {
    let mut settings = vec![
        ("sprung_mass", car.sprung_mass),
        ("spring_stiffness", car.spring_stiffness),
        ("damping_coefficient", car.damping_coefficient),
    ];
    if let Some(w) = car.wheel {
        settings.push(("unsprung_mass", w.unsprung_mass));
        settings.push(("tire_stiffness", w.tire_stiffness));
        settings.push(("tire_damping", 0.0));
    }
    let settings: Vec<Setting> = settings
        .into_iter()
        .map(|(n, v)| Setting {
            name: n.into(),
            value: v,
        })
        .collect();
    Model::new(id, &settings).unwrap()
}

/// μ = 0, F_f = 0: the first-harmonic body and suspension amplitudes are the linear frequency
/// responses of QuarterCar1DOF and QuarterCar2DOF (`analysis::harmonic` of the FMU's own
/// second-order system) to 1e-12 relative, from 0.1 to 40 Hz (across both resonances and the
/// tire mode's D = 0); and the asymmetry alone does not change the first harmonic (Eq. 26.147)
/// but moves the centre by −2cμω|Z|/(πK) (Eq. 26.143).
#[test]
fn without_friction_and_asymmetry_the_first_harmonic_is_the_linear_response() {
    let cars = [
        ("QuarterCar1DOF", one_dof(0.0, 0.0)),
        ("QuarterCar2DOF", example_26_13().linearised()),
    ];
    for (id, car) in cars {
        let m = model(id, &car);
        let (body, deflection) = (
            m.output_index("body.z").unwrap(),
            m.output_index("suspension.deflection").unwrap(),
        );
        let h0 = 0.037;
        for f in [0.1, 0.5, 1.0, 1.45, 2.2, 3.46, 5.0, 9.0, 11.3, 17.0, 40.0] {
            let fh = car.first_harmonic(h0, f).unwrap();
            assert!(!fh.locked && fh.extension_offset == 0.0);
            let h = harmonic(&m, 2.0 * PI * f).unwrap();
            let delay = AxleDelay { delay: 0.0 };
            let linear_body = h.to_profile(body, &delay) * h0;
            // suspension.deflection is z_u − z_s: the negative of the extension.
            let linear_extension = -h.to_profile(deflection, &delay) * h0;
            close(fh.body, linear_body, 1e-12, &format!("{id} body at {f} Hz"));
            close(
                fh.extension,
                linear_extension,
                1e-12,
                &format!("{id} extension at {f} Hz"),
            );
            let mu = 0.4;
            let asymmetric = NonlinearQuarterCar {
                asymmetry: mu,
                ..car
            };
            let fa = asymmetric.first_harmonic(h0, f).unwrap();
            close(fa.body, fh.body, 1e-15, "asymmetry and the first harmonic");
            let offset = -2.0 * car.damping_coefficient * mu * fh.omega * fh.extension.norm()
                / (PI * car.spring_stiffness);
            assert!((fa.extension_offset - offset).abs() <= 1e-13 * offset.abs());
        }
    }
}

fn close(a: Complex, b: Complex, rel: f64, what: &str) {
    assert!(
        (a - b).norm() <= rel * b.norm(),
        "{what}: {a} vs {b} ({:.2e})",
        (a - b).norm() / b.norm()
    );
}

// ---- the independent time integration ----

#[derive(Clone, Copy, Debug, PartialEq)]
enum Mode {
    /// Relative velocity of sign s (the damper coefficient c(1 + μs), friction F_f s).
    Slip(f64),
    /// The suspension rigid (ż = 0).
    Stick,
}

/// State [z, ż, z_u, ż_u], z = z_s − z_u; for the one-DOF car z_u = h and the last two unused.
type State = [f64; 4];

struct Integration<'a> {
    car: &'a NonlinearQuarterCar,
    h0: f64,
    omega: f64,
}

impl Integration<'_> {
    /// h, ḧ
    fn road(&self, t: f64) -> (f64, f64) {
        let s = (self.omega * t).sin();
        (self.h0 * s, -self.omega * self.omega * self.h0 * s)
    }

    fn derivative(&self, mode: Mode, t: f64, x: &State) -> State {
        let car = self.car;
        let (h, hdd) = self.road(t);
        match (mode, car.wheel) {
            (Mode::Slip(s), wheel) => {
                let force = car.spring_stiffness * x[0]
                    + car.damping_coefficient * (1.0 + car.asymmetry * s) * x[1]
                    + car.friction_force * s;
                let zs_dd = -force / car.sprung_mass;
                match wheel {
                    // m (z̈ + ḧ) = −force (Eq. 26.133)
                    None => [x[1], zs_dd - hdd, 0.0, 0.0],
                    Some(w) => {
                        let zu_dd = (force - w.tire_stiffness * (x[2] - h)) / w.unsprung_mass;
                        [x[1], zs_dd - zu_dd, x[3], zu_dd]
                    }
                }
            }
            (Mode::Stick, None) => [0.0; 4],
            (Mode::Stick, Some(w)) => {
                let total = car.sprung_mass + w.unsprung_mass;
                [0.0, 0.0, x[3], -w.tire_stiffness * (x[2] - h) / total]
            }
        }
    }

    /// The friction force that keeps ż = 0 (the relative acceleration is proportional to
    /// required − F_f s in slip).
    fn required_friction(&self, t: f64, x: &State) -> f64 {
        let car = self.car;
        let (h, hdd) = self.road(t);
        match car.wheel {
            None => -car.spring_stiffness * x[0] - car.sprung_mass * hdd,
            Some(w) => {
                let total = car.sprung_mass + w.unsprung_mass;
                -car.spring_stiffness * x[0]
                    + car.sprung_mass * w.tire_stiffness * (x[2] - h) / total
            }
        }
    }

    fn rk4(&self, mode: Mode, t: f64, x: &State, dt: f64) -> State {
        let add = |a: &State, k: &State, s: f64| -> State {
            let mut out = *a;
            for i in 0..4 {
                out[i] += s * k[i];
            }
            out
        };
        let k1 = self.derivative(mode, t, x);
        let k2 = self.derivative(mode, t + dt / 2.0, &add(x, &k1, dt / 2.0));
        let k3 = self.derivative(mode, t + dt / 2.0, &add(x, &k2, dt / 2.0));
        let k4 = self.derivative(mode, t + dt, &add(x, &k3, dt));
        let mut out = *x;
        for i in 0..4 {
            out[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        out
    }

    /// Positive while the mode holds: s ż in slip, F_f − |required| in stick.
    fn guard(&self, mode: Mode, t: f64, x: &State) -> f64 {
        match mode {
            Mode::Slip(s) => s * x[1],
            Mode::Stick => self.car.friction_force - self.required_friction(t, x).abs(),
        }
    }

    /// The mode after a switching instant at (t, x) (ż = 0 there): a slip that stops sticks
    /// if the friction can hold the suspension, a stick breaks away in the direction of the
    /// required force.
    fn next_mode(&self, from: Mode, t: f64, x: &State) -> Mode {
        let required = self.required_friction(t, x);
        match from {
            Mode::Slip(_) if required.abs() <= self.car.friction_force => Mode::Stick,
            _ => Mode::Slip(required.signum()),
        }
    }

    /// One step of length dt from (t, x) in `mode`, with every switching instant inside it
    /// located to 1e-14 of the step by bisection.
    fn step(&self, mode: &mut Mode, t: f64, x: &mut State, dt: f64) {
        let (mut done, mut switches) = (0.0, 0);
        while done < dt {
            let left = dt - done;
            let trial = self.rk4(*mode, t + done, x, left);
            if self.guard(*mode, t + done + left, &trial) > 0.0 {
                *x = trial;
                return;
            }
            let (mut lo, mut hi) = (0.0, left);
            while hi - lo > 1e-14 * dt {
                let mid = 0.5 * (lo + hi);
                if self.guard(*mode, t + done + mid, &self.rk4(*mode, t + done, x, mid)) > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            *x = self.rk4(*mode, t + done, x, hi);
            done += hi;
            x[1] = 0.0;
            *mode = self.next_mode(*mode, t + done, x);
            switches += 1;
            assert!(switches < 50, "chattering at t = {}", t + done);
        }
    }
}

/// Mean and first harmonic X (x = mean + Im(X e^{iωt})) of samples over one period.
fn dft(samples: &[f64], omega: f64, dt: f64) -> (f64, Complex) {
    let n = samples.len() as f64;
    let (mut mean, mut a, mut b) = (0.0, 0.0, 0.0);
    for (k, x) in samples.iter().enumerate() {
        let phase = omega * dt * k as f64;
        mean += x / n;
        a += 2.0 * x * phase.cos() / n;
        b += 2.0 * x * phase.sin() / n;
    }
    (mean, Complex::new(b, a))
}

/// The periodic steady state's body and extension: (mean, first harmonic) of each, and the
/// fraction of the period spent stuck.
struct Periodic {
    body: (f64, Complex),
    extension: (f64, Complex),
    stuck: f64,
}

/// Samples per period.
const N: usize = 4000;

fn integrate(car: &NonlinearQuarterCar, h0: f64, f: f64) -> Periodic {
    let omega = 2.0 * PI * f;
    let run = Integration { car, h0, omega };
    let dt = 1.0 / (f * N as f64);
    // Start on the first-harmonic orbit: x(0) = x_0 + Im X, ẋ(0) = ω Re X.
    let guess = car.first_harmonic(h0, f).unwrap();
    let mut x: State = [
        guess.extension_offset + guess.extension.im,
        omega * guess.extension.re,
        guess.wheel.im,
        omega * guess.wheel.re,
    ];
    let mut mode = if guess.locked {
        x[1] = 0.0;
        Mode::Stick
    } else {
        Mode::Slip(if x[1] >= 0.0 { 1.0 } else { -1.0 })
    };
    let mut last: Option<Periodic> = None;
    for period in 0..400 {
        let (mut body, mut extension, mut stuck) = (vec![0.0; N], vec![0.0; N], 0);
        for k in 0..N {
            let t = (period * N + k) as f64 * dt;
            let zu = if car.wheel.is_some() {
                x[2]
            } else {
                run.road(t).0
            };
            body[k] = x[0] + zu;
            extension[k] = x[0];
            stuck += usize::from(mode == Mode::Stick);
            run.step(&mut mode, t, &mut x, dt);
        }
        let now = Periodic {
            body: dft(&body, omega, dt),
            extension: dft(&extension, omega, dt),
            stuck: stuck as f64 / N as f64,
        };
        if let Some(before) = &last {
            let change = (now.body.1 - before.body.1).norm() + (now.body.0 - before.body.0).abs();
            if change < 1e-10 * now.body.1.norm() {
                return now;
            }
        }
        last = Some(now);
    }
    panic!("no periodic steady state after 400 periods at {f} Hz, h0 = {h0}");
}

/// The integration itself: with μ = 0 and F_f = 0 it reproduces the linear response (the
/// first-harmonic solution, equal to the FMU's linear response above) to 1e-9: RK4's
/// (ωΔt)⁴ with ωΔt = 2π/4000 and the convergence test of the periods.
#[test]
fn the_integration_reproduces_the_linear_response() {
    for car in [one_dof(0.0, 0.0), example_26_13().linearised()] {
        for f in [0.7, 1.4, 6.0] {
            let p = integrate(&car, 0.05, f);
            let fh = car.first_harmonic(0.05, f).unwrap();
            close(p.body.1, fh.body, 1e-9, "linear body");
            assert!(p.body.0.abs() < 1e-9 * fh.body.norm());
        }
    }
}

fn relative(a: Complex, b: Complex) -> f64 {
    (a - b).norm() / b.norm()
}

/// The bilinear damper alone (F_f = 0), one and two DOF, 0.5-12 Hz: the first harmonic of the
/// body is the linear one (Eq. 26.147); the true one differs from it through the harmonics that
/// the even f_e = cμ|ż| generates (the second harmonic of |cos| is 4/(3π) of the force), fed
/// back at O(μ²). The car is positively homogeneous (F(λż) = λF(ż)), so these relative errors
/// do not depend on h_0. Worst observed [complex first harmonic, amplitude, centre
/// (Eq. 26.143)], relative: μ = 0.1: [0.16 %, 0.075 %, 0.20 %]; μ = 0.3846 (Fig. 26.41a):
/// [2.5 %, 1.1 %, 2.9 %]; μ = 0.65 (Example 26.13): [7.9 %, 3.2 %, 8.3 %]. BOUNDS are about
/// 1.25 times these; the worst error of μ = 0.65 over that of μ = 0.3846 (3.2) is near the μ²
/// ratio 2.86.
#[test]
fn bilinear_damper_against_the_time_integration() {
    let two_dof = |mu: f64| NonlinearQuarterCar {
        asymmetry: mu,
        friction_force: 0.0,
        ..example_26_13()
    };
    let mut worst = [[0.0f64; 3]; 3];
    for (i, mu) in [0.1, 0.3846, 0.65].into_iter().enumerate() {
        for car in [one_dof(mu, 0.0), two_dof(mu)] {
            for f in [0.5, 1.0, 1.5, 2.5, 4.0, 8.0, 12.0] {
                let h0 = 0.05;
                let p = integrate(&car, h0, f);
                let fh = car.first_harmonic(h0, f).unwrap();
                assert!(p.extension.0 < 0.0, "the car sits lower (rebound stiffer)");
                let errors = [
                    relative(fh.body, p.body.1),
                    (fh.body.norm() / p.body.1.norm() - 1.0).abs(),
                    (fh.extension_offset / p.extension.0 - 1.0).abs(),
                ];
                for k in 0..3 {
                    worst[i][k] = worst[i][k].max(errors[k]);
                }
            }
        }
    }
    println!("worst [complex, amplitude, centre] errors for mu = 0.1, 0.3846, 0.65: {worst:?}");
    for (w, bound) in worst.iter().zip(BOUNDS) {
        for k in 0..3 {
            assert!(w[k] < bound[k], "{worst:?}");
        }
    }
    let ratio = worst[2][0] / worst[1][0];
    assert!(ratio > 2.0 && ratio < 4.0, "O(mu^2): {ratio}");
}

const BOUNDS: [[f64; 3]; 3] = [
    [2e-3, 1e-3, 2.5e-3],
    [0.032, 0.014, 0.037],
    [0.1, 0.04, 0.104],
];

fn printed(what: &str, fh: &FirstHarmonic, p: &Periodic, linear: &FirstHarmonic) {
    println!(
        "{what}: |Zs| df {:.5} integrated {:.5} linear {:.5}; offset df {:.6} integrated {:.6}; \
         locked {} stuck {:.3}",
        fh.body.norm(),
        p.body.1.norm(),
        linear.body.norm(),
        fh.extension_offset,
        p.extension.0,
        fh.locked,
        p.stuck
    );
}

/// Example 26.13, h_0 = 100 mm (Fig. 26.42a), 0.5-12 Hz: the body amplitudes of the
/// first-harmonic solution, the integration and the linear model are close, with the centre of
/// the oscillation shifted down (the damper is stiffer in rebound) by millimetres to centimetres.
/// Observed, relative to the integration: first-harmonic amplitude within 2.7 % (the complex
/// first harmonic, phase included, within 7.9 %), linear amplitude within 4.0 %; the centre
/// within 8.4 % where the suspension never sticks and 26 % at 0.5 Hz, where it sticks 19 % of
/// the period (the first harmonic knows no stick). Bounds: 3.5 %, 10 %, 5 %, 10 % and 30 %.
#[test]
fn example_26_13_at_100_mm() {
    let car = example_26_13();
    let linear = car.linearised();
    for f in [0.5, 1.0, 1.5, 2.5, 4.0, 8.0, 12.0] {
        let p = integrate(&car, 0.1, f);
        let fh = car.first_harmonic(0.1, f).unwrap();
        let lin = linear.first_harmonic(0.1, f).unwrap();
        printed(&format!("100 mm, {f} Hz"), &fh, &p, &lin);
        let amplitude = |x: &FirstHarmonic| (x.body.norm() / p.body.1.norm() - 1.0).abs();
        assert!(!fh.locked, "{f} Hz");
        assert!(amplitude(&fh) < 0.035, "{f} Hz");
        assert!(relative(fh.body, p.body.1) < 0.1, "{f} Hz");
        assert!(amplitude(&lin) < 0.05, "{f} Hz");
        assert!(
            p.extension.0 < -1e-3 && fh.extension_offset < -1e-3,
            "{f} Hz"
        );
        let centre = (fh.extension_offset / p.extension.0 - 1.0).abs();
        assert!(centre < if p.stuck > 0.0 { 0.3 } else { 0.1 }, "{f} Hz");
    }
}

/// Example 26.13, h_0 = 10 mm (Fig. 26.42b): at low frequency the friction locks the
/// suspension: the first-harmonic solution reports it locked and the integration stays stuck
/// for the whole period (the car moving as one mass on the tire: z_s = z_u = P h_0/(P − ω²m_T)
/// to 1e-9), where the linear model has a suspension motion of 3 % of the road and more. Above
/// the locking frequency (0.9 Hz for the first harmonic: 4F_f/π |P − ω²m_T| = ω² m_s P h_0)
/// the first harmonic is unlocked and close to the integration (observed: amplitude within
/// 1.7 %, complex within 6.7 %; bounds 3 % and 8 %), and at the body resonance (1.5 Hz) both
/// are well below the linear model (observed 16 %, asserted > 10 %): the friction's damping.
#[test]
fn example_26_13_at_10_mm_locks_at_low_frequency() {
    let car = example_26_13();
    let linear = car.linearised();
    for f in [0.3, 0.5, 0.7] {
        let p = integrate(&car, 0.01, f);
        let fh = car.first_harmonic(0.01, f).unwrap();
        let lin = linear.first_harmonic(0.01, f).unwrap();
        printed(&format!("10 mm, {f} Hz"), &fh, &p, &lin);
        assert!(fh.locked, "{f} Hz");
        assert_eq!(p.stuck, 1.0, "{f} Hz: stuck the whole period");
        assert!(p.extension.1.norm() < 1e-12);
        close(p.body.1, fh.body, 1e-9, "the locked car");
        assert!(lin.extension.norm() > 0.03 * 0.01, "{f} Hz");
    }
    for f in [1.5, 2.5, 4.0, 8.0] {
        let p = integrate(&car, 0.01, f);
        let fh = car.first_harmonic(0.01, f).unwrap();
        let lin = linear.first_harmonic(0.01, f).unwrap();
        printed(&format!("10 mm, {f} Hz"), &fh, &p, &lin);
        assert!(!fh.locked, "{f} Hz");
        assert!(
            (fh.body.norm() / p.body.1.norm() - 1.0).abs() < 0.03,
            "{f} Hz"
        );
        assert!(relative(fh.body, p.body.1) < 0.08, "{f} Hz");
        if f == 1.5 {
            assert!(lin.body.norm() > 1.1 * p.body.1.norm());
        }
    }
}

/// Refusals: non-physical parameters and arguments are errors naming them.
#[test]
fn refusals() {
    let bad = [
        NonlinearQuarterCar {
            sprung_mass: 0.0,
            ..example_26_13()
        },
        NonlinearQuarterCar {
            asymmetry: 1.0,
            ..example_26_13()
        },
        NonlinearQuarterCar {
            friction_force: -1.0,
            ..example_26_13()
        },
    ];
    for (car, name) in bad
        .iter()
        .zip(["sprung_mass", "asymmetry", "friction_force"])
    {
        assert!(car.first_harmonic(0.1, 1.0).unwrap_err().contains(name));
    }
    assert!(example_26_13().first_harmonic(f64::NAN, 1.0).is_err());
    assert!(example_26_13().first_harmonic(0.1, 0.0).is_err());
    let still = example_26_13().first_harmonic(0.0, 1.0).unwrap();
    assert!(still.body.norm() == 0.0 && still.extension.norm() == 0.0);
}
