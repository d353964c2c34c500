//! Generates the table of files under `configs/` that are compiled into the binary (TOML text,
//! and the binary colour tables `*.ctab`)
//! (`src/assets.rs` includes it), so `csbp` runs from any working directory.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn collect(directory: &Path, files: &mut Vec<PathBuf>, binary: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries: Vec<PathBuf> =
        std::fs::read_dir(directory)?.map(|e| e.map(|e| e.path())).collect::<Result<_, _>>()?;
    entries.sort();
    for path in entries {
        if path.is_dir() {
            collect(&path, files, binary)?;
        } else if path.extension().is_some_and(|ext| ext == "toml") {
            files.push(path);
        } else if path.extension().is_some_and(|ext| ext == "ctab") {
            binary.push(path);
        }
    }
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR")?);
    println!("cargo:rerun-if-changed=configs");
    println!("cargo:rerun-if-changed=build.rs");
    let mut files = Vec::new();
    let mut binary = Vec::new();
    collect(&root.join("configs"), &mut files, &mut binary)?;
    let mut table = String::from(
        "/// Every `configs/**/*.toml` of the source tree: (path, contents).\npub static FILES: &[(&str, &str)] = &[\n",
    );
    for file in &files {
        let relative = file.strip_prefix(&root)?;
        let key: Vec<String> = relative.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
        writeln!(table, "    ({:?}, include_str!({:?})),", key.join("/"), file.display().to_string())?;
    }
    table.push_str("];\n");
    table.push_str(
        "/// Every binary `configs/**/*.ctab` (colour tables) of the source tree: (path, bytes).\npub static BINARY_FILES: &[(&str, &[u8])] = &[\n",
    );
    for file in &binary {
        let relative = file.strip_prefix(&root)?;
        let key: Vec<String> = relative.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
        writeln!(table, "    ({:?}, include_bytes!({:?})),", key.join("/"), file.display().to_string())?;
    }
    table.push_str("];\n");
    let out = PathBuf::from(std::env::var("OUT_DIR")?).join("embedded_assets.rs");
    std::fs::write(out, table)?;
    Ok(())
}
