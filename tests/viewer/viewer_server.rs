//! The viewer server without a browser: the page and its files are served, the WebSocket
//! sends hello, name table and frames, and commands from the page reach the simulation side.

use crate::browser;

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::Duration;

use browser::http::request;
use csbp::viewer::demo::DemoMatch;
use csbp::viewer::encoding::FrameDecoder;
use csbp::viewer::frame::CameraView;
use csbp::viewer::hello::{FieldGeometry, Hello, Mode, TeamInfo};
use csbp::viewer::{serve, ViewerCommand, ViewerHandle};
use csbp::vocabulary::ids::StrategyId;

fn start() -> ViewerHandle {
    let field = FieldGeometry::from_defaults().unwrap_or_else(|e| panic!("{e}"));
    let teams = vec![TeamInfo { team: 1, name: "one".into(), colour: "#f00".into() }];
    serve(0, Hello::new(Mode::Live, field, teams)).unwrap_or_else(|e| panic!("{e}"))
}

/// A minimal WebSocket client: handshake, masked text frames out, frames in.
struct Socket(TcpStream);

impl Socket {
    fn connect(port: u16) -> Socket {
        let mut stream = TcpStream::connect(("127.0.0.1", port)).unwrap_or_else(|e| panic!("{e}"));
        stream.set_read_timeout(Some(Duration::from_secs(10))).unwrap_or_else(|e| panic!("{e}"));
        let request = format!(
            "GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n\
             Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n"
        );
        stream.write_all(request.as_bytes()).unwrap_or_else(|e| panic!("{e}"));
        let mut header = Vec::new();
        let mut byte = [0u8; 1];
        while !header.ends_with(b"\r\n\r\n") {
            stream.read_exact(&mut byte).unwrap_or_else(|e| panic!("handshake: {e}"));
            header.push(byte[0]);
        }
        let header = String::from_utf8_lossy(&header);
        assert!(header.starts_with("HTTP/1.1 101"), "{header}");
        assert!(header.contains("s3pPLMBiTxaQ9kYGzzhZRbK+xOo="), "accept key: {header}");
        Socket(stream)
    }

    /// (opcode, payload) of the next frame.
    fn read(&mut self) -> (u8, Vec<u8>) {
        let mut head = [0u8; 2];
        self.0.read_exact(&mut head).unwrap_or_else(|e| panic!("{e}"));
        let mut len = u64::from(head[1] & 0x7f);
        if len == 126 {
            let mut b = [0u8; 2];
            self.0.read_exact(&mut b).unwrap_or_else(|e| panic!("{e}"));
            len = u64::from(u16::from_be_bytes(b));
        } else if len == 127 {
            let mut b = [0u8; 8];
            self.0.read_exact(&mut b).unwrap_or_else(|e| panic!("{e}"));
            len = u64::from_be_bytes(b);
        }
        let mut payload = vec![0u8; len as usize];
        self.0.read_exact(&mut payload).unwrap_or_else(|e| panic!("{e}"));
        (head[0] & 0x0f, payload)
    }

    fn send_text(&mut self, text: &str) {
        let mask = [0x12u8, 0x34, 0x56, 0x78];
        let bytes = text.as_bytes();
        assert!(bytes.len() < 126);
        let mut frame = vec![0x81, 0x80 | bytes.len() as u8];
        frame.extend(mask);
        frame.extend(bytes.iter().enumerate().map(|(i, b)| b ^ mask[i % 4]));
        self.0.write_all(&frame).unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn the_page_and_its_files_are_served() {
    let viewer = start();
    let (status, page) = request("GET", viewer.port, "/", None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(status, 200);
    assert!(page.contains("<canvas id=\"field\"") && page.contains("viewer.js"));
    let (status, script) = request("GET", viewer.port, "/viewer.js", None).unwrap_or_else(|e| panic!("{e}"));
    assert!(status == 200 && script.contains("function decode"));
    assert!(!script.contains("http://") && !page.contains("https://"), "no CDN, no outside address");
    let (status, _) = request("GET", viewer.port, "/viewer.css", None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(status, 200);
    let (status, _) = request("GET", viewer.port, "/api/frame", None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(status, 404, "no frame yet");
    viewer.stop();
}

#[test]
fn the_socket_streams_frames_and_forwards_commands() {
    let mut viewer = start();
    let mut demo = DemoMatch::new(2, CameraView { pan: 0.0, fov: 1.0, range: 3.0 });
    demo.advance(500);
    assert!(viewer.send_frame(demo.frame()));
    // Wait until the encoder has the frame, so the page gets it on connecting.
    for _ in 0..200 {
        if viewer.stats().frames_encoded == 1 {
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let mut socket = Socket::connect(viewer.port);
    let (opcode, hello) = socket.read();
    let hello: serde_json::Value = serde_json::from_slice(&hello).unwrap_or_default();
    assert_eq!((opcode, &hello["type"], &hello["mode"]), (1, &serde_json::json!("hello"), &serde_json::json!("live")));
    assert_eq!(hello["strategies"].as_array().map(Vec::len), Some(csbp::viewer::labels::STRATEGY_CHOICES.len()));
    let mut decoder = FrameDecoder::new();
    let (opcode, names) = socket.read();
    assert_eq!(opcode, 2, "binary");
    assert_eq!(decoder.decode(&names).ok(), Some(None), "the name table comes first");
    let (_, latest) = socket.read();
    let frame = decoder.decode(&latest).ok().flatten().unwrap_or_else(|| panic!("no frame"));
    assert_eq!((frame.time_ms, frame.robots.len()), (500, 6));
    demo.advance(100);
    viewer.send_frame(demo.frame());
    let (_, next) = socket.read();
    let next = decoder.decode(&next).ok().flatten().unwrap_or_else(|| panic!("no frame"));
    assert_eq!(next.time_ms, 600);

    socket.send_text(r#"{"SwitchStrategy":{"team":1,"strategy":"Static"}}"#);
    socket.send_text(r#"{"PushRobot":{"team":1,"robot":2}}"#);
    socket.send_text(r#""Step""#);
    let mut got = Vec::new();
    for _ in 0..500 {
        while let Ok(command) = viewer.commands.try_recv() {
            got.push(command);
        }
        if got.len() == 2 {
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    assert_eq!(got, vec![ViewerCommand::SwitchStrategy { team: 1, strategy: StrategyId::Static }, ViewerCommand::Step]);
    // The malformed push was answered with an error message.
    let (opcode, reply) = socket.read();
    let reply: serde_json::Value = serde_json::from_slice(&reply).unwrap_or_default();
    assert_eq!((opcode, &reply["type"]), (1, &serde_json::json!("error")));
    assert!(reply["message"].as_str().unwrap_or("").contains("PushRobot"), "{reply}");
    let (status, body) = request("GET", viewer.port, "/api/frame", None).unwrap_or_else(|e| panic!("{e}"));
    assert!(status == 200 && body.contains("\"time_ms\":600"), "{body}");
    assert_eq!(viewer.stats().commands_received, 2);
    viewer.stop();
}
