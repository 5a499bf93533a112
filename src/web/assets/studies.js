// The uncertainty section: its editor, the run (a job with progress and cancel) and the
// study's tables and plots as `isoverify uncertainty` computes them.
"use strict";

const Studies = (() => {
  // The README's worked example: every isolator's stiffness ±15 %, the first mode below 14 Hz.
  const example = () => ({
    samples: 500,
    seed: 1,
    method: "monte-carlo",
    parameter: [{ target: "isolator.*.stiffness", distribution: "uniform", tolerance: 0.15 }],
    limit: [{ output: "frequency.mode.1", below: 14.0 }],
  });
  let editor = null;
  let shown = null; // the last study's answer, shown again when round-off is asked for
  const g = (v) => (v === null || v === undefined ? "" : Number(v.toPrecision(6)).toString());

  function init(changed) {
    editor = new SectionEditor($("uncertainty-editor"), "uncertainty", example, changed);
    $("uncertainty-run").addEventListener("click", runUncertainty);
    $("uncertainty-all").addEventListener("change", () => shown && showUncertainty(shown));
  }

  function render(doc) {
    editor.render(doc);
    $("uncertainty-results").hidden = true;
  }

  // Each output in the units the page shows it in (g for accelerations when the ASD is in g²/Hz);
  // round-off outputs (a rotation of 1e-18 rad where the drive cannot reach) only when asked for.
  function showUncertainty(answer) {
    shown = answer;
    const r = answer.result;
    const unit = (name) => Results.shownUnit(App, name, outputUnit(name, Form.units()));
    const all = $("uncertainty-all").checked;
    const listed = all ? r.outputs : Results.significant(r.outputs, (o) => [o.kind === "frequency" ? o.name : `${o.kind}.${o.quantity ?? ""}`,
      Math.max(Math.abs(o.nominal), Math.abs(o.min), Math.abs(o.max)), /^R/.test(o.component ?? "")]);
    resultRows("uncertainty-outputs", ["output", "units", "nominal", "mean", "std", "p05", "p50", "p95", "p99"],
      listed.map((o) => {
        const [f, u] = unit(o.name);
        return [o.name, u, ...[o.nominal, o.mean, o.std, o.p05, o.p50, o.p95, o.p99].map((v) => g(v * f))];
      }));
    $("uncertainty-hidden").textContent = r.outputs.length > listed.length
      ? `${r.outputs.length - listed.length} outputs below 1e-9 of the largest of their kind (round-off) are not listed.` : "";
    resultRows("uncertainty-limits", ["output", "units", "below", "above", "violations", "probability", "95 % interval"],
      r.limits.map((l) => {
        const [f, u] = unit(l.output);
        const scaled = (v) => (v === null || v === undefined ? "" : g(v * f));
        return [l.output, u, scaled(l.below), scaled(l.above), l.count, g(l.probability), `${g(l.ci95[0])} … ${g(l.ci95[1])}`];
      }));
    gallery("uncertainty-plots", answer.plots);
    $("uncertainty-report").href = answer.html;
    $("uncertainty-results").hidden = false;
    return r;
  }

  async function runUncertainty() {
    log("run the uncertainty study");
    $("uncertainty-results").hidden = true;
    try {
      const how = await runJob("/api/uncertainty", {}, $("uncertainty-progress"), $("uncertainty-cancel"), (answer) => {
        const r = showUncertainty(answer);
        log(`uncertainty study done: ${r.runs} runs of ${r.method}`);
      });
      if (how !== "done") log(`uncertainty study ${how}`);
      status(`uncertainty study ${how}`);
    } catch (e) {
      showError(e);
    }
  }

  return { init, render, outputs: (names) => editor.setOutputs(names) };
})();
