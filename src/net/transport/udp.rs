//! Receiving UDP datagrams into an actor: a task that reads a tokio socket and sends each
//! datagram as an [`IncomingPacket`].

use std::sync::Arc;
use std::time::Duration;

use actix::Recipient;
use tokio::net::UdpSocket;

use super::IncomingPacket;

/// Largest datagram read whole; longer ones arrive truncated (and are malformed anyway).
pub const RECEIVE_BUFFER: usize = 2048;

/// The receiving task; it stops when this handle is dropped.
pub struct ReceiveTask(tokio::task::JoinHandle<()>);

impl Drop for ReceiveTask {
    fn drop(&mut self) {
        self.0.abort();
    }
}

/// Reads `socket` until the handle is dropped, delivering every datagram to `deliver`.
/// Must be called inside a tokio runtime (an actix System).
pub fn spawn_receiver(socket: Arc<UdpSocket>, deliver: Recipient<IncomingPacket>) -> ReceiveTask {
    ReceiveTask(tokio::spawn(async move {
        let mut buffer = vec![0u8; RECEIVE_BUFFER];
        loop {
            match socket.recv_from(&mut buffer).await {
                Ok((length, from)) => {
                    let bytes = buffer.get(..length).unwrap_or(&buffer[..]).to_vec();
                    deliver.do_send(IncomingPacket { bytes, from });
                }
                Err(error) => {
                    tracing::warn!(%error, "UDP receive failed; retrying");
                    tokio::time::sleep(Duration::from_millis(100)).await;
                }
            }
        }
    }))
}
