// The animated mode shape: the body's bounding box and the isolators, moved by the rigid-body
// displacement u + θ × (p − cg) of the chosen mode, drawn in an orthographic view on a canvas.
// Drag to rotate, wheel to zoom; play/pause and an amplitude factor.
"use strict";

class View3D {
  constructor(canvas) {
    this.canvas = canvas;
    this.yaw = -0.6;
    this.pitch = 0.45;
    this.zoom = 1;
    this.playing = true;
    this.scale = 1; // the user's amplitude factor on the 8 % default
    this.time = 0;
    this.w = 400;
    this.h = 250;
    this.geometry = null;
    this.shape = null;
    let drag = null;
    canvas.addEventListener("mousedown", (e) => (drag = { x: e.clientX, y: e.clientY }));
    window.addEventListener("mouseup", () => (drag = null));
    window.addEventListener("mousemove", (e) => {
      if (!drag) return;
      this.yaw += (e.clientX - drag.x) * 0.01;
      this.pitch = Math.max(-1.5, Math.min(1.5, this.pitch + (e.clientY - drag.y) * 0.01));
      drag = { x: e.clientX, y: e.clientY };
    });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      this.zoom = Math.max(0.2, Math.min(8, this.zoom * Math.exp(-e.deltaY * 0.001)));
    }, { passive: false });
    let last = null;
    const frame = (t) => {
      if (this.playing && last !== null) this.time += (t - last) / 1000;
      last = t;
      this.draw(this.time);
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  setModel(view, modes, index) {
    this.modes = modes;
    if (!view) {
      this.geometry = null;
      return;
    }
    const m = view.model;
    const isolators = m.isolators.map((i) => ({ name: i.name, at: i.position, axial: i.axes.slice(0, 3) }));
    let [lo, hi] = view.shape_bounds ?? View3D.inertiaBox(m.body);
    // A point mass (or an inertia no box has): the box spans the isolators and the CG.
    if (hi.some((v, k) => !(v > lo[k]))) {
      const all = [m.body.cg, ...isolators.map((i) => i.at)];
      lo = [0, 1, 2].map((k) => Math.min(...all.map((p) => p[k])));
      hi = [0, 1, 2].map((k) => Math.max(...all.map((p) => p[k])));
    }
    const corners = [];
    for (let c = 0; c < 8; c++) corners.push([c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]]);
    const all = [...corners, ...isolators.map((i) => i.at)];
    const centre = [0, 1, 2].map((k) => (Math.min(...all.map((p) => p[k])) + Math.max(...all.map((p) => p[k]))) / 2);
    const size = Math.max(...[0, 1, 2].map((k) => Math.max(...all.map((p) => p[k])) - Math.min(...all.map((p) => p[k]))), 1e-9);
    this.geometry = { cg: m.body.cg, corners, isolators, centre, size };
    this.setMode(index);
  }

  // For drawing only: the homogeneous box about the CG whose moments are the typed Ixx, Iyy, Izz
  // (Ixx = m(b² + c²)/12, …), so that a model without a shape still shows its proportions.
  static inertiaBox(body) {
    const { xx, yy, zz } = body.inertia, m = body.mass;
    const half = [yy + zz - xx, xx + zz - yy, xx + yy - zz].map((s) => Math.sqrt((6 * s) / m) / 2);
    return [body.cg.map((c, k) => c - half[k]), body.cg.map((c, k) => c + half[k])];
  }

  setMode(index) {
    this.shape = this.modes && this.modes[index] ? this.modes[index].shape : null;
    if (!this.shape || !this.geometry) return;
    // Scale so that the largest displacement of a corner or isolator is 8 % of the model's size.
    const pts = [...this.geometry.corners, ...this.geometry.isolators.map((i) => i.at)];
    const largest = Math.max(...pts.map((p) => Math.hypot(...this.displacement(p, 1))), 1e-30);
    this.amplitude = (0.08 * this.geometry.size) / largest;
  }

  displacement(p, scale) {
    const s = this.shape, c = this.geometry.cg;
    const r = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
    return [
      scale * (s[0] + s[4] * r[2] - s[5] * r[1]),
      scale * (s[1] + s[5] * r[0] - s[3] * r[2]),
      scale * (s[2] + s[3] * r[1] - s[4] * r[0]),
    ];
  }

  project(p) {
    const g = this.geometry;
    const x = p[0] - g.centre[0], y = p[1] - g.centre[1], z = p[2] - g.centre[2];
    const cy = Math.cos(this.yaw), sy = Math.sin(this.yaw), cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    const x1 = x * cy - y * sy, y1 = x * sy + y * cy;
    const z2 = y1 * sp + z * cp;
    const s = (0.6 * Math.min(this.w, this.h) * this.zoom) / g.size;
    return [this.w / 2 + s * x1, this.h / 2 - s * z2];
  }

  draw(t) {
    const { g, w, h } = Plot.fit(this.canvas);
    this.w = w;
    this.h = h;
    if (!this.geometry) {
      g.fillStyle = "#777";
      g.font = "13px sans-serif";
      g.fillText("solve a valid model to see its mode shapes", 20, h / 2);
      return;
    }
    const geo = this.geometry;
    const phase = this.shape ? Math.sin(2 * Math.PI * 0.5 * t) * this.amplitude * this.scale : 0;
    const moved = (p) => (this.shape ? p.map((v, k) => v + this.displacement(p, phase)[k]) : p);
    const EDGES = [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]];
    const line = (a, b) => {
      const [ax, ay] = this.project(a), [bx, by] = this.project(b);
      g.beginPath(); g.moveTo(ax, ay); g.lineTo(bx, by); g.stroke();
    };
    g.lineWidth = 1;
    g.setLineDash([4, 4]);
    g.strokeStyle = "#aaa";
    for (const [a, b] of EDGES) line(geo.corners[a], geo.corners[b]);
    g.setLineDash([]);
    g.lineWidth = 2;
    g.strokeStyle = "#1f5fa8";
    for (const [a, b] of EDGES) line(moved(geo.corners[a]), moved(geo.corners[b]));
    // Each isolator: a spring from its fixed base (along −axial) to its moving end on the body.
    g.font = "12px sans-serif";
    for (const iso of geo.isolators) {
      const base = iso.at.map((v, k) => v - 0.12 * geo.size * iso.axial[k]);
      const end = moved(iso.at);
      g.strokeStyle = "#c0392b";
      line(base, end);
      const [ex, ey] = this.project(end);
      g.fillStyle = "#c0392b";
      g.fillRect(ex - 3, ey - 3, 6, 6);
      g.fillText(iso.name, ex + 5, ey - 5);
      const [bx, by] = this.project(base);
      g.fillStyle = "#555";
      g.fillRect(bx - 5, by - 1, 10, 3);
    }
    const [cx, cy] = this.project(moved(geo.cg));
    g.fillStyle = "#000";
    g.beginPath(); g.arc(cx, cy, 4, 0, 2 * Math.PI); g.fill();
    g.fillText("CG", cx + 6, cy + 4);
    // Basic axes at the lower left.
    const o = this.project(geo.centre), L = 0.15 * geo.size;
    ["x", "y", "z"].forEach((name, k) => {
      const tip = [...geo.centre];
      tip[k] += L;
      const [tx, ty] = this.project(tip);
      const dx = tx - o[0], dy = ty - o[1];
      g.strokeStyle = g.fillStyle = ["#c0392b", "#2e8b57", "#1f5fa8"][k];
      g.lineWidth = 1.5;
      g.beginPath(); g.moveTo(40, h - 40); g.lineTo(40 + dx * 0.5, h - 40 + dy * 0.5); g.stroke();
      g.fillText(name, 42 + dx * 0.55, h - 38 + dy * 0.55);
    });
  }
}
