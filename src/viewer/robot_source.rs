//! The viewer of `csbp robot --viewer`: one robot's own view of the game — its belief of its
//! pose and of the ball, its teammates as it heard them over the network (their proxies'
//! latest states, the lost ones greyed), its running role / behavior / motion ids, its alarms,
//! and each teammate packet it received as a short-lived line to it.
//!
//! Operator controls: the strategy switch (the operator's switchStrategy, R-ARCH-5) and start /
//! stop, for this robot only. Kill, revive and push are the world's (`csbp world --viewer`);
//! the robot runs in real time, so there is no pause or step.

use std::collections::BTreeMap;
use std::io::Write;
use std::time::Duration;

use actix::{Actor, AsyncContext, Context, Handler};

use super::frame::{Alarm, CameraView, Captain, Frame, PacketLine, RobotFrame, TeamFrame, ViewOf};
use super::hello::{FieldGeometry, Hello, Mode};
use super::labels::choice_of;
use super::world_frame::team_info;
use super::{serve, ViewerCommand, ViewerHandle};
use crate::actors::captain::PlanHandle;
use crate::actors::paths::control::OperatorHandle;
use crate::actors::strategy::{bring_back_order, strategy_for};
use crate::assembly::robot_config::RobotConfig;
use crate::assembly::wiring::strategy_for_robot;
use crate::clock::{Clock, Timestamp};
use crate::log::{EventKind, EventLog, MatchEvent};
use crate::sim::field::{AbsolutePose, TeamEnd};
use crate::vocabulary::ids::{IdSet, IdUpdate, RoleId, StrategyId};
use crate::world::WorldView;

/// Time between two frames (about 30 per second).
pub const FRAME_PERIOD: Duration = Duration::from_millis(33);

/// What the robot's viewer is built from.
pub struct RobotViewerSetup {
    /// 127.0.0.1:`port` (0: any free port).
    pub port: u16,
    pub config: RobotConfig,
    pub clock: Clock,
    pub world: WorldView,
    pub operator: OperatorHandle,
    pub log: EventLog,
    /// The captain's plan, for restarting the configured strategy in captain mode.
    pub captain_plan: Option<PlanHandle>,
}

/// Alarms and the captain election, from the robot's event log.
#[derive(Debug, Default)]
struct Logged {
    alarms: Vec<Alarm>,
    captain: Option<Captain>,
}

/// The robot's viewer: an actor on the robot's arbiter.
pub struct RobotViewer {
    viewer: ViewerHandle,
    setup: RobotViewerSetup,
    ids: IdSet,
    logged: std::rc::Rc<std::cell::RefCell<Logged>>,
    /// When each teammate was last heard (a later time: a packet arrived).
    heard: BTreeMap<u8, Timestamp>,
    /// The strategy the operator switched to last (None: the configured one).
    chosen: Option<StrategyId>,
    camera: CameraView,
}

impl RobotViewer {
    /// Serves the page and prints `viewer: <url>`; start the actor, and tap the robot's ids into
    /// it (`robot.tap_ids(addr.recipient())`).
    pub fn new(setup: RobotViewerSetup) -> anyhow::Result<RobotViewer> {
        let identity = setup.config.identity();
        let team = &setup.config.team;
        let field = FieldGeometry::from_defaults()?;
        let hello = Hello::new(Mode::Robot, field, vec![team_info(team.number, &team.name, team.colour)]);
        let viewer = serve(setup.port, hello)?;
        println!("viewer: {}", viewer.url());
        std::io::stdout().flush()?;
        let sim = crate::sim::config::SimConfig::defaults().map_err(|e| anyhow::anyhow!("{e}"))?;
        let profile = sim.perception.camera(identity.generation);
        let camera = CameraView { pan: 0.0, fov: profile.fov_horizontal, range: profile.ball_max_range };
        let logged = std::rc::Rc::new(std::cell::RefCell::new(Logged::default()));
        let tap = logged.clone();
        let me = identity.number;
        setup.log.tap(Box::new(move |event| {
            let mut logged = tap.borrow_mut();
            match &event.kind {
                EventKind::Match(MatchEvent::Alarm { reason }) if logged.alarms.len() < 32 => {
                    logged.alarms.push(Alarm { team: event.team, robot: event.robot, text: reason.clone() })
                }
                EventKind::Match(MatchEvent::Captain { term, captain, issuing }) if event.robot == me => {
                    let captain = if *issuing { Some(me) } else { *captain };
                    logged.captain = captain.map(|robot| Captain { robot, term: *term });
                }
                _ => {}
            }
        }));
        Ok(RobotViewer { viewer, setup, ids: IdSet::default(), logged, heard: BTreeMap::new(), chosen: None, camera })
    }

    pub fn url(&self) -> String {
        self.viewer.url()
    }

    /// An operator command from the page (only this robot's strategy level obeys).
    fn apply(&mut self, command: ViewerCommand) {
        let me = self.setup.config.identity();
        // match table: command → the operator's path it takes.
        match command {
            ViewerCommand::SwitchStrategy { team, strategy } if team == me.team_number => match choice_of(strategy) {
                Some((choice, goalkeeper)) => {
                    self.chosen = Some(strategy);
                    self.setup.operator.switch_strategy(strategy_for(choice, goalkeeper));
                }
                None => self.setup.operator.stop(),
            },
            ViewerCommand::StopRobot { team, robot } if (team, robot) == (me.team_number, me.number) => {
                self.setup.operator.stop();
            }
            ViewerCommand::StartRobot { team, robot } if (team, robot) == (me.team_number, me.number) => {
                let scenario = match self.chosen.and_then(choice_of) {
                    Some((choice, goalkeeper)) => strategy_for(choice, goalkeeper),
                    None => strategy_for_robot(&self.setup.config, self.setup.captain_plan.clone()),
                };
                self.setup.operator.switch_strategy(scenario);
            }
            // R-EXT-2: the running strategy adopts the same-id order and clears the bench.
            ViewerCommand::BringBack { team, robot } if (team, robot) == (me.team_number, me.number) => {
                let running = self.ids.strategy.or(self.chosen).and_then(choice_of);
                let configured = (self.setup.config.team.strategy, self.setup.config.team.goalkeeper_subtree);
                let (choice, goalkeeper) = running.unwrap_or(configured);
                self.setup.operator.switch_strategy(bring_back_order(choice, goalkeeper));
            }
            other => tracing::warn!("viewer: {other:?} is not available for this robot"),
        }
    }

    /// The robot's picture of the game now.
    fn frame(&mut self) -> Frame {
        let me = self.setup.config.identity();
        let world = self.setup.world.read();
        let game = world.game;
        let end = TeamEnd { attacks: game.opponent_goal };
        let mut robots = Vec::new();
        // Itself: where it believes it is (nowhere known: the centre, facing the opponent goal).
        let pose = world.own_pose().map_or(AbsolutePose::default(), |p| end.pose_to_absolute(p));
        let mut camera = self.camera;
        camera.pan = world.sensors.head_pan;
        let mut own = RobotFrame::new(me.team_number, me.number, pose, camera);
        own.ids = self.ids;
        own.state.fallen = world.sensors.fallen;
        own.state.penalised = game.penalised;
        own.state.benched = self.ids.role == Some(RoleId::Benched);
        own.state.stopped = self.ids.strategy == Some(StrategyId::Stopped);
        own.ball_belief = world.own_ball.field.map(|b| end.to_absolute(b));
        let ball = own.ball_belief;
        robots.push(own);
        // Its teammates as heard (their own beliefs of their poses and the ball).
        let mut packets = Vec::new();
        for mate in world.teammates.values() {
            if self.heard.get(&mate.robot).map_or(true, |&at| mate.heard_at > at) {
                self.heard.insert(mate.robot, mate.heard_at);
                packets.push(PacketLine::delivered(me.team_number, mate.robot, &[me.number]));
            }
            let Some(pose) = mate.pose else { continue };
            let mut frame =
                RobotFrame::new(me.team_number, mate.robot, end.pose_to_absolute(pose), CameraView::default());
            frame.ids = mate.ids;
            frame.state.fallen = mate.fallen;
            frame.state.penalised = mate.penalised;
            frame.state.benched = mate.benched;
            frame.state.lost = mate.lost;
            frame.state.sensor_fault = mate.sensor_fault;
            frame.ball_belief = mate.ball.map(|b| end.to_absolute(b));
            robots.push(frame);
        }
        let mut logged = self.logged.borrow_mut();
        let team = TeamFrame {
            team: me.team_number,
            attacks: game.opponent_goal,
            score: game.our_score,
            strategy: self.ids.strategy.filter(|s| *s != StrategyId::Stopped).or(self.chosen),
            captain: logged.captain,
        };
        Frame {
            time_ms: self.setup.clock.now().as_millis(),
            phase: game.phase,
            first_half: game.first_half,
            seconds_remaining: game.seconds_remaining,
            speed: super::SimSpeed::RealTime,
            teams: vec![team],
            robots,
            ball,
            packets,
            alarms: std::mem::take(&mut logged.alarms),
            view: Some(ViewOf { team: me.team_number, robot: me.number }),
        }
    }

    fn tick(&mut self) {
        while let Ok(command) = self.viewer.commands.try_recv() {
            tracing::info!("viewer command: {command:?}");
            self.apply(command);
        }
        let frame = self.frame();
        self.viewer.send_frame(frame);
    }
}

impl Actor for RobotViewer {
    type Context = Context<Self>;
    fn started(&mut self, ctx: &mut Context<Self>) {
        ctx.run_interval(FRAME_PERIOD, |viewer, _| viewer.tick());
    }
}

impl Handler<IdUpdate> for RobotViewer {
    type Result = ();
    fn handle(&mut self, update: IdUpdate, _: &mut Context<Self>) {
        self.ids.set(update.level, update.id);
    }
}

/// Serves the robot's viewer, starts its actor on the current arbiter and taps `robot`'s ids
/// into it. Keep the address: the viewer runs while the robot does.
pub fn start(setup: RobotViewerSetup, robot: &crate::actors::robot::Robot) -> anyhow::Result<actix::Addr<RobotViewer>> {
    let viewer = RobotViewer::new(setup)?.start();
    robot.tap_ids(viewer.clone().recipient());
    Ok(viewer)
}
