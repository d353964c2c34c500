//! A kicked ball rolls, slows and stops where friction says: after v² / (2a).

use csbp::sim::ball::Ball;
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePosition, Field};

#[test]
fn a_kicked_ball_stops_where_friction_says() {
    let config = SimConfig::defaults().unwrap_or_else(|e| panic!("{e}"));
    let field = Field::new(&config.field);
    let mut ball = Ball::at(AbsolutePosition::new(-2.5, 0.5));
    ball.kick(0.0, 2.0, 0);
    let expected = Ball::stopping_distance(&config.ball, 2.0);
    let mut speeds = Vec::new();
    for _ in 0..500 {
        ball.step(0.02, &config.ball, &field, &[]);
        speeds.push(ball.speed());
    }
    assert!(speeds.windows(2).all(|w| w[1] <= w[0]), "it only slows down");
    assert_eq!(ball.speed(), 0.0, "it stopped");
    let travelled = ball.position.x + 2.5;
    assert!((travelled - expected).abs() < 1e-6, "travelled {travelled}, friction says {expected}");
    assert!((ball.position.y - 0.5).abs() < 1e-12);
}

#[test]
fn a_full_static_kick_reaches_about_six_metres() {
    let config = SimConfig::defaults().unwrap_or_else(|e| panic!("{e}"));
    let d = Ball::stopping_distance(&config.ball, config.ball.static_kick_speed);
    assert!((5.5..=6.5).contains(&d), "static kick {d} m");
    let short = Ball::stopping_distance(&config.ball, config.ball.dynamic_kick_speed);
    assert!(short < 1.0, "dynamic kick {short} m");
}
