//! SearchBall (R-BEH-2, seed §4.1.2, fig. 4.3/4.4): walk to where the ball is likely, watching
//! for it all the time (the head sweeps); Success as soon as it is seen.
//!
//! * 2009 (localisation): GoToPosition to the teammates' shared ball when one sees it,
//!   otherwise to the field centre; there, turn on the spot looking around.
//! * 2008 (no localisation): near the own goal, navigating by goal sightings; own goal lost →
//!   look for it, else for the other goal; neither found → disoriented.
//!
//! | situation (checked in this order) | reaction |
//! |---|---|
//! | Fallen from the motion level | Done(Fallen) |
//! | ball seen | Done(Success) |
//! | 2009, going: GoToPosition fails (no pose) | Done(Failure, Disoriented) |
//! | 2009, going: arrived | look around |
//! | 2009, the shared ball moved more than `retarget_distance` | go there |
//! | 2008: own goal seen, farther than `own_goal_stop_distance` | walk towards it |
//! | 2008: own goal seen and near | look around |
//! | 2008: only the opponent goal seen | back away from it along the line from it, facing it |
//! | 2008: no goal for up to `goal_memory_s`, walking | walk on (the sweeping head looked away) |
//! | 2008: no goal for `goal_search_s` | Done(Failure, Disoriented) |
//! | 2008: no goal | turn on the spot |
//! | looked around for `look_around_s` | Done(Failure, BallLost) |

use super::go_to_position::GoToPosition;
use super::helpers::ball::team_ball;
use super::helpers::drive::{fallen, request, Legs};
use super::helpers::field::{goal_sighting, obstacles, CENTRE, HALF_LENGTH};
use super::params::BehaviorParams;
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::clock::Timestamp;
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::robot::Generation;
use crate::vocabulary::status::{Detail, Report, Status};
use serde::{Deserialize, Serialize};

use super::params::WalkGains;
use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Going,
    LookingAround,
}

pub struct SearchBall {
    phase: Phase,
    phase_since: Timestamp,
    goal_seen_at: Timestamp,
    go: GoToPosition,
    legs: Legs,
    frames: u32,
    column: usize,
}

impl SearchBall {
    pub fn new() -> Self {
        SearchBall {
            phase: Phase::Going,
            phase_since: Timestamp::ZERO,
            goal_seen_at: Timestamp::ZERO,
            go: GoToPosition::new(CENTRE, None),
            legs: Legs::Unknown,
            frames: 0,
            column: 0,
        }
    }

    fn set_phase(&mut self, phase: Phase, now: Timestamp) {
        if self.phase != phase {
            self.phase = phase;
            self.phase_since = now;
        }
    }

    /// The head sweeps the scan pattern of the generation while walking (2009 at the walk tilt).
    fn sweep_head(&mut self, ctx: &Ctx<Behavior>, params: &BehaviorParams) {
        if self.frames % params.search_ball.head_step_frames.max(1) == 0 {
            let generation = ctx.me().generation;
            let pattern = super::find_ball::scan_pattern(generation, params, 0.0);
            if !pattern.is_empty() {
                self.column = (self.column + 1) % pattern.len();
                let (pan, tilt) = pattern[self.column];
                let tilt = if generation.body() == Generation::Gen2009 { params.head.walk_tilt } else { tilt };
                ctx.motion().head(pan, tilt);
            }
        }
        self.frames = self.frames.wrapping_add(1);
    }

    fn look_around(&mut self, ctx: &Ctx<Behavior>, params: &BehaviorParams) -> Progress {
        let s = &params.search_ball;
        if ctx.now().since(self.phase_since).as_secs_f64() > s.look_around_s {
            self.legs.stand(ctx);
            return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
        }
        let turn = request(&s.walk, 0.0, 0.0, s.look_around_rotation / s.walk.rotation_gain.max(1e-6), &[], params);
        self.legs.walk(ctx, turn);
        Progress::Running
    }

    fn global(&mut self, ctx: &Ctx<Behavior>, params: &BehaviorParams) -> Progress {
        let target = team_ball(&ctx.world(), ctx.now(), &params.ball).unwrap_or(CENTRE);
        if target.distance(self.go.target()) > params.search_ball.retarget_distance {
            self.go.retarget(target, None);
            if self.phase != Phase::Going {
                self.go.forget_legs();
                self.set_phase(Phase::Going, ctx.now());
            }
        }
        match self.phase {
            Phase::Going => match self.go.step(ctx) {
                Progress::Done(Report { status: Status::Success, .. }) => {
                    self.set_phase(Phase::LookingAround, ctx.now());
                    // The GoToPosition stood the robot: the look-around walk starts afresh.
                    self.legs = Legs::Standing;
                    Progress::Running
                }
                Progress::Done(report) => Progress::Done(report),
                Progress::Running => Progress::Running,
            },
            Phase::LookingAround => self.look_around(ctx, params),
        }
    }

    fn by_goals(&mut self, ctx: &Ctx<Behavior>, params: &BehaviorParams) -> Progress {
        let s = &params.search_ball;
        let (own, opponent, may_walk, obstacles) = {
            let world = ctx.world();
            (goal_sighting(&world, false), goal_sighting(&world, true), world.game.may_walk(), obstacles(&world))
        };
        if own.is_some() || opponent.is_some() {
            self.goal_seen_at = ctx.now();
        }
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        if self.phase == Phase::LookingAround {
            return self.look_around(ctx, params);
        }
        match (own, opponent) {
            (Some(goal), _) if goal.distance() > s.own_goal_stop_distance => {
                let r = request(&s.walk, goal.x - s.own_goal_stop_distance, goal.y, goal.angle(), &obstacles, params);
                self.legs.walk(ctx, r);
                Progress::Running
            }
            (Some(_), _) => {
                self.set_phase(Phase::LookingAround, ctx.now());
                self.look_around(ctx, params)
            }
            (None, Some(goal)) if goal.distance() < 2.0 * HALF_LENGTH - s.own_goal_stop_distance => {
                // Back away from the opponent goal along the line from it while turning to face
                // it: the own goal is behind, on that line.
                let away = goal.distance() - (2.0 * HALF_LENGTH - s.own_goal_stop_distance);
                let along = goal.vector() / goal.distance().max(1e-6) * away;
                let r = request(&s.walk, along.x, along.y, goal.angle(), &obstacles, params);
                self.legs.walk(ctx, r);
                Progress::Running
            }
            (None, Some(_)) => {
                self.set_phase(Phase::LookingAround, ctx.now());
                self.look_around(ctx, params)
            }
            (None, None) => {
                let unseen_s = ctx.now().since(self.goal_seen_at).as_secs_f64();
                if unseen_s <= s.goal_memory_s && self.legs.walking() {
                    // The sweeping head looked away a moment: keep walking where the goal was.
                    return Progress::Running;
                }
                if unseen_s > s.goal_search_s {
                    self.legs.stand(ctx);
                    return Progress::Done(Report::with(Status::Failure, Detail::Disoriented));
                }
                let turn =
                    request(&s.walk, 0.0, 0.0, s.look_around_rotation / s.walk.rotation_gain.max(1e-6), &[], params);
                self.legs.walk(ctx, turn);
                Progress::Running
            }
        }
    }

    fn frame(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        if ctx.world().percepts.ball.is_some() {
            return Progress::Done(Report::new(Status::Success));
        }
        let params = &ctx.params().behavior;
        self.sweep_head(ctx, params);
        match ctx.me().generation {
            Generation::Gen2009 | Generation::Gen2010 => self.global(ctx, params),
            Generation::Gen2008 => self.by_goals(ctx, params),
        }
    }
}

impl Default for SearchBall {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for SearchBall {
    fn id(&self) -> BehaviorId {
        BehaviorId::SearchBall
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started => {
                let now = ctx.now();
                self.phase_since = now;
                self.goal_seen_at = now;
                self.go.start(ctx);
                let target = team_ball(&ctx.world(), now, &ctx.params().behavior.ball).unwrap_or(CENTRE);
                self.go.retarget(target, None);
                self.frame(ctx)
            }
            Trigger::Percepts => self.frame(ctx),
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.search_ball]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchBallParams {
    pub retarget_distance: f64,
    pub head_step_frames: u32,
    pub look_around_rotation: f64,
    pub look_around_s: f64,
    pub own_goal_stop_distance: f64,
    pub goal_search_s: f64,
    pub goal_memory_s: f64,
    pub walk: WalkGains,
}

impl Validate for SearchBallParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.retarget_distance, 0.01, 5.0);
        crate::check_range!(v, self.head_step_frames, 1, 100);
        crate::check_range!(v, self.look_around_rotation, 0.05, 3.0);
        crate::check_range!(v, self.look_around_s, 0.5, 120.0);
        crate::check_range!(v, self.own_goal_stop_distance, 0.2, 6.0);
        crate::check_range!(v, self.goal_search_s, 0.5, 120.0);
        crate::check_range!(v, self.goal_memory_s, 0.0, 10.0);
        v.section("walk", &self.walk);
    }
}
