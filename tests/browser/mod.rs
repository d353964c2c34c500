//! The end-to-end driver: a tiny HTTP client, a WebDriver client for chromedriver, PNG checks.
#![allow(dead_code)]
pub mod http;
pub mod png;
pub mod synthetic;
pub mod webdriver;
pub mod websocket;
