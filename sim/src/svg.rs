//! The table from above as an SVG string: table, arm bases with reach circles, trays, fasteners
//! (where believed, and where they stand if moved), tubes at their final poses, and welds: goal
//! joints found (green), goal joints missing (red, at the fasteners' meeting point), extra welds.
//! It draws a finished `Report`; it knows no cell and no physics.

use crate::report::{Report, Verdict};
use std::fmt::Write;

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Report {
    /// Millimetres on the table become SVG units; y is flipped so +y points up as on a plan.
    pub fn svg(&self) -> String {
        let ((lo, hi), margin) = (self.sketch.table, 40.0);
        let mut min = lo;
        let mut max = hi;
        for (_, b, r) in &self.sketch.robots {
            min = [min[0].min(b[0] - r), min[1].min(b[1] - r)];
            max = [max[0].max(b[0] + r), max[1].max(b[1] + r)];
        }
        let (w, h) = (
            max[0] - min[0] + 2.0 * margin,
            max[1] - min[1] + 2.0 * margin + 40.0,
        );
        let x = |v: f64| v - min[0] + margin;
        let y = |v: f64| max[1] - v + margin;
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {w:.0} {h:.0}" width="{w:.0}" height="{h:.0}" font-family="sans-serif" font-size="14">"#
        );
        let _ = writeln!(s, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##);
        let _ = writeln!(
            s,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#eeeeee" stroke="#999999"/>"##,
            x(lo[0]),
            y(hi[1]),
            hi[0] - lo[0],
            hi[1] - lo[1]
        );
        for (name, b, r) in &self.sketch.robots {
            let _ = writeln!(
                s,
                r##"<circle cx="{:.1}" cy="{:.1}" r="{r:.1}" fill="none" stroke="#6a5acd" stroke-dasharray="8 6"/><circle cx="{:.1}" cy="{:.1}" r="30" fill="#6a5acd"/><text x="{:.1}" y="{:.1}" fill="#6a5acd">{} (reach {r:.0})</text>"##,
                x(b[0]),
                y(b[1]),
                x(b[0]),
                y(b[1]),
                x(b[0]) + 36.0,
                y(b[1]) + 5.0,
                esc(name)
            );
        }
        for (name, at) in &self.sketch.containers {
            let _ = writeln!(
                s,
                r##"<text x="{:.1}" y="{:.1}" fill="#8b5a2b">{}</text>"##,
                x(at[0]) - 20.0,
                y(at[1]) - 90.0,
                esc(name)
            );
        }
        for (name, at, actual, angle) in &self.sketch.fasteners {
            for (p, colour) in [(actual, "#4682b4"), (at, "#4682b4")] {
                let _ = writeln!(
                    s,
                    r##"<rect x="-85" y="-20" width="170" height="40" fill="none" stroke="{colour}" stroke-width="2" transform="translate({:.1} {:.1}) rotate({:.1})"/>"##,
                    x(p[0]),
                    y(p[1]),
                    -angle
                );
            }
            if at != actual {
                let _ = writeln!(
                    s,
                    r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#d2691e" stroke-width="2" marker-end="none"/><text x="{:.1}" y="{:.1}" fill="#d2691e">moved</text>"##,
                    x(at[0]),
                    y(at[1]),
                    x(actual[0]),
                    y(actual[1]),
                    x(actual[0]) + 6.0,
                    y(actual[1]) - 24.0
                );
            }
            let _ = writeln!(
                s,
                r##"<text x="{:.1}" y="{:.1}" fill="#4682b4" font-size="12">{}</text>"##,
                x(at[0]) + 4.0,
                y(at[1]) + 36.0,
                esc(name)
            );
        }
        for p in &self.final_poses {
            let Some((_, len, r)) = self.sketch.tubes.iter().find(|t| t.0 == p.name) else {
                continue;
            };
            let _ = writeln!(
                s,
                r##"<rect x="{:.1}" y="{:.1}" width="{len:.1}" height="{:.1}" rx="{r:.1}" fill="#c0c0c0" stroke="#333333" transform="translate({:.1} {:.1}) rotate({:.1})"/><text x="{:.1}" y="{:.1}" font-size="12">{}</text>"##,
                -len / 2.0,
                -r,
                2.0 * r,
                x(p.centre[0]),
                y(p.centre[1]),
                -p.yaw_deg,
                x(p.centre[0]) - 14.0,
                y(p.centre[1]) - r - 4.0,
                esc(&p.name)
            );
        }
        for j in self.joints.iter().filter(|j| j.welded) {
            let goal = self.goals.iter().find(|g| {
                g.goal.contains(&format!("({}, {})", j.a, j.b))
                    || g.goal.contains(&format!("({}, {})", j.b, j.a))
            });
            let colour = match goal {
                Some(g) if g.verified => "#2e8b57",
                Some(_) => "#dc143c",
                None => "#ff8c00",
            };
            let _ = writeln!(
                s,
                r##"<circle cx="{:.1}" cy="{:.1}" r="11" fill="{colour}" fill-opacity="0.8"/>"##,
                x(j.point[0]),
                y(j.point[1])
            );
        }
        let missing: Vec<&str> = self
            .goals
            .iter()
            .filter(|g| !g.verified)
            .map(|g| g.goal.as_str())
            .collect();
        let verdict = match self.verdict {
            Verdict::AllVerified => format!(
                "all {} joints verified (green: goal weld found)",
                self.goals.len()
            ),
            Verdict::ExecutionFailed => format!(
                "execution failed: {}",
                self.failure
                    .as_ref()
                    .map_or(String::new(), |f| f.to_string())
            ),
            Verdict::GoalsUnmet => format!("not verified: {}", missing.join(", ")),
        };
        let _ = writeln!(
            s,
            r##"<text x="{margin:.0}" y="{:.0}" fill="{}">{}</text>"##,
            h - 14.0,
            if self.all_verified() {
                "#2e8b57"
            } else {
                "#dc143c"
            },
            esc(&verdict)
        );
        s.push_str("</svg>\n");
        s
    }
}
