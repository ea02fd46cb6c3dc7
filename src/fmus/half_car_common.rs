//! What the two half-car bindings share: the body and suspension parameters and the calculated
//! parameters of sections 26.5.1-26.5.3, for either FMU's generated `vr` module, and the
//! comfort outputs of the linear variants.

use crate::models::half_car::{HalfCarSummary, PitchBody};

/// `PitchBody`, front and rear `AxleSuspension` from either FMU's generated `Parameters`, by the
/// common variable names (the compiler checks both descriptions have them).
macro_rules! half_car_parameters {
    ($p:expr) => {{
        use crate::models::half_car::{AxleSuspension, PitchBody};
        let body = PitchBody {
            sprung_mass: $p.sprung_mass,
            pitch_inertia: $p.pitch_inertia,
            front_distance: $p.front_axle_distance,
            rear_distance: $p.rear_axle_distance,
        };
        let front = AxleSuspension {
            spring_stiffness: $p.front_spring_stiffness,
            damping_coefficient: $p.front_damping_coefficient,
        };
        let rear = AxleSuspension {
            spring_stiffness: $p.rear_spring_stiffness,
            damping_coefficient: $p.rear_damping_coefficient,
        };
        (body, front, rear)
    }};
}

/// Adds the calculated parameters of a `HalfCarSummary` to a `LinearSetup`.
macro_rules! half_car_calculated {
    ($vr:ident, $setup:expr, $s:expr) => {{
        use crate::models::checks::hz;
        let s = &$s;
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        $setup
            .calculated($vr::WHEELBASE, s.wheelbase)
            .calculated($vr::RADIUS_OF_GYRATION, s.radius_of_gyration)
            .calculated($vr::DYNAMIC_INDEX, s.dynamic_index)
            .calculated($vr::FRONT_MASS_SHARE, s.front_mass_share)
            .calculated($vr::REAR_MASS_SHARE, s.rear_mass_share)
            .calculated($vr::FRONT_QUARTER_CAR_FREQUENCY, hz(s.front_quarter_car))
            .calculated($vr::REAR_QUARTER_CAR_FREQUENCY, hz(s.rear_quarter_car))
            .calculated($vr::PITCH_CENTER_DISTANCE, s.pitch_center_distance)
            .calculated($vr::NATURAL_FREQUENCY_1, hz(s.natural_frequencies[0]))
            .calculated($vr::NATURAL_FREQUENCY_2, hz(s.natural_frequencies[1]))
            .calculated($vr::BOUNCE_FREQUENCY, hz(s.modes.bounce_frequency))
            .calculated($vr::PITCH_FREQUENCY, hz(s.modes.pitch_frequency))
            .calculated($vr::BOUNCE_NODE_POSITION, s.modes.bounce_node())
            .calculated($vr::PITCH_NODE_POSITION, s.modes.pitch_node())
            .calculated(
                $vr::OLLEY_FRONT_TO_REAR_FREQUENCY_RATIO,
                s.olley.front_to_rear_frequency_ratio,
            )
            .calculated(
                $vr::OLLEY_BOUNCE_TO_PITCH_FREQUENCY_RATIO,
                s.olley.bounce_to_pitch_frequency_ratio,
            )
            .calculated($vr::OLLEY_FRONT_BELOW_REAR, flag(s.olley.front_below_rear))
            .calculated(
                $vr::OLLEY_BOUNCE_BELOW_1_2_PITCH,
                flag(s.olley.bounce_below_1_2_pitch),
            )
            .calculated(
                $vr::OLLEY_BOUNCE_BELOW_1_3_HZ,
                flag(s.olley.bounce_below_1_3_hz),
            )
            .calculated(
                $vr::OLLEY_PITCH_BELOW_1_3_HZ,
                flag(s.olley.pitch_below_1_3_hz),
            )
    }};
}

/// The comfort outputs of a linear half car (`$car`: `HalfCar2Dof` or `HalfCar4Dof`) with the
/// static axle loads `loads` ([`static_loads`]): `half_car_comfort!` on its tire forces and
/// suspension deflections, front then rear.
macro_rules! linear_half_car_comfort {
    ($vr:ident, $values:expr, $car_type:ident, $car:expr, $loads:expr $(,)?) => {{
        use crate::fmus::comfort_outputs::half_car_comfort;
        let car = &$car;
        let tires = [car.tire_force(0), car.tire_force(1)];
        let deflections = [car.suspension_deflection(0), car.suspension_deflection(1)];
        half_car_comfort!(
            $vr,
            $values,
            $car_type,
            car.seat_position,
            tires,
            $loads,
            deflections,
        )
    }};
}

/// Static axle loads \[N\] (front, rear): the sprung-mass shares m_s b/l, m_s a/l (Eq. 26.78)
/// and the axle's unsprung mass (0 for the rigid-tire HalfCarPitch2DOF), times g.
pub fn static_loads(summary: &HalfCarSummary, unsprung: [f64; 2], gravity: f64) -> [f64; 2] {
    [
        (summary.front_mass_share + unsprung[0]) * gravity,
        (summary.rear_mass_share + unsprung[1]) * gravity,
    ]
}

/// [`static_loads`] from the body alone (the same shares, Eq. 26.78: the same bits).
pub fn body_static_loads(body: &PitchBody, unsprung: [f64; 2], gravity: f64) -> [f64; 2] {
    [
        (body.front_mass_share() + unsprung[0]) * gravity,
        (body.rear_mass_share() + unsprung[1]) * gravity,
    ]
}

pub(crate) use {half_car_calculated, half_car_parameters, linear_half_car_comfort};
