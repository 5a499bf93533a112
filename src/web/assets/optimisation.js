// The optimisation section: its editor (`[optimise]`), the run (a job with progress and cancel),
// the result as `isoverify optimise --json` prints it with the report's plots, and "apply",
// which opens the optimised model the run wrote in place of the page's model.
"use strict";

const Optimisation = (() => {
  // A first problem over the model's own isolators: one stiffness scale for a 20 Hz first mode.
  const example = (doc) => ({
    max_evaluations: 100,
    seed: 1,
    variable: [{ name: "scale", kind: "stiffness", isolators: isolatorNames(doc), range: [0.5, 2.0] }],
    objective: [{ kind: "frequency", mode: 1, target_hz: 20.0 }],
    constraint: [{ kind: "band", modes: "all", at_least_hz: 10.0 }],
  });
  let editor = null;
  let optimised = null;
  const g = (v) => (typeof v === "number" ? Number(v.toPrecision(6)).toString() : String(v));

  function init(changed) {
    editor = new SectionEditor($("optimise-editor"), "optimise", example, changed);
    $("optimise-run").addEventListener("click", runOptimise);
    $("optimise-apply").addEventListener("click", apply);
  }

  function render(doc) {
    editor.render(doc);
    $("optimise-results").hidden = true;
  }

  function show(answer) {
    const r = answer.result;
    resultRows("optimise-variables", ["variable", "kind", "value"], r.variables.map((v) => [v.name, v.kind, g(v.value)]));
    // Units as the JSON gives them (the model's own), written as a reader does: mm/s².
    const unit = (u) => u.replace("^2", "²");
    // As the report shows them: a frequency objective by its frequency, an RMS in g when the
    // ASD is in g²/Hz (the search's own score is `before`/`value` in the JSON).
    resultRows("optimise-objectives", ["objective", "before", "optimised", "unit"],
      r.objectives.map((o) => [o.label, g(o.shown_before), g(o.shown_value), unit(o.shown_unit)]));
    resultRows("optimise-constraints", ["constraint", "item", "value", "limit", "margin", "unit", "met"],
      r.constraints.map((c) => [c.label, c.item, g(c.value), c.limit,
        c.at_limit ? "0 (at the limit)" : g(c.margin), unit(c.unit), c.met ? "yes" : "no"]),
      r.constraints.map((c) => (c.met ? "pass" : "fail")));
    $("optimise-summary").textContent =
      `${r.evaluations} evaluations, ${r.converged ? "converged" : "not converged"}` +
      r.notes.map((n) => `; ${n}`).join("");
    gallery("optimise-plots", answer.plots);
    $("optimise-report").href = answer.html;
    $("optimise-results").hidden = false;
    optimised = answer.model;
    return r;
  }

  async function runOptimise() {
    log("run the optimisation");
    $("optimise-results").hidden = true;
    try {
      const how = await runJob("/api/optimise", {}, $("optimise-progress"), $("optimise-cancel"), (answer) => {
        const r = show(answer);
        log(`optimisation done: ${r.evaluations} evaluations, ${r.converged ? "converged" : "not converged"}`);
      });
      if (how !== "done") log(`optimisation ${how}`);
      status(`optimisation ${how}`);
    } catch (e) {
      showError(e);
    }
  }

  async function apply() {
    if (optimised === null) return;
    log("apply the optimised design");
    await openText(App.name, optimised);
  }

  return { init, render, outputs: (names) => editor.setOutputs(names) };
})();
