//! The welding cells `genframes.py` writes (K square frames for one robot, with the geometry
//! the prelude's derive rules read), as `.asm` text: shared by the planner's tests and its
//! criterion bench (which includes `support` by `#[path]`). Knows no planner API.
#![allow(dead_code)]

/// K square frames for one robot, as genframes.py writes them (with the geometry the welding
/// prelude's derive rules read: the hand-written `reach` and `corner90_at` facts agree with it).
pub fn frames(k: usize) -> String {
    frames_goals(k, None)
}

/// `frames(k)` keeping the first `goals` goals.
pub fn frames_goals(k: usize, goals: Option<usize>) -> String {
    let mut objs = vec![
        "arm: robot { base: [0, -450], reach: 100000 };".to_string(),
        "tray: container { at: [-350, 400] };".to_string(),
    ];
    let mut init = vec!["reach(arm, tray)".to_string()];
    let mut goal = Vec::new();
    let sides = [
        ("b", -12.5, -150.0, 0),
        ("r", 150.0, -12.5, 90),
        ("t", 12.5, 150.0, 0),
        ("l", -150.0, 12.5, 90),
    ];
    for i in 0..k {
        let cx = i as f64 * 400.0;
        for (s, dx, dy, angle) in sides {
            objs.push(format!(
                "f{i}{s}: fastener {{ at: [{}, {dy}], angle: {angle} }}; t{i}{s}: tube {{ length: 300, diameter: 25 }};",
                cx + dx
            ));
            init.push(format!(
                "in(t{i}{s}, tray), empty(f{i}{s}), reach(arm, f{i}{s})"
            ));
        }
        for j in 0..4 {
            let (a, b) = (sides[j].0, sides[(j + 1) % 4].0);
            init.push(format!("corner90_at(f{i}{a}, f{i}{b})"));
            goal.push(format!("corner90(t{i}{a}, t{i}{b})"));
        }
    }
    if let Some(n) = goals {
        goal.truncate(n);
    }
    format!(
        "use std::welding;\nproblem p: welding {{\n objects {{ {} }}\n init {{ {}; }}\n goal {{ {}; }}\n}}\n",
        objs.join(" "),
        init.join(", "),
        goal.join(", ")
    )
}
