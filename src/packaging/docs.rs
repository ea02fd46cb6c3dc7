//! Variable reference in Markdown, generated from the model descriptions (docs/variables.md).

use crate::fmi2::description::{Causality, Kind, ModelDescription, Variable};

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

/// The unit column: the unit of a Real, the type of the others (a Boolean output is a flag).
fn unit_or_type(v: &Variable) -> &'static str {
    match v.kind {
        Kind::Real => v.unit,
        Kind::Integer => "Integer",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

/// The Markdown section of one model.
pub fn model_markdown(description: &ModelDescription) -> String {
    let mut md = format!(
        "## {}\n\n| name | causality | unit (or type) | start | description |\n|---|---|---|---|---|\n",
        description.model_identifier
    );
    for v in description.variables {
        let start = v.start.map_or(String::new(), |s| format!("{s}"));
        let text = v.description.replace('|', "\\|");
        md.push_str(&format!(
            "| `{}` | {} | {} | {start} | {text} |\n",
            v.name,
            causality(v.causality),
            unit_or_type(v)
        ));
    }
    md.push('\n');
    md
}

/// docs/variables.md for every model.
pub fn variables_markdown(models: &[&ModelDescription]) -> String {
    let mut md = String::from(
        "# Variables of every FMU\n\nGenerated from `modelDescription/*.xml` by `cargo run --release --bin docs`; \
         a test checks that this file is up to date. Units are SI; display units are declared in each modelDescription.xml.\n\n",
    );
    for d in models {
        md.push_str(&model_markdown(d));
    }
    md
}
