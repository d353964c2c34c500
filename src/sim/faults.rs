//! Fault injection: scheduled faults from the config (`[faults] schedule`) and from `--fault`.
//!
//! Spec grammar (times in seconds of match time, robots as `<team>:<number>`, team `blue`/`red`
//! by colour or `home`/`away` by side):
//!
//! | spec | effect |
//! |---|---|
//! | `kill:blue:2@120` | robot blue 2 is powered off at 120 s (lies still, sends nothing) |
//! | `revive:blue:2@150` | it is powered on again, standing where it lies |
//! | `push:red:1@30` | a push: it falls (with `physics.push_fall_probability`) |
//! | `push:red:1:90:1.5@30` | a push towards 90° (absolute) at 1.5 m/s: if it falls, it falls that way |
//! | `blind:blue:3@200` or `blind:blue:3@200-260` | its camera sees nothing from 200 s (to 260 s) |
//! | `loss:0.3@60` | packet-loss rate 0.3 for every packet from 60 s on |
//! | `partition:1,2\|3@100-160` | no packets between robots {1,2} and {3} of each team (prefix `blue:` for one team) |
//! | `servo:blue:2:14@90` | servo id 14 of blue 2 stops answering at 90 s |
//! | `sensor:blue:2:112:silent@30` | blue 2's sensor device 112 (left foot) stops answering |
//! | `sensor:blue:2:200:damaged@30` | its device 200 (IMU) answers with wrong checksums |
//! | `sensor:blue:2:111:stuck3@30` | cell 3 of its device 111 (right foot) sticks at its value |

use serde::{Deserialize, Serialize};

use crate::vocabulary::robot::TeamColour;

/// A robot named by team colour and number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RobotRef {
    pub team: TeamRef,
    pub number: u8,
}

/// A team named in a fault: by field-player colour or as the home / away side of the match.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum TeamRef {
    Blue,
    Red,
    Home,
    Away,
}

impl From<TeamColour> for TeamRef {
    fn from(c: TeamColour) -> Self {
        match c {
            TeamColour::Blue => TeamRef::Blue,
            TeamColour::Red => TeamRef::Red,
        }
    }
}

/// What a fault does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum FaultKind {
    Kill(RobotRef),
    Revive(RobotRef),
    Push(RobotRef),
    /// A push towards absolute heading `direction` (radians) with a shove of `speed` (m/s): it
    /// falls with the same chance as [`FaultKind::Push`], and then the way it was pushed (prone
    /// when pushed from behind, supine from the front, on its side from the side), moved that
    /// way by the distance it slides while falling (the operator's push from the viewer).
    PushToward {
        robot: RobotRef,
        direction: f64,
        speed: f64,
    },
    /// Camera blind from the fault's time to `until_s` (None: for the rest of the match).
    Blind {
        robot: RobotRef,
        until_s: Option<f64>,
    },
    /// Packet-loss rate from the fault's time on.
    Loss(f64),
    /// No packets between the two sets of robot numbers until `until_s` (one team or both).
    Partition {
        team: Option<TeamRef>,
        left: Vec<u8>,
        right: Vec<u8>,
        until_s: f64,
    },
    /// A servo stops answering.
    Servo {
        robot: RobotRef,
        servo_id: u8,
    },
    /// A sensor device (foot pressure module, IMU) fails.
    Sensor {
        robot: RobotRef,
        device_id: u8,
        fault: SensorFault,
    },
}

/// How a sensor device fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SensorFault {
    /// It stops answering (cable off; an IMU absent).
    Silent,
    /// Its answers arrive with a wrong checksum.
    Damaged,
    /// One cell (1–4) of a foot module keeps the value it has.
    StuckCell(u8),
}

/// The hardest push a fault may give (m/s).
pub const MAX_PUSH_SPEED: f64 = 3.0;

/// One scheduled fault.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FaultSpec {
    pub at_s: f64,
    pub kind: FaultKind,
    /// The spec as written (logged when the fault fires).
    pub text: String,
}

impl FaultSpec {
    /// Parses a spec string such as `kill:blue:2@120`; errors say what was wrong and where.
    pub fn parse(spec: &str) -> Result<FaultSpec, String> {
        let text = spec.trim();
        let (body, time) = text
            .rsplit_once('@')
            .ok_or_else(|| format!("fault `{text}`: missing `@<time>` (e.g. `kill:blue:2@120`)"))?;
        let (at_s, until_s) = parse_time(text, time)?;
        let mut parts = body.split(':');
        let kind_word = parts.next().unwrap_or_default();
        let args: Vec<&str> = parts.collect();
        let no_range = |kind: &str| match until_s {
            Some(_) => Err(format!("fault `{text}`: `{kind}` takes one time, not a range")),
            None => Ok(()),
        };
        let kind = match kind_word {
            "push" if args.len() == 4 => {
                no_range("push")?;
                let robot = parse_robot(text, &args[..2], 2)?;
                let degrees: f64 = args[2]
                    .parse()
                    .map_err(|_| format!("fault `{text}`: push direction `{}` is not a number of degrees", args[2]))?;
                let speed: f64 =
                    args[3].parse().map_err(|_| format!("fault `{text}`: push speed `{}` is not a number", args[3]))?;
                if !(degrees.is_finite() && speed.is_finite() && (0.0..=MAX_PUSH_SPEED).contains(&speed)) {
                    return Err(format!(
                        "fault `{text}`: push direction must be finite and speed within 0..={MAX_PUSH_SPEED} m/s"
                    ));
                }
                FaultKind::PushToward { robot, direction: degrees.to_radians(), speed }
            }
            "kill" | "revive" | "push" => {
                no_range(kind_word)?;
                let robot = parse_robot(text, &args, 2)?;
                match kind_word {
                    "kill" => FaultKind::Kill(robot),
                    "revive" => FaultKind::Revive(robot),
                    _ => FaultKind::Push(robot),
                }
            }
            "blind" => FaultKind::Blind { robot: parse_robot(text, &args, 2)?, until_s },
            "loss" => {
                no_range("loss")?;
                let [rate] = args.as_slice() else {
                    return Err(format!("fault `{text}`: expected `loss:<rate>@<time>`"));
                };
                let p: f64 = rate.parse().map_err(|_| format!("fault `{text}`: loss rate `{rate}` is not a number"))?;
                if !(0.0..=1.0).contains(&p) {
                    return Err(format!("fault `{text}`: loss rate {p} is outside 0 ..= 1"));
                }
                FaultKind::Loss(p)
            }
            "partition" => {
                let until_s =
                    until_s.ok_or_else(|| format!("fault `{text}`: a partition needs a time range `@<t1>-<t2>`"))?;
                let (team, sets) = match args.as_slice() {
                    [sets] => (None, *sets),
                    [team, sets] => (Some(parse_team(text, team)?), *sets),
                    _ => return Err(format!("fault `{text}`: expected `partition:[<team>:]1,2|3@t1-t2`")),
                };
                let (left, right) = sets
                    .split_once('|')
                    .ok_or_else(|| format!("fault `{text}`: a partition needs two sets separated by `|`"))?;
                let (left, right) = (parse_numbers(text, left)?, parse_numbers(text, right)?);
                if left.iter().any(|n| right.contains(n)) {
                    return Err(format!("fault `{text}`: a robot cannot be on both sides of a partition"));
                }
                FaultKind::Partition { team, left, right, until_s }
            }
            "servo" => {
                no_range("servo")?;
                if args.len() != 3 {
                    return Err(format!("fault `{text}`: expected `servo:<team>:<robot>:<servo id>@<time>`"));
                }
                let robot = parse_robot(text, &args[..2], 2)?;
                let servo_id: u8 =
                    args[2].parse().map_err(|_| format!("fault `{text}`: servo id `{}` is not 0..=253", args[2]))?;
                if servo_id > 253 {
                    return Err(format!("fault `{text}`: servo id {servo_id} is not 0..=253"));
                }
                FaultKind::Servo { robot, servo_id }
            }
            "sensor" => {
                no_range("sensor")?;
                let usage = || format!("fault `{text}`: expected `sensor:<team>:<robot>:<device id>:<silent|damaged|stuck<cell>>@<time>`");
                if args.len() != 4 {
                    return Err(usage());
                }
                let robot = parse_robot(text, &args[..2], 2)?;
                let device_id: u8 = args[2]
                    .parse()
                    .ok()
                    .filter(|&id| id <= 253)
                    .ok_or_else(|| format!("fault `{text}`: device id `{}` is not 0..=253", args[2]))?;
                let fault = match args[3] {
                    "silent" => SensorFault::Silent,
                    "damaged" => SensorFault::Damaged,
                    stuck => match stuck.strip_prefix("stuck").and_then(|c| c.parse::<u8>().ok()) {
                        Some(cell @ 1..=4) => SensorFault::StuckCell(cell),
                        _ => return Err(usage()),
                    },
                };
                FaultKind::Sensor { robot, device_id, fault }
            }
            other => {
                return Err(format!(
                "fault `{text}`: unknown kind `{other}` (expected kill, revive, push, blind, loss, partition, servo, sensor)"
            ))
            }
        };
        Ok(FaultSpec { at_s, kind, text: text.to_string() })
    }
}

fn parse_time(text: &str, time: &str) -> Result<(f64, Option<f64>), String> {
    let number = |s: &str| -> Result<f64, String> {
        let t: f64 = s.trim().parse().map_err(|_| format!("fault `{text}`: time `{s}` is not a number of seconds"))?;
        if !(t.is_finite() && t >= 0.0) {
            return Err(format!("fault `{text}`: time {t} must be a finite number of seconds ≥ 0"));
        }
        Ok(t)
    };
    match time.split_once('-') {
        None => Ok((number(time)?, None)),
        Some((from, to)) => {
            let (from, to) = (number(from)?, number(to)?);
            if to <= from {
                return Err(format!("fault `{text}`: time range {from}-{to} must end after it starts"));
            }
            Ok((from, Some(to)))
        }
    }
}

fn parse_team(text: &str, team: &str) -> Result<TeamRef, String> {
    match team {
        "blue" => Ok(TeamRef::Blue),
        "red" => Ok(TeamRef::Red),
        "home" => Ok(TeamRef::Home),
        "away" => Ok(TeamRef::Away),
        other => Err(format!("fault `{text}`: team `{other}` is not `blue`, `red`, `home` or `away`")),
    }
}

fn parse_robot(text: &str, args: &[&str], expected: usize) -> Result<RobotRef, String> {
    if args.len() != expected {
        return Err(format!("fault `{text}`: expected `<team>:<robot number>` after the kind"));
    }
    let team = parse_team(text, args[0])?;
    let number: u8 =
        args[1].parse().map_err(|_| format!("fault `{text}`: robot `{}` is not a number 1..=11", args[1]))?;
    if !(1..=11).contains(&number) {
        return Err(format!("fault `{text}`: robot {number} is not a number 1..=11"));
    }
    Ok(RobotRef { team, number })
}

fn parse_numbers(text: &str, list: &str) -> Result<Vec<u8>, String> {
    let mut numbers = Vec::new();
    for item in list.split(',') {
        let n: u8 = item
            .trim()
            .parse()
            .map_err(|_| format!("fault `{text}`: robot `{item}` in the partition is not a number 1..=11"))?;
        if !(1..=11).contains(&n) {
            return Err(format!("fault `{text}`: robot {n} in the partition is not a number 1..=11"));
        }
        numbers.push(n);
    }
    Ok(numbers)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_parses() {
        let blue2 = RobotRef { team: TeamRef::Blue, number: 2 };
        assert_eq!(FaultSpec::parse("kill:blue:2@120").map(|f| (f.at_s, f.kind)), Ok((120.0, FaultKind::Kill(blue2))));
        assert_eq!(FaultSpec::parse("revive:blue:2@150").map(|f| f.kind), Ok(FaultKind::Revive(blue2)));
        assert_eq!(FaultSpec::parse("loss:0.3@10").map(|f| f.kind), Ok(FaultKind::Loss(0.3)));
        assert_eq!(
            FaultSpec::parse("push:blue:2:180:1.5@4").map(|f| f.kind),
            Ok(FaultKind::PushToward { robot: blue2, direction: std::f64::consts::PI, speed: 1.5 })
        );
        assert_eq!(
            FaultSpec::parse("partition:1,2|3@100-160").map(|f| f.kind),
            Ok(FaultKind::Partition { team: None, left: vec![1, 2], right: vec![3], until_s: 160.0 })
        );
        assert_eq!(
            FaultSpec::parse("servo:red:1:14@5.5").map(|f| (f.at_s, f.kind)),
            Ok((5.5, FaultKind::Servo { robot: RobotRef { team: TeamRef::Red, number: 1 }, servo_id: 14 }))
        );
        assert_eq!(
            FaultSpec::parse("blind:blue:2@1-2").map(|f| f.kind),
            Ok(FaultKind::Blind { robot: blue2, until_s: Some(2.0) })
        );
    }

    #[test]
    fn bad_specs_say_what_is_wrong() {
        let err = |s: &str| FaultSpec::parse(s).err().unwrap_or_default();
        assert!(err("kill:blue:2").contains("missing `@<time>`"));
        assert!(err("kill:green:2@1").contains("team `green`"));
        assert_eq!(
            FaultSpec::parse("kill:home:2@1").map(|f| f.kind),
            Ok(FaultKind::Kill(RobotRef { team: TeamRef::Home, number: 2 }))
        );
        assert!(err("kill:blue:x@1").contains("robot `x`"));
        assert!(err("loss:1.5@1").contains("outside 0 ..= 1"));
        assert!(err("partition:1|2@5").contains("time range"));
        assert!(err("partition:1,2|2@5-6").contains("both sides"));
        assert!(err("explode:blue:1@3").contains("unknown kind `explode`"));
        assert!(err("push:blue:1@abc").contains("time `abc`"));
        assert!(err("push:blue:1:90:9@1").contains("speed within"));
        assert!(err("push:blue:1:east:1@1").contains("direction `east`"));
        assert!(err("blind:blue:1@5-4").contains("must end after"));
    }
}
