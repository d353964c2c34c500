//! End to end in a real browser: headless Debian Chromium (through chromedriver) against the
//! live viewer on localhost. Installs chromium and chromium-driver when missing
//! (scripts/install-browser.sh). Screenshots are kept under target/artifacts/.

use crate::browser;

use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use anyhow::{anyhow, Context};
use browser::http::request;
use browser::png::png_size;
use browser::webdriver::{wait_until, Browser};
use serde_json::Value;

/// The program serving the viewer, and its arguments: the simulated match of the default
/// teams (home `two_wings`, team 11; away `wing_supporter`, team 12). It prints `viewer: <url>`.
const VIEWER_COMMAND: [&str; 4] = ["sim", "--viewer", "--port", "0"];
const HOME: u64 = 11;
const AWAY: u64 = 12;

struct Served {
    child: Child,
    port: u16,
}

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start_viewer() -> anyhow::Result<Served> {
    start_csbp(&VIEWER_COMMAND)
}

/// Runs csbp with `args` and waits for its `viewer: <url>` line.
fn start_csbp<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> anyhow::Result<Served> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_csbp"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .context("start csbp")?;
    let stdout = child.stdout.take().ok_or_else(|| anyhow!("no stdout"))?;
    let mut served = Served { child, port: 0 };
    for line in BufReader::new(stdout).lines() {
        let line = line?;
        if let Some(rest) = line.strip_prefix("viewer: ") {
            let url = rest.split_whitespace().next().unwrap_or("");
            let port = url.trim_end_matches('/').rsplit(':').next().and_then(|p| p.parse().ok());
            served.port = port.ok_or_else(|| anyhow!("bad viewer url {url}"))?;
            return Ok(served);
        }
    }
    Err(anyhow!("csbp ended without printing the viewer url"))
}

fn install_browser() -> anyhow::Result<()> {
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scripts/install-browser.sh");
    let status = Command::new("bash").arg(script).status().context("run scripts/install-browser.sh")?;
    anyhow::ensure!(status.success(), "scripts/install-browser.sh failed: {status}");
    Ok(())
}

/// The frame the simulation last reported, from the viewer's JSON endpoint.
fn reported_frame(port: u16) -> anyhow::Result<Value> {
    let (status, body) = request("GET", port, "/api/frame", None)?;
    anyhow::ensure!(status == 200, "/api/frame: HTTP {status}: {body}");
    Ok(serde_json::from_str(&body)?)
}

fn team_strategy(frame: &Value, team: u64) -> Value {
    frame["teams"]
        .as_array()
        .and_then(|t| t.iter().find(|t| t["team"] == team))
        .map_or(Value::Null, |t| t["strategy"].clone())
}

fn positions(browser: &Browser) -> anyhow::Result<Vec<(f64, f64)>> {
    let value = browser.eval("return window.csbpViewer.frame.robots.map(r => [r.x, r.y]);")?;
    let list = value.as_array().ok_or_else(|| anyhow!("robots: {value}"))?;
    Ok(list.iter().map(|p| (p[0].as_f64().unwrap_or(f64::NAN), p[1].as_f64().unwrap_or(f64::NAN))).collect())
}

#[test]
fn the_page_streams_frames_and_switches_strategy() -> anyhow::Result<()> {
    install_browser()?;
    let artifacts = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/artifacts");
    std::fs::create_dir_all(&artifacts)?;
    let profile = std::env::temp_dir().join(format!("csbp-viewer-profile-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&profile);
    std::fs::create_dir_all(&profile)?;

    let served = start_viewer()?;
    let browser = Browser::start(&profile, 1400, 900)?;
    browser.goto(&format!("http://127.0.0.1:{}/", served.port))?;

    // The page loads and the WebSocket streams frames.
    assert_eq!(browser.eval("return document.title;")?, "csbp viewer");
    wait_until(Duration::from_secs(10), || {
        Ok(browser.eval("return window.csbpViewer.framesReceived;")?.as_u64().unwrap_or(0) >= 15)
    })
    .context("the page received no frames")?;
    let errors = browser.eval("return window.csbpViewer.errors;")?;
    assert_eq!(errors, Value::Array(vec![]), "decoding errors on the page");
    assert_eq!(browser.eval("return window.csbpViewer.frame.robots.length;")?, 6);

    // The robots stand in their kick-off positions during most of READY: run the match faster
    // from the page until it plays.
    browser.click("#speed-x8")?;
    wait_until(Duration::from_secs(20), || Ok(browser.eval("return window.csbpViewer.frame.phase;")? == "PLAYING"))
        .context("the match never reached PLAYING at ×8")?;
    assert_eq!(browser.eval("return window.csbpViewer.frame.speed;")?, "×8", "the page shows the speed it asked for");

    // Robot positions change between two screenshots.
    let first = browser.screenshot()?;
    let before = positions(&browser)?;
    std::thread::sleep(Duration::from_millis(1200));
    let second = browser.screenshot()?;
    let after = positions(&browser)?;
    std::fs::write(artifacts.join("viewer_browser_1.png"), &first)?;
    std::fs::write(artifacts.join("viewer_browser_2.png"), &second)?;
    let viewport = browser.eval("return [window.innerWidth, window.innerHeight];")?;
    let viewport = (viewport[0].as_u64().unwrap_or(0) as u32, viewport[1].as_u64().unwrap_or(0) as u32);
    assert_eq!(png_size(&first), Some(viewport), "the screenshot is a PNG of the viewport");
    assert!(viewport.0 >= 1000 && viewport.1 >= 600, "viewport {viewport:?}");
    assert_ne!(first, second, "the two screenshots are the same picture");
    let moved = before.iter().zip(&after).map(|(a, b)| (a.0 - b.0).hypot(a.1 - b.1)).fold(0.0, f64::max);
    assert!(moved > 0.05, "no robot moved more than 5 cm between the screenshots ({moved} m)");

    // Frames carry each robot's ball belief (drawn when the toggle is on), the head pan the
    // field of view follows, and the team packets delivered since the previous frame.
    browser.click("#show-beliefs")?;
    assert_eq!(browser.eval("return document.getElementById('show-beliefs').checked;")?, true);
    wait_until(Duration::from_secs(10), || {
        Ok(browser.eval(
            "const v = window.csbpViewer, f = v.frame; return f.robots.some(r => r.belief) && \
             f.robots.some(r => Math.abs(r.pan) > 0.01) && v.packets.some(p => p.receivers > 0);",
        )? == true)
    })
    .context("no ball beliefs, head pan or delivered packets in the frames")?;
    std::fs::write(artifacts.join("viewer_browser_beliefs.png"), browser.screenshot()?)?;

    // Dragging from a robot pushes it that way: the simulation takes the push with the
    // direction of the drag (its fault comes back to the page as an alarm line).
    let pushed = browser.eval(&format!(
        "const v = window.csbpViewer, r = v.frame.robots.find(r => r.team === {HOME} && r.id === 2);
         const from = v.clientOf(r.x, r.y), to = v.clientOf(r.x, r.y + 0.5);
         const canvas = document.getElementById('field');
         canvas.dispatchEvent(new MouseEvent('mousedown', {{clientX: from.x, clientY: from.y, bubbles: true}}));
         canvas.dispatchEvent(new MouseEvent('mousemove', {{clientX: to.x, clientY: to.y, bubbles: true}}));
         window.dispatchEvent(new MouseEvent('mouseup', {{clientX: to.x, clientY: to.y, bubbles: true}}));
         return v.pushesSent;"
    ))?;
    assert_eq!(pushed, 1, "the drag sent one push");
    wait_until(Duration::from_secs(5), || {
        Ok(browser
            .eval("return window.csbpViewer.alarms.some(a => /push 11:2 towards (8[7-9]|9[0-3])°/.test(a.text));")?
            == true)
    })
    .context("the simulation did not take the push towards 90° (+y)")?;

    // Each team's strategy menu shows what that team plays (the away team plays
    // StrikerWingSupporter, not the menu's first entry).
    wait_until(Duration::from_secs(5), || {
        Ok(browser.eval(
            "const v = window.csbpViewer; return v.frame.teams.length === 2 && v.frame.teams.every(t => { \
             const s = document.getElementById('strategy-select-' + t.team); \
             return s && v.hello.strategies[Number(s.value)].label === t.strategy; });",
        )? == true)
    })
    .context("a team's strategy menu does not show the strategy it plays")?;

    // Pressing the strategy-switch control changes the strategy the simulation reports.
    let was = team_strategy(&reported_frame(served.port)?, HOME);
    assert_eq!(was, serde_json::json!({"StrikerTwoWings": {"goalkeeper": false}}));
    let naive = browser.eval("return window.csbpViewer.hello.strategies.findIndex(s => s.value === 'Naive');")?;
    browser.click(&format!("#strategy-select-{HOME} option[value=\"{}\"]", naive.as_i64().unwrap_or(-1)))?;
    browser.click(&format!("#switch-{HOME}"))?;
    wait_until(Duration::from_secs(5), || Ok(team_strategy(&reported_frame(served.port)?, HOME) == "Naive"))
        .context("the simulation never reported the new strategy")?;
    let frame = reported_frame(served.port)?;
    let strategies: Vec<&Value> = frame["robots"]
        .as_array()
        .map_or(vec![], |r| r.iter().filter(|r| r["team"] == HOME).map(|r| &r["ids"]["strategy"]).collect());
    assert!(
        strategies.len() == 3 && strategies.iter().all(|s| *s == "Naive"),
        "home robots' strategies after the switch: {strategies:?}"
    );
    assert_eq!(
        team_strategy(&frame, AWAY),
        serde_json::json!({"StrikerWingSupporter": {"goalkeeper": false}}),
        "team 2 untouched"
    );
    wait_until(Duration::from_secs(5), || {
        Ok(browser
            .eval(&format!("return document.getElementById('strategy-{HOME}').textContent;"))?
            .as_str()
            .unwrap_or("")
            .contains("Naive"))
    })
    .context("the page does not show the new strategy")?;
    std::fs::write(artifacts.join("viewer_browser_switched.png"), browser.screenshot()?)?;
    drop(browser);
    let _ = std::fs::remove_dir_all(&profile);
    Ok(())
}

#[test]
fn a_saved_log_replays_in_the_page_with_a_working_timeline() -> anyhow::Result<()> {
    install_browser()?;
    let dir = std::env::temp_dir().join(format!("csbp-replay-browser-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("profile"))?;
    let log = dir.join("match.log");
    browser::synthetic::synthetic_match(Some(&log));
    let served = start_csbp(&[
        std::ffi::OsStr::new("replay"),
        log.as_os_str(),
        std::ffi::OsStr::new("--viewer"),
        std::ffi::OsStr::new("--port"),
        std::ffi::OsStr::new("0"),
    ])?;
    let browser = Browser::start(&dir.join("profile"), 1400, 900)?;
    browser.goto(&format!("http://127.0.0.1:{}/", served.port))?;
    wait_until(Duration::from_secs(10), || {
        Ok(browser.eval("return window.csbpViewer.framesReceived;")?.as_u64().unwrap_or(0) >= 5)
    })
    .context("the replay page received no frames")?;
    assert_eq!(browser.eval("return window.csbpViewer.hello.mode;")?, "replay");
    assert_eq!(browser.eval("return document.getElementById('timelinebox').hidden;")?, false);
    let marks = browser.eval("return document.querySelectorAll('#marks span.goal').length;")?;
    assert_eq!(marks, 1, "the goal is marked on the timeline");
    assert_eq!(browser.eval("return document.querySelectorAll('#robots-3 button').length;")?, 0, "no live controls");

    // Pause, then drag the scrubber to 30 s: the page shows the second half, 1:0.
    browser.click("#speed-pause")?;
    browser.eval(
        "const t = document.getElementById('timeline'); t.value = 30000; t.dispatchEvent(new Event('change')); return 0;",
    )?;
    wait_until(Duration::from_secs(5), || Ok(browser.eval("return window.csbpViewer.frame.time_ms;")? == 30_000))
        .context("the seek did not reach the page")?;
    let state = browser.eval(
        "const f = window.csbpViewer.frame; return [f.first_half, f.teams[0].score, f.speed, f.robots[2].role];",
    )?;
    assert_eq!(state, serde_json::json!([false, 1, "paused", "Supporter"]));
    std::fs::write(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/artifacts/viewer_replay.png"),
        browser.screenshot()?,
    )?;
    // Back to before the goal.
    browser.eval("const t = document.getElementById('timeline'); t.value = 9000; t.dispatchEvent(new Event('change')); return 0;")?;
    wait_until(Duration::from_secs(5), || Ok(browser.eval("return window.csbpViewer.frame.time_ms;")? == 9_000))?;
    let state = browser
        .eval("const f = window.csbpViewer.frame; return [f.first_half, f.teams[0].score, f.robots[1].fallen];")?;
    assert_eq!(state, serde_json::json!([true, 0, true]));
    drop(browser);
    drop(served);
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}

#[test]
fn a_clicked_robot_shows_its_camera_and_the_localisation_layer_draws() -> anyhow::Result<()> {
    install_browser()?;
    let artifacts = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/artifacts");
    std::fs::create_dir_all(&artifacts)?;
    let profile = std::env::temp_dir().join(format!("csbp-viewer-camera-profile-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&profile);
    std::fs::create_dir_all(&profile)?;
    let served = start_csbp(&["sim", "--viewer", "--port", "0", "--perception", "rendered"])?;
    let browser = Browser::start(&profile, 1400, 900)?;
    browser.goto(&format!("http://127.0.0.1:{}/", served.port))?;
    wait_until(Duration::from_secs(10), || {
        Ok(browser.eval("return window.csbpViewer.framesReceived;")?.as_u64().unwrap_or(0) >= 5)
    })
    .context("the page received no frames")?;
    // A click on the robot where the page draws it.
    browser.eval(&format!(
        "const v = window.csbpViewer, r = v.frame.robots.find(r => r.team === {HOME} && r.id === 1);
         const at = v.clientOf(r.x, r.y);
         document.getElementById('field').dispatchEvent(new MouseEvent('click', {{clientX: at.x, clientY: at.y, bubbles: true}}));
         return true;"
    ))?;
    assert_eq!(browser.eval("return window.csbpViewer.selected;")?, serde_json::json!({"team": HOME, "id": 1}));
    wait_until(Duration::from_secs(20), || {
        Ok(browser.eval("const c = window.csbpViewer.camera; return !!(c && c.available);")? == true)
    })
    .context("the camera panel never showed an image")?;
    assert_eq!(browser.eval("return document.getElementById('camerabox').hidden;")?, false);
    let size = browser.eval("const c = document.getElementById('camera'); return [c.width, c.height];")?;
    assert_eq!(size, serde_json::json!([320, 240]), "the canvas has the camera's resolution");
    let note = browser.eval("return document.getElementById('camera-note').textContent;")?;
    assert!(note.as_str().unwrap_or("").contains("line points"), "{note}");
    browser.click("#show-localisation")?;
    wait_until(Duration::from_secs(10), || {
        Ok(browser.eval("return window.csbpViewer.frame.robots.some(r => r.pose_belief);")? == true)
    })
    .context("no pose belief in the page's frames")?;
    std::fs::write(artifacts.join("viewer_browser_camera.png"), browser.screenshot()?)?;
    assert_eq!(browser.eval("return window.csbpViewer.errors;")?, Value::Array(vec![]));
    drop(browser);
    let _ = std::fs::remove_dir_all(&profile);
    Ok(())
}
