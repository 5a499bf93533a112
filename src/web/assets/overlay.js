// Test and FE overlays: a shaker test plan under the start directory correlated with the page's
// model (`isoverify correlate`), one plot per measured channel with the test, the native analysis
// under the measured input and the FE column on the same axes, and each check green or red.
"use strict";

const Overlay = (() => {
  let answer = null;
  const g = (v) => Number(v.toPrecision(4)).toString();

  function init() {
    $("overlay-plan").addEventListener("change", run);
    window.addEventListener("resize", () => answer && draw());
  }

  // The plans the start directory holds, offered in the dropdown.
  function plans(paths) {
    const select = $("overlay-plan");
    select.replaceChildren(new Option(paths.length ? "(choose a test plan)" : "(no test plan here)", ""),
      ...paths.map((p) => new Option(p, p)));
  }

  async function run() {
    const plan = $("overlay-plan").value;
    answer = null;
    $("overlay-plots").replaceChildren();
    $("overlay-verdict").textContent = "";
    if (!plan) return;
    log(`correlate with the test plan ${plan}`);
    $("overlay-verdict").textContent = "correlating…";
    $("overlay-verdict").className = "verdict";
    try {
      answer = await api("/api/correlate", await modelText(), { plan });
    } catch (e) {
      $("overlay-verdict").textContent = `refused: ${e.error || e}`;
      $("overlay-verdict").className = "verdict fail";
      return;
    }
    const pass = answer.result.verdict === "pass";
    $("overlay-verdict").textContent = pass ? "test and analysis agree within tolerance" : "test and analysis differ beyond tolerance";
    $("overlay-verdict").className = `verdict ${pass ? "pass" : "fail"}`;
    log(`correlation with ${plan}: ${answer.result.verdict}`);
    draw();
  }

  function draw() {
    const box = $("overlay-plots");
    box.replaceChildren();
    answer.result.channels.forEach((c, i) => {
      const curves = answer.curves[i];
      const canvas = Object.assign(document.createElement("canvas"), { className: "overlay" });
      canvas.dataset.aspect = "0.5";
      canvas.dataset.testid = "overlay-plot";
      const checks = document.createElement("ul");
      checks.className = "checks";
      for (const k of c.checks) {
        const li = document.createElement("li");
        li.className = k.pass ? "pass" : "fail";
        li.textContent = `${k.pass ? "✓" : "✗"} ${k.kind}: ${g(k.value)}${k.unit ? ` ${k.unit}` : ""} (${k.at_least ? "at least" : "limit"} ${g(k.limit)})`;
        checks.append(li);
      }
      const plot = document.createElement("div");
      plot.className = "plot";
      plot.append(canvas);
      box.append(Object.assign(document.createElement("h4"), { textContent: `${c.name} (${c.point} ${c.quantity} ${c.component}, ${c.kind})` }), plot, checks);
      // The native analysis drawn last, dashed, so that it shows over the FE curve it follows.
      const lines = [{ x: curves.frequencies, y: curves.test, label: `test: ${c.file} record ${c.record}` }];
      if (curves.fe.length) lines.push({ x: curves.frequencies, y: curves.fe.map((v) => v ?? NaN), label: `FE: ${c.fe ? c.fe.file.split("/").pop() : "results"}` });
      lines.push({ x: curves.frequencies, y: curves.analysis, label: "native analysis under the measured input", dashed: true });
      Plot.loglog(canvas, lines, "frequency [Hz]", c.curve_units.replace("^2", "²"));
    });
  }

  // After the model changes: the chosen plan correlated again with the new model.
  function refresh() {
    if ($("overlay-plan").value) run();
  }

  return { init, plans, refresh };
})();
