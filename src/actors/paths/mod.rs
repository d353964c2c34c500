//! The three paths between the levels (seed §3.3):
//!
//! ```text
//!              operator
//!                 │ switchStrategy
//!   ┌─────────────▼─────────────┐
//!   │ Strategy                  │◄─── ids ────┐◄── teammates' ids (network)
//!   └─────────────┬─────────────┘             │
//!         control │ switchRole    ▲ status    │
//!   ┌─────────────▼─────────────┐ │           │
//!   │ Role                      │─┘◄── ids ───┤
//!   └─────────────┬─────────────┘             │
//!         control │ switchBehavior ▲ status   │
//!   ┌─────────────▼─────────────┐  │          │
//!   │ Behavior                  │──┘◄── ids ──┤
//!   └─────────────┬─────────────┘             │
//!         control │ switchMotion   ▲ status   │
//!   ┌─────────────▼─────────────┐  │          │
//!   │ Motion                    │──┘── ids ───┘
//!   └─────────────┬─────────────┘
//!                 ▼ body commands (servo bus)
//! ```

pub mod control;
pub mod identification;
pub mod status;
