//! Accelerations at a passenger fixed to the rolling body, in body axes.

/// A point at `height` above the roll axis and `offset` to the side (body axes y, z).
#[derive(Clone, Copy, Debug)]
pub struct Passenger {
    pub height: f64,
    pub offset: f64,
}

/// d^k/dt^k of phi'^2 from the roll jet [phi, phi', phi'', phi''', ...], k <= 2.
fn rate_squared(jet: &[f64], k: usize) -> f64 {
    match k {
        0 => jet[1] * jet[1],
        1 => 2.0 * jet[1] * jet[2],
        _ => 2.0 * (jet[2] * jet[2] + jet[1] * jet[3]),
    }
}

/// d^k/dt^k of sin(phi), k <= 2.
fn sine(jet: &[f64], k: usize) -> f64 {
    let (s, c) = jet[0].sin_cos();
    match k {
        0 => s,
        1 => c * jet[1],
        _ => c * jet[2] - s * jet[1] * jet[1],
    }
}

impl Passenger {
    /// d^k/dt^k of the lateral acceleration a_y = -h phi'' - y phi'^2 (rigid rotation about the
    /// roll axis: tangential plus centripetal), for the jet [phi, ..., phi^(k+2)].
    pub fn lateral_acceleration(&self, jet: &[f64], k: usize) -> f64 {
        -self.height * jet[k + 2] - self.offset * rate_squared(jet, k)
    }

    /// d^k/dt^k of the vertical acceleration a_z = y phi'' - h phi'^2.
    pub fn vertical_acceleration(&self, jet: &[f64], k: usize) -> f64 {
        self.offset * jet[k + 2] - self.height * rate_squared(jet, k)
    }

    /// d^k/dt^k of the lateral specific force a_y + g sin(phi) (what a lateral accelerometer or
    /// the passenger feels: the body tilt adds a gravity component).
    pub fn lateral_specific_force(&self, jet: &[f64], k: usize, gravity: f64) -> f64 {
        self.lateral_acceleration(jet, k) + gravity * sine(jet, k)
    }
}
