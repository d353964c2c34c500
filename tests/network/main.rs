//! Team communication: packets, authentication, the network actors, real loopback multicast,
//! the GameController and teammate queries (one test binary; each module is a former
//! `tests/<name>.rs`).
// Tests may unwrap: a failed unwrap is a failed test, with its location.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod net_actors;
mod net_auth;
mod net_gamecontroller;
mod net_multicast;
mod net_packet;
mod net_queries;
