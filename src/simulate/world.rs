//! The home-like room of the experiment, in room coordinates (the robot frame of the robot at
//! home: at the origin, x forward, y left; it stays there unless it drives, `drive.rs`): an
//! L-shaped room with doors A, B and C, a living room with a table and four chairs near B, a
//! kitchen with a sink near C, an empty space near A, walls and furniture as laser
//! obstacles, the waypoints people walk through, and the sensor poses.

use std::f64::consts::PI;

use crate::recording::notes::Door;

pub type P2 = [f64; 2];

/// A solid line obstacle (wall, furniture side) at laser height.
#[derive(Debug, Clone, Copy)]
pub struct Seg {
    pub a: P2,
    pub b: P2,
}

/// A vertical cylinder (table or chair leg, a shin).
#[derive(Debug, Clone, Copy)]
pub struct Circle {
    pub c: P2,
    pub r: f64,
}

/// A chair: seat centre, the direction a sitter faces, and where the sitter's shins are.
#[derive(Debug, Clone, Copy)]
pub struct Chair {
    pub seat: P2,
    pub yaw: f64,
    pub feet: P2,
    /// Waypoint the chair is reached from.
    pub node: usize,
}

/// Named waypoints of the room's walking graph.
pub mod node {
    pub const A_OUT: usize = 0;
    pub const A_IN: usize = 1;
    pub const B_OUT: usize = 2;
    pub const B_IN: usize = 3;
    pub const C_OUT: usize = 4;
    pub const C_IN: usize = 5;
    pub const HUB: usize = 6;
    pub const FRONT: usize = 7;
    pub const LIVING: usize = 8;
    pub const KITCHEN: usize = 9;
    pub const SINK: usize = 10;
    pub const EMPTY: usize = 11;
    pub const TABLE_NW: usize = 12;
    pub const TABLE_SE: usize = 13;
}

/// The room and the robot's sensor poses.
#[derive(Debug, Clone)]
pub struct World {
    pub walls: Vec<Seg>,
    pub legs: Vec<Circle>,
    pub nodes: Vec<P2>,
    pub edges: Vec<(usize, usize)>,
    pub chairs: Vec<Chair>,
    pub table_centre: P2,
    /// Where a person stands at the sink, and the yaw they face.
    pub sink_yaw: f64,
    /// Laser origin (x, y, z) in the robot frame; its yaw is 0.
    pub laser: [f64; 3],
    /// Kinect origin (x, y, z) in the robot frame; looks along +x.
    pub kinect: [f64; 3],
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64, out: &mut Vec<Seg>) {
    let c = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
    for i in 0..4 {
        out.push(Seg {
            a: c[i],
            b: c[(i + 1) % 4],
        });
    }
}

impl World {
    /// The room of the experiment (see `corpus-schema/simulation.md` for the plan).
    pub fn home() -> Self {
        let mut walls = Vec::new();
        let s = |a: P2, b: P2| Seg { a, b };
        // Outer L: (-1,-1.2) (7.5,-1.2) (7.5,2.6) (2.6,2.6) (2.6,7.5) (-1,7.5), with door gaps.
        walls.push(s([-1.0, -1.2], [5.6, -1.2]));
        walls.push(s([6.5, -1.2], [7.5, -1.2])); // door B is x 5.6..6.5
        walls.push(s([7.5, -1.2], [7.5, 2.6]));
        walls.push(s([7.5, 2.6], [2.6, 2.6]));
        walls.push(s([2.6, 2.6], [2.6, 7.5]));
        walls.push(s([2.6, 7.5], [1.8, 7.5]));
        walls.push(s([0.9, 7.5], [-1.0, 7.5])); // door C is x 0.9..1.8
        walls.push(s([-1.0, 7.5], [-1.0, 1.9]));
        walls.push(s([-1.0, 1.0], [-1.0, -1.2])); // door A is y 1.0..1.9
                                                  // Corridors behind the doors.
        walls.push(s([-2.5, 0.0], [-2.5, 3.0]));
        walls.push(s([4.8, -2.7], [7.3, -2.7]));
        walls.push(s([0.0, 9.0], [2.6, 9.0]));
        // Furniture reaching the floor: kitchen island, sink counter, sofa, sideboard.
        rect(1.5, 3.0, 2.6, 5.0, &mut walls);
        rect(-1.0, 5.0, -0.45, 7.3, &mut walls);
        rect(6.9, -0.3, 7.5, 2.3, &mut walls);
        rect(2.8, 2.15, 4.2, 2.6, &mut walls);
        let table_centre = [4.2, 0.8];
        let mut legs = Vec::new();
        for (dx, dy) in [(-0.45, -0.3), (0.45, -0.3), (-0.45, 0.3), (0.45, 0.3)] {
            legs.push(Circle {
                c: [table_centre[0] + dx, table_centre[1] + dy],
                r: 0.025,
            });
        }
        let nodes = vec![
            [-1.8, 1.45], // A_OUT
            [-0.6, 1.45], // A_IN
            [6.05, -2.0], // B_OUT
            [6.05, -0.7], // B_IN
            [1.35, 8.3],  // C_OUT
            [1.35, 7.0],  // C_IN
            [0.9, 1.3],   // HUB
            [1.8, 0.05],  // FRONT
            [3.0, -0.5],  // LIVING
            [0.7, 4.6],   // KITCHEN
            [0.1, 6.2],   // SINK
            [-0.1, 2.6],  // EMPTY
            [3.1, 1.9],   // TABLE_NW
            [5.6, -0.1],  // TABLE_SE
        ];
        use node::*;
        let edges = vec![
            (A_OUT, A_IN),
            (A_IN, HUB),
            (A_IN, EMPTY),
            (EMPTY, HUB),
            (EMPTY, KITCHEN),
            (HUB, KITCHEN),
            (HUB, FRONT),
            (HUB, TABLE_NW),
            (FRONT, LIVING),
            (LIVING, B_IN),
            (LIVING, TABLE_SE),
            (TABLE_SE, B_IN),
            (B_IN, B_OUT),
            (KITCHEN, SINK),
            (KITCHEN, C_IN),
            (C_IN, C_OUT),
        ];
        let seats = [
            ([4.2, 1.6], -PI / 2.0, TABLE_NW),
            ([4.2, 0.0], PI / 2.0, LIVING),
            ([3.2, 0.8], 0.0, LIVING),
            ([5.2, 0.8], PI, TABLE_SE),
        ];
        let mut chairs = Vec::new();
        for (seat, yaw, node) in seats {
            let feet = [
                seat[0] + 0.38 * f64::cos(yaw),
                seat[1] + 0.38 * f64::sin(yaw),
            ];
            chairs.push(Chair {
                seat,
                yaw,
                feet,
                node,
            });
            for (dx, dy) in [(-0.18, -0.18), (0.18, -0.18), (-0.18, 0.18), (0.18, 0.18)] {
                legs.push(Circle {
                    c: [seat[0] + dx, seat[1] + dy],
                    r: 0.015,
                });
            }
        }
        Self {
            walls,
            legs,
            nodes,
            edges,
            chairs,
            table_centre,
            sink_yaw: PI,
            laser: [0.10, 0.0, 0.20],
            kinect: [0.05, 0.0, 1.10],
        }
    }

    /// Inside and outside waypoints of a door.
    pub fn door_nodes(d: Door) -> (usize, usize) {
        match d {
            Door::A => (node::A_IN, node::A_OUT),
            Door::B => (node::B_IN, node::B_OUT),
            Door::C => (node::C_IN, node::C_OUT),
        }
    }

    /// Centre of a door's opening, on the wall line.
    pub fn door_point(d: Door) -> P2 {
        match d {
            Door::A => [-1.0, 1.45],
            Door::B => [6.05, -1.2],
            Door::C => [1.35, 7.5],
        }
    }

    /// Whether a floor point is inside the L-shaped room.
    pub fn in_room(p: P2) -> bool {
        let (x, y) = (p[0], p[1]);
        ((-1.0..=7.5).contains(&x) && (-1.2..=2.6).contains(&y))
            || ((-1.0..=2.6).contains(&x) && (2.6..=7.5).contains(&y))
    }

    /// Shortest waypoint path from node `from` to node `to` (Dijkstra on the small graph),
    /// as points including both ends.
    pub fn route(&self, from: usize, to: usize) -> Vec<P2> {
        let n = self.nodes.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut prev = vec![usize::MAX; n];
        let mut done = vec![false; n];
        dist[from] = 0.0;
        for _ in 0..n {
            let Some(u) = (0..n)
                .filter(|&i| !done[i])
                .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
            else {
                break;
            };
            if !dist[u].is_finite() {
                break;
            }
            done[u] = true;
            for &(a, b) in &self.edges {
                let v = if a == u {
                    b
                } else if b == u {
                    a
                } else {
                    continue;
                };
                let d = dist[u] + dist2(self.nodes[u], self.nodes[v]).sqrt();
                if d < dist[v] {
                    dist[v] = d;
                    prev[v] = u;
                }
            }
        }
        let mut path = vec![self.nodes[to]];
        let mut v = to;
        while v != from && prev[v] != usize::MAX {
            v = prev[v];
            path.push(self.nodes[v]);
        }
        path.reverse();
        path
    }

    /// Nearest waypoint to a point.
    pub fn nearest_node(&self, p: P2) -> usize {
        (0..self.nodes.len())
            .min_by(|&a, &b| dist2(self.nodes[a], p).total_cmp(&dist2(self.nodes[b], p)))
            .unwrap_or(0)
    }
}

pub fn dist2(a: P2, b: P2) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// Wraps an angle to (-pi, pi].
pub fn wrap(a: f64) -> f64 {
    let mut a = a % (2.0 * PI);
    if a <= -PI {
        a += 2.0 * PI;
    } else if a > PI {
        a -= 2.0 * PI;
    }
    a
}

/// Distance along the ray `o + t d` (|d| = 1) to a segment, if hit in front.
pub fn ray_segment(o: P2, d: P2, s: &Seg) -> Option<f64> {
    let e = [s.b[0] - s.a[0], s.b[1] - s.a[1]];
    let den = d[0] * e[1] - d[1] * e[0];
    if den.abs() < 1e-12 {
        return None;
    }
    let w = [s.a[0] - o[0], s.a[1] - o[1]];
    let t = (w[0] * e[1] - w[1] * e[0]) / den;
    let u = (w[0] * d[1] - w[1] * d[0]) / den;
    (t > 1e-6 && (0.0..=1.0).contains(&u)).then_some(t)
}

/// Distance along the ray `o + t d` (|d| = 1) to a circle's near side, if hit in front.
pub fn ray_circle(o: P2, d: P2, c: &Circle) -> Option<f64> {
    let w = [c.c[0] - o[0], c.c[1] - o[1]];
    let b = w[0] * d[0] + w[1] * d[1];
    let q = w[0] * w[0] + w[1] * w[1] - c.r * c.r;
    let disc = b * b - q;
    if disc < 0.0 {
        return None;
    }
    let t = b - disc.sqrt();
    (t > 1e-6).then_some(t)
}
