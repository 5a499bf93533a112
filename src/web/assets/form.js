// The spatial-properties form: shows the model document and writes each edit back into it.
// It knows the model file's layout (which keys exist), never how anything is calculated.
"use strict";

const Form = (() => {
  let app = null;
  let changed = null;
  // What the body had before a switch between typed inertia and a shape, to switch back.
  const remembered = { shape: null, inertia: null };

  const get = (obj, path) => path.split(".").reduce((o, k) => (o == null ? undefined : o[k]), obj);
  function set(obj, path, value) {
    const keys = path.split(".");
    const last = keys.pop();
    let o = obj;
    for (const k of keys) o = o[k] ??= {};
    if (value === undefined) delete o[last];
    else o[last] = value;
  }

  // A number as typed; undefined (and the input marked) when it is not one.
  function number(input) {
    const text = input.value.trim();
    const v = Number(text);
    const ok = text !== "" && Number.isFinite(v);
    input.classList.toggle("invalid", !ok);
    return ok ? v : undefined;
  }
  function numbers(text) {
    const parts = text.split(/[\s,;]+/).filter((s) => s !== "");
    const values = parts.map(Number);
    return values.every(Number.isFinite) ? values : null;
  }
  function vec3(text) {
    const v = numbers(text);
    return v && v.length === 3 ? v : null;
  }
  const show = (v) => (Array.isArray(v) ? v.join(", ") : v ?? "");

  function el(tag, attrs = {}, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) {
      if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
      else if (k === "dataset") Object.assign(e.dataset, v);
      else e.setAttribute(k, v);
    }
    e.append(...children);
    return e;
  }
  function numberInput(value, onChange, attrs = {}) {
    const input = el("input", { size: 8, ...attrs });
    input.value = show(value);
    input.addEventListener("change", () => {
      const v = number(input);
      if (v !== undefined) onChange(v);
    });
    return input;
  }
  function vecInputs(span, path) {
    span.replaceChildren();
    const v = get(app.doc, path);
    for (let i = 0; i < 3; i++) {
      // Each coordinate with its letter: a narrow screen wraps between them, not inside one.
      span.append(el("span", { class: "coordinate" },
        `${"xyz"[i]} `,
        numberInput(Array.isArray(v) ? v[i] : "", (x) => {
          const cur = get(app.doc, path);
          const next = Array.isArray(cur) ? [...cur] : [0, 0, 0];
          next[i] = x;
          set(app.doc, path, next);
          changed(`${path} = [${next.join(", ")}]`);
        }, { id: `${span.id}-${i}`, size: 7, "aria-label": `${path} ${"xyz"[i]}` })),
        " ",
      );
    }
  }

  // The model's units for each kind of input: force from the consistent set (N for mm, Mg, s
  // and for m, kg, s; lbf for in, lbf-s²/in, s).
  function units() {
    const u = app.doc.units ?? {};
    const length = u.length ?? "mm", mass = u.mass ?? "Mg";
    const force = length === "in" ? "lbf" : "N";
    return { length, mass, force, stiffness: `${force}/${length}`, inertia: `${mass}·${length}²` };
  }
  function showUnits() {
    const u = units();
    for (const span of document.querySelectorAll("[data-unit]")) span.textContent = u[span.dataset.unit] ?? "";
  }

  // A list row's remove button: takes item `index` out of the document's `list`.
  function removeButton(list, index, rerender, what) {
    return el("td", {}, el("button", { onclick: () => {
      list.splice(index, 1);
      rerender();
      changed(`removed ${what}`);
    } }, "remove"));
  }

  function init(a, onChanged) {
    app = a;
    changed = onChanged;
    const kind = document.getElementById("shape-kind");
    for (const s of app.catalogue.shapes) kind.append(el("option", { value: s.kind }, s.kind.replaceAll("_", " ")));
    const excKind = document.getElementById("exc-kind");
    for (const p of app.catalogue.profiles) excKind.append(el("option", { value: p }, `profile ${p}`));

    // Plain fields: the input's data-path is the key it edits.
    for (const input of document.querySelectorAll("input[data-path], textarea[data-path], select[data-path]")) {
      input.addEventListener("change", () => {
        const path = input.dataset.path;
        let v = input.value;
        if (input.dataset.kind === "number") {
          v = numbers(v);
          if (!v || v.length === 0) return input.classList.add("invalid");
          input.classList.remove("invalid");
          v = v.length === 1 ? v[0] : v;
        } else if (v === "" && path !== "title") {
          v = undefined;
        }
        set(app.doc, path, v);
        if (path.startsWith("units.")) {
          renderBody();
          showUnits();
        }
        changed(`${path} = ${JSON.stringify(v ?? null)}`);
      });
    }
    document.getElementById("inertia-source").addEventListener("change", (ev) => {
      const body = app.doc.body;
      if (ev.target.value === "shape") {
        remembered.inertia = body.inertia;
        delete body.inertia;
        body.shape = remembered.shape ?? { kind: "rectangular_prism", dimensions: [1.0, 1.0, 1.0] };
      } else {
        remembered.shape = body.shape;
        delete body.shape;
        body.inertia = remembered.inertia ?? { xx: 1.0, yy: 1.0, zz: 1.0 };
        if (body.cg === "centroid") body.cg = app.view ? app.view.model.body.cg : [0.0, 0.0, 0.0];
      }
      renderBody();
      changed(`inertia ${ev.target.value === "shape" ? "computed from the shape" : "typed"}`);
    });
    kind.addEventListener("change", () => {
      const shape = app.doc.body.shape;
      const count = app.catalogue.shapes.find((s) => s.kind === kind.value).dimensions;
      shape.kind = kind.value;
      shape.dimensions = Array.from({ length: count }, (_, i) => shape.dimensions?.[i] ?? 1.0);
      renderBody();
      changed(`shape = ${kind.value}`);
    });
    document.getElementById("cg-mode").addEventListener("change", (ev) => {
      app.doc.body.cg = ev.target.value === "centroid" ? "centroid" : app.view ? app.view.model.body.cg : [0.0, 0.0, 0.0];
      renderBody();
      changed(`cg ${ev.target.value === "centroid" ? "at centroid" : "typed"}`);
    });
    document.getElementById("iso-add").addEventListener("click", addIsolator);
    document.getElementById("point-add").addEventListener("click", addPoint);
    document.getElementById("exc-add").addEventListener("click", addExcitation);
    for (const id of ["freq-spacing", "freq-start", "freq-stop", "freq-step", "freq-points"]) {
      document.getElementById(id).addEventListener("change", frequenciesChanged);
    }
  }

  function render(a) {
    app = a;
    for (const input of document.querySelectorAll("input[data-path], textarea[data-path], select[data-path]")) {
      input.value = show(get(app.doc, input.dataset.path));
      input.classList.remove("invalid");
    }
    renderBody();
    renderIsolators();
    renderPoints();
    renderExcitations();
    renderFrequencies();
    showUnits();
  }

  function renderBody() {
    const body = app.doc.body;
    const byShape = body.shape !== undefined;
    document.getElementById("inertia-source").value = byShape ? "shape" : "typed";
    document.getElementById("shape-fields").hidden = !byShape;
    document.getElementById("inertia-fields").hidden = byShape;
    const cgMode = document.getElementById("cg-mode");
    cgMode.value = body.cg === "centroid" ? "centroid" : "typed";
    cgMode.querySelector("[value=centroid]").disabled = !byShape;
    const cg = document.getElementById("cg-typed");
    cg.hidden = body.cg === "centroid";
    if (!cg.hidden) vecInputs(cg, "body.cg");
    if (byShape) {
      document.getElementById("shape-kind").value = body.shape.kind;
      document.getElementById("shape-axis").value = body.shape.axis ?? "";
      vecInputs(document.getElementById("shape-origin"), "body.shape.origin");
      const choice = app.catalogue.shapes.find((s) => s.kind === body.shape.kind);
      const dims = document.getElementById("shape-dims");
      dims.replaceChildren(el("span", {}, `dimensions ${choice ? choice.help : ""} [${units().length}] `));
      (body.shape.dimensions ?? []).forEach((d, i) =>
        dims.append(numberInput(d, (v) => {
          body.shape.dimensions[i] = v;
          changed(`body.shape.dimensions[${i}] = ${v}`);
        }, { id: `shape-dim-${i}`, size: 7 })));
    } else {
      const box = document.getElementById("inertia-fields");
      box.replaceChildren(`inertia at the CG [${units().inertia}] `);
      for (const k of ["xx", "yy", "zz", "xy", "xz", "yz"]) {
        box.append(el("label", {}, `I${k} `, numberInput(body.inertia?.[k] ?? "", (v) => {
          body.inertia[k] = v;
          changed(`body.inertia.${k} = ${v}`);
        }, { id: `inertia-${k}`, size: 10 })));
      }
    }
  }

  function renderIsolators() {
    const tbody = document.querySelector("#isolators tbody");
    tbody.replaceChildren();
    (app.doc.isolator ?? []).forEach((iso, index) => {
      const key = `isolator.${iso.name}`;
      const by = iso.natural !== undefined ? "natural" : "position";
      const coords = iso[by] ?? [0, 0, 0];
      const stiffness = el("td", { dataset: { key: `${key}.stiffness` } });
      for (const [k, v] of Object.entries(iso.stiffness ?? {})) {
        stiffness.append(el("label", {}, `${k} `, numberInput(v, (x) => {
          iso.stiffness[k] = x;
          changed(`isolator ${iso.name} stiffness ${k} = ${x}`);
        }, { dataset: { testid: `isolator-${iso.name}-stiffness-${k}` }, size: 8 })));
      }
      const select = el("select", { onchange: (ev) => {
        delete iso[by];
        iso[ev.target.value] = coords;
        renderIsolators();
        changed(`isolator ${iso.name} by ${ev.target.value} coordinates`);
      } }, el("option", { value: "position" }, "global"), el("option", { value: "natural" }, "natural"));
      select.value = by;
      const axial = el("input", { size: 9, dataset: { key: `${key}.axial` } });
      axial.value = show(iso.axial);
      axial.addEventListener("change", () => {
        const v = vec3(axial.value);
        axial.classList.toggle("invalid", !v);
        if (v) {
          iso.axial = v;
          changed(`isolator ${iso.name} axial = [${v.join(", ")}]`);
        }
      });
      const name = el("input", { size: 5, dataset: { key: `${key}.name` } });
      name.value = iso.name;
      name.addEventListener("change", () => {
        changed(`isolator ${iso.name} renamed ${name.value}`);
        iso.name = name.value;
        renderIsolators();
      });
      // Each cell names its column (data-label): on a phone the rows become cards.
      const u = units();
      const letters = by === "natural" ? ["ξ", "η", "ζ"] : ["x", "y", "z"];
      stiffness.dataset.label = `stiffness [${u.stiffness}]`;
      tbody.append(el("tr", { dataset: { key, testid: `isolator-${iso.name}` } },
        el("td", { dataset: { label: "name" } }, name),
        el("td", { dataset: { label: "by" } }, select),
        ...[0, 1, 2].map((i) => el("td", { dataset: { key: `${key}.${by}`, label: by === "natural" ? letters[i] : `${letters[i]} [${u.length}]` } }, numberInput(coords[i], (x) => {
          coords[i] = x;
          iso[by] = coords;
          changed(`isolator ${iso.name} ${by}[${i}] = ${x}`);
        }, { size: 7 }))),
        el("td", { dataset: { label: "axial direction" } }, axial),
        stiffness,
        el("td", { class: "resolved", dataset: { iso: iso.name, label: `global position [${u.length}]` } }, ""),
        removeButton(app.doc.isolator, index, renderIsolators, `isolator ${iso.name}`)));
    });
    if (app.view) showResolved(app.view);
  }

  // The global position the loader computed for each isolator (natural coordinates resolved).
  function showResolved(view) {
    for (const td of document.querySelectorAll("#isolators td.resolved")) {
      const iso = view.model.isolators.find((i) => i.name === td.dataset.iso);
      td.textContent = iso ? iso.position.map((x) => +x.toFixed(4)).join(", ") : "";
    }
  }

  function addIsolator() {
    const by = document.getElementById("iso-coords").value;
    const inputs = ["iso-c0", "iso-c1", "iso-c2"].map((id) => document.getElementById(id));
    const coords = inputs.map(number);
    const axial = vec3(document.getElementById("iso-axial").value);
    const ka = number(document.getElementById("iso-kaxial"));
    const kr = number(document.getElementById("iso-kradial"));
    const name = document.getElementById("iso-name").value.trim() || `I${(app.doc.isolator ?? []).length + 1}`;
    if (coords.includes(undefined) || !axial || ka === undefined || kr === undefined) return;
    (app.doc.isolator ??= []).push({ name, [by]: coords, axial, stiffness: { axial: ka, radial: kr } });
    inputs.forEach((i) => (i.value = ""));
    document.getElementById("iso-name").value = "";
    renderIsolators();
    changed(`added isolator ${name} at ${by} [${coords.join(", ")}]`);
  }

  function renderPoints() {
    const tbody = document.querySelector("#points tbody");
    tbody.replaceChildren();
    (app.doc.point ?? []).forEach((p, index) => {
      tbody.append(el("tr", { dataset: { key: `point.${p.name}` } },
        el("td", {}, p.name),
        ...[0, 1, 2].map((i) => el("td", {}, numberInput(p.position[i], (x) => {
          p.position[i] = x;
          changed(`point ${p.name} position[${i}] = ${x}`);
        }, { size: 7 }))),
        removeButton(app.doc.point, index, renderPoints, `point ${p.name}`)));
    });
  }

  function addPoint() {
    const name = document.getElementById("point-name").value.trim();
    const position = vec3(document.getElementById("point-xyz").value);
    if (!name || !position) return;
    (app.doc.point ??= []).push({ name, position });
    renderPoints();
    changed(`added point ${name} at [${position.join(", ")}]`);
  }

  function renderExcitations() {
    const tbody = document.querySelector("#excitations tbody");
    tbody.replaceChildren();
    (app.doc.excitation ?? []).forEach((e, index) => {
      const asd = e.asd ?? {};
      const what = asd.profile ? `profile ${asd.profile}` : asd.csv ? `table ${asd.csv}` : `table of ${(asd.points ?? []).length} points, ${asd.unit ?? "g2/Hz"}`;
      tbody.append(el("tr", { dataset: { key: `excitation.${e.name}` } },
        el("td", {}, e.name), el("td", {}, show(e.direction)), el("td", {}, what),
        removeButton(app.doc.excitation, index, renderExcitations, `excitation ${e.name}`)));
    });
  }

  function addExcitation() {
    const name = document.getElementById("exc-name").value.trim();
    const direction = vec3(document.getElementById("exc-dir").value);
    const kind = document.getElementById("exc-kind").value;
    let asd;
    if (kind === "points") {
      const rows = document.getElementById("exc-table").value.split("\n").map(numbers).filter((r) => r && r.length);
      if (!rows.every((r) => r.length === 2)) return document.getElementById("exc-table").classList.add("invalid");
      asd = { unit: "g2/Hz", points: rows };
    } else {
      asd = { profile: kind };
    }
    if (!name || !direction) return;
    (app.doc.excitation ??= []).push({ name, direction, asd });
    renderExcitations();
    changed(`added excitation ${name}`);
  }

  function renderFrequencies() {
    const f = app.doc.frequencies;
    const simple = f === undefined || (!Array.isArray(f) && [undefined, "linear", "log"].includes(f.spacing));
    for (const id of ["freq-spacing", "freq-start", "freq-stop", "freq-step", "freq-points"]) {
      document.getElementById(id).disabled = !simple;
    }
    const g = simple ? f ?? {} : {};
    const spacing = g.spacing ?? "linear";
    document.getElementById("freq-spacing").value = spacing;
    document.getElementById("freq-start").value = show(g.start);
    document.getElementById("freq-stop").value = show(g.stop);
    document.getElementById("freq-step").value = show(g.step);
    document.getElementById("freq-points").value = show(g.points);
    document.getElementById("freq-step-label").hidden = spacing !== "linear";
    document.getElementById("freq-points-label").hidden = spacing !== "log";
  }

  function frequenciesChanged() {
    const spacing = document.getElementById("freq-spacing").value;
    const value = (id) => {
      const input = document.getElementById(id);
      return input.value.trim() === "" ? undefined : number(input);
    };
    const grid = { start: value("freq-start"), stop: value("freq-stop") };
    if (spacing === "linear") grid.step = value("freq-step");
    else Object.assign(grid, { spacing, points: value("freq-points") });
    for (const k of Object.keys(grid)) if (grid[k] === undefined) delete grid[k];
    app.doc.frequencies = grid;
    renderFrequencies();
    changed(`frequency grid ${JSON.stringify(grid)}`);
  }

  return { init, render, showResolved, units };
})();
