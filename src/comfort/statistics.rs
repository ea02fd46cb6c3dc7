//! The accumulators of the comfort statistics and the figures derived from them (a_w, running
//! r.m.s., MTVV, VDV, MSDV, crest factor, ∫|a|), saved and restored as a `Vec<f64>` bit for
//! bit. [`super::stepper::ComfortStepper`] fills them, exactly over each step.

/// Integration time τ of the running r.m.s. \[s\] (ISO 2631-1 §6.3.1).
pub const RUNNING_TIME: f64 = 1.0;

/// Accumulators of one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelStatistics {
    /// ∫ a² dt
    pub square_integral: f64,
    /// ∫ a⁴ dt
    pub fourth_integral: f64,
    /// E, the exponentially averaged mean square with time constant τ = 1 s.
    pub running_mean_square: f64,
    /// max E over the run.
    pub max_running_mean_square: f64,
    pub max: f64,
    pub min: f64,
    /// ∫ |a| dt (e.g. the accumulated suspension travel ∫ |ż_s − ż_u| dt of Eq. 26.34).
    pub abs_integral: f64,
}

impl Default for ChannelStatistics {
    fn default() -> Self {
        ChannelStatistics {
            square_integral: 0.0,
            fourth_integral: 0.0,
            running_mean_square: 0.0,
            max_running_mean_square: 0.0,
            max: f64::NEG_INFINITY,
            min: f64::INFINITY,
            abs_integral: 0.0,
        }
    }
}

/// Accumulators per channel (the length of a `to_array`).
pub(crate) const FIELDS: usize = 7;

impl ChannelStatistics {
    fn to_array(self) -> [f64; FIELDS] {
        [
            self.square_integral,
            self.fourth_integral,
            self.running_mean_square,
            self.max_running_mean_square,
            self.max,
            self.min,
            self.abs_integral,
        ]
    }

    pub(crate) fn from_array(v: &[f64]) -> ChannelStatistics {
        ChannelStatistics {
            square_integral: v[0],
            fourth_integral: v[1],
            running_mean_square: v[2],
            max_running_mean_square: v[3],
            max: v[4],
            min: v[5],
            abs_integral: v[6],
        }
    }
}

impl ChannelStatistics {
    /// r.m.s. over `time`, (∫ a² dt / T)^½ (ISO 2631-1 §6.1); 0 before any step.
    pub fn rms(&self, time: f64) -> f64 {
        if time > 0.0 {
            (self.square_integral / time).sqrt()
        } else {
            0.0
        }
    }

    /// The running r.m.s. now, √E (exponential form of ISO 2631-1 §6.3.1, τ = 1 s).
    pub fn running_rms(&self) -> f64 {
        self.running_mean_square.sqrt()
    }

    /// MTVV, the maximum of the running r.m.s. (ISO 2631-1 §6.3.1).
    pub fn mtvv(&self) -> f64 {
        self.max_running_mean_square.sqrt()
    }

    /// Peak |a| (0 before any step).
    pub fn peak(&self) -> f64 {
        self.max.max(-self.min).max(0.0)
    }

    /// Crest factor, peak |a| over the r.m.s. over `time` (ISO 2631-1 §6.2); 0 for a zero
    /// signal.
    pub fn crest_factor(&self, time: f64) -> f64 {
        let rms = self.rms(time);
        if rms > 0.0 {
            self.peak() / rms
        } else {
            0.0
        }
    }

    /// VDV = (∫ a⁴ dt)^¼ [m/s^1.75] (ISO 2631-1 §6.3.2).
    pub fn vdv(&self) -> f64 {
        self.fourth_integral.powf(0.25)
    }

    /// MSDV = (∫ a² dt)^½ [m/s^1.5] (ISO 2631-1 Annex D, for a Wf channel).
    pub fn msdv(&self) -> f64 {
        self.square_integral.sqrt()
    }
}

/// The accumulators of every channel and the time integrated so far.
#[derive(Clone, Debug, PartialEq)]
pub struct Statistics {
    pub time: f64,
    pub channels: Vec<ChannelStatistics>,
}

impl Statistics {
    pub fn new(channels: usize) -> Statistics {
        Statistics {
            time: 0.0,
            channels: vec![ChannelStatistics::default(); channels],
        }
    }

    /// [time, then 7 numbers per channel], for the FMU state.
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v = vec![self.time];
        v.extend(self.channels.iter().flat_map(|c| c.to_array()));
        v
    }

    /// The inverse of [`Statistics::to_vec`].
    pub fn from_slice(v: &[f64], channels: usize) -> Result<Statistics, String> {
        if v.len() != 1 + FIELDS * channels {
            return Err(format!(
                "statistics of {channels} channels have {} numbers, got {}",
                1 + FIELDS * channels,
                v.len()
            ));
        }
        Ok(Statistics {
            time: v[0],
            channels: v[1..]
                .chunks_exact(FIELDS)
                .map(ChannelStatistics::from_array)
                .collect(),
        })
    }

    /// r.m.s. since the start, (∫ a² dt / T)^½ (ISO 2631-1 §6.1); 0 before any step.
    pub fn rms(&self, k: usize) -> f64 {
        self.channels[k].rms(self.time)
    }

    /// The running r.m.s. now (exponential form of ISO 2631-1 §6.3.1, τ = 1 s).
    pub fn running_rms(&self, k: usize) -> f64 {
        self.channels[k].running_rms()
    }

    /// MTVV, the maximum of the running r.m.s. (ISO 2631-1 §6.3.1).
    pub fn mtvv(&self, k: usize) -> f64 {
        self.channels[k].mtvv()
    }

    /// Peak |a| (0 before any step).
    pub fn peak(&self, k: usize) -> f64 {
        self.channels[k].peak()
    }

    /// Crest factor, peak |a| over r.m.s. (ISO 2631-1 §6.2); 0 for a zero signal.
    pub fn crest_factor(&self, k: usize) -> f64 {
        self.channels[k].crest_factor(self.time)
    }

    /// VDV = (∫ a⁴ dt)^¼ [m/s^1.75] (ISO 2631-1 §6.3.2).
    pub fn vdv(&self, k: usize) -> f64 {
        self.channels[k].vdv()
    }

    /// ∫ |a| dt.
    pub fn abs_integral(&self, k: usize) -> f64 {
        self.channels[k].abs_integral
    }

    /// MSDV = (∫ a² dt)^½ [m/s^1.5] (ISO 2631-1 Annex D, for a Wf channel).
    pub fn msdv(&self, k: usize) -> f64 {
        self.channels[k].msdv()
    }
}
