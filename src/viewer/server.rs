//! The viewer's web server: actix-web on its own thread with its own actix system (real time),
//! apart from the simulation's paused arbiter. It serves the page (embedded in the binary) and
//! a WebSocket that streams binary frames to every page and takes operator commands back.
//!
//! ```text
//! simulation ──Frame──► handle.frames (mpsc, try_send) ──► encoder ──► broadcast ──► pages
//! simulation ◄─ViewerCommand── handle.commands (mpsc) ◄── WebSocket text (JSON) ◄── pages
//! ```
//!
//! Routes: `/` (page), `/viewer.js`, `/viewer.css`, `/ws` (WebSocket), `/api/frame` (the latest
//! frame as JSON, for tools and tests), `/api/stats` (counters as JSON), `/report` (the match
//! report page once the match is over, [`ViewerHandle::set_report`]; 404 until then), the
//! robots' camera images ([`super::cameras`], fed through [`ViewerHandle::cameras`]) and the
//! colour calibration page ([`super::calibration_page`], [`ViewerHandle::calibration`]).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use actix_web::web::{self, Bytes};
use actix_web::{App, HttpRequest, HttpResponse, HttpServer};
use tokio::sync::{broadcast, mpsc};

use super::calibration_page::{self, CalibrationBoard};
use super::cameras::{self, CameraBoard};
use super::command::ViewerCommand;
use super::encoding::FrameEncoder;
use super::frame::Frame;
use super::hello::Hello;

const INDEX_HTML: &str = include_str!("static/index.html");
const VIEWER_JS: &str = include_str!("static/viewer.js");
const VIEWER_CSS: &str = include_str!("static/viewer.css");

/// How many frames may wait for the encoder before new ones are dropped (the simulation never
/// blocks on the viewer).
pub const FRAME_QUEUE: usize = 64;
/// How many encoded frames a slow page may fall behind before it skips ahead.
pub const PAGE_QUEUE: usize = 16;

/// The simulation's side of a running viewer.
pub struct ViewerHandle {
    /// Frames to show; use `try_send` (or [`ViewerHandle::send_frame`]) so a slow viewer never
    /// stalls the simulation.
    pub frames: mpsc::Sender<Frame>,
    /// Operator commands from the pages, in arrival order; poll with `try_recv` every step.
    pub commands: mpsc::UnboundedReceiver<ViewerCommand>,
    /// The port the server listens on (127.0.0.1), useful when 0 was asked for.
    pub port: u16,
    shared: Arc<Shared>,
    cameras: CameraBoard,
    calibration: CalibrationBoard,
    server: actix_web::dev::ServerHandle,
    thread: Option<JoinHandle<()>>,
}

struct Shared {
    hello: Mutex<String>,
    pages: broadcast::Sender<Bytes>,
    encoder: Mutex<FrameEncoder>,
    latest: Mutex<Option<(Frame, Bytes)>>,
    /// The match report page, once written.
    report: Mutex<Option<String>>,
    commands: mpsc::UnboundedSender<ViewerCommand>,
    frames_encoded: AtomicU64,
    bytes_encoded: AtomicU64,
    commands_received: AtomicU64,
    pages_connected: AtomicU64,
}

/// Counters of a running viewer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct ViewerStats {
    pub frames_encoded: u64,
    pub bytes_encoded: u64,
    pub commands_received: u64,
    pub pages_connected: u64,
}

/// Starts the viewer on 127.0.0.1:`port` (0: any free port) in its own thread.
pub fn serve(port: u16, hello: Hello) -> anyhow::Result<ViewerHandle> {
    let (frames_tx, frames_rx) = mpsc::channel::<Frame>(FRAME_QUEUE);
    let (commands_tx, commands_rx) = mpsc::unbounded_channel();
    let (pages, _) = broadcast::channel(PAGE_QUEUE);
    let shared = Arc::new(Shared {
        hello: Mutex::new(hello.to_json()),
        pages,
        encoder: Mutex::new(FrameEncoder::new()),
        latest: Mutex::new(None),
        report: Mutex::new(None),
        commands: commands_tx,
        frames_encoded: AtomicU64::new(0),
        bytes_encoded: AtomicU64::new(0),
        commands_received: AtomicU64::new(0),
        pages_connected: AtomicU64::new(0),
    });
    let (ready_tx, ready_rx) = std::sync::mpsc::channel::<anyhow::Result<(u16, actix_web::dev::ServerHandle)>>();
    let thread_shared = shared.clone();
    let (cameras, calibration) = (CameraBoard::new(), CalibrationBoard::new());
    let (thread_cameras, thread_calibration) = (web::Data::new(cameras.clone()), web::Data::new(calibration.clone()));
    let thread = std::thread::Builder::new().name("viewer".into()).spawn(move || {
        let system = actix_rt::System::new();
        system.block_on(async move {
            let data = web::Data::from(thread_shared.clone());
            let server = HttpServer::new(move || {
                App::new()
                    .app_data(data.clone())
                    .app_data(thread_cameras.clone())
                    .app_data(thread_calibration.clone())
                    .configure(cameras::routes)
                    .configure(calibration_page::routes)
                    .route("/", web::get().to(index))
                    .route("/index.html", web::get().to(index))
                    .route("/viewer.js", web::get().to(script))
                    .route("/viewer.css", web::get().to(style))
                    .route("/ws", web::get().to(socket))
                    .route("/api/frame", web::get().to(latest_frame))
                    .route("/api/stats", web::get().to(stats))
                    .route("/report", web::get().to(report_page))
            })
            .workers(1)
            .disable_signals()
            .bind(("127.0.0.1", port));
            let server = match server {
                Ok(server) => server,
                Err(e) => {
                    let _ = ready_tx.send(Err(anyhow::anyhow!("viewer: cannot listen on 127.0.0.1:{port}: {e}")));
                    return;
                }
            };
            let bound = server.addrs().first().map(|a| a.port()).unwrap_or(port);
            let server = server.run();
            let _ = ready_tx.send(Ok((bound, server.handle())));
            actix_rt::spawn(encode_frames(frames_rx, thread_shared));
            if let Err(e) = server.await {
                tracing::warn!("viewer server stopped: {e}");
            }
        });
    })?;
    let (port, server) =
        ready_rx.recv().map_err(|_| anyhow::anyhow!("viewer: the server thread ended before listening"))??;
    Ok(ViewerHandle {
        frames: frames_tx,
        commands: commands_rx,
        port,
        shared,
        cameras,
        calibration,
        server,
        thread: Some(thread),
    })
}

impl ViewerHandle {
    /// Offers a frame to the viewer; false if it was dropped (viewer behind or stopped).
    pub fn send_frame(&self, frame: Frame) -> bool {
        self.frames.try_send(frame).is_ok()
    }

    /// Replaces the hello message pages get when they connect (e.g. new teams or timeline).
    pub fn set_hello(&self, hello: &Hello) {
        if let Ok(mut slot) = self.shared.hello.lock() {
            *slot = hello.to_json();
        }
    }

    /// Serves `html` (a whole match report page) at `/report` from now on.
    pub fn set_report(&self, html: String) {
        if let Ok(mut slot) = self.shared.report.lock() {
            *slot = Some(html);
        }
    }

    /// The robots' cameras the page may show.
    pub fn cameras(&self) -> &CameraBoard {
        &self.cameras
    }

    /// The colour calibration the calibration page edits.
    pub fn calibration(&self) -> &CalibrationBoard {
        &self.calibration
    }

    pub fn url(&self) -> String {
        format!("http://127.0.0.1:{}/", self.port)
    }

    pub fn stats(&self) -> ViewerStats {
        self.shared.stats()
    }

    /// Stops the server and waits for its thread.
    pub fn stop(mut self) {
        self.shutdown();
    }

    fn shutdown(&mut self) {
        // The stop command is sent when `stop` is called; its future only waits for it.
        drop(self.server.stop(false));
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

impl Drop for ViewerHandle {
    fn drop(&mut self) {
        self.shutdown();
    }
}

impl Shared {
    fn stats(&self) -> ViewerStats {
        ViewerStats {
            frames_encoded: self.frames_encoded.load(Ordering::Relaxed),
            bytes_encoded: self.bytes_encoded.load(Ordering::Relaxed),
            commands_received: self.commands_received.load(Ordering::Relaxed),
            pages_connected: self.pages_connected.load(Ordering::Relaxed),
        }
    }
}

/// Encodes every frame once and hands the bytes to every page.
async fn encode_frames(mut frames: mpsc::Receiver<Frame>, shared: Arc<Shared>) {
    while let Some(frame) = frames.recv().await {
        let bytes = match shared.encoder.lock() {
            Ok(mut encoder) => Bytes::from(encoder.encode(&frame)),
            Err(_) => return,
        };
        shared.frames_encoded.fetch_add(1, Ordering::Relaxed);
        shared.bytes_encoded.fetch_add(bytes.len() as u64, Ordering::Relaxed);
        if let Ok(mut latest) = shared.latest.lock() {
            *latest = Some((frame, bytes.clone()));
        }
        // No page connected is not an error.
        let _ = shared.pages.send(bytes);
    }
}

async fn index() -> HttpResponse {
    HttpResponse::Ok().content_type("text/html; charset=utf-8").body(INDEX_HTML)
}
async fn script() -> HttpResponse {
    HttpResponse::Ok().content_type("text/javascript; charset=utf-8").body(VIEWER_JS)
}
async fn style() -> HttpResponse {
    HttpResponse::Ok().content_type("text/css; charset=utf-8").body(VIEWER_CSS)
}

async fn latest_frame(shared: web::Data<Shared>) -> HttpResponse {
    let frame = shared.latest.lock().ok().and_then(|l| l.as_ref().map(|(frame, _)| frame.clone()));
    match frame {
        Some(frame) => HttpResponse::Ok().json(frame),
        None => HttpResponse::NotFound().body("no frame yet"),
    }
}

async fn report_page(shared: web::Data<Shared>) -> HttpResponse {
    match shared.report.lock().ok().and_then(|r| r.clone()) {
        Some(html) => HttpResponse::Ok().content_type("text/html; charset=utf-8").body(html),
        None => HttpResponse::NotFound()
            .content_type("text/plain; charset=utf-8")
            .body("the match report is written when the match ends"),
    }
}

async fn stats(shared: web::Data<Shared>) -> HttpResponse {
    HttpResponse::Ok().json(shared.stats())
}

async fn socket(req: HttpRequest, body: web::Payload, shared: web::Data<Shared>) -> actix_web::Result<HttpResponse> {
    let (response, session, messages) = actix_ws::handle(&req, body)?;
    // Subscribe before taking the name table, so no name can fall between the two.
    let frames = shared.pages.subscribe();
    shared.pages_connected.fetch_add(1, Ordering::Relaxed);
    actix_web::rt::spawn(page_session(session, messages, frames, shared.into_inner()));
    Ok(response)
}

/// One page: hello, name table and latest frame first, then every frame; commands back.
async fn page_session(
    mut session: actix_ws::Session,
    mut messages: actix_ws::MessageStream,
    mut frames: broadcast::Receiver<Bytes>,
    shared: Arc<Shared>,
) {
    let hello = shared.hello.lock().map(|h| h.clone()).unwrap_or_default();
    let names = shared.encoder.lock().map(|e| e.name_table()).unwrap_or_default();
    let latest = shared.latest.lock().ok().and_then(|l| l.as_ref().map(|(_, bytes)| bytes.clone()));
    if session.text(hello).await.is_err() || session.binary(names).await.is_err() {
        return;
    }
    if let Some(latest) = latest {
        if session.binary(latest).await.is_err() {
            return;
        }
    }
    loop {
        tokio::select! {
            frame = frames.recv() => match frame {
                Ok(bytes) => {
                    if session.binary(bytes).await.is_err() {
                        return;
                    }
                }
                // A slow page skips the frames it missed.
                Err(broadcast::error::RecvError::Lagged(_)) => continue,
                Err(broadcast::error::RecvError::Closed) => break,
            },
            message = messages.recv() => match message {
                Some(Ok(actix_ws::Message::Text(text))) => {
                    match ViewerCommand::parse(&text) {
                        Ok(command) => {
                            shared.commands_received.fetch_add(1, Ordering::Relaxed);
                            if shared.commands.send(command).is_err() {
                                tracing::warn!("viewer: nobody takes commands any more");
                            }
                        }
                        Err(error) => {
                            let reply = serde_json::json!({"type": "error", "message": error}).to_string();
                            if session.text(reply).await.is_err() {
                                return;
                            }
                        }
                    }
                }
                Some(Ok(actix_ws::Message::Ping(bytes))) => {
                    if session.pong(&bytes).await.is_err() {
                        return;
                    }
                }
                Some(Ok(actix_ws::Message::Close(_))) | None | Some(Err(_)) => break,
                Some(Ok(_)) => {}
            },
        }
    }
    let _ = session.close(None).await;
}
