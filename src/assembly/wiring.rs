//! The parts of one robot's stack that the in-process match (`arena::play::add_robot`) and the
//! robot process (`process::robot`) wire alike, in one place so that the two cannot drift
//! apart: the team side (team communication, and the captain in captain mode, R-EXT-1) and the
//! GameController receiver. What differs is passed in: the packet sink (the simulated network
//! or real multicast), the first sequence number, and which teammate is the keeper.

use std::rc::Rc;

use actix::{Actor, Addr};

use crate::actors::captain::{to_team_comm, Captain, CaptainSetup, Formation, PlanHandle};
use crate::actors::levels::Strategy;
use crate::actors::robot::Robot;
use crate::actors::role::StandardBehaviors;
use crate::actors::scenario::Scenario;
use crate::actors::strategy::{self, TeamStrategy};
use crate::assembly::robot_config::RobotConfig;
use crate::clock::Clock;
use crate::log::EventLog;
use crate::net::game_controller::receiver::{GameControllerReceiver, ReceiverSettings};
use crate::net::team::comm::{TeamComm, TeamCommSetup};
use crate::net::transport::PacketSink;
use crate::vocabulary::robot::StrategyChoice;
use crate::world::{NetworkWriter, WorldView};

/// What the team side of one robot is built from.
pub struct TeamSideSetup<'a> {
    pub config: &'a RobotConfig,
    pub clock: Clock,
    pub world: WorldView,
    pub network: NetworkWriter,
    pub robot: &'a Robot,
    pub sink: Box<dyn PacketSink>,
    /// 0 in simulation, [`crate::net::auth::production_first_sequence`] on a robot.
    pub first_sequence: u64,
    /// The team's robot marked goalkeeper, as far as this robot knows it (the captain also
    /// recognises a keeper by the Goalkeeper role id in its packets).
    pub keeper: Option<u8>,
    pub log: &'a EventLog,
}

/// The team side once started.
pub struct TeamSide {
    pub comm: Addr<TeamComm>,
    /// The captain's plan in captain mode (for `strategy_for_robot`).
    pub captain_plan: Option<PlanHandle>,
}

/// The captain's formation for the role-exchange strategies (None: no captain for this one).
fn formation(strategy: StrategyChoice) -> Option<Formation> {
    match strategy {
        StrategyChoice::StrikerTwoWings => Some(Formation::StrikerTwoWings),
        StrategyChoice::StrikerWingSupporter => Some(Formation::StrikerWingSupporter),
        StrategyChoice::Naive
        | StrategyChoice::Static
        | StrategyChoice::OffensiveDefensive
        | StrategyChoice::TimeToBall => None,
    }
}

/// Starts the team communication actor (tapping the robot's ids) and, in captain mode for a
/// role-exchange strategy, the captain actor. None for the baseline `naive`, which plays
/// without team communication. The error names what in the network config is wrong.
pub fn start_team_side(setup: TeamSideSetup<'_>) -> Result<Option<TeamSide>, String> {
    let config = setup.config;
    if config.team.strategy == StrategyChoice::Naive {
        return Ok(None);
    }
    let identity = config.identity();
    let comm_setup = TeamCommSetup::from_config(
        identity,
        config.team.colour,
        &config.network,
        setup.clock,
        setup.world.clone(),
        setup.network,
        Rc::new(setup.robot.clone()),
        setup.sink,
        setup.first_sequence,
    )?;
    let comm = TeamComm::new(comm_setup).start();
    setup.robot.tap_ids(comm.clone().recipient());
    let mut captain_plan = None;
    if let (true, Some(formation)) = (config.team.captain, formation(config.team.strategy)) {
        let plan = PlanHandle::new(config.captain.plan_freshness());
        let captain = Captain::new(CaptainSetup {
            identity,
            team: config.team.robots.clone(),
            keeper: setup.keeper,
            goalkeeper_subtree: config.team.goalkeeper_subtree,
            formation,
            params: config.captain.clone(),
            clock: setup.clock,
            world: setup.world,
            outgoing: to_team_comm(comm.clone().recipient()),
            reports: Some(comm.clone().recipient()),
            plan: plan.clone(),
            log: Some(setup.log.clone()),
        })
        .start();
        setup.robot.tap_ids(captain.recipient());
        captain_plan = Some(plan);
    }
    Ok(Some(TeamSide { comm, captain_plan }))
}

/// The robot's GameController receiver as its config says.
pub fn game_controller_receiver(config: &RobotConfig) -> GameControllerReceiver {
    let identity = config.identity();
    GameControllerReceiver::new(ReceiverSettings::new(
        identity.team_number,
        identity.number,
        config.team.colour,
        &config.network.gamecontroller,
    ))
}

/// The seed of a robot's planning randomness: the match seed (0 for a robot process) mixed
/// with its team and robot number.
pub fn robot_seed(match_seed: u64, team_number: u8, robot_number: u8) -> u64 {
    match_seed ^ (u64::from(team_number) << 40) ^ (u64::from(robot_number) << 32)
}

/// The strategy of a robot in a match: its team's choice (`team.strategy`,
/// `team.goalkeeper_subtree`), the playability judgement on (R-EXT-2, `[playability]`), and
/// in captain mode the captain's plan to follow (R-EXT-1, `captain`: the handle its `Captain`
/// actor publishes to).
pub fn strategy_for_robot(config: &RobotConfig, captain: Option<PlanHandle>) -> Box<dyn Scenario<Strategy>> {
    let team = &config.team;
    let strategy =
        TeamStrategy::new(strategy::tree_of(team.strategy), team.goalkeeper_subtree, StandardBehaviors::library())
            .with_playability(Some(config.playability.clone()))
            .with_captain(captain);
    Box::new(strategy)
}
