//! The team-communication actor, the teammate proxies and the GameController link, on
//! tokio's paused clock (virtual time) in an actix System.

use std::cell::RefCell;
use std::net::SocketAddr;
use std::rc::Rc;
use std::time::Duration;

use actix::Actor;
use csbp::clock::Clock;
use csbp::net::auth::{Authenticator, Opener, Sealer};
use csbp::net::game_controller::{
    GameControlData, GameControllerLink, GameControllerReceiver, GetGameControllerCounters, ReceiverSettings, State,
};
use csbp::net::packet::PacketBody;
use csbp::net::team::{AllReports, GetCounters, TeamComm, TeamCommSetup, WhoHasBehavior, WhoHasRole};
use csbp::net::transport::{IncomingPacket, PacketSink, SendPacer};
use csbp::vocabulary::ids::{BehaviorId, IdSet, IdUpdate, Level, RoleId, ScenarioId};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::percepts::GoalColour;
use csbp::world::WorldChange;
use csbp::world::WorldChanged;
use csbp::world::{GamePhase, WorldModelHandles, WorldView};

const TEAM: u8 = 7;
const KEY: &[u8] = b"a team key of thirty-two bytes!!";

fn paused_system() -> actix::SystemRunner {
    actix_rt::System::with_tokio_rt(|| {
        tokio::runtime::Builder::new_current_thread().enable_all().start_paused(true).build().expect("runtime")
    })
}

fn identity(number: u8) -> RobotIdentity {
    RobotIdentity { number, team_number: TEAM, generation: Generation::Gen2009, goal_keeper: false }
}

/// Collects what the actor sends.
struct Collect(Rc<RefCell<Vec<Vec<u8>>>>);

impl PacketSink for Collect {
    fn send(&mut self, bytes: &[u8]) -> std::io::Result<()> {
        self.0.borrow_mut().push(bytes.to_vec());
        Ok(())
    }
}

struct Fixture {
    comm: actix::Addr<TeamComm>,
    view: WorldView,
    sent: Rc<RefCell<Vec<Vec<u8>>>>,
    changes: Rc<RefCell<Vec<WorldChange>>>,
}

fn team_comm(pacer: SendPacer) -> Fixture {
    let clock = Clock::start();
    let world = WorldModelHandles::new(identity(1));
    let view = world.view.clone();
    let sent = Rc::new(RefCell::new(Vec::new()));
    let changes = Rc::new(RefCell::new(Vec::new()));
    let recorded = changes.clone();
    let notify: Rc<dyn WorldChanged> = Rc::new(move |change| recorded.borrow_mut().push(change));
    let auth = Authenticator::with_key(KEY);
    let comm = TeamComm::new(TeamCommSetup {
        identity: identity(1),
        team_colour: TeamColour::Blue,
        clock,
        world: view.clone(),
        network: world.network,
        notify,
        sink: Box::new(Collect(sent.clone())),
        sealer: Sealer::new(TEAM, 1, 0, auth.clone()),
        opener: Opener::new(TEAM, 1, auth),
        pacer,
        teammate_timeout: Duration::from_secs(2),
        malformed_warning_interval: Duration::from_secs(5),
    })
    .start();
    Fixture { comm, view, sent, changes }
}

fn from(robot: u8) -> SocketAddr {
    SocketAddr::from(([127, 0, 0, robot], 10038))
}

fn striker_body() -> PacketBody {
    let mut body = PacketBody::empty(TeamColour::Blue, GoalColour::Yellow);
    body.ids = IdSet { behavior: Some(BehaviorId::GoToBall), role: Some(RoleId::Striker), ..IdSet::default() };
    body
}

async fn settle() {
    tokio::time::sleep(Duration::from_millis(1)).await;
}

#[test]
fn a_teammate_goes_lost_after_the_timeout_and_comes_back_with_its_next_packet() {
    paused_system().block_on(async {
        let f = team_comm(SendPacer::new(5.0, None, 0));
        let mut mate = Sealer::new(TEAM, 2, 0, Authenticator::with_key(KEY));
        let start = tokio::time::Instant::now();
        f.comm.send(IncomingPacket { bytes: mate.seal(&striker_body()).expect("seals"), from: from(2) }).await.ok();
        settle().await;
        let alive = |f: &Fixture| f.view.read().teammates.get(&2).map(|t| !t.lost);
        assert_eq!(alive(&f), Some(true), "heard");
        assert_eq!(f.view.read().teammates[&2].ids.role, Some(RoleId::Striker));
        assert_eq!(f.comm.send(WhoHasRole(RoleId::Striker)).await.ok().flatten(), Some(2));

        // Heard again at 1.5 s: alive until 3.5 s.
        tokio::time::sleep_until(start + Duration::from_millis(1500)).await;
        f.comm.send(IncomingPacket { bytes: mate.seal(&striker_body()).expect("seals"), from: from(2) }).await.ok();
        tokio::time::sleep_until(start + Duration::from_millis(3400)).await;
        assert_eq!(alive(&f), Some(true), "1.9 s of silence is not yet lost");
        tokio::time::sleep_until(start + Duration::from_millis(3600)).await;
        assert_eq!(alive(&f), Some(false), "2.1 s of silence: lost");
        assert_eq!(f.comm.send(WhoHasRole(RoleId::Striker)).await.ok().flatten(), None, "left out of decisions");
        assert_eq!(f.comm.send(WhoHasBehavior(BehaviorId::GoToBall)).await.ok().flatten(), None);

        f.comm.send(IncomingPacket { bytes: mate.seal(&striker_body()).expect("seals"), from: from(2) }).await.ok();
        settle().await;
        assert_eq!(alive(&f), Some(true), "back with its next valid packet");
        assert_eq!(f.comm.send(WhoHasRole(RoleId::Striker)).await.ok().flatten(), Some(2));
        let teammate_changes = f.changes.borrow().iter().filter(|c| **c == WorldChange::Teammates).count();
        assert_eq!(teammate_changes, 4, "heard, heard, lost, back");
        let reports = f.comm.send(AllReports).await.expect("reports");
        assert_eq!(reports.len(), 1);
        assert_eq!(reports[0].packet.header.robot, 2);
    });
}

#[test]
fn invalid_packets_never_reach_a_proxy() {
    paused_system().block_on(async {
        let f = team_comm(SendPacer::new(5.0, None, 0));
        let mut stranger = Sealer::new(TEAM, 3, 0, Authenticator::with_key(b"a key that is not the team key!!"));
        let mut other_team = Sealer::new(TEAM + 1, 3, 0, Authenticator::with_key(KEY));
        let mut mate = Sealer::new(TEAM, 2, 0, Authenticator::with_key(KEY));
        let valid = mate.seal(&striker_body()).expect("seals");
        for bytes in [
            stranger.seal(&striker_body()).expect("seals"),
            other_team.seal(&striker_body()).expect("seals"),
            vec![1, 2, 3],
            valid.clone(),
            valid,
        ] {
            f.comm.do_send(IncomingPacket { bytes, from: from(9) });
        }
        settle().await;
        let counters = f.comm.send(GetCounters).await.expect("counters");
        assert_eq!((counters.accepted, counters.forged, counters.other_team), (1, 1, 1));
        assert_eq!((counters.malformed, counters.duplicated), (1, 1));
        assert_eq!(f.view.read().teammates.keys().copied().collect::<Vec<_>>(), vec![2]);
    });
}

#[test]
fn the_robot_sends_its_ids_at_the_send_rate() {
    paused_system().block_on(async {
        let f = team_comm(SendPacer::new(5.0, None, 0));
        let start = tokio::time::Instant::now();
        f.comm.do_send(IdUpdate { level: Level::Role, id: Some(ScenarioId::Role(RoleId::Wing)) });
        f.comm.do_send(IdUpdate { level: Level::Behavior, id: Some(ScenarioId::Behavior(BehaviorId::SupportLeft)) });
        tokio::time::sleep_until(start + Duration::from_millis(1050)).await;
        let sent = f.sent.borrow().clone();
        assert_eq!(sent.len(), 5, "5 Hz for one second");
        let mut teammate = Opener::new(TEAM, 2, Authenticator::with_key(KEY));
        for (sequence, bytes) in sent.iter().enumerate() {
            let packet = teammate.open(bytes).expect("a teammate accepts it");
            assert_eq!((packet.header.robot, packet.header.sequence), (1, sequence as u64));
            assert_eq!(packet.body.ids.role, Some(RoleId::Wing));
            assert_eq!(packet.body.ids.behavior, Some(BehaviorId::SupportLeft));
        }
        // Our own packets heard back through the multicast loop are dropped.
        f.comm.do_send(IncomingPacket { bytes: sent[0].clone(), from: from(1) });
        settle().await;
        assert_eq!(f.comm.send(GetCounters).await.expect("counters").own, 1);
        assert!(f.view.read().teammates.is_empty());
        // The robot counts itself in the team queries.
        assert_eq!(f.comm.send(WhoHasRole(RoleId::Wing)).await.ok().flatten(), Some(1));
    });
}

#[test]
fn a_message_budget_slows_and_then_stops_sending() {
    paused_system().block_on(async {
        let f = team_comm(SendPacer::new(5.0, Some(6), 3));
        let start = tokio::time::Instant::now();
        // 6, 5, 4, 3 left: every 0.2 s (sent at 0.2 .. 0.8 s); 2 left: 0.3 s (1.1 s);
        // 1 left: 0.6 s (1.7 s); then none.
        for (ms, count) in [(1050, 4), (1150, 5), (1650, 5), (1750, 6)] {
            tokio::time::sleep_until(start + Duration::from_millis(ms)).await;
            assert_eq!(f.sent.borrow().len(), count, "at {ms} ms");
        }
        tokio::time::sleep_until(start + Duration::from_secs(60)).await;
        assert_eq!(f.sent.borrow().len(), 6, "budget spent: nothing more is sent");
        assert_eq!(f.comm.send(GetCounters).await.expect("counters").sent, 6);
    });
}

#[test]
fn the_gamecontroller_link_writes_the_game_state_and_tells_the_levels() {
    paused_system().block_on(async {
        let clock = Clock::start();
        let world = WorldModelHandles::new(identity(2));
        let view = world.view.clone();
        let changes = Rc::new(RefCell::new(Vec::new()));
        let recorded = changes.clone();
        let notify: Rc<dyn WorldChanged> = Rc::new(move |change| recorded.borrow_mut().push(change));
        let settings = ReceiverSettings {
            team: TEAM,
            robot: 2,
            fallback_colour: TeamColour::Blue,
            blue_first_half: GoalColour::Yellow,
            source_timeout: Duration::from_secs(2),
            confirm_packets: 2,
            resync_after_packets: 4,
        };
        let link =
            GameControllerLink::new(GameControllerReceiver::new(settings), world.game_state, notify, clock, TEAM, 2)
                .start();
        let referee = SocketAddr::from(([127, 0, 0, 1], 3838));
        let mut data = GameControlData::new_game(3, TEAM, 3);
        for (number, state) in [(1u8, State::Initial), (2, State::Ready), (3, State::Ready), (4, State::Set)] {
            data.packet_number = number;
            data.state = state;
            link.do_send(IncomingPacket { bytes: data.encode(), from: referee });
            settle().await;
        }
        let game = view.read().game;
        assert_eq!(game.phase, GamePhase::Set);
        assert_eq!(game.our_kick_off, Some(false), "team 3 kicks off");
        assert_eq!(game.opponent_goal, GoalColour::Blue, "we are red: we attack blue in the first half");
        assert!(!game.may_walk(), "SET: stand still");
        let game_changes = changes.borrow().iter().filter(|c| **c == WorldChange::Game).count();
        assert_eq!(game_changes, 3, "INITIAL, READY, SET; the repeated READY changes nothing");
        let counters = link.send(GetGameControllerCounters).await.expect("counters");
        assert_eq!(counters.applied, 4);
    });
}
