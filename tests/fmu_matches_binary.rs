//! The modelDescription.xml packaged in each `.fmu` matches what its binary serves: the GUID is
//! accepted, every declared variable exists with its declared type and start value, exactly the
//! declared variables may be set before initialization, undeclared value references are refused,
//! and no output depends directly on an input its ModelStructure does not list.

mod common;

use std::io::Read;

use common::*;
use fmi::fmi2::instance::Common;

struct Declared {
    name: String,
    vr: u32,
    kind: String,
    causality: String,
    initial: Option<String>,
    start: Option<String>,
}

fn packaged_xml(model: &str) -> String {
    let file = std::fs::File::open(fmu_path(model)).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    xml
}

fn declared(xml: &str) -> Vec<Declared> {
    let doc = roxmltree::Document::parse(xml).unwrap();
    doc.descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .map(|sv| {
            let typed = sv.children().find(|n| n.is_element()).unwrap();
            Declared {
                name: sv.attribute("name").unwrap().into(),
                vr: sv.attribute("valueReference").unwrap().parse().unwrap(),
                kind: typed.tag_name().name().into(),
                causality: sv.attribute("causality").unwrap_or("local").into(),
                initial: sv.attribute("initial").map(Into::into),
                start: typed.attribute("start").map(Into::into),
            }
        })
        .collect()
}

fn settable_before_init(v: &Declared) -> bool {
    v.causality == "input"
        || v.causality == "parameter"
        || matches!(v.initial.as_deref(), Some("exact") | Some("approx"))
}

fn start_value(v: &Declared) -> f64 {
    match v.start.as_deref().unwrap() {
        "true" => 1.0,
        "false" => 0.0,
        s => s.parse().unwrap(),
    }
}

#[test]
fn packaged_xml_is_the_one_the_binary_was_built_from() {
    for description in ride_comfort::generated::ALL {
        let model = description.model_identifier;
        assert_eq!(
            packaged_xml(model),
            description.xml,
            "{model}: stale or foreign XML"
        );
        let import = import(model);
        let md = fmi::traits::FmiImport::model_description(&import);
        assert_eq!(md.guid, description.guid);
        // the fmi crate instantiates with the packaged GUID: the binary must accept it
        let instance = import.instantiate_cs("guid", false, false).unwrap();
        assert_eq!(instance.get_version(), "2.0");
    }
}

#[test]
fn every_declared_variable_is_served_with_its_start_value() {
    for model in all_models() {
        let xml = packaged_xml(model);
        let import = import(model);
        let mut instance = import.instantiate_cs("values", false, false).unwrap();
        instance.setup_experiment(None, 0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        for v in declared(&xml) {
            let value = match v.kind.as_str() {
                "Real" => get(&mut instance, &[v.vr])[0],
                "Integer" => {
                    let mut out = [0];
                    instance.get_integer(&[v.vr], &mut out).unwrap();
                    out[0] as f64
                }
                "Boolean" => {
                    let mut out = [0];
                    instance.get_boolean(&[v.vr], &mut out).unwrap();
                    out[0] as f64
                }
                // damper.table (issue 11): its start is read back in python/tests/test_nonlinear.py.
                "String" => continue,
                other => panic!("{model}: unexpected type {other}"),
            };
            assert!(value.is_finite(), "{model}.{}: {value}", v.name);
            if v.start.is_some() {
                assert_eq!(value, start_value(&v), "{model}.{}: start value", v.name);
            }
        }
        instance.exit_initialization_mode().unwrap();
    }
}

#[test]
fn exactly_the_declared_variables_are_settable_before_initialization() {
    for model in all_models() {
        let xml = packaged_xml(model);
        let import = import(model);
        for v in declared(&xml)
            .iter()
            .filter(|v| v.kind == "Real" || v.kind == "Boolean")
        {
            // a fresh instance each time: a refused call puts the instance in the Error state
            let mut instance = import.instantiate_cs("set", false, false).unwrap();
            let value = if v.start.is_some() {
                start_value(v)
            } else {
                0.0
            };
            let result = match v.kind.as_str() {
                "Real" => instance.set_real(&[v.vr], &[value]),
                _ => instance.set_boolean(&[v.vr], &[i32::from(value != 0.0)]),
            };
            assert_eq!(
                result.is_ok(),
                settable_before_init(v),
                "{model}.{}",
                v.name
            );
        }
    }
}

#[test]
fn undeclared_value_references_and_wrong_types_are_refused() {
    for model in all_models() {
        let vars = declared(&packaged_xml(model));
        let import = import(model);
        let unused = vars.iter().map(|v| v.vr).max().unwrap() + 1;
        let real = vars.iter().find(|v| v.kind == "Real").unwrap();
        let mut instance = import.instantiate_cs("bad", false, false).unwrap();
        instance.setup_experiment(None, 0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        let mut out = [0.0];
        assert!(
            instance.get_real(&[unused], &mut out).is_err(),
            "{model}: vr {unused}"
        );
        instance.reset().unwrap();
        instance.setup_experiment(None, 0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        let mut int = [0];
        assert!(
            instance.get_integer(&[real.vr], &mut int).is_err(),
            "{model}: Real as Integer"
        );
    }
}

/// An output whose ModelStructure entry does not list an input has zero directional derivative
/// with respect to it (declared dependencies cover the real direct feedthrough).
#[test]
fn undeclared_dependencies_have_zero_directional_derivative() {
    for model in all_models() {
        let xml = packaged_xml(model);
        let vars = declared(&xml);
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let outputs = doc
            .descendants()
            .find(|n| n.has_tag_name("Outputs"))
            .unwrap();
        let import = import(model);
        let instance = start(&import, "dd", &[]);
        let inputs: Vec<(usize, u32)> = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == "input")
            .map(|(i, v)| (i + 1, v.vr))
            .collect();
        for unknown in outputs.children().filter(|n| n.has_tag_name("Unknown")) {
            let index: usize = unknown.attribute("index").unwrap().parse().unwrap();
            let deps: Vec<usize> = unknown
                .attribute("dependencies")
                .unwrap_or("")
                .split_whitespace()
                .map(|d| d.parse().unwrap())
                .collect();
            let out = &vars[index - 1];
            assert_eq!(out.causality, "output");
            if out.kind != "Real" {
                // A Boolean output has no derivative: refused (the layer's own tests).
                continue;
            }
            for (input_index, input_vr) in &inputs {
                let mut dv = [f64::NAN];
                instance
                    .get_directional_derivative(&[out.vr], &[*input_vr], &[1.0], &mut dv)
                    .unwrap();
                if !deps.contains(input_index) {
                    assert_eq!(
                        dv[0], 0.0,
                        "{model}.{} depends on input {input_index}",
                        out.name
                    );
                }
            }
        }
    }
}
