//! A tiny HTTP/1.1 client over std's TcpStream, for localhost only (chromedriver's WebDriver
//! API and the viewer's JSON endpoints).

use std::io::{Read, Write};
use std::net::TcpStream;
use std::time::Duration;

use anyhow::{anyhow, bail, Context};

/// Sends one request to `http://127.0.0.1:<port><path>`; returns (status, body).
pub fn request(method: &str, port: u16, path: &str, body: Option<&str>) -> anyhow::Result<(u16, String)> {
    let (status, content) = request_bytes(method, port, path, body)?;
    Ok((status, String::from_utf8(content).context("response body is not UTF-8")?))
}

/// [`request`] for a body that need not be text (images).
pub fn request_bytes(method: &str, port: u16, path: &str, body: Option<&str>) -> anyhow::Result<(u16, Vec<u8>)> {
    let mut stream = TcpStream::connect(("127.0.0.1", port)).with_context(|| format!("connect to port {port}"))?;
    stream.set_read_timeout(Some(Duration::from_secs(30)))?;
    let body = body.unwrap_or("");
    let head = format!(
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n\
         Content-Type: application/json; charset=utf-8\r\nContent-Length: {}\r\n\r\n",
        body.len()
    );
    stream.write_all(head.as_bytes())?;
    stream.write_all(body.as_bytes())?;
    // Servers may keep the connection open: read the header, then exactly the body.
    let mut raw = Vec::new();
    let mut chunk = [0u8; 8192];
    let split = loop {
        if let Some(split) = raw.windows(4).position(|w| w == b"\r\n\r\n") {
            break split;
        }
        let n = stream.read(&mut chunk).with_context(|| format!("{method} {path}: read the response"))?;
        if n == 0 {
            bail!("{method} {path}: connection closed before the header ended");
        }
        raw.extend_from_slice(&chunk[..n]);
    };
    let header = String::from_utf8_lossy(&raw[..split]).to_string();
    let mut content = raw[split + 4..].to_vec();
    let status: u16 = header
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| anyhow!("{method} {path}: bad status line in {header:?}"))?;
    let lower = header.to_ascii_lowercase();
    let length =
        lower.lines().find_map(|l| l.strip_prefix("content-length:")).and_then(|v| v.trim().parse::<usize>().ok());
    if let Some(length) = length {
        while content.len() < length {
            let n = stream.read(&mut chunk)?;
            if n == 0 {
                bail!("{method} {path}: body shorter than its content-length {length}");
            }
            content.extend_from_slice(&chunk[..n]);
        }
        content.truncate(length);
    } else {
        stream.read_to_end(&mut content)?;
        if lower.contains("transfer-encoding: chunked") {
            content = dechunk(&content)?;
        }
    }
    Ok((status, content))
}

fn dechunk(mut data: &[u8]) -> anyhow::Result<Vec<u8>> {
    let mut out = Vec::new();
    loop {
        let line_end = data.windows(2).position(|w| w == b"\r\n").ok_or_else(|| anyhow!("bad chunk header"))?;
        let size_text = String::from_utf8_lossy(&data[..line_end]).to_string();
        let size = usize::from_str_radix(size_text.split(';').next().unwrap_or("").trim(), 16)
            .with_context(|| format!("bad chunk size {size_text:?}"))?;
        data = &data[line_end + 2..];
        if size == 0 {
            return Ok(out);
        }
        if data.len() < size + 2 {
            bail!("truncated chunk");
        }
        out.extend_from_slice(&data[..size]);
        data = &data[size + 2..];
    }
}
