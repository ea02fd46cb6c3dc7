//! Ready co-simulation systems as SSP 1.0 packages (System Structure and Parameterization):
//! `<name>.ssp` = a zip of `SystemStructure.ssd` and the FMUs under `resources/`.
//!
//! Every connector, connection and parameter is checked against the generated model
//! descriptions (the variables' single source of truth): a name that is not an output of the
//! source, an input of the destination or a parameter of the component is refused.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use crate::fmi2::description::{Causality, Kind, ModelDescription};
use crate::generated;

/// A parameter value in a system.
#[derive(Clone, Copy, Debug)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Boolean(bool),
}

/// One FMU of a system: instance name, model, parameter values.
pub struct Component {
    pub name: &'static str,
    pub model: &'static ModelDescription,
    pub parameters: Vec<(&'static str, Value)>,
}

/// A system: components, connections (from, output) → (to, input), observed outputs,
/// experiment.
pub struct System {
    pub name: &'static str,
    pub description: &'static str,
    pub components: Vec<Component>,
    pub connections: Vec<(&'static str, &'static str, &'static str, &'static str)>,
    /// (component, output): unconnected outputs declared as connectors too, the results a
    /// master records (fmpy's SSP master records connectors only).
    pub observed: Vec<(&'static str, &'static str)>,
    pub stop_time: f64,
    pub step_size: f64,
}

/// The road connected to a vehicle by the variables both share: every road input of the
/// vehicle (`road.*`) from the RoadProfile output of the same name.
fn road_to(
    vehicle: &'static ModelDescription,
) -> Vec<(&'static str, &'static str, &'static str, &'static str)> {
    vehicle
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input && v.name.starts_with("road."))
        .map(|v| ("road", v.name, "vehicle", v.name))
        .collect()
}

/// The start value of a variable of a model description (the one source of the value).
fn start(model: &ModelDescription, name: &str) -> f64 {
    model
        .variables
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| v.start)
        .unwrap_or_else(|| panic!("{}: no start value of {name}", model.model_identifier))
}

/// The vehicle's outputs `names` as observed connectors.
fn observe(names: &[&'static str]) -> Vec<(&'static str, &'static str)> {
    names.iter().map(|&n| ("vehicle", n)).collect()
}

fn vehicle(model: &'static ModelDescription) -> Component {
    Component {
        name: "vehicle",
        model,
        parameters: Vec::new(),
    }
}

/// The three systems shipped: each a ready experiment of the chapter.
pub fn systems() -> Vec<System> {
    use Value::*;
    let half_car = &generated::HalfCarPitch4DOF::DESCRIPTION;
    // l = a + b (Eq. 26.66) of the half car, and the roll model's road.wheelbase, from the
    // models' start values.
    let half_car_wheelbase =
        start(half_car, "front.axle_distance") + start(half_car, "rear.axle_distance");
    let roll_wheelbase = start(&generated::Roll3DOF::DESCRIPTION, "road.wheelbase");
    let road = |parameters: Vec<(&'static str, Value)>| Component {
        name: "road",
        model: &generated::RoadProfile::DESCRIPTION,
        parameters,
    };
    vec![
        System {
            name: "RoadQuarterCar2DOF",
            description: "QuarterCar2DOF (Example 26.3) over the Example 26.2 bump (0.1 m high, 0.3 m long, Eq. 26.19) at 30 m/s, reached at t = 0.05 s",
            components: vec![
                road(vec![
                    ("profile.kind", Integer(2)),
                    ("vehicle.speed", Real(30.0)),
                    ("axle_count", Integer(1)),
                    ("bump.height", Real(0.1)),
                    ("bump.length", Real(0.3)),
                    ("bump.position", Real(1.5)),
                ]),
                vehicle(&generated::QuarterCar2DOF::DESCRIPTION),
            ],
            connections: road_to(&generated::QuarterCar2DOF::DESCRIPTION),
            observed: observe(&["body.z", "body.a", "tire.force"]),
            stop_time: 1.0,
            step_size: 1e-3,
        },
        System {
            name: "RoadHalfCarPitch4DOF",
            description: "HalfCarPitch4DOF (Example 26.10) over an ISO 8608 class C road (seed 1) at 20 m/s; the rear axle one wheelbase (a + b of the model's start values) behind",
            components: vec![
                road(vec![
                    ("profile.kind", Integer(1)),
                    ("vehicle.speed", Real(20.0)),
                    ("axle_count", Integer(2)),
                    ("wheelbase", Real(half_car_wheelbase)),
                    ("random.class", Integer(2)),
                    ("random.seed", Integer(1)),
                ]),
                vehicle(&generated::HalfCarPitch4DOF::DESCRIPTION),
            ],
            connections: road_to(half_car),
            observed: observe(&["body.z", "body.pitch", "seat.a"]),
            stop_time: 5.0,
            step_size: 1e-3,
        },
        System {
            name: "RoadRoll3DOF",
            description: "Roll3DOF (Example 26.12) over the Example 26.11 ramp to a 5 deg transverse slope in 10 m at 30 m/s, the rear axle road.wheelbase (the model's start value) behind",
            components: vec![
                road(vec![
                    ("profile.kind", Integer(3)),
                    ("vehicle.speed", Real(30.0)),
                    ("axle_count", Integer(2)),
                    ("wheelbase", Real(roll_wheelbase)),
                    ("ramp.slope", Real(5f64.to_radians())),
                    ("ramp.length", Real(10.0)),
                    ("ramp.position", Real(0.0)),
                ]),
                vehicle(&generated::Roll3DOF::DESCRIPTION),
            ],
            connections: road_to(&generated::Roll3DOF::DESCRIPTION),
            observed: observe(&["body.roll", "passenger.lateral_acceleration"]),
            stop_time: 3.0,
            step_size: 1e-3,
        },
    ]
}

fn kind_element(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "ssc:Real",
        Kind::Integer => "ssc:Integer",
        Kind::Boolean => "ssc:Boolean",
        Kind::String => "ssc:String",
    }
}

impl System {
    /// Checks every name against the model descriptions.
    pub fn validate(&self) -> Result<(), String> {
        let find = |name: &str| {
            self.components
                .iter()
                .find(|c| c.name == name)
                .ok_or(format!("{}: no component {name}", self.name))
        };
        for &(from, output, to, input) in &self.connections {
            let (a, b) = (find(from)?, find(to)?);
            let out = a.model.variables.iter().find(|v| v.name == output);
            let inp = b.model.variables.iter().find(|v| v.name == input);
            match (out, inp) {
                (Some(o), Some(i))
                    if o.causality == Causality::Output
                        && i.causality == Causality::Input
                        && o.kind == i.kind => {}
                _ => {
                    return Err(format!(
                        "{}: {from}.{output} is not an output connectable to input {to}.{input}",
                        self.name
                    ))
                }
            }
        }
        for &(component, output) in &self.observed {
            let c = find(component)?;
            let v = c.model.variables.iter().find(|v| v.name == output);
            if !v.is_some_and(|v| v.causality == Causality::Output) {
                return Err(format!(
                    "{}: {component}.{output} is not an output to observe",
                    self.name
                ));
            }
        }
        for c in &self.components {
            for (name, value) in &c.parameters {
                let v = c.model.variables.iter().find(|v| v.name == *name);
                let ok = v.is_some_and(|v| {
                    v.settable_before_init()
                        && matches!(
                            (v.kind, value),
                            (Kind::Real, Value::Real(_))
                                | (Kind::Integer, Value::Integer(_))
                                | (Kind::Boolean, Value::Boolean(_))
                        )
                });
                if !ok {
                    return Err(format!(
                        "{}: {}.{name} is not a settable variable of that type",
                        self.name, c.name
                    ));
                }
            }
        }
        Ok(())
    }

    /// The connectors a component shows: the variables it takes part in connections with,
    /// then its observed outputs.
    fn connectors(&self, component: &Component) -> Vec<(&'static str, &'static str, Kind)> {
        let mut list: Vec<(&'static str, &'static str, Kind)> = Vec::new();
        let mut add = |name: &'static str, kind: &'static str| {
            if !list.iter().any(|(n, _, _)| *n == name) {
                let v = component.model.variables.iter().find(|v| v.name == name);
                list.push((name, kind, v.map_or(Kind::Real, |v| v.kind)));
            }
        };
        for &(from, output, to, input) in &self.connections {
            if from == component.name {
                add(output, "output");
            }
            if to == component.name {
                add(input, "input");
            }
        }
        for &(c, output) in &self.observed {
            if c == component.name {
                add(output, "output");
            }
        }
        list
    }

    /// SystemStructure.ssd (SSP 1.0).
    pub fn ssd(&self) -> String {
        let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        x.push_str("<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"");
        let _ = writeln!(
            x,
            " version=\"1.0\" name=\"{}\" generationTool=\"ride_comfort {}\">",
            self.name,
            env!("CARGO_PKG_VERSION")
        );
        let _ = writeln!(
            x,
            "  <ssd:System name=\"{}\" description=\"{}\">\n    <ssd:Elements>",
            self.name,
            escape(self.description)
        );
        for c in &self.components {
            self.component_xml(&mut x, c);
        }
        x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
        for (from, output, to, input) in &self.connections {
            let _ = writeln!(
                x,
                "      <ssd:Connection startElement=\"{from}\" startConnector=\"{output}\" endElement=\"{to}\" endConnector=\"{input}\"/>"
            );
        }
        x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
        let _ = writeln!(
            x,
            "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{}\"/>\n</ssd:SystemStructureDescription>",
            self.stop_time
        );
        x
    }

    fn component_xml(&self, x: &mut String, c: &Component) {
        let id = c.model.model_identifier;
        let _ = writeln!(
            x,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{id}.fmu\">\n        <ssd:Connectors>",
            c.name
        );
        for (name, kind, ty) in self.connectors(c) {
            let _ = writeln!(
                x,
                "          <ssd:Connector name=\"{name}\" kind=\"{kind}\"><{}/></ssd:Connector>",
                kind_element(ty)
            );
        }
        x.push_str("        </ssd:Connectors>\n");
        if !c.parameters.is_empty() {
            let _ = writeln!(
                x,
                "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n              <ssv:ParameterSet version=\"1.0\" name=\"{}\">\n                <ssv:Parameters>",
                c.name
            );
            for (name, value) in &c.parameters {
                let element = match value {
                    Value::Real(v) => format!("<ssv:Real value=\"{v:?}\"/>"),
                    Value::Integer(v) => format!("<ssv:Integer value=\"{v}\"/>"),
                    Value::Boolean(v) => format!("<ssv:Boolean value=\"{v}\"/>"),
                };
                let _ = writeln!(
                    x,
                    "                  <ssv:Parameter name=\"{name}\">{element}</ssv:Parameter>"
                );
            }
            x.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
        }
        x.push_str("      </ssd:Component>\n");
    }

    /// Writes `<out_dir>/<name>.ssp` with the FMUs found in `fmu_dir`.
    pub fn write(&self, fmu_dir: &Path, out_dir: &Path) -> Result<PathBuf, String> {
        self.validate()?;
        std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
        let path = out_dir.join(format!("{}.ssp", self.name));
        let io = |e: std::io::Error| format!("{}: {e}", path.display());
        let file = std::fs::File::create(&path).map_err(io)?;
        let mut zip = zip::ZipWriter::new(file);
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        zip.start_file("SystemStructure.ssd", options)
            .map_err(|e| e.to_string())?;
        zip.write_all(self.ssd().as_bytes()).map_err(io)?;
        let mut done = Vec::new();
        for c in &self.components {
            let id = c.model.model_identifier;
            if done.contains(&id) {
                continue;
            }
            done.push(id);
            let fmu = fmu_dir.join(format!("{id}.fmu"));
            let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
            zip.start_file(format!("resources/{id}.fmu"), options)
                .map_err(|e| e.to_string())?;
            zip.write_all(&bytes).map_err(io)?;
        }
        zip.finish().map_err(|e| e.to_string())?;
        Ok(path)
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_systems_are_valid_and_connect_every_road_input() {
        for system in systems() {
            system.validate().unwrap();
            let vehicle = &system.components[1];
            let inputs = vehicle
                .model
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Input)
                .count();
            assert_eq!(system.connections.len(), inputs, "{}", system.name);
            let ssd = system.ssd();
            roxmltree::Document::parse(&ssd).unwrap();
        }
    }

    fn road_real(system: &System, name: &str) -> f64 {
        match system.components[0]
            .parameters
            .iter()
            .find(|(n, _)| *n == name)
        {
            Some((_, Value::Real(v))) => *v,
            other => panic!("{}: road {name} is {other:?}", system.name),
        }
    }

    #[test]
    fn wheelbases_are_the_vehicles_start_values() {
        let systems = systems();
        // Example 26.10: a = 1.064 m, b = 1.596 m, l = a + b = 2.66 m (Eq. 26.66).
        let half_car = &generated::HalfCarPitch4DOF::DESCRIPTION;
        let (a, b) = (
            start(half_car, "front.axle_distance"),
            start(half_car, "rear.axle_distance"),
        );
        assert_eq!((a, b), (1.064, 1.596));
        assert_eq!(road_real(&systems[1], "wheelbase"), a + b);
        assert!((a + b - 2.66).abs() < 1e-12);
        let roll = start(&generated::Roll3DOF::DESCRIPTION, "road.wheelbase");
        assert_eq!(road_real(&systems[2], "wheelbase"), roll);
    }

    #[test]
    fn observed_outputs_are_output_connectors() {
        for system in systems() {
            let ssd = system.ssd();
            assert!(!system.observed.is_empty(), "{}", system.name);
            for (_, output) in &system.observed {
                let connector = format!("<ssd:Connector name=\"{output}\" kind=\"output\">");
                assert_eq!(
                    ssd.matches(&connector).count(),
                    1,
                    "{}: {output}",
                    system.name
                );
            }
        }
        let mut system = systems().remove(0);
        system.observed.push(("vehicle", "road.h"));
        assert!(system.validate().unwrap_err().contains("vehicle.road.h"));
        let mut system = systems().remove(0);
        system.observed.push(("nobody", "body.z"));
        assert!(system.validate().unwrap_err().contains("nobody"));
    }

    #[test]
    fn wrong_names_are_refused() {
        let mut system = systems().remove(0);
        system
            .connections
            .push(("road", "road.nothing", "vehicle", "road.h"));
        assert!(system.validate().unwrap_err().contains("road.nothing"));
        let mut system = systems().remove(0);
        system.components[0]
            .parameters
            .push(("travelled_distance", Value::Real(1.0)));
        assert!(system.validate().is_err());
        let mut system = systems().remove(0);
        system.components[0]
            .parameters
            .push(("profile.kind", Value::Real(1.0)));
        assert!(system.validate().is_err());
    }
}
