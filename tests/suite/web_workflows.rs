//! The GUI's workflows on the shipped fixtures, in headless Chromium: open by path (the model
//! list, a model naming a CSV beside it), the README's optimisation example run and applied,
//! import by upload and by path (an INCLUDE resolved), a diagnostic as a block quoting its line,
//! and a layout that never scrolls sideways at 1400 px or at 390 px, with a screenshot of each
//! section at both widths.
#![cfg(feature = "web")]

use crate::common;
use crate::web_browser::screenshots_dir;
use crate::web_server;

use common::*;
use fantoccini::{Client, Locator};
use serde_json::{Value, json};
use std::path::Path;
use web_server::Server;
use web_server::browser::{
    assert_shown, browser, cli_frequencies, click, js, open_page, phone, screenshot, solved, tools,
    wait_for,
};

/// A start directory holding copies of the fixtures a workflow opens, and what the listing must
/// skip: build output, a virtual environment, a TOML file that is no model.
fn start_directory(name: &str) -> std::path::PathBuf {
    let dir = temp_dir(name);
    for (from, to) in [
        (
            "vane1958-optimise/model.toml",
            "vane1958-optimise/model.toml",
        ),
        (
            "vane1958-optimise/mounts.csv",
            "vane1958-optimise/mounts.csv",
        ),
        ("vane1958/model.toml", "vane1958/model.toml"),
        ("shaker-test/plan.toml", "shaker-test/plan.toml"),
        ("shaker-test/run1.uff", "shaker-test/run1.uff"),
        (
            "vane1958/nastran95/model_nastran95_random_flat-z.out",
            "vane1958/nastran95/model_nastran95_random_flat-z.out",
        ),
        ("import/box_four_mounts.bdf", "decks/box_four_mounts.bdf"),
        ("import/random_box.bdf", "decks/random_box.bdf"),
        (
            "import/random_box_mounts.inc",
            "decks/random_box_mounts.inc",
        ),
        ("vane1958/model.toml", "target/release/copied.toml"),
        ("vane1958/model.toml", ".venv/model.toml"),
    ] {
        let to = dir.join(to);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(fixture(from), &to).unwrap();
    }
    std::fs::write(dir.join("Cargo.toml"), "[package]\nname = \"x\"\n").unwrap();
    std::fs::create_dir_all(dir.join("env")).unwrap();
    std::fs::write(dir.join("env/pyvenv.cfg"), "home = /usr\n").unwrap();
    std::fs::copy(fixture("vane1958/model.toml"), dir.join("env/model.toml")).unwrap();
    dir
}

async fn entries(client: &Client, testid: &str) -> Value {
    js(
        client,
        &format!("return [...document.querySelectorAll('[data-testid={testid}]')].map(e => e.dataset.path)"),
    )
    .await
}

#[test]
fn gui_workflows_on_the_shipped_fixtures() {
    let Some((chromium, chromedriver)) = tools("gui_workflows_on_the_shipped_fixtures") else {
        return;
    };
    let runtime = tokio::runtime::Runtime::new().unwrap();
    runtime.block_on(async {
        let dir = start_directory("web-workflows");
        let server = Server::start(&dir);
        let session = browser(&chromium, &chromedriver, &dir, 1400, 1000).await;
        workflows(&session.client, &server, &dir).await;
        session.client.close().await.expect("close the browser");
    });
}

async fn workflows(client: &Client, server: &Server, dir: &Path) {
    open_page(client, &server.url).await;

    // The model list: the model files under the start directory, nothing built or installed.
    assert_eq!(
        entries(client, "model-entry").await,
        json!(["vane1958-optimise/model.toml", "vane1958/model.toml"])
    );
    assert_eq!(
        entries(client, "deck-entry").await,
        json!(["decks/box_four_mounts.bdf", "decks/random_box.bdf"])
    );

    // Open by path: the optimisation example, whose catalogue lies beside it, solves.
    click(
        client,
        "[data-testid=model-entry][data-path='vane1958-optimise/model.toml']",
    )
    .await;
    let text = std::fs::read_to_string(dir.join("vane1958-optimise/model.toml")).unwrap();
    let opened = solved(client, "").await;
    assert_shown(
        &opened,
        &cli_frequencies("web-open-path", &text),
        "the optimisation example opened by path",
    );
    // The problem in its per-kind form: each variable's kind a dropdown, its isolators ticked.
    let form = js(client, "const v = (k) => document.querySelector(`[data-testid='${k}']`); return [v('optimise.variable[0].kind').value, ['I', 'II', 'III', 'IV'].map(n => v(`optimise.variable[0].isolators.${n}`).checked), v('optimise.variable[1].kind').value, ['I', 'II', 'III', 'IV'].map(n => v(`optimise.variable[1].mirror.${n}`).checked), v('optimise.variable[1].range_deg').value, v('optimise.objective[0].output').value, v('optimise.constraint[1].dof').value]").await;
    assert_eq!(
        form,
        json!([
            "catalogue",
            [true, true, true, true],
            "tilt",
            [false, true, true, false],
            "0, 45",
            "rms.jet-z.cg.acceleration.T3",
            "all"
        ]),
        "{form}"
    );
    // Run as the README runs it (`isoverify optimise model.toml` in its folder), then apply.
    click(client, "#optimise-run").await;
    wait_for(
        client,
        "return !document.getElementById('optimise-results').hidden;",
    )
    .await;
    let cli = cli_json(
        &dir.join("vane1958-optimise"),
        &["optimise", "model.toml", "-o", "cli-out"],
    );
    let page = js(client, "return [...document.querySelectorAll('#optimise-variables tr')].slice(1).map(r => [r.cells[0].textContent, r.cells[2].textContent])").await;
    let expected: Vec<Value> = cli["variables"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| json!([v["name"], shown(&v["value"])]))
        .collect();
    assert_eq!(page, Value::Array(expected), "{cli}");
    // The RMS objective as the report shows it: in g, the ASD being in g²/Hz.
    let objectives = js(client, "return [...document.querySelectorAll('#optimise-objectives tr')].slice(1).map(r => [r.cells[1].textContent, r.cells[2].textContent, r.cells[3].textContent])").await;
    let objective = &cli["objectives"][0];
    assert_eq!(objective["shown_unit"], "g");
    assert_eq!(
        objectives,
        json!([[
            shown(&objective["shown_before"]),
            shown(&objective["shown_value"]),
            "g"
        ]]),
        "{cli}"
    );
    // Each constraint with its unit; the decoupling one ends on its limit (−2.2e-16 relative).
    let constraints = js(client, "return [...document.querySelectorAll('#optimise-constraints tr')].slice(1).map(r => [r.cells[4].textContent, r.cells[5].textContent])").await;
    assert_eq!(
        constraints,
        json!([
            [shown(&cli["constraints"][0]["margin"]), "Hz"],
            ["0 (at the limit)", ""],
            [shown(&cli["constraints"][2]["margin"]), "mm"],
            [shown(&cli["constraints"][3]["margin"]), "N"]
        ]),
        "{cli}"
    );
    let before = js(client, "return [...document.querySelectorAll('[data-testid=frequencies] tbody tr')].map(r => r.cells[1].textContent).join(' ')").await;
    click(client, "[data-testid=optimise-apply]").await;
    let applied = solved(client, before.as_str().unwrap()).await;
    let optimised: Vec<f64> = cli["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_f64().unwrap())
        .collect();
    assert_shown(&applied, &optimised, "the optimised design applied");

    // The shaker test overlaid on the paper's case: the test, the native analysis under the
    // measured input and NASTRAN-95's FE column on one plot per channel, each check as
    // `isoverify correlate` gives it, green when it passes.
    click(
        client,
        "[data-testid=model-entry][data-path='vane1958/model.toml']",
    )
    .await;
    solved(client, "").await;
    assert_eq!(
        js(
            client,
            "return [...document.querySelectorAll('#overlay-plan option')].map(o => o.value)"
        )
        .await,
        json!(["", "shaker-test/plan.toml"])
    );
    client
        .find(Locator::Css("[data-testid=overlay-plan]"))
        .await
        .unwrap()
        .select_by_value("shaker-test/plan.toml")
        .await
        .unwrap();
    wait_for(client, "return document.querySelectorAll('[data-testid=overlay-plot]').length > 0 && document.querySelector('[data-testid=overlay-verdict]').className.includes('pass');").await;
    let cli = cli_json(
        dir,
        &["correlate", "vane1958/model.toml", "shaker-test/plan.toml"],
    );
    let checks = js(client, "return [...document.querySelectorAll('[data-testid=overlay-plots] .checks')].map(u => [...u.children].map(li => [li.className, li.textContent]))").await;
    let expected: Vec<Value> = cli["channels"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            c["checks"]
                .as_array()
                .unwrap()
                .iter()
                .map(|k| {
                    let pass = k["pass"].as_bool().unwrap();
                    let value = format!("{:.3e}", k["value"].as_f64().unwrap())
                        .parse::<f64>()
                        .unwrap();
                    let unit = k["unit"].as_str().unwrap();
                    let mark = if pass { "✓" } else { "✗" };
                    let kind = k["kind"].as_str().unwrap();
                    json!([
                        if pass { "pass" } else { "fail" },
                        format!(
                            "{mark} {kind}: {value}{}{unit}",
                            if unit.is_empty() { "" } else { " " }
                        )
                    ])
                })
                .collect()
        })
        .collect();
    // The page's text goes on with the limit; its start is the CLI's check.
    let page_checks: Vec<Value> = checks
        .as_array()
        .unwrap()
        .iter()
        .map(|u| {
            u.as_array()
                .unwrap()
                .iter()
                .map(|li| {
                    let text = li[1].as_str().unwrap();
                    json!([li[0], text[..text.find(" (").unwrap()]])
                })
                .collect()
        })
        .collect();
    assert_eq!(Value::Array(page_checks), Value::Array(expected), "{cli}");
    // One plot per channel, each with the test, the FE column and the native analysis.
    let plots = js(client, "return [...document.querySelectorAll('[data-testid=overlay-plot]')].map(c => c.plotted.curves.map(k => k.label.split(':')[0]))").await;
    let three = json!(["test", "FE", "native analysis under the measured input"]);
    assert_eq!(
        plots,
        Value::Array(vec![three; cli["channels"].as_array().unwrap().len()])
    );

    // Import by upload: the fixture deck imports with its integer grid ids kept integers, and
    // solves as the CLI's imported model does.
    let deck = fixture("import/box_four_mounts.bdf")
        .canonicalize()
        .unwrap();
    let units = client
        .find(Locator::Css("[data-testid=import-units]"))
        .await
        .unwrap();
    units.clear().await.unwrap();
    units.send_keys("mm,Mg,s").await.unwrap();
    client
        .find(Locator::Css("[data-testid=import-file]"))
        .await
        .unwrap()
        .send_keys(deck.to_str().unwrap())
        .await
        .unwrap();
    wait_for(client, "return document.querySelector('[data-testid=model-name]').textContent === 'box_four_mounts.toml' && document.body.dataset.state === 'solved';").await;
    let imported = solved(client, "").await;
    let box_text = fixture_text("import/box_four_mounts.toml");
    assert_shown(
        &imported,
        &cli_frequencies("web-import-upload", &box_text),
        "the deck imported by upload",
    );

    // Import by path: the deck's INCLUDE resolves beside it.
    click(
        client,
        "[data-testid=deck-entry][data-path='decks/random_box.bdf']",
    )
    .await;
    wait_for(client, "return document.querySelector('[data-testid=model-name]').textContent === 'decks/random_box.toml' && document.body.dataset.state === 'solved';").await;
    let by_path = solved(client, "").await;
    let cli = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args([
            "import",
            "decks/random_box.bdf",
            "-o",
            "decks/cli.toml",
            "--units",
            "mm,Mg,s",
        ])
        .current_dir(dir)
        .output()
        .unwrap();
    assert_exit(&cli, 0);
    let cli_text = std::fs::read_to_string(dir.join("decks/cli.toml")).unwrap();
    assert_shown(
        &by_path,
        &cli_frequencies("web-import-path", &cli_text),
        "the deck imported by path",
    );

    // A model the schema refuses: the message is a block that quotes the offending line.
    let broken = temp_model(
        "web-broken",
        &vane_text().replace("mass = 1.8144", "mass = \"heavy\""),
    );
    client
        .find(Locator::Css("[data-testid=model-file]"))
        .await
        .unwrap()
        .send_keys(broken.to_str().unwrap())
        .await
        .unwrap();
    wait_for(
        client,
        "return !document.querySelector('[data-testid=model-error]').hidden;",
    )
    .await;
    let error = js(client, "const e = document.querySelector('[data-testid=model-error]'); return [e.tagName, e.textContent, e.getBoundingClientRect().height]").await;
    assert_eq!(error[0], "PRE", "{error}");
    let message = error[1].as_str().unwrap();
    assert!(message.contains("mass = \"heavy\""), "{message}");
    assert!(message.contains('^'), "{message}");
    assert!(message.lines().count() >= 3, "{message}");
}

/// `isoverify ARGS --json` run in `dir`, as a user runs it there: its JSON.
fn cli_json(dir: &Path, args: &[&str]) -> Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args(args)
        .arg("--json")
        .current_dir(dir)
        .output()
        .unwrap();
    assert_exit(&out, 0);
    serde_json::from_slice(&out.stdout).unwrap()
}

/// A number as the page's result tables show it: 6 significant digits.
fn shown(v: &Value) -> String {
    match v.as_f64() {
        Some(x) => format!("{}", format!("{x:.5e}").parse::<f64>().unwrap()),
        None => v.as_str().unwrap_or_default().to_string(),
    }
}

/// At 1400 px and at 390 px: no horizontal scroll once the paper's case is solved, canvases
/// as wide as their container, the history scrolling inside itself; a screenshot of each whole
/// section at 390 px.
#[test]
fn gui_layout_fits_a_desktop_and_a_phone() {
    let Some((chromium, chromedriver)) = tools("gui_layout_fits_a_desktop_and_a_phone") else {
        return;
    };
    let runtime = tokio::runtime::Runtime::new().unwrap();
    runtime.block_on(async {
        let dir = start_directory("web-layout");
        let server = Server::start(&dir);
        let mut page_height = 0;
        for (width, height) in [(1400, 1000), (390, 844)] {
            let session = browser(&chromium, &chromedriver, &dir, width, height).await;
            page_height = layout(&session.client, &server, width).await;
            session.client.close().await.expect("close the browser");
        }
        // Each section whole at 390 px: a phone as tall as the page (an emulated phone's
        // viewport does not follow the window), at 2 device pixels per CSS pixel or fewer (a
        // picture stays under 16384 pixels high). The 1400 px ones come from
        // gui_in_headless_chromium, with the studies' results shown.
        let tall = page_height + 100;
        let ratio = (16000.0 / f64::from(tall)).min(2.0);
        let session = phone(&chromium, &chromedriver, &dir, 390, tall, ratio).await;
        let client = &session.client;
        open_solved(client, &server).await;
        let overflow = js(
            client,
            "return document.documentElement.scrollWidth - window.innerWidth",
        )
        .await;
        assert_eq!(overflow, json!(0), "a tall phone page scrolls sideways");
        for section in ["spatial", "optimisation", "uncertainty"] {
            let file = format!("{section}-390.png");
            screenshot(client, section, &screenshots_dir(), &file).await;
        }
        session.client.close().await.expect("close the browser");
    });
}

/// The page with the README's optimisation example opened by path and solved.
async fn open_solved(client: &Client, server: &Server) {
    open_page(client, &server.url).await;
    click(
        client,
        "[data-testid=model-entry][data-path='vane1958-optimise/model.toml']",
    )
    .await;
    solved(client, "").await;
}

/// Returns the page's height in CSS pixels.
async fn layout(client: &Client, server: &Server, width: u32) -> u32 {
    open_solved(client, server).await;
    let sizes = js(client, "return [document.documentElement.scrollWidth, window.innerWidth, window.scrollY, document.getElementById('psd-plot').getBoundingClientRect().width, document.getElementById('psd-plot').parentElement.getBoundingClientRect().width, document.getElementById('psd-plot').width]").await;
    let [scroll, inner, y, canvas, container, pixels] =
        [0, 1, 2, 3, 4, 5].map(|i| sizes[i].as_f64().unwrap());
    // A phone widens its layout to whatever overflows: innerWidth is the width itself only when
    // nothing does.
    if scroll > inner || inner != f64::from(width) {
        let wide = js(client, &format!("return [...document.querySelectorAll('body *')].filter(e => e.getBoundingClientRect().right > {width}.5 && ![...e.children].some(c => c.getBoundingClientRect().right > {width}.5)).slice(0, 12).map(e => `${{e.tagName}}#${{e.id}}.${{e.className}} ${{Math.round(e.getBoundingClientRect().right)}}`)")).await;
        panic!("horizontal overflow at {width} px: {sizes}; widest: {wide}");
    }
    // The page opens at its top: no log line scrolls it.
    assert_eq!(y, 0.0, "{sizes}");
    assert!((canvas - container).abs() <= 1.0, "{sizes}");
    assert!(pixels >= canvas - 2.0, "{sizes}");
    let history = js(client, "const h = document.querySelector('[data-testid=history]'); return getComputedStyle(h).overflowY").await;
    assert_eq!(history, "auto");
    // Keyboard: Tab reaches Open and Import.
    let focusable = js(client, "return ['model-file', 'import-file'].map(id => { const e = document.getElementById(id); e.focus(); return document.activeElement === e && e.tabIndex >= 0; })").await;
    assert_eq!(focusable, json!([true, true]));
    let height = js(client, "return document.documentElement.scrollHeight").await;
    height.as_u64().expect("a height") as u32
}
