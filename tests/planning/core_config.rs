//! Every kind of configuration error names the file, the key and what was expected.

use std::path::{Path, PathBuf};

use csbp::assembly::robot_config::{load_robot, load_team};
use csbp::config::ConfigError;

/// A team directory in a fresh temporary folder.
struct TeamDir(PathBuf);

impl TeamDir {
    fn new(name: &str, team: &str, robot: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("csbp-config-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir");
        std::fs::write(dir.join("team.toml"), team).expect("write team");
        std::fs::write(dir.join("robot1.toml"), robot).expect("write robot");
        TeamDir(dir)
    }
    fn robot(&self) -> PathBuf {
        self.0.join("robot1.toml")
    }
}

impl Drop for TeamDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const TEAM: &str = r#"
[team]
name = "testers"
number = 7
colour = "blue"
strategy = "striker_two_wings"
goalkeeper_subtree = false
captain = false
robots = [1]

[network]
key = "00112233445566778899aabbccddeeff"
"#;

const ROBOT: &str = r#"
[robot]
number = 1
generation = 2009
goal_keeper = false
"#;

fn error_of(team: &str, robot: &str, name: &str) -> (ConfigError, String, PathBuf) {
    let dir = TeamDir::new(name, team, robot);
    let error = load_robot(&dir.robot()).expect_err("the configuration must be rejected");
    let text = error.to_string();
    (error, text, dir.0.clone())
}

fn assert_names(text: &str, file: &Path, key: &str) {
    assert!(text.contains(&file.display().to_string()), "names the file {}: {text}", file.display());
    assert!(text.contains(key), "names the key {key}: {text}");
}

#[test]
fn a_good_configuration_loads_with_the_robot_file_over_the_team_file_over_the_defaults() {
    let dir = TeamDir::new("good", TEAM, &format!("{ROBOT}\n[network]\nsend_rate_hz = 2.5\n"));
    let config = load_robot(&dir.robot()).expect("loads");
    assert_eq!(config.robot.number, 1);
    assert_eq!(config.team.number, 7);
    assert_eq!(config.network.send_rate_hz, 2.5, "robot file overrides the default");
    assert_eq!(config.network.port, 10038, "default kept");
    let team = load_team(&dir.0.join("team.toml")).expect("team loads");
    assert_eq!(team.robots.len(), 1);
}

#[test]
fn a_missing_file_is_named() {
    let error = load_robot(Path::new("/nonexistent/csbp/robot9.toml")).expect_err("missing");
    assert!(matches!(error, ConfigError::Missing { .. }));
    assert!(error.to_string().contains("/nonexistent/csbp/team.toml"), "{error}");
}

#[test]
fn a_wrong_type_names_file_key_and_expectation() {
    let (error, text, dir) = error_of(TEAM, &format!("{ROBOT}\n[network]\nport = \"ten\"\n"), "type");
    assert!(matches!(error, ConfigError::WrongType { .. }), "{text}");
    assert_names(&text, &dir.join("robot1.toml"), "network.port");
    assert!(text.contains("u16") || text.contains("integer"), "says what was expected: {text}");
}

#[test]
fn an_unknown_key_is_rejected_not_ignored() {
    let (error, text, dir) =
        error_of(&TEAM.replace("captain = false", "captain = false\ncaptian = true"), ROBOT, "unknown");
    assert!(matches!(error, ConfigError::UnknownKey { .. }), "{text}");
    assert_names(&text, &dir.join("team.toml"), "team.captian");
    assert!(text.contains("captain"), "lists the expected keys: {text}");
}

#[test]
fn a_misspelt_key_in_the_robot_section_is_named_once() {
    let (error, text, dir) = error_of(TEAM, &ROBOT.replace("number = 1", "number = 1\nnumbr = 2"), "misspelt");
    assert!(matches!(error, ConfigError::UnknownKey { .. }), "{text}");
    assert_names(&text, &dir.join("robot1.toml"), "`robot.numbr`");
    assert!(!text.contains("numbr.numbr"), "the key is named once: {text}");
}

#[test]
fn a_missing_file_names_the_os_reason_once() {
    let error = load_robot(Path::new("/nonexistent/csbp/robot9.toml")).expect_err("missing");
    let chain = format!("{:#}", anyhow::Error::new(error));
    assert_eq!(chain.matches("os error 2").count(), 1, "{chain}");
}

#[test]
fn an_out_of_range_value_names_the_range() {
    let (error, text, dir) = error_of(TEAM, &format!("{ROBOT}\n[hardware]\nloop_rate_hz = 5000\n"), "range");
    assert!(matches!(error, ConfigError::OutOfRange { .. }), "{text}");
    assert_names(&text, &dir.join("robot1.toml"), "hardware.loop_rate_hz");
    assert!(text.contains("5000") && text.contains("..="), "{text}");
}

#[test]
fn a_bad_enumeration_value_is_explained() {
    let (error, text, dir) = error_of(TEAM, &ROBOT.replace("2009", "2011"), "generation");
    assert!(matches!(error, ConfigError::WrongType { .. }), "{text}");
    assert_names(&text, &dir.join("robot1.toml"), "robot.generation");
    assert!(text.contains("2008, 2009 or 2010"), "{text}");
}

#[test]
fn a_missing_key_is_named() {
    let (error, text, dir) = error_of(TEAM, &ROBOT.replace("goal_keeper = false", ""), "missing");
    assert!(matches!(error, ConfigError::MissingKey { .. }), "{text}");
    assert_names(&text, &dir.join("robot1.toml"), "robot.goal_keeper");
}

#[test]
fn broken_toml_syntax_is_named() {
    let (error, text, dir) = error_of(TEAM, "[robot\nnumber = 1", "syntax");
    assert!(matches!(error, ConfigError::Syntax { .. }), "{text}");
    assert!(text.contains(&dir.join("robot1.toml").display().to_string()), "{text}");
}

#[test]
fn a_rule_between_keys_is_checked() {
    let (error, text, dir) = error_of(&TEAM.replace("robots = [1]", "robots = [2]"), ROBOT, "rule");
    assert!(matches!(error, ConfigError::Invalid { .. }), "{text}");
    assert_names(&text, &dir.join("team.toml"), "team.robots");
}

#[test]
fn every_shipped_team_configuration_loads() {
    let configs = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let mut loaded = 0;
    for entry in std::fs::read_dir(&configs).expect("configs/ exists") {
        let team_file = entry.expect("dir entry").path().join("team.toml");
        if team_file.exists() {
            let team = load_team(&team_file).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(team.robots.len(), team.team().robots.len());
            loaded += 1;
        }
    }
    assert!(loaded >= 6, "the shipped teams: {loaded}");
}
