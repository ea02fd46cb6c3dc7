//! Writes docs/variables.md from the generated model descriptions.

fn main() -> std::io::Result<()> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/variables.md");
    std::fs::create_dir_all(path.parent().unwrap())?;
    let text = ride_comfort::packaging::docs::variables_markdown(ride_comfort::generated::ALL);
    std::fs::write(&path, text)?;
    println!("wrote {}", path.display());
    Ok(())
}
