//! Baseline `static`: every robot holds its defensive spot and kicks when the ball comes
//! close — no roles exchange, no use of teammates.

use super::rules::current_role;
use super::team_view::TeamView;
use crate::vocabulary::ids::RoleId;

/// This robot's role in PLAYING: Defender (a robot that is down keeps its role, R-STR-4).
pub fn decide(view: &TeamView) -> RoleId {
    match view.own().is_down() {
        true => current_role(view),
        false => RoleId::Defender,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::strategy::team_view::Player;
    use crate::vocabulary::ids::BehaviorId;

    #[test]
    fn everybody_defends() {
        let me = Player { robot: 3, role: None, behavior: None, fallen: false };
        assert_eq!(decide(&TeamView::new(me, [])), RoleId::Defender);
        let getting_up = Player { behavior: Some(BehaviorId::StandUp), role: Some(RoleId::Inactive), ..me };
        assert_eq!(decide(&TeamView::new(getting_up, [])), RoleId::Inactive);
    }
}
