//! A minimal W3C WebDriver client for chromedriver driving headless Debian Chromium.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{anyhow, bail, Context};
use serde_json::{json, Value};

use super::http::request;

const ELEMENT_KEY: &str = "element-6066-11e4-a52e-4f735466cecf";

/// Flags headless Chromium needs on this machine.
pub const CHROMIUM_FLAGS: [&str; 5] =
    ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--no-first-run"];

pub struct Browser {
    driver: Child,
    port: u16,
    session: String,
}

/// The port in chromedriver's `ChromeDriver was started successfully on port N.` line.
fn started_on(line: &str) -> Option<u16> {
    let (_, rest) = line.split_once("started successfully on port ")?;
    rest.trim().trim_end_matches('.').parse().ok()
}

impl Browser {
    /// Starts chromedriver and a headless Chromium session with a new empty profile.
    pub fn start(profile: &Path, width: u32, height: u32) -> anyhow::Result<Browser> {
        // Port 0: chromedriver listens on a port the OS assigns and prints it.
        let mut driver = Command::new("chromedriver")
            .arg("--port=0")
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .context("start chromedriver (scripts/install-browser.sh installs it)")?;
        let Some(stdout) = driver.stdout.take() else {
            let _ = driver.kill();
            bail!("no stdout of chromedriver");
        };
        // Keep reading, so chromedriver never blocks on a full pipe.
        let (lines_tx, lines_rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                let _ = lines_tx.send(line);
            }
        });
        let deadline = Instant::now() + Duration::from_secs(15);
        let mut port = None;
        while let (None, Some(left)) = (port, deadline.checked_duration_since(Instant::now())) {
            match lines_rx.recv_timeout(left) {
                Ok(line) => port = started_on(&line),
                Err(_) => break,
            }
        }
        let Some(port) = port else {
            let _ = driver.kill();
            let _ = driver.wait();
            bail!("chromedriver did not print the port it listens on within 15 s");
        };
        let mut browser = Browser { driver, port, session: String::new() };
        wait_until(Duration::from_secs(15), || Ok(request("GET", port, "/status", None).is_ok()))
            .context("chromedriver did not come up")?;
        let mut args: Vec<String> = CHROMIUM_FLAGS.iter().map(|s| s.to_string()).collect();
        args.push(format!("--user-data-dir={}", profile.display()));
        args.push(format!("--window-size={width},{height}"));
        let binary = ["/usr/bin/chromium", "/usr/lib/chromium/chromium"]
            .into_iter()
            .find(|p| Path::new(p).exists())
            .ok_or_else(|| anyhow!("no chromium binary"))?;
        let caps = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": binary, "args": args}
        }}});
        let value = browser.call("POST", "/session", Some(caps))?;
        browser.session = value["sessionId"].as_str().ok_or_else(|| anyhow!("no session id in {value}"))?.to_string();
        Ok(browser)
    }

    fn call(&self, method: &str, path: &str, body: Option<Value>) -> anyhow::Result<Value> {
        let text = body.map(|b| b.to_string());
        let (status, response) = request(method, self.port, path, text.as_deref())?;
        let value: Value = serde_json::from_str(&response).with_context(|| format!("{path}: not JSON: {response}"))?;
        if status != 200 {
            bail!("webdriver {method} {path}: HTTP {status}: {}", value["value"]);
        }
        Ok(value["value"].clone())
    }

    fn session_path(&self, rest: &str) -> String {
        format!("/session/{}{rest}", self.session)
    }

    pub fn goto(&self, url: &str) -> anyhow::Result<()> {
        self.call("POST", &self.session_path("/url"), Some(json!({ "url": url }))).map(|_| ())
    }

    /// Runs `script` (a function body; `return` gives the result) in the page.
    pub fn eval(&self, script: &str) -> anyhow::Result<Value> {
        self.call("POST", &self.session_path("/execute/sync"), Some(json!({"script": script, "args": []})))
    }

    pub fn click(&self, css: &str) -> anyhow::Result<()> {
        let found =
            self.call("POST", &self.session_path("/element"), Some(json!({"using": "css selector", "value": css})))?;
        let id = found[ELEMENT_KEY].as_str().ok_or_else(|| anyhow!("no element {css}"))?.to_string();
        self.call("POST", &self.session_path(&format!("/element/{id}/click")), Some(json!({}))).map(|_| ())
    }

    /// A PNG screenshot of the viewport.
    pub fn screenshot(&self) -> anyhow::Result<Vec<u8>> {
        let value = self.call("GET", &self.session_path("/screenshot"), None)?;
        base64_decode(value.as_str().ok_or_else(|| anyhow!("screenshot is not a string"))?)
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        if !self.session.is_empty() {
            let _ = request("DELETE", self.port, &self.session_path(""), None);
        }
        let _ = self.driver.kill();
        let _ = self.driver.wait();
    }
}

/// Polls `ready` every 50 ms until it says true or `limit` passes.
pub fn wait_until(limit: Duration, mut ready: impl FnMut() -> anyhow::Result<bool>) -> anyhow::Result<()> {
    let start = Instant::now();
    loop {
        if ready()? {
            return Ok(());
        }
        if start.elapsed() > limit {
            bail!("gave up after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

pub fn base64_decode(text: &str) -> anyhow::Result<Vec<u8>> {
    let mut out = Vec::with_capacity(text.len() * 3 / 4);
    let (mut buffer, mut bits) = (0u32, 0u32);
    for c in text.bytes() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            b'=' | b'\n' | b'\r' => continue,
            other => bail!("bad base64 byte {other}"),
        };
        buffer = buffer << 6 | u32::from(v);
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((buffer >> bits) as u8);
            buffer &= (1 << bits) - 1;
        }
    }
    Ok(out)
}
