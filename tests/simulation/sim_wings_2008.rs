//! The 2008 wings without localisation (R-BEH-7, seed §4.2.1): their support points are in the
//! body frame, so in a 2008 match they walk while they support, instead of waiting for a pose
//! they never get.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Duration;

use crate::common;

use common::matches::{behavior_at, quick_sim, team};
use csbp::sim::run::Flow;
use csbp::sim::world::World;
use csbp::simulated_match::play::{play_live, MatchSetup, Observer};
use csbp::vocabulary::ids::BehaviorId;

/// (time ms, robot number, x, y) of one robot at one instant.
type Sample = (u64, u8, f64, f64);

/// Team number of `configs/two_wings_2008`.
const TEAM_2008: u8 = 15;

#[test]
fn the_2008_wings_walk_while_they_support() -> anyhow::Result<()> {
    let setup = MatchSetup {
        home: team("two_wings_2008", &[1, 2, 3]),
        away: team("naive", &[]),
        sim: quick_sim(120.0),
        seed: 5,
        faults: Vec::new(),
        limit: Some(Duration::from_secs(100)),
        log_file: None,
        vision_file: None,
        keep_events: true,
    };
    // Every 100 ms: (time, robot number, x, y) of each 2008 robot.
    let samples: Rc<RefCell<Vec<Sample>>> = Rc::default();
    let recorded = Rc::clone(&samples);
    let outcome = play_live(
        &setup,
        Box::new(move |_world: &World, _robots| -> anyhow::Result<Observer> {
            Ok(Box::new(move |world: &mut World| {
                let now = world.now_ms();
                if now % 100 == 0 {
                    for robot in world.robots.iter().filter(|r| r.identity.team_number == TEAM_2008) {
                        let p = robot.body.pose.position;
                        recorded.borrow_mut().push((now, robot.identity.number, p.x, p.y));
                    }
                }
                Flow::Continue
            }))
        }),
    )?;
    let events = outcome.events.unwrap_or_default();
    // The path each robot walked while its behaviour was SupportLeft / SupportRight.
    let mut supporting_path = [0.0f64; 4];
    let mut supporting_time = [0.0f64; 4];
    let samples = samples.borrow();
    for number in 1..=3u8 {
        let mine: Vec<_> = samples.iter().filter(|s| s.1 == number).collect();
        for pair in mine.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let supporting = matches!(
                behavior_at(&events, TEAM_2008, number, a.0),
                Some(BehaviorId::SupportLeft | BehaviorId::SupportRight)
            );
            if supporting {
                supporting_path[usize::from(number)] += (b.2 - a.2).hypot(b.3 - a.3);
                supporting_time[usize::from(number)] += (b.0 - a.0) as f64 / 1000.0;
            }
        }
    }
    let total_time: f64 = supporting_time.iter().sum();
    let total_path: f64 = supporting_path.iter().sum();
    eprintln!("2008 wings: supporting {supporting_time:?} s, walked {supporting_path:?} m");
    assert!(total_time > 20.0, "the 2008 team had wings for a while: {supporting_time:?} s");
    assert!(total_path > 3.0, "the wings walked {total_path:.2} m in {total_time:.0} s of supporting");
    Ok(())
}
