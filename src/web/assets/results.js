// Results as the server computed them: Tables 6–8 of the paper, the decoupling tables, the mode
// shape view, the PSD and ASD plots, the warnings.
"use strict";

const Results = (() => {
  const DOF = ["x", "y", "z", "rx", "ry", "rz"];
  const fmt = (v, digits = 7) => (Math.abs(v) < 1e-12 ? "0" : Number(v.toPrecision(digits)).toString());
  const pct = (v) => (100 * v).toFixed(1);
  let view3d = null;

  // 1 g in the model's acceleration unit when every excitation's ASD is in g²/Hz (accelerations
  // are then read in the spectrum's own unit), else null.
  function gravity(app) {
    const excitations = app.view ? app.view.model.excitations : [];
    const inG = excitations.length > 0 && excitations.every((e) => e.asd.unit === "g2/Hz");
    return inG ? app.view.model.units.gravity : null;
  }

  // [factor, unit] a result named `name` (rms.EXCITATION.POINT.QUANTITY.COMPONENT, …) is shown
  // in: a translational acceleration in g when the ASD is in g²/Hz, anything else in `unit`.
  function shownUnit(app, name, unit) {
    const [kind, ...rest] = name.split(".");
    const [quantity, component] = rest.slice(-2);
    const g = gravity(app);
    return g && kind === "rms" && quantity === "acceleration" && /^T/.test(component) ? [1 / g, "g"] : [1, unit];
  }

  // The items that are not round-off: `measure(item)` gives [group, magnitude, rotational]; an
  // item is kept when its magnitude is above 1e-9 of the largest of its group, a rotation
  // counted at the isolators' lever arm so that 1e-18 rad beside 2 mm is seen for what it is.
  function significant(items, measure) {
    const view = App.view ? App.view.model : null;
    const arm = view ? Math.max(1e-30, ...view.isolators.map((i) => Math.hypot(...i.position.map((x, k) => x - view.body.cg[k])))) : 1;
    const sized = items.map((item) => {
      const [group, magnitude, rotational] = measure(item);
      return [item, group, Math.abs(magnitude) * (rotational ? arm : 1)];
    });
    const largest = {};
    for (const [, group, m] of sized) largest[group] = Math.max(largest[group] ?? 0, m);
    return sized.filter(([, group, m]) => m > 1e-9 * largest[group]).map(([item]) => item);
  }

  function init(app) {
    view3d = new View3D(document.getElementById("view3d"));
    document.getElementById("view-mode").addEventListener("change", (ev) => chooseMode(app, Number(ev.target.value)));
    document.getElementById("psd-curve").addEventListener("change", () => showPsd(app));
    document.getElementById("psd-all").addEventListener("change", () => show(app));
    const play = document.getElementById("view-play");
    play.addEventListener("click", () => {
      view3d.playing = !view3d.playing;
      play.textContent = view3d.playing ? "Pause" : "Play";
    });
    document.getElementById("view-amplitude").addEventListener("input", (ev) => (view3d.scale = Number(ev.target.value)));
    const psd = document.getElementById("psd-plot");
    Plot.cursor(psd, document.getElementById("psd-cursor"));
    document.getElementById("psd-png").addEventListener("click", () => psd.toBlob((b) => b && saveBlob("psd.png", b)));
    document.getElementById("psd-csv").addEventListener("click", () => {
      const text = Plot.csv(psd);
      if (text) saveBlob("psd.csv", new Blob([text], { type: "text/csv" }));
    });
    // Canvases follow their container's width.
    let resizing = null;
    window.addEventListener("resize", () => {
      clearTimeout(resizing);
      resizing = setTimeout(() => {
        showPsd(app);
        showAsd(app);
      }, 150);
    });
  }

  function saveBlob(name, blob) {
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob);
    a.download = name;
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  // The mode shown in the 3-D view, its row marked in Table 6, its kinetic energy by direction.
  function chooseMode(app, index) {
    const modes = app.modes ? app.modes.modes : [];
    document.getElementById("view-mode").value = index;
    view3d.setMode(index);
    document.querySelectorAll("#frequencies tbody tr").forEach((tr, i) => tr.classList.toggle("chosen", i === index));
    const m = modes[index];
    document.getElementById("view-ke").textContent = m
      ? `kinetic energy: ${DOF.map((d, k) => `${d} ${pct(m.kinetic_energy_fraction[k])} %`).join(", ")}`
      : "";
  }

  function row(cells, tag = "td") {
    const tr = document.createElement("tr");
    for (const c of cells) {
      const td = document.createElement(tag);
      td.textContent = c;
      tr.appendChild(td);
    }
    return tr;
  }

  function table(id, head, rows) {
    const t = document.getElementById(id);
    t.replaceChildren(row(head, "th"), ...rows.map((r) => row(r)));
  }

  function show(app) {
    const modes = app.modes ? app.modes.modes : [];
    const tbody = document.querySelector("#frequencies tbody");
    tbody.replaceChildren(...modes.map((m) => {
      const tr = row([m.number, fmt(m.frequency_hz), ...m.shape.map((v) => fmt(v, 6))]);
      tr.addEventListener("click", () => chooseMode(app, m.number - 1));
      return tr;
    }));
    const fractions = (key) => modes.map((m) => [m.number, fmt(m.frequency_hz, 6), ...m[key].map(pct)]);
    table("kinetic-energy", ["mode", "Hz", ...DOF.map((d) => `${d} %`)], fractions("kinetic_energy_fraction"));
    table("effective-mass", ["mode", "Hz", ...DOF.map((d) => `${d} %`)], fractions("effective_mass_fraction"));

    const select = document.getElementById("view-mode");
    const chosen = Math.min(Number(select.value) || 0, Math.max(modes.length - 1, 0));
    select.replaceChildren(...modes.map((m, i) => new Option(`mode ${m.number}: ${fmt(m.frequency_hz, 6)} Hz`, i)));
    select.value = chosen;
    view3d.setModel(app.view, modes, chosen);
    chooseMode(app, chosen);

    const responses = app.random ? app.random.responses : [];
    const rotational = (c) => /^R/.test(c.component);
    const moving = significant(responses, (r) => [r.quantity, r.rms, rotational(r)]);
    table("rms", ["excitation", "point", "quantity", "component", "units", "RMS", "RMS exact", "3σ", "n0 Hz"],
      moving.map((r) => {
        const [f, u] = shownUnit(app, `rms.${r.excitation}.${r.point}.${r.quantity}.${r.component}`, r.units);
        return [r.excitation, r.point, r.quantity, r.component, u,
          fmt(f * r.rms, 6), fmt(f * r.rms_exact, 6), fmt(f * r.three_sigma, 6), fmt(r.n0_hz, 5)];
      }));
    document.getElementById("rms-zero").textContent = responses.length > moving.length
      ? `${responses.length - moving.length} responses below 1e-9 of the largest of their quantity (round-off) are not listed.` : "";

    const curves = document.getElementById("psd-curve");
    const previous = curves.value;
    // The same rule for the curves: round-off ones are offered only when asked for.
    const all = document.getElementById("psd-all").checked;
    const indexed = (app.psd ? app.psd.curves : []).map((c, i) => [c, i]);
    const list = all ? indexed : significant(indexed, ([c]) => [c.quantity, Math.sqrt(Math.max(0, ...c.psd.map(Math.abs))), rotational(c)]);
    curves.replaceChildren(...list.map(([c, i]) => new Option(`${c.excitation}: ${c.point} ${c.quantity} ${c.component} [${psdUnit(app, c)[1]}]`, i)));
    if (previous && list.some(([, i]) => String(i) === previous)) curves.value = previous;
    else {
      // The CG acceleration with the largest RMS: the curve a reader of Table 8 looks for first.
      const same = (r, c) => r.excitation === c.excitation && r.point === c.point && r.quantity === c.quantity && r.component === c.component;
      const rmsOf = (c) => (responses.find((r) => same(r, c)) ?? { rms: 0 }).rms;
      const atCg = indexed.filter(([c]) => c.point === "cg" && c.quantity === "acceleration");
      const pool = atCg.length ? atCg : list;
      curves.value = pool.length ? pool.reduce((a, b) => (rmsOf(b[0]) > rmsOf(a[0]) ? b : a))[1] : 0;
    }
    showPsd(app);
    showAsd(app);

    const warnings = [...(app.modes ? app.modes.warnings : []), ...(app.random ? app.random.warnings : [])];
    document.getElementById("warnings").replaceChildren(...warnings.map((w) => {
      const li = document.createElement("li");
      li.textContent = w;
      return li;
    }));
  }

  // A PSD curve's factor and unit: g²/Hz for a translational acceleration when the ASD is in
  // g²/Hz, else (its units)²/Hz.
  function psdUnit(app, c) {
    const [f, u] = shownUnit(app, `rms.${c.excitation}.${c.point}.${c.quantity}.${c.component}`, c.units);
    return [f * f, u === "g" ? "g²/Hz" : `(${u})²/Hz`];
  }

  function showPsd(app) {
    const canvas = document.getElementById("psd-plot");
    const c = app.psd ? app.psd.curves[Number(document.getElementById("psd-curve").value)] : null;
    if (!c) return Plot.empty(canvas, "no random response: add an excitation and a frequency grid");
    const [f, unit] = psdUnit(app, c);
    Plot.loglog(canvas, [{ x: app.psd.frequencies_hz, y: c.psd.map((v) => f * v), label: `native: ${c.point} ${c.quantity} ${c.component}` }],
      "frequency [Hz]", `PSD [${unit}]`);
  }

  // The ASD over the frequencies the analysis uses (a table from 1 Hz drawn from the grid's
  // start), its breakpoints marked.
  function showAsd(app) {
    const canvas = document.getElementById("asd-plot");
    const model = app.view ? app.view.model : null;
    const excitations = model ? model.excitations : [];
    if (!excitations.length) return Plot.empty(canvas, "no excitation");
    const grid = app.psd ? app.psd.frequencies_hz : [];
    const x = grid.length ? [grid[0], grid[grid.length - 1]] : null;
    Plot.loglog(canvas, excitations.map((e) => ({ x: e.asd.points.map((p) => p[0]), y: e.asd.points.map((p) => p[1]), label: e.name, markers: true })),
      "frequency [Hz]", `ASD [${excitations[0].asd.unit === "g2/Hz" ? "g²/Hz" : `(${model.units.length}/s²)²/Hz`}]`, x);
  }

  return { init, show, shownUnit, significant };
})();
