//! docs/variables.md is generated from the model descriptions: it must not drift from them.

#[test]
fn variables_reference_is_up_to_date() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/variables.md");
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    let generated = ride_comfort::packaging::docs::variables_markdown(ride_comfort::generated::ALL);
    assert!(
        on_disk == generated,
        "docs/variables.md is stale: run `cargo run --release --bin docs`"
    );
}
