//! A world without planning: six bodies (3 v 3) walking with fixed commands, with perception
//! and the network running (each robot sends a team-packet-sized datagram at the configured
//! rate). For tests and the `sim-world` benchmark.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::attachment::SharedRecorder;
use super::body::SimBodyPort;
use super::config::SimConfig;
use super::engine_body::EngineBody;
use super::transport::SimPacketSink;
use super::world::{default_start_pose, TeamInfo, World};
use crate::clock::Clock;
use crate::log::EventLog;
use crate::vocabulary::body::{BodyCommand, BodyPort, WalkRequest};
use crate::vocabulary::robot::{Generation, RobotIdentity, TeamColour};

/// A headless world and the handles that drive its robots.
pub struct Headless {
    pub world: World,
    pub ports: Vec<SimBodyPort>,
    pub sinks: Vec<SimPacketSink>,
    pub recorders: Vec<SharedRecorder>,
    /// Ticks between two packets of one robot.
    packet_every: u64,
    /// Bytes of a packet (the size of a real team packet).
    packet_bytes: usize,
}

impl Headless {
    /// Three robots a team of `generation`, each walking a different circle, with recorders
    /// attached (counting only). Needs no tokio runtime: the clock is only read by packet sinks,
    /// which [`Headless::run_for`] bypasses (it stamps packets with the world's time).
    pub fn walking(config: SimConfig, seed: u64, generation: Generation, clock: Clock) -> Result<Headless, String> {
        let home = TeamInfo { number: 5, colour: TeamColour::Blue };
        let away = TeamInfo { number: 7, colour: TeamColour::Red };
        let packet_every = (f64::from(config.physics.body_cycle_hz) / 5.0).round().max(1.0) as u64;
        let mut world = World::new(config, seed, home, away, clock, EventLog::hash_only(), &[])?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (mut ports, mut sinks, mut recorders) = (Vec::new(), Vec::new(), Vec::new());
        for (team, info) in [home, away].into_iter().enumerate() {
            for number in 1..=3u8 {
                let identity = RobotIdentity { number, team_number: info.number, generation, goal_keeper: number == 3 };
                let hardware = EngineBody::shipped(generation)?;
                let start = default_start_pose(number, false);
                let mut handles = world.add_robot(team, identity, Box::new(hardware), start);
                let recorder = SharedRecorder::default();
                recorder.0.borrow_mut().counts_only = true;
                world.attach(handles.index, Box::new(recorder.clone()));
                handles.body_port.command(BodyCommand::Walk(WalkRequest {
                    forward: rng.gen_range(0.05..0.15),
                    sideways: 0.0,
                    rotation: rng.gen_range(-0.3..0.3),
                    inertia: 0.3,
                }));
                handles.body_port.command(BodyCommand::Head { pan: 0.0, tilt: 0.3 });
                ports.push(handles.body_port);
                sinks.push(handles.packet_sink);
                recorders.push(recorder);
            }
        }
        Ok(Headless { world, ports, sinks, recorders, packet_every, packet_bytes: 96 })
    }

    /// Runs `seconds` of match time: ticks, plus each robot's packets.
    pub fn run_for(&mut self, seconds: f64) {
        let ticks = (seconds * 1000.0 / self.world.tick_ms() as f64).round() as u64;
        let packet = vec![0x5a; self.packet_bytes];
        for _ in 0..ticks {
            let tick = self.world.ticks;
            let now = crate::clock::Timestamp::from_millis(self.world.now_ms());
            for (index, sink) in self.sinks.iter().enumerate() {
                if (tick + index as u64) % self.packet_every == 0 {
                    sink.network.borrow_mut().send(sink.endpoint, &packet, now);
                }
            }
            self.world.run_ticks(1);
        }
    }
}
