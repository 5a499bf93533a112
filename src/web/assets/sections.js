// The optimisation and uncertainty sections' editors: a section of the model document
// (`[optimise]`, `[uncertainty]`) as a form per kind — each row of a list of tables
// (`[[optimise.variable]]`, `[[uncertainty.parameter]]`, …) offers the keys its kind takes, with
// dropdowns for names the study knows, isolator pickers and units. An empty field is a key not
// given (the study's default). The study checks the values; its refusal is shown in the section.
"use strict";

// What each key of a row is: how it is typed and in which unit (a function of the row when the
// unit depends on its kind). `u` is the model's units (Form.units()).
const FIELDS = {
  name: { type: "text" },
  isolators: { type: "isolators" },
  mirror: { type: "isolators", help: "tilted the other way / moved in mirror" },
  axes: { type: "axes", help: "none ticked: all three" },
  range: { type: "pair", unit: (row, u) => (row.kind === "position" ? u.length : "× nominal") },
  range_deg: { type: "pair", unit: () => "°" },
  axis: { type: "vec3" },
  coordinate: { type: "choice", choices: ["x", "y", "z"] },
  catalogue: { type: "text", help: "CSV beside the model: name, kp, kq, kr, rated_load, allowed_deflection" },
  mode: { type: "choice", choices: ["1", "2", "3", "4", "5", "6"], number: true },
  modes: { type: "modes", help: "all, or mode numbers" },
  target_hz: { type: "number", unit: () => "Hz" },
  at_least_hz: { type: "number", unit: () => "Hz" },
  at_most_hz: { type: "number", unit: () => "Hz" },
  outside_hz: { type: "pair", unit: () => "Hz" },
  ratio: { type: "number", unit: () => "f(n+1)/f(n)" },
  dof: { type: "choice", choices: ["all", "x", "y", "z", "rx", "ry", "rz"] },
  output: { type: "output" },
  at_least: { type: "number", unit: (row, u) => (row.kind === "decoupling" ? "fraction" : outputUnit(row.output, u)) },
  at_most: { type: "number", unit: (row, u) => (row.kind === "decoupling" ? "fraction" : outputUnit(row.output, u)) },
  sense: { type: "choice", choices: ["minimize", "maximize"], blank: "kind's default" },
  weight: { type: "number" },
  statistic: { type: "choice", choices: ["mean", "p95", "p99"], blank: "nominal model" },
  clearance: { type: "numbers", unit: (row, u) => u.length, help: "one, or p, q, r; default the part's allowed deflection" },
  gravity: { type: "vec3", help: "default 0, 0, −1" },
  rated_load: { type: "number", unit: (row, u) => u.force },
  target: { type: "target" },
  distribution: { type: "choice", choices: ["normal", "lognormal", "uniform", "triangular"] },
  cov: { type: "number", unit: () => "coefficient of variation" },
  std: { type: "number", unit: (row, u) => u.length },
  tolerance: { type: "number", unit: (row, u) => (isPosition(row.target) ? u.length : "± fraction") },
  bounds: { type: "pair", unit: (row, u) => (isPosition(row.target) ? u.length : "× nominal") },
  truncate: { type: "pair", help: "default ±4σ for a normal draw" },
  shared: { type: "bool", help: "one draw for every matched isolator" },
  below: { type: "number", unit: (row, u) => outputUnit(row.output, u) },
  above: { type: "number", unit: (row, u) => outputUnit(row.output, u) },
  max_evaluations: { type: "integer" },
  seed: { type: "integer" },
  population: { type: "integer", help: "default 10 per variable, at least 20" },
  pareto: { type: "bool", help: "the non-dominated set of the objectives" },
  pareto_points: { type: "integer" },
  samples: { type: "integer" },
  method: { type: "choice", choices: ["monte-carlo", "sobol"] },
  outputs: { type: "names", help: "default: every frequency, RMS and deflection" },
};

const isPosition = (target) => /\.position\.|^body\.cg\./.test(target ?? "");

// The unit of a named output (`frequency.mode.1`, `rms.EXC.POINT.QUANTITY.COMPONENT`,
// `deflection.ISO.AXIS`) in the model's units: what a limit on it is typed in.
function outputUnit(name, u) {
  const parts = (name ?? "").split(".");
  if (parts[0] === "frequency") return "Hz";
  if (parts[0] === "deflection") return u.length;
  if (parts[0] !== "rms" || parts.length < 5) return "";
  const [quantity, component] = parts.slice(-2);
  const rotation = /^R/.test(component);
  const base = { displacement: u.length, velocity: `${u.length}/s`, acceleration: `${u.length}/s²`, deflection: u.length, force: u.force }[quantity];
  if (!rotation) return base ?? "";
  return { displacement: "rad", velocity: "rad/s", acceleration: "rad/s²" }[quantity] ?? "";
}

// The keys each kind of goal takes as a constraint (an objective's frequency also takes a target).
const GOALS = {
  frequency: ["mode", "at_least_hz", "at_most_hz"],
  band: ["modes", "at_least_hz", "at_most_hz", "outside_hz"],
  separation: ["modes", "ratio"],
  decoupling: ["dof", "at_least"],
  rms: ["output", "at_least", "at_most"],
  sway: ["isolators", "clearance", "gravity"],
  static_load: ["isolators", "rated_load", "gravity"],
};

// Each section: its plain keys, and per list the keys every row has, the keys each kind takes
// (from the study's own checks: optimise/problem.rs, goal_rules.rs, uncertainty/distribution.rs)
// and the row a new entry starts as.
const SECTIONS = {
  optimise: {
    plain: ["max_evaluations", "seed", "population", "pareto", "pareto_points"],
    lists: {
      variable: {
        always: ["name", "kind"],
        kinds: {
          stiffness: ["isolators", "axes", "range"],
          tilt: ["isolators", "mirror", "axis", "range_deg"],
          position: ["isolators", "mirror", "coordinate", "range"],
          catalogue: ["isolators", "catalogue"],
        },
        fresh: (doc) => ({ name: "scale", kind: "stiffness", isolators: isolatorNames(doc), range: [0.5, 2.0] }),
      },
      objective: {
        always: ["kind"],
        kinds: { ...GOALS, frequency: ["mode", "target_hz", "at_least_hz", "at_most_hz"] },
        common: ["sense", "weight", "statistic"],
        defaultAll: "isolators",
        fresh: () => ({ kind: "frequency", mode: 1, target_hz: 20.0 }),
      },
      constraint: {
        always: ["kind"],
        kinds: GOALS,
        common: ["statistic"],
        defaultAll: "isolators",
        fresh: () => ({ kind: "band", modes: "all", at_least_hz: 15.0 }),
      },
    },
  },
  uncertainty: {
    plain: ["samples", "seed", "method", "outputs"],
    lists: {
      parameter: {
        always: ["target", "distribution"],
        // The spread key a distribution takes: cov on a factor, std on a position.
        kinds: {
          normal: (row) => [isPosition(row.target) ? "std" : "cov", "truncate", "shared"],
          lognormal: () => ["cov", "truncate", "shared"],
          uniform: () => ["tolerance", "bounds", "truncate", "shared"],
          triangular: () => ["tolerance", "bounds", "truncate", "shared"],
        },
        kindKey: "distribution",
        fresh: () => ({ target: "isolator.*.stiffness", distribution: "normal", cov: 0.05 }),
      },
      limit: {
        always: ["output", "below", "above"],
        fresh: () => ({ output: "frequency.mode.1", below: 10.0 }),
      },
    },
  },
};

const isolatorNames = (doc) => (doc.isolator ?? []).map((i) => i.name);

// What a `target` can be: the model's own numbers (README, "An uncertainty study").
const TARGETS = {
  isolator: ["stiffness", "stiffness.p", "stiffness.q", "stiffness.r", "position.x", "position.y", "position.z", "damping"],
  body: ["body.mass", "body.cg.x", "body.cg.y", "body.cg.z", "body.inertia.xx", "body.inertia.yy", "body.inertia.zz",
    "body.inertia.xy", "body.inertia.xz", "body.inertia.yz", "damping.modal_ratio"],
};

class SectionEditor {
  constructor(root, section, example, changed) {
    this.root = root;
    this.section = section;
    this.spec = SECTIONS[section];
    this.example = example;
    this.changed = changed;
    this.outputs = [];
  }

  // The output names the page knows from the last solve, offered for `output` fields.
  setOutputs(names) {
    this.outputs = names;
    const list = document.getElementById(`${this.section}-output-names`);
    if (list) list.replaceChildren(...names.map((n) => new Option(n, n)));
  }

  render(doc) {
    this.doc = doc;
    const data = doc[this.section];
    this.root.replaceChildren();
    if (!data) {
      const start = el("button", { dataset: { testid: `${this.section}-add` } }, `Add a [${this.section}] section (from the example)`);
      start.addEventListener("click", () => {
        doc[this.section] = this.example(doc);
        this.render(doc);
        this.changed(`added the [${this.section}] section`);
      });
      this.root.append(start);
      return;
    }
    const names = el("datalist", { id: `${this.section}-output-names` });
    const plain = el("div", { class: "row-editor plain" });
    for (const k of this.spec.plain) {
      plain.append(this.field(`${this.section}.${k}`, data, k));
    }
    this.root.append(names, plain);
    this.setOutputs(this.outputs);
    for (const list of Object.keys(this.spec.lists)) this.root.append(this.list(data, list));
    const remove = el("button", {}, `Remove the [${this.section}] section`);
    remove.addEventListener("click", () => {
      delete doc[this.section];
      this.render(doc);
      this.changed(`removed the [${this.section}] section`);
    });
    this.root.append(remove);
  }

  // The keys a row shows: those every row has, its kind's, the list's common ones.
  keys(spec, row) {
    const kind = spec.kinds ? spec.kinds[row[spec.kindKey ?? "kind"]] : null;
    const own = typeof kind === "function" ? kind(row) : kind ?? [];
    return [...spec.always, ...own, ...(spec.common ?? [])];
  }

  list(data, list) {
    const spec = this.spec.lists[list];
    const rows = data[list] ?? [];
    const box = el("div", { class: "list", dataset: { key: `${this.section}.${list}` } },
      el("h4", {}, { variable: "Design variables", objective: "Objectives", constraint: "Constraints", parameter: "Uncertain parameters", limit: "Limits" }[list]));
    rows.forEach((row, i) => {
      const key = `${this.section}.${list}[${i}]`;
      const editor = el("div", { class: "row-editor", dataset: { key, testid: key } });
      for (const k of this.keys(spec, row)) {
        if (k === (spec.kindKey ?? "kind") && spec.kinds) editor.append(this.kindField(key, spec, row, data, list));
        else editor.append(this.field(`${key}.${k}`, row, k, spec));
      }
      // A variable's refusal names it (optimise.variable.NAME.KEY): the row answers to both.
      if (row.name) editor.dataset.alias = `${this.section}.${list}.${row.name}`;
      const remove = el("button", { class: "remove" }, "remove");
      remove.addEventListener("click", () => {
        rows.splice(i, 1);
        if (!rows.length) delete data[list];
        this.render(this.doc);
        this.changed(`removed ${key}`);
      });
      editor.append(remove);
      box.append(editor);
    });
    const add = el("button", { dataset: { testid: `${this.section}.${list}-add` } }, `Add ${/^[aeiou]/.test(list) ? "an" : "a"} ${list}`);
    add.addEventListener("click", () => {
      (data[list] ??= []).push(spec.fresh(this.doc));
      this.render(this.doc);
      this.changed(`added a ${this.section}.${list}`);
    });
    box.append(add);
    return box;
  }

  // The kind dropdown: a new kind keeps the keys it shares with the old one, drops the rest.
  kindField(key, spec, row, data, list) {
    const k = spec.kindKey ?? "kind";
    const select = el("select", { dataset: { testid: `${key}.${k}`, key: `${key}.${k}` } },
      ...Object.keys(spec.kinds).map((name) => new Option(name.replaceAll("_", " "), name)));
    select.value = row[k];
    select.addEventListener("change", () => {
      row[k] = select.value;
      const keep = new Set(this.keys(spec, row));
      for (const old of Object.keys(row)) if (!keep.has(old)) delete row[old];
      this.render(this.doc);
      this.changed(`${key}.${k} = ${select.value}`);
    });
    return el("label", {}, `${k} `, select);
  }

  // One key of `obj` as its type's input; writing an empty input removes the key. `spec`: the
  // row's list.
  field(key, obj, k, spec = {}) {
    const f = FIELDS[k] ?? { type: "text" };
    const write = (v, shown) => {
      if (v === undefined) delete obj[k];
      else obj[k] = v;
      this.changed(`${key} = ${v === undefined ? "(default)" : shown ?? JSON.stringify(v)}`);
      // The keys a target takes follow it (cov or std); the row's units follow its output, in
      // place: the input being typed into stays.
      if (k === "target") this.render(this.doc);
      const row = label.closest(".row-editor");
      if (row) for (const s of row.querySelectorAll(".unit")) if (s.unitOf) s.textContent = s.unitOf();
    };
    const u = Form.units();
    const unit = f.unit ? f.unit(obj, u) : "";
    // "at_least_hz" reads "at least" beside its unit, Hz.
    const label = el("label", { dataset: { key } }, `${k.replace(/_(hz|deg)$/, "").replaceAll("_", " ")} `);
    const attrs = { dataset: { testid: key } };
    switch (f.type) {
      case "isolators": label.append(this.isolatorPicker(key, obj, k, write, spec.defaultAll === k)); break;
      case "axes": label.append(this.ticks(key, ["p", "q", "r"], obj[k] ?? [], (v) => write(v.length ? v : undefined))); break;
      case "bool": {
        const box = el("input", { type: "checkbox", ...attrs });
        box.checked = obj[k] === true;
        box.addEventListener("change", () => write(box.checked ? true : undefined));
        label.append(box);
        break;
      }
      case "choice": {
        const select = el("select", attrs, new Option(f.blank ?? (obj[k] === undefined ? "—" : ""), ""),
          ...f.choices.map((c) => new Option(c, c)));
        select.value = obj[k] === undefined ? "" : String(obj[k]);
        select.addEventListener("change", () => write(select.value === "" ? undefined : f.number ? Number(select.value) : select.value));
        label.append(select);
        break;
      }
      case "target": label.append(this.targetPicker(key, obj, write)); break;
      default: {
        const input = el("input", { ...attrs, size: f.type === "number" || f.type === "integer" ? 8 : f.type === "text" ? 12 : 14 });
        if (f.type === "output") {
          input.setAttribute("list", `${this.section}-output-names`);
          input.size = 30;
        }
        input.value = SectionEditor.show(obj[k]);
        input.addEventListener("change", () => {
          const v = SectionEditor.parse(f.type, input.value);
          input.classList.toggle("invalid", v === null);
          if (v !== null) write(v);
        });
        label.append(input);
      }
    }
    if (f.unit) label.append(" ", Object.assign(el("span", { class: "unit" }, unit), { unitOf: () => f.unit(obj, Form.units()) }));
    if (f.help) label.title = f.help;
    return label;
  }

  static show(v) {
    if (v === undefined) return "";
    return Array.isArray(v) ? v.join(", ") : String(v);
  }

  // The typed text as the key's value: undefined when empty, null when it does not fit.
  static parse(type, text) {
    const t = text.trim();
    if (t === "") return undefined;
    const nums = t.split(/[\s,;]+/).filter((s) => s !== "").map(Number);
    const finite = nums.every(Number.isFinite);
    switch (type) {
      case "number": return nums.length === 1 && finite ? nums[0] : null;
      case "integer": return nums.length === 1 && Number.isInteger(nums[0]) && nums[0] >= 0 ? nums[0] : null;
      case "pair": return nums.length === 2 && finite ? nums : null;
      case "vec3": return nums.length === 3 && finite ? nums : null;
      case "numbers": return finite && (nums.length === 1 || nums.length === 3) ? (nums.length === 1 ? nums[0] : nums) : null;
      case "modes": return t === "all" ? "all" : finite && nums.every(Number.isInteger) ? nums : null;
      case "names": return t.split(/[\s,]+/).filter((s) => s !== "");
      default: return t;
    }
  }

  // Tick boxes, one per choice; `write` gets the ticked ones in the choices' order.
  ticks(key, choices, chosen, write) {
    const box = el("span", { class: "picker", dataset: { testid: key } });
    for (const c of choices) {
      const tick = el("input", { type: "checkbox", dataset: { testid: `${key}.${c}` } });
      tick.checked = chosen.includes(c);
      tick.addEventListener("change", () => {
        const ticked = [...box.querySelectorAll("input")].filter((t) => t.checked).map((t) => t.dataset.testid.slice(key.length + 1));
        write(ticked);
      });
      box.append(el("label", { class: "tick" }, tick, c));
    }
    return box;
  }

  // The model's isolators as tick boxes (names the model no longer has stay listed, marked).
  // `defaultAll`: none ticked means every isolator (a goal's), not none (a variable's mirror).
  isolatorPicker(key, obj, k, write, defaultAll) {
    const names = isolatorNames(this.doc);
    const chosen = obj[k] ?? [];
    const gone = chosen.filter((n) => !names.includes(n));
    const picker = this.ticks(key, [...names, ...gone], chosen, (v) => write(v.length ? v : undefined, `[${v.join(", ")}]`));
    for (const n of gone) picker.querySelector(`[data-testid="${key}.${n}"]`).parentElement.classList.add("invalid");
    if (!names.length) picker.append("(the model has no isolators)");
    else if (!chosen.length && defaultAll) picker.append(el("span", { class: "unit" }, "(none ticked: all)"));
    return picker;
  }

  // `target`: what is uncertain (a dropdown) and, for an isolator's number, which isolator.
  targetPicker(key, obj, write) {
    const target = obj.target ?? "";
    const m = /^isolator\.([^.]+)\.(.+)$/.exec(target);
    const what = el("select", { dataset: { testid: `${key}.what` } },
      ...TARGETS.isolator.map((t) => new Option(`isolator ${t}`, `isolator.${t}`)),
      ...TARGETS.body.map((t) => new Option(t, t)));
    const which = el("select", { dataset: { testid: `${key}.isolator` } },
      new Option("every isolator (*)", "*"), ...isolatorNames(this.doc).map((n) => new Option(n, n)));
    what.value = m ? `isolator.${m[2]}` : target;
    if (what.value === "") what.append(new Option(target, target)), (what.value = target);
    which.value = m ? m[1] : "*";
    which.hidden = !m;
    const update = () => {
      const t = what.value.startsWith("isolator.") ? `isolator.${which.value}.${what.value.slice(9)}` : what.value;
      obj.target = t;
      // A spread key the new target does not take (cov on a position) goes with it.
      const keep = new Set(this.keys(this.spec.lists.parameter, obj));
      for (const old of Object.keys(obj)) if (!keep.has(old)) delete obj[old];
      write(t, t);
    };
    what.addEventListener("change", update);
    which.addEventListener("change", update);
    return el("span", { dataset: { testid: key } }, what, " ", which);
  }
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "dataset") Object.assign(e.dataset, v);
    else e.setAttribute(k, v);
  }
  e.append(...children);
  return e;
}

// A study's result table (`id`): a header row, then one row per item; `classes[i]`, when given,
// is row i's class (pass or fail: its last cell green or red).
function resultRows(id, head, body, classes = []) {
  const t = $(id);
  t.replaceChildren();
  const h = t.insertRow();
  for (const c of head) h.append(Object.assign(document.createElement("th"), { textContent: c }));
  body.forEach((r, i) => {
    const tr = t.insertRow();
    if (classes[i]) tr.className = classes[i];
    for (const c of r) tr.insertCell().textContent = c;
  });
}

// The output names the last solve gives: what a goal or a limit can name.
function outputNames(app) {
  const modes = app.modes ? app.modes.modes : [];
  const names = [...modes.map((m) => `frequency.mode.${m.number}`), ...modes.map((m) => `frequency.tracked.${m.number}`)];
  for (const r of app.random ? app.random.responses : []) names.push(`rms.${r.excitation}.${r.point}.${r.quantity}.${r.component}`);
  for (const i of app.view ? app.view.model.isolators : []) for (const a of "pqr") names.push(`deflection.${i.name}.${a}`);
  return names;
}

// A report's plots: the first four shown, the rest folded under a summary (a study of 60
// outputs draws 60 histograms).
function gallery(id, sources, shown = 4) {
  const img = (src) => Object.assign(document.createElement("img"), { src, alt: src.split("/").pop() });
  const box = $(id);
  box.replaceChildren(...sources.slice(0, shown).map(img));
  if (sources.length > shown) {
    box.append(el("details", {}, el("summary", {}, `${sources.length - shown} more plots of the report`), ...sources.slice(shown).map(img)));
  }
}
