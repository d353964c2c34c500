//! Real UDP multicast on the loopback interface (TTL 0: nothing leaves the host): two robot
//! endpoints sharing one port hear each other's datagrams, and themselves.

use std::net::Ipv4Addr;
use std::time::Duration;

use actix::{Actor, Context, Handler};
use csbp::net::transport::{IncomingPacket, MulticastEndpoint, MulticastSettings, PacketSink};
use tokio::sync::mpsc;

struct Forward(mpsc::UnboundedSender<(usize, Vec<u8>)>, usize);

impl Actor for Forward {
    type Context = Context<Self>;
}

impl Handler<IncomingPacket> for Forward {
    type Result = ();
    fn handle(&mut self, packet: IncomingPacket, _: &mut Context<Self>) {
        assert!(packet.from.ip().is_loopback(), "loopback only: {}", packet.from);
        let _ = self.0.send((self.1, packet.bytes));
    }
}

#[test]
fn two_endpoints_on_one_port_hear_each_other() {
    actix_rt::System::new().block_on(async {
        // Ports derived from the process id keep parallel test runs apart; each test of this
        // file has its own range (Linux delivers every joined group's datagrams to a port).
        let port = 20_000 + (std::process::id() % 5_000) as u16;
        let settings = MulticastSettings::loopback(Ipv4Addr::new(239, 255, 38, 77), port);
        let (tx, mut rx) = mpsc::unbounded_channel();
        let a = Forward(tx.clone(), 1).start();
        let b = Forward(tx, 2).start();
        let (mut end_a, _task_a) = MulticastEndpoint::start(&settings, a.recipient()).expect("endpoint a");
        let (_end_b, _task_b) = MulticastEndpoint::start(&settings, b.recipient()).expect("endpoint b");
        end_a.send(b"hello team").expect("sends");
        let mut heard = Vec::new();
        while heard.len() < 2 {
            match tokio::time::timeout(Duration::from_secs(5), rx.recv()).await {
                Ok(Some((who, bytes))) => {
                    assert_eq!(bytes, b"hello team");
                    heard.push(who);
                }
                _ => break,
            }
        }
        heard.sort();
        assert_eq!(heard, vec![1, 2], "both sockets on the port got the datagram");
    });
}

/// Robot 2 of team 5 with its GameController link listening on `group`:`data_port` (answering
/// SPL controllers from its world model when `with_world`), and a referee socket on
/// `return_port`. The referee sends `packet(n)` for n = 1, 2, … until the first answer; returns
/// the answer's bytes and the robot's world view. Call inside an actix System.
async fn referee_and_robot(
    data_port: u16,
    return_port: u16,
    group: Ipv4Addr,
    with_world: bool,
    packet: impl Fn(u8) -> Vec<u8>,
) -> (Option<Vec<u8>>, csbp::world::WorldView, actix::Addr<csbp::net::game_controller::GameControllerLink>) {
    use csbp::clock::Clock;
    use csbp::net::game_controller::{bind_socket, GameControllerLink, GameControllerReceiver, ReceiverSettings};
    use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
    use csbp::world::percepts::GoalColour;
    use csbp::world::WorldChanged;
    use csbp::world::WorldModelHandles;
    use std::rc::Rc;

    let me = RobotIdentity { number: 2, team_number: 5, generation: Generation::Gen2009, goal_keeper: false };
    let world = WorldModelHandles::new(me);
    let view = world.view.clone();
    let notify: Rc<dyn WorldChanged> = Rc::new(|_| {});
    let receiver = GameControllerReceiver::new(ReceiverSettings {
        team: 5,
        robot: 2,
        fallback_colour: TeamColour::Blue,
        blue_first_half: GoalColour::Yellow,
        source_timeout: Duration::from_secs(2),
        confirm_packets: 2,
        resync_after_packets: 4,
    });
    let socket = bind_socket(data_port, Some((group, Ipv4Addr::LOCALHOST))).expect("binds");
    let mut link = GameControllerLink::new(receiver, world.game_state, notify, Clock::start(), 5, 2);
    if with_world {
        link = link.with_world(view.clone());
    }
    let link = link.start_udp(socket, return_port, Duration::from_millis(100)).expect("starts");

    let referee = tokio::net::UdpSocket::bind((Ipv4Addr::LOCALHOST, return_port)).await.expect("referee");
    referee.set_multicast_ttl_v4(0).expect("ttl");
    let mut buffer = [0u8; 64];
    for number in 1..=30u8 {
        referee.send_to(&packet(number), (group, data_port)).await.expect("sends");
        if let Ok(Ok((n, _))) = tokio::time::timeout(Duration::from_millis(200), referee.recv_from(&mut buffer)).await {
            return (Some(buffer[..n].to_vec()), view, link);
        }
    }
    (None, view, link)
}

#[test]
fn the_gamecontroller_link_hears_the_referee_and_answers_alive_on_the_return_port() {
    use csbp::net::game_controller::{GameControlData, ReturnKind, ReturnMessage, State};
    use csbp::world::GamePhase;

    actix_rt::System::new().block_on(async {
        let data_port = 40_000 + (std::process::id() % 10_000) as u16;
        let mut data = GameControlData::new_game(5, 6, 3);
        data.state = State::Ready;
        let packet = |number| {
            let mut data = data.clone();
            data.packet_number = number;
            data.encode().to_vec()
        };
        let (answer, view, _link) =
            referee_and_robot(data_port, data_port + 10_000, Ipv4Addr::new(239, 255, 38, 78), false, packet).await;
        let answer = answer.and_then(|bytes| ReturnMessage::parse(&bytes));
        assert_eq!(answer, Some(ReturnMessage { team: 5, player: 2, message: ReturnKind::Alive }));
        assert_eq!(view.read().game.phase, GamePhase::Ready);
    });
}

#[test]
fn an_spl_controller_gets_the_spl_return_message_version_4() {
    use csbp::net::game_controller::SplReturnMessage;
    use csbp::world::GamePhase;

    actix_rt::System::new().block_on(async {
        let data_port = 31_000 + (std::process::id() % 5_000) as u16;
        // An SPL data version 18 packet (118 bytes): PLAYING, team 5 against team 9.
        let packet = |number| {
            let mut data = vec![0u8; 118];
            data[..4].copy_from_slice(b"RGme");
            data[4] = 18;
            data[6] = number;
            data[10] = 3;
            data[12] = 1;
            data[13] = 5;
            data[18] = 5;
            data[68] = 9;
            data
        };
        let (answer, view, _link) =
            referee_and_robot(data_port, data_port + 5_000, Ipv4Addr::new(239, 255, 38, 80), true, packet).await;
        let answer = answer.expect("a return message");
        assert_eq!(answer.len(), 32, "the SPL return, not the HL one: {answer:?}");
        // Not localised, never saw the ball, standing.
        let expected =
            SplReturnMessage { player: 2, team: 5, fallen: false, pose: [0.0; 3], ball_age_s: -1.0, ball: [0.0; 2] };
        assert_eq!(SplReturnMessage::parse(&answer), Some(expected));
        assert_eq!(view.read().game.phase, GamePhase::Playing);
    });
}

/// One robot's whole network side over real loopback multicast, for `run_for`; returns the
/// robot numbers it heard and its counters.
fn robot_on_multicast(number: u8, port: u16, run_for: Duration) -> (Vec<u8>, csbp::net::auth::PacketCounters) {
    use csbp::clock::Clock;
    use csbp::net::auth::{Authenticator, Opener, Sealer};
    use csbp::net::team::{GetCounters, TeamComm, TeamCommSetup};
    use csbp::net::transport::SendPacer;
    use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
    use csbp::world::WorldChanged;
    use csbp::world::WorldModelHandles;
    use std::rc::Rc;

    actix_rt::System::new().block_on(async move {
        let identity = RobotIdentity { number, team_number: 3, generation: Generation::Gen2009, goal_keeper: false };
        let world = WorldModelHandles::new(identity);
        let view = world.view.clone();
        let settings = MulticastSettings::loopback(Ipv4Addr::new(239, 255, 38, 79), port);
        let (sink, receiver) = MulticastEndpoint::open(&settings).expect("opens");
        let auth = Authenticator::with_key(b"multicast test key, 32 bytes ok!");
        let notify: Rc<dyn WorldChanged> = Rc::new(|_| {});
        let comm = TeamComm::new(TeamCommSetup {
            identity,
            team_colour: TeamColour::Red,
            clock: Clock::start(),
            world: view.clone(),
            network: world.network,
            notify,
            sink: Box::new(sink),
            sealer: Sealer::new(3, number, 0, auth.clone()),
            opener: Opener::new(3, number, auth),
            pacer: SendPacer::new(20.0, None, 0),
            teammate_timeout: Duration::from_secs(2),
            malformed_warning_interval: Duration::from_secs(5),
        })
        .start();
        let _task = receiver.deliver_to(comm.clone().recipient()).expect("delivers");
        tokio::time::sleep(run_for).await;
        let heard: Vec<u8> = view.read().teammates.values().filter(|t| !t.lost).map(|t| t.robot).collect();
        (heard, comm.send(GetCounters).await.expect("counters"))
    })
}

#[test]
fn two_robots_hear_each_other_over_loopback_multicast() {
    let port = 26_000 + (std::process::id() % 5_000) as u16;
    let run_for = Duration::from_millis(800);
    let first = std::thread::spawn(move || robot_on_multicast(1, port, run_for));
    let second = std::thread::spawn(move || robot_on_multicast(2, port, run_for));
    let (heard_1, counters_1) = first.join().expect("robot 1");
    let (heard_2, counters_2) = second.join().expect("robot 2");
    assert_eq!(heard_1, vec![2], "robot 1 heard robot 2");
    assert_eq!(heard_2, vec![1], "robot 2 heard robot 1");
    for counters in [counters_1, counters_2] {
        assert!(counters.sent >= 5 && counters.accepted >= 3, "{counters:?}");
        assert!(counters.own >= 3, "its own packets came back through the loop: {counters:?}");
        assert_eq!(counters.forged + counters.malformed + counters.replayed + counters.duplicated, 0);
    }
}
