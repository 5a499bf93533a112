// The page's state and its conversation with the server. The model is held as `App.doc`, the
// TOML document as JSON; every number shown comes from the server's answer for that document.
"use strict";

const App = {
  doc: null,          // the model document
  name: "model.toml", // the model file's name
  catalogue: null,    // shapes and ASD profiles the form offers
  view: null,         // validated model (/api/model)
  modes: null,        // modes --json
  random: null,       // random --json
  psd: null,          // PSD curves
  solving: null,      // the pending solve's timer
};

const $ = (id) => document.getElementById(id);

// One line of the history, its time as HH:MM:SS; the list scrolls inside itself, never the page.
function log(text) {
  const li = document.createElement("li");
  const now = new Date();
  const time = [now.getHours(), now.getMinutes(), now.getSeconds()].map((n) => String(n).padStart(2, "0")).join(":");
  li.textContent = `${time}  ${text}`;
  const history = $("history");
  history.appendChild(li);
  history.scrollTop = history.scrollHeight;
}

function status(text) {
  $("status").textContent = text;
}

// POST `body` to an API endpoint; resolves to the parsed JSON (or text), rejects with the
// server's refusal ({error, key, message}).
async function api(path, body, params = {}) {
  const query = new URLSearchParams({ name: App.name, ...params });
  const response = await fetch(`${path}?${query}`, { method: "POST", body });
  const kind = response.headers.get("content-type") || "";
  const payload = kind.includes("json") ? await response.json() : await response.text();
  if (!response.ok) {
    throw typeof payload === "string" ? { error: payload, key: null, message: payload } : payload;
  }
  return payload;
}

async function modelText() {
  return api("/api/toml", JSON.stringify(App.doc));
}

// The file to save: the page's document written over the text it was opened from, so the
// user's comments and layout survive.
async function savedText() {
  return api("/api/save", JSON.stringify({ document: App.doc, original: App.text || "" }));
}

function download(name, text, type = "text/plain") {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  a.click();
  URL.revokeObjectURL(a.href);
}

// Solve now: validate, modes, then the random response when the model has excitations and a grid.
// `document.body.dataset.state` says where the page is, for anyone waiting on it (the browser
// test): "pending" after an edit or while a model opens, "solving", then "solved" or "refused".
function state(s) {
  document.body.dataset.state = s;
}

async function solve() {
  clearTimeout(App.solving);
  state("solving");
  status("solving…");
  showError(null);
  try {
    const text = await modelText();
    App.view = await api("/api/model", text);
    App.modes = await api("/api/modes", text);
    const random = App.view.model.excitations.length > 0 && App.view.model.frequencies.length > 0;
    App.random = random ? await api("/api/random", text) : null;
    App.psd = random ? await api("/api/psd", text) : null;
    Results.show(App);
    Form.showResolved(App.view);
    Studies.outputs(outputNames(App));
    Optimisation.outputs(outputNames(App));
    Overlay.refresh();
    await showSectionProblems(text);
    status(`solved: ${App.modes.modes.length} modes`);
    state("solved");
  } catch (e) {
    App.modes = App.random = App.psd = null;
    Results.show(App);
    showError(e);
    status("not solved");
    state("refused");
  }
}

// Re-solve shortly after the model changes, so that typing does not start a solve per key.
function changed(what) {
  log(what);
  state("pending");
  clearTimeout(App.solving);
  App.solving = setTimeout(solve, 400);
}

// A refusal next to the field it names (the longest data-key that the error's key starts with),
// else at the top of the page.
function showError(e) {
  document.querySelectorAll(".field-error").forEach((n) => n.remove());
  document.querySelectorAll(".invalid").forEach((n) => n.classList.remove("invalid"));
  $("model-error").hidden = true;
  if (!e) return;
  const key = e.key || "";
  let best = null;
  for (const el of document.querySelectorAll("[data-key]")) {
    const k = el.dataset.key;
    const fits = key === k || key.startsWith(k + ".") || key.startsWith(k + "[");
    if (fits && el.offsetParent !== null && (!best || k.length > best.dataset.key.length)) best = el;
  }
  if (best) {
    best.classList.add("invalid");
    const note = document.createElement("span");
    note.className = "field-error";
    note.dataset.testid = "field-error";
    note.textContent = `${e.key}: ${e.message}`;
    best.insertAdjacentElement("afterend", note);
  } else {
    // A block, the message's own lines kept: toml's caret points into the quoted line.
    $("model-error").textContent = e.error || String(e);
    $("model-error").hidden = false;
  }
  log(`refused: ${(e.error || String(e)).split("\n")[0]}`);
}

// A problem of the [optimise] or [uncertainty] section, shown in that section: the model solves.
async function showSectionProblems(text) {
  const problems = await api("/api/sections", text);
  for (const section of ["optimise", "uncertainty"]) {
    const box = $(`${section}-problem`);
    const p = problems[section];
    box.textContent = p ? `[${section}] ${p.error}` : "";
    box.hidden = !p;
    // The field it names marked too (a variable's key names it: optimise.variable.NAME.KEY).
    const editor = $(`${section}-editor`);
    editor.querySelectorAll(".invalid").forEach((n) => n.classList.remove("invalid"));
    if (!p || !p.key) continue;
    let best = null, length = 0;
    for (const e of editor.querySelectorAll("[data-key], [data-alias]")) {
      for (const k of [e.dataset.key, e.dataset.alias]) {
        const fits = k && (p.key === k || p.key.startsWith(k + ".") || p.key.startsWith(k + "["));
        if (fits && k.length > length) [best, length] = [e, k.length];
      }
    }
    if (best) best.classList.add("invalid");
  }
}

async function openText(name, text) {
  // Pending until this model is solved: the page still shows the last model's results.
  state("pending");
  App.name = name;
  $("model-name").textContent = name;
  try {
    App.doc = await api("/api/document", text);
    App.text = text;
  } catch (e) {
    showError(e);
    state("refused");
    return;
  }
  Form.render(App);
  Studies.render(App.doc);
  Optimisation.render(App.doc);
  log(`opened ${name}`);
  await solve();
}

function newModel() {
  App.name = "model.toml";
  App.text = "";
  $("model-name").textContent = "model.toml (new)";
  App.doc = {
    title: "new job",
    units: { length: "mm", mass: "Mg", time: "s" },
    body: { mass: 1.0, cg: [0.0, 0.0, 0.0], inertia: { xx: 1.0, yy: 1.0, zz: 1.0 } },
    damping: { modal_ratio: 0.05 },
    isolator: [],
  };
  Form.render(App);
  Studies.render(App.doc);
  Optimisation.render(App.doc);
  log("new model");
}

async function start() {
  App.catalogue = await (await fetch("/api/catalogue")).json();
  Form.init(App, changed);
  Results.init(App);
  Studies.init(changed);
  Optimisation.init(changed);
  Overlay.init();
  $("model-file").addEventListener("change", async (ev) => {
    const file = ev.target.files[0];
    if (file) await openText(file.name, await file.text());
    ev.target.value = "";
  });
  $("import-file").addEventListener("change", async (ev) => {
    const file = ev.target.files[0];
    if (file) await importDeck(file);
    ev.target.value = "";
  });
  $("new-model").addEventListener("click", newModel);
  $("solve").addEventListener("click", () => {
    log("solve");
    solve();
  });
  $("save-model").addEventListener("click", async () => {
    try {
      download(App.name, await savedText(), "application/toml");
      log(`saved ${App.name}`);
    } catch (e) {
      showError(e);
    }
  });
  $("save-history").addEventListener("click", () => {
    const lines = [...$("history").children].map((li) => li.textContent);
    download("history.txt", lines.join("\n") + "\n");
  });
  $("deck-write").addEventListener("click", writeDecks);
  $("verify-run").addEventListener("click", verify);
  $("files-refresh").addEventListener("click", (ev) => {
    ev.preventDefault();
    listFiles();
  });
  newModel();
  await listFiles();
}

// The model files and decks under the start directory, each a button that opens (or imports)
// it by its path, so that the files it names resolve against its own folder.
async function listFiles() {
  const files = await (await fetch("/api/files")).json();
  const entry = (path, testid, open) => {
    const b = document.createElement("button");
    b.textContent = path;
    b.dataset.testid = testid;
    b.dataset.path = path;
    b.addEventListener("click", () => open(path));
    const li = document.createElement("li");
    li.append(b);
    return li;
  };
  $("model-list").replaceChildren(...files.models.map((p) => entry(p, "model-entry", openPath)));
  $("deck-list").replaceChildren(...files.decks.map((p) => entry(p, "deck-entry", importPath)));
  const none = (text) => Object.assign(document.createElement("li"), { textContent: text });
  if (!files.models.length) $("model-list").append(none("no model files here"));
  if (!files.decks.length) $("deck-list").append(none("no decks here"));
  Overlay.plans(files.plans);
  document.body.dataset.files = "listed";
}

async function openPath(path) {
  const response = await fetch(`/api/file?${new URLSearchParams({ path })}`);
  if (!response.ok) return showError(await response.json());
  await openText(path, await response.text());
}

async function importPath(path) {
  const units = $("import-units").value;
  log(`import ${path} (units ${units})`);
  try {
    const imported = await api("/api/import-path", "", { path, units });
    await openText(imported.name, imported.toml);
  } catch (e) {
    showError(e);
  }
}

// Uploads a Nastran deck to `isoverify import`'s library call and opens the model it gives.
async function importDeck(file) {
  const units = $("import-units").value;
  log(`import ${file.name} (units ${units})`);
  try {
    const imported = await api("/api/import", await file.arrayBuffer(), { name: file.name, units });
    await openText(imported.name, imported.toml);
  } catch (e) {
    showError(e);
  }
}

async function writeDecks() {
  const dialect = $("deck-dialect").value;
  const analysis = $("deck-analysis").value;
  try {
    const decks = await api("/api/deck", await modelText(), { dialect, analysis });
    for (const f of decks.files) download(f.name, f.text);
    log(`wrote ${analysis} decks for ${dialect}: ${decks.files.map((f) => f.name).join(", ")}`);
  } catch (e) {
    showError(e);
  }
}

// Follows a job started by `path` (a POST answering {job}): a progress bar, a cancel button,
// then `onDone(answer)`. Resolves when the job is over.
async function runJob(path, params, progress, cancel, onDone, onRefused = showError) {
  const { job } = await api(path, await modelText(), params);
  return new Promise((resolve) => {
    const events = new EventSource(`/api/jobs/${job}/events`);
    const over = (what) => {
      events.close();
      progress.hidden = cancel.hidden = true;
      cancel.onclick = null;
      resolve(what);
    };
    progress.hidden = cancel.hidden = false;
    progress.removeAttribute("value");
    cancel.onclick = () => fetch(`/api/jobs/${job}/cancel`, { method: "POST" });
    events.addEventListener("progress", (ev) => {
      const p = JSON.parse(ev.data);
      if (p.total > 0) {
        progress.max = p.total;
        progress.value = p.done;
      }
    });
    events.addEventListener("done", (ev) => {
      onDone(JSON.parse(ev.data));
      over("done");
    });
    events.addEventListener("refused", (ev) => {
      onRefused(JSON.parse(ev.data));
      over("refused");
    });
    events.addEventListener("cancelled", () => over("cancelled"));
    events.onerror = () => over("lost");
  });
}

// Verify: progress and any refusal beside its button, the report page shown once (the console
// text folded under it), the verdict green when within tolerance and red when not.
async function verify() {
  const solver = $("verify-solver").value;
  const exe = $("verify-exe").value.trim();
  const verdict = (text, kind) => {
    $("verify-status").textContent = text;
    $("verify-status").className = `verdict ${kind}`;
  };
  log(`verify with ${solver}${exe ? ` (${exe})` : ""}`);
  verdict(`running ${solver}…`, "");
  $("verify-report").textContent = "";
  $("verify-html").hidden = true;
  const params = exe ? { solver, exe } : { solver };
  try {
    const how = await runJob("/api/verify", params, $("verify-progress"), $("verify-cancel"), (v) => {
      $("verify-report").textContent = v.report + v.warnings.map((w) => `warning: ${w}\n`).join("");
      $("verify-html").src = v.html;
      $("verify-html").hidden = false;
      const pass = v.exit === 0;
      verdict(pass ? "within tolerance" : "out of tolerance", pass ? "pass" : "fail");
      log(`verify with ${solver}: ${pass ? "within tolerance" : "out of tolerance"}`);
    }, (e) => verdict(`refused: ${e.error}`, "fail"));
    if (how !== "done" && how !== "refused") {
      verdict(`verify ${how}`, "fail");
      log(`verify with ${solver}: ${how}`);
    }
  } catch (e) {
    verdict(`refused: ${e.error || e}`, "fail");
    showError(e);
  }
}

start();
