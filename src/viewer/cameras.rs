//! The robots' camera images for the page: click a robot and its panel shows the frame its own
//! vision last read, with the detections it found there drawn on it (the page draws them from
//! the detections' pixel positions). The image and the detections are the robot's, not ground
//! truth: in a live match they come from each robot's [`SightSlot`]; in a replay from the frames
//! the log carries (`csbp sim --log-frames`).
//!
//! Routes: `/api/camera/{team}/{robot}` (JSON: whether there is an image, and if so its time,
//! size, image address and detections) and `/api/camera/{team}/{robot}/image.png`.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

use actix_web::{web, HttpResponse};
use serde::Serialize;

use super::picture::{camera_rgb, png};
use crate::assembly::sight::SightSlot;
use crate::vision::Detections;

/// A frame a replay shows: the PNG the log carries (possibly subsampled) and the detections of
/// the full-size frame.
#[derive(Debug, Clone, PartialEq)]
pub struct LoggedShot {
    /// The index of the log event it came from.
    pub event: usize,
    pub time_ms: u64,
    /// The camera's resolution, in which the detections are given.
    pub width: u32,
    pub height: u32,
    pub png: Arc<Vec<u8>>,
    pub detections: Detections,
}

#[derive(Default)]
struct Board {
    live: BTreeMap<(u8, u8), SightSlot>,
    logged: BTreeMap<(u8, u8), LoggedShot>,
    /// Why no robot here has an image (e.g. perception mode `model`).
    no_image: Option<String>,
}

/// Every robot's camera as the page may ask for it.
#[derive(Clone, Default)]
pub struct CameraBoard(Arc<Mutex<Board>>);

/// What the page gets for one robot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CameraAnswer {
    pub team: u8,
    pub robot: u8,
    pub available: bool,
    /// Why there is no image (when `available` is false).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// "live" or "log".
    #[serde(skip_serializing_if = "Option::is_none")]
    pub source: Option<&'static str>,
    /// The frame's exposure (match time).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_ms: Option<u64>,
    pub width: u32,
    pub height: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub image: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detections: Option<Detections>,
}

impl CameraBoard {
    pub fn new() -> CameraBoard {
        CameraBoard::default()
    }

    fn with<T>(&self, f: impl FnOnce(&mut Board) -> T) -> Option<T> {
        self.0.lock().ok().map(|mut board| f(&mut board))
    }

    /// Shows what `slot` holds as robot `robot` of team `team`'s camera (a live match).
    pub fn watch(&self, team: u8, robot: u8, slot: SightSlot) {
        self.with(|board| board.live.insert((team, robot), slot));
    }

    /// Shows `shot` as the robot's latest frame (a replay).
    pub fn show_logged(&self, team: u8, robot: u8, shot: LoggedShot) {
        self.with(|board| board.logged.insert((team, robot), shot));
    }

    /// Forgets the robot's logged frame (a replay jumped to before it).
    pub fn forget_logged(&self, team: u8, robot: u8) {
        self.with(|board| board.logged.remove(&(team, robot)));
    }

    /// The log event of the robot's logged frame shown now.
    pub fn logged_event(&self, team: u8, robot: u8) -> Option<usize> {
        self.with(|board| board.logged.get(&(team, robot)).map(|shot| shot.event)).flatten()
    }

    /// Says why robots without a camera here have none (shown on the page).
    pub fn set_no_image(&self, reason: impl Into<String>) {
        let reason = reason.into();
        self.with(|board| board.no_image = Some(reason));
    }

    /// The answer for one robot.
    pub fn answer(&self, team: u8, robot: u8) -> CameraAnswer {
        let unavailable = |reason: String| CameraAnswer {
            team,
            robot,
            available: false,
            reason: Some(reason),
            source: None,
            time_ms: None,
            width: 0,
            height: 0,
            image: None,
            detections: None,
        };
        let image = Some(format!("/api/camera/{team}/{robot}/image.png"));
        let found = self.with(|board| {
            if let Some(slot) = board.live.get(&(team, robot)) {
                return Ok(slot.latest().map(|seen| CameraAnswer {
                    team,
                    robot,
                    available: true,
                    reason: None,
                    source: Some("live"),
                    time_ms: Some(seen.frame.exposure.as_millis()),
                    width: seen.frame.image.width(),
                    height: seen.frame.image.height(),
                    image: image.clone(),
                    detections: Some(seen.detections.clone()),
                }));
            }
            if let Some(shot) = board.logged.get(&(team, robot)) {
                return Ok(Some(CameraAnswer {
                    team,
                    robot,
                    available: true,
                    reason: None,
                    source: Some("log"),
                    time_ms: Some(shot.time_ms),
                    width: shot.width,
                    height: shot.height,
                    image: image.clone(),
                    detections: Some(shot.detections.clone()),
                }));
            }
            Err(board.no_image.clone())
        });
        match found {
            Some(Ok(Some(answer))) => answer,
            Some(Ok(None)) => unavailable(format!("robot {robot} of team {team} has not seen a frame yet")),
            Some(Err(Some(reason))) => unavailable(reason),
            Some(Err(None)) => unavailable(format!("no camera image of robot {robot} of team {team} here")),
            None => unavailable("the camera board is broken".into()),
        }
    }

    /// The PNG of the robot's latest frame.
    pub fn image(&self, team: u8, robot: u8) -> Result<Vec<u8>, String> {
        enum Found {
            Live(Option<Arc<crate::assembly::sight::SeenFrame>>),
            Logged(Arc<Vec<u8>>),
        }
        let found = self.with(|board| {
            if let Some(slot) = board.live.get(&(team, robot)) {
                Some(Found::Live(slot.latest()))
            } else {
                board.logged.get(&(team, robot)).map(|shot| Found::Logged(shot.png.clone()))
            }
        });
        match found.flatten() {
            Some(Found::Live(Some(seen))) => png(&camera_rgb(&seen.frame.image, 1)).map_err(|e| format!("PNG: {e}")),
            Some(Found::Logged(bytes)) => Ok(bytes.to_vec()),
            Some(Found::Live(None)) | None => Err(format!("no camera image of robot {robot} of team {team}")),
        }
    }
}

/// The camera routes (the board is the app's data).
pub fn routes(config: &mut web::ServiceConfig) {
    config
        .route("/api/camera/{team}/{robot}", web::get().to(camera))
        .route("/api/camera/{team}/{robot}/image.png", web::get().to(camera_image));
}

/// A robot named in the path: team and robot numbers (0..=255), or the reason why not.
pub fn robot_in_path(path: &(String, String)) -> Result<(u8, u8), String> {
    let number = |what: &str, text: &str| {
        text.parse::<u8>().map_err(|_| format!("{what} {text:?} is not a number in 0..=255 (/api/camera/TEAM/ROBOT)"))
    };
    Ok((number("team", &path.0)?, number("robot", &path.1)?))
}

fn bad_request(message: String) -> HttpResponse {
    HttpResponse::BadRequest().json(serde_json::json!({ "error": message }))
}

async fn camera(board: web::Data<CameraBoard>, path: web::Path<(String, String)>) -> HttpResponse {
    match robot_in_path(&path) {
        Ok((team, robot)) => HttpResponse::Ok().json(board.answer(team, robot)),
        Err(message) => bad_request(message),
    }
}

async fn camera_image(board: web::Data<CameraBoard>, path: web::Path<(String, String)>) -> HttpResponse {
    let (team, robot) = match robot_in_path(&path) {
        Ok(robot) => robot,
        Err(message) => return bad_request(message),
    };
    match board.image(team, robot) {
        Ok(bytes) => {
            HttpResponse::Ok().content_type("image/png").insert_header(("Cache-Control", "no-store")).body(bytes)
        }
        Err(message) => HttpResponse::NotFound().json(serde_json::json!({ "error": message })),
    }
}
