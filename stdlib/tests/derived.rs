//! Facts derived from the geometry: the `*_derived.asm` examples (no reach or joint facts
//! written) plan to the same lengths as their hand-written originals, and on random cells the
//! facts `std::welding`'s `derive` rules produce are exactly the ones `stdlib::geometry` computes.

use std::collections::BTreeSet;

use stdlib::geometry::{self, Clamp, TubeSize};

use crate::support::{compile_named, plan, root};

#[test]
fn derived_examples_plan_to_the_same_lengths() {
    for name in ["corner", "tee", "butt", "frame", "two_arms"] {
        let read = |file: String| {
            let path = root().join("examples").join(&file);
            let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
            let (_, program) = compile_named(&file, &text);
            let (_, plan, _) = plan(&program);
            plan.steps.len()
        };
        let hand = read(format!("{name}.asm"));
        let derived = read(format!("{name}_derived.asm"));
        assert_eq!(hand, derived, "{name}: plan lengths differ");
    }
}

/// A small deterministic generator (no dependency needed).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[(self.next() * items.len() as f64) as usize % items.len()]
    }
}

#[test]
fn derived_facts_equal_the_geometry_modules_on_random_cells() {
    let mut rng = Lcg(15);
    let mut positives = 0;
    for cell in 0..40 {
        let tubes: Vec<TubeSize> = (0..2)
            .map(|_| TubeSize {
                length: rng.pick(&[200.0, 300.0, 400.0]),
                diameter: rng.pick(&[20.0, 25.0]),
            })
            .collect();
        // Fasteners built from joints of the cell's tubes (so facts exist), jittered or not.
        let mut clamps: Vec<Clamp> = Vec::new();
        for _ in 0..3 {
            let (a, b) = (rng.pick(&tubes), rng.pick(&tubes));
            let base = Clamp {
                at: [rng.next() * 1000.0 - 500.0, rng.next() * 1000.0 - 500.0],
                angle_deg: rng.pick(&[0.0, 90.0, 180.0, 270.0, 33.0]),
            };
            let u = geometry::dir(base.angle_deg);
            let n = [-u[1], u[0]];
            let jitter = rng.pick(&[0.0, 0.0, 2.0, 5.0, 40.0]);
            let kind = rng.pick(&[0, 1, 2]);
            let other = match kind {
                // corner: b square to a, a's end against b's side, flush with b's end
                0 => {
                    let along = a.length / 2.0 + b.diameter / 2.0 + jitter;
                    let side = b.length / 2.0 - a.diameter / 2.0;
                    Clamp {
                        at: [
                            base.at[0] + u[0] * along - n[0] * side,
                            base.at[1] + u[1] * along - n[1] * side,
                        ],
                        angle_deg: base.angle_deg + 90.0,
                    }
                }
                // tee: b square to a, a's end on b's middle
                1 => {
                    let along = a.length / 2.0 + b.diameter / 2.0 + jitter;
                    Clamp {
                        at: [base.at[0] + u[0] * along, base.at[1] + u[1] * along],
                        angle_deg: base.angle_deg + 90.0,
                    }
                }
                // butt: on a's axis, ends touching
                _ => {
                    let along = (a.length + b.length) / 2.0 + jitter;
                    Clamp {
                        at: [base.at[0] + u[0] * along, base.at[1] + u[1] * along],
                        angle_deg: base.angle_deg + rng.pick(&[0.0, 180.0, 3.0]),
                    }
                }
            };
            clamps.push(base);
            clamps.push(other);
        }
        let robot = (
            [rng.next() * 400.0 - 200.0, -600.0],
            500.0 + rng.next() * 500.0,
        );
        let mut text = format!(
            "use std::welding;\nproblem r{cell}: welding {{\n objects {{\n  arm: robot {{ base: [{}, {}], reach: {} }};\n",
            robot.0[0], robot.0[1], robot.1
        );
        for (i, c) in clamps.iter().enumerate() {
            text += &format!(
                "  f{i}: fastener {{ at: [{}, {}], angle: {} }};\n",
                c.at[0], c.at[1], c.angle_deg
            );
        }
        for (i, t) in tubes.iter().enumerate() {
            text += &format!(
                "  t{i}: tube {{ length: {}, diameter: {} }};\n",
                t.length, t.diameter
            );
        }
        text += " }\n init { empty(f0); }\n goal { in(t0, f0); }\n}\n";
        let (_, program) = compile_named("random.asm", &text);
        let derived = planner::numeric::with_derived(&program);
        let got: BTreeSet<String> = derived
            .problem
            .init
            .iter()
            .map(|a| program.fmt_atom(a.pred, &a.args))
            .filter(|f| !f.starts_with("empty"))
            .collect();
        let mut want = BTreeSet::new();
        for (i, c) in clamps.iter().enumerate() {
            if geometry::reaches(robot.0, robot.1, c.at).1 {
                want.insert(format!("reach(arm, f{i})"));
            }
            for (j, d) in clamps.iter().enumerate() {
                let some = |f: fn(Clamp, TubeSize, Clamp, TubeSize) -> bool| {
                    tubes
                        .iter()
                        .any(|&a| tubes.iter().any(|&b| f(*c, a, *d, b)))
                };
                for (pred, f) in [
                    ("corner90_at", geometry::corner90 as fn(_, _, _, _) -> bool),
                    ("tee_at", geometry::tee),
                    ("butt_at", geometry::butt),
                ] {
                    if some(f) {
                        want.insert(format!("{pred}(f{i}, f{j})"));
                    }
                }
            }
        }
        positives += want.iter().filter(|f| !f.starts_with("reach")).count();
        assert_eq!(got, want, "cell {cell}:\n{text}");
    }
    assert!(positives > 20, "the cells have joints to find: {positives}");
}

/// The planner's side of the geometry (the plan relations `std::welding` derives) and the
/// sandbox's side (closest points of the clamped tubes' axes in space, `geometry::classify`,
/// which `sim::judge` calls) name the same joint for exact joints at any pose.
#[test]
fn the_plan_relations_and_the_sandboxs_judge_agree_on_random_exact_joints() {
    let mut rng = Lcg(1515);
    for case in 0..300 {
        let size = |rng: &mut Lcg| TubeSize {
            length: 150.0 + rng.next() * 350.0,
            diameter: rng.pick(&[20.0, 25.0]),
        };
        let (a, b) = (size(&mut rng), size(&mut rng));
        let fa = Clamp {
            at: [rng.next() * 800.0 - 400.0, rng.next() * 800.0 - 400.0],
            angle_deg: rng.next() * 360.0,
        };
        let u = geometry::dir(fa.angle_deg);
        let n = [-u[1], u[0]];
        let kind = rng.pick(&[
            geometry::Joint::Corner90,
            geometry::Joint::Tee,
            geometry::Joint::Butt,
        ]);
        let (along, side, turn) = match kind {
            geometry::Joint::Corner90 => (
                a.length / 2.0 + b.diameter / 2.0,
                b.length / 2.0 - a.diameter / 2.0,
                rng.pick(&[90.0, 270.0]),
            ),
            geometry::Joint::Tee => (a.length / 2.0 + b.diameter / 2.0, 0.0, 90.0),
            geometry::Joint::Butt => ((a.length + b.length) / 2.0, 0.0, rng.pick(&[0.0, 180.0])),
        };
        let fb = Clamp {
            at: [
                fa.at[0] + u[0] * along - n[0] * side,
                fa.at[1] + u[1] * along - n[1] * side,
            ],
            angle_deg: fa.angle_deg + turn,
        };
        let plan = [
            geometry::corner90(fa, a, fb, b),
            geometry::tee(fa, a, fb, b),
            geometry::butt(fa, a, fb, b),
        ];
        let (judged, stem, m) = geometry::classify(
            &geometry::clamped_segment(fa, a, 40.0),
            &geometry::clamped_segment(fb, b, 40.0),
        );
        let want = match kind {
            geometry::Joint::Corner90 => [true, false, false],
            geometry::Joint::Tee => [false, true, false],
            geometry::Joint::Butt => [false, false, true],
        };
        assert_eq!(
            plan, want,
            "case {case}: {kind:?} {fa:?} {a:?} {fb:?} {b:?}"
        );
        assert_eq!(judged, Some(kind), "case {case}: the judge: {m:?}");
        if kind == geometry::Joint::Tee {
            assert_eq!(stem, Some(true), "case {case}: a is the stem");
        }
    }
}
