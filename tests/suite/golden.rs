//! Golden outputs: what every command and the web API write for the shipped fixtures, stored
//! under `tests/golden/` and compared byte for byte, so moving code between layers cannot change
//! a JSON field, a report line or a deck card unnoticed. Each case's exit code, stdout and
//! stderr go into `<case>.txt`, the text files it writes under `<case>/` (a report's embedded
//! images by their sha256), and the sha256 of its PNGs and of files over 100 KiB into
//! `<case>.sha256` (the plots and long curves stay out of the repository).
//!
//! The commands run in a temporary copy of `fixtures/` with relative paths, so no output names
//! the machine. `ISOVERIFY_UPDATE_GOLDEN=1` rewrites the stored files instead of comparing; do
//! that only when a change of output is intended, and say which in the commit.

use crate::common;
#[cfg(feature = "web")]
use crate::web_server;

use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
#[cfg(feature = "web")]
use web_server::Server;

const VANE: &str = "fixtures/vane1958/model.toml";
const UNCERTAINTY: &str = "fixtures/vane1958-uncertainty/model.toml";
const OPTIMISE: &str = "fixtures/vane1958-optimise/model.toml";

/// (case name, arguments); a case's files go to `out/<case>/`.
fn cases() -> Vec<(&'static str, Vec<&'static str>)> {
    let mut cases = vec![
        ("modes-json", vec!["modes", VANE, "--json"]),
        ("modes-table", vec!["modes", VANE]),
        (
            "modes-asymmetric",
            vec!["modes", "fixtures/asymmetric/model.toml", "--json"],
        ),
        (
            "modes-inclined",
            vec!["modes", "fixtures/inclined/model.toml", "--json"],
        ),
        (
            "random-json",
            vec![
                "random",
                VANE,
                "--json",
                "--psd-csv",
                "out/random-json/csv",
                "--uff",
                "out/random-json/uff",
            ],
        ),
        ("random-table", vec!["random", VANE]),
        (
            "random-asymmetric",
            vec!["random", "fixtures/asymmetric/model.toml", "--json"],
        ),
        (
            "parse-f06",
            vec!["parse", "fixtures/vane1958/mystran/model_mystran_modes.F06"],
        ),
        (
            "parse-f06-json",
            vec![
                "parse",
                "fixtures/vane1958/nastran95/model_nastran95_modes.out",
                "--json",
            ],
        ),
        ("parse-uff", vec!["parse", "fixtures/shaker-test/run1.uff"]),
        (
            "compare-json",
            vec![
                "compare",
                VANE,
                "fixtures/vane1958/mystran/model_mystran_modes.F06",
                "fixtures/vane1958/nastran95/model_nastran95_modes.out",
                "--json",
            ],
        ),
        (
            "compare-table",
            vec![
                "compare",
                VANE,
                "fixtures/vane1958/nastran95/model_nastran95_modes.out",
            ],
        ),
        (
            "report",
            vec![
                "report",
                VANE,
                "fixtures/vane1958/mystran/model_mystran_modes.F06",
                "fixtures/vane1958/nastran95/model_nastran95_random_flat-z.out",
                "-o",
                "out/report",
            ],
        ),
        (
            "check-summary",
            vec![
                "check",
                "fixtures/vane1958",
                "--summary",
                "-o",
                "out/check-summary",
            ],
        ),
        ("check-full", vec!["check", "fixtures/asymmetric", "--full"]),
        (
            "correlate-json",
            vec![
                "correlate",
                VANE,
                "fixtures/shaker-test/plan.toml",
                "--json",
                "-o",
                "out/correlate-json",
            ],
        ),
        (
            "correlate-stiff",
            vec!["correlate", VANE, "fixtures/shaker-test/plan-stiff.toml"],
        ),
        (
            "uncertainty-monte-carlo",
            vec![
                "uncertainty",
                UNCERTAINTY,
                "--samples",
                "64",
                "--seed",
                "5",
                "--json",
                "-o",
                "out/uncertainty-monte-carlo",
                "--samples-csv",
                "out/uncertainty-monte-carlo/samples.csv",
            ],
        ),
        (
            "uncertainty-sobol",
            vec![
                "uncertainty",
                "sobol.toml",
                "--samples",
                "16",
                "--seed",
                "2",
            ],
        ),
        (
            "optimise",
            vec!["optimise", OPTIMISE, "--json", "-o", "out/optimise"],
        ),
        (
            "optimise-summary",
            vec![
                "optimise",
                OPTIMISE,
                "--seed",
                "3",
                "-o",
                "out/optimise-summary",
            ],
        ),
        (
            "shock-json",
            vec!["shock", "fixtures/vane1958-shock/model.toml", "--json"],
        ),
        (
            "shock-asymmetric",
            vec![
                "shock",
                "fixtures/asymmetric-shock/model.toml",
                "-o",
                "out/shock-asymmetric",
            ],
        ),
    ];
    for (name, deck, extra) in [
        ("import-box", "box_four_mounts.bdf", "--json"),
        ("import-conm2", "conm2_offsets.bdf", "--json"),
        ("import-random", "random_box.bdf", "--subcase=1"),
    ] {
        let deck: &'static str = Box::leak(format!("fixtures/import/{deck}").into_boxed_str());
        let output: &'static str = Box::leak(format!("out/{name}/model.toml").into_boxed_str());
        cases.push((
            name,
            vec!["import", deck, "-o", output, "--units", "mm,Mg,s", extra],
        ));
    }
    for (name, extra) in [
        (
            "deck-msc-modes",
            vec!["--dialect", "msc", "--analysis", "modes"],
        ),
        (
            "deck-msc-random",
            vec!["--dialect", "msc", "--analysis", "random"],
        ),
        (
            "deck-msc-large-mass",
            vec![
                "--dialect",
                "msc",
                "--analysis",
                "random",
                "--base-drive",
                "large-mass",
            ],
        ),
        (
            "deck-msc-small-field",
            vec!["--dialect", "msc", "--analysis", "modes", "--small-field"],
        ),
        (
            "deck-mystran-modes",
            vec!["--dialect", "mystran", "--analysis", "modes"],
        ),
        (
            "deck-mystran-random",
            vec!["--dialect", "mystran", "--analysis", "random"],
        ),
        (
            "deck-nastran95-modes",
            vec!["--dialect", "nastran95", "--analysis", "modes"],
        ),
        (
            "deck-nastran95-random",
            vec!["--dialect", "nastran95", "--analysis", "random"],
        ),
    ] {
        let output: &'static str = Box::leak(format!("out/{name}").into_boxed_str());
        let mut args = vec!["deck", VANE, "-o", output];
        args.extend(extra);
        cases.push((name, args));
    }
    cases
}

/// A copy of `from` under `to`, directories included.
fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.file_type().unwrap().is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

/// Every file under `dir`, by its path relative to `dir`.
fn files_under(dir: &Path, base: &Path, into: &mut BTreeMap<PathBuf, Vec<u8>>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files_under(&path, base, into);
        } else {
            let rel = path.strip_prefix(base).unwrap().to_path_buf();
            into.insert(rel, std::fs::read(&path).unwrap());
        }
    }
}

fn transcript(out: &std::process::Output) -> Vec<u8> {
    let mut t = format!("exit: {:?}\n--- stdout\n", out.status.code()).into_bytes();
    t.extend(&out.stdout);
    t.extend(b"--- stderr\n");
    t.extend(&out.stderr);
    t
}

/// Files above this size are stored by their sha256 only.
const VERBATIM_LIMIT: usize = 100 * 1024;

fn sha256(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// `text` with each embedded image (`data:image/png;base64,…`) replaced by the sha256 of its
/// base64 text, so a report's HTML is stored readable and small.
fn without_images(text: &str) -> String {
    const DATA: &str = "data:image/png;base64,";
    let mut out = String::new();
    let mut rest = text;
    while let Some(at) = rest.find(DATA) {
        let (head, tail) = rest.split_at(at + DATA.len());
        let end = tail
            .find(|c: char| !(c.is_ascii_alphanumeric() || "+/=".contains(c)))
            .unwrap_or(tail.len());
        out.push_str(head);
        out.push_str(&format!("sha256:{}", sha256(&tail.as_bytes()[..end])));
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// `bytes` with the build's git commit (the reports' provenance) as `COMMIT`, so the golden
/// files hold across commits.
fn without_commit(bytes: Vec<u8>) -> Vec<u8> {
    let commit = format!("(commit {})", env!("ISOVERIFY_GIT_COMMIT"));
    match String::from_utf8(bytes) {
        Ok(text) => text.replace(&commit, "(commit COMMIT)").into_bytes(),
        Err(e) => e.into_bytes(),
    }
}

/// The golden form of what one case wrote: text files as they are (embedded images by their
/// sha256), PNGs and large files by their sha256 in `<case>.sha256`.
fn stored_form(case: &str, written: BTreeMap<PathBuf, Vec<u8>>) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut stored = BTreeMap::new();
    let mut digests = String::new();
    for (path, bytes) in written {
        let bytes = without_commit(bytes);
        let text = std::str::from_utf8(&bytes).ok();
        let kept = match text {
            Some(text) if text.contains("data:image/png;base64,") => {
                Some(without_images(text).into_bytes())
            }
            Some(_) if bytes.len() <= VERBATIM_LIMIT => Some(bytes.clone()),
            _ => None,
        };
        if kept.as_ref() != Some(&bytes) {
            digests.push_str(&format!("{}  {}\n", sha256(&bytes), path.display()));
        }
        if let Some(kept) = kept {
            stored.insert(Path::new(case).join(path), kept);
        }
    }
    if !digests.is_empty() {
        stored.insert(
            PathBuf::from(format!("{case}.sha256")),
            digests.into_bytes(),
        );
    }
    stored
}

fn run_commands(work: &Path, golden: &mut BTreeMap<PathBuf, Vec<u8>>) {
    let sobol = std::fs::read_to_string(work.join(UNCERTAINTY))
        .unwrap()
        .replace("method = \"monte-carlo\"", "method = \"sobol\"");
    std::fs::write(work.join("sobol.toml"), sobol).unwrap();
    for (case, args) in cases() {
        std::fs::create_dir_all(work.join("out").join(case)).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_isoverify"))
            .args(&args)
            .current_dir(work)
            .output()
            .expect("run isoverify");
        let dir = work.join("out").join(case);
        let mut written = BTreeMap::new();
        files_under(&dir, &dir, &mut written);
        golden.insert(PathBuf::from(format!("{case}.txt")), transcript(&out));
        golden.extend(stored_form(case, written));
    }
}

#[cfg(feature = "web")]
/// Follows a started job's events to its last event (`done`, `refused`), as text.
fn job_answer(server: &Server, started: &[u8]) -> Vec<u8> {
    let job: serde_json::Value = serde_json::from_slice(started).expect("job id");
    let (_, events) = server.get(&format!("/api/jobs/{}/events", job["job"]));
    let events = String::from_utf8(events).unwrap();
    let last = events
        .rsplit("event: ")
        .next()
        .filter(|e| !e.starts_with("progress"))
        .unwrap_or_else(|| panic!("no final event: {events}"));
    last.lines()
        .map(|l| {
            l.strip_prefix("data: ")
                .or(l.strip_prefix("data:"))
                .unwrap_or(l)
        })
        .collect::<Vec<_>>()
        .join("\n")
        .into_bytes()
}

#[cfg(feature = "web")]
fn run_web(work: &Path, golden: &mut BTreeMap<PathBuf, Vec<u8>>) {
    let server = Server::start(work);
    let vane = std::fs::read(work.join(VANE)).unwrap();
    let name = "?name=fixtures/vane1958/model.toml";
    let mut answers: Vec<(&str, Vec<u8>)> = Vec::new();
    for (case, path) in [
        ("modes", format!("/api/modes{name}")),
        ("random", format!("/api/random{name}")),
        ("model", format!("/api/model{name}")),
        ("document", format!("/api/document{name}")),
        (
            "deck-nastran95-random",
            format!("/api/deck{name}&dialect=nastran95&analysis=random"),
        ),
        (
            "deck-msc-small",
            format!("/api/deck{name}&dialect=msc&analysis=modes&small_field=true"),
        ),
    ] {
        let (status, body) = server.post(&path, &vane);
        let mut answer = format!("status: {status}\n").into_bytes();
        answer.extend(body);
        answers.push((case, answer));
    }
    let document = answers[3]
        .1
        .splitn(2, |&b| b == b'\n')
        .nth(1)
        .unwrap()
        .to_vec();
    let (status, toml) = server.post("/api/toml", &document);
    answers.push((
        "toml",
        [format!("status: {status}\n").into_bytes(), toml].concat(),
    ));
    let refused = String::from_utf8(vane.clone())
        .unwrap()
        .replace("mass = 1.8144", "mass = -1.0");
    let (status, body) = server.post(&format!("/api/modes{name}"), refused.as_bytes());
    answers.push((
        "refusal",
        [format!("status: {status}\n").into_bytes(), body].concat(),
    ));
    let (_, catalogue) = server.get("/api/catalogue");
    answers.push(("catalogue", catalogue));
    let deck = std::fs::read(work.join("fixtures/import/box_four_mounts.bdf")).unwrap();
    let (status, body) = server.post("/api/import?name=box_four_mounts.bdf&units=mm,Mg,s", &deck);
    answers.push((
        "import",
        [format!("status: {status}\n").into_bytes(), body].concat(),
    ));

    let study = std::fs::read_to_string(work.join(UNCERTAINTY))
        .unwrap()
        .replace("samples = 4000", "samples = 64");
    let (_, started) = server.post(
        "/api/uncertainty?name=fixtures/vane1958-uncertainty/model.toml",
        study.as_bytes(),
    );
    answers.push(("uncertainty", job_answer(&server, &started)));
    // The catalogue resolves against the start directory, so the model goes there with it.
    std::fs::copy(
        work.join("fixtures/vane1958-optimise/mounts.csv"),
        work.join("mounts.csv"),
    )
    .unwrap();
    let optimise = std::fs::read(work.join(OPTIMISE)).unwrap();
    let (_, started) = server.post("/api/optimise?name=optimise.toml", &optimise);
    answers.push(("optimise", job_answer(&server, &started)));
    for (case, answer) in answers {
        golden.insert(PathBuf::from(format!("web/{case}.txt")), answer);
    }
    let mut written = BTreeMap::new();
    let dir = work.join("isoverify-gui");
    files_under(&dir, &dir, &mut written);
    golden.extend(stored_form("web/isoverify-gui", written));
}

#[test]
fn outputs_are_the_golden_outputs() {
    let work = common::temp_dir("golden");
    copy_tree(&common::fixture(""), &work.join("fixtures"));
    let mut produced = BTreeMap::new();
    run_commands(&work, &mut produced);
    #[cfg(feature = "web")]
    run_web(&work, &mut produced);

    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden");
    if std::env::var_os("ISOVERIFY_UPDATE_GOLDEN").is_some() {
        let _ = std::fs::remove_dir_all(&golden);
        for (path, bytes) in &produced {
            let target = golden.join(path);
            std::fs::create_dir_all(target.parent().unwrap()).unwrap();
            std::fs::write(target, bytes).unwrap();
        }
        return;
    }
    let mut stored = BTreeMap::new();
    files_under(&golden, &golden, &mut stored);
    if cfg!(not(feature = "web")) {
        stored.retain(|path, _| !path.starts_with("web"));
    }
    let mut differences = Vec::new();
    let paths: std::collections::BTreeSet<&PathBuf> =
        stored.keys().chain(produced.keys()).collect();
    for path in paths {
        match (stored.get(path), produced.get(path)) {
            (Some(a), Some(b)) if a == b => {}
            (Some(a), Some(b)) => {
                let (a, b) = (String::from_utf8_lossy(a), String::from_utf8_lossy(b));
                let line = a
                    .lines()
                    .zip(b.lines())
                    .position(|(x, y)| x != y)
                    .unwrap_or(a.lines().count().min(b.lines().count()));
                differences.push(format!(
                    "{}: differs from line {}:\n  golden: {:?}\n  now:    {:?}",
                    path.display(),
                    line + 1,
                    a.lines().nth(line).unwrap_or(""),
                    b.lines().nth(line).unwrap_or("")
                ));
            }
            (Some(_), None) => differences.push(format!("{}: no longer written", path.display())),
            (None, Some(_)) => differences.push(format!("{}: newly written", path.display())),
            (None, None) => unreachable!(),
        }
    }
    assert!(
        differences.is_empty(),
        "{} golden file(s) differ (ISOVERIFY_UPDATE_GOLDEN=1 rewrites them when intended):\n{}",
        differences.len(),
        differences.join("\n")
    );
    let _ = std::fs::remove_dir_all(&work);
}
