//! The ODE slave's own undo (`Slave::undo_step`) and its outputs' bound at the step's end
//! (`Slave::stepped_outputs_surely_finite`), on Roll1DOF: exponential (the default) and
//! Dormand-Prince (comfort statistics on: the step-size memory moves too).

use super::*;
use crate::fmi2::slave::Slave;
use crate::fmus::roll_1dof::Roll1DofFmu;
use crate::generated::Roll1DOF::{vr, DESCRIPTION};

type Roll = OdeSlave<Roll1DofFmu>;

fn configure(set: &[(u32, f64)]) -> (Roll, Vec<f64>) {
    let mut v = DESCRIPTION.start_values();
    for &(vr, x) in set {
        v[DESCRIPTION.slot(vr).unwrap()] = x;
    }
    let view = Values {
        description: &DESCRIPTION,
        values: &v,
        strings: &[],
        resources: None,
    };
    (Roll::configure(&view, None).unwrap(), v)
}

fn inputs<'a>(v: &'a [f64], d: &'a [Option<f64>]) -> Inputs<'a> {
    Inputs {
        description: &DESCRIPTION,
        values: v,
        derivatives: d,
        rate_of: Roll::rate_inputs(),
    }
}

/// A step undone leaves the slave as a state restored from before it (bit for bit: state,
/// time, step-size memory), and the step taken again gives the same bits as the first time.
/// The bound after each step says "finite" (all small; without the comfort statistics) like
/// the layer's own bound with the inputs moved along their lines.
#[test]
fn an_undone_step_is_as_if_not_taken() {
    for comfort in [0.0, 1.0] {
        let (mut slave, mut v) =
            configure(&[(vr::BODY_ROLL, 0.05), (vr::COMFORT_ENABLED, comfort)]);
        let d = vec![None; v.len()];
        let slot = |vr| DESCRIPTION.slot(vr).unwrap();
        for k in 0..40 {
            let t = k as f64 * 1e-3;
            v[slot(vr::ROAD_FRONT_ALPHA)] = 0.02 * (7.0 * t).sin();
            v[slot(vr::ROAD_FRONT_ALPHA_DOT)] = 0.14 * (7.0 * t).cos();
            let before = slave.save_state();
            slave.step(1e-3, &inputs(&v, &d)).unwrap();
            let after = slave.save_state();
            // (with the comfort statistics: not shown, the layer evaluates the outputs)
            assert_eq!(slave.stepped_outputs_surely_finite(), comfort == 0.0);
            let mut moved = v.clone();
            moved[slot(vr::ROAD_FRONT_ALPHA)] += v[slot(vr::ROAD_FRONT_ALPHA_DOT)] * 1e-3;
            assert_eq!(
                slave.outputs_surely_finite(&inputs(&moved, &d)),
                comfort == 0.0,
                "the layer's own bound (none with the comfort statistics)"
            );
            assert!(slave.undoes_steps());
            slave.undo_step();
            assert!(!slave.stepped_outputs_surely_finite());
            let bits = |s: &[f64]| s.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(
                bits(&slave.save_state()),
                bits(&before),
                "comfort {comfort}, {k}"
            );
            slave.step(1e-3, &inputs(&v, &d)).unwrap();
            assert_eq!(
                bits(&slave.save_state()),
                bits(&after),
                "comfort {comfort}, {k}"
            );
        }
        // The comfort run is Dormand-Prince's: its step-size memory is set by the steps.
        let h = slave.save_state()[slave.x.len() + 1];
        assert_eq!(h > 0.0, comfort == 1.0, "step size {h}");
    }
}
