//! Shared helpers of the integration tests: the packaged FMUs, loaded through the `fmi` crate
//! exactly as an importing tool does.
#![allow(dead_code)]

pub mod analysis;

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;

/// Models that, with their default parameters, are integrated by an error-controlled method
/// rather than the exact linear step (Roll3DOF: massless axles, the first-order Eq. 26.128).
pub const INTEGRATED: &[&str] = &["Roll1DOF", "Roll3DOF"];

pub fn fmu_path(model_identifier: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu")
        .join(format!("{model_identifier}.fmu"));
    assert!(
        path.exists(),
        "{} is missing: run scripts/build.sh first",
        path.display()
    );
    path
}

pub fn import(model_identifier: &str) -> Fmi2Import {
    fmi::import::from_path(fmu_path(model_identifier)).expect("the fmi crate imports the FMU")
}

/// Variable value references by name, from the packaged modelDescription.xml.
pub fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// An initialized co-simulation instance.
pub fn start(import: &Fmi2Import, name: &str, parameters: &[(&str, f64)]) -> InstanceCS {
    let mut instance = import
        .instantiate_cs(name, false, false)
        .expect("instantiate");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    for (p, value) in parameters {
        instance
            .set_real(&[vr(import, p)], &[*value])
            .expect("set parameter");
    }
    instance.enter_initialization_mode().expect("enter init");
    instance.exit_initialization_mode().expect("exit init");
    instance
}

pub fn get(instance: &mut InstanceCS, vrs: &[u32]) -> Vec<f64> {
    let mut out = vec![0.0; vrs.len()];
    instance.get_real(vrs, &mut out).expect("getReal");
    out
}

pub fn step(instance: &InstanceCS, t: f64, dt: f64) {
    instance.do_step(t, dt, true).expect("doStep");
}

/// FMUs that are signal sources, not vehicles: their input is the speed, not a road, so the
/// generic vehicle tests (which drive every input as a road) leave them to their own tests
/// (python/tests/test_road_profile.py). Mirrors SOURCES in python/tests/conftest.py.
pub const SOURCES: &[&str] = &["RoadProfile"];

/// Every vehicle model identifier this crate packages.
pub fn all_models() -> Vec<&'static str> {
    ride_comfort::generated::ALL
        .iter()
        .map(|d| d.model_identifier)
        .filter(|id| !SOURCES.contains(id))
        .collect()
}
