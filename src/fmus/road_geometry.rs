//! Where each vehicle FMU's road inputs are on the built-in road (`road_source`): which input
//! is which point of the road, and the axle and track distances, from the model's own
//! parameters where it has them (the half cars' a + b, Roll3DOF's front track), else from the
//! road's (`road.wheelbase`, `road.track_width`).

use super::road_source::{Point, RoadGeometry};
use crate::fmi2::slave::Values;
use crate::generated::fragments::vr as road;

/// A quarter car on the left track.
macro_rules! quarter_car_geometry {
    ($name:ident, $model:ident) => {
        pub struct $name;
        impl RoadGeometry for $name {
            fn lines() -> &'static [(u32, u32, Point)] {
                use crate::generated::$model::vr;
                &[(vr::ROAD_H, vr::ROAD_H_DOT, Point::Left(0))]
            }
            fn layout(v: &Values) -> (f64, f64) {
                (0.0, v.get(road::ROAD_TRACK_WIDTH))
            }
        }
    };
}

quarter_car_geometry!(QuarterCar1DofRoad, QuarterCar1DOF);
quarter_car_geometry!(QuarterCar2DofRoad, QuarterCar2DOF);
quarter_car_geometry!(QuarterCar3DofRoad, QuarterCar3DOF);
quarter_car_geometry!(QuarterCarAbsorberRoad, QuarterCarAbsorber);
quarter_car_geometry!(QuarterCarTireRoad, QuarterCarTire);

/// A half car on the centreline, the rear axle a + b (Eq. 26.95) behind the front.
macro_rules! half_car_geometry {
    ($name:ident, $model:ident) => {
        pub struct $name;
        impl RoadGeometry for $name {
            fn lines() -> &'static [(u32, u32, Point)] {
                use crate::generated::$model::vr;
                &[
                    (vr::ROAD_FRONT_H, vr::ROAD_FRONT_H_DOT, Point::Centre(0)),
                    (vr::ROAD_REAR_H, vr::ROAD_REAR_H_DOT, Point::Centre(1)),
                ]
            }
            fn layout(v: &Values) -> (f64, f64) {
                use crate::generated::$model::vr;
                let wheelbase = v.get(vr::FRONT_AXLE_DISTANCE) + v.get(vr::REAR_AXLE_DISTANCE);
                (wheelbase, v.get(road::ROAD_TRACK_WIDTH))
            }
        }
    };
}

half_car_geometry!(HalfCarPitch2DofRoad, HalfCarPitch2DOF);
half_car_geometry!(HalfCarPitch4DofRoad, HalfCarPitch4DOF);

/// The transverse slopes under the front and rear axle.
macro_rules! roll_lines {
    ($model:ident) => {{
        use crate::generated::$model::vr;
        &[
            (
                vr::ROAD_FRONT_ALPHA,
                vr::ROAD_FRONT_ALPHA_DOT,
                Point::Alpha(0),
            ),
            (
                vr::ROAD_REAR_ALPHA,
                vr::ROAD_REAR_ALPHA_DOT,
                Point::Alpha(1),
            ),
        ]
    }};
}

/// Roll1DOF has no track of its own: the road's track width.
pub struct Roll1DofRoad;

impl RoadGeometry for Roll1DofRoad {
    fn lines() -> &'static [(u32, u32, Point)] {
        roll_lines!(Roll1DOF)
    }
    fn layout(v: &Values) -> (f64, f64) {
        (v.get(road::ROAD_WHEELBASE), v.get(road::ROAD_TRACK_WIDTH))
    }
}

/// Roll3DOF: the road's two tracks are the front wheels' (front.track apart); the rear wheels
/// run in the same tracks.
pub struct Roll3DofRoad;

impl RoadGeometry for Roll3DofRoad {
    fn lines() -> &'static [(u32, u32, Point)] {
        roll_lines!(Roll3DOF)
    }
    fn layout(v: &Values) -> (f64, f64) {
        use crate::generated::Roll3DOF::vr;
        (v.get(road::ROAD_WHEELBASE), v.get(vr::FRONT_TRACK))
    }
}
