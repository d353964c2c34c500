//! Game knowledge: where the rules and the robot's own body say it must be. The GameController
//! state and the body sensors are watched for the moments that move a robot without its walk:
//!
//! | moment | reset |
//! |---|---|
//! | first INITIAL of the match (after the first GameController packet: the goal colours) | the team's placement, and the own half's touch lines facing in |
//! | entering SET | a share of the particles on the kick-off position (placed by hand) |
//! | a penalty ends | the two re-entry points on the touch lines at `penalty_return_x`, facing in |
//! | a fall | the particles spread where they are |
//! | put down after a pick-up (both feet unloaded for `lifted_s`, not lying) | all over the field |
//!
//! The second half's INITIAL resets nothing: the robots stay where they are, and the filter's
//! map frame is fixed by the colours (the published team frame turns with the goal attacked).

use super::config::{ConfiguredPose, GameParams};
use super::filter::{Hypothesis, MonteCarloFilter};
use super::map::TeamSide;
use crate::clock::Timestamp;
use crate::vocabulary::body::BodyEvent;
use crate::world::{BodySensors, FieldPosition, GamePhase, GameState, Pose};

/// The places the robot's own configuration gives it (team frame).
#[derive(Debug, Clone, PartialEq)]
pub struct GamePlaces {
    /// Where the team places it before the match.
    pub placement: Pose,
    /// Its kick-off position when the own team kicks off, and when the other team does.
    pub kick_off_ours: FieldPosition,
    pub kick_off_theirs: FieldPosition,
}

impl GamePlaces {
    /// Entry `number − 1` of each table (the last entry beyond it); the goalkeeper's own place.
    pub fn for_robot(
        params: &GameParams,
        number: u8,
        goal_keeper: Option<FieldPosition>,
        kick_off_ours: &[FieldPosition],
        kick_off_theirs: &[FieldPosition],
    ) -> GamePlaces {
        let pick = |table: &[FieldPosition]| {
            let index = (number.max(1) as usize - 1).min(table.len().saturating_sub(1));
            table.get(index).copied().unwrap_or_default()
        };
        let pose = |p: &ConfiguredPose| Pose::new(p.x, p.y, p.heading);
        let index = (number.max(1) as usize - 1).min(params.initial_poses.len().saturating_sub(1));
        let placement = match goal_keeper {
            Some(_) => pose(&params.keeper_initial_pose),
            None => params.initial_poses.get(index).map(pose).unwrap_or_default(),
        };
        GamePlaces {
            placement,
            kick_off_ours: goal_keeper.unwrap_or_else(|| pick(kick_off_ours)),
            kick_off_theirs: goal_keeper.unwrap_or_else(|| pick(kick_off_theirs)),
        }
    }
}

/// What the watcher remembers between calls.
#[derive(Debug, Clone, Default)]
pub struct GameWatch {
    phase: Option<GamePhase>,
    placed: bool,
    penalised: bool,
    down: bool,
    unloaded_since: Option<Timestamp>,
    lifted: bool,
    /// Resets by cause, for the record.
    pub placements: u64,
    pub kick_offs: u64,
    pub penalty_returns: u64,
    pub falls: u64,
    pub pick_ups: u64,
}

impl GameWatch {
    /// Applies what the game state says (called with every frame, before the update).
    pub fn game(&mut self, game: &GameState, places: &GamePlaces, params: &GameParams, filter: &mut MonteCarloFilter) {
        // Nothing is known of the goal colours before the first GameController packet.
        if game.updated_at == Timestamp::ZERO {
            return;
        }
        let side = TeamSide { opponent_goal: game.opponent_goal };
        let entered = self.phase != Some(game.phase);
        self.phase = Some(game.phase);
        if !self.placed && game.first_half && game.phase == GamePhase::Initial {
            self.placed = true;
            self.placements += 1;
            let half_width = filter.params().map.half_width;
            let x = places.placement.position.x.min(0.0);
            let touch = |sign: f64| Pose::new(x, sign * half_width, -sign * std::f64::consts::FRAC_PI_2);
            let side_share = (1.0 - params.placement_share) / 2.0;
            let hypotheses = [
                Hypothesis { pose: side.pose_to_map(places.placement), share: params.placement_share },
                Hypothesis { pose: side.pose_to_map(touch(1.0)), share: side_share },
                Hypothesis { pose: side.pose_to_map(touch(-1.0)), share: side_share },
            ];
            filter.reset_to(&hypotheses, params.placement_position_sigma, params.placement_heading_sigma);
        } else if game.phase != GamePhase::Initial {
            // Joined after the start: the placement is past.
            self.placed = true;
        }
        if entered && game.phase == GamePhase::Set && !game.penalised {
            self.kick_offs += 1;
            let spot = if game.our_kick_off == Some(true) { places.kick_off_ours } else { places.kick_off_theirs };
            let pose = side.pose_to_map(Pose { position: spot, heading: 0.0 });
            filter.inject(pose, params.kick_off_share, params.placement_position_sigma, params.placement_heading_sigma);
        }
        if self.penalised && !game.penalised {
            self.penalty_returns += 1;
            let half_width = filter.params().map.half_width;
            let at =
                |sign: f64| Pose::new(params.penalty_return_x, sign * half_width, -sign * std::f64::consts::FRAC_PI_2);
            let hypotheses = [
                Hypothesis { pose: side.pose_to_map(at(1.0)), share: 0.5 },
                Hypothesis { pose: side.pose_to_map(at(-1.0)), share: 0.5 },
            ];
            filter.reset_to(&hypotheses, params.placement_position_sigma, params.placement_heading_sigma);
        }
        self.penalised = game.penalised;
    }

    /// Applies what the body sensors say (every body cycle).
    pub fn sensors(
        &mut self,
        sensors: &BodySensors,
        now: Timestamp,
        params: &GameParams,
        filter: &mut MonteCarloFilter,
    ) {
        if sensors.fallen {
            self.fell(params, filter);
        } else {
            self.down = false;
        }
        let unloaded = !sensors.fallen && sensors.foot_pressure.iter().all(|&p| p < params.lifted_pressure_n);
        match (unloaded, self.unloaded_since) {
            (true, None) => self.unloaded_since = Some(now),
            (true, Some(since)) if now.since(since).as_secs_f64() >= params.lifted_s => self.lifted = true,
            (false, _) => {
                self.unloaded_since = None;
                if self.lifted {
                    self.lifted = false;
                    self.pick_ups += 1;
                    filter.scatter();
                }
            }
            _ => {}
        }
    }

    /// A body event: a fall detected by the real-time loop.
    pub fn body_event(&mut self, event: BodyEvent, params: &GameParams, filter: &mut MonteCarloFilter) {
        if let BodyEvent::Fallen(_) = event {
            self.fell(params, filter);
        }
    }

    fn fell(&mut self, params: &GameParams, filter: &mut MonteCarloFilter) {
        if !self.down {
            self.down = true;
            self.falls += 1;
            filter.spread(params.fall_position_sigma, params.fall_heading_sigma);
        }
    }
}
