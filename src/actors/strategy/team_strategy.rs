//! The strategy scenario: the decision trees of this directory run on the Strategy level.
//!
//! Distributed mode (seed §4.4): each robot's strategy decides its OWN role from its own ids
//! and its teammates' ids and flags in the world model. The decision trees are pure functions
//! with deterministic tie rules, so robots that see the same team state agree without extra
//! messages.
//!
//! The decision, as an ordered override chain:
//!
//! | # | condition | role |
//! |---|---|---|
//! | 0 | the role judged the robot unable to play (R-EXT-2) | Benched, until `PlayableAgain` |
//! | 1 | the robot is down or standing up and already has a role (R-STR-4) | unchanged |
//! | 2 | goalkeeper subtree on and this robot is marked `goal_keeper` (R-STR-8) | Goalkeeper, all game |
//! | 3 | the game state fixes the role ([`Gate`]) | Inactive / KickOffPosition |
//! | 4 | PLAYING, captain mode, a fresh plan names this robot (R-EXT-1) | the captain's role |
//! | 5 | PLAYING | the strategy's tree: R-STR-6, R-STR-7, or a baseline |
//!
//! A sensor fault of the body (a foot module or the IMU silent, damaged answers, a stuck cell)
//! raises an operator alarm too, once per fault; the robot plays on degraded.
//!
//! Benching (R-EXT-2) raises an operator alarm: an error-level log and a
//! [`MatchEvent::Alarm`]; the packets carry the benched flag (role id Benched), so teammates
//! leave the robot out. The operator brings it back with its switchStrategy (R-ARCH-5): a
//! strategy of the running id marked [`TeamStrategy::bringing_back`] is adopted by the running
//! one (R-ARCH-7), which clears the bench and the judge's counters; a condition that persists
//! benches the robot again after the normal judgement.
//!
//! It re-evaluates on every teammate update, every id change of its own robot, every game
//! state change and every `strategy_period_s` (R-STR-1). A decision equal to the running role
//! sends nothing, so the role keeps running (R-STR-1).

use std::time::Duration;

use super::game_gate::Gate;
use super::rules::{self, Memory};
use super::team_view::TeamView;
use super::time_to_ball::{self, FieldView};
use super::{naive, offensive_defensive, static_defence, striker_two_wings, striker_wing_supporter};
use crate::actors::captain::PlanHandle;
use crate::actors::levels::Strategy;
use crate::actors::playability::{JudgeHandle, PlayabilityParams};
use crate::actors::role::{role_judged, Library};
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::log::MatchEvent;
use crate::vocabulary::body::{BodyEvent, SensorFaultReport};
use crate::vocabulary::ids::Level;
use crate::vocabulary::ids::{RoleId, StrategyId};
use crate::vocabulary::status::{Detail, Unplayability};
use crate::world::{GamePhase, GameState};

/// Which decision tree plays in PLAYING.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tree {
    StrikerTwoWings,
    StrikerWingSupporter,
    Naive,
    Static,
    /// R-STR-9.
    OffensiveDefensive,
    /// The reference opponent.
    TimeToBall,
}

/// A strategy: a decision tree, optionally with the goalkeeper subtree (R-STR-8).
pub struct TeamStrategy {
    tree: Tree,
    goalkeeper_subtree: bool,
    library: Library,
    memory: Memory,
    /// The role this strategy last assigned (or found running when it started).
    assigned: Option<RoleId>,
    /// The game state at the previous evaluation (phase, penalised).
    last_game: Option<(GamePhase, bool)>,
    period: Duration,
    /// Captain mode (R-EXT-1): the captain's plan, followed while fresh.
    captain: Option<PlanHandle>,
    /// R-EXT-2: the judge all its roles feed, and why the robot is benched (if it is).
    judge: Option<JudgeHandle>,
    benched: Option<Unplayability>,
    /// The operator's bring-back order (R-EXT-2), carried by a switch to the running strategy.
    bring_back: bool,
}

impl TeamStrategy {
    /// `goalkeeper_subtree` applies to the two role-exchange trees; the baselines have no keeper.
    pub fn new(tree: Tree, goalkeeper_subtree: bool, library: Library) -> Self {
        let goalkeeper_subtree =
            goalkeeper_subtree && matches!(tree, Tree::StrikerTwoWings | Tree::StrikerWingSupporter);
        TeamStrategy {
            tree,
            goalkeeper_subtree,
            library,
            memory: Memory::default(),
            assigned: None,
            last_game: None,
            period: Duration::from_millis(500),
            captain: None,
            judge: None,
            benched: None,
            bring_back: false,
        }
    }

    /// Captain mode (R-EXT-1): follow `plan` while it is fresh.
    pub fn with_captain(mut self, plan: Option<PlanHandle>) -> Self {
        self.captain = plan;
        self
    }

    /// R-EXT-2: the roles judge whether the robot can play; an unplayable robot is benched.
    pub fn with_playability(mut self, params: Option<PlayabilityParams>) -> Self {
        self.judge = params.map(JudgeHandle::new);
        self
    }

    /// The operator's bring-back order: switched to a robot running a strategy of this id, the
    /// running strategy reinstates the robot if it is benched (R-EXT-2).
    pub fn bringing_back(mut self) -> Self {
        self.bring_back = true;
        self
    }

    /// The operator brought the robot back: the bench and the judge's counters are cleared.
    fn brought_back(&mut self, ctx: &Ctx<Strategy>) {
        // The judgement starts afresh (its own PlayableAgain is this very clearing).
        if let Some(judge) = &self.judge {
            judge.reset();
        }
        let Some(reason) = self.benched.take() else { return };
        self.memory.returning = true;
        let me = ctx.me();
        let reason =
            format!("robot {} of team {} brought back by the operator after {reason:?}", me.number, me.team_number);
        tracing::warn!(robot = me.number, team = me.team_number, "{reason}");
        ctx.log().record_match(ctx.now(), me.team_number, me.number, MatchEvent::AlarmCleared { reason });
    }

    /// Why the robot is benched (None: it plays).
    pub fn benched(&self) -> Option<Unplayability> {
        self.benched
    }

    /// A role's judgement arrived on the status path (R-EXT-2).
    fn judged(&mut self, detail: Detail, ctx: &Ctx<Strategy>) {
        let me = ctx.me();
        let reason = match (detail, self.benched) {
            (Detail::Unplayable(reason), None) => {
                self.benched = Some(reason);
                let reason = format!("robot {} of team {} benched: {reason:?}", me.number, me.team_number);
                tracing::error!(robot = me.number, team = me.team_number, "{reason}");
                MatchEvent::Alarm { reason }
            }
            (Detail::PlayableAgain, Some(reason)) => {
                self.benched = None;
                self.memory.returning = true;
                let reason = format!("robot {} of team {} plays again after {reason:?}", me.number, me.team_number);
                tracing::warn!(robot = me.number, team = me.team_number, "{reason}");
                MatchEvent::AlarmCleared { reason }
            }
            _ => return,
        };
        ctx.log().record_match(ctx.now(), me.team_number, me.number, reason);
    }

    /// A sensor device of this robot failed: the operator is alarmed (the robot plays on,
    /// its engine degraded to the sensors left; the team packet carries the fault).
    fn sensor_alarm(&mut self, report: SensorFaultReport, ctx: &Ctx<Strategy>) {
        let me = ctx.me();
        let reason = format!(
            "robot {} of team {} sensor fault: device {} {:?} (fall detection degraded)",
            me.number, me.team_number, report.device_id, report.kind
        );
        tracing::error!(robot = me.number, team = me.team_number, "{reason}");
        ctx.log().record_match(ctx.now(), me.team_number, me.number, MatchEvent::Alarm { reason });
    }

    /// What this strategy remembers (for viewers and tests).
    pub fn memory(&self) -> Memory {
        self.memory
    }

    fn evaluate(&mut self, ctx: &mut Ctx<Strategy>) {
        let now = ctx.now();
        let me = ctx.me();
        let (mut view, game, field) = {
            let world = ctx.world();
            let field = if self.tree == Tree::TimeToBall {
                FieldView::read(&world, now, &ctx.params().strategy.time_to_ball)
            } else {
                FieldView::default()
            };
            (TeamView::read(&world, ctx.ids()), world.game, field)
        };
        // The role it assigned is running even before its id comes back up the id path.
        if let (Some(role), Some(own)) = (self.assigned, view.players.iter_mut().find(|p| p.robot == me.number)) {
            own.role = Some(role);
        }
        let gate = Gate::of(&game);
        if self.track_play(gate, &game, now) && ctx.params().strategy.kick_off_striker_from_table {
            // Just entered play at a kick-off: who is placed at the ball (R-STR-6, no race).
            let role = &ctx.params().role;
            let table = match game.our_kick_off {
                Some(true) => &role.kick_off_ours,
                Some(false) | None => &role.kick_off_theirs,
            };
            self.memory.kick_off_striker = rules::kick_off_striker(&view, table);
        }
        if view.anyone_near_ball() {
            self.memory.last_near_ball = now;
        }
        self.track_striker(&view, now, gate == Gate::Play);
        let wanted = match self.assigned {
            // 0. R-EXT-2.
            _ if self.benched.is_some() => RoleId::Benched,
            // 1. R-STR-4.
            Some(role) if view.own().is_down() => role,
            // 2. R-STR-8.
            _ if self.goalkeeper_subtree && me.goal_keeper => RoleId::Goalkeeper,
            // 3, 4.
            _ => match gate.fixed_role() {
                Some(role) => role,
                // 4, 5.
                None => match &self.captain {
                    Some(plan) => plan.role_or(me.number, now, || self.play(&view, &field, now, ctx)),
                    None => self.play(&view, &field, now, ctx),
                },
            },
        };
        if self.assigned != Some(wanted) {
            tracing::debug!(robot = me.number, team = me.team_number, from = ?self.assigned, to = ?wanted, memory = ?self.memory, players = ?view.players, "role decision");
            ctx.roles().switch(role_judged(wanted, &self.library, self.judge.clone()));
            self.assigned = Some(wanted);
            self.memory.role_since = now;
        }
        if !view.own().is_down() {
            self.memory.replaced_while_down = false;
        }
        if gate == Gate::Play && matches!(wanted, RoleId::Striker | RoleId::Wing | RoleId::Supporter) {
            self.memory.returning = false;
        }
        if gate != Gate::Play || rules::kick_off_striker_settled(&view, &self.memory) {
            self.memory.kick_off_striker = None;
        }
        self.last_game = Some((game.phase, game.penalised));
    }

    fn play(&self, view: &TeamView, field: &FieldView, now: crate::clock::Timestamp, ctx: &Ctx<Strategy>) -> RoleId {
        let params = &ctx.params().strategy;
        match self.tree {
            Tree::StrikerTwoWings => striker_two_wings::decide(view, &self.memory, now, params),
            Tree::StrikerWingSupporter => striker_wing_supporter::decide(view, &self.memory, now, params),
            Tree::Naive => naive::decide(view),
            Tree::Static => static_defence::decide(view),
            Tree::OffensiveDefensive => offensive_defensive::decide(view, &self.memory, now, params),
            Tree::TimeToBall => {
                time_to_ball::decide(view, field, &ctx.params().role.defender_spots, &params.time_to_ball)
            }
        }
    }

    /// Whether an able striker is on the field, whether one took over from this robot while it
    /// was down, and since when this striker shares the field with another one. The timers run
    /// only in play: in SET nobody is a striker, and that is no missing striker.
    fn track_striker(&mut self, view: &TeamView, now: crate::clock::Timestamp, playing: bool) {
        let own = view.own();
        let other_striker = rules::able_striker_among_others(view);
        if own.is_down() && own.has_role(RoleId::Striker) && other_striker {
            self.memory.replaced_while_down = true;
        }
        let own_striker = own.has_role(RoleId::Striker) && !own.is_down();
        let able_striker = other_striker || own_striker || rules::kick_off_taken_by_other(view, &self.memory);
        self.memory.striker_missing_since = match (playing, able_striker) {
            (true, false) => Some(self.memory.striker_missing_since.unwrap_or(now)),
            _ => None,
        };
        let strikers = rules::able_strikers_among_others(view) + usize::from(own_striker);
        if playing && strikers >= 2 {
            self.memory.last_race = now;
        }
        self.memory.crowded_since = match (playing, own_striker && other_striker) {
            (true, true) => Some(self.memory.crowded_since.unwrap_or(now)),
            _ => None,
        };
    }

    /// Entering play from SET (or READY, INITIAL) is the kick-off: everybody starts afresh.
    /// Entering it any other way — the penalty is over, or the strategy started during play —
    /// the robot returns to a game in progress. True when play starts at a kick-off.
    fn track_play(&mut self, gate: Gate, game: &GameState, now: crate::clock::Timestamp) -> bool {
        let was_playing = self
            .last_game
            .is_some_and(|(phase, penalised)| Gate::of(&GameState { phase, penalised, ..*game }) == Gate::Play);
        if gate == Gate::Play && !was_playing {
            self.memory.returning = match self.last_game {
                Some((_, true)) | None => true,
                Some((_, false)) => false,
            };
            self.memory.last_near_ball = now;
            return !self.memory.returning;
        }
        false
    }
}

impl Scenario<Strategy> for TeamStrategy {
    fn id(&self) -> StrategyId {
        let goalkeeper = self.goalkeeper_subtree;
        match self.tree {
            Tree::StrikerTwoWings => StrategyId::StrikerTwoWings { goalkeeper },
            Tree::StrikerWingSupporter => StrategyId::StrikerWingSupporter { goalkeeper },
            Tree::Naive => StrategyId::Naive,
            Tree::Static => StrategyId::Static,
            Tree::OffensiveDefensive => StrategyId::OffensiveDefensive,
            Tree::TimeToBall => StrategyId::TimeToBall,
        }
    }

    fn tick_period(&self) -> Option<Duration> {
        Some(self.period)
    }

    fn adopt(&mut self, newer: Box<dyn Scenario<Strategy>>, ctx: &mut Ctx<Strategy>) -> Progress {
        if newer.into_any().downcast::<TeamStrategy>().is_ok_and(|newer| newer.bring_back) {
            self.brought_back(ctx);
            self.evaluate(ctx);
        }
        Progress::Running
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Strategy>) -> Progress {
        if trigger == Trigger::Started {
            self.period = Duration::from_secs_f64(ctx.params().strategy_period_s);
            self.assigned = ctx.ids().role;
            self.memory = Memory { role_since: ctx.now(), last_near_ball: ctx.now(), ..Memory::default() };
        }
        if let Trigger::Below(update) = trigger {
            if update.from == Level::Role {
                self.judged(update.report.detail, ctx);
            }
        }
        if let Trigger::Body(BodyEvent::SensorFault(report)) = trigger {
            self.sensor_alarm(report, ctx);
        }
        self.evaluate(ctx);
        Progress::Running
    }
}
