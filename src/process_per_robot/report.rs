//! What a robot process reports when it ends (`csbp robot --report FILE`): which teammates it
//! heard, how long it played each role in PLAYING, and for how long its team had how many
//! strikers as far as it knew (its own role and the roles its teammates announced).
//!
//! It also carries the team-packet and GameController counters (filled in at shutdown).
//!
//! An actor samples the world model at a fixed period on the [`Clock`]; it taps the robot's
//! ids for its own role.

use std::collections::{BTreeMap, BTreeSet};
use std::time::Duration;

use actix::{Actor, AsyncContext, Context, Handler, MessageResult};
use serde::Serialize;

use crate::clock::{Clock, Timestamp};
use crate::net::auth::PacketCounters;
use crate::net::game_controller::GameControllerCounters;
use crate::vocabulary::ids::{IdSet, IdUpdate, RoleId};
use crate::world::{GamePhase, WorldView};

/// The summary, as JSON.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct RobotReport {
    pub team: u8,
    pub robot: u8,
    /// Robot numbers of the teammates whose packets arrived.
    pub teammates_heard: Vec<u8>,
    /// Seconds in PLAYING.
    pub playing_seconds: f64,
    /// Seconds in PLAYING per own role (`Debug` names of [`RoleId`]; "none" without a role).
    pub role_seconds: BTreeMap<String, f64>,
    /// Seconds in PLAYING by the number of strikers on the team (own role plus the roles of the
    /// teammates not lost).
    pub striker_count_seconds: BTreeMap<u8, f64>,
    /// Body cycles the real-time thread ran, and the ones it was more than a period late.
    pub body_cycles: u64,
    pub body_overruns: u64,
    /// What happened to the team packets (received by reason, sent); None without team
    /// communication (the baseline `naive`).
    pub team_packets: Option<PacketCounters>,
    /// What happened to the GameController packets, and the return messages sent.
    pub game_controller: GameControllerCounters,
    /// Falls the robot's engine detected from its sensors, and stand-up motions it began.
    pub falls_detected: u64,
    pub stand_ups_started: u64,
    /// Its camera and vision; None without a camera.
    pub camera: Option<super::camera_reader::CameraReport>,
    /// `--camera-tap`: the frames published for calibration clients, sent, dropped (a client
    /// slower than the camera) and the clients' connections; None without the tap.
    pub camera_tap: Option<crate::net::frame_stream::FeedCounters>,
}

/// Returns the report so far.
#[derive(Debug, Clone, Copy, actix::Message)]
#[rtype(result = "RobotReport")]
pub struct GetReport;

/// The sampling actor.
pub struct ReportRecorder {
    clock: Clock,
    world: WorldView,
    period: Duration,
    ids: IdSet,
    last: Option<Timestamp>,
    report: RobotReport,
    heard: BTreeSet<u8>,
}

impl ReportRecorder {
    pub fn new(clock: Clock, world: WorldView, period: Duration, team: u8, robot: u8) -> Self {
        ReportRecorder {
            clock,
            world,
            period,
            ids: IdSet::default(),
            last: None,
            report: RobotReport { team, robot, ..RobotReport::default() },
            heard: BTreeSet::new(),
        }
    }

    fn sample(&mut self) {
        let now = self.clock.now();
        let dt = self.last.map_or(0.0, |last| now.since(last).as_secs_f64());
        self.last = Some(now);
        let model = self.world.read();
        self.heard.extend(model.teammates.keys().copied());
        if model.game.phase != GamePhase::Playing {
            return;
        }
        let own = self.ids.role;
        let mut strikers = u8::from(own == Some(RoleId::Striker));
        for teammate in model.teammates.values().filter(|t| !t.lost) {
            strikers += u8::from(teammate.ids.role == Some(RoleId::Striker));
        }
        drop(model);
        let report = &mut self.report;
        report.playing_seconds += dt;
        let name = own.map_or_else(|| "none".to_string(), |role| format!("{role:?}"));
        *report.role_seconds.entry(name).or_insert(0.0) += dt;
        *report.striker_count_seconds.entry(strikers).or_insert(0.0) += dt;
    }
}

impl Actor for ReportRecorder {
    type Context = Context<Self>;
    fn started(&mut self, ctx: &mut Context<Self>) {
        ctx.run_interval(self.period, |recorder, _| recorder.sample());
    }
}

impl Handler<IdUpdate> for ReportRecorder {
    type Result = ();
    fn handle(&mut self, update: IdUpdate, _: &mut Context<Self>) {
        self.ids.set(update.level, update.id);
    }
}

impl Handler<GetReport> for ReportRecorder {
    type Result = MessageResult<GetReport>;
    fn handle(&mut self, _: GetReport, _: &mut Context<Self>) -> Self::Result {
        self.sample();
        let mut report = self.report.clone();
        report.teammates_heard = self.heard.iter().copied().collect();
        MessageResult(report)
    }
}
