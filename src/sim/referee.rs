//! The simulated referee: GameController states INITIAL, READY, SET, PLAYING, FINISHED; kick-off,
//! goals, two halves with a break and a side change, the ball out of the field placed back, a
//! robot that left the field penalised for a while.
//!
//! Kick-off (RoboCup KidSize rules): after the whistle to PLAYING the defending team must stay
//! outside the centre circle until the kick-off team has touched the ball or
//! `referee.kick_off_free_s` have passed; a defender inside the circle before that is penalised like a
//! robot that left the field (taken off, `robot_out_penalty_s`, penalty ILLEGAL_DEFENSE in the
//! packet). While the rule holds the packets carry the seconds left of it as `secondary_time`.
//!
//! The ball is live only while PLAYING: at the end of a half the referee takes it off the field
//! (it is being replaced through the break, INITIAL and READY, and put on the centre spot at
//! SET); a ball that leaves the field in READY or SET is taken off or put back on the spot.
//!
//! It only decides; the world carries out its [`RefereeAction`]s and sends its
//! [`RefereeState`] to the robots as GameController packets (see `sim::game_controller`).

use std::collections::BTreeMap;

use super::config::{FieldConfig, RefereeConfig};
use super::field::{AbsolutePosition, Exit, TeamEnd};
use crate::net::game_controller::codes::penalty;
use crate::vocabulary::robot::TeamColour;
use crate::world::percepts::GoalColour;
use crate::world::GamePhase;

/// One team as the referee knows it.
#[derive(Debug, Clone, PartialEq)]
pub struct RefereeTeam {
    /// GameController team number.
    pub number: u8,
    pub colour: TeamColour,
    pub end: TeamEnd,
    pub score: u8,
}

/// The game as the GameController would send it.
#[derive(Debug, Clone, PartialEq)]
pub struct RefereeState {
    pub phase: GamePhase,
    pub first_half: bool,
    /// Team index (0 home, 1 away) with the kick-off.
    pub kick_off: usize,
    /// Seconds left in the half.
    pub seconds_remaining: i32,
    pub teams: [RefereeTeam; 2],
    /// Penalised robots: (team index, robot number) → match time (ms) they come back.
    pub penalties: BTreeMap<(usize, u8), u64>,
    /// The GameController penalty code of each penalised robot (`codes::penalty`).
    pub penalty_codes: BTreeMap<(usize, u8), u8>,
    /// While the kick-off rule holds: the match time (ms) it ends at the latest.
    pub kick_off_until: Option<u64>,
    /// Defenders penalised for entering the centre circle during a kick-off, per team index.
    pub kick_off_violations: [u32; 2],
    pub packet_number: u8,
}

/// What the world must do for the referee.
#[derive(Debug, Clone, PartialEq)]
pub enum RefereeAction {
    /// The phase changed.
    Phase(GamePhase),
    /// Goal for team index `team`.
    Goal { team: usize },
    /// Put the ball here, at rest.
    PlaceBall(AbsolutePosition),
    /// The ball left the field: it is being replaced until the next `PlaceBall`.
    BallOut,
    /// Take the robot off the field (it left it, or broke the kick-off rule).
    Remove { team: usize, number: u8 },
    /// Put a penalised robot back on the touch line at this point, facing into the field.
    Return { team: usize, number: u8, at: AbsolutePosition, heading: f64 },
    /// Ends swapped (half time).
    SidesSwapped,
    /// The match is over.
    MatchOver,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Stage {
    Initial {
        until: u64,
    },
    Ready {
        until: u64,
    },
    Set {
        until: u64,
    },
    Playing,
    /// Ball out, being replaced at `until` to this point.
    BallOut {
        until: u64,
        to: AbsolutePosition,
    },
    Break {
        until: u64,
    },
    Finished,
}

/// What the referee sees of the world this tick.
pub struct Observation<'a> {
    pub ball: AbsolutePosition,
    pub ball_exit: Option<Exit>,
    /// Team index of the robot that touched the ball last.
    pub last_touch_team: Option<usize>,
    /// (team index, robot number, position) of every robot on the field.
    pub robots: &'a [(usize, u8, AbsolutePosition)],
}

pub struct Referee {
    config: RefereeConfig,
    field: FieldConfig,
    pub state: RefereeState,
    stage: Stage,
    remaining_ms: u64,
    next_packet_ms: u64,
}

fn ms(seconds: f64) -> u64 {
    (seconds * 1000.0).round() as u64
}

impl Referee {
    /// Home (index 0) kicks off. The blue team attacks the goal `blue_attacks_yellow_first_half`
    /// says in the first half, the red team the other (two teams of one colour: home attacks
    /// yellow).
    pub fn new(config: &RefereeConfig, field: &FieldConfig, home: (u8, TeamColour), away: (u8, TeamColour)) -> Self {
        let team = |(number, colour), attacks| RefereeTeam { number, colour, end: TeamEnd { attacks }, score: 0 };
        let blue_attacks = if config.blue_attacks_yellow_first_half { GoalColour::Yellow } else { GoalColour::Blue };
        let home_attacks = match (home.1, away.1) {
            (TeamColour::Blue, TeamColour::Red) => blue_attacks,
            (TeamColour::Red, TeamColour::Blue) => blue_attacks.other(),
            _ => GoalColour::Yellow,
        };
        Referee {
            config: config.clone(),
            field: field.clone(),
            state: RefereeState {
                phase: GamePhase::Initial,
                first_half: true,
                kick_off: 0,
                seconds_remaining: config.half_duration_s.round() as i32,
                teams: [team(home, home_attacks), team(away, home_attacks.other())],
                penalties: BTreeMap::new(),
                penalty_codes: BTreeMap::new(),
                kick_off_until: None,
                kick_off_violations: [0, 0],
                packet_number: 0,
            },
            stage: Stage::Initial { until: ms(config.initial_s) },
            remaining_ms: ms(config.half_duration_s),
            next_packet_ms: 0,
        }
    }

    pub fn players_per_team(&self) -> u8 {
        self.config.players_per_team
    }

    /// The colour the GameController gives team `index` (0 home, 1 away): the one whose goal in
    /// this half, by the rule the robots apply to the packets, is the goal the team attacks. For
    /// two teams of different colours it is their own; two teams of one colour (a test match)
    /// are told apart, as a GameController would, so that each robot attacks where its referee
    /// says.
    pub fn packet_colour(&self, index: usize) -> TeamColour {
        let team = &self.state.teams[index.min(1)];
        let first_half_goal = if self.state.first_half { team.end.attacks } else { team.end.attacks.other() };
        let blue_goal = if self.config.blue_attacks_yellow_first_half { GoalColour::Yellow } else { GoalColour::Blue };
        if first_half_goal == blue_goal {
            TeamColour::Blue
        } else {
            TeamColour::Red
        }
    }

    pub fn finished(&self) -> bool {
        self.stage == Stage::Finished
    }

    /// The ball is not live and may lie anywhere: it is being replaced after leaving the field,
    /// or the game is not being played (INITIAL, READY, the half-time break, FINISHED). In SET
    /// and PLAYING the ball must be on the field.
    pub fn replacing_ball(&self) -> bool {
        matches!(
            self.stage,
            Stage::BallOut { .. } | Stage::Initial { .. } | Stage::Ready { .. } | Stage::Break { .. } | Stage::Finished
        )
    }

    /// Whole seconds (rounded up) the kick-off rule still holds at `now_ms` (0: it does not).
    pub fn kick_off_seconds_left(&self, now_ms: u64) -> u16 {
        self.state.kick_off_until.map_or(0, |until| (until.saturating_sub(now_ms).div_ceil(1000)).min(255) as u16)
    }

    /// The GameController penalty code of a penalised robot (`codes::penalty::NONE` if not).
    pub fn penalty_code(&self, team: usize, number: u8) -> u8 {
        match self.state.penalties.contains_key(&(team, number)) {
            true => self.state.penalty_codes.get(&(team, number)).copied().unwrap_or(penalty::PICKUP_OR_INCAPABLE),
            false => penalty::NONE,
        }
    }

    pub fn penalised(&self, team: usize, number: u8) -> bool {
        self.state.penalties.contains_key(&(team, number))
    }

    /// A GameController packet is due at `now_ms` (every `packet_period_s`).
    pub fn packet_due(&mut self, now_ms: u64) -> bool {
        if now_ms < self.next_packet_ms {
            return false;
        }
        self.next_packet_ms = now_ms + ms(self.config.packet_period_s).max(1);
        self.state.packet_number = self.state.packet_number.wrapping_add(1);
        true
    }

    fn enter(&mut self, stage: Stage, actions: &mut Vec<RefereeAction>) {
        self.stage = stage;
        let phase = match stage {
            Stage::Initial { .. } => GamePhase::Initial,
            Stage::Ready { .. } => GamePhase::Ready,
            Stage::Set { .. } => GamePhase::Set,
            Stage::Playing | Stage::BallOut { .. } => GamePhase::Playing,
            Stage::Break { .. } | Stage::Finished => GamePhase::Finished,
        };
        if phase != self.state.phase {
            self.state.phase = phase;
            actions.push(RefereeAction::Phase(phase));
        }
    }

    /// Advances the game by `dt_ms` to `now_ms`.
    pub fn step(&mut self, now_ms: u64, dt_ms: u64, seen: &Observation) -> Vec<RefereeAction> {
        let mut actions = Vec::new();
        self.penalties(now_ms, seen, &mut actions);
        self.kick_off_rule(now_ms, seen, &mut actions);
        let centre = AbsolutePosition::new(0.0, 0.0);
        // The stage table: what ends each stage, and what follows it.
        match self.stage {
            Stage::Initial { until } if now_ms >= until => {
                self.enter(Stage::Ready { until: now_ms + ms(self.config.ready_s) }, &mut actions)
            }
            Stage::Ready { until } if now_ms >= until => {
                actions.push(RefereeAction::PlaceBall(centre));
                self.enter(Stage::Set { until: now_ms + ms(self.config.set_s) }, &mut actions)
            }
            Stage::Set { until } if now_ms >= until => {
                self.enter(Stage::Playing, &mut actions);
                self.state.kick_off_until = Some(now_ms + ms(self.config.kick_off_free_s));
            }
            // Not live: a ball still on the field from before (the first READY) that leaves it
            // is taken off until SET; in SET it goes back on the centre spot.
            Stage::Initial { .. } | Stage::Ready { .. } if seen.ball_exit.is_some() => {
                actions.push(RefereeAction::BallOut)
            }
            Stage::Set { .. } if seen.ball_exit.is_some() => actions.push(RefereeAction::PlaceBall(centre)),
            Stage::Playing | Stage::BallOut { .. } => self.play(now_ms, dt_ms, seen, &mut actions),
            Stage::Break { until } if now_ms >= until => {
                for team in self.state.teams.iter_mut() {
                    team.end = team.end.swapped();
                }
                self.state.first_half = false;
                self.state.kick_off = 1;
                self.remaining_ms = ms(self.config.half_duration_s);
                actions.push(RefereeAction::SidesSwapped);
                self.enter(Stage::Initial { until: now_ms + ms(self.config.initial_s) }, &mut actions);
            }
            _ => {}
        }
        self.state.seconds_remaining = (self.remaining_ms / 1000) as i32;
        actions
    }

    fn play(&mut self, now_ms: u64, dt_ms: u64, seen: &Observation, actions: &mut Vec<RefereeAction>) {
        self.remaining_ms = self.remaining_ms.saturating_sub(dt_ms);
        if self.remaining_ms == 0 {
            // The whistle: the referee picks the ball up (unless it is already off the field).
            self.state.kick_off_until = None;
            if !matches!(self.stage, Stage::BallOut { .. }) {
                actions.push(RefereeAction::BallOut);
            }
            if self.state.first_half {
                self.enter(Stage::Break { until: now_ms + ms(self.config.half_time_break_s) }, actions);
            } else {
                self.enter(Stage::Finished, actions);
                actions.push(RefereeAction::MatchOver);
            }
            return;
        }
        if let Stage::BallOut { until, to } = self.stage {
            if now_ms >= until {
                actions.push(RefereeAction::PlaceBall(to));
                self.stage = Stage::Playing;
            }
            return;
        }
        match seen.ball_exit {
            None => {}
            Some(Exit::Goal(colour)) => {
                let scorer = if self.state.teams[0].end.attacks == colour { 0 } else { 1 };
                self.state.teams[scorer].score = self.state.teams[scorer].score.saturating_add(1);
                self.state.kick_off = 1 - scorer;
                actions.push(RefereeAction::Goal { team: scorer });
                actions.push(RefereeAction::BallOut);
                self.state.kick_off_until = None;
                self.enter(
                    Stage::Ready { until: now_ms + ms(self.config.goal_pause_s + self.config.ready_s) },
                    actions,
                );
            }
            Some(exit) => {
                let to = self.placement(exit, seen);
                actions.push(RefereeAction::BallOut);
                self.stage = Stage::BallOut { until: now_ms + ms(self.config.ball_out_delay_s), to };
            }
        }
    }

    /// Where the ball goes back after leaving the field (see `configs/sim/referee.toml`).
    fn placement(&self, exit: Exit, seen: &Observation) -> AbsolutePosition {
        let (hl, hw) = (self.field.length / 2.0, self.field.width / 2.0);
        let ball = seen.ball;
        match exit {
            Exit::TouchLine => {
                // Back towards the own goal of the team that touched it last, but no nearer to
                // a goal line than a corner placement: a ball put on the corner point itself
                // is out again at the first touch, and put back on the corner, again and again.
                let back = match seen.last_touch_team {
                    Some(team) if self.state.teams[team].end.attacks == GoalColour::Yellow => -1.0,
                    Some(_) => 1.0,
                    None => 0.0,
                };
                let limit = (hl - self.config.corner_inset).max(0.0);
                let x = (ball.x + back * self.config.throw_in_back).clamp(-limit, limit);
                AbsolutePosition::new(x, hw.copysign(ball.y))
            }
            Exit::GoalLine(colour) => {
                let defenders = if self.state.teams[0].end.attacks == colour { 1 } else { 0 };
                let sign = if colour == GoalColour::Yellow { 1.0 } else { -1.0 };
                if seen.last_touch_team == Some(defenders) {
                    AbsolutePosition::new(sign * (hl - self.config.corner_inset), hw.copysign(ball.y))
                } else {
                    AbsolutePosition::new(sign * (hl - self.field.penalty_mark_distance), 0.0)
                }
            }
            Exit::Goal(_) => AbsolutePosition::new(0.0, 0.0),
        }
    }

    fn penalties(&mut self, now_ms: u64, seen: &Observation, actions: &mut Vec<RefereeAction>) {
        let (hl, hw) = (self.field.length / 2.0, self.field.width / 2.0);
        for &(team, number, at) in seen.robots {
            let outside = at.x.abs() > hl + self.field.border || at.y.abs() > hw + self.field.border;
            if outside && !self.state.penalties.contains_key(&(team, number)) {
                self.penalise(team, number, penalty::PICKUP_OR_INCAPABLE, now_ms, actions);
            }
        }
        let due: Vec<(usize, u8)> =
            self.state.penalties.iter().filter(|(_, &until)| until <= now_ms).map(|(&k, _)| k).collect();
        for (team, number) in due {
            self.state.penalties.remove(&(team, number));
            self.state.penalty_codes.remove(&(team, number));
            // Back on the touch line in the own half, facing into the field.
            let own = if self.state.teams[team].end.attacks == GoalColour::Yellow { -1.0 } else { 1.0 };
            let side = if number % 2 == 0 { 1.0 } else { -1.0 };
            let at = AbsolutePosition::new(own * hl / 2.0, side * hw);
            let heading = -side * std::f64::consts::FRAC_PI_2;
            actions.push(RefereeAction::Return { team, number, at, heading });
        }
    }

    fn penalise(&mut self, team: usize, number: u8, code: u8, now_ms: u64, actions: &mut Vec<RefereeAction>) {
        self.state.penalties.insert((team, number), now_ms + ms(self.config.robot_out_penalty_s));
        self.state.penalty_codes.insert((team, number), code);
        actions.push(RefereeAction::Remove { team, number });
    }

    /// The kick-off rule: it ends when the kick-off team touches the ball or its time is up;
    /// until then a robot of the defending team with its footprint centre inside the centre
    /// circle is penalised (ILLEGAL_DEFENSE).
    fn kick_off_rule(&mut self, now_ms: u64, seen: &Observation, actions: &mut Vec<RefereeAction>) {
        let Some(until) = self.state.kick_off_until else { return };
        let kicker = self.state.kick_off.min(1);
        if now_ms >= until || seen.last_touch_team == Some(kicker) || self.stage != Stage::Playing {
            self.state.kick_off_until = None;
            return;
        }
        let radius = self.field.centre_circle_diameter / 2.0;
        let centre = AbsolutePosition::new(0.0, 0.0);
        for &(team, number, at) in seen.robots {
            let offends = team != kicker && at.distance(centre) < radius;
            if offends && !self.state.penalties.contains_key(&(team, number)) {
                self.state.kick_off_violations[team] += 1;
                self.penalise(team, number, penalty::ILLEGAL_DEFENSE, now_ms, actions);
            }
        }
    }

    /// Seconds until a penalised robot returns (for the packet).
    pub fn seconds_till_unpenalised(&self, team: usize, number: u8, now_ms: u64) -> u8 {
        self.state
            .penalties
            .get(&(team, number))
            .map_or(0, |&until| (until.saturating_sub(now_ms) / 1000).min(255) as u8)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::config::SimConfig;

    /// A referee of the default configuration in PLAYING, and the time it got there (ms).
    fn playing() -> (Referee, u64) {
        let config = SimConfig::with_overrides("").unwrap();
        let mut referee = Referee::new(&config.referee, &config.field, (11, TeamColour::Blue), (12, TeamColour::Red));
        let quiet =
            Observation { ball: AbsolutePosition::new(0.0, 0.0), ball_exit: None, last_touch_team: None, robots: &[] };
        let mut now = 0;
        while referee.state.phase != GamePhase::Playing {
            now += 20;
            referee.step(now, 20, &quiet);
        }
        (referee, now)
    }

    /// Where the ball is put back after leaving at `ball` over `exit`, last touched by `team`.
    fn placed_after(exit: Exit, ball: AbsolutePosition, team: usize) -> AbsolutePosition {
        let (mut referee, mut now) = playing();
        let out = Observation { ball, ball_exit: Some(exit), last_touch_team: Some(team), robots: &[] };
        now += 20;
        assert!(referee.step(now, 20, &out).contains(&RefereeAction::BallOut));
        let away =
            Observation { ball: AbsolutePosition::new(9.0, 9.0), ball_exit: None, last_touch_team: None, robots: &[] };
        for _ in 0..200 {
            now += 20;
            for action in referee.step(now, 20, &away) {
                if let RefereeAction::PlaceBall(at) = action {
                    return at;
                }
            }
        }
        panic!("the ball was not put back within 4 s");
    }

    #[test]
    fn a_ball_out_over_the_touch_line_goes_back_a_metre_but_never_onto_the_corner() {
        let config = SimConfig::with_overrides("").unwrap();
        let (hl, hw) = (config.field.length / 2.0, config.field.width / 2.0);
        let inset = config.referee.corner_inset;
        // Home (blue) attacks yellow (+x) in the first half: its own goal is at -x.
        let (referee, _) = playing();
        assert_eq!(referee.state.teams[0].end.attacks, GoalColour::Yellow);
        // In midfield: a metre back towards the goal of the team that touched it last.
        let at = placed_after(Exit::TouchLine, AbsolutePosition::new(0.5, -hw - 0.1), 0);
        assert!((at.x - (0.5 - config.referee.throw_in_back)).abs() < 1e-9 && at.y == -hw, "{at:?}");
        let at = placed_after(Exit::TouchLine, AbsolutePosition::new(0.5, hw + 0.1), 1);
        assert!((at.x - (0.5 + config.referee.throw_in_back)).abs() < 1e-9 && at.y == hw, "{at:?}");
        // Near a corner: a metre back would be on or past the goal line; it goes to the
        // corner placement's distance from the goal line instead, on the touch line.
        let at = placed_after(Exit::TouchLine, AbsolutePosition::new(hl - 0.3, -hw - 0.1), 1);
        assert!((at.x - (hl - inset)).abs() < 1e-9 && at.y == -hw, "{at:?}");
        let at = placed_after(Exit::TouchLine, AbsolutePosition::new(-hl + 0.3, hw + 0.1), 0);
        assert!((at.x + (hl - inset)).abs() < 1e-9 && at.y == hw, "{at:?}");
    }
}
