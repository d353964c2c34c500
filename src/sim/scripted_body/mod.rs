//! A body driven by a script instead of physics, for `csbp servo-emulator --script`: it falls,
//! lies and stands when the script says, so the whole real-robot path (sensors on the bus, fall
//! detection, the arm test, the stand-up and the standing check) can be run against a robot
//! process on a pty. The grammar is in [`script`]; the rules, as `docs/servo-emulator.md`
//! tells them to a user:
//!
//! * **falls** (`fall-prone`, `fall-supine`, `fall-side`): the feet carry nothing and the body
//!   is tilted a quarter turn (forwards, backwards, onto its right side). The floor holds the
//!   arms the raise-arms test drives forwards: both when prone, the lower (right) one on the
//!   side, as in the simulator. A body on its side rolls onto its back after
//!   [`SIDE_ROLL_S`];
//! * **stand**: from then on, the lying body stands up when the robot plays the stand-up motion
//!   that matches how it lies (from prone for a prone body, from supine otherwise), recognised
//!   on the chain by the motion's first pose commanded and its last pose reached. A stand-up
//!   motion played before `stand`, or the wrong one, leaves the body lying, so the robot's
//!   standing check fails and it tries again;
//! * **push**: for [`PUSH_S`] the body leans [`PUSH_TILT`] forwards with its weight on the
//!   toes, and stays up.
//!
//! What the body feels ([`Sensation`]) is what the emulated sensor devices report.

pub mod script;
pub mod stand_up_watch;

use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::motion::{BodyLayout, MotionConfig, MotionLibrary};
use crate::hw::sensors::imu::GRAVITY;
use crate::hw::sensors::{BodyVector, FootReading, ImuReading, SensorKind};
use crate::sim::servo_readback::ARM_BLOCK_MARGIN;
use crate::vocabulary::body::{LyingPose, StaticMotion};

use script::{BodyEventKind, BodyScript, ScriptEvent};
use stand_up_watch::StandUpWatch;

/// A body on its side rolls onto its back after this long (seconds; the simulator's default).
pub const SIDE_ROLL_S: f64 = 1.5;
/// How long a push leans the body (seconds).
pub const PUSH_S: f64 = 0.3;
/// How far a push leans the body forwards (radians; below the fall detector's limit).
pub const PUSH_TILT: f64 = 0.3;

/// The body's weight (newtons; a 2009 robot of about 3.5 kg), shared by the feet standing.
pub const BODY_WEIGHT_N: f64 = 34.0;
/// The IMU's supply voltage, 0.1 V.
const IMU_VOLTAGE: u8 = 120;

/// What the body's sensors feel now.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensation {
    /// The feet carry the body's weight.
    pub feet_loaded: bool,
    /// Share of the weight on the toes (0.5: even), when loaded.
    pub toes_share: f64,
    /// Lean, radians: pitch positive forwards, roll positive to the left.
    pub pitch: f64,
    pub roll: f64,
}

impl Sensation {
    /// One foot's module: half the weight, split toes (cells 1, 2) and heel (cells 3, 4).
    pub fn foot(&self) -> FootReading {
        if !self.feet_loaded {
            return FootReading { cells_mn: [0; 4], centre: None };
        }
        let half_mn = BODY_WEIGHT_N / 2.0 * 1000.0;
        let toes = (half_mn * self.toes_share / 2.0).round().clamp(0.0, f64::from(u16::MAX)) as u16;
        let heel = (half_mn * (1.0 - self.toes_share) / 2.0).round().clamp(0.0, f64::from(u16::MAX)) as u16;
        let along = (self.toes_share * 254.0).round().clamp(0.0, 254.0) as u8;
        FootReading { cells_mn: [toes, toes, heel, heel], centre: Some((along, 127)) }
    }

    /// The IMU at rest in this lean: the accelerometer feels the floor's push (gravity's
    /// opposite) in the body frame, the gyroscope nothing.
    pub fn imu(&self) -> ImuReading {
        let (pitch, roll) = (self.pitch, self.roll);
        let force = BodyVector {
            x: -GRAVITY * pitch.sin(),
            y: -GRAVITY * roll.sin() * pitch.cos(),
            z: GRAVITY * pitch.cos() * roll.cos(),
        };
        ImuReading::from_physical(BodyVector::default(), force, IMU_VOLTAGE)
    }
}

/// What happened to the body in a step (the emulator prints it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Happening {
    /// A scripted event took effect.
    Scripted(ScriptEvent),
    /// The body on its side rolled onto its back.
    Rolled(LyingPose),
    /// The robot's stand-up motion stood the body up.
    StoodUp(StaticMotion),
    /// The robot's stand-up motion ended with the body still down.
    StayedDown(StaticMotion),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Posture {
    Standing,
    Pushed { until: f64 },
    Lying { pose: LyingPose, since: f64, may_stand: bool },
}

/// The scripted body.
#[derive(Debug, Clone)]
pub struct ScriptedBody {
    script: BodyScript,
    next: usize,
    posture: Posture,
    watch: StandUpWatch,
    layout: BodyLayout,
    /// Indices of the arm-test servos (left, right) in the layout.
    arms: (usize, usize),
    arms_blocked: (bool, bool),
}

impl ScriptedBody {
    /// `motions`: the robot's stand-up motions are recognised by their poses.
    pub fn new(
        script: BodyScript,
        layout: BodyLayout,
        motions: &MotionLibrary,
        config: &MotionConfig,
    ) -> Result<ScriptedBody, String> {
        let index = |name: &str| layout.index_of(name).ok_or(format!("the arm-test servo {name:?} is not in the body"));
        let arms = (index(&config.left_arm_test_servo)?, index(&config.right_arm_test_servo)?);
        let watch = StandUpWatch::new(layout.clone(), motions);
        Ok(ScriptedBody {
            script,
            next: 0,
            posture: Posture::Standing,
            watch,
            layout,
            arms,
            arms_blocked: (false, false),
        })
    }

    /// The body at `seconds` on the script's clock: due events take effect, a side-lying body
    /// rolls, a stand-up motion of the robot stands it up (or not). What happened goes to `out`.
    pub fn step(&mut self, seconds: f64, chain: &mut EmulatedChain, out: &mut Vec<Happening>) {
        while let Some(event) = self.script.events.get(self.next).copied().filter(|e| e.at <= seconds) {
            self.next += 1;
            self.posture = match (event.kind, self.posture) {
                (BodyEventKind::Fall(pose), _) => Posture::Lying { pose, since: seconds, may_stand: false },
                (BodyEventKind::Stand, Posture::Lying { pose, since, .. }) => {
                    Posture::Lying { pose, since, may_stand: true }
                }
                (BodyEventKind::Push, _) => Posture::Pushed { until: seconds + PUSH_S },
                (BodyEventKind::Stand, posture) => posture,
            };
            if matches!(event.kind, BodyEventKind::Fall(_)) {
                self.watch.reset();
            }
            out.push(Happening::Scripted(event));
        }
        match self.posture {
            Posture::Pushed { until } if seconds >= until => self.posture = Posture::Standing,
            Posture::Lying { pose: LyingPose::Side, since, may_stand } if seconds - since >= SIDE_ROLL_S => {
                self.posture = Posture::Lying { pose: LyingPose::Supine, since: seconds, may_stand };
                out.push(Happening::Rolled(LyingPose::Supine));
            }
            _ => {}
        }
        if let Some(motion) = self.watch.observe(chain) {
            if let Posture::Lying { pose, may_stand, .. } = self.posture {
                if may_stand && motion == matching_stand_up(pose) {
                    self.posture = Posture::Standing;
                    out.push(Happening::StoodUp(motion));
                } else {
                    out.push(Happening::StayedDown(motion));
                }
            }
        }
        self.block_arms(chain);
        self.feel(chain);
    }

    /// The sensor devices on the chain report what the body feels (also before the script's
    /// clock starts).
    pub fn feel(&self, chain: &mut EmulatedChain) {
        let sensation = self.sensation();
        let devices: Vec<(SensorKind, u8)> = chain.sensors().map(|s| (s.kind(), s.id())).collect();
        for (kind, id) in devices {
            // The ids come from the chain itself.
            let _ = match kind {
                SensorKind::Imu => chain.set_imu_reading(id, sensation.imu()),
                SensorKind::LeftFoot | SensorKind::RightFoot => chain.set_foot_reading(id, sensation.foot()),
            };
        }
    }

    /// What the sensors feel now.
    pub fn sensation(&self) -> Sensation {
        let quarter = std::f64::consts::FRAC_PI_2;
        match self.posture {
            Posture::Standing => Sensation { feet_loaded: true, toes_share: 0.5, pitch: 0.0, roll: 0.0 },
            Posture::Pushed { .. } => Sensation { feet_loaded: true, toes_share: 0.9, pitch: PUSH_TILT, roll: 0.0 },
            Posture::Lying { pose, .. } => {
                let (pitch, roll) = match pose {
                    LyingPose::Prone => (quarter, 0.0),
                    LyingPose::Supine => (-quarter, 0.0),
                    // On its right side: leaning to the right.
                    LyingPose::Side => (0.0, -quarter),
                };
                Sensation { feet_loaded: false, toes_share: 0.5, pitch, roll }
            }
        }
    }

    /// Lying, and how.
    pub fn lying(&self) -> Option<LyingPose> {
        match self.posture {
            Posture::Lying { pose, .. } => Some(pose),
            _ => None,
        }
    }

    /// The floor holds the arms of a body lying on its front (both) or side (the lower, right
    /// one): a newly blocked arm may move forwards only [`ARM_BLOCK_MARGIN`] from where it is.
    fn block_arms(&mut self, chain: &mut EmulatedChain) {
        let blocked = match self.lying() {
            Some(LyingPose::Prone) => (true, true),
            Some(LyingPose::Side) => (false, true),
            _ => (false, false),
        };
        for (index, now, before) in
            [(self.arms.0, blocked.0, self.arms_blocked.0), (self.arms.1, blocked.1, self.arms_blocked.1)]
        {
            if now == before {
                continue;
            }
            let Some(&id) = self.layout.ids.get(index) else { continue };
            let limit = now.then(|| {
                let present = chain.servo(id).map(|s| s.present_position()).unwrap_or(512);
                let angle = self.layout.angle_of(index, present, 0.0);
                self.layout.position_of(index, angle + ARM_BLOCK_MARGIN, 0.0)
            });
            // The arm servos are in the layout the chain was built from.
            let _ = chain.set_blocked(id, limit);
        }
        self.arms_blocked = blocked;
    }
}

/// The stand-up motion for a pose (R-BEH-3: from prone for the front, from supine otherwise).
pub fn matching_stand_up(pose: LyingPose) -> StaticMotion {
    match pose {
        LyingPose::Prone => StaticMotion::StandUpFromProne,
        LyingPose::Supine | LyingPose::Side => StaticMotion::StandUpFromSupine,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::bus::ServoBus;
    use crate::hw::config::HardwareConfig;
    use crate::hw::servo::control_table::address;
    use crate::hw::servo::BodyProfile;
    use crate::vocabulary::robot::Generation;

    struct Setup {
        body: ScriptedBody,
        chain: EmulatedChain,
        layout: BodyLayout,
        motions: MotionLibrary,
    }

    fn setup(script: &str) -> Setup {
        let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let hardware: HardwareConfig = crate::config::default_layers()
            .and_then(|layers| layers.section("hardware"))
            .unwrap_or_else(|e| panic!("{e}"));
        let layout = BodyLayout::from_profile(&profile);
        let motions = MotionLibrary::shipped(&layout).unwrap_or_else(|e| panic!("{e}"));
        let script = BodyScript::parse(script).unwrap_or_else(|e| panic!("{e}"));
        let body =
            ScriptedBody::new(script, layout.clone(), &motions, &hardware.motion).unwrap_or_else(|e| panic!("{e}"));
        let mut chain = EmulatedChain::from_profile(&profile);
        chain.write(crate::hw::dynamixel::BROADCAST_ID, address::TORQUE_ENABLE, &[1]).unwrap_or_else(|e| panic!("{e}"));
        Setup { body, chain, layout, motions }
    }

    impl Setup {
        /// The robot plays `motion` as the engine does: each step's goals commanded, then the
        /// servos there.
        fn play(&mut self, motion: StaticMotion, seconds: f64, out: &mut Vec<Happening>) {
            let Some(played) = self.motions.get(motion).cloned() else { panic!("no {motion:?}") };
            for step in &played.steps {
                for (&servo, &angle) in played.servos.iter().zip(&step.positions) {
                    let id = self.layout.ids[servo];
                    let position = self.layout.position_of(servo, angle, 0.0);
                    self.chain.write_u16(id, address::GOAL_POSITION, position).unwrap_or_else(|e| panic!("{e}"));
                }
                self.body.step(seconds, &mut self.chain, out);
                for (&servo, &angle) in played.servos.iter().zip(&step.positions) {
                    let id = self.layout.ids[servo];
                    let _ = self.chain.set_present_position(id, self.layout.position_of(servo, angle, 0.0));
                }
                self.body.step(seconds, &mut self.chain, out);
            }
        }
    }

    #[test]
    fn a_prone_body_blocks_its_arms_and_stands_only_with_the_matching_motion_after_stand() {
        let mut setup = setup("fall-prone@1,stand@5");
        let mut out = Vec::new();
        setup.body.step(0.5, &mut setup.chain, &mut out);
        assert!(out.is_empty() && setup.body.sensation().feet_loaded);
        setup.body.step(1.0, &mut setup.chain, &mut out);
        assert_eq!(setup.body.lying(), Some(LyingPose::Prone));
        assert!(!setup.body.sensation().feet_loaded && setup.body.sensation().pitch > 1.0);
        // The floor holds the shoulders: raising the arms does not reach.
        let shoulder = setup.layout.ids[setup.layout.index_of("left_shoulder_pitch").unwrap_or(0)];
        let before = setup.chain.servo(shoulder).map(|s| s.present_position());
        setup.play(StaticMotion::RaiseArms, 2.0, &mut out);
        setup.chain.step(std::time::Duration::from_secs(2));
        let after = setup.chain.servo(shoulder).map(|s| s.present_position());
        assert!(before.zip(after).is_some_and(|(b, a)| a.abs_diff(b) < 30), "{before:?} → {after:?}");
        // Too early, then the wrong motion: the body stays down.
        out.clear();
        setup.play(StaticMotion::StandUpFromProne, 3.0, &mut out);
        assert_eq!(out, [Happening::StayedDown(StaticMotion::StandUpFromProne)]);
        setup.body.step(5.0, &mut setup.chain, &mut out);
        out.clear();
        setup.play(StaticMotion::StandUpFromSupine, 6.0, &mut out);
        assert_eq!(out, [Happening::StayedDown(StaticMotion::StandUpFromSupine)]);
        out.clear();
        setup.play(StaticMotion::StandUpFromProne, 7.0, &mut out);
        assert_eq!(out, [Happening::StoodUp(StaticMotion::StandUpFromProne)]);
        assert!(setup.body.sensation().feet_loaded && setup.body.lying().is_none());
    }

    #[test]
    fn the_foot_modules_carry_a_standing_body_and_nothing_of_a_lying_one() {
        let mut setup = setup("fall-supine@1");
        let mut out = Vec::new();
        setup.body.feel(&mut setup.chain);
        let load = |chain: &EmulatedChain, id: u8| chain.sensor(id).map(|s| s.foot().total_newtons()).unwrap_or(-1.0);
        for id in [111, 112] {
            assert!((load(&setup.chain, id) - BODY_WEIGHT_N / 2.0).abs() < 0.01, "foot {id}");
        }
        setup.body.step(1.0, &mut setup.chain, &mut out);
        for id in [111, 112] {
            assert_eq!(load(&setup.chain, id), 0.0, "foot {id}");
            assert_eq!(setup.chain.sensor(id).and_then(|s| s.foot().centre), None);
        }
        // Lying on its back: the floor pushes along the body's back (−x is down).
        let force = setup.body.sensation().imu().acceleration();
        assert!(force.x > 9.0 && force.z.abs() < 0.2, "{force:?}");
    }

    #[test]
    fn a_body_on_its_side_rolls_onto_its_back() {
        let mut setup = setup("fall-side@0");
        let mut out = Vec::new();
        setup.body.step(0.0, &mut setup.chain, &mut out);
        assert_eq!(setup.body.lying(), Some(LyingPose::Side));
        assert!(setup.body.sensation().roll < -1.0);
        setup.body.step(SIDE_ROLL_S, &mut setup.chain, &mut out);
        assert_eq!(setup.body.lying(), Some(LyingPose::Supine));
        assert_eq!(out.last(), Some(&Happening::Rolled(LyingPose::Supine)));
    }
}
