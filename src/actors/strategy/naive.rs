//! Baseline `naive`: every robot chases the ball and kicks towards the goal — no roles
//! exchange, no use of teammates.

use super::rules::current_role;
use super::team_view::TeamView;
use crate::vocabulary::ids::RoleId;

/// This robot's role in PLAYING: Chaser (a robot that is down keeps its role, R-STR-4).
pub fn decide(view: &TeamView) -> RoleId {
    match view.own().is_down() {
        true => current_role(view),
        false => RoleId::Chaser,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::strategy::team_view::Player;
    use crate::vocabulary::ids::BehaviorId;

    #[test]
    fn everybody_chases_whatever_the_teammates_do() {
        let me =
            Player { robot: 1, role: Some(RoleId::KickOffPosition), behavior: Some(BehaviorId::Stand), fallen: false };
        let striker = Player { robot: 2, role: Some(RoleId::Striker), behavior: Some(BehaviorId::Kick), fallen: false };
        assert_eq!(decide(&TeamView::new(me, [])), RoleId::Chaser);
        assert_eq!(decide(&TeamView::new(me, [striker])), RoleId::Chaser);
        let down = Player { fallen: true, ..me };
        assert_eq!(decide(&TeamView::new(down, [])), RoleId::KickOffPosition);
    }
}
