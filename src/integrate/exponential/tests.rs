//! The Picard iteration's settled limit (`Slot::settled`) ends only iterations that the full
//! check would end at the same pass: with it and without it, the same bits.

use super::*;
use crate::integrate::OdeModel;
use crate::models::roll::Roll1Dof;

#[test]
fn the_settled_limit_ends_only_iterations_that_would_end_anyway() {
    let mut car = Roll1Dof::example_26_11();
    car.axles[1].anti_roll_bar_stiffness = 3000.0;
    let nominal = OdeModel::nominal(&car);
    // Large angles (0.25 rad, a second pass needed) and small ones (the first pass settles
    // when the remainder is below the tolerance's reach).
    for (phi0, amplitude) in [(0.25, 0.2), (1e-4, 1e-4)] {
        let x0 = car.state_from(phi0, -0.8 * phi0, [0.0, 0.0]);
        for rtol in [1e-8, 1e-12] {
            for (dt, steps) in [(1e-4, 300), (1e-3, 300), (0.05, 40)] {
                let mut quick = ExponentialStepper::new(&car, rtol, &nominal).unwrap();
                let mut full = quick.clone();
                let i = full.slot(dt).unwrap();
                let limit = full.slots[i].settled;
                assert!(limit > 0.0 && limit.is_finite(), "{limit}");
                // change <= -inf never holds: every pass updates the stages and checks them.
                full.slots[i].settled = f64::NEG_INFINITY;
                let (mut x, mut y) = (x0, x0);
                for k in 0..steps {
                    let t = k as f64 * dt;
                    let u0 = [amplitude * (3.0 * t).sin(), amplitude * (2.0 * t).cos()];
                    let r = [3.0 * amplitude * (3.0 * t).cos(), 0.0];
                    quick.step(&car, dt, &mut x, &u0, &r).unwrap();
                    full.step(&car, dt, &mut y, &u0, &r).unwrap();
                    assert_eq!(
                        x.map(f64::to_bits),
                        y.map(f64::to_bits),
                        "phi0 {phi0}, rtol {rtol}, dt {dt}, step {k}"
                    );
                }
            }
        }
    }
}
