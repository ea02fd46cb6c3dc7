//! Fragments of model descriptions declared once and spliced into several models
//! (`modelDescription/fragments/*.xml`, e.g. the built-in road source of every vehicle FMU).
//!
//! A model includes a fragment with a line `<!-- @fragment NAME.xml -->` inside its
//! `<ModelVariables>`; the line is replaced by the fragment's ScalarVariables. When a model
//! includes `road_source.xml`, the description of each of its continuous inputs says that the
//! built-in road, when on, overrides it. `module` generates `crate::generated::fragments::vr`,
//! the value references of every fragment variable, for code that serves all the models.

use std::fmt::Write as _;
use std::path::Path;

const MARKER: &str = "<!-- @fragment ";
const ROAD_SOURCE: &str = "road_source.xml";
const INPUT_NOTE: &str =
    " (ignored while road.source is not 0: the built-in road then drives this input)";

/// The fragment's ScalarVariables, as source text.
fn variables_text(dir: &Path, name: &str) -> Result<String, String> {
    let path = dir.join("fragments").join(name);
    println!("cargo:rerun-if-changed={}", path.display());
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let doc = roxmltree::Document::parse(&text).map_err(|e| format!("{name}: {e}"))?;
    let list = super::child(doc.root_element(), "ModelVariables")
        .ok_or(format!("{name}: no ModelVariables"))?;
    let vars: Vec<_> = list
        .children()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect();
    let (first, last) = (vars.first(), vars.last());
    match (first, last) {
        (Some(a), Some(b)) => Ok(text[a.range().start..b.range().end].to_string()),
        _ => Err(format!("{name}: no ScalarVariable")),
    }
}

/// `text` with every fragment marker line replaced by the fragment's variables.
pub fn splice(text: &str, dir: &Path) -> Result<String, String> {
    let mut out = String::with_capacity(text.len());
    let mut road_source = false;
    for line in text.split_inclusive('\n') {
        let Some(rest) = line.trim_start().strip_prefix(MARKER) else {
            out.push_str(line);
            continue;
        };
        let name = rest
            .trim_end()
            .strip_suffix("-->")
            .ok_or(format!("fragment marker without -->: {line}"))?
            .trim();
        road_source |= name == ROAD_SOURCE;
        out.push_str("    ");
        out.push_str(&variables_text(dir, name)?);
        out.push('\n');
    }
    Ok(if road_source { note_inputs(&out) } else { out })
}

/// Appends [`INPUT_NOTE`] to the description of every continuous input.
fn note_inputs(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 1024);
    let mut rest = text;
    while let Some(start) = rest.find("<ScalarVariable ") {
        let end = start + rest[start..].find('>').expect("a ScalarVariable tag ends");
        let tag = &rest[start..end];
        out.push_str(&rest[..start]);
        let at = tag
            .find("description=\"")
            .map(|i| i + "description=\"".len());
        match at.filter(|_| tag.contains("causality=\"input\"")) {
            Some(at) => {
                let close = at + tag[at..].find('"').expect("a description ends");
                out.push_str(&tag[..close]);
                out.push_str(INPUT_NOTE);
                out.push_str(&tag[close..]);
            }
            None => out.push_str(tag),
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// `pub mod fragments { pub mod vr { ... } }`: the value references of every fragment variable.
pub fn module(dir: &Path) -> Result<String, String> {
    let mut names: Vec<_> = std::fs::read_dir(dir.join("fragments"))
        .map_err(|e| e.to_string())?
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".xml"))
        .collect();
    names.sort();
    let mut m = String::from(
        "/// Variables declared once in modelDescription/fragments/ and shared by several models.\npub mod fragments {\n    /// Value references, named after the variables.\n    pub mod vr {\n",
    );
    for name in &names {
        let wrapped = format!(
            "<r><ModelVariables>{}</ModelVariables></r>",
            variables_text(dir, name)?
        );
        let doc = roxmltree::Document::parse(&wrapped).map_err(|e| format!("{name}: {e}"))?;
        for v in super::parse_variables(doc.root_element())? {
            if !(400..450).contains(&v.vr) {
                return Err(format!("{name}: {} is outside 400..450", v.name));
            }
            let c = super::const_name(&v.name);
            writeln!(m, "        pub const {c}: u32 = {};", v.vr).unwrap();
        }
    }
    m.push_str("    }\n}\n\n");
    Ok(m)
}
