//! The match report and the tournament plot: files are produced, non-empty, with the right
//! image sizes, from a short synthetic match; the numbers they show come from the log.

use crate::browser;

use std::path::{Path, PathBuf};
use std::process::Command;

use browser::png::png_size;
use browser::synthetic::{self, synthetic_match};
use csbp::report::{self, GameSummary, MatchData, TeamSummary};
use csbp::viewer::hello::FieldGeometry;
use csbp::vocabulary::ids::RoleId;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("csbp-report-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir
}

fn png(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(bytes.len() > 2_000, "{} is only {} bytes", path.display(), bytes.len());
    png_size(&bytes).unwrap_or_else(|| panic!("{} is not a PNG", path.display()))
}

fn svg(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(text.contains("<svg") && text.len() > 2_000, "{} is not a real SVG", path.display());
    text
}

#[test]
fn the_match_data_is_read_from_the_log() {
    let data = MatchData::from_events(&synthetic_match(None)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(data.roster, vec![(3, 1), (3, 2), (3, 3), (7, 1), (7, 2), (7, 3)]);
    assert_eq!((data.score(3), data.score(7)), (1, 0));
    assert_eq!(data.falls, vec![(1, synthetic::FALL_AT_MS)]);
    assert_eq!(data.standups, vec![(1, synthetic::STOOD_UP_AT_MS)]);
    assert_eq!(data.samples.len() as u64, synthetic::END_MS / 100 + 1, "one sample per ground-truth event");
    let second_half = data.samples.iter().filter(|s| !s.first_half).count();
    assert!(second_half > 150 && second_half < 200, "{second_half} samples in the second half");
    // Team 3 robot 3 was Supporter, then Striker from the swap on.
    let spans = &data.roles[2];
    let at = |t: u64| spans.iter().find(|s| s.start_ms <= t && t < s.end_ms).and_then(|s| s.role);
    assert_eq!(at(5_000), Some(RoleId::Supporter));
    assert_eq!(at(synthetic::ROLE_SWAP_AT_MS + 1), Some(RoleId::Striker));
    assert_eq!(at(1_000), None, "no role before the kick-off");
    assert_eq!(data.metrics.falls, 1);
    assert!((data.metrics.playing_seconds - 36.0).abs() < 0.2, "{}", data.metrics.playing_seconds);
}

#[test]
fn the_match_report_writes_every_picture_as_png_and_svg() {
    let dir = scratch("match");
    let field = FieldGeometry::from_defaults().unwrap_or_else(|e| panic!("{e}"));
    let files = report::match_report(&synthetic_match(None), &field, &dir).unwrap_or_else(|e| panic!("{e}"));
    assert!(files.contains(&dir.join("report.html")), "report.html not listed");
    for stem in ["trajectories_half1", "trajectories_half2", "roles", "heatmap"] {
        assert!(files.contains(&dir.join(format!("{stem}.png"))), "{stem}.png not listed");
        svg(&dir.join(format!("{stem}.svg")));
    }
    let (w, h) = png(&dir.join("trajectories_half1.png"));
    assert_eq!(w, 1200);
    // Field plus border is 7.4 × 5.4 m: the picture keeps metres square (plus label margins).
    assert!((f64::from(h) - (1140.0 * 5.4 / 7.4 + 90.0)).abs() < 2.0, "height {h}");
    assert_eq!(png(&dir.join("trajectories_half2.png")), (w, h));
    assert_eq!(png(&dir.join("roles.png")), (1200, 160 + 60 * 6));
    assert_eq!(png(&dir.join("heatmap.png")).0, 1400, "two heat maps side by side");
    assert!(!dir.join("summary.png").exists(), "no text rendered as an image: report.html has the table");
    let summary = std::fs::read_to_string(dir.join("summary.txt")).unwrap_or_default();
    assert!(summary.contains("team 3: 1   team 7: 0"), "{summary}");
    assert!(summary.contains("Falls 1, stand-ups 1"), "{summary}");
    let metrics: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("metrics.json")).unwrap_or_default())
            .unwrap_or_default();
    assert_eq!(metrics["falls"], 1);
    // Kept for people to look at.
    let artifacts = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/artifacts/report");
    let _ = std::fs::create_dir_all(&artifacts);
    for file in &files {
        if let Some(name) = file.file_name() {
            let _ = std::fs::copy(file, artifacts.join(name));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn csbp_report_reads_a_log_file_and_names_a_broken_one() {
    let dir = scratch("cli");
    let log = dir.join("match.log");
    synthetic_match(Some(&log));
    let out = dir.join("pictures");
    let run = Command::new(env!("CARGO_BIN_EXE_csbp")).arg("report").arg(&log).arg("--out").arg(&out).output();
    let run = run.unwrap_or_else(|e| panic!("csbp: {e}"));
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    assert!(String::from_utf8_lossy(&run.stdout).contains("roles.png"));
    png(&out.join("roles.png"));

    let bytes = std::fs::read(&log).unwrap_or_default();
    let broken = dir.join("broken.log");
    std::fs::write(&broken, &bytes[..bytes.len() - 3]).unwrap_or_else(|e| panic!("{e}"));
    let run = Command::new(env!("CARGO_BIN_EXE_csbp")).arg("report").arg(&broken).arg("--out").arg(&out).output();
    let run = run.unwrap_or_else(|e| panic!("csbp: {e}"));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success());
    assert!(stderr.contains("broken.log") && stderr.contains("truncated"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

fn game(name: &str, home_goals: u32, away_goals: u32, one_striker: f64) -> GameSummary {
    let team = |team, label: &str, goals, fraction| TeamSummary {
        team,
        label: label.into(),
        goals,
        one_striker_fraction: fraction,
        no_striker_max_seconds: 2.0,
        role_switches_per_robot_minute: 1.5,
        falls: goals + 1,
    };
    GameSummary {
        name: name.into(),
        home: team(3, "csbp", home_goals, one_striker),
        away: team(7, "naive", away_goals, 0.3),
        playing_seconds: 1200.0,
        invariant_violations: 0,
        report: None,
    }
}

#[test]
fn the_tournament_plot_shows_every_game() {
    let dir = scratch("tournament");
    let games = [game("seed 1", 3, 1, 0.95), game("seed 2", 0, 2, 0.9), game("seed 3", 2, 2, 0.97)];
    assert_eq!(games.iter().map(GameSummary::goal_difference).collect::<Vec<_>>(), [2, -2, 0]);
    let files = report::tournament(&games, &dir).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(files.len(), 4);
    assert_eq!(files.first(), Some(&dir.join("tournament.html")), "the page first");
    assert_eq!(png(&dir.join("tournament.png")), (1200, 1000));
    assert!(svg(&dir.join("tournament.svg")).contains("mean +0.00"));
    let back: Vec<GameSummary> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("tournament.json")).unwrap_or_default())
            .unwrap_or_default();
    assert_eq!(back, games.to_vec());
    let _ = std::fs::remove_dir_all(&dir);
}
