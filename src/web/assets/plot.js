// Log-log line plots on a canvas sized to its container (sharp at any devicePixelRatio): axes
// fitted to the data, one colour per curve with a legend, a cursor readout, PNG and CSV export.
"use strict";

const Plot = (() => {
  const COLOURS = ["#1f5fa8", "#c0392b", "#2e8b57", "#8e44ad", "#d35400", "#16a085"];
  const MARGIN = { left: 64, right: 14, top: 14, bottom: 40 };

  // Sizes the canvas's pixels to its width on the page (height by its data-aspect); returns
  // the context in CSS pixels and that size.
  function fit(canvas) {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(200, Math.round(canvas.clientWidth || canvas.parentElement.clientWidth || 400));
    const h = Math.round(w * Number(canvas.dataset.aspect || 0.5));
    canvas.style.height = `${h}px`;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    const g = canvas.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    return { g, w, h };
  }

  function empty(canvas, message) {
    const { g, h } = fit(canvas);
    canvas.plotted = null;
    g.fillStyle = "#777";
    g.font = "13px sans-serif";
    g.fillText(message, 16, h / 2);
  }

  // [lo, hi] in log10 around the positive values, a little room on each side, not wider than
  // the data needs (10–2000 Hz data gets 10–2000 Hz axes, not 1 Hz–10 kHz).
  function range(values) {
    const logs = values.filter((v) => v > 0 && Number.isFinite(v)).map(Math.log10);
    if (!logs.length) return [0, 1];
    let lo = Math.min(...logs), hi = Math.max(...logs);
    if (hi - lo < 1e-9) return [lo - 0.5, hi + 0.5];
    const pad = 0.03 * (hi - lo);
    return [lo - pad, hi + pad];
  }

  // Tick values inside [lo, hi] (log10): 1, 2, 5 per decade, or decades alone on a wide range.
  function ticks(lo, hi) {
    const steps = hi - lo > 6 ? [1] : hi - lo > 2.5 ? [1, 3] : [1, 2, 5];
    const out = [];
    for (let d = Math.floor(lo); d <= Math.ceil(hi); d++) {
      for (const m of steps) {
        const v = m * 10 ** d;
        if (Math.log10(v) >= lo - 1e-9 && Math.log10(v) <= hi + 1e-9) out.push(v);
      }
    }
    return out;
  }
  const label = (v) => (v >= 1e-3 && v < 1e5 ? String(Number(v.toPrecision(3))) : v.toExponential(0).replace("e+", "e"));

  // `xRange` [lo, hi] Hz, when given, is the span shown (the analysis grid's); the y axis fits
  // what is drawn inside it.
  function loglog(canvas, curves, xLabel, yLabel, xRange = null) {
    const { g, w, h } = fit(canvas);
    const [x0, x1] = range(xRange ?? curves.flatMap((c) => c.x));
    const inside = (x) => !xRange || (x >= xRange[0] && x <= xRange[1]);
    const [y0, y1] = range(curves.flatMap((c) => c.y.filter((_, i) => inside(c.x[i]))));
    const pw = w - MARGIN.left - MARGIN.right, ph = h - MARGIN.top - MARGIN.bottom;
    const px = (x) => MARGIN.left + ((Math.log10(x) - x0) / (x1 - x0)) * pw;
    const py = (y) => MARGIN.top + ph - ((Math.log10(y) - y0) / (y1 - y0)) * ph;
    canvas.plotted = { curves, xLabel, yLabel, x0, x1, pw, px, py };
    g.font = "11px sans-serif";
    g.lineWidth = 1;
    g.fillStyle = "#333";
    for (const v of ticks(x0, x1)) {
      const x = px(v);
      g.strokeStyle = "#e4e4e4";
      g.beginPath(); g.moveTo(x, MARGIN.top); g.lineTo(x, MARGIN.top + ph); g.stroke();
      g.textAlign = "center";
      g.fillText(label(v), x, MARGIN.top + ph + 14);
    }
    for (const v of ticks(y0, y1)) {
      const y = py(v);
      g.strokeStyle = "#e4e4e4";
      g.beginPath(); g.moveTo(MARGIN.left, y); g.lineTo(MARGIN.left + pw, y); g.stroke();
      g.textAlign = "right";
      g.fillText(label(v), MARGIN.left - 5, y + 4);
    }
    g.strokeStyle = "#333";
    g.strokeRect(MARGIN.left, MARGIN.top, pw, ph);
    g.font = "12px sans-serif";
    g.textAlign = "center";
    g.fillText(xLabel, MARGIN.left + pw / 2, h - 6);
    g.save();
    g.translate(13, MARGIN.top + ph / 2);
    g.rotate(-Math.PI / 2);
    g.fillText(yLabel, 0, 0);
    g.restore();
    g.save();
    g.beginPath(); g.rect(MARGIN.left, MARGIN.top, pw, ph); g.clip();
    curves.forEach((c, k) => {
      g.strokeStyle = g.fillStyle = COLOURS[k % COLOURS.length];
      g.lineWidth = 1.5;
      g.setLineDash(c.dashed ? [5, 3] : []);
      g.beginPath();
      let drawing = false;
      c.x.forEach((x, i) => {
        const y = c.y[i];
        if (!(x > 0 && y > 0)) return (drawing = false);
        if (drawing) g.lineTo(px(x), py(y));
        else g.moveTo(px(x), py(y));
        drawing = true;
      });
      g.stroke();
      if (c.markers) c.x.forEach((x, i) => c.y[i] > 0 && g.fillRect(px(x) - 2.5, py(c.y[i]) - 2.5, 5, 5));
    });
    g.restore();
    g.setLineDash([]);
    // The legend in the top right corner, on white so that no curve runs through its text.
    g.textAlign = "left";
    const wide = Math.max(...curves.map((c) => g.measureText(c.label).width)) + 34;
    const left = Math.max(MARGIN.left + 4, MARGIN.left + pw - wide - 4);
    g.fillStyle = "rgba(255, 255, 255, 0.88)";
    g.fillRect(left, MARGIN.top + 4, wide, 15 * curves.length + 6);
    curves.forEach((c, k) => {
      g.fillStyle = g.strokeStyle = COLOURS[k % COLOURS.length];
      g.lineWidth = 2;
      g.setLineDash(c.dashed ? [5, 3] : []);
      g.beginPath(); g.moveTo(left + 6, MARGIN.top + 13 + 15 * k); g.lineTo(left + 24, MARGIN.top + 13 + 15 * k); g.stroke();
      g.fillText(c.label, left + 30, MARGIN.top + 17 + 15 * k);
    });
    g.setLineDash([]);
  }

  // Shows, under the pointer, each curve's value at the nearest frequency of its own.
  function cursor(canvas, readout) {
    canvas.addEventListener("mousemove", (ev) => {
      const p = canvas.plotted;
      if (!p) return (readout.textContent = "");
      const rect = canvas.getBoundingClientRect();
      const f = 10 ** (p.x0 + ((ev.clientX - rect.left - MARGIN.left) / p.pw) * (p.x1 - p.x0));
      const parts = p.curves.map((c) => {
        let best = 0;
        c.x.forEach((x, i) => (Math.abs(Math.log(x / f)) < Math.abs(Math.log(c.x[best] / f)) ? (best = i) : null));
        return `${c.label}: ${Number(c.y[best].toPrecision(4))} at ${Number(c.x[best].toPrecision(5))} Hz`;
      });
      readout.textContent = parts.join("; ");
    });
    canvas.addEventListener("mouseleave", () => (readout.textContent = ""));
  }

  // The plotted curves as CSV text: frequency, then one column per curve (on the first curve's
  // frequencies when they share them, else one pair of columns per curve).
  function csv(canvas) {
    const p = canvas.plotted;
    if (!p) return null;
    const head = p.curves.flatMap((c) => [p.xLabel, `${c.label} ${p.yLabel}`]);
    const rows = Math.max(...p.curves.map((c) => c.x.length));
    const lines = [head.join(",")];
    for (let i = 0; i < rows; i++) lines.push(p.curves.flatMap((c) => [c.x[i] ?? "", c.y[i] ?? ""]).join(","));
    return lines.join("\n") + "\n";
  }

  return { fit, empty, loglog, cursor, csv };
})();
