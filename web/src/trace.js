// The one place that knows the motion trace's format (`asmplan run --trace`): it turns a run's
// trace and report into frames for the replay: the sim's 30 Hz `asmplan-trace` (docs/sim.md),
// steps 1-based like the run report; the replay interpolates between frames.

export function decodeTrace(trace, report) {
  const frames = framesOf(trace);
  frames.sort((a, b) => a.t - b.t);
  const end = Math.max(frames.length ? frames[frames.length - 1].t : 0, report?.failure?.time ?? 0);
  // When each weld was made: the end of the weld command of its step, else that step's last frame.
  const welds = (report?.welds ?? []).map((w) => {
    let t = null;
    const rec = (report.steps ?? []).find((s) => s.step === w.step);
    const cmd = rec?.commands?.find((c) => c.call.includes('weld') && c.call.includes(w.a) && c.call.includes(w.b))
      ?? rec?.commands?.find((c) => c.call.includes('weld'));
    if (cmd) t = cmd.end;
    if (t == null) {
      const last = frames.filter((f) => f.step === w.step).pop();
      t = last ? last.t : end;
    }
    return { a: w.a, b: w.b, point: w.point, t, step: w.step };
  });
  const failure = report?.failure ? { ...report.failure } : null;
  return { frames, start: frames.length ? frames[0].t : 0, end, welds, failure };
}

// The sim's motion trace (`asmplan-trace`, docs/sim.md): `moving` names the bodies whose poses
// each frame lists ([x, y, z, qx, qy, qz, qw]); steps are 1-based, as in every output.
function framesOf(trace) {
  if (trace?.format !== 'asmplan-trace') return [];
  const names = (trace.moving ?? []).map((id) => trace.bodies?.[id]?.object);
  return (trace.frames ?? []).map((f) => ({
    t: f.t,
    step: f.step ?? null,
    tubes: new Map((f.poses ?? []).map((p, i) => [names[i], { p: p.slice(0, 3), q: p.slice(3, 7) }])),
    arms: f.joints ?? [],
  }));
}

const lerp = (a, b, u) => a + (b - a) * u;

function slerp(a, b, u) {
  let [ax, ay, az, aw] = a;
  let [bx, by, bz, bw] = b;
  let d = ax * bx + ay * by + az * bz + aw * bw;
  if (d < 0) { bx = -bx; by = -by; bz = -bz; bw = -bw; d = -d; }
  if (d > 0.9995) {
    const r = [lerp(ax, bx, u), lerp(ay, by, u), lerp(az, bz, u), lerp(aw, bw, u)];
    const n = Math.hypot(...r) || 1;
    return r.map((x) => x / n);
  }
  const th = Math.acos(d), s = Math.sin(th);
  const wa = Math.sin((1 - u) * th) / s, wb = Math.sin(u * th) / s;
  return [ax * wa + bx * wb, ay * wa + by * wb, az * wa + bz * wb, aw * wa + bw * wb];
}

// The state at time t: tube poses and arm joints, interpolated between the frames around t.
export function sample(decoded, t) {
  const fs = decoded.frames;
  if (!fs.length) return null;
  if (t <= fs[0].t) return { ...fs[0] };
  if (t >= fs[fs.length - 1].t) return { ...fs[fs.length - 1] };
  let lo = 0, hi = fs.length - 1;
  while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (fs[mid].t <= t) lo = mid; else hi = mid; }
  const a = fs[lo], b = fs[hi];
  const u = (t - a.t) / Math.max(1e-9, b.t - a.t);
  const tubes = new Map();
  for (const [name, pa] of a.tubes) {
    const pb = b.tubes.get(name) ?? pa;
    tubes.set(name, { p: pa.p.map((x, i) => lerp(x, pb.p[i], u)), q: slerp(pa.q, pb.q, u) });
  }
  const arms = a.arms.map((qa, i) => qa.map((x, j) => lerp(x, (b.arms[i] ?? qa)[j], u)));
  return { t, step: b.step, tubes, arms };
}

// The arm's forward kinematics, as sim/src/kinematics.rs: points of base, shoulder, elbow,
// wrist centre and tool centre, for drawing the links.
export function armDims(base, reach) {
  const shoulder = 350, tool = 160, drop = shoulder - (20 + tool);
  const need = Math.sqrt(reach * reach + drop * drop) * 1.08;
  return { base, reach, shoulder, upper: need * 0.5, fore: need * 0.5, tool };
}

// 3x3 rotations as row-major arrays.
const mul = (A, B) => {
  const C = new Array(9).fill(0);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) for (let k = 0; k < 3; k++) C[i * 3 + j] += A[i * 3 + k] * B[k * 3 + j];
  return C;
};
const app = (R, v) => [0, 1, 2].map((i) => R[i * 3] * v[0] + R[i * 3 + 1] * v[1] + R[i * 3 + 2] * v[2]);
const add = (a, b) => a.map((x, i) => x + b[i]);
const rz = (a) => [Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a), 0, 0, 0, 1];
const ry = (a) => [Math.cos(a), 0, Math.sin(a), 0, 1, 0, -Math.sin(a), 0, Math.cos(a)];
const rx = (a) => [1, 0, 0, 0, Math.cos(a), -Math.sin(a), 0, Math.sin(a), Math.cos(a)];

export function forward(d, q) {
  const base = [d.base[0], d.base[1], 0];
  const r1 = rz(q[0]);
  const shoulder = add(base, [0, 0, d.shoulder]);
  const rUpper = mul(r1, ry(-q[1]));
  const elbow = add(shoulder, app(rUpper, [d.upper, 0, 0]));
  const rFore = mul(rUpper, ry(q[2]));
  const wrist = add(elbow, app(rFore, [d.fore, 0, 0]));
  const rWrist = mul(mul(rFore, rx(q[3])), ry(q[4]));
  const rTool = mul(mul(rWrist, rx(q[5])), ry(Math.PI / 2));
  const tcp = add(wrist, app(rTool, [0, 0, d.tool]));
  return { base, shoulder, elbow, wrist, tcp, rTool };
}
