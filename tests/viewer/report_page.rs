//! The match report page a coach opens (`report.html`): every section is there for a short
//! seeded match, the trajectories never draw a line across a placement (checked on the data),
//! the page references nothing outside itself, a real browser renders every section; the
//! tournament page links the games' reports; the live viewer serves the report of a finished
//! match at `/report`.

use crate::browser;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use browser::http::request;
use browser::png::png_size;
use browser::synthetic::synthetic_match;
use browser::webdriver::{wait_until, Browser};
use csbp::log::{Event, EventKind, MatchEvent};
use csbp::report::data::{Placed, PlacementKind};
use csbp::report::html::SECTIONS;
use csbp::report::tracks::{MarkKind, Track};
use csbp::report::{self, GameSummary, MatchData, MatchInfo, ReportSettings, TeamSummary};
use csbp::viewer::hello::{FieldGeometry, Hello, Mode};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("csbp-report-page-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir
}

fn field() -> FieldGeometry {
    FieldGeometry::from_defaults().unwrap_or_else(|e| panic!("{e}"))
}

fn csbp(args: &[&str]) -> String {
    let run = Command::new(env!("CARGO_BIN_EXE_csbp")).args(args).output();
    let run = run.unwrap_or_else(|e| panic!("csbp: {e}"));
    assert!(run.status.success(), "csbp {args:?}: {}", String::from_utf8_lossy(&run.stderr));
    String::from_utf8_lossy(&run.stdout).to_string()
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap_or_else(|| panic!("{} is not UTF-8", p.display()))
}

/// A short seeded match as a log file, its `csbp sim --json` output, and its report directory.
fn seeded_match(dir: &Path) -> (Vec<Event>, serde_json::Value, PathBuf) {
    let log = dir.join("match.log");
    let json = csbp(&["sim", "--seed", "3", "--duration", "150", "--log", path(&log), "--json"]);
    let json: serde_json::Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}"));
    let out = dir.join("report");
    let printed = csbp(&["report", path(&log), "--out", path(&out), "--seed", "3"]);
    let page = out.join("report.html");
    assert!(printed.contains(&format!("report: {}", page.display())), "the page's path is printed: {printed}");
    let events = csbp::log::read_log_file(&log).unwrap_or_else(|e| panic!("{e}"));
    (events, json, page)
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every attribute value or CSS reference that would load something from outside the page.
fn external_references(html: &str) -> Vec<String> {
    let lower = html.to_lowercase();
    let mut found = Vec::new();
    for needle in [
        "<script", "<link", "<img", "<iframe", "<object", "<embed", "@import", "url(", "src=", "http:", "https:",
        "//cdn",
    ] {
        if lower.contains(needle) {
            found.push(needle.to_string());
        }
    }
    // Links may only jump within the page.
    for (k, _) in lower.match_indices("href=\"") {
        let target = &lower[k + 6..];
        if !target.starts_with('#') {
            found.push(target.chars().take(40).collect());
        }
    }
    found
}

/// No segment of any track joins two samples across a placement of its object, or moves faster
/// than a robot can walk.
fn check_no_line_across_placements(data: &MatchData, settings: &ReportSettings) {
    let objects: Vec<Placed> = (0..data.roster.len()).map(Placed::Robot).chain([Placed::Ball]).collect();
    for &what in &objects {
        let times: Vec<u64> = data.placements.iter().filter(|p| p.what == what).map(|p| p.time_ms).collect();
        for first_half in [true, false] {
            let track = Track::of(data, what, first_half, settings);
            for segment in &track.segments {
                for pair in segment.windows(2) {
                    let (a, b) = (pair[0], pair[1]);
                    for &t in &times {
                        assert!(
                            !(a.time_ms < t && t < b.time_ms),
                            "{what:?}: a line from {} ms to {} ms spans the placement at {t} ms",
                            a.time_ms,
                            b.time_ms
                        );
                    }
                    if what != Placed::Ball {
                        let speed = (a.x - b.x).hypot(a.y - b.y) / ((b.time_ms - a.time_ms).max(1) as f64 / 1000.0);
                        assert!(speed <= settings.jump_speed_m_s, "{what:?}: {speed:.1} m/s at {} ms", b.time_ms);
                    }
                }
            }
        }
    }
}

#[test]
fn the_report_of_a_short_seeded_match_has_every_section_and_nothing_external() {
    let dir = scratch("seeded");
    let (events, json, page) = seeded_match(&dir);
    let html = read(&page);
    for (id, heading) in SECTIONS {
        assert!(html.contains(&format!("<section id=\"{id}\">")), "section {id} missing");
        assert!(html.contains(&format!("<h2>{heading}</h2>")), "heading {heading} missing");
    }
    let hash = json["log_hash"].as_str().unwrap_or_else(|| panic!("no log_hash in {json}"));
    assert!(html.contains(&format!("id=\"log-hash\">{hash}<")), "the header shows the log hash {hash}");
    assert!(html.contains("<th>seed</th><td class=\"text\">3</td>"), "the header shows the seed");
    assert!(html.contains("StrikerTwoWings") && html.contains("StrikerWingSupporter"), "the strategies");
    let robot_rows = html.matches("<tr><td><span class=\"swatch\"").count();
    assert!(robot_rows >= 6 + 2, "six robot rows and two team rows: {robot_rows}");
    assert_eq!(external_references(&html), Vec::<String>::new(), "the page loads nothing from outside");
    assert!(!html.contains("summary.png"), "no text-as-image");
    assert!(!page.with_file_name("summary.png").exists(), "summary.png is gone (the page has the table)");

    // The trajectories of the real match: no line across any placement, no jump drawn.
    let data = MatchData::from_events(&events).unwrap_or_else(|e| panic!("{e}"));
    assert!(data.placements.iter().any(|p| p.kind == PlacementKind::BallPlaced), "the ball is placed at kick-off");
    check_no_line_across_placements(&data, &ReportSettings::default());
    keep_artifact(&page, "report-seeded.html");
    let _ = std::fs::remove_dir_all(&dir);
}

fn keep_artifact(file: &Path, name: &str) {
    let artifacts = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/artifacts");
    let _ = std::fs::create_dir_all(&artifacts);
    let _ = std::fs::copy(file, artifacts.join(name));
}

/// The synthetic match with placements added: team 7 robot 2 penalised (off the field) from
/// 12.05 s to 14.05 s and put back on the touch line; the ball out at 30.05 s and placed on the
/// centre spot at 31.05 s; team 3 robot 1 carried 2 m at 25 s without any event.
fn match_with_placements() -> Vec<Event> {
    const REMOVED_MS: u64 = 12_050;
    const RETURNED_MS: u64 = 14_050;
    const OUT_MS: u64 = 30_050;
    const PLACED_MS: u64 = 31_050;
    let at = |time_ms, team, robot, event| Event { time_ms, team, robot, level: None, kind: EventKind::Match(event) };
    let mut events = Vec::new();
    for mut event in synthetic_match(None) {
        let t = event.time_ms;
        if let EventKind::Match(MatchEvent::GroundTruth { ball, robots }) = &mut event.kind {
            if (REMOVED_MS..RETURNED_MS).contains(&t) {
                robots[4] = (0, 400, 0);
            } else if (RETURNED_MS..20_000).contains(&t) {
                robots[4] = (150, -200, 1571);
            }
            if (25_000..27_000).contains(&t) {
                robots[0].0 += 200;
            }
            if (OUT_MS..PLACED_MS).contains(&t) {
                *ball = (310, 50);
            } else if t >= PLACED_MS {
                *ball = (0, 0);
            }
        }
        let inserted = [
            (REMOVED_MS, 7, 2, MatchEvent::Penalised),
            (RETURNED_MS, 7, 2, MatchEvent::Unpenalised),
            (OUT_MS, 0, 0, MatchEvent::BallOut),
            (PLACED_MS, 0, 0, MatchEvent::BallPlaced { x_cm: 0, y_cm: 0 }),
        ];
        for (when, team, robot, placed) in inserted {
            if t > when && events.last().is_some_and(|e: &Event| e.time_ms <= when) {
                events.push(at(when, team, robot, placed));
            }
        }
        events.push(event);
    }
    events
}

#[test]
fn trajectories_break_at_every_placement_and_teleport() {
    let events = match_with_placements();
    let data = MatchData::from_events(&events).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(data.placements.len(), 4, "{:?}", data.placements);
    let settings = ReportSettings::default();
    check_no_line_across_placements(&data, &settings);

    let robot = Track::of(&data, Placed::Robot(4), true, &settings);
    let kinds: Vec<MarkKind> = robot.marks.iter().map(|m| m.kind).collect();
    assert_eq!(kinds, [MarkKind::Start, MarkKind::Removed, MarkKind::Returned, MarkKind::End], "{:?}", robot.marks);
    assert_eq!(robot.segments.len(), 2, "one line before the penalty, one after");
    assert!(robot.points().all(|p| p.y < 3.5), "no point off the field while penalised");
    let returned = robot.marks.iter().find(|m| m.kind == MarkKind::Returned).map(|m| (m.at.x, m.at.y));
    assert_eq!(returned, Some((1.5, -2.0)), "the return is marked where the robot was put");

    let ball = Track::of(&data, Placed::Ball, false, &settings);
    let kinds: Vec<MarkKind> = ball.marks.iter().map(|m| m.kind).collect();
    assert!(kinds.contains(&MarkKind::BallOut) && kinds.contains(&MarkKind::BallPlaced), "{kinds:?}");

    let carried = Track::of(&data, Placed::Robot(0), false, &settings);
    let jumps = carried.marks.iter().filter(|m| m.kind == MarkKind::Jump).count();
    assert_eq!(jumps, 2, "carried away and back: two jumps, no line: {:?}", carried.marks);

    // Without the breaks the same data would draw lines across: the check above is not empty.
    let unbroken = ReportSettings { jump_speed_m_s: 50.0, ..settings };
    let lines = Track::of(&data, Placed::Robot(0), false, &unbroken).segments.len();
    assert_eq!(lines, 1, "a carried robot is one line only when jumps are allowed");
}

#[test]
fn the_synthetic_report_shows_its_numbers_in_html_tables() {
    let dir = scratch("synthetic");
    let info = MatchInfo { seed: Some(42), names: vec![(3, "home side".into()), (7, "away <side>".into())] };
    let files = report::match_report_with(&synthetic_match(None), &field(), &info, &ReportSettings::default(), &dir)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(files.first(), Some(&dir.join("report.html")), "the page comes first");
    let html = read(&dir.join("report.html"));
    assert!(html.contains("team 3 (home side) 1 : 0 team 7 (away &lt;side&gt;)"), "title with escaped names");
    assert!(html.contains("<th>seed</th><td class=\"text\">42</td>"));
    // The goal on the match clock (0:15) by team 3's robot 3.
    assert!(html.contains("<b>0:15</b> team 3 (home side) by #3 → 1 : 0</li>"), "the goal list");
    // The robot table: team 3 #2 fell once, stood up once, down 3 s.
    assert!(html.contains("team 3 #2</td><td>0</td><td>1</td><td>1</td><td>3.0 s</td>"), "robot row");
    // Both halves have one trajectory panel per robot and one for the ball.
    assert_eq!(html.matches("class=\"panel trajectory\"").count(), 14);
    assert_eq!(external_references(&html), Vec::<String>::new());
    keep_artifact(&dir.join("report.html"), "report-synthetic.html");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_browser_renders_every_section_of_the_page() -> anyhow::Result<()> {
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scripts/install-browser.sh");
    let status = Command::new("bash").arg(script).status()?;
    anyhow::ensure!(status.success(), "scripts/install-browser.sh failed: {status}");
    let dir = scratch("browser");
    report::match_report(&synthetic_match(None), &field(), &dir)?;
    let profile = dir.join("profile");
    std::fs::create_dir_all(&profile)?;
    let browser = Browser::start(&profile, 1300, 1000)?;
    browser.goto(&format!("file://{}", dir.join("report.html").display()))?;
    wait_until(Duration::from_secs(10), || Ok(browser.eval("return document.readyState;")? == "complete"))?;
    for (id, heading) in SECTIONS {
        let shown = browser.eval(&format!(
            "const s = document.getElementById('{id}'); if (!s) return null; const r = s.getBoundingClientRect(); \
             const h = s.querySelector('h2'); \
             const drawn = [...s.querySelectorAll('svg, table')].filter(e => e.getBoundingClientRect().width > 100 \
                && e.getBoundingClientRect().height > 20).length; \
             return [r.width, r.height, h ? h.textContent : '', drawn];"
        ))?;
        let width = shown[0].as_f64().unwrap_or(0.0);
        let height = shown[1].as_f64().unwrap_or(0.0);
        assert!(width > 600.0 && height > 60.0, "section {id} is not laid out: {shown}");
        assert_eq!(shown[2], heading, "section {id} heading");
        assert!(shown[3].as_u64().unwrap_or(0) >= 1, "section {id} shows no picture or table: {shown}");
    }
    // The field pictures are drawn: 14 trajectory panels with lines, two heat maps with cells.
    let lines = browser.eval("return document.querySelectorAll('#trajectories polyline').length;")?;
    assert!(lines.as_u64().unwrap_or(0) >= 14, "trajectory lines: {lines}");
    let cells = browser.eval("return document.querySelectorAll('#heatmap rect[fill-opacity]').length;")?;
    assert!(cells.as_u64().unwrap_or(0) > 10, "heat map cells: {cells}");
    let shot = browser.screenshot()?;
    assert!(png_size(&shot).is_some(), "a screenshot");
    let artifacts = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/artifacts");
    std::fs::create_dir_all(&artifacts)?;
    std::fs::write(artifacts.join("report-page.png"), shot)?;
    drop(browser);
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}

fn game(seed: u64, home_goals: u32, away_goals: u32, link: Option<&str>) -> GameSummary {
    let team = |team, label: &str, goals| TeamSummary {
        team,
        label: label.into(),
        goals,
        one_striker_fraction: 0.9,
        no_striker_max_seconds: 2.0,
        role_switches_per_robot_minute: 1.5,
        falls: 2,
    };
    GameSummary {
        name: format!("seed {seed}"),
        home: team(3, "csbp", home_goals),
        away: team(7, "naive", away_goals),
        playing_seconds: 1200.0,
        invariant_violations: 0,
        report: link.map(String::from),
    }
}

#[test]
fn the_tournament_page_sorts_the_games_and_links_their_reports() {
    let games = [
        game(1, 1, 1, Some("seed-1/report.html")),
        game(2, 3, 0, Some("seed-2/report.html")),
        game(3, 0, 2, None),
        game(4, 2, 1, Some("seed-4/report.html")),
    ];
    let page = report::html::tournament::tournament_page(&games);
    let order: Vec<usize> = ["seed 2", "seed 4", "seed 1", "seed 3"]
        .iter()
        .map(|name| page.find(&format!("<tr><td>{name}</td>")).unwrap_or_else(|| panic!("{name} missing")))
        .collect();
    assert!(order.windows(2).all(|w| w[0] < w[1]), "sorted by goal difference, best first: {order:?}");
    assert!(page.contains(r#"<a href="seed-2/report.html">report</a>"#));
    // One bar per goal difference from −2 to +3, with the number of games on it.
    assert_eq!(page.matches("class=\"bar\"").count(), 6);
    assert!(page.contains("1 games with goal difference +3"));
    assert!(page.contains("<td>+0.50</td>"), "mean goal difference");
}

#[test]
fn csbp_tournament_report_writes_every_game_and_links_them() {
    let dir = scratch("tournament");
    let out = dir.join("tour");
    let printed = csbp(&["tournament", "--games", "2", "--duration", "60", "--threads", "2", "--report", path(&out)]);
    let page = out.join("tournament.html");
    assert!(printed.contains(&format!("report: {}", page.display())), "{printed}");
    let html = read(&page);
    for seed in [1, 2] {
        let link = format!("seed-{seed}/report.html");
        assert!(html.contains(&format!("href=\"{link}\"")), "links {link}");
        let game = read(&out.join(&link));
        assert!(game.contains(&format!("<th>seed</th><td class=\"text\">{seed}</td>")), "game {seed} knows its seed");
        assert!(game.contains("(two_wings)") || game.contains("team 11"), "team names in game {seed}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_viewer_serves_the_report_once_the_match_is_over() -> anyhow::Result<()> {
    let viewer = csbp::viewer::serve(0, Hello::new(Mode::Live, field(), Vec::new()))?;
    let (status, body) = request("GET", viewer.port, "/report", None)?;
    assert_eq!(status, 404, "no report before the match ends: {body}");
    let html =
        report::report_html(&synthetic_match(None), &field(), &MatchInfo::default(), &ReportSettings::default())?;
    viewer.set_report(html.clone());
    let (status, body) = request("GET", viewer.port, "/report", None)?;
    assert_eq!(status, 200);
    assert_eq!(body, html, "the whole page");
    let (_, index) = request("GET", viewer.port, "/", None)?;
    assert!(index.contains("id=\"report-link\" href=\"/report\""), "the page links the report");
    viewer.stop();
    Ok(())
}
