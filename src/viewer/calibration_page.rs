//! The calibration page's routes: `/calibrate` (the page), `/calibrate.js`, and under
//! `/api/calibration`: `GET` the state (JSON), `GET image.png` (the frame shown) and
//! `classified.png` (the same frame through the colour table), `POST freeze` (`{"frozen":
//! bool}`), `POST assign` ([`Assign`] as JSON) and `POST save` (writes the table to the file the
//! calibration was started with; the page cannot name another file). Bad requests are answered
//! 400 (409 when the frame changed) with `{"error": …}` naming what was wrong.

use std::sync::{Arc, Mutex};

use actix_web::web::{self, Bytes};
use actix_web::HttpResponse;
use serde::Deserialize;

use super::calibration::{Assign, Calibration, CalibrationError};
use super::picture::{camera_rgb, classified_rgb, png};

const CALIBRATE_HTML: &str = include_str!("static/calibrate.html");
const CALIBRATE_JS: &str = include_str!("static/calibrate.js");

/// The calibration the page edits (None: this viewer calibrates nothing).
#[derive(Clone, Default)]
pub struct CalibrationBoard(Arc<Mutex<Option<Calibration>>>);

impl CalibrationBoard {
    pub fn new() -> CalibrationBoard {
        CalibrationBoard::default()
    }

    /// Starts calibrating with `calibration` (replacing any before).
    pub fn start(&self, calibration: Calibration) {
        if let Ok(mut slot) = self.0.lock() {
            *slot = Some(calibration);
        }
    }

    /// Runs `f` on the calibration, if there is one.
    pub fn with<T>(&self, f: impl FnOnce(&mut Calibration) -> T) -> Option<T> {
        self.0.lock().ok().and_then(|mut slot| slot.as_mut().map(f))
    }
}

pub fn routes(config: &mut web::ServiceConfig) {
    config
        .route("/calibrate", web::get().to(page))
        .route("/calibrate.js", web::get().to(script))
        .route("/api/calibration", web::get().to(state))
        .route("/api/calibration/image.png", web::get().to(image))
        .route("/api/calibration/classified.png", web::get().to(classified))
        .route("/api/calibration/freeze", web::post().to(freeze))
        .route("/api/calibration/assign", web::post().to(assign))
        .route("/api/calibration/save", web::post().to(save));
}

fn error(status: actix_web::http::StatusCode, message: impl ToString) -> HttpResponse {
    HttpResponse::build(status).json(serde_json::json!({ "error": message.to_string() }))
}

fn none_here() -> HttpResponse {
    error(
        actix_web::http::StatusCode::NOT_FOUND,
        "this viewer calibrates no camera (start one with `csbp vision calibration-page`)",
    )
}

fn refused(e: CalibrationError) -> HttpResponse {
    use actix_web::http::StatusCode;
    let status = match e {
        CalibrationError::NoFrame(_) | CalibrationError::OtherFrame { .. } => StatusCode::CONFLICT,
        CalibrationError::Save(_) => StatusCode::INTERNAL_SERVER_ERROR,
        CalibrationError::UnknownClass(..) | CalibrationError::OutsideImage { .. } => StatusCode::BAD_REQUEST,
    };
    error(status, e)
}

/// The request body as `T`, or the 400 naming what is wrong with it.
fn body<T: for<'de> Deserialize<'de>>(bytes: &Bytes, what: &str) -> Result<T, Box<HttpResponse>> {
    serde_json::from_slice(bytes)
        .map_err(|e| Box::new(error(actix_web::http::StatusCode::BAD_REQUEST, format!("{what}: {e}"))))
}

async fn page() -> HttpResponse {
    HttpResponse::Ok().content_type("text/html; charset=utf-8").body(CALIBRATE_HTML)
}
async fn script() -> HttpResponse {
    HttpResponse::Ok().content_type("text/javascript; charset=utf-8").body(CALIBRATE_JS)
}

async fn state(board: web::Data<CalibrationBoard>) -> HttpResponse {
    match board.with(|c| c.state()) {
        Some(state) => HttpResponse::Ok().json(state),
        None => none_here(),
    }
}

async fn picture(board: &CalibrationBoard, classified: bool) -> HttpResponse {
    let encoded = board.with(|c| {
        let frame = c.frame()?;
        let rgb = if classified { classified_rgb(&frame.image, &c.table, 1) } else { camera_rgb(&frame.image, 1) };
        Some(png(&rgb))
    });
    match encoded {
        None => none_here(),
        Some(None) => error(actix_web::http::StatusCode::CONFLICT, "no camera frame yet"),
        Some(Some(Err(e))) => error(actix_web::http::StatusCode::INTERNAL_SERVER_ERROR, format!("PNG: {e}")),
        Some(Some(Ok(bytes))) => {
            HttpResponse::Ok().content_type("image/png").insert_header(("Cache-Control", "no-store")).body(bytes)
        }
    }
}

async fn image(board: web::Data<CalibrationBoard>) -> HttpResponse {
    picture(&board, false).await
}
async fn classified(board: web::Data<CalibrationBoard>) -> HttpResponse {
    picture(&board, true).await
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Freeze {
    frozen: bool,
}

async fn freeze(board: web::Data<CalibrationBoard>, bytes: Bytes) -> HttpResponse {
    let freeze: Freeze = match body(&bytes, "freeze: expected {\"frozen\": true|false}") {
        Ok(freeze) => freeze,
        Err(response) => return *response,
    };
    match board.with(|c| {
        c.freeze(freeze.frozen);
        c.state()
    }) {
        Some(state) => HttpResponse::Ok().json(state),
        None => none_here(),
    }
}

async fn assign(board: web::Data<CalibrationBoard>, bytes: Bytes) -> HttpResponse {
    let edit: Assign = match body(&bytes, "assign: expected {\"frame\", \"x0\", \"y0\", \"x1\", \"y1\", \"class\"}") {
        Ok(edit) => edit,
        Err(response) => return *response,
    };
    match board.with(|c| c.assign(&edit)) {
        Some(Ok(done)) => HttpResponse::Ok().json(done),
        Some(Err(e)) => refused(e),
        None => none_here(),
    }
}

async fn save(board: web::Data<CalibrationBoard>) -> HttpResponse {
    match board.with(|c| c.save()) {
        Some(Ok(file)) => HttpResponse::Ok().json(serde_json::json!({ "saved": file.display().to_string() })),
        Some(Err(e)) => refused(e),
        None => none_here(),
    }
}
