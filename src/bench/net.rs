//! `csbp bench net`: the cost of one team packet on each step of its way, its size, and the
//! loopback multicast latency between two processes.
//!
//! * encode / authenticate / verify / decode: mean µs over many repetitions of a typical packet;
//! * size: the typical packet and the largest possible one, against the SPL limit of 128 bytes;
//! * latency: this process sends a sealed packet to a multicast group on the loopback
//!   interface (TTL 0: nothing leaves the host); a second `csbp` process (this binary, started
//!   with the hidden `--echo-peer` option) opens it, re-seals it as another robot and sends it
//!   back; the round trip is timed per packet, p50/p99 over ≥ 1000 packets (one way ≈ half).
//!
//! The baseline the numbers compare to: the 200 ms between two packets at the default 5 Hz
//! and the 128-byte SPL limit.

use std::io::{BufRead, BufReader};
use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{bail, Context};

use crate::net::auth::{Authenticator, Opener, Sealer};
use crate::net::packet::frame::{self, decode_body, encode_unsigned, split};
use crate::net::packet::{BodyCm, CaptainData, FieldCm, PacketBody, PacketHeader, PoseCm, MAX_PACKET_LEN};
use crate::net::transport::multicast::{open_socket, MulticastSettings};
use crate::vocabulary::ids::{BehaviorId, IdSet, MotionId, RoleId, StrategyId};
use crate::vocabulary::robot::TeamColour;
use crate::world::percepts::GoalColour;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Round trips to time.
    #[arg(long, default_value_t = 2000)]
    pub packets: usize,
    /// Repetitions of each pipeline step.
    #[arg(long, default_value_t = 20_000)]
    pub repetitions: u32,
    /// Internal: run as the echo peer on this loopback multicast port.
    #[arg(long, hide = true)]
    pub echo_peer: Option<u16>,
}

const TEAM: u8 = 42;
const GROUP: Ipv4Addr = Ipv4Addr::new(239, 255, 38, 99);
const KEY: &[u8] = b"csbp bench net key, 32 bytes long";

fn typical_body() -> PacketBody {
    PacketBody {
        ids: IdSet {
            motion: Some(MotionId::Walk),
            behavior: Some(BehaviorId::GoBehindBall),
            role: Some(RoleId::Striker),
            strategy: Some(StrategyId::StrikerTwoWings { goalkeeper: false }),
        },
        ball: Some(FieldCm { x: 123, y: -45 }),
        ball_relative: Some(BodyCm { x: 30, y: 5 }),
        ball_age_ms: 180,
        pose: Some(PoseCm { position: FieldCm { x: 95, y: -60 }, heading_mrad: 1200 }),
        opponent_goal: GoalColour::Yellow,
        our_kick_off: Some(true),
        team_colour: TeamColour::Blue,
        fallen: false,
        sensor_fault: false,
        penalised: false,
        benched: false,
        captain: None,
    }
}

fn largest_body() -> PacketBody {
    let far = i16::MIN;
    let mut body = typical_body();
    body.ids.motion = Some(MotionId::DynamicKick(crate::vocabulary::body::Side::Right));
    body.ids.strategy = Some(StrategyId::StrikerWingSupporter { goalkeeper: true });
    body.ball = Some(FieldCm { x: far, y: far });
    body.ball_relative = Some(BodyCm { x: far, y: far });
    body.ball_age_ms = u16::MAX;
    body.pose = Some(PoseCm { position: FieldCm { x: far, y: far }, heading_mrad: far });
    body.captain =
        Some(CaptainData { term: u32::MAX, epoch: u16::MAX, captain: u8::MAX, roles: [Some(RoleId::Defender); 11] });
    body
}

/// µs of one `step`: the median over 11 batches of the batch mean (`n` runs in all), so a
/// neighbour process stealing the core for a moment does not move the number.
fn time_us(n: u32, mut step: impl FnMut()) -> f64 {
    const BATCHES: u32 = 11;
    let per_batch = (n / BATCHES).max(1);
    let mut means: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..per_batch {
                step();
            }
            start.elapsed().as_secs_f64() * 1e6 / f64::from(per_batch)
        })
        .collect();
    means.sort_by(f64::total_cmp);
    means[means.len() / 2]
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let index = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[index.min(sorted.len() - 1)]
}

fn blocking_socket(port: u16) -> anyhow::Result<std::net::UdpSocket> {
    let socket = open_socket(&MulticastSettings::loopback(GROUP, port)).context("loopback multicast socket")?;
    socket.set_nonblocking(false)?;
    socket.set_read_timeout(Some(Duration::from_secs(1)))?;
    Ok(socket)
}

/// The echo peer: robot 2, answers every packet of robot 1 with the same body, re-sealed.
fn echo_peer(port: u16) -> anyhow::Result<()> {
    let socket = blocking_socket(port)?;
    let auth = Authenticator::with_key(KEY);
    let mut opener = Opener::new(TEAM, 2, auth.clone());
    let mut sealer = Sealer::new(TEAM, 2, 0, auth);
    let destination = SocketAddr::V4(SocketAddrV4::new(GROUP, port));
    println!("ready");
    let mut buffer = [0u8; 2048];
    let mut idle = 0;
    while idle < 5 {
        match socket.recv_from(&mut buffer) {
            Ok((n, _)) => {
                idle = 0;
                if let Ok(packet) = opener.open(&buffer[..n]) {
                    let bytes = sealer.seal(&packet.body)?;
                    socket.send_to(&bytes, destination)?;
                }
            }
            Err(e) if matches!(e.kind(), std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut) => idle += 1,
            Err(e) => return Err(e.into()),
        }
    }
    Ok(())
}

struct Latency {
    round_trips_us: Vec<f64>,
    lost: usize,
}

fn free_port() -> anyhow::Result<u16> {
    Ok(std::net::UdpSocket::bind((Ipv4Addr::LOCALHOST, 0))?.local_addr()?.port())
}

fn measure_latency(packets: usize) -> anyhow::Result<Latency> {
    let port = free_port()?;
    let exe = std::env::current_exe().context("locating the csbp binary")?;
    let mut child = Command::new(exe)
        .args(["bench", "net", "--echo-peer", &port.to_string()])
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .context("starting the echo peer")?;
    let result = (|| {
        let stdout = child.stdout.take().context("echo peer stdout")?;
        let mut line = String::new();
        BufReader::new(stdout).read_line(&mut line)?;
        if line.trim() != "ready" {
            bail!("echo peer did not start: {line:?}");
        }
        let socket = blocking_socket(port)?;
        let auth = Authenticator::with_key(KEY);
        let mut sealer = Sealer::new(TEAM, 1, 0, auth.clone());
        let mut opener = Opener::new(TEAM, 1, auth);
        let destination = SocketAddr::V4(SocketAddrV4::new(GROUP, port));
        let mut body = typical_body();
        let mut round_trips_us = Vec::with_capacity(packets);
        let mut lost = 0;
        let mut buffer = [0u8; 2048];
        let warm_up = 50;
        for i in 0..packets + warm_up {
            body.ball_age_ms = (i % 60_000) as u16;
            let bytes = sealer.seal(&body)?;
            let start = Instant::now();
            socket.send_to(&bytes, destination)?;
            let answered = loop {
                match socket.recv_from(&mut buffer) {
                    Ok((n, _)) => match opener.open(&buffer[..n]) {
                        Ok(packet) if packet.body.ball_age_ms == body.ball_age_ms => break true,
                        _ => continue,
                    },
                    Err(_) => break false,
                }
            };
            let elapsed = start.elapsed().as_secs_f64() * 1e6;
            match (answered, i >= warm_up) {
                (true, true) => round_trips_us.push(elapsed),
                (false, true) => lost += 1,
                _ => {}
            }
        }
        Ok(Latency { round_trips_us, lost })
    })();
    // The peer ends by itself after 5 s of silence; do not leave it waiting.
    let _ = child.kill();
    let _ = child.wait();
    result
}

pub fn run(args: Args) -> anyhow::Result<()> {
    if let Some(port) = args.echo_peer {
        return echo_peer(port);
    }
    let auth = Authenticator::with_key(KEY);
    let body = typical_body();
    let header = PacketHeader { team: TEAM, robot: 1, sequence: 1_700_000_000_000 };
    let unsigned = encode_unsigned(&header, &body)?;
    let tag = auth.tag(&unsigned);
    let mut sealed = unsigned.clone();
    sealed.extend_from_slice(&tag);
    let largest = Sealer::new(TEAM, 11, u64::MAX, auth.clone()).seal(&largest_body())?;
    let n = args.repetitions.max(1);

    let encode_us = time_us(n, || {
        std::hint::black_box(encode_unsigned(std::hint::black_box(&header), std::hint::black_box(&body)).ok());
    });
    let authenticate_us = time_us(n, || {
        std::hint::black_box(auth.tag(std::hint::black_box(&unsigned)));
    });
    let verify_us = time_us(n, || {
        std::hint::black_box(auth.verify(std::hint::black_box(&unsigned), std::hint::black_box(&tag)));
    });
    let decode_us = time_us(n, || {
        let frame = split(std::hint::black_box(&sealed)).ok();
        std::hint::black_box(frame.map(|f| decode_body(f.body)));
    });
    let mut opener = Opener::new(TEAM, 2, auth.clone());
    let mut sealer = Sealer::new(TEAM, 1, 0, auth.clone());
    let full_pipeline_us = time_us(n, || {
        if let Ok(bytes) = sealer.seal(&body) {
            std::hint::black_box(opener.open(&bytes).ok());
        }
    });

    let latency = measure_latency(args.packets.max(1000))?;
    let mut rtt = latency.round_trips_us.clone();
    rtt.sort_by(f64::total_cmp);
    let (p50, p99) = (percentile(&rtt, 0.5), percentile(&rtt, 0.99));

    if args.json {
        let report = serde_json::json!({
            "bench": "net",
            "packet_bytes": sealed.len(),
            "packet_bytes_largest": largest.len(),
            "header_bytes": frame::HEADER_LEN,
            "tag_bytes": frame::TAG_LEN,
            "encode_us": encode_us,
            "authenticate_us": authenticate_us,
            "verify_us": verify_us,
            "decode_us": decode_us,
            "seal_and_open_us": full_pipeline_us,
            "loopback_multicast": {
                "processes": 2,
                "packets": rtt.len(),
                "lost": latency.lost,
                "round_trip_p50_us": p50,
                "round_trip_p99_us": p99,
                "one_way_p50_us": p50 / 2.0,
                "one_way_p99_us": p99 / 2.0,
            },
            "baseline": {
                "packet_limit_bytes": MAX_PACKET_LEN,
                "send_interval_us": 200_000,
                "what": "SPL team-message limit; time between two packets at the default 5 Hz",
            },
        });
        println!("{report}");
    } else {
        println!("team packet: {} bytes typical, {} largest (limit {MAX_PACKET_LEN})", sealed.len(), largest.len());
        println!(
            "encode {encode_us:.3} µs, authenticate {authenticate_us:.3} µs, verify {verify_us:.3} µs, decode {decode_us:.3} µs"
        );
        println!("seal + open {full_pipeline_us:.3} µs (baseline: 200000 µs between packets at 5 Hz)");
        println!(
            "loopback multicast between two processes, {} packets ({} lost): round trip p50 {p50:.1} µs, p99 {p99:.1} µs",
            rtt.len(),
            latency.lost
        );
    }
    Ok(())
}
