//! Packaging binaries of several FMI 2.0 platforms into one `.fmu`: the library API and the
//! `package --add-binary` command, with fake binaries (the right file magic and the model's
//! GUID, as a real build of the same model description has). Needs no built FMU.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;

use ride_comfort::fmi2::description::ModelDescription;
use ride_comfort::generated::{QuarterCar1DOF, QuarterCar2DOF};
use ride_comfort::packaging::{add_binary, write_fmu, Platform};

/// A stand-in for a shared library: the platform's magic bytes, some code, the GUID.
fn fake_binary(magic: &[u8], description: &ModelDescription, filler: u8) -> Vec<u8> {
    let mut bytes = magic.to_vec();
    bytes.extend(std::iter::repeat_n(filler, 300));
    bytes.extend(description.guid.as_bytes());
    bytes.extend(std::iter::repeat_n(filler, 100));
    bytes
}

/// Every entry of an archive with its content.
fn contents(fmu: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    (0..archive.len())
        .map(|i| {
            let mut entry = archive.by_index(i).unwrap();
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).unwrap();
            (entry.name().to_string(), bytes)
        })
        .collect()
}

fn packaged(dir: &Path) -> std::path::PathBuf {
    let d = &QuarterCar2DOF::DESCRIPTION;
    let linux = dir.join("libQuarterCar2DOF.so");
    std::fs::write(&linux, fake_binary(b"\x7fELF", d, 1)).unwrap();
    write_fmu(d, &linux, &dir.join("fmu")).unwrap()
}

#[test]
fn a_second_and_third_platform_are_merged_into_the_archive() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = packaged(dir.path());
    let before = contents(&fmu);
    let d = &QuarterCar2DOF::DESCRIPTION;
    let win = fake_binary(b"MZ", d, 2);
    add_binary(d, &fmu, Platform::named("win64").unwrap(), &win).unwrap();
    let mac = fake_binary(b"\xcf\xfa\xed\xfe", d, 3);
    add_binary(d, &fmu, Platform::named("darwin64").unwrap(), &mac).unwrap();
    let after = contents(&fmu);
    let names: Vec<&str> = after.keys().map(String::as_str).collect();
    assert_eq!(
        names,
        [
            "binaries/darwin64/QuarterCar2DOF.dylib",
            "binaries/linux64/QuarterCar2DOF.so",
            "binaries/win64/QuarterCar2DOF.dll",
            "documentation/chapter-notes.html",
            "documentation/index.html",
            "documentation/licenses/LICENSE-APACHE.txt",
            "documentation/licenses/LICENSE-MIT.txt",
            "model.png",
            "modelDescription.xml",
            "resources/example_damper.csv",
            "resources/example_profile.csv",
        ]
    );
    assert_eq!(after["binaries/win64/QuarterCar2DOF.dll"], win);
    assert_eq!(after["binaries/darwin64/QuarterCar2DOF.dylib"], mac);
    for (name, bytes) in &before {
        assert_eq!(&after[name], bytes, "{name} changed");
    }
}

#[test]
fn adding_a_platform_again_replaces_its_binary_and_repackaging_keeps_it() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = packaged(dir.path());
    let d = &QuarterCar2DOF::DESCRIPTION;
    let win64 = Platform::named("win64").unwrap();
    add_binary(d, &fmu, win64, &fake_binary(b"MZ", d, 2)).unwrap();
    let newer = fake_binary(b"MZ", d, 4);
    add_binary(d, &fmu, win64, &newer).unwrap();
    let archive = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let wins = archive.file_names().filter(|n| n.contains("win64")).count();
    assert_eq!(wins, 1, "one win64 entry");
    assert_eq!(contents(&fmu)["binaries/win64/QuarterCar2DOF.dll"], newer);
    // Packaging the Linux binary again (scripts/build.sh) keeps the merged platform.
    let again = packaged(dir.path());
    assert_eq!(contents(&again)["binaries/win64/QuarterCar2DOF.dll"], newer);
}

#[test]
fn binaries_of_another_platform_or_model_are_refused_and_the_archive_is_left_as_it_was() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = packaged(dir.path());
    let before = contents(&fmu);
    let d = &QuarterCar2DOF::DESCRIPTION;
    let win64 = Platform::named("win64").unwrap();
    let elf_as_dll = fake_binary(b"\x7fELF", d, 2);
    let e = add_binary(d, &fmu, win64, &elf_as_dll).unwrap_err();
    assert!(e.to_string().contains("not a win64"), "{e}");
    let other_model = fake_binary(b"MZ", &QuarterCar1DOF::DESCRIPTION, 2);
    let e = add_binary(d, &fmu, win64, &other_model).unwrap_err();
    assert!(e.to_string().contains("GUID"), "{e}");
    // The archive of another model is not this model's.
    let other = &QuarterCar1DOF::DESCRIPTION;
    let e = add_binary(other, &fmu, win64, &fake_binary(b"MZ", other, 2)).unwrap_err();
    assert!(e.to_string().contains("another version"), "{e}");
    assert_eq!(contents(&fmu), before);
    assert!(Platform::named("win65").is_err());
}

#[test]
fn packaging_is_reproducible() {
    let dir = tempfile::tempdir().unwrap();
    let first = std::fs::read(packaged(dir.path())).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(2100)); // past the 2 s zip time resolution
    let second = std::fs::read(packaged(dir.path())).unwrap();
    assert!(
        first == second,
        "packaging the same inputs twice gave different archives"
    );
}

#[test]
fn library_file_names_give_the_model_identifier() {
    let id = |platform: &str, file: &str| {
        Platform::named(platform)
            .unwrap()
            .model_identifier_of(Path::new(file))
    };
    assert_eq!(
        id("win64", "target/dist/QuarterCar2DOF.dll").as_deref(),
        Some("QuarterCar2DOF")
    );
    assert_eq!(
        id("darwin64", "libRoll1DOF.dylib").as_deref(),
        Some("Roll1DOF")
    );
    assert_eq!(id("linux64", "libRoll1DOF.so").as_deref(), Some("Roll1DOF"));
    assert_eq!(id("win64", "libRoll1DOF.so"), None);
}

#[test]
fn the_package_command_merges_a_binary_given_on_its_command_line() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = packaged(dir.path());
    let d = &QuarterCar2DOF::DESCRIPTION;
    let dll = dir.path().join("QuarterCar2DOF.dll");
    std::fs::write(&dll, fake_binary(b"MZ", d, 5)).unwrap();
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_package"))
        .arg("--out")
        .arg(dir.path().join("fmu"))
        .arg("--add-binary")
        .arg(format!("win64={}", dll.display()))
        .status()
        .unwrap();
    assert!(status.success());
    assert_eq!(
        contents(&fmu)["binaries/win64/QuarterCar2DOF.dll"],
        std::fs::read(&dll).unwrap()
    );
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_package"))
        .args(["--add-binary", "win65=x.dll"])
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("unknown FMI 2.0 platform"));
}
