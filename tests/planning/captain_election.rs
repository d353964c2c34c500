//! The captain election (R-EXT-1) as a pure state machine, driven by a seeded network model:
//! team packets every 200 ms with jitter, loss, duplicates, reordering delays, kills and
//! restarts, partitions, penalties.
//!
//! Safety (property test over random runs): at no instant do two robots hold a lease (so two
//! captains never give orders at the same time, let alone for longer than one heartbeat); at
//! most one captain per term; a robot never takes a plan older than one it has.
//! Liveness (scripted runs): a captain is elected at the start, a new one after the captain is
//! killed, the old captain takes over again when it returns, a partition's majority side keeps
//! playing with a captain.

use std::collections::{BTreeMap, BTreeSet};
use std::time::Duration;

use csbp::actors::captain::{CaptainParams, Election, ElectionTiming, Mode};
use csbp::clock::Timestamp;
use csbp::net::packet::{CaptainData, MAX_ROBOTS};
use csbp::vocabulary::ids::RoleId;
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const STEP_MS: u64 = 10;
const SEND_MS: u64 = 200;

fn timing() -> ElectionTiming {
    ElectionTiming::from_params(&CaptainParams::defaults().expect("captain defaults"))
}

fn at(ms: u64) -> Timestamp {
    Timestamp::from_millis(ms)
}

#[derive(Debug, Clone, Copy)]
struct Net {
    loss: f64,
    duplication: f64,
    /// Probability a packet is held back by up to `reorder_ms`.
    reorder: f64,
    reorder_ms: u64,
    latency_ms: u64,
    jitter_ms: u64,
}

const CLEAN: Net = Net { loss: 0.0, duplication: 0.0, reorder: 0.0, reorder_ms: 0, latency_ms: 4, jitter_ms: 3 };

/// A scheduled fault.
#[derive(Debug, Clone, Copy)]
enum Fault {
    Kill(u8),
    /// Comes back with a fresh state (a restart).
    Revive(u8),
    /// No packets between the robots in the mask and the others.
    Partition(u32),
    Heal,
    Penalise(u8, bool),
}

struct Robot {
    election: Election,
    alive: bool,
    eligible: bool,
    send_phase_ms: u64,
    last_plan: Option<(u32, u16)>,
}

struct World {
    n: u8,
    net: Net,
    rng: ChaCha8Rng,
    robots: Vec<Robot>,
    in_flight: BTreeMap<(u64, u64), (u8, u8, CaptainData, bool)>,
    sequence: u64,
    partition: Option<u32>,
    now_ms: u64,
    /// Term → robots that were captain in it.
    captains_of_term: BTreeMap<u32, BTreeSet<u8>>,
    /// Longest time two robots held a lease at once (ms), and the instants with two.
    double_lease_ms: u64,
    violations: Vec<String>,
    leased_history: Vec<(u64, Option<u8>)>,
}

fn orders() -> [Option<RoleId>; MAX_ROBOTS] {
    let mut roles = [None; MAX_ROBOTS];
    roles[0] = Some(RoleId::Striker);
    roles[1] = Some(RoleId::Wing);
    roles
}

impl World {
    fn new(n: u8, net: Net, seed: u64) -> World {
        let team: Vec<u8> = (1..=n).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let robots = (1..=n)
            .map(|me| Robot {
                election: Election::new(me, &team, timing(), at(0)),
                alive: true,
                eligible: true,
                send_phase_ms: rng.gen_range(0..SEND_MS / STEP_MS) * STEP_MS,
                last_plan: None,
            })
            .collect();
        World {
            n,
            net,
            rng,
            robots,
            in_flight: BTreeMap::new(),
            sequence: 0,
            partition: None,
            now_ms: 0,
            captains_of_term: BTreeMap::new(),
            double_lease_ms: 0,
            violations: Vec::new(),
            leased_history: Vec::new(),
        }
    }

    fn robot(&mut self, number: u8) -> &mut Robot {
        &mut self.robots[usize::from(number - 1)]
    }

    fn apply(&mut self, fault: Fault) {
        let team: Vec<u8> = (1..=self.n).collect();
        let now = at(self.now_ms);
        match fault {
            Fault::Kill(r) => self.robot(r).alive = false,
            Fault::Revive(r) => {
                let robot = self.robot(r);
                if !robot.alive {
                    robot.alive = true;
                    robot.election = Election::new(r, &team, timing(), now);
                    robot.last_plan = None;
                }
            }
            Fault::Partition(mask) => self.partition = Some(mask),
            Fault::Heal => self.partition = None,
            Fault::Penalise(r, penalised) => self.robot(r).eligible = !penalised,
        }
    }

    fn connected(&self, a: u8, b: u8) -> bool {
        match self.partition {
            None => true,
            Some(mask) => (mask >> a & 1) == (mask >> b & 1),
        }
    }

    fn step(&mut self) {
        let now_ms = self.now_ms;
        let now = at(now_ms);
        // Deliveries due now.
        let due: Vec<(u64, u64)> = self.in_flight.range(..(now_ms + 1, 0)).map(|(k, _)| *k).collect();
        for key in due {
            if let Some((to, from, data, eligible)) = self.in_flight.remove(&key) {
                if self.robot(to).alive {
                    self.robot(to).election.hear(from, Some(data), eligible, now);
                }
            }
        }
        // Timers and plans.
        for index in 0..self.robots.len() {
            let robot = &mut self.robots[index];
            if !robot.alive {
                continue;
            }
            robot.election.set_eligible(robot.eligible);
            robot.election.update(now);
            if robot.election.due(now) {
                robot.election.issue(orders(), now);
            }
            if let Some(plan) = robot.election.plan() {
                let key = (plan.data.term, plan.data.epoch);
                if robot.last_plan.is_some_and(|old| key < old) {
                    self.violations.push(format!("{now_ms} ms: robot {} went back to plan {key:?}", index + 1));
                }
                robot.last_plan = Some(key);
            }
            let status = robot.election.status(now);
            if status.mode == Mode::Captain {
                self.captains_of_term.entry(status.term).or_default().insert(index as u8 + 1);
            }
        }
        let leased: Vec<u8> = (1..=self.n)
            .filter(|r| self.robots[usize::from(r - 1)].alive && self.robots[usize::from(r - 1)].election.leased(now))
            .collect();
        if leased.len() > 1 {
            self.double_lease_ms += STEP_MS;
            self.violations.push(format!("{now_ms} ms: robots {leased:?} hold a lease at once"));
        }
        self.leased_history.push((now_ms, leased.first().copied()));
        // Packets.
        for from in 1..=self.n {
            let robot = &self.robots[usize::from(from - 1)];
            if !robot.alive || (now_ms + robot.send_phase_ms) % SEND_MS != 0 {
                continue;
            }
            let data = robot.election.outgoing(now);
            let eligible = robot.eligible;
            for to in (1..=self.n).filter(|to| *to != from) {
                if !self.connected(from, to) || self.rng.gen_bool(self.net.loss) {
                    continue;
                }
                let copies = if self.rng.gen_bool(self.net.duplication) { 2 } else { 1 };
                for _ in 0..copies {
                    let mut delay = self.net.latency_ms + self.rng.gen_range(0..=2 * self.net.jitter_ms);
                    delay = delay.saturating_sub(self.net.jitter_ms).max(1);
                    if self.net.reorder_ms > 0 && self.rng.gen_bool(self.net.reorder) {
                        delay += self.rng.gen_range(1..=self.net.reorder_ms);
                    }
                    self.sequence += 1;
                    self.in_flight.insert((now_ms + delay, self.sequence), (to, from, data, eligible));
                }
            }
        }
        self.now_ms += STEP_MS;
    }

    fn run_until(&mut self, end_ms: u64, faults: &mut Vec<(u64, Fault)>) {
        faults.sort_by_key(|(t, _)| *t);
        while self.now_ms < end_ms {
            while let Some((t, fault)) = faults.first().copied() {
                if t > self.now_ms {
                    break;
                }
                self.apply(fault);
                faults.remove(0);
            }
            self.step();
        }
    }

    fn check_safety(&self) -> Result<(), String> {
        if let Some(first) = self.violations.first() {
            return Err(format!("{} violations, first: {first}", self.violations.len()));
        }
        for (term, captains) in &self.captains_of_term {
            if captains.len() > 1 {
                return Err(format!("term {term} had captains {captains:?}"));
            }
        }
        Ok(())
    }

    fn leaseholder(&self) -> Option<u8> {
        self.leased_history.last().and_then(|(_, r)| *r)
    }

    /// First instant at or after `from_ms` at which `robot` holds the lease.
    fn first_lease_of(&self, robot: u8, from_ms: u64) -> Option<u64> {
        self.leased_history.iter().find(|(t, r)| *t >= from_ms && *r == Some(robot)).map(|(t, _)| *t)
    }
}

#[test]
fn a_captain_is_elected_at_the_start_and_followers_take_its_plan() {
    let mut world = World::new(3, Net { loss: 0.02, ..CLEAN }, 7);
    world.run_until(3_000, &mut Vec::new());
    world.check_safety().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(world.leaseholder(), Some(1), "the lowest number is captain");
    let first = world.first_lease_of(1, 0).expect("robot 1 leased");
    println!("first captain leased after {first} ms");
    assert!(first <= 1_600, "elected within boot quiet + two packet rounds, took {first} ms");
    for robot in 2..=3u8 {
        let plan = world.robots[usize::from(robot - 1)].election.plan().expect("a plan");
        assert_eq!(plan.data.captain, 1);
        assert_eq!(plan.data.roles[0], Some(RoleId::Striker));
    }
}

#[test]
fn when_the_captain_is_killed_exactly_one_new_captain_takes_over_quickly() {
    let mut world = World::new(3, CLEAN, 11);
    world.run_until(5_000, &mut Vec::new());
    assert_eq!(world.leaseholder(), Some(1));
    world.run_until(20_000, &mut vec![(10_000, Fault::Kill(1))]);
    world.check_safety().unwrap_or_else(|e| panic!("{e}"));
    let taken_over = world.first_lease_of(2, 10_000).expect("robot 2 becomes captain");
    let gap = taken_over - 10_000;
    println!("new captain leased {gap} ms after the kill");
    assert!(gap <= 1_100, "robot 2 captain {gap} ms after the kill");
    assert_eq!(world.leaseholder(), Some(2));
    let captains: BTreeSet<u8> =
        world.leased_history.iter().filter(|(t, _)| *t >= 10_000).filter_map(|(_, r)| *r).collect();
    assert_eq!(captains, BTreeSet::from([2]), "exactly one new captain");
}

#[test]
fn the_old_captain_returning_takes_over_again_without_two_captains() {
    let mut world = World::new(3, Net { loss: 0.05, duplication: 0.02, reorder: 0.05, reorder_ms: 60, ..CLEAN }, 3);
    world.run_until(30_000, &mut vec![(5_000, Fault::Kill(1)), (12_000, Fault::Revive(1))]);
    world.check_safety().unwrap_or_else(|e| panic!("{e}"));
    let back = world.first_lease_of(1, 12_000).expect("robot 1 takes over again");
    println!("old captain back in charge {} ms after its return", back - 12_000);
    assert_eq!(world.leaseholder(), Some(1));
    assert_eq!(world.double_lease_ms, 0);
}

#[test]
fn a_partition_keeps_a_captain_on_the_majority_side_and_heals() {
    let mut world = World::new(3, Net { loss: 0.02, ..CLEAN }, 5);
    // Robot 1 alone on one side (mask bit 1) for 20 s.
    world.run_until(40_000, &mut vec![(5_000, Fault::Partition(0b0010)), (25_000, Fault::Heal)]);
    world.check_safety().unwrap_or_else(|e| panic!("{e}"));
    let during: BTreeSet<u8> =
        world.leased_history.iter().filter(|(t, _)| (7_000..25_000).contains(t)).filter_map(|(_, r)| *r).collect();
    assert_eq!(during, BTreeSet::from([2]), "the majority side's lowest number leads, the lone robot does not");
    assert_eq!(world.leaseholder(), Some(1), "after the heal the lowest number leads again");
}

#[test]
fn a_penalised_captain_hands_over_and_gets_it_back() {
    let mut world = World::new(3, CLEAN, 9);
    world.run_until(30_000, &mut vec![(5_000, Fault::Penalise(1, true)), (15_000, Fault::Penalise(1, false))]);
    world.check_safety().unwrap_or_else(|e| panic!("{e}"));
    let during: BTreeSet<u8> =
        world.leased_history.iter().filter(|(t, _)| (7_000..15_000).contains(t)).filter_map(|(_, r)| *r).collect();
    assert_eq!(during, BTreeSet::from([2]));
    assert_eq!(world.leaseholder(), Some(1));
}

#[test]
fn stale_orders_of_a_lower_term_are_dropped() {
    let team = [1, 2, 3];
    let mut follower = Election::new(3, &team, timing(), at(0));
    let plan = |term, epoch, captain| CaptainData { term, epoch, captain, roles: orders() };
    // Past the boot quiet period; robot 2 captain of term 5.
    follower.update(at(1_000));
    follower.hear(2, Some(plan(5, 3, 2)), true, at(1_000));
    follower.update(at(1_000));
    assert_eq!(follower.plan().map(|p| (p.data.term, p.data.epoch)), Some((5, 3)));
    // A late plan of the old captain (term 4), and an older epoch of term 5, change nothing.
    follower.hear(1, Some(plan(4, 99, 1)), true, at(1_010));
    follower.hear(2, Some(plan(5, 2, 2)), true, at(1_020));
    assert_eq!(follower.plan().map(|p| (p.data.term, p.data.epoch, p.data.captain)), Some((5, 3, 2)));
    // A newer epoch is taken.
    follower.hear(2, Some(plan(5, 4, 2)), true, at(1_030));
    assert_eq!(follower.plan().map(|p| p.data.epoch), Some(4));
}

fn arbitrary_faults(n: u8) -> impl Strategy<Value = Vec<(u64, Fault)>> {
    let fault = (0u64..55_000, 0u8..5, 1..=n, 0u32..(1 << (n + 1)), any::<bool>()).prop_map(
        move |(t, kind, robot, mask, flag)| {
            let fault = match kind {
                0 => Fault::Kill(robot),
                1 => Fault::Revive(robot),
                2 => Fault::Partition(mask & !1),
                3 => Fault::Heal,
                _ => Fault::Penalise(robot, flag),
            };
            (t / STEP_MS * STEP_MS, fault)
        },
    );
    prop::collection::vec(fault, 0..12)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn never_two_captains_with_a_lease_at_once(
        n in 2u8..=5,
        seed in any::<u64>(),
        loss in 0.0f64..0.6,
        duplication in 0.0f64..0.2,
        reorder in 0.0f64..0.3,
        reorder_ms in 0u64..400,
        faults in (2u8..=5).prop_flat_map(arbitrary_faults),
    ) {
        let net = Net { loss, duplication, reorder, reorder_ms, latency_ms: 4, jitter_ms: 3 };
        let mut world = World::new(n, net, seed);
        let mut faults: Vec<(u64, Fault)> = faults.into_iter().filter(|(_, f)| match f {
            Fault::Kill(r) | Fault::Revive(r) | Fault::Penalise(r, _) => *r <= n,
            _ => true,
        }).collect();
        world.run_until(60_000, &mut faults);
        prop_assert!(world.check_safety().is_ok(), "{:?}", world.check_safety());
        prop_assert_eq!(world.double_lease_ms, 0);
    }
}

/// The timing the property relies on, from the shipped defaults.
#[test]
fn the_shipped_lease_is_shorter_than_the_follower_timeout_by_more_than_a_tick() {
    let params = CaptainParams::defaults().expect("defaults");
    assert!(params.lease() + params.tick() <= params.follower_timeout());
    assert!(params.heartbeat() <= Duration::from_millis(SEND_MS));
}
