//! The solids of a scene: the field's fixed ones (goal posts, crossbars and walls, the striped
//! poles) built once, and the ball and robots of each frame, each with its surface colouring and
//! the object it is in the label image.

use super::config::SceneShapes;
use super::labels::SceneObject;
use super::scene::RenderScene;
use super::shapes::Shape;
use crate::hw::camera::ColourClass;
use crate::sim::field::Field;
use crate::vocabulary::robot::TeamColour;
use crate::world::percepts::GoalColour;

/// How a solid's surface is coloured (heights in metres above the floor).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// One colour.
    Flat(ColourClass),
    /// Horizontal bands of `band` metres, `own` at the bottom band, alternating with `other`.
    Bands { own: ColourClass, other: ColourClass, band: f32 },
    /// A dark robot with a marker band between `bottom` and `top`.
    Robot { marker: ColourClass, bottom: f32, top: f32 },
    /// The orange ball, shaded as a sphere.
    Ball,
}

/// One solid in the absolute frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solid {
    pub shape: Shape,
    pub surface: Surface,
    pub object: SceneObject,
}

pub fn goal_class(colour: GoalColour) -> ColourClass {
    match colour {
        GoalColour::Yellow => ColourClass::Yellow,
        GoalColour::Blue => ColourClass::Blue,
    }
}

/// The team marker colours of the KidSize rules: cyan for the blue team, magenta for the red.
pub fn marker_class(team: TeamColour) -> ColourClass {
    match team {
        TeamColour::Blue => ColourClass::Cyan,
        TeamColour::Red => ColourClass::Magenta,
    }
}

/// Goals (posts, crossbar, back and side walls) and poles.
pub fn fixed_solids(field: &Field, shapes: &SceneShapes) -> Vec<Solid> {
    let config = &field.config;
    let (height, post, wall) =
        (config.goal_height as f32, config.post_radius as f32, shapes.goal_wall_thickness as f32);
    let mut solids = Vec::new();
    for goal in &field.goals {
        let (class, object) = (goal_class(goal.colour), SceneObject::Goal(goal.colour));
        let flat = |shape| Solid { shape, surface: Surface::Flat(class), object };
        for p in [goal.left_post, goal.right_post] {
            solids.push(flat(Shape::Cylinder { x: p.x as f32, y: p.y as f32, radius: post, bottom: 0.0, top: height }));
        }
        let line_x = goal.centre.x as f32;
        let back = goal.back_x as f32;
        let half_y = goal.left_post.y.abs() as f32;
        let (near, far) = (line_x.min(back), line_x.max(back));
        // The crossbar joins the posts' tops.
        solids.push(flat(Shape::Cuboid {
            min: [line_x - post, -half_y, height - 2.0 * post],
            max: [line_x + post, half_y, height],
        }));
        // The back wall and the two side walls give the goal its depth.
        let back_inner = if back > line_x { back - wall } else { back };
        solids.push(flat(Shape::Cuboid { min: [back_inner, -half_y, 0.0], max: [back_inner + wall, half_y, height] }));
        for side in [-1.0f32, 1.0] {
            let y = side * half_y;
            solids.push(flat(Shape::Cuboid { min: [near, y - wall / 2.0, 0.0], max: [far, y + wall / 2.0, height] }));
        }
    }
    let bands = shapes.pole_bands.max(1) as f32;
    for &(colour, centre) in &field.poles {
        let top = config.pole_height as f32;
        solids.push(Solid {
            shape: Shape::Cylinder {
                x: centre.x as f32,
                y: centre.y as f32,
                radius: config.pole_radius as f32,
                bottom: 0.0,
                top,
            },
            surface: Surface::Bands { own: goal_class(colour), other: goal_class(colour.other()), band: top / bands },
            object: SceneObject::Pole(colour),
        });
    }
    solids
}

/// The ball and the robots of one frame, appended to `solids`.
pub fn moving_solids(scene: &RenderScene, shapes: &SceneShapes, solids: &mut Vec<Solid>) {
    if let Some(ball) = scene.ball {
        let radius = ball.radius as f32;
        solids.push(Solid {
            shape: Shape::Sphere { centre: [ball.position.x as f32, ball.position.y as f32, radius], radius },
            surface: Surface::Ball,
            object: SceneObject::Ball,
        });
    }
    for (index, robot) in scene.robots.iter().enumerate() {
        solids.push(Solid {
            shape: Shape::Cylinder {
                x: robot.position.x as f32,
                y: robot.position.y as f32,
                radius: robot.radius as f32,
                bottom: 0.0,
                top: shapes.robot_height as f32,
            },
            surface: Surface::Robot {
                marker: marker_class(robot.team),
                bottom: shapes.marker_bottom as f32,
                top: shapes.marker_top as f32,
            },
            object: SceneObject::Robot(u16::try_from(index).unwrap_or(u16::MAX)),
        });
    }
}

impl Solid {
    /// The colour class at absolute height `z` of the surface.
    pub fn class_at(&self, z: f32) -> ColourClass {
        match self.surface {
            Surface::Flat(class) => class,
            Surface::Bands { own, other, band } => {
                if ((z / band).floor() as i64).rem_euclid(2) == 0 {
                    own
                } else {
                    other
                }
            }
            Surface::Robot { marker, bottom, top } => {
                if z >= bottom && z <= top {
                    marker
                } else {
                    ColourClass::Dark
                }
            }
            Surface::Ball => ColourClass::Orange,
        }
    }
}
