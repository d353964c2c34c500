//! The wire format of frames: compact little-endian binary, about 21 bytes per robot, instead
//! of the whole world as JSON every tick. Scenario names are interned: a frame carries a name's
//! text only the first time it appears, later frames its 16-bit index; a page that connects
//! late first gets the whole name table. The page's decoder (`static/viewer.js`) mirrors
//! [`FrameDecoder`].
//!
//! Frame message (kind 1), version 3: kind u8, version u8, time_ms u32, phase u8, flags u8
//! (1 first half, 2 ball on field, 4 one robot's view), speed u8 (0 paused, 1 real time,
//! 2 faster) + factor u16, seconds_remaining i16, ball x/y i16 mm, [view: team u8, robot u8];
//! new names: count u8, each index u16, length u8, UTF-8; teams: count u8, each team u8,
//! attacks u8 (0 yellow, 1 blue), score u8, strategy name u16, captain robot u8 (0 none),
//! term u16; robots: count u8, each team u8, id u8, x/y i16 mm, heading i16 (1e-4 rad), flags
//! u8 (1 fallen, 2 benched, 4 penalised, 8 stopped, 16 dead, 32 has ball belief, 64 lost,
//! 128 sensor fault), more flags u8 (1 has pose belief), role/behavior/motion/strategy names
//! u16, pan i16 (1e-4 rad), fov u8 (degrees), range u8 (decimetres), [belief x/y i16 mm],
//! [pose belief: x/y i16 mm, heading i16 (1e-4 rad), ellipse major/minor u16 mm, axis i16
//! (1e-4 rad), heading sigma u16 (1e-4 rad), certainty u8 (0 localised, 1 uncertain,
//! 2 ambiguous, 3 lost)]; packets: count u8, each team u8, from u8, receivers u16 (bit n-1:
//! robot n; 0 = every teammate); alarms: count u8, each team u8, robot u8, text name u16. Name
//! index 0 means "none". Name table message (kind 2): kind u8, count u16, then each name as
//! index u16, length u8, UTF-8.
//!
//! Version 2 (before the pose belief and the sensor fault): flags' 128 unused, no second flags
//! byte; 1 byte less per robot and 15 less per localised robot.
//! Version 1 (before the robot view and delivered packets): fov u16 (1e-4 rad), range u16 mm,
//! packets with one receiver byte, no view; 2 bytes more per robot, 1 less per packet.
//!
//! One file on purpose: the frame layout, the name interning and the encoder must change together
//! with the page's decoder, field by field (the bytes' primitives and unit conversions are in
//! `wire_bytes.rs`).

use std::collections::BTreeMap;

use super::command::SimSpeed;
use super::frame::{Alarm, BeliefFrame, CameraView, Captain, Frame, PacketLine, RobotState, ViewOf};
use super::labels;
use super::wire_bytes::{
    angle_code, colour_code, metres, millimetres, phase_code, phase_from, put_i16, put_name, put_u16, put_u32,
    unit_byte, unsigned_millimetres, Reader,
};
use crate::sim::field::AbsolutePose;
use crate::world::percepts::GoalColour;
use crate::world::{GamePhase, PoseCertainty};

pub const KIND_FRAME: u8 = 1;
pub const KIND_NAMES: u8 = 2;
pub const VERSION: u8 = 3;

/// Encodes frames, remembering which names the pages already know.
#[derive(Debug, Default)]
pub struct FrameEncoder {
    index: BTreeMap<String, u16>,
    names: Vec<String>,
}

impl FrameEncoder {
    pub fn new() -> Self {
        Self::default()
    }

    /// The whole name table (for a page that connects now).
    pub fn name_table(&self) -> Vec<u8> {
        let mut out = vec![KIND_NAMES];
        put_u16(&mut out, self.names.len() as u16);
        for (i, name) in self.names.iter().enumerate() {
            put_name(&mut out, i as u16 + 1, name);
        }
        out
    }

    fn intern(&mut self, name: Option<String>, fresh: &mut Vec<(u16, String)>) -> u16 {
        let Some(name) = name else { return 0 };
        if let Some(&i) = self.index.get(&name) {
            return i;
        }
        if self.names.len() >= usize::from(u16::MAX - 1) {
            return 0;
        }
        self.names.push(name.clone());
        let i = self.names.len() as u16;
        self.index.insert(name.clone(), i);
        fresh.push((i, name));
        i
    }

    /// Encodes one frame.
    pub fn encode(&mut self, frame: &Frame) -> Vec<u8> {
        let mut fresh = Vec::new();
        let mut body = Vec::with_capacity(32 + 26 * frame.robots.len());
        let teams: Vec<&_> = frame.teams.iter().take(255).collect();
        body.push(teams.len() as u8);
        for team in teams {
            body.extend([team.team, colour_code(team.attacks), team.score]);
            let strategy = self.intern(team.strategy.map(labels::strategy), &mut fresh);
            put_u16(&mut body, strategy);
            let (robot, term) = team.captain.map_or((0, 0), |c| (c.robot, c.term.min(u32::from(u16::MAX)) as u16));
            body.push(robot);
            put_u16(&mut body, term);
        }
        let robots: Vec<&_> = frame.robots.iter().take(255).collect();
        body.push(robots.len() as u8);
        for robot in robots {
            body.extend([robot.team, robot.id]);
            put_i16(&mut body, millimetres(robot.pose.position.x));
            put_i16(&mut body, millimetres(robot.pose.position.y));
            put_i16(&mut body, angle_code(crate::world::geometry::normalize_angle(robot.pose.heading)));
            let s = robot.state;
            let flags = u8::from(s.fallen)
                | u8::from(s.benched) << 1
                | u8::from(s.penalised) << 2
                | u8::from(s.stopped) << 3
                | u8::from(s.dead) << 4
                | u8::from(robot.ball_belief.is_some()) << 5
                | u8::from(s.lost) << 6
                | u8::from(s.sensor_fault) << 7;
            body.push(flags);
            body.push(u8::from(robot.pose_belief.is_some()));
            let ids = robot.ids;
            for name in [
                ids.role.map(labels::role),
                ids.behavior.map(labels::behavior),
                ids.motion.map(labels::motion),
                ids.strategy.map(labels::strategy),
            ] {
                let i = self.intern(name, &mut fresh);
                put_u16(&mut body, i);
            }
            put_i16(&mut body, angle_code(crate::world::geometry::normalize_angle(robot.camera.pan)));
            body.push(unit_byte(robot.camera.fov.to_degrees()));
            body.push(unit_byte(robot.camera.range * 10.0));
            if let Some(belief) = robot.ball_belief {
                put_i16(&mut body, millimetres(belief.x));
                put_i16(&mut body, millimetres(belief.y));
            }
            if let Some(belief) = robot.pose_belief {
                put_pose_belief(&mut body, &belief);
            }
        }
        let packets: Vec<&_> = frame.packets.iter().take(255).collect();
        body.push(packets.len() as u8);
        for p in packets {
            body.extend([p.team, p.from]);
            put_u16(&mut body, p.receivers);
        }
        let alarms: Vec<&_> = frame.alarms.iter().take(255).collect();
        body.push(alarms.len() as u8);
        for alarm in alarms {
            body.extend([alarm.team, alarm.robot]);
            let i = self.intern(Some(alarm.text.clone()), &mut fresh);
            put_u16(&mut body, i);
        }

        let mut out = Vec::with_capacity(24 + body.len());
        out.extend([KIND_FRAME, VERSION]);
        put_u32(&mut out, frame.time_ms.min(u64::from(u32::MAX)) as u32);
        out.push(phase_code(frame.phase));
        out.push(
            u8::from(frame.first_half) | u8::from(frame.ball.is_some()) << 1 | u8::from(frame.view.is_some()) << 2,
        );
        let (speed, factor) = match frame.speed {
            SimSpeed::Paused => (0, 0),
            SimSpeed::RealTime => (1, 1),
            SimSpeed::Faster(n) => (2, n),
        };
        out.push(speed);
        put_u16(&mut out, factor);
        put_i16(&mut out, frame.seconds_remaining.clamp(i32::from(i16::MIN), i32::from(i16::MAX)) as i16);
        let ball = frame.ball.unwrap_or_default();
        put_i16(&mut out, millimetres(ball.x));
        put_i16(&mut out, millimetres(ball.y));
        if let Some(view) = frame.view {
            out.extend([view.team, view.robot]);
        }
        let fresh: Vec<_> = fresh.into_iter().take(255).collect();
        out.push(fresh.len() as u8);
        for (i, name) in &fresh {
            put_name(&mut out, *i, name);
        }
        out.extend(body);
        out
    }
}

/// A frame as the page sees it: names instead of typed ids, positions in millimetre steps.
#[derive(Debug, Clone, PartialEq)]
pub struct WireFrame {
    pub time_ms: u64,
    pub phase: GamePhase,
    pub first_half: bool,
    pub seconds_remaining: i32,
    pub speed: SimSpeed,
    pub ball: Option<(f64, f64)>,
    pub teams: Vec<WireTeam>,
    pub robots: Vec<WireRobot>,
    pub packets: Vec<PacketLine>,
    pub alarms: Vec<Alarm>,
    pub view: Option<ViewOf>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct WireTeam {
    pub team: u8,
    pub attacks: GoalColour,
    pub score: u8,
    pub strategy: Option<String>,
    pub captain: Option<Captain>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct WireRobot {
    pub team: u8,
    pub id: u8,
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    pub state: RobotState,
    pub role: Option<String>,
    pub behavior: Option<String>,
    pub motion: Option<String>,
    pub strategy: Option<String>,
    pub camera: CameraView,
    pub ball_belief: Option<(f64, f64)>,
    pub pose_belief: Option<BeliefFrame>,
}

/// What was wrong with a message: what was being read and at which byte.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("viewer frame: {what} at byte {at}")]
pub struct FrameError {
    pub what: String,
    pub at: usize,
}

/// Decodes messages (the Rust twin of the page's decoder; used by tests and tools).
#[derive(Debug, Default)]
pub struct FrameDecoder {
    names: BTreeMap<u16, String>,
}

impl FrameDecoder {
    pub fn new() -> Self {
        Self::default()
    }

    /// Decodes one message: `Some(frame)` for a frame, `None` for a name table.
    pub fn decode(&mut self, bytes: &[u8]) -> Result<Option<WireFrame>, FrameError> {
        let mut r = Reader { bytes, at: 0 };
        match r.u8("message kind")? {
            KIND_NAMES => {
                let count = r.u16("name count")?;
                for _ in 0..count {
                    self.read_name(&mut r)?;
                }
                r.end()?;
                Ok(None)
            }
            KIND_FRAME => self.frame(&mut r).map(Some),
            other => Err(FrameError { what: format!("unknown message kind {other}"), at: 0 }),
        }
    }

    fn read_name(&mut self, r: &mut Reader) -> Result<(), FrameError> {
        let index = r.u16("name index")?;
        let len = r.u8("name length")?;
        let at = r.at;
        let text = std::str::from_utf8(r.take(usize::from(len), "name text")?)
            .map_err(|_| FrameError { what: "name is not UTF-8".into(), at })?;
        self.names.insert(index, text.to_string());
        Ok(())
    }

    fn name(&self, r: &mut Reader, what: &str) -> Result<Option<String>, FrameError> {
        let at = r.at;
        match r.u16(what)? {
            0 => Ok(None),
            i => self
                .names
                .get(&i)
                .cloned()
                .map(Some)
                .ok_or_else(|| FrameError { what: format!("{what}: unknown name index {i}"), at }),
        }
    }

    fn frame(&mut self, r: &mut Reader) -> Result<WireFrame, FrameError> {
        let version = r.u8("version")?;
        if version != VERSION {
            return Err(FrameError { what: format!("version {version}, expected {VERSION}"), at: 1 });
        }
        let time_ms = u64::from(r.u32("time")?);
        let at = r.at;
        let phase = phase_from(r.u8("phase")?).ok_or_else(|| FrameError { what: "bad phase".into(), at })?;
        let flags = r.u8("flags")?;
        let at = r.at;
        let speed = match (r.u8("speed")?, r.u16("speed factor")?) {
            (0, _) => SimSpeed::Paused,
            (1, _) => SimSpeed::RealTime,
            (2, n) => SimSpeed::Faster(n),
            (other, _) => return Err(FrameError { what: format!("bad speed kind {other}"), at }),
        };
        let seconds_remaining = i32::from(r.i16("game clock")?);
        let ball = (metres(r.i16("ball x")?), metres(r.i16("ball y")?));
        let view =
            if flags & 4 != 0 { Some(ViewOf { team: r.u8("view team")?, robot: r.u8("view robot")? }) } else { None };
        for _ in 0..r.u8("new name count")? {
            self.read_name(r)?;
        }
        let mut teams = Vec::new();
        for _ in 0..r.u8("team count")? {
            let (team, attacks, score) = (r.u8("team")?, r.u8("attacks")?, r.u8("score")?);
            let strategy = self.name(r, "team strategy")?;
            let (robot, term) = (r.u8("captain")?, r.u16("term")?);
            let attacks = if attacks == 0 { GoalColour::Yellow } else { GoalColour::Blue };
            let captain = (robot != 0).then_some(Captain { robot, term: u32::from(term) });
            teams.push(WireTeam { team, attacks, score, strategy, captain });
        }
        let mut robots = Vec::new();
        for _ in 0..r.u8("robot count")? {
            let (team, id) = (r.u8("robot team")?, r.u8("robot id")?);
            let (x, y) = (metres(r.i16("robot x")?), metres(r.i16("robot y")?));
            let heading = f64::from(r.i16("heading")?) * 1e-4;
            let f = r.u8("robot flags")?;
            let more = r.u8("robot flags (second byte)")?;
            let state = RobotState {
                fallen: f & 1 != 0,
                benched: f & 2 != 0,
                penalised: f & 4 != 0,
                stopped: f & 8 != 0,
                dead: f & 16 != 0,
                lost: f & 64 != 0,
                sensor_fault: f & 128 != 0,
            };
            let role = self.name(r, "role")?;
            let behavior = self.name(r, "behavior")?;
            let motion = self.name(r, "motion")?;
            let strategy = self.name(r, "strategy")?;
            let camera = CameraView {
                pan: f64::from(r.i16("pan")?) * 1e-4,
                fov: f64::from(r.u8("fov")?).to_radians(),
                range: f64::from(r.u8("range")?) * 0.1,
            };
            let ball_belief =
                if f & 32 != 0 { Some((metres(r.i16("belief x")?), metres(r.i16("belief y")?))) } else { None };
            let pose_belief = if more & 1 != 0 { Some(read_pose_belief(r)?) } else { None };
            robots.push(WireRobot {
                team,
                id,
                x,
                y,
                heading,
                state,
                role,
                behavior,
                motion,
                strategy,
                camera,
                ball_belief,
                pose_belief,
            });
        }
        let mut packets = Vec::new();
        for _ in 0..r.u8("packet count")? {
            let (team, from, receivers) = (r.u8("packet team")?, r.u8("packet from")?, r.u16("packet receivers")?);
            packets.push(PacketLine { team, from, receivers });
        }
        let mut alarms = Vec::new();
        for _ in 0..r.u8("alarm count")? {
            let (team, robot) = (r.u8("alarm team")?, r.u8("alarm robot")?);
            let text = self.name(r, "alarm text")?.unwrap_or_default();
            alarms.push(Alarm { team, robot, text });
        }
        r.end()?;
        Ok(WireFrame {
            time_ms,
            phase,
            first_half: flags & 1 != 0,
            seconds_remaining,
            speed,
            ball: (flags & 2 != 0).then_some(ball),
            teams,
            robots,
            packets,
            alarms,
            view,
        })
    }
}

fn put_pose_belief(out: &mut Vec<u8>, belief: &BeliefFrame) {
    put_i16(out, millimetres(belief.pose.position.x));
    put_i16(out, millimetres(belief.pose.position.y));
    put_i16(out, angle_code(crate::world::geometry::normalize_angle(belief.pose.heading)));
    put_u16(out, unsigned_millimetres(belief.major));
    put_u16(out, unsigned_millimetres(belief.minor));
    put_i16(out, angle_code(crate::world::geometry::normalize_angle(belief.axis)));
    put_u16(out, (belief.heading_sigma * 1e4).round().clamp(0.0, f64::from(u16::MAX)) as u16);
    out.push(match belief.certainty {
        PoseCertainty::Localised => 0,
        PoseCertainty::Uncertain => 1,
        PoseCertainty::Ambiguous => 2,
        PoseCertainty::Lost => 3,
    });
}

fn read_pose_belief(r: &mut Reader) -> Result<BeliefFrame, FrameError> {
    let (x, y) = (metres(r.i16("pose belief x")?), metres(r.i16("pose belief y")?));
    let heading = f64::from(r.i16("pose belief heading")?) * 1e-4;
    let major = f64::from(r.u16("pose belief major axis")?) * 1e-3;
    let minor = f64::from(r.u16("pose belief minor axis")?) * 1e-3;
    let axis = f64::from(r.i16("pose belief axis")?) * 1e-4;
    let heading_sigma = f64::from(r.u16("pose belief heading sigma")?) * 1e-4;
    let at = r.at;
    let certainty = match r.u8("pose belief certainty")? {
        0 => PoseCertainty::Localised,
        1 => PoseCertainty::Uncertain,
        2 => PoseCertainty::Ambiguous,
        3 => PoseCertainty::Lost,
        other => return Err(FrameError { what: format!("bad pose certainty {other}"), at }),
    };
    Ok(BeliefFrame { pose: AbsolutePose::new(x, y, heading), major, minor, axis, heading_sigma, certainty })
}
