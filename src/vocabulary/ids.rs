//! Scenario ids: what the identification path (R-ARCH-7/8) carries up to every higher level of
//! a robot and out to every teammate.
//!
//! An id names its level by construction: [`ScenarioId::Motion`] can only hold a [`MotionId`].

use serde::{Deserialize, Serialize};

use super::body::{Side, StaticMotion};

/// The four levels, abstraction rising (R-ARCH-3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Level {
    Motion,
    Behavior,
    Role,
    Strategy,
}

impl Level {
    pub const ALL: [Level; 4] = [Level::Motion, Level::Behavior, Level::Role, Level::Strategy];

    pub fn index(self) -> usize {
        self as usize
    }
    pub fn name(self) -> &'static str {
        match self {
            Level::Motion => "motion",
            Level::Behavior => "behavior",
            Level::Role => "role",
            Level::Strategy => "strategy",
        }
    }
}

/// Motion-level scenarios (R-MOT-*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum MotionId {
    /// Standing still, walk stopped.
    Stand,
    Walk,
    PlayStatic(StaticMotion),
    /// Head movement alone (body standing).
    Head,
    DynamicKick(Side),
    OrthoDribble(Side),
    ControlledFall,
}

/// Behavior-level scenarios (R-BEH-*). ApproachBall and SupportSide show their internal state
/// in the id, because teammates read it (R-BEH-4, R-BEH-7, R-STR-5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum BehaviorId {
    /// Stand still (game not playing, penalised, benched).
    Stand,
    FindBall,
    SearchBall,
    StandUp,
    /// ApproachBall in its "go to ball" state: not near the ball.
    GoToBall,
    /// ApproachBall in its "go behind ball" state: near the ball.
    GoBehindBall,
    Dribble,
    OrthoDribble,
    Kick,
    /// SupportSide, side not yet chosen.
    SupportLr,
    SupportLeft,
    SupportRight,
    SupportFront,
    GoToPosition,
    DefendGoal,
    /// Baseline `naive`: chase the ball and kick.
    ChaseBall,
    /// Baseline `static`: hold a defensive spot.
    HoldSpot,
}

impl BehaviorId {
    /// R-STR-5: near-ball is read from the behavior id, never from raw distance.
    pub fn is_near_ball(self) -> bool {
        matches!(self, BehaviorId::GoBehindBall | BehaviorId::Dribble | BehaviorId::OrthoDribble | BehaviorId::Kick)
    }
}

/// Role-level scenarios (R-ROLE-*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum RoleId {
    /// No part in play: game not running, penalised.
    Inactive,
    /// Walks to its kick-off position (READY).
    KickOffPosition,
    Striker,
    Wing,
    Supporter,
    Goalkeeper,
    /// Taken out of play by the strategy (R-EXT-2).
    Benched,
    /// Baseline `naive`.
    Chaser,
    /// Baseline `static`.
    Defender,
}

/// Strategy-level scenarios (R-STR-*).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum StrategyId {
    /// The operator stopped the robot.
    Stopped,
    StrikerTwoWings {
        goalkeeper: bool,
    },
    StrikerWingSupporter {
        goalkeeper: bool,
    },
    Naive,
    Static,
    /// R-STR-9.
    OffensiveDefensive,
    /// The reference opponent (roles by time to reach the ball).
    TimeToBall,
}

/// A scenario id; it names its level.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum ScenarioId {
    Motion(MotionId),
    Behavior(BehaviorId),
    Role(RoleId),
    Strategy(StrategyId),
}

impl ScenarioId {
    pub fn level(self) -> Level {
        match self {
            ScenarioId::Motion(_) => Level::Motion,
            ScenarioId::Behavior(_) => Level::Behavior,
            ScenarioId::Role(_) => Level::Role,
            ScenarioId::Strategy(_) => Level::Strategy,
        }
    }
}

impl std::fmt::Display for ScenarioId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ScenarioId::Motion(id) => write!(f, "motion/{id:?}"),
            ScenarioId::Behavior(id) => write!(f, "behavior/{id:?}"),
            ScenarioId::Role(id) => write!(f, "role/{id:?}"),
            ScenarioId::Strategy(id) => write!(f, "strategy/{id:?}"),
        }
    }
}

impl From<MotionId> for ScenarioId {
    fn from(id: MotionId) -> Self {
        ScenarioId::Motion(id)
    }
}
impl From<BehaviorId> for ScenarioId {
    fn from(id: BehaviorId) -> Self {
        ScenarioId::Behavior(id)
    }
}
impl From<RoleId> for ScenarioId {
    fn from(id: RoleId) -> Self {
        ScenarioId::Role(id)
    }
}
impl From<StrategyId> for ScenarioId {
    fn from(id: StrategyId) -> Self {
        ScenarioId::Strategy(id)
    }
}

/// The running scenario of each level of one robot (None: no scenario running there).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct IdSet {
    pub motion: Option<MotionId>,
    pub behavior: Option<BehaviorId>,
    pub role: Option<RoleId>,
    pub strategy: Option<StrategyId>,
}

impl IdSet {
    /// Records the id of one level (None clears it).
    pub fn set(&mut self, level: Level, id: Option<ScenarioId>) {
        match (level, id) {
            (Level::Motion, Some(ScenarioId::Motion(m))) => self.motion = Some(m),
            (Level::Behavior, Some(ScenarioId::Behavior(b))) => self.behavior = Some(b),
            (Level::Role, Some(ScenarioId::Role(r))) => self.role = Some(r),
            (Level::Strategy, Some(ScenarioId::Strategy(s))) => self.strategy = Some(s),
            (Level::Motion, _) => self.motion = None,
            (Level::Behavior, _) => self.behavior = None,
            (Level::Role, _) => self.role = None,
            (Level::Strategy, _) => self.strategy = None,
        }
    }

    pub fn get(&self, level: Level) -> Option<ScenarioId> {
        match level {
            Level::Motion => self.motion.map(ScenarioId::Motion),
            Level::Behavior => self.behavior.map(ScenarioId::Behavior),
            Level::Role => self.role.map(ScenarioId::Role),
            Level::Strategy => self.strategy.map(ScenarioId::Strategy),
        }
    }
}

/// Id message: the scenario running on `level` of this robot changed (None: it stopped).
#[derive(Debug, Clone, Copy, PartialEq, actix::Message)]
#[rtype(result = "()")]
pub struct IdUpdate {
    pub level: Level,
    pub id: Option<ScenarioId>,
}
