//! The files of `configs/` built into the binary, and the asset directory that overrides them,
//! so a `csbp` binary copied anywhere (a robot, an empty folder) finds its motions, team files,
//! body profiles and defaults.
//!
//! A relative path such as `configs/two_wings/team.toml` or `configs/motions/2009/idle.toml`
//! is looked up, first match wins:
//!
//! 1. in the working directory (a file the user has at hand);
//! 2. in the **asset directory** (`csbp --assets DIR …` or the environment variable
//!    `CSBP_ASSETS`), which mirrors `configs/`: `DIR/motions/2009/idle.toml` stands for
//!    `configs/motions/2009/idle.toml`, `DIR/defaults/hardware.toml` is merged over the
//!    built-in `configs/defaults/hardware.toml`;
//! 3. among the files built into the binary (every `configs/**/*.toml` of the source tree,
//!    listed by `build.rs`).
//!
//! An absolute path is only read from disk.

use std::path::{Component, Path, PathBuf};
use std::sync::OnceLock;

mod table {
    include!(concat!(env!("OUT_DIR"), "/embedded_assets.rs"));
}

/// The environment variable naming the asset directory (when `--assets` is not given).
pub const ASSETS_VARIABLE: &str = "CSBP_ASSETS";

/// The folder of the source tree the built-in files come from.
pub const CONFIGS: &str = "configs";

static ASSET_DIRECTORY: OnceLock<Option<PathBuf>> = OnceLock::new();

/// Sets the asset directory for this process (the `--assets` option); it must be a folder.
/// Only the first call counts; later ones (and `CSBP_ASSETS`) are ignored.
pub fn set_asset_directory(directory: &Path) -> anyhow::Result<()> {
    anyhow::ensure!(
        directory.is_dir(),
        "--assets {}: not a folder (it mirrors configs/: motions/, defaults/, <team>/ …)",
        directory.display()
    );
    let _ = ASSET_DIRECTORY.set(Some(directory.to_path_buf()));
    Ok(())
}

/// The asset directory: `--assets`, else `CSBP_ASSETS`, else none.
pub fn asset_directory() -> Option<&'static Path> {
    ASSET_DIRECTORY
        .get_or_init(|| std::env::var_os(ASSETS_VARIABLE).filter(|v| !v.is_empty()).map(PathBuf::from))
        .as_deref()
}

/// Every built-in file: (path below the source tree, contents), sorted by path.
pub fn built_in() -> &'static [(&'static str, &'static str)] {
    table::FILES
}

/// `path` without `.` components and with `/` separators (the key of the built-in table);
/// None for absolute paths and paths that climb out (`..`).
fn key_of(path: &Path) -> Option<String> {
    let mut parts = Vec::new();
    for component in path.components() {
        match component {
            Component::Normal(part) => parts.push(part.to_str()?),
            Component::CurDir => {}
            Component::ParentDir | Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(parts.join("/"))
}

/// The built-in contents of `path` (e.g. `configs/motions/2009/idle.toml`), if any.
pub fn embedded(path: &Path) -> Option<&'static str> {
    let key = key_of(path)?;
    built_in().iter().find(|(name, _)| *name == key).map(|(_, text)| *text)
}

/// The built-in bytes of a binary file (a colour table `configs/vision/…/*.ctab`), if any.
pub fn embedded_bytes(path: &Path) -> Option<&'static [u8]> {
    let key = key_of(path)?;
    table::BINARY_FILES.iter().find(|(name, _)| *name == key).map(|(_, bytes)| *bytes)
}

/// Where `path` (relative, as the built-in table names it) lies in the asset directory,
/// when that file exists.
pub fn in_asset_directory(path: &Path) -> Option<PathBuf> {
    let directory = asset_directory()?;
    let key = key_of(path)?;
    let below = key.strip_prefix("configs/").unwrap_or(&key);
    Some(directory.join(below)).filter(|file| file.is_file())
}

/// The file on disk `path` stands for: as given when it exists (or is absolute), else the
/// asset directory's copy, else `path` unchanged (then only the built-in copy, if any, can be read).
pub fn resolve(path: &Path) -> PathBuf {
    if path.is_absolute() || path.exists() {
        return path.to_path_buf();
    }
    in_asset_directory(path).unwrap_or_else(|| path.to_path_buf())
}

/// Reads `path` by the lookup order above. The error says where it was looked for.
pub fn read_to_string(path: &Path) -> std::io::Result<String> {
    let on_disk = resolve(path);
    match std::fs::read_to_string(&on_disk) {
        Ok(text) => Ok(text),
        Err(error) if error.kind() == std::io::ErrorKind::NotFound && !path.is_absolute() => match embedded(path) {
            Some(text) => Ok(text.to_string()),
            None => {
                let directory = match asset_directory() {
                    Some(directory) => format!("the asset directory {}", directory.display()),
                    None => format!("an asset directory (none given: --assets DIR or {ASSETS_VARIABLE})"),
                };
                Err(std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    format!("not in the working directory, {directory}, nor among the files built into csbp"),
                ))
            }
        },
        Err(error) => Err(error),
    }
}

/// Reads a binary file by the lookup order above (a colour table).
pub fn read_bytes(path: &Path) -> std::io::Result<Vec<u8>> {
    let on_disk = resolve(path);
    match std::fs::read(&on_disk) {
        Err(error) if error.kind() == std::io::ErrorKind::NotFound && !path.is_absolute() => {
            match embedded_bytes(path) {
                Some(bytes) => Ok(bytes.to_vec()),
                None => Err(std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    "not in the working directory, the asset directory, nor among the files built into csbp",
                )),
            }
        }
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_shipped_config_is_built_in_and_equal_to_the_source_file() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        assert!(built_in().len() >= 40, "{} files", built_in().len());
        for (name, text) in built_in() {
            let on_disk = std::fs::read_to_string(root.join(name)).unwrap_or_default();
            assert_eq!(&on_disk, text, "{name}");
        }
        assert!(embedded(Path::new("./configs/motions/2009/idle.toml")).is_some());
        assert!(embedded(Path::new("configs/two_wings/team.toml")).is_some());
        assert!(embedded(Path::new("configs/../configs/two_wings/team.toml")).is_none());
        assert!(embedded(Path::new("configs/nothing.toml")).is_none());
    }

    #[test]
    fn a_missing_file_names_where_it_was_looked_for() {
        let error = read_to_string(Path::new("configs/no_such_team/team.toml")).err().map(|e| e.to_string());
        assert!(error.is_some_and(|e| e.contains("nor among the files built into csbp")));
    }
}
