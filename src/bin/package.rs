//! Packages every model: `target/fmu/<modelIdentifier>.fmu` from the cdylibs built by
//! `scripts/build.sh` (profile `dist`, given as the first argument; default `release`).

use std::path::PathBuf;

fn main() {
    let profile = std::env::args().nth(1).unwrap_or_else(|| "release".into());
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"));
    let out = target.join("fmu");
    let mut failed = false;
    for description in ride_comfort::generated::ALL {
        let library = ride_comfort::packaging::built_library(
            &target.join(&profile),
            description.model_identifier,
        );
        match ride_comfort::packaging::write_fmu(description, &library, &out) {
            Ok(path) => println!("packaged {}", path.display()),
            Err(e) => {
                eprintln!(
                    "cannot package {} from {}: {e}",
                    description.model_identifier,
                    library.display()
                );
                failed = true;
            }
        }
    }
    if failed {
        std::process::exit(1);
    }
}
