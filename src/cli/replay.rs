//! `csbp replay LOG [--viewer] [--port P]`: plays a saved event log. With `--viewer` it serves
//! the viewer page with a timeline scrubber; without, it prints the match as text.

use std::path::PathBuf;
use std::time::Duration;

use crate::log::{EventKind, MatchEvent};
use crate::replay::{player, Timeline};
use crate::viewer::hello::{team_colour, FieldGeometry, Hello, Mode, TeamInfo};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The event log (length-prefixed bincode, as `csbp sim` writes it).
    pub log: PathBuf,
    /// Serve the replay in the viewer page.
    #[arg(long)]
    pub viewer: bool,
    /// Port on 127.0.0.1 for the viewer (0: any free port).
    #[arg(long, default_value_t = 8700)]
    pub port: u16,
    /// Frames per second sent to the page.
    #[arg(long, default_value_t = 30)]
    pub fps: u32,
    /// Stop serving after this many real seconds (default: until killed).
    #[arg(long)]
    pub seconds: Option<f64>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let events = crate::log::read_log_file(&args.log)?;
    let timeline = Timeline::new(events);
    if !args.viewer {
        print_text(&timeline);
        return Ok(());
    }
    let teams = timeline
        .teams()
        .iter()
        .enumerate()
        .map(|(i, &team)| TeamInfo { team, name: format!("team {team}"), colour: team_colour(i).into() })
        .collect();
    let mut hello = Hello::new(Mode::Replay, FieldGeometry::from_defaults()?, teams);
    hello.timeline = Some(timeline.hello_timeline());
    let mut viewer = crate::viewer::serve(args.port, hello)?;
    println!(
        "viewer: {}  ({} events, {} snapshots, {:.1} s)",
        viewer.url(),
        timeline.events().len(),
        timeline.snapshot_count(),
        (timeline.end_ms - timeline.start_ms) as f64 / 1000.0
    );
    use std::io::Write;
    std::io::stdout().flush()?;
    let limit = args.seconds.filter(|s| s.is_finite() && *s >= 0.0).map(Duration::from_secs_f64);
    player::play(&timeline, &mut viewer, args.fps, limit)?;
    viewer.stop();
    Ok(())
}

/// The match as text: one line per event except the periodic samples.
fn print_text(timeline: &Timeline) {
    println!(
        "{} events, {} snapshots, {:.1} s to {:.1} s, robots {:?}",
        timeline.events().len(),
        timeline.snapshot_count(),
        timeline.start_ms as f64 / 1000.0,
        timeline.end_ms as f64 / 1000.0,
        timeline.roster()
    );
    for e in timeline.events() {
        let what = match (&e.kind, e.level) {
            (EventKind::Match(MatchEvent::Snapshot(_) | MatchEvent::GroundTruth { .. }), _) => continue,
            (EventKind::Match(MatchEvent::CameraFrame(bytes)), _) => format!("camera frame ({} bytes)", bytes.len()),
            (EventKind::Match(m), _) => format!("{m:?}"),
            (EventKind::Id(id), Some(level)) => {
                format!("{} id {}", level.name(), id.map_or("—".to_string(), |id| id.to_string()))
            }
            (kind, level) => format!("{} {kind:?}", level.map_or("", |l| l.name())),
        };
        println!("{:>9.3} s  team {:>2} robot {}  {what}", e.time_ms as f64 / 1000.0, e.team, e.robot);
    }
}
