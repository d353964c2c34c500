//! The simulated team network: every team packet goes through here, with latency, jitter,
//! loss, duplication, reordering and partitions, all drawn from one seeded RNG. Packets are the
//! same bytes the UDP transport carries; a packet reaches every other robot of the sender's team
//! (multicast), each copy impaired on its own.

use std::cmp::Reverse;
use std::collections::BinaryHeap;
use std::rc::Rc;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::config::SimNetworkConfig;
use crate::clock::Timestamp;

/// A robot's place on the network.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct EndpointId(pub usize);

/// Counters of the network, for metrics and the invariants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct NetworkStats {
    /// Packets handed to the network by senders.
    pub sent: u64,
    /// Copies addressed to receivers (one per teammate per packet).
    pub addressed: u64,
    pub delivered: u64,
    pub lost: u64,
    pub duplicated: u64,
    pub reordered: u64,
    /// Copies dropped by a partition or because the receiver was powered off.
    pub blocked: u64,
    /// Packets longer than `max_packet_bytes`.
    pub oversize: u64,
}

/// A partition: no packets between the two sets of robot numbers (of one team, or all teams).
#[derive(Debug, Clone, PartialEq)]
pub struct Partition {
    pub team: Option<u8>,
    pub left: Vec<u8>,
    pub right: Vec<u8>,
    pub until: Timestamp,
}

impl Partition {
    fn separates(&self, team: u8, a: u8, b: u8) -> bool {
        self.team.map_or(true, |t| t == team)
            && ((self.left.contains(&a) && self.right.contains(&b))
                || (self.left.contains(&b) && self.right.contains(&a)))
    }
}

#[derive(Debug, Clone)]
struct Endpoint {
    team: u8,
    number: u8,
    powered: bool,
}

#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
struct InFlight {
    deliver_at_us: u64,
    sequence: u64,
    to: EndpointId,
    from: EndpointId,
    bytes: Rc<[u8]>,
}

/// A packet arriving at a robot.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Delivery {
    pub to: EndpointId,
    pub from: EndpointId,
    pub at: Timestamp,
    pub bytes: Rc<[u8]>,
}

/// The in-process network.
pub struct SimNetwork {
    config: SimNetworkConfig,
    loss: f64,
    rng: ChaCha8Rng,
    endpoints: Vec<Endpoint>,
    in_flight: BinaryHeap<Reverse<InFlight>>,
    partitions: Vec<Partition>,
    sequence: u64,
    stats: NetworkStats,
    /// Length of the largest packet sent.
    largest: usize,
    /// Deliveries noted for a viewer as (team, sender, receiver) numbers, once asked for
    /// ([`SimNetwork::note_deliveries`]); at most [`MAX_NOTED`] wait to be taken.
    noted: Option<Vec<(u8, u8, u8)>>,
}

/// How many noted deliveries wait at most (older ones are kept, newer dropped).
pub const MAX_NOTED: usize = 4096;

impl SimNetwork {
    pub fn new(config: &SimNetworkConfig, seed: u64) -> SimNetwork {
        SimNetwork {
            config: config.clone(),
            loss: config.loss,
            rng: ChaCha8Rng::seed_from_u64(seed),
            endpoints: Vec::new(),
            in_flight: BinaryHeap::new(),
            partitions: Vec::new(),
            sequence: 0,
            stats: NetworkStats::default(),
            largest: 0,
            noted: None,
        }
    }

    /// From now on, note every delivery (the live viewer draws them); it changes nothing else.
    pub fn note_deliveries(&mut self) {
        self.noted.get_or_insert_with(Vec::new);
    }

    /// The deliveries noted since the last call, as (team, sender, receiver) numbers.
    pub fn take_noted(&mut self) -> Vec<(u8, u8, u8)> {
        self.noted.as_mut().map(std::mem::take).unwrap_or_default()
    }

    /// Adds a robot (team number, robot number) to the network.
    pub fn join(&mut self, team: u8, number: u8) -> EndpointId {
        self.endpoints.push(Endpoint { team, number, powered: true });
        EndpointId(self.endpoints.len() - 1)
    }

    /// A powered-off robot neither sends nor receives.
    pub fn set_powered(&mut self, endpoint: EndpointId, powered: bool) {
        if let Some(e) = self.endpoints.get_mut(endpoint.0) {
            e.powered = powered;
        }
    }

    pub fn set_loss(&mut self, loss: f64) {
        self.loss = loss.clamp(0.0, 1.0);
    }

    pub fn add_partition(&mut self, partition: Partition) {
        self.partitions.push(partition);
    }

    pub fn stats(&self) -> NetworkStats {
        self.stats
    }

    pub fn largest_packet(&self) -> usize {
        self.largest
    }

    pub fn max_packet_bytes(&self) -> usize {
        self.config.max_packet_bytes
    }

    /// A robot sends a team packet at `now`: one impaired copy to each teammate.
    pub fn send(&mut self, from: EndpointId, bytes: &[u8], now: Timestamp) {
        let Some(sender) = self.endpoints.get(from.0).cloned() else { return };
        if !sender.powered {
            return;
        }
        self.stats.sent += 1;
        self.largest = self.largest.max(bytes.len());
        if bytes.len() > self.config.max_packet_bytes {
            self.stats.oversize += 1;
        }
        self.partitions.retain(|p| p.until > now);
        let shared: Rc<[u8]> = Rc::from(bytes);
        let now_us = now.0.as_micros() as u64;
        for index in 0..self.endpoints.len() {
            let receiver = &self.endpoints[index];
            if index == from.0 || receiver.team != sender.team {
                continue;
            }
            self.stats.addressed += 1;
            let (team, a, b) = (sender.team, sender.number, receiver.number);
            if self.partitions.iter().any(|p| p.separates(team, a, b)) {
                self.stats.blocked += 1;
                continue;
            }
            // Draw every random number of a copy in a fixed order, whatever the outcome.
            let lost = self.rng.gen::<f64>() < self.loss;
            let duplicate = self.rng.gen::<f64>() < self.config.duplication;
            let reorder = self.rng.gen::<f64>() < self.config.reorder;
            let delay = self.delay(reorder);
            let duplicate_delay = self.delay(false);
            if lost {
                self.stats.lost += 1;
                continue;
            }
            if reorder {
                self.stats.reordered += 1;
            }
            self.push(now_us + delay, EndpointId(index), from, shared.clone());
            if duplicate {
                self.stats.duplicated += 1;
                self.push(now_us + duplicate_delay, EndpointId(index), from, shared.clone());
            }
        }
    }

    fn delay(&mut self, reorder: bool) -> u64 {
        let jitter = self.config.jitter_s * (2.0 * self.rng.gen::<f64>() - 1.0);
        let extra = if reorder { self.config.reorder_delay_s } else { 0.0 };
        ((self.config.latency_s + jitter + extra).max(0.0) * 1e6) as u64
    }

    fn push(&mut self, deliver_at_us: u64, to: EndpointId, from: EndpointId, bytes: Rc<[u8]>) {
        self.sequence += 1;
        self.in_flight.push(Reverse(InFlight { deliver_at_us, sequence: self.sequence, to, from, bytes }));
    }

    /// The copies due by `now`, in arrival order.
    pub fn due(&mut self, now: Timestamp) -> Vec<Delivery> {
        let now_us = now.0.as_micros() as u64;
        let mut out = Vec::new();
        while self.in_flight.peek().is_some_and(|Reverse(p)| p.deliver_at_us <= now_us) {
            let Some(Reverse(packet)) = self.in_flight.pop() else { break };
            if !self.endpoints.get(packet.to.0).is_some_and(|e| e.powered) {
                self.stats.blocked += 1;
                continue;
            }
            self.stats.delivered += 1;
            if let (Some(noted), Some(from), Some(to)) =
                (self.noted.as_mut(), self.endpoints.get(packet.from.0), self.endpoints.get(packet.to.0))
            {
                if noted.len() < MAX_NOTED {
                    noted.push((from.team, from.number, to.number));
                }
            }
            out.push(Delivery {
                to: packet.to,
                from: packet.from,
                at: Timestamp::from_millis(packet.deliver_at_us / 1000),
                bytes: packet.bytes,
            });
        }
        out
    }

    /// When the next copy arrives (µs of match time), if any is in flight.
    pub fn next_arrival_us(&self) -> Option<u64> {
        self.in_flight.peek().map(|Reverse(p)| p.deliver_at_us)
    }
}
