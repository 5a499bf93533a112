//! The GUI in a real browser: headless Chromium driven through WebDriver (chromedriver). Loads
//! the paper's case through the file input and reads Table 6 from the page; builds the same case
//! from scratch in the spatial-properties form; edits an isolator's stiffness in the list; takes
//! a screenshot of each section.
#![cfg(feature = "web")]

use crate::common;
use crate::web_server;

use common::*;
use fantoccini::{Client, Locator};
use serde_json::Value;
use std::path::{Path, PathBuf};
use web_server::Server;
use web_server::browser::{
    COLUMN, assert_shown, browser, choose, cli_frequencies, click, fill, js, open_page, screenshot,
    solved, tools, wait_for,
};

/// Paper Table 6 (SPEC §5), Hz.
const TABLE_6: [f64; 6] = [14.99768, 14.99768, 14.99768, 22.18948, 26.10931, 26.15875];
#[test]
fn gui_in_headless_chromium() {
    let Some((chromium, chromedriver)) = tools("gui_in_headless_chromium") else {
        return;
    };
    let runtime = tokio::runtime::Runtime::new().unwrap();
    runtime.block_on(drive(&chromium, &chromedriver));
}

async fn drive(chromium: &Path, chromedriver: &Path) {
    let dir = temp_dir("web-browser");
    // The shaker test of the paper's case, for the overlay in the spatial screenshot.
    for file in [
        "shaker-test/plan.toml",
        "shaker-test/run1.uff",
        "vane1958/nastran95/model_nastran95_random_flat-z.out",
    ] {
        let to = dir.join(file);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(fixture(file), &to).unwrap();
    }
    let server = Server::start(&dir);
    // Tall enough that each section fits the window whole for its screenshot.
    let session = browser(chromium, chromedriver, &dir, 1400, 5000).await;
    steps(&session.client, &server).await;
    session.client.close().await.expect("close the browser");
}

async fn steps(client: &Client, server: &Server) {
    open_page(client, &server.url).await;

    // 1. The paper's case through the file input: Table 6.
    let fixture = fixture("vane1958/model.toml").canonicalize().unwrap();
    let input = client
        .find(Locator::Css("[data-testid=model-file]"))
        .await
        .expect("model-file");
    input
        .send_keys(fixture.to_str().unwrap())
        .await
        .expect("upload");
    click(client, "[data-testid=solve]").await;
    let table6 = solved(client, "").await;
    assert_shown(&table6, &TABLE_6, "the paper's case opened from its file");
    // Saved without an edit, the file comes back as it was opened, comments and all.
    let saved = js(client, "return savedText()").await;
    let opened = std::fs::read_to_string(&fixture).unwrap();
    assert_eq!(saved.as_str(), Some(opened.as_str()), "saved model");
    wait_for(
        client,
        "return document.querySelectorAll('[data-testid=rms] tr').length > 1;",
    )
    .await;
    // Verify against MYSTRAN from the page: its report is shown.
    if skip::env_path(
        "ISOVERIFY_MYSTRAN",
        "gui_in_headless_chromium (verify)",
        "`.ci/run` installs MYSTRAN",
    )
    .is_some()
    {
        choose(client, "#verify-solver", "mystran").await;
        click(client, "#verify-run").await;
        wait_for(client, "return document.getElementById('verify-report').textContent.includes('Natural frequencies') && !document.getElementById('verify-html').hidden;").await;
        // The verdict beside the button, green: the identical model is within tolerance.
        let verdict = js(client, "const v = document.querySelector('[data-testid=verify-status]'); return [v.textContent, v.classList.contains('pass')]").await;
        assert_eq!(
            verdict,
            serde_json::json!(["within tolerance", true]),
            "{verdict}"
        );
        let report = js(
            client,
            "return document.getElementById('verify-report').textContent",
        )
        .await;
        assert!(
            report
                .as_str()
                .unwrap()
                .contains("| 1 | 1 | 14.997678 | 14.997680 |"),
            "{report}"
        );
    }
    // The shaker test overlaid (web_workflows checks its numbers), for the picture.
    choose(
        client,
        "[data-testid=overlay-plan]",
        "shaker-test/plan.toml",
    )
    .await;
    wait_for(client, "return document.querySelector('[data-testid=overlay-verdict]').className.includes('pass');").await;
    screenshot(client, "spatial", &screenshots_dir(), "spatial-1400.png").await;
    uncertainty_study(client).await;
    optimisation(client).await;

    // 2. The same case from scratch: a rectangular prism, CG at its centroid, automatic inertia,
    // isolators by natural coordinates (see tests/model_validation.rs for the numbers).
    click(client, "#new-model").await;
    fill(client, "#job-title", "Vane 1958 from scratch").await;
    fill(client, "#body-mass", "1.8144").await;
    choose(client, "#inertia-source", "shape").await;
    choose(client, "#shape-kind", "rectangular_prism").await;
    for (i, d) in ["1270", "812.8", "508"].iter().enumerate() {
        fill(client, &format!("#shape-dim-{i}"), d).await;
    }
    choose(client, "#cg-mode", "centroid").await;
    choose(client, "#iso-coords", "natural").await;
    for (name, xi, eta) in [
        ("I", "0.92", "1.1875"),
        ("II", "-0.92", "1.1875"),
        ("III", "-0.92", "-1.1875"),
        ("IV", "0.92", "-1.1875"),
    ] {
        fill(client, "#iso-name", name).await;
        fill(client, "#iso-c0", xi).await;
        fill(client, "#iso-c1", eta).await;
        fill(client, "#iso-c2", "0").await;
        fill(client, "#iso-kaxial", "4027.92").await;
        fill(client, "#iso-kradial", "4027.92").await;
        click(client, "#iso-add").await;
    }
    click(client, "#solve").await;
    wait_for(client, "return document.querySelectorAll('#isolators tbody tr').length === 4 && document.body.dataset.state === 'solved';").await;
    let scratch = solved(client, "").await;
    let shaped = vane_text()
        .replace("cg = [635.0, 406.4, 254.0]", "cg = \"centroid\"")
        .replace(
            "inertia = { xx = 138906.2888, yy = 282884.9983, zz = 343754.0462, xy = 0.0, xz = 0.0, yz = 0.0 }",
            "shape = { kind = \"rectangular_prism\", dimensions = [1270.0, 812.8, 508.0] }",
        );
    assert_shown(
        &scratch,
        &cli_frequencies("web-shaped", &shaped),
        "from scratch vs the CLI",
    );
    // Vane's printed moments came from rounded inch data (2e-5 from the prism's closed form), so
    // the rotational modes may differ from Table 6 by up to that much.
    for (s, t) in scratch.iter().zip(TABLE_6) {
        assert!(rel(*s, t) < 2e-5, "from scratch {scratch:?} vs Table 6");
    }

    // 3. One isolator's stiffness edited in the list: the table changes and the history says so.
    let shown_before = js(client, &format!("return {COLUMN}")).await;
    fill(
        client,
        "[data-testid=isolator-I-stiffness-axial]",
        "8055.84",
    )
    .await;
    let stiffer = solved(client, shown_before.as_str().unwrap()).await;
    let edited = shaped.replacen(
        "stiffness = { axial = 4027.92, radial = 4027.92 }",
        "stiffness = { axial = 8055.84, radial = 4027.92 }",
        1,
    );
    assert_shown(
        &stiffer,
        &cli_frequencies("web-stiffer", &edited),
        "after the edit vs the CLI",
    );
    let history = js(
        client,
        "return document.querySelector('[data-testid=history]').textContent",
    )
    .await;
    assert!(
        history
            .as_str()
            .unwrap()
            .contains("isolator I stiffness axial = 8055.84"),
        "{history}"
    );

    // 4. A refusal is shown next to the field it names, and goes when the field is put right.
    fill(client, "#body-mass", "-1").await;
    wait_for(client, "return document.body.dataset.state === 'refused';").await;
    let note = js(client, "const n = document.getElementById('body-mass').nextElementSibling; return n && n.classList.contains('field-error') ? n.textContent : '';").await;
    assert!(
        note.as_str()
            .unwrap()
            .starts_with("body.mass: expected a number > 0"),
        "{note}"
    );
    fill(client, "#body-mass", "1.8144").await;
    wait_for(client, "return document.body.dataset.state === 'solved' && !document.querySelector('.field-error');").await;
}

/// An uncertainty study written through the section's per-kind form (the example added, its
/// parameter turned into a normal scatter of one isolator's axial stiffness through the dropdowns,
/// a limit on the CG acceleration added), run through its job: its tables are those of
/// `isoverify uncertainty --json` on the TOML the form should have written, accelerations in g
/// (the ASD is in g²/Hz), round-off outputs listed only when asked for.
async fn uncertainty_study(client: &Client) {
    click(client, "[data-testid=uncertainty-add]").await;
    fill(client, "[data-testid='uncertainty.samples']", "200").await;
    choose(
        client,
        "[data-testid='uncertainty.parameter[0].distribution']",
        "normal",
    )
    .await;
    fill(
        client,
        "[data-testid='uncertainty.parameter[0].cov']",
        "0.1",
    )
    .await;
    choose(
        client,
        "[data-testid='uncertainty.parameter[0].target.what']",
        "isolator.stiffness.p",
    )
    .await;
    choose(
        client,
        "[data-testid='uncertainty.parameter[0].target.isolator']",
        "I",
    )
    .await;
    click(client, "[data-testid='uncertainty.limit-add']").await;
    fill(
        client,
        "[data-testid='uncertainty.limit[1].output']",
        "rms.flat-z.cg.acceleration.T3",
    )
    .await;
    fill(client, "[data-testid='uncertainty.limit[1].below']", "").await;
    fill(
        client,
        "[data-testid='uncertainty.limit[1].above']",
        "15000",
    )
    .await;
    // The tolerance of the example's uniform draw went with it; the unit follows the output.
    let form = js(client, "return [!!document.querySelector(\"[data-testid='uncertainty.parameter[0].tolerance']\"), document.querySelector(\"[data-key='uncertainty.limit[1].above'] .unit\").textContent]").await;
    assert_eq!(form, serde_json::json!([false, "mm/s²"]), "{form}");
    wait_for(client, "return document.body.dataset.state === 'solved';").await;
    click(client, "#uncertainty-run").await;
    wait_for(
        client,
        "return !document.getElementById('uncertainty-results').hidden;",
    )
    .await;
    let rows = "return [...document.querySelectorAll('#uncertainty-outputs tr')].slice(1).map(r => [r.cells[0].textContent, r.cells[1].textContent, Number(r.cells[3].textContent)])";
    let page = js(client, rows).await;
    let study = format!(
        "{}\n[uncertainty]\nsamples = 200\nseed = 1\nmethod = \"monte-carlo\"\n\
         [[uncertainty.parameter]]\ntarget = \"isolator.I.stiffness.p\"\ndistribution = \"normal\"\ncov = 0.1\n\
         [[uncertainty.limit]]\noutput = \"frequency.mode.1\"\nbelow = 14.0\n\
         [[uncertainty.limit]]\noutput = \"rms.flat-z.cg.acceleration.T3\"\nabove = 15000.0\n",
        vane_text()
    );
    let path = temp_model("web-uncertainty", &study);
    let out = isoverify(&["uncertainty", path.to_str().unwrap(), "--json"]);
    assert_exit(&out, 0);
    let cli: Value = serde_json::from_slice(&out.stdout).unwrap();
    let outputs = cli["outputs"].as_array().unwrap();
    let page = page.as_array().unwrap();
    // 1 g in mm/s² (the model is in mm): the CG acceleration is shown in g.
    let g = 9806.65;
    for p in page {
        let o = outputs
            .iter()
            .find(|o| o["name"] == p[0])
            .unwrap_or_else(|| panic!("{p} is no output of the CLI's"));
        let in_g = p[0].as_str().unwrap().contains(".acceleration.T");
        assert_eq!(p[1], if in_g { "g" } else { outputs_unit(o) }, "{p}");
        let mean = o["mean"].as_f64().unwrap() / if in_g { g } else { 1.0 };
        // Shown to 6 significant digits.
        assert!(rel(p[2].as_f64().unwrap(), mean) <= 5e-6, "{p} vs {o}");
    }
    // Hidden: the outputs the drive cannot reach (a z drive of a symmetric box scattered in one
    // mount's axial stiffness moves nothing along x); the CG's x and z rotations and the y
    // displacement remain (the scatter tilts the box).
    let listed: Vec<&str> = page.iter().map(|p| p[0].as_str().unwrap()).collect();
    assert!(
        !listed.contains(&"rms.flat-z.cg.displacement.T1"),
        "{listed:?}"
    );
    assert!(
        listed.contains(&"rms.flat-z.cg.displacement.T3"),
        "{listed:?}"
    );
    assert!(listed.contains(&"frequency.mode.6"), "{listed:?}");
    assert!(listed.len() < outputs.len(), "{listed:?}");
    click(client, "[data-testid=uncertainty-all]").await;
    let all = js(client, rows).await;
    assert_eq!(all.as_array().unwrap().len(), outputs.len());
    click(client, "[data-testid=uncertainty-all]").await;
    // The limits: the CLI's violation counts, the acceleration limit in g.
    let limits = js(client, "return [...document.querySelectorAll('#uncertainty-limits tr')].slice(1).map(r => [r.cells[0].textContent, r.cells[1].textContent, r.cells[3].textContent, Number(r.cells[4].textContent)])").await;
    let expected: Vec<Value> = cli["limits"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            let in_g = l["output"].as_str().unwrap().contains("acceleration");
            let above = l["above"]
                .as_f64()
                .map(|a| format!("{}", format!("{:.5e}", a / g).parse::<f64>().unwrap()))
                .unwrap_or_default();
            serde_json::json!([
                l["output"],
                if in_g { "g" } else { "Hz" },
                above,
                l["count"]
            ])
        })
        .collect();
    assert_eq!(limits, Value::Array(expected), "{cli}");
    let plots = js(client, "return [...document.querySelectorAll('#uncertainty-plots img')].every(i => i.complete && i.naturalWidth > 0) && document.querySelectorAll('#uncertainty-plots img').length").await;
    assert!(
        plots.as_u64().unwrap_or(0) > 0,
        "the report's plots are shown: {plots}"
    );
    let history = js(
        client,
        "return document.querySelector('[data-testid=history]').textContent",
    )
    .await;
    assert!(
        history
            .as_str()
            .unwrap()
            .contains("uncertainty study done: 200 runs"),
        "{history}"
    );
    screenshot(
        client,
        "uncertainty",
        &screenshots_dir(),
        "uncertainty-1400.png",
    )
    .await;
}

/// The unit the page shows an output in, the model being in mm, Mg, s.
fn outputs_unit(o: &Value) -> &'static str {
    match (
        o["kind"].as_str(),
        o["quantity"].as_str(),
        o["component"].as_str(),
    ) {
        (Some("frequency"), ..) => "Hz",
        (Some("deflection"), ..) => "mm",
        (_, Some("force"), _) => "N",
        (_, Some(q), Some(c)) if c.starts_with('R') => match q {
            "displacement" => "rad",
            "velocity" => "rad/s",
            _ => "rad/s²",
        },
        (_, Some("displacement" | "deflection"), _) => "mm",
        (_, Some("velocity"), _) => "mm/s",
        _ => "mm/s²",
    }
}

/// The optimisation section's example (100 evaluations) run to completion through its job, its
/// variable the same as `isoverify optimise --json` on the same model; "apply" then opens the
/// optimised model, whose frequencies the table shows.
async fn optimisation(client: &Client) {
    click(client, "#optimise-editor button").await;
    click(client, "#optimise-run").await;
    wait_for(
        client,
        "return !document.getElementById('optimise-results').hidden;",
    )
    .await;
    let page = js(client, "return [...document.querySelectorAll('#optimise-variables tr')].slice(1).map(r => [r.cells[0].textContent, Number(r.cells[2].textContent)])").await;
    let problem = format!("{}\n{}", vane_text(), common::GUI_EXAMPLE_OPTIMISE);
    let path = temp_model("web-optimise", &problem);
    let out_dir = path.with_file_name("optimised");
    let out = isoverify(&[
        "optimise",
        path.to_str().unwrap(),
        "-o",
        out_dir.to_str().unwrap(),
        "--json",
    ]);
    assert_exit(&out, 0);
    let cli: Value = serde_json::from_slice(&out.stdout).unwrap();
    let page = page.as_array().unwrap();
    assert_eq!(page.len(), 1, "{page:?}");
    assert_eq!(page[0][0], cli["variables"][0]["name"]);
    let scale = cli["variables"][0]["value"].as_f64().unwrap();
    // Shown to 6 significant digits.
    assert!(
        rel(page[0][1].as_f64().unwrap(), scale) <= 5e-6,
        "{page:?} vs {cli}"
    );
    let plots = js(client, "return [...document.querySelectorAll('#optimise-plots img')].every(i => i.complete && i.naturalWidth > 0) && document.querySelectorAll('#optimise-plots img').length").await;
    assert!(
        plots.as_u64().unwrap_or(0) > 0,
        "the report's plots are shown: {plots}"
    );
    screenshot(
        client,
        "optimisation",
        &screenshots_dir(),
        "optimisation-1400.png",
    )
    .await;
    // Apply: the page's model becomes the optimised one, its first mode the CLI's.
    let before = js(client, &format!("return {COLUMN};")).await;
    click(client, "[data-testid=optimise-apply]").await;
    let shown = solved(client, before.as_str().unwrap()).await;
    let expected: Vec<f64> = cli["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_f64().unwrap())
        .collect();
    assert_shown(&shown, &expected, "the optimised model applied");
}

/// Where the screenshots go: reports/gui/ when ISOVERIFY_UPDATE_GUI_SCREENSHOTS=1 (they are
/// looked at before they are committed), else a temporary directory.
pub fn screenshots_dir() -> PathBuf {
    let dir = if std::env::var_os("ISOVERIFY_UPDATE_GUI_SCREENSHOTS").is_some_and(|v| v == "1") {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("reports/gui")
    } else {
        std::env::temp_dir().join("isoverify-gui-screenshots")
    };
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
