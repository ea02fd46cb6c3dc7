//! What a binding declares for the comfort statistics ([`ComfortSpec`]: channels, their
//! weightings, and which output reports which [`Figure`] of which channel), for the linear
//! (exact, `fmus::comfort_outputs`) and the ODE ([`super::ode`]) paths alike.

use super::statistics::{ChannelStatistics, Statistics};
use super::weighting::Weighting;
use crate::linear::Observation;

/// The channels (a signal `C` of the model, optionally weighted) and which output reports
/// which figure of which channel, and whether the statistics are computed
/// (`comfort.enabled`). `C`: an `Observation` of a linear model, an output of an ODE model.
#[derive(Clone, Debug)]
pub struct ComfortSpec<C = Observation> {
    pub enabled: bool,
    pub channels: Vec<(C, Option<Weighting>)>,
    /// (value reference, channel, figure)
    pub figures: Vec<(u32, usize, Figure)>,
}

impl<C> Default for ComfortSpec<C> {
    fn default() -> Self {
        ComfortSpec {
            enabled: false,
            channels: Vec::new(),
            figures: Vec::new(),
        }
    }
}

impl<C> ComfortSpec<C> {
    /// An empty spec with room for the largest one (the roll models': 10 channels, 34
    /// figures): no regrowth while a binding declares it (issue 13, set-up).
    pub fn with_room() -> Self {
        ComfortSpec {
            enabled: false,
            channels: Vec::with_capacity(12),
            figures: Vec::with_capacity(40),
        }
    }

    pub fn channel(mut self, signal: C, weighting: Option<Weighting>) -> Self {
        self.channels.push((signal, weighting));
        self
    }

    /// Output `vr` is `figure` of the last channel added.
    pub fn figure(mut self, vr: u32, figure: Figure) -> Self {
        let k = self.channels.len().saturating_sub(1);
        self.figures.push((vr, k, figure));
        self
    }
}

/// Which figure of a channel an output reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Figure {
    /// The (weighted) signal now.
    Signal,
    /// r.m.s. since the start (ISO 2631-1 §6.1).
    Rms,
    /// The running r.m.s. now, √E with E(t) = (1/τ) ∫ a²(u) e^{(u − t)/τ} du (ISO 2631-1
    /// §6.3.1, exponential form, τ = 1 s): the quantity whose maximum is [`Figure::Mtvv`].
    RunningRms,
    /// Maximum transient vibration value (ISO 2631-1 §6.3.1, τ = 1 s).
    Mtvv,
    /// Vibration dose value (ISO 2631-1 §6.3.2).
    Vdv,
    /// ∫ |a| dt (the accumulated suspension travel of Eq. 26.34, errata).
    AbsIntegral,
    /// max(0, max a) since the start (e.g. the largest jounce).
    MaxPositive,
    /// max(0, −min a) since the start (e.g. the largest rebound).
    MaxNegative,
    /// Peak |a| over the r.m.s. since the start (ISO 2631-1 §6.2).
    CrestFactor,
    /// Motion sickness dose value (∫ a² dt)^½ (ISO 2631-1 §9, Annex D), for a W_f channel.
    Msdv,
    /// r.m.s. over a static value (the dynamic tire load over the static load (m_s + m_u) g).
    RmsRatio(f64),
    /// The static value plus the smallest a seen: the smallest total tire load, static load
    /// plus the dynamic load (positive in compression); the static value before any step.
    MinTotal(f64),
    /// [`Figure::MinTotal`] over the static value: the lift-off margin (1: no dynamic load
    /// yet, 0: the tire just left the road, negative: it would have pulled); 0 for a static
    /// value that is not positive.
    LiftOffMargin(f64),
}

impl Figure {
    /// Figure of channel `k` of `s`; `signal` is the channel's signal now (for
    /// [`Figure::Signal`]).
    pub fn value(self, s: &Statistics, k: usize, signal: impl FnOnce() -> f64) -> f64 {
        self.value_of(s.time, &s.channels[k], signal)
    }

    /// Figure of the accumulators `c` after `time` (as [`Figure::value`]).
    pub fn value_of(self, time: f64, c: &ChannelStatistics, signal: impl FnOnce() -> f64) -> f64 {
        match self {
            Figure::Signal => signal(),
            Figure::Rms => c.rms(time),
            Figure::RunningRms => c.running_rms(),
            Figure::Mtvv => c.mtvv(),
            Figure::Vdv => c.vdv(),
            Figure::AbsIntegral => c.abs_integral,
            Figure::MaxPositive => seeded(c.max, signal).max(0.0),
            Figure::MaxNegative => (-seeded(c.min, signal)).max(0.0),
            Figure::CrestFactor => c.crest_factor(time),
            Figure::Msdv => c.msdv(),
            Figure::RmsRatio(load) if load > 0.0 => c.rms(time) / load,
            Figure::MinTotal(load) => load + seeded(c.min, signal),
            Figure::LiftOffMargin(load) if load > 0.0 => (load + seeded(c.min, signal)) / load,
            Figure::RmsRatio(_) | Figure::LiftOffMargin(_) => 0.0,
        }
    }

    /// Whether the figure needs the channel's extremes (max, min).
    pub fn needs_extremes(self) -> bool {
        matches!(
            self,
            Figure::MaxPositive
                | Figure::MaxNegative
                | Figure::CrestFactor
                | Figure::MinTotal(_)
                | Figure::LiftOffMargin(_)
        )
    }
}

/// An extreme so far, or before the first step (none yet: ±∞) the signal now: the start is part
/// of "since the start", as an integrated run's trackers are seeded with it.
fn seeded(extreme: f64, signal: impl FnOnce() -> f64) -> f64 {
    match extreme.is_finite() {
        true => extreme,
        false => signal(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tire load channel: ∫F² = 4·10⁴ N²s over 1 s (r.m.s. 200 N), min −3000 N, on a static
    /// load of 2500 N: ratio 0.08, minimum total −500 N, margin −0.2; a zero static load gives
    /// 0 ratios; before any step the extremes are the signal now (a dynamic load of −500 N:
    /// minimum total 2000 N, margin 0.8; travel 0.02 m either way).
    #[test]
    fn load_figures() {
        let mut s = Statistics::new(1);
        let none = || f64::NAN;
        assert_eq!(Figure::MinTotal(2500.0).value(&s, 0, || -500.0), 2000.0);
        assert_eq!(Figure::LiftOffMargin(2500.0).value(&s, 0, || -500.0), 0.8);
        assert_eq!(Figure::MaxPositive.value(&s, 0, || 0.02), 0.02);
        assert_eq!(Figure::MaxNegative.value(&s, 0, || -0.02), 0.02);
        assert_eq!(Figure::MaxNegative.value(&s, 0, || 0.02), 0.0);
        s.time = 1.0;
        s.channels[0].square_integral = 4e4;
        s.channels[0].min = -3000.0;
        s.channels[0].max = 1000.0;
        assert_eq!(Figure::RmsRatio(2500.0).value(&s, 0, none), 0.08);
        assert_eq!(Figure::MinTotal(2500.0).value(&s, 0, none), -500.0);
        assert_eq!(Figure::LiftOffMargin(2500.0).value(&s, 0, none), -0.2);
        assert_eq!(Figure::LiftOffMargin(0.0).value(&s, 0, none), 0.0);
        assert_eq!(Figure::RmsRatio(0.0).value(&s, 0, none), 0.0);
        assert_eq!(Figure::CrestFactor.value(&s, 0, none), 15.0);
        assert_eq!(Figure::Msdv.value(&s, 0, none), 200.0);
        s.channels[0].running_mean_square = 0.25;
        assert_eq!(Figure::RunningRms.value(&s, 0, none), 0.5);
        assert_eq!(Figure::Signal.value(&s, 0, || 7.0), 7.0);
    }
}
