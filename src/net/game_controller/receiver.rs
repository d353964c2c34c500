//! Turns GameController packets into the [`GameState`] of one robot, robust against what the
//! field network does to them.
//!
//! Each packet, in order:
//!
//! | check | outcome |
//! |---|---|
//! | parses (HL v12 or SPL v18) | else `malformed` |
//! | our team plays in it | else `not_our_game` |
//! | from the current controller, or the current one silent > `source_timeout_s` | else `other_controller` (ignored) |
//! | packetNumber newer than the last (mod 256, within 127) | equal: `duplicate`; older: `stale` (after `resync_after_packets` in a row the numbering restarts) |
//! | it does not revert the last change (phase back to the one before, a score going down, back to the first half) | else held until `confirm_packets` consecutive packets agree (`held`) |
//! | — | applied |
//!
//! So a stale repetition of the old state after a goal or the switch to PLAYING is never acted
//! on because of one packet (protocol README §1).

use std::net::{IpAddr, SocketAddr};
use std::time::Duration;

use serde::{Deserialize, Serialize};

use super::view::{parse_any, League};
use crate::clock::Timestamp;
use crate::net::config::GameControllerConfig;
use crate::vocabulary::robot::TeamColour;
use crate::world::percepts::GoalColour;
use crate::world::{GamePhase, GameState};

/// Counts of GameController packets by what happened to them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct GameControllerCounters {
    pub applied: u64,
    pub malformed: u64,
    pub not_our_game: u64,
    pub other_controller: u64,
    pub duplicate: u64,
    pub stale: u64,
    pub held: u64,
    pub resynced: u64,
    pub controller_changes: u64,
    /// Return messages sent to the controller (counted by the UDP [`super::link`]).
    pub returns_sent: u64,
}

/// What one packet did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GcOutcome {
    /// Applied; `changed`: something other than the clock changed (tell the levels).
    Applied { state: GameState, changed: bool },
    /// Dropped or held (see the counters).
    Ignored,
}

#[derive(Debug, Clone, Copy)]
struct Source {
    ip: IpAddr,
    heard_at: Timestamp,
    league: League,
}

/// Settings of a [`GameControllerReceiver`].
#[derive(Debug, Clone, Copy)]
pub struct ReceiverSettings {
    pub team: u8,
    pub robot: u8,
    pub fallback_colour: TeamColour,
    pub blue_first_half: GoalColour,
    pub source_timeout: Duration,
    pub confirm_packets: u32,
    pub resync_after_packets: u32,
}

impl ReceiverSettings {
    pub fn new(team: u8, robot: u8, colour: TeamColour, config: &GameControllerConfig) -> Self {
        ReceiverSettings {
            team,
            robot,
            fallback_colour: colour,
            blue_first_half: config.blue_first_half_opponent_goal.into(),
            source_timeout: Duration::from_secs_f64(config.source_timeout_s),
            confirm_packets: config.confirm_packets,
            resync_after_packets: config.resync_after_packets,
        }
    }
}

/// The game-state side of one robot (plain struct; the UDP actor wraps it).
#[derive(Debug, Clone)]
pub struct GameControllerReceiver {
    settings: ReceiverSettings,
    source: Option<Source>,
    last_number: Option<u8>,
    older_in_a_row: u32,
    applied: Option<GameState>,
    /// The phase before the applied one (a return to it is a revert).
    previous_phase: Option<GamePhase>,
    pending: Option<(GameState, u32)>,
    counters: GameControllerCounters,
}

/// The part of a game state that matters for decisions (not the clock).
fn same_game(a: &GameState, b: &GameState) -> bool {
    (a.phase, a.first_half, a.our_kick_off, a.penalised, a.our_score, a.their_score, a.opponent_goal)
        == (b.phase, b.first_half, b.our_kick_off, b.penalised, b.our_score, b.their_score, b.opponent_goal)
}

impl GameControllerReceiver {
    pub fn new(settings: ReceiverSettings) -> Self {
        GameControllerReceiver {
            settings,
            source: None,
            last_number: None,
            older_in_a_row: 0,
            applied: None,
            previous_phase: None,
            pending: None,
            counters: GameControllerCounters::default(),
        }
    }

    pub fn counters(&self) -> &GameControllerCounters {
        &self.counters
    }

    /// The last applied state.
    pub fn state(&self) -> Option<GameState> {
        self.applied
    }

    /// The address of the controller followed now (return messages go there).
    pub fn controller(&self) -> Option<IpAddr> {
        self.source.map(|s| s.ip)
    }

    /// The league of the controller followed now (which return message it expects).
    pub fn league(&self) -> Option<League> {
        self.source.map(|s| s.league)
    }

    /// Handles one datagram from `from` that arrived at `now`.
    pub fn receive(&mut self, bytes: &[u8], from: SocketAddr, now: Timestamp) -> GcOutcome {
        let s = self.settings;
        let view = match parse_any(bytes) {
            Ok(view) => view,
            Err(error) => {
                self.counters.malformed += 1;
                tracing::debug!(%from, %error, "GameController packet dropped");
                return GcOutcome::Ignored;
            }
        };
        let Some(candidate) = view.game_state(s.team, s.robot, s.fallback_colour, s.blue_first_half, now) else {
            self.counters.not_our_game += 1;
            return GcOutcome::Ignored;
        };
        // One controller at a time.
        match self.source {
            Some(source) if source.ip != from.ip() && now.since(source.heard_at) < s.source_timeout => {
                self.counters.other_controller += 1;
                return GcOutcome::Ignored;
            }
            Some(source) if source.ip != from.ip() => {
                tracing::info!(old = %source.ip, new = %from.ip(), "following another GameController");
                self.counters.controller_changes += 1;
                self.last_number = None;
            }
            Some(source) if now.since(source.heard_at) >= s.source_timeout => self.last_number = None,
            _ => {}
        }
        self.source = Some(Source { ip: from.ip(), heard_at: now, league: League::of_packet(bytes) });
        // Packet numbers: only newer packets count.
        if let Some(last) = self.last_number {
            match view.packet_number.wrapping_sub(last) {
                0 => {
                    self.counters.duplicate += 1;
                    return GcOutcome::Ignored;
                }
                1..=127 => self.older_in_a_row = 0,
                _ => {
                    self.older_in_a_row += 1;
                    if self.older_in_a_row < s.resync_after_packets {
                        self.counters.stale += 1;
                        return GcOutcome::Ignored;
                    }
                    self.counters.resynced += 1;
                    self.older_in_a_row = 0;
                }
            }
        }
        self.last_number = Some(view.packet_number);
        self.consider(candidate)
    }

    /// Applies a fresh packet's state unless it reverts the last change unconfirmed.
    fn consider(&mut self, candidate: GameState) -> GcOutcome {
        if let Some(current) = self.applied {
            let reverts = (candidate.phase != current.phase && Some(candidate.phase) == self.previous_phase)
                || candidate.our_score < current.our_score
                || candidate.their_score < current.their_score
                || (candidate.first_half && !current.first_half);
            if reverts {
                let agreeing = match self.pending {
                    Some((pending, count)) if same_game(&pending, &candidate) => count + 1,
                    _ => 1,
                };
                if agreeing < self.settings.confirm_packets {
                    self.pending = Some((candidate, agreeing));
                    self.counters.held += 1;
                    return GcOutcome::Ignored;
                }
            }
        }
        self.pending = None;
        let changed = self.applied.as_ref().map_or(true, |current| !same_game(current, &candidate));
        if let Some(current) = self.applied {
            if current.phase != candidate.phase {
                self.previous_phase = Some(current.phase);
            }
        }
        self.applied = Some(candidate);
        self.counters.applied += 1;
        GcOutcome::Applied { state: candidate, changed }
    }
}
