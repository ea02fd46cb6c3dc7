//! The opt-in comfort statistics of a linear FMU (issue 10): channels of the model's outputs,
//! optionally ISO 2631-1 weighted, advanced by `comfort::ComfortStepper` in place of the bare
//! exact step when the Boolean parameter `comfort.enabled` is true (guide: `src/comfort/mod.rs`).

use nalgebra::DVector;

use crate::comfort::{Channel, ComfortStepper, Statistics, WeightedSystem};
pub use crate::comfort::{ComfortSpec, Figure};
use crate::linear::{OutputRow, SecondOrderSystem, StateSpace};

/// The quarter cars' comfort outputs (issue 10) from the generated `vr` module of any quarter
/// car (the compiler checks each declares them): W_k on the body acceleration (and its crest
/// factor), the unweighted body acceleration, the dynamic tire load (r.m.s., its ratio to the
/// static load, the smallest total load and the lift-off margin), the relative velocity of the
/// travel integral (Eq. 26.34, corrected: docs/chapter-notes.md), the suspension deflection,
/// and W_f on the body acceleration (MSDV).
macro_rules! quarter_car_comfort {
    ($vr:ident, $values:expr, $body_a:expr, $tire:expr, $static_load:expr, $travel:expr,
     $deflection:expr $(,)?) => {{
        use crate::comfort::Weighting;
        use crate::fmus::comfort_outputs::{ComfortSpec, Figure};
        let (body_a, load) = ($body_a, $static_load);
        ComfortSpec {
            enabled: $values.get($vr::COMFORT_ENABLED) != 0.0,
            ..ComfortSpec::with_room()
        }
        .channel(body_a.clone(), Some(Weighting::Wk))
        .figure($vr::COMFORT_BODY_A_W, Figure::Signal)
        .figure($vr::COMFORT_BODY_A_W_RMS, Figure::Rms)
        .figure($vr::COMFORT_BODY_RUNNING_RMS, Figure::RunningRms)
        .figure($vr::COMFORT_BODY_MTVV, Figure::Mtvv)
        .figure($vr::COMFORT_BODY_VDV, Figure::Vdv)
        .figure($vr::COMFORT_BODY_CREST_FACTOR, Figure::CrestFactor)
        .channel(body_a.clone(), None)
        .figure($vr::COMFORT_BODY_A_RMS, Figure::Rms)
        .channel($tire, None)
        .figure($vr::TIRE_FORCE_RMS, Figure::Rms)
        .figure($vr::TIRE_FORCE_RMS_RATIO, Figure::RmsRatio(load))
        .figure($vr::TIRE_LOAD_MIN, Figure::MinTotal(load))
        .figure($vr::TIRE_LIFT_OFF_MARGIN, Figure::LiftOffMargin(load))
        .channel($travel, None)
        .figure($vr::SUSPENSION_TRAVEL_ACCUMULATED, Figure::AbsIntegral)
        .channel($deflection, None)
        .figure($vr::SUSPENSION_TRAVEL_MAX_JOUNCE, Figure::MaxPositive)
        .figure($vr::SUSPENSION_TRAVEL_MAX_REBOUND, Figure::MaxNegative)
        .channel(body_a, Some(Weighting::Wf))
        .figure($vr::COMFORT_BODY_A_WF, Figure::Signal)
        .figure($vr::COMFORT_BODY_MSDV, Figure::Msdv)
    }};
}

/// The half cars' comfort outputs (issue 10) from the generated `vr` module of either half car:
/// W_k on the heave acceleration (and W_f, MSDV) and at the seat (`seat.position`), W_e on the
/// pitch acceleration, and the dynamic tire load of each axle against its static load
/// (`loads`: front, rear), and the largest jounce and rebound of each suspension (`deflections`).
macro_rules! half_car_comfort {
    ($vr:ident, $values:expr, $car:ident, $seat:expr, $tires:expr, $loads:expr,
     $deflections:expr $(,)?) => {{
        use crate::comfort::Weighting;
        use crate::fmus::comfort_outputs::{ComfortSpec, Figure};
        let (heave, [front, rear], [front_load, rear_load]) =
            ($car::heave_acceleration(), $tires, $loads);
        let [front_deflection, rear_deflection] = $deflections;
        ComfortSpec {
            enabled: $values.get($vr::COMFORT_ENABLED) != 0.0,
            ..ComfortSpec::with_room()
        }
        .channel(heave.clone(), Some(Weighting::Wk))
        .figure($vr::COMFORT_BODY_A_W, Figure::Signal)
        .figure($vr::COMFORT_BODY_A_W_RMS, Figure::Rms)
        .figure($vr::COMFORT_BODY_RUNNING_RMS, Figure::RunningRms)
        .figure($vr::COMFORT_BODY_MTVV, Figure::Mtvv)
        .figure($vr::COMFORT_BODY_VDV, Figure::Vdv)
        .figure($vr::COMFORT_BODY_CREST_FACTOR, Figure::CrestFactor)
        .channel(heave.clone(), None)
        .figure($vr::COMFORT_BODY_A_RMS, Figure::Rms)
        .channel(heave, Some(Weighting::Wf))
        .figure($vr::COMFORT_BODY_A_WF, Figure::Signal)
        .figure($vr::COMFORT_BODY_MSDV, Figure::Msdv)
        .channel($car::point_acceleration($seat), Some(Weighting::Wk))
        .figure($vr::COMFORT_SEAT_A_W, Figure::Signal)
        .figure($vr::COMFORT_SEAT_A_W_RMS, Figure::Rms)
        .figure($vr::COMFORT_SEAT_RUNNING_RMS, Figure::RunningRms)
        .figure($vr::COMFORT_SEAT_MTVV, Figure::Mtvv)
        .figure($vr::COMFORT_SEAT_VDV, Figure::Vdv)
        .figure($vr::COMFORT_SEAT_CREST_FACTOR, Figure::CrestFactor)
        .channel($car::pitch_acceleration(), Some(Weighting::We))
        .figure($vr::COMFORT_PITCH_A_W, Figure::Signal)
        .figure($vr::COMFORT_PITCH_A_W_RMS, Figure::Rms)
        .figure($vr::COMFORT_PITCH_RUNNING_RMS, Figure::RunningRms)
        .figure($vr::COMFORT_PITCH_MTVV, Figure::Mtvv)
        .figure($vr::COMFORT_PITCH_VDV, Figure::Vdv)
        .figure($vr::COMFORT_PITCH_CREST_FACTOR, Figure::CrestFactor)
        .channel(front, None)
        .figure($vr::TIRE_FRONT_FORCE_RMS, Figure::Rms)
        .figure(
            $vr::TIRE_FRONT_FORCE_RMS_RATIO,
            Figure::RmsRatio(front_load),
        )
        .figure($vr::TIRE_FRONT_LOAD_MIN, Figure::MinTotal(front_load))
        .figure(
            $vr::TIRE_FRONT_LIFT_OFF_MARGIN,
            Figure::LiftOffMargin(front_load),
        )
        .channel(rear, None)
        .figure($vr::TIRE_REAR_FORCE_RMS, Figure::Rms)
        .figure($vr::TIRE_REAR_FORCE_RMS_RATIO, Figure::RmsRatio(rear_load))
        .figure($vr::TIRE_REAR_LOAD_MIN, Figure::MinTotal(rear_load))
        .figure(
            $vr::TIRE_REAR_LIFT_OFF_MARGIN,
            Figure::LiftOffMargin(rear_load),
        )
        .channel(front_deflection, None)
        .figure($vr::SUSPENSION_FRONT_TRAVEL_MAX_JOUNCE, Figure::MaxPositive)
        .figure(
            $vr::SUSPENSION_FRONT_TRAVEL_MAX_REBOUND,
            Figure::MaxNegative,
        )
        .channel(rear_deflection, None)
        .figure($vr::SUSPENSION_REAR_TRAVEL_MAX_JOUNCE, Figure::MaxPositive)
        .figure($vr::SUSPENSION_REAR_TRAVEL_MAX_REBOUND, Figure::MaxNegative)
    }};
}

/// The roll models' comfort outputs (issue 10) from the generated `vr` module of either roll
/// model, over their signal type (`Observation`s of the linear Roll3DOF, outputs of an ODE
/// model): W_d on the passenger's lateral acceleration, W_k (the vertical acceleration of the
/// issue's "body vertical acceleration with Wk in every model": in a roll model it is the
/// passenger's) and W_f (MSDV) on the vertical one, W_e on the roll acceleration, the
/// unweighted r.m.s. of both passenger accelerations, and the largest jounce and rebound of
/// each suspension (`deflections`: front, rear, at the spring offsets).
macro_rules! roll_comfort {
    ($vr:ident, $values:expr, $lateral:expr, $vertical:expr, $roll:expr,
     $deflections:expr $(,)?) => {{
        use crate::comfort::{ComfortSpec, Figure, Weighting};
        let (lateral, vertical) = ($lateral, $vertical);
        let [front, rear] = $deflections;
        ComfortSpec {
            enabled: $values.get($vr::COMFORT_ENABLED) != 0.0,
            ..ComfortSpec::with_room()
        }
        .channel(lateral.clone(), Some(Weighting::Wd))
        .figure($vr::COMFORT_PASSENGER_LATERAL_A_W, Figure::Signal)
        .figure($vr::COMFORT_PASSENGER_LATERAL_A_W_RMS, Figure::Rms)
        .figure(
            $vr::COMFORT_PASSENGER_LATERAL_RUNNING_RMS,
            Figure::RunningRms,
        )
        .figure($vr::COMFORT_PASSENGER_LATERAL_MTVV, Figure::Mtvv)
        .figure($vr::COMFORT_PASSENGER_LATERAL_VDV, Figure::Vdv)
        .figure(
            $vr::COMFORT_PASSENGER_LATERAL_CREST_FACTOR,
            Figure::CrestFactor,
        )
        .channel(lateral, None)
        .figure($vr::COMFORT_PASSENGER_LATERAL_A_RMS, Figure::Rms)
        .channel(vertical.clone(), Some(Weighting::Wf))
        .figure($vr::COMFORT_PASSENGER_VERTICAL_A_WF, Figure::Signal)
        .figure($vr::COMFORT_PASSENGER_VERTICAL_MSDV, Figure::Msdv)
        .channel(vertical.clone(), Some(Weighting::Wk))
        .figure($vr::COMFORT_PASSENGER_VERTICAL_A_W, Figure::Signal)
        .figure($vr::COMFORT_PASSENGER_VERTICAL_A_W_RMS, Figure::Rms)
        .figure(
            $vr::COMFORT_PASSENGER_VERTICAL_RUNNING_RMS,
            Figure::RunningRms,
        )
        .figure($vr::COMFORT_PASSENGER_VERTICAL_MTVV, Figure::Mtvv)
        .figure($vr::COMFORT_PASSENGER_VERTICAL_VDV, Figure::Vdv)
        .figure(
            $vr::COMFORT_PASSENGER_VERTICAL_CREST_FACTOR,
            Figure::CrestFactor,
        )
        .channel(vertical, None)
        .figure($vr::COMFORT_PASSENGER_VERTICAL_A_RMS, Figure::Rms)
        .channel($roll, Some(Weighting::We))
        .figure($vr::COMFORT_ROLL_A_W, Figure::Signal)
        .figure($vr::COMFORT_ROLL_A_W_RMS, Figure::Rms)
        .figure($vr::COMFORT_ROLL_RUNNING_RMS, Figure::RunningRms)
        .figure($vr::COMFORT_ROLL_MTVV, Figure::Mtvv)
        .figure($vr::COMFORT_ROLL_VDV, Figure::Vdv)
        .figure($vr::COMFORT_ROLL_CREST_FACTOR, Figure::CrestFactor)
        .channel(front, None)
        .figure($vr::SUSPENSION_FRONT_TRAVEL_MAX_JOUNCE, Figure::MaxPositive)
        .figure(
            $vr::SUSPENSION_FRONT_TRAVEL_MAX_REBOUND,
            Figure::MaxNegative,
        )
        .channel(rear, None)
        .figure($vr::SUSPENSION_REAR_TRAVEL_MAX_JOUNCE, Figure::MaxPositive)
        .figure($vr::SUSPENSION_REAR_TRAVEL_MAX_REBOUND, Figure::MaxNegative)
    }};
}

/// Roll3DOF's tire figures appended to a [`roll_comfort`] spec: the r.m.s. of each axle's
/// dynamic tire roll moment (`moments`: front, rear) and of the dynamic load of each of its
/// tires, the moment over the track (`tracks`; the pair carries M as ±M/t at ±t/2). No ratio to
/// a static load, smallest total load or lift-off margin: Eq. 26.127 has no static tire load
/// (the sprung mass's split between the axles and the unsprung masses are not parameters).
macro_rules! roll_tire_comfort {
    ($vr:ident, $spec:expr, $moments:expr, $tracks:expr $(,)?) => {{
        use crate::comfort::Figure;
        let ([front, rear], [front_track, rear_track]) = ($moments, $tracks);
        $spec
            .channel(front, None)
            .figure($vr::TIRE_FRONT_MOMENT_RMS, Figure::Rms)
            // r.m.s. of M/t: "RmsRatio" divides the r.m.s. by the track here.
            .figure($vr::TIRE_FRONT_FORCE_RMS, Figure::RmsRatio(front_track))
            .channel(rear, None)
            .figure($vr::TIRE_REAR_MOMENT_RMS, Figure::Rms)
            .figure($vr::TIRE_REAR_FORCE_RMS, Figure::RmsRatio(rear_track))
    }};
}

pub(crate) use {half_car_comfort, quarter_car_comfort, roll_comfort, roll_tire_comfort};

/// Most sub-intervals (ρ η ≤ 1, `ComfortStepper`) one step may take: a longer step of a stiff
/// model is refused instead of hanging the master.
const MAX_SUB_INTERVALS: usize = 100_000;

/// The running statistics of an enabled [`ComfortSpec`].
#[derive(Clone, Debug)]
pub struct ComfortRun {
    stepper: ComfortStepper,
    /// The filter states f of ζ = [x; f; h; r].
    filters: DVector<f64>,
    statistics: Statistics,
}

impl ComfortRun {
    pub fn new(
        spec: &ComfortSpec,
        system: &SecondOrderSystem,
        space: &StateSpace,
    ) -> Result<ComfortRun, String> {
        let channels: Vec<Channel> = spec
            .channels
            .iter()
            .map(|(o, w)| Channel {
                row: OutputRow::new(system, space, o).augmented(),
                weighting: *w,
            })
            .collect();
        let weighted = WeightedSystem::new(&space.a, &space.b, &channels)?;
        let stepper = ComfortStepper::new(weighted);
        Ok(ComfortRun {
            filters: DVector::zeros(stepper.system().filter_states()),
            statistics: stepper.statistics(),
            stepper,
        })
    }

    fn full_state(&self, x: &DVector<f64>) -> DVector<f64> {
        let mut state = self.stepper.system().extend_state(x);
        let n = x.len();
        state
            .rows_mut(n, self.filters.len())
            .copy_from(&self.filters);
        state
    }

    /// Advances x (and the filters) by `dt` along the road lines (h, r), adding the step to the
    /// statistics; on an error nothing changes.
    pub fn advance(
        &mut self,
        x: &mut DVector<f64>,
        h: &[f64],
        r: &[f64],
        dt: f64,
    ) -> Result<(), String> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!("the step size {dt} is not positive and finite"));
        }
        if h.iter().chain(r).any(|v| !v.is_finite()) {
            return Err("a road input (height or rate) is not finite".into());
        }
        let n = self.stepper.sub_intervals(dt);
        if n > MAX_SUB_INTERVALS {
            return Err(format!(
                "the step {dt} s needs {n} sub-intervals for the comfort statistics (at most \
                 {MAX_SUB_INTERVALS}): take shorter steps"
            ));
        }
        let mut state = self.full_state(x);
        let mut statistics = self.statistics.clone();
        self.stepper.advance(&mut state, &mut statistics, h, r, dt);
        if state.iter().any(|v| !v.is_finite()) {
            return Err("the comfort step gave a non-finite state".into());
        }
        let nx = x.len();
        x.copy_from(&state.rows(0, nx));
        self.filters.copy_from(&state.rows(nx, self.filters.len()));
        self.statistics = statistics;
        Ok(())
    }

    /// Figure `figure` of channel `k` with the state x and the road (h, r) now.
    pub fn value(&self, k: usize, figure: Figure, x: &DVector<f64>, h: &[f64], r: &[f64]) -> f64 {
        let signal = || self.stepper.system().signal(k, &self.full_state(x), h, r);
        figure.value(&self.statistics, k, signal)
    }

    /// Filter states then the statistics, appended to `out` (the FMU state after x).
    pub fn save_into(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(self.filters.as_slice());
        out.extend(self.statistics.to_vec());
    }

    /// How many numbers [`ComfortRun::save_into`] appends.
    pub fn saved_len(&self) -> usize {
        self.filters.len() + self.statistics.to_vec().len()
    }

    /// The inverse of [`ComfortRun::save_into`].
    pub fn restore(&mut self, saved: &[f64]) -> Result<(), String> {
        let nf = self.filters.len();
        if saved.len() != self.saved_len() {
            return Err(format!(
                "expected {} comfort state values, got {}",
                self.saved_len(),
                saved.len()
            ));
        }
        let (filters, statistics) = saved.split_at(nf);
        // max and min start at ∓∞: only NaN and non-finite filter states are refused.
        if filters.iter().any(|v| !v.is_finite()) || statistics.iter().any(|v| v.is_nan()) {
            return Err("the comfort state is not finite".into());
        }
        let channels = self.statistics.channels.len();
        self.statistics = Statistics::from_slice(statistics, channels)?;
        self.filters.copy_from_slice(filters);
        Ok(())
    }
}
