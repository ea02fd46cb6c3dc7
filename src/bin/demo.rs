//! The demonstration of the main job: every packaged FMU in `target/fmu/` is loaded through the
//! `fmi` crate (a real FMI importer: unzip, dlopen, fmi2Instantiate ...) and driven over the
//! built-in default road: the Example 26.2 bump (h0 = 0.1 m, 0.3 m long, 30 m/s) under the
//! wheels, the rear axle l/V after the front; the roll models over the Example 26.11 ramp to a
//! 5 deg transverse slope in 10 m. RoadProfile then drives QuarterCar2DOF over its built-in
//! default road (ISO 8608 class C at 20 m/s); QuarterCar2DOF is also swept harmonically against
//! Eq. 26.24.

use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;
use ride_comfort::models::quarter_car::QuarterCar2Dof;

const SPEED: f64 = 30.0;
const BUMP_HEIGHT: f64 = 0.1;
const BUMP_LENGTH: f64 = 0.3;
const DT: f64 = 1e-4;

type Result<T> = std::result::Result<T, Box<dyn std::error::Error>>;

/// Example 26.11: a ramp to a 5 deg transverse slope over 10 m, at 30 m/s.
const SLOPE: f64 = 5.0 * std::f64::consts::PI / 180.0;
const RAMP_LENGTH: f64 = 10.0;
/// Wheelbase of the Example 26.7 vehicle (a + b), for the roll models, which have none.
const EXAMPLE_26_7_WHEELBASE: f64 = 2.66;

/// Transverse slope of the Example 26.11 ramp (Eq. 26.125) at an axle reaching it at `t0`.
fn ramp(t: f64, t0: f64) -> f64 {
    SLOPE * ((t - t0) * SPEED / RAMP_LENGTH).clamp(0.0, 1.0)
}

/// Road height of the Example 26.2 bump (Eq. 26.19) under a contact point reached at `t0`.
fn bump(t: f64, t0: f64) -> f64 {
    let tau = (t - t0) * SPEED / BUMP_LENGTH;
    if (0.0..=1.0).contains(&tau) {
        BUMP_HEIGHT * (std::f64::consts::PI * tau).sin()
    } else {
        0.0
    }
}

struct Fmu {
    import: Fmi2Import,
    instance: InstanceCS,
}

impl Fmu {
    fn load(path: &Path) -> Result<Fmu> {
        let import: Fmi2Import = fmi::import::from_path(path)?;
        let mut instance = import.instantiate_cs("demo", false, false)?;
        instance.setup_experiment(None, 0.0, None)?;
        instance.enter_initialization_mode()?;
        instance.exit_initialization_mode()?;
        Ok(Fmu { import, instance })
    }

    fn vr(&self, name: &str) -> Option<u32> {
        self.import
            .model_description()
            .model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.value_reference)
    }

    fn get(&mut self, vr: u32) -> Result<f64> {
        let mut out = [0.0];
        self.instance.get_real(&[vr], &mut out)?;
        Ok(out[0])
    }

    /// Whether this FMU is a vehicle (its inputs are a road), not the RoadProfile source.
    fn is_vehicle(&self) -> bool {
        self.import
            .model_description()
            .model_variables
            .variables
            .iter()
            .any(|v| v.causality == Causality::Input && v.name.starts_with("road."))
    }

    /// Whether the road inputs are transverse slopes (the roll models).
    fn is_roll(&self) -> bool {
        self.vr("road.front.alpha").is_some()
    }

    /// Height inputs (not ending in `_dot`), each with its rate input and arrival delay.
    fn road_inputs(&mut self, speed: f64) -> Result<Vec<(u32, Option<u32>, f64)>> {
        let wheelbase = match self.vr("wheelbase") {
            Some(vr) => self.get(vr)?,
            None if self.is_roll() => EXAMPLE_26_7_WHEELBASE,
            None => 0.0,
        };
        let vars = &self.import.model_description().model_variables.variables;
        let inputs: Vec<_> = vars
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .collect();
        Ok(inputs
            .iter()
            .filter(|v| !v.name.ends_with("_dot"))
            .map(|v| {
                let rate = inputs.iter().find(|r| r.name == format!("{}_dot", v.name));
                let delay = if v.name.contains("rear") {
                    wheelbase / speed
                } else {
                    0.0
                };
                (v.value_reference, rate.map(|r| r.value_reference), delay)
            })
            .collect())
    }

    /// Drives the FMU over `road(t, delay)` for `duration` s and returns the peak |value| of
    /// each Real output (the Boolean flags are read with fmi2GetBoolean), in declaration order,
    /// with names.
    fn run(&mut self, road: impl Fn(f64, f64) -> f64, duration: f64) -> Result<Vec<(String, f64)>> {
        let inputs = self.road_inputs(SPEED)?;
        let vars = &self.import.model_description().model_variables.variables;
        let outputs: Vec<(String, u32)> = vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .filter(|v| matches!(v.elem, ScalarVariableElement::Real(_)))
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        let mut peaks = vec![0.0f64; outputs.len()];
        let steps = (duration / DT).round() as usize;
        for i in 0..steps {
            let (t0, t1) = (i as f64 * DT, (i + 1) as f64 * DT);
            for (h, rate, delay) in &inputs {
                let (a, b) = (road(t0, *delay), road(t1, *delay));
                self.instance.set_real(&[*h], &[a])?;
                if let Some(rate) = rate {
                    self.instance.set_real(&[*rate], &[(b - a) / DT])?;
                }
            }
            self.instance.do_step(t0, DT, true)?;
            for (peak, (_, vr)) in peaks.iter_mut().zip(&outputs) {
                *peak = peak.max(self.get(*vr)?.abs());
            }
        }
        Ok(outputs.into_iter().map(|(n, _)| n).zip(peaks).collect())
    }
}

fn fmu_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu")
}

fn drive_all() -> Result<()> {
    println!("Built-in default road: Example 26.2 bump, h0 = {BUMP_HEIGHT} m, {BUMP_LENGTH} m long, V = {SPEED} m/s, dt = {DT} s;");
    println!("roll models: Example 26.11 ramp to 5 deg in {RAMP_LENGTH} m. The rear axle meets the road l/V after the front.");
    for description in ride_comfort::generated::ALL {
        let id = description.model_identifier;
        let mut fmu = Fmu::load(&fmu_dir().join(format!("{id}.fmu")))?;
        if !fmu.is_vehicle() {
            continue; // RoadProfile: driven below, as the road of a co-simulation
        }
        let roll = fmu.is_roll();
        let duration = if roll { 6.0 } else { 1.5 };
        let peaks = if roll {
            fmu.run(|t, delay| ramp(t, 0.1 + delay), duration)?
        } else {
            fmu.run(|t, delay| bump(t, 0.1 + delay), duration)?
        };
        println!("\n{id}: peak |output| over {duration} s");
        for (name, peak) in peaks {
            println!("  {name:<32} {peak:>12.6}");
        }
        if id == "QuarterCar1DOF" {
            println!("  chapter (Example 26.2): maximum body displacement about 6 mm");
        }
        if roll {
            let gain = fmu.get(fmu.vr("roll_gain_on_slope").expect("roll gain"))?;
            let roll_now = fmu.get(fmu.vr("body.roll").expect("body.roll"))?;
            println!(
                "  body.roll after {duration} s: {:.4} deg; steady state by Eq. 26.122 (linearised): {:.4} deg",
                roll_now.to_degrees(),
                (gain * SLOPE).to_degrees()
            );
        }
    }
    Ok(())
}

/// Communication steps per period of the harmonic sweep.
const STEPS_PER_PERIOD: usize = 20_000;

/// QuarterCar2DOF under h = h0 sin(w t): steady-state |z_s / h0| against Eq. 26.24.
fn harmonic_sweep() -> Result<()> {
    let car = QuarterCar2Dof::example_26_3();
    println!("\nQuarterCar2DOF harmonic sweep (Example 26.3 data) against Eq. 26.24");
    println!(
        "  {:>8} {:>14} {:>14} {:>10}",
        "f [Hz]", "FMU |zs/h|", "Eq. 26.24", "rel. diff"
    );
    for f in [0.5, 1.0, 1.42, 2.0, 5.0, 11.28, 20.0] {
        let amplitude = steady_amplitude(2.0 * std::f64::consts::PI * f)?;
        let exact = car.body_amplification(2.0 * std::f64::consts::PI * f);
        println!(
            "  {f:>8.2} {amplitude:>14.10} {exact:>14.10} {:>10.1e}",
            (amplitude - exact).abs() / exact
        );
    }
    println!("  (the FMU sees the sine as chords of 1/{STEPS_PER_PERIOD} period: relative error ~ (w dt)^2 / 12 ~ 1e-8)");
    Ok(())
}

/// Amplitude of body.z over the last whole period, by a Fourier fit (exact for a sinusoid),
/// after transients have decayed (the slowest decays at about 3.8 1/s: e^-30 after 8 s).
fn steady_amplitude(omega: f64) -> Result<f64> {
    let mut fmu = Fmu::load(&fmu_dir().join("QuarterCar2DOF.fmu"))?;
    let (h, hd) = (fmu.vr("road.h").unwrap(), fmu.vr("road.h_dot").unwrap());
    let z = fmu.vr("body.z").unwrap();
    let period = 2.0 * std::f64::consts::PI / omega;
    let dt = period / STEPS_PER_PERIOD as f64;
    let settle = (8.0 / period).ceil() as usize * STEPS_PER_PERIOD;
    let (mut s, mut c) = (0.0, 0.0);
    for i in 0..settle + STEPS_PER_PERIOD {
        let (t0, t1) = (i as f64 * dt, (i + 1) as f64 * dt);
        let (a, b) = ((omega * t0).sin(), (omega * t1).sin());
        fmu.instance.set_real(&[h, hd], &[a, (b - a) / dt])?;
        fmu.instance.do_step(t0, dt, true)?;
        if i >= settle {
            let value = fmu.get(z)?;
            (s, c) = (
                s + value * (omega * t1).sin(),
                c + value * (omega * t1).cos(),
            );
        }
    }
    Ok(2.0 / STEPS_PER_PERIOD as f64 * (s * s + c * c).sqrt())
}

/// RoadProfile on its built-in default road (ISO 8608 class C, seed 1, 20 m/s) connected by
/// name to QuarterCar2DOF (`road.h`, `road.h_dot`), a fixed-step co-simulation of 20 s.
fn road_profile_drive() -> Result<()> {
    let mut road = Fmu::load(&fmu_dir().join("RoadProfile.fmu"))?;
    let mut car = Fmu::load(&fmu_dir().join("QuarterCar2DOF.fmu"))?;
    let names = ["road.h", "road.h_dot"];
    let from: Vec<u32> = names
        .iter()
        .map(|n| road.vr(n).expect("road output"))
        .collect();
    let to: Vec<u32> = names
        .iter()
        .map(|n| car.vr(n).expect("car input"))
        .collect();
    let body_a = car.vr("body.a").expect("body.a");
    let (dt, steps) = (1e-3, 20_000);
    let (mut h2, mut a2) = (0.0, 0.0);
    let mut values = [0.0; 2];
    for k in 0..steps {
        road.instance.get_real(&from, &mut values)?;
        car.instance.set_real(&to, &values)?;
        let t = k as f64 * dt;
        road.instance.do_step(t, dt, true)?;
        car.instance.do_step(t, dt, true)?;
        h2 += values[0] * values[0];
        a2 += car.get(body_a)?.powi(2);
    }
    let spectrum = ride_comfort::road::RoadClass::C
        .spectrum(ride_comfort::road::ClassLevel::Mean)
        .expect("class C");
    let sigma = spectrum
        .variance(ride_comfort::road::SpatialBand::default())
        .sqrt();
    println!("\nRoadProfile (built-in default road: ISO 8608 class C, seed 1, 20 m/s) -> QuarterCar2DOF, 20 s, dt = {dt} s");
    println!(
        "  r.m.s. road height {:.2} mm (class C over 0.01-10 cycles/m: {:.2} mm; 400 m of a road dominated by 100 m waves)",
        1e3 * (h2 / steps as f64).sqrt(),
        1e3 * sigma
    );
    println!(
        "  r.m.s. body acceleration {:.3} m/s2",
        (a2 / steps as f64).sqrt()
    );
    Ok(())
}

fn main() -> Result<()> {
    drive_all()?;
    road_profile_drive()?;
    harmonic_sweep()
}
