use std::path::Path;
use std::time::Duration;

use csbp::arena::play::{play, MatchSetup};
use csbp::config::load_team;
use csbp::sim::config::SimConfig;

#[test]
fn probe() {
    for (shot, seed) in [(1.5, 1), (3.0, 1), (5.0, 1), (5.0, 2)] {
        let mut home = load_team(Path::new("configs/two_wings/team.toml")).expect("home");
        for r in home.robots.iter_mut() { r.planning.role.shot_distance_m = shot; }
        let away = load_team(Path::new("configs/naive/team.toml")).expect("away");
        let setup = MatchSetup { home, away, sim: SimConfig::defaults().expect("sim"), seed, faults: vec![], limit: Some(Duration::from_secs(400)), log_file: None, keep_events: false };
        let o = play(&setup).expect("match");
        println!("shot {shot} seed {seed}: {:?} playing {:.0} one {:.2}", o.result.score, o.metrics.playing_seconds, o.metrics.teams[0].one_striker_fraction);
    }
}
