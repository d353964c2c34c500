//! The simulated world: field, ball, robots' bodies, referee, network, faults, invariants.
//!
//! Build it with [`World::new`], add robots with [`World::add_robot`] (which hands back the
//! robot's body port and packet sink, to build its planning stack with) and attach each stack
//! with [`World::attach`]. Then drive it with `sim::run::run` on the paused tokio clock. Without
//! attachments it is a headless world: bodies walk with the commands queued into their ports.
//!
//! Ground truth (poses, the ball) is readable here for measurement and viewers; robots only get
//! what their [`RobotAttachment`] is given.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::rc::Rc;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::attachment::RobotAttachment;
use super::ball::Ball;
use super::body::{SimBody, SimBodyPort};
use super::config::{PoseSource, SimConfig};
use super::faults::{FaultSpec, TeamRef};
use super::field::{AbsolutePose, AbsolutePosition, Field, TeamEnd};
use super::hardware::SimulatedHardware;
use super::invariants::Invariants;
use super::localisation::Localisation;
use super::metrics::{GoalRecord, MatchResult, RobotMetrics};
use super::network::{EndpointId, SimNetwork};
use super::perception::Camera;
use super::perception_mode::PerceptionMode;
use super::referee::Referee;
use super::sensors::SensorModel;
use super::transport::SimPacketSink;
use crate::clock::Clock;
use crate::log::{EventKind, EventLog};
use crate::vocabulary::ids::{BehaviorId, Level, ScenarioId};
use crate::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use crate::world::Pose;

/// A team in the match.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TeamInfo {
    /// GameController team number.
    pub number: u8,
    pub colour: TeamColour,
}

/// Index of a robot in the world (the order of `add_robot`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RobotIndex(pub usize);

/// What `add_robot` hands back to build the robot's stack with.
pub struct RobotHandles {
    pub index: RobotIndex,
    /// The Motion level's body port (commands go into the world's body).
    pub body_port: SimBodyPort,
    /// The team-communication actor's sink (packets go into the simulated network).
    pub packet_sink: SimPacketSink,
}

/// One robot in the world.
pub struct SimRobot {
    pub identity: RobotIdentity,
    /// 0 home, 1 away.
    pub team: usize,
    pub body: SimBody,
    pub(super) camera: Camera,
    pub(super) localisation: Option<Localisation>,
    pub(super) rng: ChaCha8Rng,
    pub(super) endpoint: EndpointId,
    pub(super) attachment: Option<Box<dyn RobotAttachment>>,
    pub(super) next_frame_ms: u64,
    /// Camera blind until (ms; u64::MAX for ever).
    pub(super) blind_until: Option<u64>,
    /// Penalised and off the field.
    pub removed: bool,
    pub powered: bool,
    pub(super) kicked_in_this_motion: bool,
    /// The walk's intended sideways speed (m/s) and rotation (rad/s), smoothed over about a step
    /// (`physics.velocity_smoothing_s`): what the walk-instability rule judges.
    pub(super) walk_rates: (f64, f64),
    pub(super) down_since_ms: Option<u64>,
    /// The walk's intended odometry integrated since the start (what the body sensors carry).
    pub(super) odometry: crate::world::odometry::Odometry,
    pub metrics: RobotMetrics,
}

/// The world.
pub struct World {
    pub config: SimConfig,
    pub field: Field,
    pub ball: Ball,
    /// False while the referee replaces the ball.
    pub ball_in_play: bool,
    pub referee: Referee,
    pub network: Rc<RefCell<SimNetwork>>,
    pub robots: Vec<SimRobot>,
    pub invariants: Invariants,
    pub(super) rng: ChaCha8Rng,
    pub(super) seed: u64,
    pub log: EventLog,
    pub clock: Clock,
    pub(super) faults: Vec<FaultSpec>,
    pub(super) next_fault: usize,
    pub ticks: u64,
    pub(super) dt_ms: u64,
    pub(super) goals: Vec<GoalRecord>,
    pub(super) game_controller_packets: u64,
    pub(super) reported_oversize: u64,
    /// Behavior ids by (team number, robot number), from the event log tap.
    pub(super) behaviors: Rc<RefCell<BTreeMap<(u8, u8), BehaviorId>>>,
    pub(super) teams: [TeamInfo; 2],
    pub(super) over: bool,
    /// Pairs of robots (world indices) in contact in the last tick: a collision may make them
    /// fall only when the contact starts.
    pub(super) contacts: std::collections::BTreeSet<(usize, usize)>,
    /// The robots' rendered cameras (perception mode `rendered`; None in mode `model`).
    pub(super) cameras: Option<super::render::WorldCameras>,
    /// Mode `model`: percepts of frames exposed and not yet delivered (the tick they are due
    /// at, the robot), in the order of exposure.
    pub(super) percepts_on_the_way: std::collections::VecDeque<(u64, usize, crate::world::Percepts)>,
}

impl World {
    /// A world for a match of `home` (kicks off first; ends by colour, see the referee) against `away`. The
    /// faults of `config.faults.schedule` and `extra_faults` are scheduled.
    pub fn new(
        config: SimConfig,
        seed: u64,
        home: TeamInfo,
        away: TeamInfo,
        clock: Clock,
        log: EventLog,
        extra_faults: &[FaultSpec],
    ) -> Result<World, String> {
        let mut faults = Vec::new();
        for spec in &config.faults.schedule {
            faults.push(FaultSpec::parse(spec)?);
        }
        faults.extend(extra_faults.iter().cloned());
        // Stable sort: faults at the same time fire in the order given.
        faults.sort_by(|a, b| a.at_s.total_cmp(&b.at_s));
        let behaviors: Rc<RefCell<BTreeMap<(u8, u8), BehaviorId>>> = Rc::default();
        let tap = behaviors.clone();
        log.tap(Box::new(move |event| {
            if let (Some(Level::Behavior), EventKind::Id(id)) = (event.level, &event.kind) {
                let mut map = tap.borrow_mut();
                match id {
                    Some(ScenarioId::Behavior(b)) => {
                        map.insert((event.team, event.robot), *b);
                    }
                    _ => {
                        map.remove(&(event.team, event.robot));
                    }
                }
            }
        }));
        let field = Field::new(&config.field);
        let referee =
            Referee::new(&config.referee, &config.field, (home.number, home.colour), (away.number, away.colour));
        let dt_ms = (1000 / config.physics.body_cycle_hz.max(1)) as u64;
        let mut world = World {
            field,
            ball: Ball::at(AbsolutePosition::new(0.0, 0.0)),
            ball_in_play: true,
            referee,
            network: Rc::new(RefCell::new(SimNetwork::new(&config.sim_network, seed ^ 0x006e_6574_776f_726b))),
            robots: Vec::new(),
            invariants: Invariants::new(&config.invariants),
            rng: ChaCha8Rng::seed_from_u64(seed),
            seed,
            log,
            clock,
            faults,
            next_fault: 0,
            ticks: 0,
            dt_ms,
            goals: Vec::new(),
            game_controller_packets: 0,
            reported_oversize: 0,
            behaviors,
            teams: [home, away],
            over: false,
            contacts: std::collections::BTreeSet::new(),
            cameras: None,
            percepts_on_the_way: std::collections::VecDeque::new(),
            config,
        };
        if world.config.perception.mode == PerceptionMode::Rendered {
            let cameras = super::render::WorldCameras::new(&world)
                .map_err(|e| format!("perception.mode = \"rendered\": the camera lens: {e}"))?;
            world.cameras = Some(cameras);
        }
        Ok(world)
    }

    /// The body cycle period (ms).
    pub fn tick_ms(&self) -> u64 {
        self.dt_ms
    }

    /// Which goal team `team` (0 home, 1 away) attacks now.
    pub fn end_of(&self, team: usize) -> TeamEnd {
        self.referee.state.teams[team].end
    }

    /// Adds a robot of team `team` (0 home, 1 away) standing at `start` (in its TEAM frame).
    pub fn add_robot(
        &mut self,
        team: usize,
        identity: RobotIdentity,
        hardware: Box<dyn SimulatedHardware>,
        start: Pose,
    ) -> RobotHandles {
        let team = team.min(1);
        let index = self.robots.len();
        let pose: AbsolutePose = self.end_of(team).pose_to_absolute(start);
        let mut body = SimBody::new(hardware, pose, self.config.physics.weight(identity.generation));
        let endpoint = self.network.borrow_mut().join(identity.team_number, identity.number);
        let localisation = match identity.generation {
            Generation::Gen2009 | Generation::Gen2010 if self.config.localisation.pose == PoseSource::Model => {
                Some(Localisation::new(&self.config.localisation))
            }
            Generation::Gen2009 | Generation::Gen2010 => None,
            Generation::Gen2008 => None,
        };
        let seed = self.seed.wrapping_mul(0x9e37_79b9_7f4a_7c15).wrapping_add(index as u64 + 1);
        let camera = Camera::seeded(self.config.perception.camera(identity.generation), seed);
        // The sensor readings draw from their own generator: the world's draws stay as they were.
        let mut sensors = SensorModel::new(self.config.sensors.clone(), seed ^ 0x5e45_0125);
        // The devices read the standing body before the robot's first cycle (a robot process
        // may read them before the world's first tick).
        body.hardware.feel(&sensors.read(&body.load(), 0.0));
        body.sensors = Some(sensors);
        let handles = RobotHandles {
            index: RobotIndex(index),
            body_port: body.port(),
            packet_sink: SimPacketSink { network: self.network.clone(), endpoint, clock: self.clock },
        };
        // Cameras of different robots are not in phase.
        let phase = (index as u64 * 13) % camera.frame_period_ms();
        self.robots.push(SimRobot {
            identity,
            team,
            body,
            camera,
            localisation,
            rng: ChaCha8Rng::seed_from_u64(seed),
            endpoint,
            attachment: None,
            next_frame_ms: phase,
            blind_until: None,
            removed: false,
            powered: true,
            kicked_in_this_motion: false,
            walk_rates: (0.0, 0.0),
            down_since_ms: None,
            odometry: Default::default(),
            metrics: RobotMetrics { team: identity.team_number, number: identity.number, ..RobotMetrics::default() },
        });
        handles
    }

    /// Attaches the robot's planning stack (or a recorder).
    pub fn attach(&mut self, index: RobotIndex, attachment: Box<dyn RobotAttachment>) {
        if let Some(robot) = self.robots.get_mut(index.0) {
            robot.attachment = Some(attachment);
        }
    }

    /// The robot with this team colour and number.
    pub fn find(&self, team: TeamRef, number: u8) -> Option<usize> {
        self.robots.iter().position(|r| self.is_team(r.team, team) && r.identity.number == number)
    }

    /// Team index `index` (0 home, 1 away) is the team `team` names.
    pub fn is_team(&self, index: usize, team: TeamRef) -> bool {
        match team {
            TeamRef::Home => index == 0,
            TeamRef::Away => index == 1,
            colour => TeamRef::from(self.teams[index.min(1)].colour) == colour,
        }
    }

    /// Schedules fault `kind` (`text`: how the log names it) for the next body cycle, through
    /// the same mechanism as the scheduled faults (the live viewer's kill, revive and push).
    pub fn inject(&mut self, kind: super::faults::FaultKind, text: String) {
        let at_s = self.now_ms() as f64 / 1000.0;
        let at = self.next_fault.min(self.faults.len());
        self.faults.insert(at, FaultSpec { at_s, kind, text });
    }

    /// The match is over (second half ended).
    pub fn is_over(&self) -> bool {
        self.over
    }

    /// What happened so far.
    pub fn result(&self) -> MatchResult {
        let now_ms = self.ticks * self.dt_ms;
        MatchResult {
            seed: self.seed,
            sim_seconds: now_ms as f64 / 1000.0,
            ticks: self.ticks,
            score: (self.referee.state.teams[0].score, self.referee.state.teams[1].score),
            goals: self.goals.clone(),
            robots: self
                .robots
                .iter()
                .map(|r| {
                    let mut m = r.metrics.clone();
                    if let Some(since) = r.down_since_ms {
                        let down = now_ms.saturating_sub(since) as f64 / 1000.0;
                        m.down_max_seconds = m.down_max_seconds.max(down);
                    }
                    m.distance_m = r.body.distance_walked;
                    m.odometry_error_m = r.body.odometry_error.0;
                    m.localisation_jumps = r.localisation.as_ref().map_or(0, |l| l.jumps);
                    m
                })
                .collect(),
            invariant_violations: self.invariants.counts.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            invariant_total: self.invariants.total(),
            network: self.network.borrow().stats(),
            game_controller_packets: self.game_controller_packets,
            finished: self.over,
            log_hash: self.log.hash(),
            log_events: self.log.len(),
        }
    }
}

/// Kick-off formation in the team frame for robot `number` (goalkeeper at the goal).
pub fn default_start_pose(number: u8, goal_keeper: bool) -> Pose {
    if goal_keeper {
        return Pose::new(-2.7, 0.0, 0.0);
    }
    match number % 3 {
        1 => Pose::new(-0.6, 0.0, 0.0),
        2 => Pose::new(-1.2, 1.0, 0.0),
        _ => Pose::new(-1.2, -1.0, 0.0),
    }
}
