//! The model of one FMU for the frequency-domain analysis, built from the very code the FMU
//! runs: the generated description (names, units, start values), the FMU's `LinearBinding`
//! (the `SecondOrderSystem` and every output as an `Observation`) and its calculated
//! parameters. Roll1DOF, nonlinear in sin(phi), is analysed in its linearisation about phi = 0.

use nalgebra::dmatrix;

use super::params::{apply, Setting};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::fmus::linear_slave::{LinearBinding, LinearSetup};
use crate::fmus::{
    half_car_pitch_2dof::HalfCarPitch2DofFmu, half_car_pitch_4dof::HalfCarPitch4DofFmu,
    quarter_car_1dof::QuarterCar1DofFmu, quarter_car_2dof::QuarterCar2DofFmu,
    quarter_car_3dof::QuarterCar3DofFmu, quarter_car_absorber::QuarterCarAbsorberFmu,
    quarter_car_tire::QuarterCarTireFmu, roll_1dof, roll_3dof::Roll3DofLinearFmu,
};
use crate::linear::{Observation, SecondOrderSystem};
use crate::models::roll::{Roll3Dof, Roll3DofOutput, TireRoll};

/// What the road inputs of a model are.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RoadInputs {
    /// One height under a quarter car.
    Height,
    /// Heights under the front and rear axle (the rear sees the front's profile l/V later).
    AxleHeights,
    /// Transverse slopes under the front and rear axle (roll models).
    AxleSlopes,
}

/// One output as a linear observation, with the FMU's name and unit.
#[derive(Clone, Debug)]
pub struct NamedOutput {
    pub name: &'static str,
    pub unit: &'static str,
    pub observation: Observation,
}

/// A calculated parameter of the FMU.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Calculated {
    pub name: &'static str,
    pub unit: &'static str,
    pub value: f64,
}

/// A model ready for analysis.
#[derive(Clone, Debug)]
pub struct Model {
    pub id: &'static str,
    pub description: &'static ModelDescription,
    /// All variable values by slot (start values with the settings applied).
    pub values: Vec<f64>,
    pub system: SecondOrderSystem,
    pub outputs: Vec<NamedOutput>,
    pub calculated: Vec<Calculated>,
    /// Name of each generalized coordinate (its displacement output), in the system's order.
    pub coordinates: Vec<String>,
    /// Names of the road inputs (heights or slopes), in the system's input order.
    pub inputs: Vec<&'static str>,
    pub road: RoadInputs,
    /// What the analysis assumed (linearisation and the like).
    pub notes: Vec<String>,
}

type Build = fn(&Values) -> Result<LinearSetup, String>;

/// One FMU: description, road inputs and the builder of its linear model.
struct Entry {
    description: fn() -> &'static ModelDescription,
    road: fn() -> &'static [(u32, u32)],
    build: Build,
    note: Option<&'static str>,
}

fn entry<B: LinearBinding>() -> Entry {
    Entry {
        description: B::description,
        road: B::road,
        build: B::build,
        note: None,
    }
}

/// Every FMU the project ships, by modelIdentifier.
fn registry(id: &str) -> Option<Entry> {
    Some(match id {
        "QuarterCar1DOF" => entry::<QuarterCar1DofFmu>(),
        "QuarterCar2DOF" => entry::<QuarterCar2DofFmu>(),
        "QuarterCar3DOF" => entry::<QuarterCar3DofFmu>(),
        "QuarterCarAbsorber" => entry::<QuarterCarAbsorberFmu>(),
        "QuarterCarTire" => entry::<QuarterCarTireFmu>(),
        "HalfCarPitch2DOF" => entry::<HalfCarPitch2DofFmu>(),
        "HalfCarPitch4DOF" => entry::<HalfCarPitch4DofFmu>(),
        "Roll3DOF" => entry::<Roll3DofLinearFmu>(),
        "Roll1DOF" => Entry {
            description: || &crate::generated::Roll1DOF::DESCRIPTION,
            road: || &roll_1dof::ROAD,
            build: roll_1dof_linearised,
            note: Some(
                "Roll1DOF is nonlinear (m_s g h_G sin(phi), Eq. 26.119): analysed in its \
                 linearisation about phi = 0 (sin(phi) ~ phi, passenger phi'^2 terms dropped)",
            ),
        },
        _ => return None,
    })
}

/// The modelIdentifiers that can be analysed: every described model (`generated::ALL`) with a
/// linear model in the registry (all the vehicles; not RoadProfile).
pub fn model_ids() -> Vec<&'static str> {
    crate::generated::ALL
        .iter()
        .map(|d| d.model_identifier)
        .filter(|id| registry(id).is_some())
        .collect()
}

/// Roll1DOF about phi = 0: J phi'' + (G1 + G2) phi' + (chi1 + chi2 - m_s g h_G) phi =
/// G1 a1' + G2 a2' + chi1 a1 + chi2 a2 (Eq. 26.119 with sin(phi) ~ phi; Eq. 26.124), with the
/// body, axles and passenger the FMU builds, and the outputs of Roll3DOF's linear form.
fn roll_1dof_linearised(v: &Values) -> Result<LinearSetup, String> {
    use crate::fmus::roll_1dof::{roll_body, roll_calculated};
    use crate::generated::Roll1DOF::{vr, Parameters};
    let body = roll_body!(Parameters::from_values(v));
    body.validate()?;
    let [c1, c2] = body.axles.map(|a| a.roll_stiffness());
    let [g1, g2] = body.axles.map(|a| a.roll_damping());
    let system = SecondOrderSystem {
        mass: dmatrix![body.roll_inertia],
        damping: dmatrix![g1 + g2],
        stiffness: dmatrix![body.stability_margin()],
        input_stiffness: dmatrix![c1, c2],
        input_damping: dmatrix![g1, g2],
    };
    // Same kinematics as Roll3DOF's body row with the wheels on the road (phi_i = alpha_i).
    let z = || Observation::zero(1, 2);
    let moment = |i: usize, c: f64, g: f64| z().q(0, c).h(i, -c).qd(0, g).hd(i, -g);
    // Only the body and passenger enter the passenger observations.
    let no_tire = TireRoll {
        tire_stiffness: 0.0,
        tire_damping: 0.0,
        track: 0.0,
        unsprung_roll_inertia: 0.0,
    };
    let as_3dof = Roll3Dof {
        body,
        tires: [no_tire; 2],
    };
    let passenger = |o| shrink(&as_3dof.observation(o));
    let mut setup = LinearSetup::new(system)
        .state(0, vr::BODY_ROLL, vr::BODY_ROLL_RATE, v)
        .output(vr::BODY_ROLL_ACCELERATION, z().qdd(0, 1.0))
        .output(vr::SUSPENSION_FRONT_MOMENT, moment(0, c1, g1))
        .output(vr::SUSPENSION_REAR_MOMENT, moment(1, c2, g2))
        .output(
            vr::PASSENGER_LATERAL_ACCELERATION,
            passenger(Roll3DofOutput::PassengerLateral),
        )
        .output(
            vr::PASSENGER_VERTICAL_ACCELERATION,
            passenger(Roll3DofOutput::PassengerVertical),
        )
        .output(
            vr::PASSENGER_LATERAL_SPECIFIC_FORCE,
            passenger(Roll3DofOutput::PassengerLateralSpecificForce),
        );
    for (vr, value) in roll_calculated!(vr, body) {
        setup = setup.calculated(vr, value);
    }
    Ok(setup)
}

/// A body-only observation of the 3-DOF roll model as one of the 1-DOF model.
fn shrink(o: &Observation) -> Observation {
    o.first_coordinates(1)
}

impl Model {
    /// The model `id` with its start values and `settings` applied (by variable name, checked
    /// as the FMU checks them).
    pub fn new(id: &str, settings: &[Setting]) -> Result<Model, String> {
        let entry = registry(id).ok_or_else(|| {
            format!(
                "unknown model '{id}'; known models: {}",
                model_ids().join(", ")
            )
        })?;
        let description = (entry.description)();
        let values = apply(description, &description.start_values(), settings)?;
        Model::from_values(description, values)
    }

    /// The model for all variable values by slot (e.g. `self.values` with a change).
    pub fn from_values(
        description: &'static ModelDescription,
        values: Vec<f64>,
    ) -> Result<Model, String> {
        let id = description.model_identifier;
        let entry = registry(id).ok_or_else(|| format!("unknown model '{id}'"))?;
        let setup = (entry.build)(&Values {
            description,
            values: &values,
            // The analysed models have no String parameters or resources.
            strings: &[],
            resources: None,
        })?;
        let name = |vr: u32| description.variable(vr).expect("described by the binding");
        let mut outputs: Vec<NamedOutput> = Vec::new();
        for (vr, observation) in setup.outputs() {
            let v = name(*vr);
            // A value reference declared twice: the later observation wins, as in the FMU.
            outputs.retain(|o| o.name != v.name);
            outputs.push(NamedOutput {
                name: v.name,
                unit: v.unit,
                observation: observation.clone(),
            });
        }
        let calculated = setup
            .calculated_values()
            .iter()
            .map(|(vr, value)| Calculated {
                name: name(*vr).name,
                unit: name(*vr).unit,
                value: *value,
            })
            .collect();
        let inputs: Vec<&'static str> = (entry.road)().iter().map(|(h, _)| name(*h).name).collect();
        let road = match inputs.len() {
            1 => RoadInputs::Height,
            _ if inputs.iter().all(|n| n.contains("alpha")) => RoadInputs::AxleSlopes,
            _ => RoadInputs::AxleHeights,
        };
        let system = setup.system.clone();
        let coordinates = coordinate_names(&system, &outputs);
        let mut notes: Vec<String> = entry.note.map(String::from).into_iter().collect();
        if system.mass.diagonal().iter().any(|m| *m == 0.0) {
            notes.push(
                "a coordinate without inertia (unsprung roll inertia 0, Eq. 26.128) is solved \
                 as a first-order equation"
                    .into(),
            );
        }
        Ok(Model {
            id: description.model_identifier,
            description,
            values,
            system,
            outputs,
            calculated,
            coordinates,
            inputs,
            road,
            notes,
        })
    }

    /// The output called `name`.
    pub fn output(&self, name: &str) -> Option<&NamedOutput> {
        self.outputs.iter().find(|o| o.name == name)
    }

    /// Index of the output called `name`.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|o| o.name == name)
    }

    /// The calculated parameter called `name`.
    pub fn calculated(&self, name: &str) -> Option<f64> {
        self.calculated
            .iter()
            .find(|c| c.name == name)
            .map(|c| c.value)
    }

    /// Current value of the variable called `name`.
    pub fn value(&self, name: &str) -> Option<f64> {
        let v = super::params::variable_named(self.description, name)?;
        Some(self.values[self.description.slot(v.value_reference)?])
    }

    /// The comfort output: seat (half cars), body (quarter cars) or passenger lateral (roll)
    /// acceleration.
    pub fn comfort_output(&self) -> &'static str {
        first_present(
            self,
            &["seat.a", "body.a", "passenger.lateral_acceleration"],
        )
    }

    /// The road-holding outputs: the dynamic tire loads (Eq. 26.25), the tire or suspension
    /// roll moments for the roll models.
    pub fn road_holding_outputs(&self) -> Vec<&'static str> {
        let candidates: [&[&str]; 3] = [
            &["tire.force"],
            &["tire.front.force", "tire.rear.force"],
            &["tire.front.moment", "tire.rear.moment"],
        ];
        for names in candidates {
            if names.iter().all(|n| self.output(n).is_some()) {
                return names.to_vec();
            }
        }
        ["suspension.front.moment", "suspension.rear.moment"]
            .into_iter()
            .filter(|n| self.output(n).is_some())
            .collect()
    }
}

fn first_present(model: &Model, names: &[&'static str]) -> &'static str {
    names
        .iter()
        .copied()
        .find(|n| model.output(n).is_some())
        .unwrap_or(names[0])
}

/// Coordinate i is named after the output that is q_i alone (its state output).
fn coordinate_names(system: &SecondOrderSystem, outputs: &[NamedOutput]) -> Vec<String> {
    (0..system.dofs())
        .map(|i| {
            outputs
                .iter()
                .find(|o| o.observation.is_coordinate(i))
                .map_or_else(|| format!("q{i}"), |o| o.name.to_string())
        })
        .collect()
}
