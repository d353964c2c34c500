//! A minimal WebSocket client over std's TcpStream (localhost, tests only): the handshake,
//! masked text frames out, unmasked frames in.

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::Duration;

use anyhow::{bail, Context};

pub struct Socket(TcpStream);

impl Socket {
    pub fn connect(port: u16) -> anyhow::Result<Socket> {
        let mut stream = TcpStream::connect(("127.0.0.1", port)).with_context(|| format!("connect to port {port}"))?;
        stream.set_read_timeout(Some(Duration::from_secs(10)))?;
        let request = format!(
            "GET /ws HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n\
             Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n"
        );
        stream.write_all(request.as_bytes())?;
        let mut header = Vec::new();
        let mut byte = [0u8; 1];
        while !header.ends_with(b"\r\n\r\n") {
            stream.read_exact(&mut byte).context("handshake")?;
            header.push(byte[0]);
        }
        let header = String::from_utf8_lossy(&header);
        if !header.starts_with("HTTP/1.1 101") {
            bail!("no WebSocket upgrade: {header}");
        }
        Ok(Socket(stream))
    }

    /// (opcode, payload) of the next frame: 1 text, 2 binary.
    pub fn read(&mut self) -> anyhow::Result<(u8, Vec<u8>)> {
        let mut head = [0u8; 2];
        self.0.read_exact(&mut head).context("frame header")?;
        let mut len = u64::from(head[1] & 0x7f);
        if len == 126 {
            let mut b = [0u8; 2];
            self.0.read_exact(&mut b)?;
            len = u64::from(u16::from_be_bytes(b));
        } else if len == 127 {
            let mut b = [0u8; 8];
            self.0.read_exact(&mut b)?;
            len = u64::from_be_bytes(b);
        }
        let mut payload = vec![0u8; usize::try_from(len)?];
        self.0.read_exact(&mut payload).context("frame payload")?;
        Ok((head[0] & 0x0f, payload))
    }

    pub fn send_text(&mut self, text: &str) -> anyhow::Result<()> {
        let mask = [0x12u8, 0x34, 0x56, 0x78];
        let bytes = text.as_bytes();
        if bytes.len() >= 126 {
            bail!("text too long for this client");
        }
        let mut frame = vec![0x81, 0x80 | bytes.len() as u8];
        frame.extend(mask);
        frame.extend(bytes.iter().enumerate().map(|(i, b)| b ^ mask[i % 4]));
        self.0.write_all(&frame)?;
        Ok(())
    }
}
