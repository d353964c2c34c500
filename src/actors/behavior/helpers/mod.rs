//! What the behaviour scenarios share: [`ball`] (the filtered ball, R-BEH-11),
//! [`position_error`] (getPositionError), [`motor_schema`] (R-BEH-10), [`head_control`]
//! (centerBall, eq. 4.1), [`drive`] (walk requests, legs), [`feet`] (which foot kicks),
//! [`field`] (field geometry in the body frame), [`kick_off_rule`] (the centre circle after
//! kick-off).

pub mod ball;
pub mod drive;
pub mod feet;
pub mod field;
pub mod head_control;
pub mod kick_off_rule;
pub mod motor_schema;
pub mod position_error;
