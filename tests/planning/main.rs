//! The planning stack: the level hierarchy and its three paths, configuration, the motion,
//! behavior, role and strategy scenarios, whole-team scenarios and the captain (one test binary;
//! each module is a former `tests/<name>.rs`).
// Tests may unwrap: a failed unwrap is a failed test, with its location.
#![allow(clippy::unwrap_used, clippy::expect_used)]

// Shared helpers.
#[path = "../behavior_harness/mod.rs"]
mod behavior_harness;
#[path = "../common/mod.rs"]
mod common;
#[path = "../role_scripted/mod.rs"]
mod role_scripted;

mod behavior_dribble;
mod behavior_obstacles;
mod behavior_play;
mod behavior_scenarios;
mod behavior_sim;
mod captain_assignment;
mod captain_election;
mod captain_fall_event;
mod captain_plan;
mod captain_playability;
mod core_config;
mod core_hierarchy;
mod core_paths;
mod motion_scenarios;
mod role_others;
mod role_striker;
mod role_supporter_search_2008;
mod scenario_striker;
mod scenario_team;
mod strategy_gate;
mod strategy_offensive_defensive;
mod strategy_thesis_mode;
mod strategy_two_wings;
mod strategy_wing_supporter;
