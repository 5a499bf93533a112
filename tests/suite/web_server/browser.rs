//! A headless Chromium for the browser tests, driven through WebDriver (chromedriver), and the
//! steps every such test takes: wait for the page, type, click, choose, take a screenshot.

use fantoccini::{Client, ClientBuilder, Locator};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::common::{CHROMIUM_FLAGS, assert_exit, isoverify, rel, skip, temp_model};

/// Chromium and chromedriver from the environment, or a loud skip of `test`.
pub fn tools(test: &str) -> Option<(PathBuf, PathBuf)> {
    let how = "`.ci/run` installs Debian's chromium and chromium-driver";
    let chromium = skip::env_path("ISOVERIFY_CHROMIUM", test, how)?;
    let chromedriver = skip::env_path("ISOVERIFY_CHROMEDRIVER", test, how)?;
    Some((chromium, chromedriver))
}

/// A browser session; the driver stops when it is dropped.
pub struct Browser {
    pub client: Client,
    _driver: Driver,
}

/// A headless Chromium of `width` x `height` CSS pixels, its profile in `dir`.
pub async fn browser(
    chromium: &Path,
    chromedriver: &Path,
    dir: &Path,
    width: u32,
    height: u32,
) -> Browser {
    phone(chromium, chromedriver, dir, width, height, 3.0).await
}

/// As [`browser`]; a width under 500 px is a phone's at `pixel_ratio` device pixels per CSS
/// pixel (a screenshot of a whole page takes a smaller ratio than a phone's 3).
pub async fn phone(
    chromium: &Path,
    chromedriver: &Path,
    dir: &Path,
    width: u32,
    height: u32,
    pixel_ratio: f64,
) -> Browser {
    let (driver, port) = start_driver(chromedriver);
    let profile = dir.join(format!("profile-{width}x{height}"));
    let mut args: Vec<String> = CHROMIUM_FLAGS.iter().map(|f| f.to_string()).collect();
    args.extend([
        "--disable-dev-shm-usage".into(),
        format!("--window-size={width},{height}"),
        format!("--user-data-dir={}", profile.display()),
    ]);
    let mut options = json!({
        "binary": chromium,
        "args": args,
    });
    // A window is at least 500 px wide: a phone's width is emulated, at a phone's pixel ratio.
    if width < 500 {
        options["mobileEmulation"] = json!({
            "deviceMetrics": { "width": width, "height": height, "pixelRatio": pixel_ratio }
        });
    }
    let mut capabilities = serde_json::Map::new();
    capabilities.insert("goog:chromeOptions".into(), options);
    let client = ClientBuilder::new(hyper_util::client::legacy::connect::HttpConnector::new())
        .capabilities(capabilities)
        .connect(&format!("http://127.0.0.1:{port}"))
        .await
        .expect("a WebDriver session");
    Browser {
        client,
        _driver: driver,
    }
}

/// Opens the page and waits until it has started (its history has a first line).
pub async fn open_page(client: &Client, url: &str) {
    client.goto(url).await.expect("open the page");
    wait_for(
        client,
        "return !!document.querySelector('[data-testid=history] li') && document.body.dataset.files === 'listed';",
    )
    .await;
}

struct Driver(std::process::Child);

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .expect("a free port")
}

/// chromedriver on a free port, once it accepts connections.
fn start_driver(chromedriver: &Path) -> (Driver, u16) {
    let port = free_port();
    let child = std::process::Command::new(chromedriver)
        .arg(format!("--port={port}"))
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("start chromedriver");
    let driver = Driver(child);
    let start = Instant::now();
    while std::net::TcpStream::connect(("127.0.0.1", port)).is_err() {
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "chromedriver did not start"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    (driver, port)
}

pub async fn js(client: &Client, script: &str) -> Value {
    client.execute(script, vec![]).await.expect(script)
}

/// Waits (30 s at most: the machine may be shared) until the script returns true.
pub async fn wait_for(client: &Client, script: &str) {
    let start = Instant::now();
    while js(client, script).await != Value::Bool(true) {
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "timed out waiting for {script}; page status: {}",
            js(client, "return document.getElementById('status').textContent + ' ' + document.getElementById('model-error').textContent + ' ' + [...document.querySelectorAll('.field-error')].map(e => e.textContent).join(' | ')").await
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// Types into a field and leaves it, so that its change event fires.
pub async fn fill(client: &Client, css: &str, text: &str) {
    let field = client.find(Locator::Css(css)).await.expect(css);
    field.clear().await.expect("clear");
    field
        .send_keys(&format!("{text}\u{E004}"))
        .await
        .expect("type");
}

pub async fn click(client: &Client, css: &str) {
    // Into the middle of the window first: at its top the sticky header would take the click.
    let selector = serde_json::to_string(css).unwrap();
    js(
        client,
        &format!(
            "document.querySelector({selector}).scrollIntoView({{block: 'center'}}); return true;"
        ),
    )
    .await;
    client
        .find(Locator::Css(css))
        .await
        .expect(css)
        .click()
        .await
        .expect(css);
}

pub async fn choose(client: &Client, css: &str, value: &str) {
    let select = client.find(Locator::Css(css)).await.expect(css);
    select.select_by_value(value).await.expect(value);
}

pub async fn screenshot(client: &Client, section: &str, dir: &Path, file: &str) {
    let css = format!("[data-testid=section-{section}]");
    // Scrolled to just below the sticky header, which would otherwise cover the section's
    // heading in the picture (the window is tall enough for the rest to fit).
    let selector = serde_json::to_string(&css).unwrap();
    js(
        client,
        &format!(
            "const s = document.querySelector({selector}); \
             const h = document.querySelector('header').offsetHeight; \
             window.scrollTo(0, s.getBoundingClientRect().top + window.scrollY - h - 8); \
             return true;"
        ),
    )
    .await;
    let element = client.find(Locator::Css(&css)).await.expect(section);
    let png = element.screenshot().await.expect("screenshot");
    std::fs::write(dir.join(file), png).expect("write screenshot");
}

/// The page shows 7 significant digits: at most half a unit in the 7th digit of a 1x.xxxxx value.
pub const SHOWN: f64 = 0.5e-5 / 14.0;

/// The frequencies in the `frequencies` table, as the page shows them.
pub async fn frequencies(client: &Client) -> Vec<f64> {
    let cells = js(client, "return [...document.querySelectorAll('[data-testid=frequencies] tbody tr')].map(r => r.cells[1].textContent)").await;
    cells
        .as_array()
        .expect("rows")
        .iter()
        .map(|c| c.as_str().and_then(|s| s.parse().ok()).expect("Hz as text"))
        .collect()
}

/// The frequencies column as one text, to see it change.
pub const COLUMN: &str = "[...document.querySelectorAll('[data-testid=frequencies] tbody tr')].map(r => r.cells[1].textContent).join(' ')";

/// Waits for a solve that shows six modes and a frequencies column other than `before`.
pub async fn solved(client: &Client, before: &str) -> Vec<f64> {
    wait_for(
        client,
        &format!("return document.querySelectorAll('[data-testid=frequencies] tbody tr').length === 6 && {COLUMN} !== '{before}' && document.body.dataset.state === 'solved';"),
    )
    .await;
    frequencies(client).await
}

/// The frequencies `isoverify modes --json` gives for a model text.
pub fn cli_frequencies(name: &str, text: &str) -> Vec<f64> {
    let path = temp_model(name, text);
    let out = isoverify(&["modes", path.to_str().unwrap(), "--json"]);
    assert_exit(&out, 0);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect()
}

pub fn assert_shown(page: &[f64], expected: &[f64], what: &str) {
    assert_eq!(page.len(), expected.len(), "{what}: {page:?}");
    for (p, e) in page.iter().zip(expected) {
        assert!(
            rel(*p, *e) <= SHOWN,
            "{what}: page {page:?} vs {expected:?}"
        );
    }
}
