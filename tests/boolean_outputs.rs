//! Boolean outputs in the generic FMI layer, through its C functions (in process, QuarterCar2DOF
//! with a unilateral tire and dry friction): `tire.airborne` and `friction.sticking` read true
//! and false with fmi2GetBoolean as the model's flags say (FMI 2.0 section 2.2.7: a discrete
//! output, its value at each communication point), in initialization mode and after steps; the
//! checks of every other call: refused before fmi2EnterInitializationMode (state table,
//! section 4.2.4), refused by fmi2GetReal (alone or among Reals) and by fmi2SetBoolean (an
//! output) with a message naming the variable; part of the FMU state.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use ride_comfort::fmi2::api_cosim as cs;
use ride_comfort::fmi2::api_lifecycle as lc;
use ride_comfort::fmi2::api_state as st;
use ride_comfort::fmi2::api_values as va;
use ride_comfort::fmi2::types::{
    fmi2Component, fmi2FMUstate, CallbackFunctions, Logger, Status, FMI2_CO_SIMULATION, FMI2_FALSE,
    FMI2_TRUE,
};
use ride_comfort::fmus::QuarterCar2DOF as S;
use ride_comfort::generated::QuarterCar2DOF::{vr, GUID};

/// Messages logged by the instances of this test, as (status, text).
static MESSAGES: Mutex<Vec<(c_int, String)>> = Mutex::new(Vec::new());

/// fmi2CallbackLogger, declared non-variadic: ABI compatible for the calls the layer makes
/// (its message is a complete text).
unsafe extern "C" fn record(
    _env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: the layer passes a NUL-terminated message.
    let text = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    MESSAGES.lock().unwrap().push((status, text));
}

fn callbacks() -> CallbackFunctions {
    type Plain =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: the same fixed arguments; the layer never passes variadic ones it needs read.
    let logger = unsafe { std::mem::transmute::<Plain, Logger>(record as Plain) };
    CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

/// One instance of QuarterCar2DOF, freed on drop.
struct Instance {
    c: fmi2Component,
    name: String,
    _functions: Box<CallbackFunctions>,
}

impl Instance {
    fn new(name: &str) -> Instance {
        let functions = Box::new(callbacks());
        let (cname, guid) = (CString::new(name).unwrap(), CString::new(GUID).unwrap());
        // SAFETY: valid C strings and callbacks that outlive the instance; no resources.
        let c = unsafe {
            lc::instantiate::<S>(
                cname.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                std::ptr::null(),
                &*functions,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        assert!(!c.is_null());
        Instance {
            c,
            name: name.to_string(),
            _functions: functions,
        }
    }

    /// A new instance after fmi2SetupExperiment (start 0, no tolerance, no stop time).
    fn set_up(name: &str) -> Instance {
        let i = Instance::new(name);
        // SAFETY: `i.c` is live.
        let status =
            unsafe { lc::setup_experiment::<S>(i.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0) };
        assert_eq!(status, Status::Ok);
        i
    }

    /// Unilateral tire, the wheel 10 cm above the road at the start (in the air), dry friction
    /// far above every force of the car (stuck).
    fn airborne_and_stuck(name: &str) -> Instance {
        let i = Instance::set_up(name);
        // SAFETY: `i.c` is live; the arrays hold the counts given.
        unsafe {
            let reals = [vr::WHEEL_Z, vr::FRICTION_FORCE];
            assert_eq!(
                va::set_real::<S>(i.c, reals.as_ptr(), 2, [0.1, 1e5].as_ptr()),
                Status::Ok
            );
            let unilateral = [vr::TIRE_UNILATERAL];
            assert_eq!(
                va::set_boolean::<S>(i.c, unilateral.as_ptr(), 1, [FMI2_TRUE].as_ptr()),
                Status::Ok
            );
        }
        i
    }

    fn booleans(&self, vrs: &[u32]) -> Result<Vec<bool>, String> {
        let mut out = vec![-1; vrs.len()];
        // SAFETY: `self.c` is live; `out` holds vrs.len() values.
        let status =
            unsafe { va::get_boolean::<S>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        match status {
            Status::Ok => {
                assert!(
                    out.iter().all(|b| *b == FMI2_TRUE || *b == FMI2_FALSE),
                    "{out:?}"
                );
                Ok(out.iter().map(|b| *b == FMI2_TRUE).collect())
            }
            s => Err(self.refusal(s)),
        }
    }

    fn reals(&self, vrs: &[u32]) -> Result<Vec<f64>, String> {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: as in `booleans`.
        let status =
            unsafe { va::get_real::<S>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        match status {
            Status::Ok => Ok(out),
            s => Err(self.refusal(s)),
        }
    }

    /// The status and the last message of an error.
    fn refusal(&self, status: Status) -> String {
        assert_eq!(status, Status::Error, "{}", self.name);
        let messages = MESSAGES.lock().unwrap();
        let last = messages
            .iter()
            .rev()
            .find(|(s, _)| *s == Status::Error as c_int);
        last.map(|(_, m)| m.clone())
            .expect("an error explains itself")
    }

    fn step(&self, t: f64, dt: f64) {
        // SAFETY: `self.c` is live.
        assert_eq!(
            unsafe { cs::do_step::<S>(self.c, t, dt, FMI2_TRUE) },
            Status::Ok
        );
    }

    fn enter(&self) {
        // SAFETY: `self.c` is live.
        assert_eq!(
            unsafe { lc::enter_initialization_mode::<S>(self.c) },
            Status::Ok
        );
    }

    fn exit(&self) {
        // SAFETY: `self.c` is live.
        assert_eq!(
            unsafe { lc::exit_initialization_mode::<S>(self.c) },
            Status::Ok
        );
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        lc::free_instance::<S>(self.c);
    }
}

const FLAGS: [u32; 2] = [vr::TIRE_AIRBORNE, vr::FRICTION_STICKING];

#[test]
fn boolean_outputs_read_true_and_false_through_fmi2_get_boolean() {
    let i = Instance::airborne_and_stuck("flags");
    i.enter();
    // Initialization mode: the outputs are initial unknowns (initial="calculated").
    assert_eq!(i.booleans(&FLAGS).unwrap(), [true, true]);
    i.exit();
    assert_eq!(i.booleans(&FLAGS).unwrap(), [true, true]);
    // The wheel falls onto the road and lands: airborne turns false; a real output meanwhile.
    let dt = 1e-3;
    let mut seen = Vec::new();
    for k in 0..1000 {
        i.step(k as f64 * dt, dt);
        seen.push(i.booleans(&FLAGS).unwrap());
        assert!(i.reals(&[vr::TIRE_TOTAL_FORCE]).unwrap()[0] >= 0.0);
    }
    let landed = seen.iter().position(|f| !f[0]).expect("the wheel lands");
    assert!(landed > 10, "in the air for {landed} steps");
    // Sticking throughout: 1e5 N of friction hold the suspension against every force.
    assert!(seen.iter().all(|f| f[1]));
    // The default car has no friction: never stuck; the tire is bilateral: never airborne.
    let plain = Instance::set_up("plain");
    plain.enter();
    plain.exit();
    plain.step(0.0, 0.01);
    assert_eq!(plain.booleans(&FLAGS).unwrap(), [false, false]);
}

#[test]
fn fmi2_get_boolean_before_initialization_mode_is_refused() {
    let i = Instance::airborne_and_stuck("early");
    let message = i.booleans(&FLAGS).unwrap_err();
    assert!(
        message.contains("fmi2GetBoolean") && message.contains("Instantiated"),
        "{message}"
    );
}

#[test]
fn fmi2_get_real_on_a_boolean_output_is_refused_naming_it() {
    for vrs in [
        vec![vr::TIRE_AIRBORNE],
        // among Reals (the one-pass path that serves a master's outputs)
        vec![vr::BODY_Z, vr::BODY_A, vr::FRICTION_STICKING],
    ] {
        let i = Instance::airborne_and_stuck("real");
        i.enter();
        i.exit();
        i.step(0.0, 1e-3);
        let message = i.reals(&vrs).unwrap_err();
        let name = if vrs.len() == 1 {
            "tire.airborne"
        } else {
            "friction.sticking"
        };
        assert!(
            message.contains(name) && message.contains("Boolean"),
            "{message}"
        );
    }
    // A Real output is no Boolean either.
    let i = Instance::airborne_and_stuck("bool");
    i.enter();
    let message = i.booleans(&[vr::BODY_Z]).unwrap_err();
    assert!(
        message.contains("body.z") && message.contains("Real"),
        "{message}"
    );
}

#[test]
fn fmi2_set_boolean_on_a_boolean_output_is_refused() {
    for init in [false, true] {
        let i = Instance::airborne_and_stuck("set");
        i.enter();
        if init {
            i.exit();
        }
        // SAFETY: `i.c` is live; one value.
        let status = unsafe { va::set_boolean::<S>(i.c, FLAGS.as_ptr(), 1, [FMI2_FALSE].as_ptr()) };
        let message = i.refusal(status);
        assert!(
            message.contains("tire.airborne") && message.contains("cannot be set"),
            "{message}"
        );
    }
}

#[test]
fn boolean_outputs_follow_the_fmu_state() {
    let i = Instance::airborne_and_stuck("state");
    i.enter();
    i.exit();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: `i.c` is live; `state` receives the handle.
    assert_eq!(
        unsafe { st::get_fmu_state::<S>(i.c, &mut state) },
        Status::Ok
    );
    let dt = 1e-3;
    let mut k = 0;
    while i.booleans(&FLAGS).unwrap()[0] {
        i.step(k as f64 * dt, dt);
        k += 1;
        assert!(k < 1000, "the wheel lands");
    }
    // SAFETY: `state` is this instance's.
    assert_eq!(unsafe { st::set_fmu_state::<S>(i.c, state) }, Status::Ok);
    assert_eq!(i.booleans(&FLAGS).unwrap(), [true, true]);
    // SAFETY: as above.
    assert_eq!(
        unsafe { st::free_fmu_state::<S>(i.c, &mut state) },
        Status::Ok
    );
}
