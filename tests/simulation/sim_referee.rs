//! The referee: GameController states from INITIAL to FINISHED sent as real HL packets, goals,
//! kick-off, half-time side change, the ball out placed back, a robot off the field penalised.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use csbp::clock::Clock;
use csbp::log::EventLog;
use csbp::net::game_controller::codes::State;
use csbp::net::game_controller::hl::GameControlData;
use csbp::sim::attachment::SharedRecorder;
use csbp::sim::config::SimConfig;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::field::AbsolutePosition;
use csbp::sim::world::{TeamInfo, World};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::percepts::GoalColour;
use csbp::world::{GamePhase, Pose};

const FAST: &str = "[referee]\ninitial_s = 1.0\nready_s = 2.0\nset_s = 1.0\ngoal_pause_s = 1.0\nhalf_duration_s = 30.0\nhalf_time_break_s = 2.0\nball_out_delay_s = 1.0\n";

fn world(clock: Clock) -> (World, SharedRecorder) {
    let config = SimConfig::with_overrides(FAST).unwrap_or_else(|e| panic!("{e}"));
    let home = TeamInfo { number: 5, colour: TeamColour::Blue };
    let away = TeamInfo { number: 7, colour: TeamColour::Red };
    let mut world =
        World::new(config, 9, home, away, clock, EventLog::in_memory(), &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut recorder = SharedRecorder::default();
    for (team, number) in [(0, 5), (1, 7)] {
        let identity =
            RobotIdentity { number: 1, team_number: number, generation: Generation::Gen2009, goal_keeper: false };
        let body = EngineBody::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let handles = world.add_robot(team, identity, Box::new(body), Pose::new(-1.5, 1.0, 0.0));
        let r = SharedRecorder::default();
        world.attach(handles.index, Box::new(r.clone()));
        if team == 0 {
            recorder = r;
        }
    }
    (world, recorder)
}

fn last_packet(recorder: &SharedRecorder) -> GameControlData {
    let bytes = recorder.0.borrow().game_controller_packets.last().cloned().unwrap_or_default();
    GameControlData::parse(&bytes).unwrap_or_else(|e| panic!("{e:?}"))
}

#[test]
fn game_controller_packets_follow_the_game_on_the_paused_clock() {
    let system = csbp::actor_system::paused_system();
    let states = system.block_on(async {
        let (world, recorder) = world(Clock::start());
        let world = Rc::new(RefCell::new(world));
        let mut states = Vec::new();
        for until in [0.6, 2.5, 3.7, 6.0] {
            csbp::sim::run::run(world.clone(), Some(Duration::from_secs_f64(until))).await;
            states.push(last_packet(&recorder).state);
        }
        states
    });
    assert_eq!(states, vec![State::Initial, State::Ready, State::Set, State::Playing]);
}

#[test]
fn a_goal_counts_and_the_conceding_team_kicks_off() {
    let (mut world, recorder) = world(Clock::start());
    world.run_for(5.0);
    assert_eq!(world.referee.state.phase, GamePhase::Playing);
    // Home attacks yellow (+x) in the first half: roll the ball into the yellow goal.
    world.ball = csbp::sim::ball::Ball::at(AbsolutePosition::new(2.5, 0.2));
    world.ball.kick(0.0, 2.0, 0);
    world.run_for(2.0);
    let result = world.result();
    assert_eq!(result.score, (1, 0));
    assert_eq!(result.goals.len(), 1);
    assert_eq!(result.goals[0].team, 5);
    assert_eq!(result.goals[0].scorer, Some(1), "home robot 1 touched it last");
    world.run_for(0.6);
    let packet = last_packet(&recorder);
    assert_eq!(packet.teams[0].score, 1);
    assert_eq!(packet.kick_off_team, 7);
    assert_eq!(packet.state, State::Ready);
    world.run_for(3.0);
    assert!(world.ball_in_play);
    assert_eq!(world.ball.position, AbsolutePosition::new(0.0, 0.0), "back on the centre spot");
}

#[test]
fn the_ball_over_the_touch_line_is_placed_back_on_it() {
    let (mut world, _) = world(Clock::start());
    world.run_for(5.0);
    world.ball = csbp::sim::ball::Ball::at(AbsolutePosition::new(1.0, 1.8));
    world.ball.kick(std::f64::consts::FRAC_PI_2, 1.5, 1); // the away robot touched it last
    world.run_for(0.5);
    assert!(!world.ball_in_play, "being replaced");
    world.run_for(1.5);
    assert!(world.ball_in_play);
    // Away attacks blue (−x): the ball goes 1 m back towards the away goal, i.e. to +x.
    let p = world.ball.position;
    assert!((p.y - 2.0).abs() < 1e-9 && p.x > 1.5, "placed at {p:?}");
    assert_eq!(world.result().invariant_total, 0);
}

#[test]
fn halves_swap_ends_and_the_match_finishes() {
    let (mut world, recorder) = world(Clock::start());
    assert_eq!(world.end_of(0).attacks, GoalColour::Yellow);
    world.run_for(40.0);
    assert!(!last_packet(&recorder).first_half);
    assert_eq!(world.end_of(0).attacks, GoalColour::Blue);
    world.run_for(60.0);
    assert!(world.is_over());
    assert_eq!(last_packet(&recorder).state, State::Finished);
}

#[test]
fn a_robot_leaving_the_field_is_penalised_for_a_while() {
    let (mut world, recorder) = world(Clock::start());
    world.run_for(5.0);
    world.robots[0].body.pose.position = AbsolutePosition::new(0.0, 2.9);
    world.run_for(1.0);
    assert!(world.robots[0].removed);
    let packet = last_packet(&recorder);
    assert_eq!(packet.teams[0].players[0].penalty, csbp::net::game_controller::codes::penalty::PICKUP_OR_INCAPABLE);
    world.run_for(30.0);
    assert!(!world.robots[0].removed, "back after the penalty");
    assert!(world.field.inside(world.robots[0].body.pose.position));
}

#[test]
fn the_ball_is_off_the_field_through_the_break_and_back_on_the_spot_at_set() {
    let (mut world, _) = world(Clock::start());
    // FAST: PLAYING from 4 s, the half ends at 34 s, the break lasts 2 s.
    world.run_for(34.5);
    assert_eq!(world.referee.state.phase, GamePhase::Finished, "half-time break");
    assert!(!world.ball_in_play, "the referee picked the ball up at the whistle");
    // Wherever it lies in the break (robots may walk it out in READY), it is no violation.
    world.ball = csbp::sim::ball::Ball::at(AbsolutePosition::new(0.5, 2.6));
    world.run_for(4.0);
    assert_eq!(world.referee.state.phase, GamePhase::Ready);
    world.run_for(1.0);
    assert_eq!(world.referee.state.phase, GamePhase::Set);
    assert!(world.ball_in_play);
    assert_eq!(world.ball.position, AbsolutePosition::new(0.0, 0.0));
    assert_eq!(world.result().invariant_total, 0, "{:?}", world.result().invariant_violations);
}

#[test]
fn a_ball_outside_the_field_without_a_referee_decision_is_a_violation() {
    let (mut world, _) = world(Clock::start());
    world.run_for(5.0);
    // The world takes the ball out of play behind the referee's back: nobody replaces it.
    world.ball_in_play = false;
    world.ball = csbp::sim::ball::Ball::at(AbsolutePosition::new(0.0, 2.5));
    world.run_for(1.0);
    let counts = world.invariants.counts.clone();
    assert_eq!(counts.get(csbp::sim::invariants::BALL_OUTSIDE_FIELD), Some(&50), "every tick of 1 s: {counts:?}");
}

#[test]
fn defenders_keep_out_of_the_centre_circle_until_the_kick_off_is_taken() {
    use csbp::net::game_controller::codes::penalty;
    use csbp::sim::field::AbsolutePose;
    let (mut world, recorder) = world(Clock::start());
    // PLAYING from 4 s; home (index 0, team 5) kicks off.
    world.run_for(4.1);
    assert_eq!(world.referee.state.phase, GamePhase::Playing);
    assert_eq!(last_packet(&recorder).secondary_time, 10, "the kick-off seconds count down in the packet");
    // The kick-off team may be in the circle.
    world.robots[0].body.pose = AbsolutePose::new(-0.3, 0.3, 0.0);
    world.run_for(0.5);
    assert!(!world.robots[0].removed);
    // A defender walking into the circle before the ball is touched is penalised.
    world.robots[1].body.pose = AbsolutePose::new(0.3, 0.0, std::f64::consts::PI);
    world.run_for(0.1);
    assert!(world.robots[1].removed, "defender in the centre circle at the kick-off");
    assert_eq!(world.referee.state.kick_off_violations, [0, 1]);
    world.run_for(0.5);
    let packet = last_packet(&recorder);
    assert_eq!(packet.teams[1].players[0].penalty, penalty::ILLEGAL_DEFENSE);
    assert!(packet.secondary_time > 0 && packet.secondary_time < 10);
    world.run_for(10.0);
    assert_eq!(last_packet(&recorder).secondary_time, 0, "10 s are over: the circle is free");
    assert!(world.robots[1].removed, "still penalised");
    assert_eq!(world.referee.state.kick_off_violations, [0, 1]);
}

#[test]
fn after_ten_seconds_the_centre_circle_is_free_without_a_touch() {
    use csbp::sim::field::AbsolutePose;
    let (mut world, _) = world(Clock::start());
    world.run_for(14.5);
    world.robots[1].body.pose = AbsolutePose::new(0.3, 0.0, std::f64::consts::PI);
    world.run_for(1.0);
    assert!(!world.robots[1].removed);
    assert_eq!(world.referee.state.kick_off_violations, [0, 0]);
}

#[test]
fn the_kick_off_rule_ends_when_the_kick_off_team_touches_the_ball() {
    use csbp::sim::field::AbsolutePose;
    let (mut world, recorder) = world(Clock::start());
    world.run_for(4.5);
    world.ball.kick(0.0, 0.3, 0); // the home robot (kick-off team) plays the ball
    world.run_for(0.1);
    world.robots[1].body.pose = AbsolutePose::new(0.3, 0.3, std::f64::consts::PI);
    world.run_for(1.0);
    assert!(!world.robots[1].removed, "the ball is in play for both teams");
    assert_eq!(last_packet(&recorder).secondary_time, 0);
}
