//! The refinements of the response spectra that the CLI applies by default: the ISO 2631-1
//! frequency weighting each output gets (the assignment of issue 10, "Comfort and road-holding
//! outputs") and the isotropic left/right coherence of the two wheel tracks (`road::coherence`).

use super::spectral::RoadCase;
use crate::comfort::Weighting;
use crate::road::coherence;

/// The ISO 2631-1 weighting of output `name`: Wk for the vertical accelerations of the body
/// and the seat (and the roll models' passenger), We for the pitch and roll accelerations, Wd
/// for the passenger's lateral acceleration; None for every other output.
pub fn assigned_weighting(name: &str) -> Option<Weighting> {
    match name {
        "body.a" | "seat.a" | "passenger.vertical_acceleration" => Some(Weighting::Wk),
        "body.pitch_acceleration" | "body.roll_acceleration" => Some(Weighting::We),
        "passenger.lateral_acceleration" => Some(Weighting::Wd),
        _ => None,
    }
}

/// Short name of a weighting for tables and JSON ("Wk", "Wd", "We", "Wf").
pub fn weighting_name(w: Weighting) -> &'static str {
    match w {
        Weighting::Wk => "Wk",
        Weighting::Wd => "Wd",
        Weighting::We => "We",
        Weighting::Wf => "Wf",
    }
}

/// The start value of RoadProfile's parameter `name` (its `track_width` and `wheelbase` are the
/// CLI's defaults for models that have none, as in the time-domain studies).
pub fn road_profile_start(name: &str) -> Option<f64> {
    crate::generated::RoadProfile::DESCRIPTION
        .variables
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| v.start)
}

impl RoadCase {
    /// γ(n) of the isotropic road between two tracks `self.track` apart (Dodds & Robson 1973,
    /// `road::coherence::isotropic`), with the local exponent of the spectrum's branch at n,
    /// as RoadProfile synthesises its right track.
    pub fn isotropic_coherence(&self, n: f64) -> f64 {
        let s = &self.spectrum;
        let w = if n <= s.break_frequency {
            s.exponent
        } else {
            s.high_exponent
        };
        coherence::isotropic(w, n, self.track)
    }
}
