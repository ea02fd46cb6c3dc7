//! RoadProfile (modelDescription/RoadProfile.xml): the road under the wheels of a vehicle whose
//! speed is an input, from `crate::road`. Its outputs are not states of a linear system: the
//! only state is the travelled distance; every output is a function of it (and of the speed).

use std::path::PathBuf;

use super::road_iri::RoadIri;
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::{Inputs, Slave, Values};
use crate::generated::RoadProfile::{vr, DESCRIPTION};
use crate::road::profile::{finite, positive};
use crate::road::{
    Bump, ClassLevel, Drive, Jet, MeasuredProfile, Motion, Profile, Ramp, RandomRoad,
    RandomRoadSpec, RoadClass, RoadSpectrum, SpatialBand, MAX_AXLES,
};

/// Where an output comes from.
#[derive(Clone, Copy)]
enum Source {
    Wheel(usize, usize),
    Centre(usize),
    Alpha(usize),
}

/// (value reference of the height, of its rate, source), for every road output.
const OUTPUTS: [(u32, u32, Source); 1 + 4 * MAX_AXLES] = {
    use Source::*;
    [
        (vr::ROAD_H, vr::ROAD_H_DOT, Wheel(0, 0)),
        (
            vr::ROAD_FRONT_LEFT_H,
            vr::ROAD_FRONT_LEFT_H_DOT,
            Wheel(0, 0),
        ),
        (
            vr::ROAD_FRONT_RIGHT_H,
            vr::ROAD_FRONT_RIGHT_H_DOT,
            Wheel(0, 1),
        ),
        (vr::ROAD_FRONT_H, vr::ROAD_FRONT_H_DOT, Centre(0)),
        (vr::ROAD_FRONT_ALPHA, vr::ROAD_FRONT_ALPHA_DOT, Alpha(0)),
        (vr::ROAD_REAR_LEFT_H, vr::ROAD_REAR_LEFT_H_DOT, Wheel(1, 0)),
        (
            vr::ROAD_REAR_RIGHT_H,
            vr::ROAD_REAR_RIGHT_H_DOT,
            Wheel(1, 1),
        ),
        (vr::ROAD_REAR_H, vr::ROAD_REAR_H_DOT, Centre(1)),
        (vr::ROAD_REAR_ALPHA, vr::ROAD_REAR_ALPHA_DOT, Alpha(1)),
        (
            vr::ROAD_AXLE3_LEFT_H,
            vr::ROAD_AXLE3_LEFT_H_DOT,
            Wheel(2, 0),
        ),
        (
            vr::ROAD_AXLE3_RIGHT_H,
            vr::ROAD_AXLE3_RIGHT_H_DOT,
            Wheel(2, 1),
        ),
        (vr::ROAD_AXLE3_H, vr::ROAD_AXLE3_H_DOT, Centre(2)),
        (vr::ROAD_AXLE3_ALPHA, vr::ROAD_AXLE3_ALPHA_DOT, Alpha(2)),
        (
            vr::ROAD_AXLE4_LEFT_H,
            vr::ROAD_AXLE4_LEFT_H_DOT,
            Wheel(3, 0),
        ),
        (
            vr::ROAD_AXLE4_RIGHT_H,
            vr::ROAD_AXLE4_RIGHT_H_DOT,
            Wheel(3, 1),
        ),
        (vr::ROAD_AXLE4_H, vr::ROAD_AXLE4_H_DOT, Centre(3)),
        (vr::ROAD_AXLE4_ALPHA, vr::ROAD_AXLE4_ALPHA_DOT, Alpha(3)),
    ]
};

/// The RoadProfile slave: the drive and the jets of every wheel at the current distance.
pub struct RoadProfileFmu {
    drive: Drive,
    axle_count: usize,
    /// Jets (d^k h/dx^k) per axle: [left, right, centre, alpha].
    jets: [[Jet; 4]; MAX_AXLES],
    /// The IRI of the first axle's tracks so far.
    iri: RoadIri,
    /// Every output shown finite at the end of the step just taken ([`Self::outputs_bounded`]).
    stepped_finite: bool,
}

/// Outputs whose magnitudes sum to at most this are each finite.
const FINITE_SUM: f64 = 1e300;

impl RoadProfileFmu {
    fn refresh(&mut self) {
        for axle in 0..MAX_AXLES {
            self.jets[axle] = if axle < self.axle_count {
                let [left, right] = self.drive.wheels(axle);
                let (centre, alpha) = self.drive.centre_and_slope(left, right);
                [left, right, centre, alpha]
            } else {
                [Jet::ZERO; 4]
            };
        }
    }

    /// Whether every output is finite at the speed `speed`: the travelled distance, the IRIs,
    /// and each jet's height and rate V h' (a slope alpha is a jet too) sum in magnitude to at
    /// most [`FINITE_SUM`] (a sum that is NaN or infinite if one of them is, or overflows).
    fn outputs_bounded(&self, speed: f64) -> bool {
        let jets = self.jets.iter().flatten().fold(0.0, |sum, jet| {
            let [h, slope, ..] = jet.0;
            sum + h.abs() + (speed * slope).abs()
        });
        let rest = self.drive.distance.abs() + self.iri.iri(0).abs() + self.iri.iri(1).abs();
        jets + rest <= FINITE_SUM
    }

    fn jet(&self, source: Source) -> Jet {
        match source {
            Source::Wheel(axle, track) => self.jets[axle][track],
            Source::Centre(axle) => self.jets[axle][2],
            Source::Alpha(axle) => self.jets[axle][3],
        }
    }

    /// (source, time-derivative order of the variable itself) of output `vr`.
    fn lookup(vr: u32) -> Option<(Source, u32)> {
        OUTPUTS.iter().find_map(|&(h, rate, source)| {
            if vr == h {
                Some((source, 0))
            } else if vr == rate {
                Some((source, 1))
            } else {
                None
            }
        })
    }

    /// (V, a): the speed at the current time and its slope over the coming step.
    fn speed(inputs: &Inputs) -> (f64, f64) {
        inputs.line(vr::VEHICLE_SPEED)
    }

    fn motion(&self, vr: u32, extra_order: u32, inputs: &Inputs) -> Option<f64> {
        let (speed, acceleration) = Self::speed(inputs);
        if vr == vr::TRAVELLED_DISTANCE {
            let d = [self.drive.distance, speed, acceleration, 0.0];
            return Some(d[extra_order.min(3) as usize]);
        }
        if let Some(track) = [vr::ROAD_FRONT_LEFT_IRI, vr::ROAD_FRONT_RIGHT_IRI]
            .iter()
            .position(|&iri| iri == vr)
        {
            // a running mean: its time derivatives are not provided (0)
            return Some(if extra_order == 0 {
                self.iri.iri(track)
            } else {
                0.0
            });
        }
        let (source, order) = Self::lookup(vr)?;
        let motion = Motion::from_jet(self.jet(source), speed, acceleration);
        Some(if order + extra_order > 3 {
            0.0 // beyond h⃛ (d⁴h/dt⁴ needs h'''' of the profile: not provided)
        } else {
            motion.order(order + extra_order)
        })
    }
}

/// Where the profile parameters are, by value reference: RoadProfile's own, or the built-in
/// road's of the vehicle FMUs (`road_source`), which offer the same choices.
pub struct ProfileVrs {
    pub random_explicit: u32,
    pub random_c: u32,
    pub random_n: u32,
    pub random_class: u32,
    pub random_class_level: u32,
    pub random_two_slope: u32,
    pub random_break_frequency: u32,
    pub random_high_n: u32,
    pub random_band_low: u32,
    pub random_band_high: u32,
    pub random_seed: u32,
    pub bump_height: u32,
    pub bump_length: u32,
    pub bump_position: u32,
    pub ramp_slope: u32,
    pub ramp_length: u32,
    pub ramp_position: u32,
    pub harmonic_amplitude: u32,
    pub harmonic_wavelength: u32,
    pub measured_file: u32,
    /// The prefix of the parameter names in messages ("" or "road.").
    pub prefix: &'static str,
}

/// RoadProfile's profile parameters.
const OWN: ProfileVrs = ProfileVrs {
    random_explicit: vr::RANDOM_EXPLICIT,
    random_c: vr::RANDOM_C,
    random_n: vr::RANDOM_N,
    random_class: vr::RANDOM_CLASS,
    random_class_level: vr::RANDOM_CLASS_LEVEL,
    random_two_slope: vr::RANDOM_TWO_SLOPE,
    random_break_frequency: vr::RANDOM_BREAK_FREQUENCY,
    random_high_n: vr::RANDOM_HIGH_N,
    random_band_low: vr::RANDOM_BAND_LOW,
    random_band_high: vr::RANDOM_BAND_HIGH,
    random_seed: vr::RANDOM_SEED,
    bump_height: vr::BUMP_HEIGHT,
    bump_length: vr::BUMP_LENGTH,
    bump_position: vr::BUMP_POSITION,
    ramp_slope: vr::RAMP_SLOPE,
    ramp_length: vr::RAMP_LENGTH,
    ramp_position: vr::RAMP_POSITION,
    harmonic_amplitude: vr::HARMONIC_AMPLITUDE,
    harmonic_wavelength: vr::HARMONIC_WAVELENGTH,
    measured_file: vr::MEASURED_FILE,
    prefix: "",
};

fn spectrum(v: &Values, r: &ProfileVrs) -> Result<RoadSpectrum, String> {
    let p = r.prefix;
    let single = if v.get(r.random_explicit) != 0.0 {
        RoadSpectrum::single(v.get(r.random_c), v.get(r.random_n))
    } else {
        let class = RoadClass::ALL
            .get(v.get(r.random_class) as usize)
            .ok_or(format!("{p}random.class must be one of A..H"))?;
        let level = [ClassLevel::Lower, ClassLevel::Mean, ClassLevel::Upper]
            .get(v.get(r.random_class_level) as usize)
            .ok_or(format!(
                "{p}random.class_level must be lower, mean or upper"
            ))?;
        class.spectrum(*level).ok_or(format!(
            "class {class:?} has no {level:?} bound in Table 26.1 (only B..H have a lower, A..G an upper one)"
        ))?
    };
    let spectrum = if v.get(r.random_two_slope) != 0.0 {
        RoadSpectrum::two_slope(
            single.coefficient,
            single.exponent,
            v.get(r.random_break_frequency),
            v.get(r.random_high_n),
        )
    } else {
        single
    };
    spectrum.validate().map_err(|e| format!("{p}random: {e}"))?;
    Ok(spectrum)
}

/// The CSV file named by `measured.file`: an absolute path, or a name in `resources/`.
fn measured_path(v: &Values, r: &ProfileVrs) -> Result<PathBuf, String> {
    let name = v.string(r.measured_file);
    let p = r.prefix;
    if name.is_empty() {
        return Err(format!("{p}measured.file is empty: name a CSV file"));
    }
    v.resource_file(name, &format!("{p}measured.file"))
}

/// The profile of kind `kind` (0 flat, 1 random, 2 bump, 3 ramp, 4 harmonic, 5 measured) from
/// the parameters at `r`, on two tracks `track_width` apart.
pub fn profile_from(
    v: &Values,
    r: &ProfileVrs,
    kind: i64,
    track_width: f64,
) -> Result<Profile, String> {
    let p = r.prefix;
    Ok(match kind {
        0 => Profile::Flat,
        1 => {
            let spec = RandomRoadSpec {
                spectrum: spectrum(v, r)?,
                band: SpatialBand {
                    low: v.get(r.random_band_low),
                    high: v.get(r.random_band_high),
                },
                seed: v.get(r.random_seed) as u64,
                track_width,
            };
            let road = RandomRoad::new(spec).map_err(|e| format!("{p}random: {e}"))?;
            Profile::Random(Box::new(road))
        }
        2 => {
            let bump = Bump {
                height: v.get(r.bump_height),
                length: v.get(r.bump_length),
                position: v.get(r.bump_position),
            };
            bump.validate().map_err(|e| format!("{p}{e}"))?;
            Profile::Bump(bump)
        }
        3 => {
            let ramp = Ramp {
                slope: v.get(r.ramp_slope),
                length: v.get(r.ramp_length),
                position: v.get(r.ramp_position),
                track_width,
            };
            ramp.validate().map_err(|e| format!("{p}{e}"))?;
            Profile::Ramp(ramp)
        }
        4 => {
            let (amplitude, wavelength) =
                (v.get(r.harmonic_amplitude), v.get(r.harmonic_wavelength));
            finite(&format!("{p}harmonic.amplitude"), amplitude)?;
            positive(&format!("{p}harmonic.wavelength"), wavelength)?;
            Profile::Harmonic {
                amplitude,
                wavelength,
            }
        }
        5 => Profile::Measured(Box::new(MeasuredProfile::read(&measured_path(v, r)?)?)),
        other => return Err(format!("the profile kind {other} is not one of 0..5")),
    })
}

fn profile(v: &Values) -> Result<Profile, String> {
    let kind = v.get(vr::PROFILE_KIND) as i64;
    profile_from(v, &OWN, kind, v.get(vr::TRACK_WIDTH))
}

impl Slave for RoadProfileFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn rate_inputs() -> &'static [(u32, u32)] {
        &[]
    }

    fn configure(v: &Values, _tolerance: Option<f64>) -> Result<Self, String> {
        let offsets = [
            0.0,
            v.get(vr::WHEELBASE),
            v.get(vr::AXLE3_OFFSET),
            v.get(vr::AXLE4_OFFSET),
        ];
        let track_width = v.get(vr::TRACK_WIDTH);
        let mut drive = Drive::new(profile(v)?, offsets, track_width);
        drive.distance = v.get(vr::START_DISTANCE);
        let mut iri = RoadIri::new(drive.distance, v.get(vr::IRI_SAMPLE_SPACING))?;
        iri.advance(&mut drive.profile, drive.distance)?;
        let mut slave = RoadProfileFmu {
            drive,
            axle_count: v.get(vr::AXLE_COUNT) as usize,
            jets: [[Jet::ZERO; 4]; MAX_AXLES],
            iri,
            stepped_finite: false,
        };
        slave.refresh();
        Ok(slave)
    }

    fn take_calculated_parameters(&mut self) -> Vec<(u32, f64)> {
        Vec::new()
    }

    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        self.motion(vr, 0, inputs)
    }

    fn outputs_surely_finite(&self, inputs: &Inputs) -> bool {
        self.outputs_bounded(Self::speed(inputs).0)
    }

    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        self.stepped_finite = false;
        let (speed, acceleration) = Self::speed(inputs);
        self.drive.advance(speed, acceleration, dt)?;
        self.iri
            .advance(&mut self.drive.profile, self.drive.distance)?;
        self.refresh();
        // The outputs at the step's end, with the speed where the layer moves it.
        self.stepped_finite = self.outputs_bounded(speed + acceleration * dt);
        Ok(())
    }

    fn stepped_outputs_surely_finite(&self) -> bool {
        self.stepped_finite
    }

    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64> {
        self.motion(vr, order, inputs)
    }

    /// The rates V·h' depend on the speed: ∂(V h')/∂V = h'; heights and slopes do not.
    fn partial_derivative(&self, unknown: u32, known: u32, _inputs: &Inputs) -> Option<f64> {
        if [
            vr::TRAVELLED_DISTANCE,
            vr::ROAD_FRONT_LEFT_IRI,
            vr::ROAD_FRONT_RIGHT_IRI,
        ]
        .contains(&unknown)
        {
            return Some(0.0);
        }
        let (source, order) = Self::lookup(unknown)?;
        Some(if order == 1 && known == vr::VEHICLE_SPEED {
            self.jet(source).0[1]
        } else {
            0.0
        })
    }

    /// The distance, then the IRI meters.
    fn save_state(&self) -> Vec<f64> {
        let mut out = Vec::new();
        self.save_state_into(&mut out);
        out
    }

    /// As `save_state`, into the layer's buffer (no allocation once it has room).
    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.push(self.drive.distance);
        self.iri.save_into(out);
    }

    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        match state {
            [distance, iri @ ..] if distance.is_finite() => {
                self.iri.restore(iri)?;
                self.drive.distance = *distance;
                self.refresh();
                self.stepped_finite = false;
                Ok(())
            }
            _ => Err(format!(
                "a RoadProfile state starts with a finite distance, got {} numbers",
                state.len()
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// RoadProfile configured from its start values with profile kind `kind`.
    fn configured(kind: f64) -> (Vec<f64>, RoadProfileFmu) {
        let mut current = DESCRIPTION.start_values();
        current[DESCRIPTION.slot(vr::PROFILE_KIND).unwrap()] = kind;
        let strings: Vec<(u32, String)> = DESCRIPTION
            .string_starts
            .iter()
            .map(|(vr, text)| (*vr, text.to_string()))
            .collect();
        let values = Values {
            description: &DESCRIPTION,
            values: &current,
            strings: &strings,
            resources: None,
        };
        let slave = RoadProfileFmu::configure(&values, None).unwrap();
        (current, slave)
    }

    fn inputs<'a>(values: &'a [f64], derivatives: &'a [Option<f64>]) -> Inputs<'a> {
        Inputs {
            description: &DESCRIPTION,
            values,
            derivatives,
            rate_of: &[],
        }
    }

    /// The outputs' bound at a step's end (the layer then skips evaluating every output): on
    /// the random road (kind 1) and a harmonic one (kind 4), at a speed that ramps, every
    /// output read after each step is finite and the bound shows it; a height of 2e300, a
    /// slope of 1e300 (the rate 3e301 at 30 m/s), a NaN height and a speed of f64::MAX (its
    /// rates V h' near overflow) are not shown finite.
    #[test]
    fn the_step_bound_shows_finite_outputs_and_not_the_others() {
        for kind in [1.0, 4.0] {
            let (mut current, mut slave) = configured(kind);
            let speed = DESCRIPTION.slot(vr::VEHICLE_SPEED).unwrap();
            let mut derivatives = vec![None; DESCRIPTION.input_slots()];
            derivatives[speed] = Some(3.0);
            for _ in 0..200 {
                slave.step(0.01, &inputs(&current, &derivatives)).unwrap();
                current[speed] += 3.0 * 0.01;
                let moved = inputs(&current, &derivatives);
                assert!(slave.stepped_outputs_surely_finite(), "kind {kind}");
                assert!(slave.outputs_surely_finite(&moved));
                for vr in DESCRIPTION.computed_reals {
                    let y = slave.evaluate(*vr, &moved).unwrap();
                    assert!(y.is_finite(), "kind {kind}, output {vr}: {y}");
                }
            }
            assert!(slave.outputs_bounded(current[speed]));
            assert!(!slave.outputs_bounded(f64::MAX));
            for (k, bad) in [(0, 2e300), (1, 1e300), (0, f64::NAN)] {
                let kept = slave.jets[0][0];
                slave.jets[0][0].0[k] = bad;
                assert!(!slave.outputs_bounded(30.0), "entry {k} = {bad}");
                slave.jets[0][0] = kept;
            }
        }
    }

    /// The state the layer saves before each step, into its kept buffer, is the FMU state.
    #[test]
    fn save_state_into_a_used_buffer_is_the_state() {
        let (current, mut slave) = configured(1.0);
        let derivatives = vec![None; DESCRIPTION.input_slots()];
        let inputs = inputs(&current, &derivatives);
        let mut buffer = vec![f64::NAN; 3];
        for _ in 0..50 {
            slave.step(0.05, &inputs).unwrap();
            slave.save_state_into(&mut buffer);
            assert_eq!(buffer, slave.save_state());
        }
        let mut copy = configured(1.0).1;
        copy.restore_state(&buffer).unwrap();
        assert_eq!(copy.save_state(), buffer);
    }
}
