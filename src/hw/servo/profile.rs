//! Body profiles: which servo (name, id, model) sits at which joint, loaded from
//! `configs/bodies/<generation>.toml` and validated with errors that name file and key.
//!
//! The shipped profiles are compiled into the binary ([`BodyProfile::shipped`]); a robot with
//! a different wiring loads its own file ([`BodyProfile::load`]).

use std::collections::BTreeSet;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::model::{ServoModel, POSITION_MAX};
use crate::config::{ConfigError, Layers, Validation};
use crate::hw::sensors::{SensorKind, SensorSpec};
use crate::vocabulary::robot::Generation;

/// Where a servo sits; the walk needs its legs, a fault elsewhere lets it go on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Limb {
    Head,
    Torso,
    LeftArm,
    RightArm,
    LeftLeg,
    RightLeg,
}

impl Limb {
    pub fn is_leg(self) -> bool {
        matches!(self, Limb::LeftLeg | Limb::RightLeg)
    }
}

/// One servo of a body.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ServoSpec {
    /// Joint name, snake_case (`left_upper_knee`).
    pub name: String,
    /// Bus id, 0..=253.
    pub id: u8,
    pub model: ServoModel,
    pub limb: Limb,
    /// Mirrored mounting: a positive joint angle is a smaller position.
    pub inverted: bool,
    /// The joint's mechanical range in positions, written as CW / CCW angle limits.
    pub min_position: u16,
    pub max_position: u16,
}

/// A body profile.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyProfile {
    pub generation: Generation,
    /// The servos in bus order.
    pub servo: Vec<ServoSpec>,
    /// The sensor devices on the same bus (none: the body senses through its servos only).
    #[serde(default)]
    pub sensor: Vec<SensorSpec>,
}

const SHIPPED_2009: (&str, &str) = ("configs/bodies/2009.toml", include_str!("../../../configs/bodies/2009.toml"));
const SHIPPED_2010: (&str, &str) = ("configs/bodies/2010.toml", include_str!("../../../configs/bodies/2010.toml"));
const SHIPPED_2008: (&str, &str) = ("configs/bodies/2008.toml", include_str!("../../../configs/bodies/2008.toml"));

impl BodyProfile {
    /// The profile shipped for a generation.
    pub fn shipped(generation: Generation) -> Result<BodyProfile, ConfigError> {
        let (label, text) = match generation {
            Generation::Gen2009 => SHIPPED_2009,
            Generation::Gen2010 => SHIPPED_2010,
            Generation::Gen2008 => SHIPPED_2008,
        };
        Self::parse(Path::new(label), text)
    }

    /// Loads and validates a profile file.
    pub fn load(path: &Path) -> Result<BodyProfile, ConfigError> {
        let text = std::fs::read_to_string(path)
            .map_err(|reason| ConfigError::Missing { file: path.to_path_buf(), reason })?;
        Self::parse(path, &text)
    }

    /// Parses and validates profile text; `label` names it in errors.
    pub fn parse(label: &Path, text: &str) -> Result<BodyProfile, ConfigError> {
        let mut layers = Layers::new();
        layers.add_text(label, text)?;
        let profile: BodyProfile = layers.section("")?;
        let mut v = Validation::default();
        profile.validate(&mut v);
        layers.check("", v)?;
        Ok(profile)
    }

    /// The rules every profile obeys (ids and names unique, ranges sane) and the servo counts
    /// of the generation (spec §1).
    pub fn validate(&self, v: &mut Validation) {
        let mut ids = BTreeSet::new();
        let mut names = BTreeSet::new();
        for (index, servo) in self.servo.iter().enumerate() {
            let key = |field: &str| format!("servo[{index}].{field}");
            v.range(&key("id"), servo.id, 0, 253);
            v.rule(&key("id"), ids.insert(servo.id), &format!("an id not used twice (id {} repeats)", servo.id));
            let snake = !servo.name.is_empty()
                && servo.name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
            v.rule(&key("name"), snake, &format!("a snake_case joint name, not {:?}", servo.name));
            v.rule(
                &key("name"),
                names.insert(servo.name.clone()),
                &format!("a name not used twice ({:?})", servo.name),
            );
            v.range(&key("max_position"), servo.max_position, 0, POSITION_MAX);
            v.rule(
                &key("min_position"),
                servo.min_position < servo.max_position,
                &format!("min_position below max_position ({} ≥ {})", servo.min_position, servo.max_position),
            );
        }
        let mut kinds = BTreeSet::new();
        for (index, sensor) in self.sensor.iter().enumerate() {
            let key = format!("sensor[{index}].id");
            v.range(&key, sensor.id, 0, 253);
            v.rule(
                &key,
                ids.insert(sensor.id),
                &format!("an id no servo or sensor uses already (id {} repeats)", sensor.id),
            );
            v.rule(
                &format!("sensor[{index}].kind"),
                kinds.insert(sensor.kind),
                &format!("one {} device per body", sensor.kind.name()),
            );
        }
        let feet = self.sensor.iter().filter(|s| s.kind.is_foot()).count();
        if self.generation == Generation::Gen2010 {
            v.rule(
                "sensor",
                self.sensor_of(SensorKind::Imu).is_some(),
                "an IMU for 2010 (the 2009 body plus the gyroscope)",
            );
        }
        v.rule("sensor", feet != 1, "both foot pressure modules or none (a body with one foot module only)");
        let count = |model| self.servo.iter().filter(|s| s.model == model).count();
        let upper_models_ok = |model| self.servo.iter().filter(|s| !s.limb.is_leg()).all(|s| s.model == model);
        let leg_models_ok = |model| self.servo.iter().filter(|s| s.limb.is_leg()).all(|s| s.model == model);
        match self.generation {
            // 21 servos: 7 RX-28 in the upper body, 14 RX-64 in the legs (double knees).
            Generation::Gen2009 | Generation::Gen2010 => {
                v.rule("servo", self.servo.len() == 21, &format!("21 servos for 2009, found {}", self.servo.len()));
                v.rule("servo", count(ServoModel::Rx28) == 7, "7 RX-28 servos for 2009");
                v.rule("servo", count(ServoModel::Rx64) == 14, "14 RX-64 servos for 2009");
                v.rule("servo", leg_models_ok(ServoModel::Rx64), "RX-64 servos in the legs of 2009");
            }
            // 18 servos: AX-12 upper body, RX-28 legs.
            Generation::Gen2008 => {
                v.rule("servo", self.servo.len() == 18, &format!("18 servos for 2008, found {}", self.servo.len()));
                v.rule("servo", upper_models_ok(ServoModel::Ax12), "AX-12 servos in the upper body of 2008");
                v.rule("servo", leg_models_ok(ServoModel::Rx28), "RX-28 servos in the legs of 2008");
            }
        }
    }

    /// The servo with a joint name.
    pub fn servo(&self, name: &str) -> Option<&ServoSpec> {
        self.servo.iter().find(|s| s.name == name)
    }

    /// The servo with a bus id.
    pub fn by_id(&self, id: u8) -> Option<&ServoSpec> {
        self.servo.iter().find(|s| s.id == id)
    }

    /// Bus ids in profile order.
    pub fn ids(&self) -> impl Iterator<Item = u8> + '_ {
        self.servo.iter().map(|s| s.id)
    }

    /// The sensor device of a kind, if the body has one.
    pub fn sensor_of(&self, kind: SensorKind) -> Option<&SensorSpec> {
        self.sensor.iter().find(|s| s.kind == kind)
    }

    /// (id, model) of every servo, for an emulated chain.
    pub fn chain(&self) -> Vec<(u8, ServoModel)> {
        self.servo.iter().map(|s| (s.id, s.model)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_profiles_load() {
        let body = BodyProfile::shipped(Generation::Gen2009).map_err(|e| e.to_string());
        let body = body.as_ref().map(|b| (b.servo.len(), b.servo("left_lower_knee").map(|s| s.model)));
        assert_eq!(body, Ok((21, Some(ServoModel::Rx64))));
        let body = BodyProfile::shipped(Generation::Gen2008).map_err(|e| e.to_string());
        let body = body.as_ref().map(|b| (b.servo.len(), b.servo("head_pan").map(|s| s.model)));
        assert_eq!(body, Ok((18, Some(ServoModel::Ax12))));
    }

    #[test]
    fn a_repeated_id_is_named_with_file_and_key() {
        let text = SHIPPED_2008.1.replacen("id = 2\n", "id = 1\n", 1);
        let error = BodyProfile::parse(Path::new("robot.toml"), &text).map(|_| ()).map_err(|e| e.to_string());
        let message = error.err().unwrap_or_default();
        assert!(message.contains("robot.toml") && message.contains("servo[1].id"), "{message}");
    }

    #[test]
    fn an_unknown_model_and_a_wrong_count_are_errors() {
        let text = SHIPPED_2008.1.replacen("model = \"AX-12\"", "model = \"MX-28\"", 1);
        let message = BodyProfile::parse(Path::new("b.toml"), &text).err().map(|e| e.to_string()).unwrap_or_default();
        assert!(message.contains("b.toml") && message.contains("model"), "{message}");
        let cut = SHIPPED_2008.1.rfind("[[servo]]").unwrap_or(0);
        let message = BodyProfile::parse(Path::new("b.toml"), &SHIPPED_2008.1[..cut])
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(message.contains("18 servos for 2008, found 17"), "{message}");
    }
}
