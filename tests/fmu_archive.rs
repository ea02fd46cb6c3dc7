//! The packaged `.fmu` archives (target/fmu, from scripts/build.sh) as a user receives them:
//! portable, stripped Linux binaries; the model icon; the documentation and the licences.

mod common;

use std::io::Read;

fn entries(model_identifier: &str) -> zip::ZipArchive<std::fs::File> {
    let file = std::fs::File::open(common::fmu_path(model_identifier)).unwrap();
    zip::ZipArchive::new(file).expect("the .fmu is a zip archive")
}

fn read(archive: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut bytes = Vec::new();
    archive
        .by_name(name)
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .read_to_end(&mut bytes)
        .unwrap();
    bytes
}

/// "GLIBC_2.3.4" -> [2, 3, 4]; any other version name (GLIBC_PRIVATE, ...) is None.
fn glibc_version(name: &str) -> Option<Vec<u32>> {
    let digits = name.strip_prefix("GLIBC_")?;
    digits.split('.').map(|p| p.parse().ok()).collect()
}

/// The glibc 2.17 limit (manylinux2014): every maintained enterprise Linux has at least it.
#[test]
fn shipped_linux_binaries_need_at_most_glibc_2_17_and_are_stripped() {
    for id in common::all_models() {
        let mut archive = entries(id);
        let binary = read(&mut archive, &format!("binaries/linux64/{id}.so"));
        let elf = goblin::elf::Elf::parse(&binary).expect("an ELF shared object");
        assert!(elf.is_64 && elf.header.e_machine == goblin::elf::header::EM_X86_64);
        let verneed = elf.verneed.as_ref().expect("versioned glibc symbols");
        let mut needed = Vec::new();
        for file in verneed.iter() {
            for version in file.iter() {
                needed.push(elf.dynstrtab.get_at(version.vna_name).unwrap().to_string());
            }
        }
        // The test must see the versions it checks: a Rust cdylib always needs some.
        assert!(
            needed.iter().any(|v| v.starts_with("GLIBC_2.")),
            "{id}: {needed:?}"
        );
        for v in &needed {
            let parsed = glibc_version(v).unwrap_or_else(|| panic!("{id}: needs {v}"));
            assert!(parsed <= vec![2, 17], "{id} needs {v} (above GLIBC_2.17)");
        }
        let sections: Vec<&str> = elf
            .section_headers
            .iter()
            .filter_map(|s| elf.shdr_strtab.get_at(s.sh_name))
            .collect();
        assert!(elf.syms.is_empty(), "{id}: has a .symtab: {sections:?}");
        assert!(
            !sections
                .iter()
                .any(|s| *s == ".symtab" || s.starts_with(".debug")),
            "{id} is not stripped: {sections:?}"
        );
        // Stripping keeps the dynamic symbols an importer looks up.
        let exported = elf
            .dynsyms
            .iter()
            .filter_map(|s| elf.dynstrtab.get_at(s.st_name))
            .any(|name| name == "fmi2DoStep");
        assert!(exported, "{id}: fmi2DoStep is not exported");
    }
}

#[test]
fn glibc_versions_compare_numerically() {
    assert!(glibc_version("GLIBC_2.3.4").unwrap() <= vec![2, 17]);
    assert!(glibc_version("GLIBC_2.17").unwrap() <= vec![2, 17]);
    assert!(glibc_version("GLIBC_2.33").unwrap() > vec![2, 17]);
    assert!(glibc_version("GLIBC_2.17.1").unwrap() > vec![2, 17]);
    assert!(glibc_version("GLIBC_PRIVATE").is_none());
}

/// (width, height) and the share of pixels that are not the background colour.
fn decode_png(bytes: &[u8]) -> (u32, u32, f64) {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .expect("model.png is a PNG");
    let mut buffer = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buffer).expect("PNG pixel data");
    let channels = info.color_type.samples();
    let pixels: Vec<&[u8]> = buffer[..info.buffer_size()].chunks(channels).collect();
    let background = pixels[0];
    let drawn = pixels.iter().filter(|p| **p != background).count();
    (info.width, info.height, drawn as f64 / pixels.len() as f64)
}

#[test]
fn every_fmu_holds_its_icon_documentation_and_licences() {
    let repository = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for id in common::all_models() {
        let mut archive = entries(id);
        let (w, h, drawn) = decode_png(&read(&mut archive, "model.png"));
        assert!(
            (64..=1024).contains(&w) && (64..=1024).contains(&h),
            "{id}: {w}x{h}"
        );
        // A drawing, not a blank or filled square: 3 % to 60 % of the pixels are ink.
        assert!(
            (0.03..0.6).contains(&drawn),
            "{id}: {drawn:.3} of the pixels drawn"
        );
        for licence in ["LICENSE-MIT", "LICENSE-APACHE"] {
            let packaged = read(
                &mut archive,
                &format!("documentation/licenses/{licence}.txt"),
            );
            assert_eq!(
                packaged,
                std::fs::read(repository.join(licence)).unwrap(),
                "{id}"
            );
        }
        let html = String::from_utf8(read(&mut archive, "documentation/index.html")).unwrap();
        for part in [
            "Eq. 26.",
            "Road-input semantics",
            "fmi2SetRealInputDerivatives",
            "simulate_fmu",
        ] {
            assert!(html.contains(part), "{id}: index.html lacks {part}");
        }
        let notes = String::from_utf8(read(&mut archive, "documentation/chapter-notes.html"));
        assert!(notes.unwrap().contains("Corrections to equations"), "{id}");
        assert!(
            !html.contains(".md\""),
            "{id}: index.html links to a Markdown file"
        );
        let xml = String::from_utf8(read(&mut archive, "modelDescription.xml")).unwrap();
        check_variable_table(id, &xml, &html);
    }
}

fn attribute_number(node: roxmltree::Node, name: &str) -> Option<f64> {
    node.attribute(name).map(|t| match t {
        "true" => 1.0,
        "false" => 0.0,
        _ => t.parse().unwrap(),
    })
}

fn cell_number(text: &str) -> Option<f64> {
    match text {
        "" => None,
        "true" => Some(1.0),
        "false" => Some(0.0),
        _ => Some(text.parse().unwrap()),
    }
}

/// Every ScalarVariable of the packaged modelDescription.xml has a row in index.html with the
/// same unit, min, max and start (the row is well-formed XML: parsed, not pattern-matched).
fn check_variable_table(id: &str, xml: &str, html: &str) {
    let doc = roxmltree::Document::parse(xml).unwrap();
    let variables: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect();
    assert!(!variables.is_empty());
    for v in variables {
        let name = v.attribute("name").unwrap();
        let typed = v.children().find(|n| n.is_element()).unwrap();
        let start = html
            .find(&format!("<tr id=\"var-{name}\">"))
            .unwrap_or_else(|| panic!("{id}: {name} is missing from index.html"));
        let end = start + html[start..].find("</tr>").unwrap() + "</tr>".len();
        let row = roxmltree::Document::parse(&html[start..end]).expect("a well-formed row");
        let cells: Vec<String> = row
            .root_element()
            .children()
            .filter(|n| n.has_tag_name("td"))
            .map(|td| {
                td.descendants()
                    .filter(|n| n.is_text())
                    .filter_map(|n| n.text())
                    .collect()
            })
            .collect();
        assert_eq!(cells.len(), 7, "{id}: {name}");
        assert_eq!(cells[0], name);
        assert_eq!(
            cells[2],
            typed.attribute("unit").unwrap_or(""),
            "{id}: unit of {name}"
        );
        // A String's start is text (damper.table of the quarter cars, issue 11), which the
        // table leaves empty or shows as it is.
        let numbers: &[(usize, &str)] = if typed.has_tag_name("String") {
            let text = typed.attribute("start").unwrap_or("");
            assert!(cells[5].is_empty() || cells[5] == text, "{id}: {name}");
            &[(3, "min"), (4, "max")]
        } else {
            &[(3, "min"), (4, "max"), (5, "start")]
        };
        for &(cell, attribute) in numbers {
            assert_eq!(
                cell_number(&cells[cell]),
                attribute_number(typed, attribute),
                "{id}: {attribute} of {name}"
            );
        }
        assert_eq!(
            cells[6],
            v.attribute("description").unwrap(),
            "{id}: {name}"
        );
    }
}
