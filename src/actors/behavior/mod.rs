//! The Behavior-level scenarios (R-BEH-*). Each runs until its task is done and ends with
//! Success, Failure or Fallen; each forwards Fallen from the motion level, handles ball lost
//! and game-state changes, and can be interrupted at any time (R-ARCH-9). They react to camera
//! frames (Trigger::Percepts), the motion level's statuses and the teammates' ids — no fast
//! polling.
//!
//! What the scenarios share is in [`helpers`]; their parameters in [`params`].

pub mod approach_ball;
pub mod chase_ball;
pub mod defend_goal;
pub mod dribble;
pub mod find_ball;
pub mod go_to_position;
pub mod helpers;
pub mod hold_spot;
pub mod kick;
pub mod params;
pub mod search_ball;
pub mod stand_and_watch;
pub mod stand_up;
pub mod support_front;
pub mod support_side;

pub use approach_ball::ApproachBall;
pub use chase_ball::ChaseBall;
pub use defend_goal::DefendGoal;
pub use dribble::Dribble;
pub use find_ball::FindBall;
pub use go_to_position::GoToPosition;
pub use hold_spot::HoldSpot;
pub use kick::Kick;
pub use params::BehaviorParams;
pub use search_ball::SearchBall;
pub use stand_and_watch::StandAndWatch;
pub use stand_up::StandUp;
pub use support_front::SupportFront;
pub use support_side::SupportSide;
