// The cell in 3D: table, trays, clamps, tubes and arms built from the run's geometry (the
// report's `sketch`), orbit controls, and a replay of the motion trace with play, pause,
// speed and a scrubber; welds appear when they are made, a failure is shown where and when
// it happened. Millimetres, z up, the table top at z = 0 (as in the sim).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { decodeTrace, sample, armDims, forward } from './trace.js';

const mat = (color, extra = {}) => new THREE.MeshStandardMaterial({ color, roughness: 0.6, metalness: 0.1, ...extra });

function between(mesh, a, b) {
  const va = new THREE.Vector3(...a), vb = new THREE.Vector3(...b);
  const len = va.distanceTo(vb);
  mesh.position.copy(va).add(vb).multiplyScalar(0.5);
  mesh.scale.set(1, Math.max(len, 1e-3), 1);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), vb.clone().sub(va).normalize());
}

export class Cell3D {
  constructor(root, ui) {
    this.root = root;
    this.ui = ui; // {play, speed, scrub, time, banner, onStep}
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.domElement.id = 'cell-canvas';
    root.append(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xeef1f5);
    this.camera = new THREE.PerspectiveCamera(40, 1, 10, 20000);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(900, -1400, 1100);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(600, -800, 1500);
    this.scene.add(sun);
    this.world = new THREE.Group();
    this.scene.add(this.world);
    this.playing = false;
    this.speed = 1;
    this.t = 0;
    this.frames = 0;
    this.renderedSince = performance.now();
    window.__replay = { frames: 0, seconds: 0, t: 0, end: 0, playing: false, welds: 0, failed: false };
    new ResizeObserver(() => this.resize()).observe(root);
    this.resize();
    let last = performance.now();
    const loop = (now) => {
      const dt = (now - last) / 1000;
      last = now;
      if (this.playing && this.decoded) {
        this.setTime(Math.min(this.t + dt * this.speed, this.decoded.end));
        if (this.t >= this.decoded.end) this.pause();
        window.__replay.frames += 1;
        window.__replay.seconds += dt;
      }
      this.controls.update();
      this.renderer.render(this.scene, this.camera);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  resize() {
    const w = this.root.clientWidth || 400, h = this.root.clientHeight || 300;
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // Build the cell from a run's report and trace; the replay starts at the first frame.
  load(report, trace) {
    this.world.clear();
    this.pause();
    const sk = report.sketch;
    this.decoded = decodeTrace(trace, report);
    const [lo, hi] = sk.table;
    const table = new THREE.Mesh(new THREE.BoxGeometry(hi[0] - lo[0], hi[1] - lo[1], 40), mat(0xc8b89a));
    table.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, -20);
    table.name = 'table';
    this.world.add(table);
    const longest = Math.max(200, ...sk.tubes.map((t) => t[1]));
    for (const [name, at] of sk.containers) {
      const tray = new THREE.Mesh(new THREE.BoxGeometry(longest + 40, 220, 8), mat(0x5d7b9d));
      tray.position.set(at[0], at[1], 4);
      tray.name = `tray ${name}`;
      this.world.add(tray);
    }
    const radius = Math.max(5, ...sk.tubes.map((t) => t[2]));
    for (const [name, believed, actual, angle] of sk.fasteners) {
      const g = new THREE.Group();
      g.name = `clamp ${name}`;
      for (const s of [-1, 1]) for (const side of [-1, 1]) {
        const rail = new THREE.Mesh(new THREE.BoxGeometry(40, 6, 2.4 * radius), mat(0x555a60, { metalness: 0.5 }));
        rail.position.set(s * 90, side * (radius + 4), 1.2 * radius);
        g.add(rail);
      }
      g.position.set(actual[0], actual[1], 0);
      g.rotation.z = (angle * Math.PI) / 180;
      this.world.add(g);
      if (Math.hypot(actual[0] - believed[0], actual[1] - believed[1]) > 0.5) {
        const ghost = new THREE.Mesh(new THREE.RingGeometry(radius * 1.5, radius * 2, 32), mat(0xd08000, { side: THREE.DoubleSide }));
        ghost.position.set(believed[0], believed[1], 0.5);
        this.world.add(ghost);
      }
    }
    this.tubes = new Map();
    for (const [name, length, r] of sk.tubes) {
      const geo = new THREE.CylinderGeometry(r, r, length, 24);
      geo.rotateZ(-Math.PI / 2); // along local x, as the sim's capsules
      const m = new THREE.Mesh(geo, mat(0xb0b8c0, { metalness: 0.6, roughness: 0.35 }));
      m.name = `tube ${name}`;
      this.world.add(m);
      this.tubes.set(name, m);
    }
    this.arms = sk.robots.map(([name, base, reach]) => {
      const dims = armDims(base, reach);
      const g = new THREE.Group();
      g.name = `arm ${name}`;
      const cyl = (r, color) => { const m = new THREE.Mesh(new THREE.CylinderGeometry(r, r, 1, 20), mat(color)); g.add(m); return m; };
      const links = { column: cyl(55, 0xe07020), upper: cyl(35, 0xe88a3a), fore: cyl(28, 0xe88a3a), tool: cyl(14, 0x444444) };
      const joints = [0, 1, 2].map(() => { const s = new THREE.Mesh(new THREE.SphereGeometry(40, 20, 14), mat(0x333333)); g.add(s); return s; });
      const foot = new THREE.Mesh(new THREE.CylinderGeometry(90, 90, 20, 28), mat(0x333333));
      foot.rotation.x = Math.PI / 2;
      foot.position.set(base[0], base[1], 10);
      g.add(foot);
      this.world.add(g);
      return { dims, links, joints };
    });
    this.weldMarks = this.decoded.welds.map((w) => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(radius * 0.9, 16, 12), mat(0xff5a00, { emissive: 0x802000 }));
      m.position.set(...w.point);
      m.visible = false;
      m.name = `weld ${w.a}-${w.b}`;
      this.world.add(m);
      return { w, m };
    });
    this.failMark = null;
    if (this.decoded.failure) {
      const m = new THREE.Mesh(new THREE.TorusGeometry(radius * 4, radius * 0.5, 12, 40), mat(0xe00000, { emissive: 0x600000 }));
      m.visible = false;
      m.name = 'failure';
      this.world.add(m);
      this.failMark = m;
    }
    const cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2, span = Math.max(hi[0] - lo[0], hi[1] - lo[1]);
    this.controls.target.set(cx, cy, 0);
    this.camera.position.set(cx + span * 0.9, cy - span * 1.6, span * 1.3);
    this.ui.scrub.max = '1000';
    this.setTime(this.decoded.start);
    window.__replay = { frames: 0, seconds: 0, t: this.t, end: this.decoded.end, playing: false, welds: 0, failed: false };
  }

  setTime(t) {
    if (!this.decoded) return;
    this.t = t;
    const s = sample(this.decoded, t);
    if (s) {
      for (const [name, m] of this.tubes) {
        const p = s.tubes.get(name);
        m.visible = !!p;
        if (p) { m.position.set(...p.p); m.quaternion.set(...p.q); }
      }
      this.arms.forEach((arm, i) => {
        const q = s.arms[i];
        if (!q) return;
        const k = forward(arm.dims, q);
        between(arm.links.column, k.base, k.shoulder);
        between(arm.links.upper, k.shoulder, k.elbow);
        between(arm.links.fore, k.elbow, k.wrist);
        between(arm.links.tool, k.wrist, k.tcp);
        arm.joints[0].position.set(...k.shoulder);
        arm.joints[1].position.set(...k.elbow);
        arm.joints[2].position.set(...k.wrist);
        arm.tcp = k.tcp;
      });
    }
    let shown = 0;
    for (const { w, m } of this.weldMarks) { m.visible = t >= w.t - 1e-9; if (m.visible) shown++; }
    const f = this.decoded.failure;
    const failed = !!f && t >= f.time - 1e-9;
    if (this.failMark) {
      this.failMark.visible = failed;
      if (failed) this.failMark.position.copy(this.failurePlace(f, s));
    }
    const span = this.decoded.end - this.decoded.start;
    this.ui.scrub.value = String(span > 0 ? Math.round(((t - this.decoded.start) / span) * 1000) : 1000);
    const step = s?.step ?? null;
    this.ui.time.textContent = `t = ${t.toFixed(2)} s / ${this.decoded.end.toFixed(2)} s` + (step ? `, step ${step}` : '') + `, welds ${shown}/${this.weldMarks.length}`;
    this.ui.time.dataset.welds = String(shown);
    this.ui.time.dataset.step = step == null ? '' : String(step);
    this.ui.banner.hidden = !failed;
    if (failed) {
      this.ui.banner.textContent = `failed${f.step ? ` in plan step ${f.step}` : ''} at t = ${f.time.toFixed(2)} s: ${f.command}: ${f.reason}`;
      this.ui.banner.dataset.step = f.step == null ? '' : String(f.step);
    }
    Object.assign(window.__replay, { t, welds: shown, failed });
    this.ui.onStep?.(step);
  }

  // Where a failure happened: the tube or clamp its command names, else the arm's tool.
  failurePlace(f, s) {
    const names = (f.command.match(/[A-Za-z_][A-Za-z0-9_]*/g) ?? []);
    for (const n of names) {
      const tube = s?.tubes.get(n);
      if (tube) return new THREE.Vector3(...tube.p);
    }
    for (const n of names) {
      const clamp = this.world.getObjectByName(`clamp ${n}`);
      if (clamp) return clamp.position.clone();
    }
    const tcp = this.arms[0]?.tcp;
    return tcp ? new THREE.Vector3(...tcp) : new THREE.Vector3();
  }

  play() {
    if (!this.decoded) return;
    if (this.t >= this.decoded.end) this.setTime(this.decoded.start);
    this.playing = true;
    window.__replay.playing = true;
    this.ui.play.textContent = 'Pause';
  }
  pause() {
    this.playing = false;
    if (window.__replay) window.__replay.playing = false;
    this.ui.play.textContent = 'Play';
  }
  toggle() { if (this.playing) this.pause(); else this.play(); }
  scrubTo(fraction) {
    if (!this.decoded) return;
    this.setTime(this.decoded.start + fraction * (this.decoded.end - this.decoded.start));
  }
}
