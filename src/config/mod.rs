//! Configuration machinery: TOML layers merged key by key, validated when loaded.
//!
//! A robot's configuration is three layers, later over earlier:
//!
//! 1. the defaults shipped in `configs/defaults/*.toml` (compiled into the binary, so every
//!    tunable has a named, documented value: [`default_layers`]);
//! 2. the team file `configs/<team>/team.toml`;
//! 3. the robot file `configs/<team>/robot<N>.toml`.
//!
//! Unknown keys are rejected, not ignored. Every error names the file, the key and what was
//! expected (see [`ConfigError`]). This module knows no subsystem: each subsystem declares and
//! validates its own section, and the robot's whole configuration is put together where the
//! robot is assembled ([`crate::assembly::robot_config`]).

pub mod error;
pub mod layers;
pub mod validate;

use std::path::Path;

pub use error::{ConfigError, Validation};
pub use layers::Layers;
pub use validate::Validate;

/// The defaults compiled into the binary, with the path they are known by in errors.
pub const DEFAULTS: [(&str, &str); 6] = [
    ("configs/defaults/planning.toml", include_str!("../../configs/defaults/planning.toml")),
    ("configs/defaults/hardware.toml", include_str!("../../configs/defaults/hardware.toml")),
    ("configs/defaults/network.toml", include_str!("../../configs/defaults/network.toml")),
    ("configs/defaults/captain.toml", include_str!("../../configs/defaults/captain.toml")),
    ("configs/defaults/camera.toml", include_str!("../../configs/defaults/camera.toml")),
    ("configs/defaults/localisation.toml", include_str!("../../configs/defaults/localisation.toml")),
];

/// The defaults layer alone.
pub fn default_layers() -> Result<Layers, ConfigError> {
    let mut layers = Layers::new();
    for (name, text) in DEFAULTS {
        layers.add_text(Path::new(name), text)?;
        // The asset directory's `defaults/<file>` is merged over the built-in one.
        if let Some(file) = crate::assets::in_asset_directory(Path::new(name)) {
            layers.add_file(&file)?;
        }
    }
    Ok(layers)
}
