//! Followers take the captain's plan while it is fresh, else the distributed strategy (R-EXT-1):
//! the pure decision, and three `Captain` actors on the paused clock talking through an
//! in-memory team network that sends each robot's latest captain data every 200 ms (as
//! `TeamComm` does).

use std::cell::{Cell, RefCell};
use std::rc::Rc;
use std::time::Duration;

use actix::{Actor, Addr};
use csbp::actors::captain::{
    Captain, CaptainParams, CaptainPlan, CaptainSetup, Decision, Formation, GetCaptainStatus, Mode, Observe, PlanHandle,
};
use csbp::clock::{Clock, Timestamp};
use csbp::net::packet::{CaptainData, MAX_ROBOTS};
use csbp::vocabulary::ids::{IdSet, RoleId};
use csbp::vocabulary::robot::{Generation, RobotIdentity};
use csbp::world::{FieldPosition, Pose, TeammateState, WorldModelHandles};

fn plan_for(roles: &[(u8, RoleId)], received_ms: u64) -> CaptainPlan {
    let mut all = [None; MAX_ROBOTS];
    for (robot, role) in roles {
        all[usize::from(robot - 1)] = Some(*role);
    }
    CaptainPlan { term: 3, epoch: 7, captain: 1, roles: all, received_at: Timestamp::from_millis(received_ms) }
}

#[test]
fn a_fresh_plan_decides_a_stale_or_silent_one_falls_back() {
    let freshness = Duration::from_millis(1500);
    let plan = plan_for(&[(1, RoleId::Striker), (2, RoleId::Wing)], 1_000);
    let decide = |plan: Option<&CaptainPlan>, me, now| {
        csbp::actors::captain::plan::decide(plan, me, Timestamp::from_millis(now), freshness)
    };
    assert_eq!(decide(Some(&plan), 2, 2_000), Decision::Captain(RoleId::Wing));
    assert_eq!(decide(Some(&plan), 2, 2_499), Decision::Captain(RoleId::Wing));
    assert_eq!(decide(Some(&plan), 2, 2_500), Decision::Distributed, "stale");
    assert_eq!(decide(Some(&plan), 3, 2_000), Decision::Distributed, "no order for robot 3");
    assert_eq!(decide(None, 2, 2_000), Decision::Distributed);
    let handle = PlanHandle::new(freshness);
    handle.set(Some(plan));
    assert_eq!(handle.role_or(1, Timestamp::from_millis(1_200), || RoleId::Wing), RoleId::Striker);
    assert_eq!(handle.role_or(1, Timestamp::from_millis(9_000), || RoleId::Wing), RoleId::Wing);
}

struct Node {
    number: u8,
    captain: Addr<Captain>,
    plan: PlanHandle,
    alive: Rc<Cell<bool>>,
}

fn identity(number: u8) -> RobotIdentity {
    RobotIdentity { number, team_number: 1, generation: Generation::Gen2009, goal_keeper: false }
}

/// Robot `number`'s world: itself at `position(number)`, its teammates where they stand, the
/// ball at (1, 0) seen by everybody.
fn world_of(number: u8, clock: Clock) -> WorldModelHandles {
    let position = |n: u8| FieldPosition { x: -0.5 * f64::from(n), y: 0.0 };
    let ball = FieldPosition { x: 1.0, y: 0.0 };
    let world = WorldModelHandles::new(identity(number));
    let pose = Pose { position: position(number), heading: 0.0 };
    let percepts = csbp::world::Percepts {
        localisation: Some(pose),
        frame_time: clock.now(),
        ball: Some(csbp::world::Sighting { image: Default::default(), body: pose.to_body(ball) }),
        ..Default::default()
    };
    world.perception.frame(percepts, 0.1);
    for mate in (1..=3).filter(|n| *n != number) {
        world.network.teammate(TeammateState {
            robot: mate,
            ids: IdSet::default(),
            pose: Some(Pose { position: position(mate), heading: 0.0 }),
            ball: Some(ball),
            ball_age_ms: 100,
            fallen: false,
            sensor_fault: false,
            penalised: false,
            benched: false,
            heard_at: clock.now(),
            lost: false,
        });
    }
    world
}

/// Three captain actors and a network between them; `alive` cuts a robot off both ways.
fn team(clock: Clock, worlds: &mut Vec<WorldModelHandles>) -> Vec<Node> {
    let params = CaptainParams::defaults().expect("captain defaults");
    let latest: Vec<Rc<RefCell<Option<CaptainData>>>> = (0..3).map(|_| Rc::new(RefCell::new(None))).collect();
    let nodes: Vec<Node> = (1..=3u8)
        .map(|number| {
            let world = world_of(number, clock);
            let store = latest[usize::from(number - 1)].clone();
            let plan = PlanHandle::new(params.plan_freshness());
            let captain = Captain::new(CaptainSetup {
                identity: identity(number),
                team: vec![1, 2, 3],
                keeper: None,
                goalkeeper_subtree: false,
                formation: Formation::StrikerWingSupporter,
                params: params.clone(),
                clock,
                world: world.view.clone(),
                outgoing: Box::new(move |data| *store.borrow_mut() = Some(data)),
                reports: None,
                plan: plan.clone(),
                log: None,
            })
            .start();
            worlds.push(world);
            Node { number, captain, plan, alive: Rc::new(Cell::new(true)) }
        })
        .collect();
    // The team network: every 200 ms (phases 0, 70, 140 ms) each robot sends its latest data.
    for (index, node) in nodes.iter().enumerate() {
        let data = latest[index].clone();
        let me_alive = node.alive.clone();
        let receivers: Vec<(Addr<Captain>, Rc<Cell<bool>>)> =
            nodes.iter().filter(|n| n.number != node.number).map(|n| (n.captain.clone(), n.alive.clone())).collect();
        let from = node.number;
        actix::spawn(async move {
            tokio::time::sleep(Duration::from_millis(70 * index as u64)).await;
            loop {
                tokio::time::sleep(Duration::from_millis(200)).await;
                if !me_alive.get() {
                    continue;
                }
                let sent = *data.borrow();
                for (to, alive) in &receivers {
                    if alive.get() {
                        to.do_send(Observe { from, data: sent, penalised: false, heard_at: clock.now() });
                    }
                }
            }
        });
    }
    nodes
}

async fn issuing(node: &Node) -> bool {
    node.captain.send(GetCaptainStatus).await.map(|s| s.issuing).unwrap_or(false)
}

#[test]
fn captain_actors_elect_plan_fail_over_and_followers_fall_back_without_a_captain() {
    let system = csbp::actor_system::paused_system();
    system.block_on(async {
        let clock = Clock::start();
        let mut worlds = Vec::new();
        let nodes = team(clock, &mut worlds);
        tokio::time::sleep(Duration::from_secs(3)).await;
        // Robot 1 is captain; robot 1 is nearest the ball (x = -0.5), so it is the striker.
        let status = nodes[0].captain.send(GetCaptainStatus).await.expect("status");
        assert_eq!((status.mode, status.issuing), (Mode::Captain, true));
        let now = clock.now();
        let roles: Vec<Decision> = nodes.iter().map(|n| n.plan.decide(n.number, now)).collect();
        assert_eq!(
            roles,
            vec![
                Decision::Captain(RoleId::Striker),
                Decision::Captain(RoleId::Wing),
                Decision::Captain(RoleId::Supporter)
            ]
        );
        for node in &nodes[1..] {
            assert_eq!(node.captain.send(GetCaptainStatus).await.expect("status").captain, Some(1));
        }

        // The captain dies.
        let killed_at = clock.now();
        nodes[0].alive.set(false);
        // The team communication marks it lost in the others' world models.
        for world in &worlds[1..] {
            let mut gone = world.view.read().teammates[&1].clone();
            gone.lost = true;
            world.network.teammate(gone);
        }
        let mut took_over = None;
        for _ in 0..60 {
            tokio::time::sleep(Duration::from_millis(20)).await;
            if issuing(&nodes[1]).await {
                took_over = Some(clock.now().since(killed_at));
                break;
            }
        }
        let took_over = took_over.expect("robot 2 takes over");
        println!("robot 2 captain {} ms after the kill", took_over.as_millis());
        assert!(took_over <= Duration::from_millis(1_100), "{took_over:?}");
        assert!(!issuing(&nodes[2]).await, "exactly one new captain");
        tokio::time::sleep(Duration::from_millis(600)).await;
        let plan = nodes[2].plan.latest().expect("robot 3 has a plan");
        assert_eq!(plan.captain, 2);
        assert_eq!(nodes[2].plan.decide(3, clock.now()), Decision::Captain(RoleId::Wing));

        // Robot 3 cut off as well: no majority, no plan; after the freshness it decides alone.
        nodes[2].alive.set(false);
        let lease = CaptainParams::defaults().expect("captain defaults").lease();
        tokio::time::sleep(lease + Duration::from_millis(100)).await;
        assert!(!issuing(&nodes[1]).await, "a lone robot holds no lease");
        tokio::time::sleep(Duration::from_secs(2)).await;
        assert_eq!(nodes[2].plan.decide(3, clock.now()), Decision::Distributed);
        assert_eq!(nodes[1].plan.decide(2, clock.now()), Decision::Distributed);
        drop(worlds);
    });
}
