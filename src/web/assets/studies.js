// The uncertainty section: its editor, the run (a job with progress and cancel) and the
// study's tables and plots as `isoverify uncertainty` computes them.
"use strict";

const Studies = (() => {
  const EXAMPLE = {
    samples: 500,
    seed: 1,
    method: "monte-carlo",
    parameter: [{ target: "isolator.*.stiffness", distribution: "uniform", tolerance: 0.15 }],
    limit: [{ output: "frequency.mode.1", below: 14.0 }],
  };
  let editor = null;
  const g = (v) => (v === null || v === undefined ? "" : Number(v.toPrecision(6)).toString());

  function init(changed) {
    editor = new SectionEditor($("uncertainty-editor"), "uncertainty", {
      parameter: { target: "", distribution: "normal", cov: 0.05 },
      limit: { output: "", below: 0.0 },
    }, EXAMPLE, changed);
    $("uncertainty-run").addEventListener("click", runUncertainty);
  }

  function render(doc) {
    editor.render(doc);
    $("uncertainty-results").hidden = true;
  }

  function showUncertainty(answer) {
    const r = answer.result;
    resultRows("uncertainty-outputs", ["output", "nominal", "mean", "std", "p05", "p50", "p95", "p99"],
      r.outputs.map((o) => [o.name, g(o.nominal), g(o.mean), g(o.std), g(o.p05), g(o.p50), g(o.p95), g(o.p99)]));
    resultRows("uncertainty-limits", ["output", "below", "above", "violations", "probability", "95 % interval"],
      r.limits.map((l) => [l.output, g(l.below), g(l.above), l.count, g(l.probability), `${g(l.ci95[0])} … ${g(l.ci95[1])}`]));
    $("uncertainty-plots").replaceChildren(...answer.plots.map((src) => Object.assign(document.createElement("img"), { src })));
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

  return { init, render };
})();
