//! A robot's localiser on a scripted truth: the simulator's camera model turns the true pose
//! into percepts (goals and poles with the shipped noise, misses and ranges), the script moves
//! the truth and hands the localiser the odometry it chooses (exact, biased, or a jump).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use csbp::clock::Timestamp;
use csbp::localisation::game_knowledge::GamePlaces;
use csbp::localisation::{LocalisationParams, Localised, Localiser};
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePose, Field, TeamEnd};
use csbp::sim::perception::{Camera, HeadAngles, Scene, Viewer};
use csbp::vocabulary::robot::{Generation, RobotIdentity};
use csbp::world::geometry::normalize_angle;
use csbp::world::odometry::{Odometry, OdometryStep};
use csbp::world::percepts::GoalColour;
use csbp::world::{BodySensors, FieldPosition, GamePhase, GameState, Percepts, PoseCertainty, WorldModel};

pub struct Scripted {
    pub field: Field,
    pub camera: Camera,
    pub rng: ChaCha8Rng,
    pub localiser: Localiser,
    pub world: WorldModel,
    pub truth: AbsolutePose,
    pub odometry: Odometry,
    pub now_ms: u64,
    pub frames: u64,
    pub last: Option<Localised>,
    /// The team attacks yellow: the team frame is the absolute frame.
    pub end: TeamEnd,
}

impl Scripted {
    pub fn new(params: LocalisationParams, truth: AbsolutePose) -> Scripted {
        let sim = SimConfig::defaults().unwrap();
        let places = GamePlaces {
            placement: csbp::world::Pose::new(-0.6, 0.0, 0.0),
            kick_off_ours: FieldPosition::new(-0.25, 0.0),
            kick_off_theirs: FieldPosition::new(-0.8, 0.0),
        };
        let identity = RobotIdentity { number: 1, team_number: 7, generation: Generation::Gen2009, goal_keeper: false };
        let mut world = WorldModel::new(identity);
        world.game = GameState {
            phase: GamePhase::Playing,
            opponent_goal: GoalColour::Yellow,
            updated_at: Timestamp::from_millis(1),
            ..GameState::default()
        };
        Scripted {
            field: Field::new(&sim.field),
            camera: Camera::new(&sim.perception.gen2009),
            rng: ChaCha8Rng::seed_from_u64(5),
            localiser: Localiser::new(&params, places, 99),
            world,
            truth,
            odometry: Odometry::default(),
            now_ms: 0,
            frames: 0,
            last: None,
            end: TeamEnd { attacks: GoalColour::Yellow },
        }
    }

    /// The body sensors of a standing robot (both feet loaded) with the current odometry.
    pub fn sensors(&mut self, foot_pressure: [f64; 2]) {
        let sensors = BodySensors { foot_pressure, odometry: self.odometry, ..BodySensors::default() };
        self.localiser.body_sensors(&sensors, Timestamp::from_millis(self.now_ms));
    }

    /// Moves the truth by `step` (body frame) and the odometry by `reported`.
    pub fn walk(&mut self, step: OdometryStep, reported: OdometryStep) {
        let (sin, cos) = self.truth.heading.sin_cos();
        self.truth = AbsolutePose::new(
            self.truth.position.x + cos * step.forward - sin * step.left,
            self.truth.position.y + sin * step.forward + cos * step.left,
            normalize_angle(self.truth.heading + step.turn),
        );
        self.odometry = self.odometry.step(reported);
    }

    /// One camera frame 83 ms later: percepts from the truth (head sweeping), sensors, update.
    pub fn frame(&mut self) -> &Localised {
        let percepts = self.percepts();
        self.frame_with(percepts)
    }

    pub fn percepts(&mut self) -> Percepts {
        self.now_ms += 83;
        let pan = 1.2 * (self.frames as f64 * 0.15).sin();
        let viewer = Viewer { pose: self.truth, head: HeadAngles { pan, tilt: 0.3 }, feet: None };
        let scene = Scene { field: &self.field, ball: None, ball_radius: 0.04, robots: &[] };
        self.camera.frame(Timestamp::from_millis(self.now_ms), &viewer, &scene, &mut self.rng)
    }

    pub fn frame_with(&mut self, percepts: Percepts) -> &Localised {
        self.frames += 1;
        self.sensors([14.0, 14.0]);
        let localised = self.localiser.frame(&percepts, &self.world);
        self.world.percepts = Percepts { localisation: localised.pose(), ..percepts };
        self.world.belief = localised.belief;
        self.last.insert(localised)
    }

    /// Position and heading error of the published pose (None: nothing published).
    pub fn error(&self) -> Option<(f64, f64)> {
        let pose = self.last.as_ref()?.pose()?;
        let truth = self.end.pose_to_team(self.truth);
        Some((pose.position.distance(truth.position), normalize_angle(pose.heading - truth.heading).abs()))
    }

    pub fn certainty(&self) -> Option<PoseCertainty> {
        self.last.as_ref()?.belief.map(|b| b.certainty)
    }

    /// Frames until the published pose is within `metres` for `hold` frames in a row (None:
    /// not within `limit` frames).
    pub fn frames_to_localise(&mut self, metres: f64, hold: u32, limit: u32) -> Option<u32> {
        let mut streak = 0;
        for k in 1..=limit {
            self.frame();
            let good =
                self.error().is_some_and(|(p, _)| p < metres) && self.certainty() == Some(PoseCertainty::Localised);
            streak = if good { streak + 1 } else { 0 };
            if streak >= hold {
                return Some(k + 1 - hold);
            }
        }
        None
    }
}

pub fn params() -> LocalisationParams {
    LocalisationParams::defaults().unwrap()
}
