//! fmi2DoStep always returns (issue 8, item 3), through the packaged linear FMUs, each run
//! under a watchdog: communication steps up to DBL_MAX without a stop time, and every Real
//! parameter at its declared limits and far beyond them (1e-300 ... 1e300). Each call returns
//! OK or an error status; an OK step leaves every output finite, a discarded one leaves the
//! outputs at the step's start.

mod common;

use std::io::Read;
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

use common::*;
use fmi::fmi2::instance::{CoSimulation, Common};

/// The vehicles driven by road heights (`road.h` or `road.front.h` inputs), which the exact
/// step advances: every packaged vehicle but the roll models (slope inputs, integrated).
fn linear() -> Vec<&'static str> {
    use ride_comfort::fmi2::description::Causality;
    let height = |name: &str| name == "road.h" || name == "road.front.h";
    let models: Vec<&'static str> = all_models()
        .into_iter()
        .filter(|id| {
            let d = ride_comfort::generated::ALL
                .iter()
                .find(|d| d.model_identifier == *id)
                .expect("described");
            d.variables
                .iter()
                .any(|v| v.causality == Causality::Input && height(v.name))
        })
        .collect();
    // The five quarter cars and two half cars at least.
    assert!(models.len() >= 7, "{models:?}");
    models
}

/// A generous bound for work that takes milliseconds: only a hang exceeds it.
const WATCHDOG: Duration = Duration::from_secs(60);

/// Runs `f` on its own thread; fails if it does not finish within [`WATCHDOG`].
fn within<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(WATCHDOG) {
        Ok(v) => v,
        Err(RecvTimeoutError::Timeout) => panic!("{what}: did not return within {WATCHDOG:?}"),
        Err(RecvTimeoutError::Disconnected) => panic!("{what}: panicked (see above)"),
    }
}

/// (name, vr, min, max) of the Real parameters, and the vrs of the Real outputs, from the
/// packaged modelDescription.xml.
struct Variables {
    parameters: Vec<(String, u32, Option<f64>, Option<f64>)>,
    outputs: Vec<u32>,
}

fn variables(model: &str) -> Variables {
    let file = std::fs::File::open(fmu_path(model)).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let mut v = Variables {
        parameters: Vec::new(),
        outputs: Vec::new(),
    };
    for sv in doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
    {
        let typed = sv.children().find(|n| n.is_element()).unwrap();
        if typed.tag_name().name() != "Real" {
            continue;
        }
        let vr: u32 = sv.attribute("valueReference").unwrap().parse().unwrap();
        let bound = |a: &str| typed.attribute(a).map(|s| s.parse::<f64>().unwrap());
        match sv.attribute("causality") {
            Some("parameter") => v.parameters.push((
                sv.attribute("name").unwrap().to_string(),
                vr,
                bound("min"),
                bound("max"),
            )),
            Some("output") => v.outputs.push(vr),
            _ => {}
        }
    }
    v
}

/// Every Real output of `fmu`.
fn outputs(fmu: &mut fmi::fmi2::instance::InstanceCS, vrs: &[u32]) -> Vec<f64> {
    get(fmu, vrs)
}

/// Steps of 1 ms, 1 s, 1e6 s, 1e300 s and DBL_MAX with no stop time: each returns; OK leaves
/// finite outputs, anything else leaves the outputs of the step's start (a step is a
/// transaction) and the master goes on from there with a normal step.
#[test]
fn huge_communication_steps_return() {
    for model in linear() {
        within(&format!("{model} huge steps"), move || {
            let import = import(model);
            let vrs = variables(model).outputs;
            let mut fmu = start(&import, "huge", &[]);
            let h = vr(
                &import,
                if model.starts_with("Half") {
                    "road.front.h"
                } else {
                    "road.h"
                },
            );
            fmu.set_real(&[h], &[0.01]).unwrap();
            let mut t = 0.0;
            for dt in [1e-3, 1.0, 1e6, 1e300, f64::MAX] {
                let before = outputs(&mut fmu, &vrs);
                match fmu.do_step(t, dt, true) {
                    Ok(_) => {
                        t += dt;
                        let after = outputs(&mut fmu, &vrs);
                        assert!(after.iter().all(|v| v.is_finite()), "{model} dt = {dt:e}");
                    }
                    Err(_) => {
                        assert!(dt > 1e6, "{model}: a step of {dt:e} s was refused");
                        let after = outputs(&mut fmu, &vrs);
                        assert_eq!(after, before, "{model}: outputs after a refused {dt:e} s");
                    }
                }
            }
        });
    }
}

/// Every Real parameter of every linear FMU at 1e-300, 1e-30, 1e30, 1e100, 1e300 and at its
/// declared min and max: refused by fmi2SetReal or fmi2ExitInitializationMode, or initialized
/// and then stepped by 1 ms and 1 s; every call returns (the hangs of issue 8 were
/// sprung_mass = 1e-300, a stiffness of 1e100 and a damping coefficient of 1e300), and an OK
/// step leaves every output finite.
#[test]
fn extreme_parameters_never_hang() {
    for model in linear() {
        within(&format!("{model} extreme parameters"), move || {
            let import = import(model);
            let vars = variables(model);
            for (name, p, min, max) in &vars.parameters {
                let mut values = vec![1e-300, 1e-30, 1e30, 1e100, 1e300];
                values.extend(min.iter().chain(max));
                for value in values {
                    let mut fmu = import.instantiate_cs("extreme", false, false).unwrap();
                    fmu.setup_experiment(None, 0.0, None).unwrap();
                    if fmu.set_real(&[*p], &[value]).is_err() {
                        continue;
                    }
                    fmu.enter_initialization_mode().unwrap();
                    if fmu.exit_initialization_mode().is_err() {
                        continue;
                    }
                    let mut t = 0.0;
                    for dt in [1e-3, 1.0] {
                        if fmu.do_step(t, dt, true).is_err() {
                            break;
                        }
                        t += dt;
                        let out = outputs(&mut fmu, &vars.outputs);
                        assert!(
                            out.iter().all(|v| v.is_finite()),
                            "{model}: {name} = {value:e}, step of {dt} s gave {out:?}"
                        );
                    }
                }
            }
        });
    }
}
