// Log-log line plots on a canvas: decades labelled, one colour per curve.
"use strict";

const Plot = (() => {
  const COLOURS = ["#1f5fa8", "#c0392b", "#2e8b57", "#8e44ad", "#d35400", "#16a085"];
  const MARGIN = { left: 70, right: 16, top: 14, bottom: 44 };

  function empty(canvas, message) {
    const g = canvas.getContext("2d");
    g.clearRect(0, 0, canvas.width, canvas.height);
    g.fillStyle = "#777";
    g.font = "13px sans-serif";
    g.fillText(message, MARGIN.left, canvas.height / 2);
  }

  // Decade range [lo, hi] (log10) around the positive values of all curves.
  function range(values) {
    const logs = values.filter((v) => v > 0 && Number.isFinite(v)).map(Math.log10);
    if (!logs.length) return [0, 1];
    // A little room so that a curve on a decade line is not drawn on the frame.
    let lo = Math.floor(Math.min(...logs) - 0.1);
    let hi = Math.ceil(Math.max(...logs) + 0.1);
    if (hi === lo) hi = lo + 1;
    return [lo, hi];
  }

  function loglog(canvas, curves, xLabel, yLabel) {
    const g = canvas.getContext("2d");
    const w = canvas.width, h = canvas.height;
    g.clearRect(0, 0, w, h);
    const [x0, x1] = range(curves.flatMap((c) => c.x));
    const [y0, y1] = range(curves.flatMap((c) => c.y));
    const pw = w - MARGIN.left - MARGIN.right, ph = h - MARGIN.top - MARGIN.bottom;
    const px = (x) => MARGIN.left + ((Math.log10(x) - x0) / (x1 - x0)) * pw;
    const py = (y) => MARGIN.top + ph - ((Math.log10(y) - y0) / (y1 - y0)) * ph;
    g.font = "12px sans-serif";
    g.strokeStyle = "#ddd";
    g.fillStyle = "#333";
    g.lineWidth = 1;
    for (let d = x0; d <= x1; d++) {
      for (let m = 1; m < 10 && d + Math.log10(m) <= x1; m++) {
        const x = px(m * 10 ** d);
        g.strokeStyle = m === 1 ? "#bbb" : "#eee";
        g.beginPath(); g.moveTo(x, MARGIN.top); g.lineTo(x, MARGIN.top + ph); g.stroke();
      }
      g.textAlign = "center";
      g.fillText(`1e${d}`, px(10 ** d), MARGIN.top + ph + 16);
    }
    for (let d = y0; d <= y1; d++) {
      const y = py(10 ** d);
      g.strokeStyle = "#bbb";
      g.beginPath(); g.moveTo(MARGIN.left, y); g.lineTo(MARGIN.left + pw, y); g.stroke();
      g.textAlign = "right";
      g.fillText(`1e${d}`, MARGIN.left - 6, y + 4);
    }
    g.strokeStyle = "#333";
    g.strokeRect(MARGIN.left, MARGIN.top, pw, ph);
    g.textAlign = "center";
    g.fillText(xLabel, MARGIN.left + pw / 2, h - 8);
    g.save();
    g.translate(14, MARGIN.top + ph / 2);
    g.rotate(-Math.PI / 2);
    g.fillText(yLabel, 0, 0);
    g.restore();
    curves.forEach((c, k) => {
      g.strokeStyle = g.fillStyle = COLOURS[k % COLOURS.length];
      g.lineWidth = 1.5;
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
      g.textAlign = "left";
      g.fillText(c.label, MARGIN.left + 8, MARGIN.top + 16 + 15 * k);
    });
  }

  return { empty, loglog };
})();
