//! The simulated team network: a loss rate p drops about p of the packets; partitions and
//! powered-off robots get nothing; the same seed gives the same deliveries.

use csbp::clock::Timestamp;
use csbp::sim::config::SimConfig;
use csbp::sim::network::{Partition, SimNetwork};

fn network(overrides: &str, seed: u64) -> SimNetwork {
    let config = SimConfig::with_overrides(overrides).unwrap_or_else(|e| panic!("{e}"));
    SimNetwork::new(&config.sim_network, seed)
}

#[test]
fn a_loss_rate_p_drops_about_p_of_the_packets() {
    for p in [0.1, 0.3, 0.6] {
        let mut net = network(&format!("[sim_network]\nloss = {p}\nduplication = 0.0\n"), 11);
        let sender = net.join(5, 1);
        net.join(5, 2);
        net.join(5, 3);
        net.join(7, 1); // the other team hears nothing
        let mut delivered = 0;
        for i in 0..5000u64 {
            net.send(sender, &[1, 2, 3], Timestamp::from_millis(i * 10));
            delivered += net.due(Timestamp::from_millis(i * 10 + 1000)).len();
        }
        delivered += net.due(Timestamp::from_millis(10_000_000)).len();
        let dropped = 1.0 - delivered as f64 / 10_000.0;
        assert!((dropped - p).abs() < 0.03, "loss {p}: dropped {dropped}");
        assert_eq!(net.stats().addressed, 10_000);
    }
}

#[test]
fn partitions_block_and_latency_delays() {
    let mut net =
        network("[sim_network]\nloss = 0.0\nduplication = 0.0\nreorder = 0.0\nlatency_s = 0.01\njitter_s = 0.0\n", 1);
    let a = net.join(5, 1);
    net.join(5, 2);
    net.join(5, 3);
    net.add_partition(Partition { team: None, left: vec![1], right: vec![3], until: Timestamp::from_millis(500) });
    net.send(a, b"hello", Timestamp::from_millis(100));
    assert!(net.due(Timestamp::from_millis(105)).is_empty(), "10 ms latency");
    let got = net.due(Timestamp::from_millis(111));
    assert_eq!(got.len(), 1, "robot 3 is cut off, robot 2 gets it");
    assert_eq!(&got[0].bytes[..], b"hello");
    net.send(a, b"again", Timestamp::from_millis(600));
    assert_eq!(net.due(Timestamp::from_millis(700)).len(), 2, "partition over");
}

#[test]
fn oversize_packets_are_counted() {
    let mut net = network("", 1);
    let a = net.join(5, 1);
    net.join(5, 2);
    net.send(a, &[0u8; 129], Timestamp::ZERO);
    net.send(a, &[0u8; 128], Timestamp::ZERO);
    assert_eq!(net.stats().oversize, 1);
}
