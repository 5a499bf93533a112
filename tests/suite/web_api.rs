//! The web API of `isoverify serve`: who may call it (token, Host, body size), that its modes
//! and random answers are byte for byte what the CLI prints, that a refusal names the model key,
//! that a model document goes back to the same TOML, and that no file outside the start directory
//! is read.
#![cfg(feature = "web")]

use crate::common;
use crate::web_server;

use common::*;
use web_server::Server;

fn started(name: &str) -> (Server, std::path::PathBuf) {
    let dir = temp_dir(name);
    std::fs::write(dir.join("model.toml"), vane_text()).unwrap();
    (Server::start(&dir), dir)
}

#[test]
fn every_request_needs_the_token() {
    let (server, _dir) = started("web-token");
    let host = server.host();
    let get = |path: &str, headers: &[(&str, &str)]| {
        let mut all = vec![("Host", host.as_str())];
        all.extend_from_slice(headers);
        server.request("GET", path, &all, b"").0
    };
    assert_eq!(get("/", &[]), 401);
    assert_eq!(get("/api/catalogue", &[]), 401);
    assert_eq!(
        get("/api/catalogue", &[("Authorization", "Bearer 0123")]),
        401
    );
    let bearer = format!("Bearer {}", server.token);
    assert_eq!(get("/api/catalogue", &[("Authorization", &bearer)]), 200);
    // The page: the token in the URL, answered with the cookie that later requests carry.
    let (status, head, _) = server.request(
        "GET",
        &format!("/?token={}", server.token),
        &[("Host", &host)],
        b"",
    );
    assert_eq!(status, 200);
    let cookie_line = head
        .lines()
        .find(|l| l.to_ascii_lowercase().starts_with("set-cookie:"))
        .expect("the page sets the token cookie");
    assert!(cookie_line.contains("HttpOnly") && cookie_line.contains("SameSite=Strict"));
    let cookie = cookie_line["set-cookie:".len()..]
        .split(';')
        .next()
        .unwrap()
        .trim()
        .to_string();
    assert_eq!(get("/app.js", &[("Cookie", &cookie)]), 200);
    let wrong = format!("isoverify_token_{}=nottheone", server.port);
    assert_eq!(get("/app.js", &[("Cookie", &wrong)]), 401);
}

/// DNS rebinding: a page of another site whose name now resolves to 127.0.0.1 sends its own
/// name as Host; the token would not be known to it, but the Host alone already refuses.
#[test]
fn host_must_be_the_bound_address() {
    let (server, _dir) = started("web-host");
    let bearer = format!("Bearer {}", server.token);
    let with_host = |host: &str| {
        server
            .request(
                "GET",
                "/api/catalogue",
                &[("Host", host), ("Authorization", &bearer)],
                b"",
            )
            .0
    };
    assert_eq!(with_host(&server.host()), 200);
    assert_eq!(with_host(&format!("localhost:{}", server.port)), 200);
    assert_eq!(with_host(&format!("attacker.example:{}", server.port)), 421);
    assert_eq!(with_host(&format!("127.0.0.1:{}", server.port + 1)), 421);
}

#[test]
fn bodies_are_limited() {
    let (server, _dir) = started("web-limit");
    // A model file of 5 MiB (over the 4 MiB limit): a comment line repeated.
    let mut big = vane_text().into_bytes();
    while big.len() <= 5 << 20 {
        big.extend_from_slice(b"# padding padding padding padding padding padding padding\n");
    }
    let (status, _) = server.post("/api/modes", &big);
    assert_eq!(status, 413);
    // Just under the limit is solved.
    big.truncate((4 << 20) - 100);
    let cut = big.iter().rposition(|&b| b == b'\n').unwrap();
    big.truncate(cut + 1);
    let (status, body) = server.post("/api/modes", &big);
    assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body));
}

#[test]
fn modes_and_random_answer_what_the_cli_prints() {
    let (server, dir) = started("web-same");
    let text = vane_text();
    for command in ["modes", "random"] {
        let (status, body) =
            server.post(&format!("/api/{command}?name=model.toml"), text.as_bytes());
        assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body));
        let cli = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
            .args([command, "model.toml", "--json"])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_exit(&cli, 0);
        assert_eq!(
            body, cli.stdout,
            "{command}: the API answers the CLI's JSON"
        );
    }
}

#[test]
fn refusals_name_the_key() {
    let (server, _dir) = started("web-refusal");
    let text = vane_text().replace("mass = 1.8144", "mass = -1.0");
    let (status, body) = server.post("/api/modes?name=model.toml", text.as_bytes());
    assert_eq!(status, 422);
    let v: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(v["key"], "body.mass");
    assert!(v["message"].as_str().unwrap().contains("> 0"), "{v}");
    // The same refusal the CLI gives (file name included).
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .starts_with("model.toml: body.mass:"),
        "{v}"
    );
}

/// Open then save: the document the page edits becomes the same TOML values again (comments
/// aside), and so the same model.
#[test]
fn document_round_trip_is_exact() {
    let (server, _dir) = started("web-roundtrip");
    let text = vane_text();
    let (status, json) = server.post("/api/document", text.as_bytes());
    assert_eq!(status, 200);
    // What the page sends back: JavaScript writes 10.0 as 10.
    let js: serde_json::Value = serde_json::from_slice(&json).unwrap();
    let resent = serde_json::to_string(&js)
        .unwrap()
        .replace(".0,", ",")
        .replace(".0]", "]");
    assert!(resent.contains("\"start\":10,"), "{resent}");
    let (status, saved) = server.post("/api/toml", resent.as_bytes());
    assert_eq!(status, 200);
    let saved = String::from_utf8(saved).unwrap();
    let original: toml::Table = toml::from_str(&text).unwrap();
    let again: toml::Table = toml::from_str(&saved).unwrap();
    assert_eq!(again, original, "{saved}");
    let path = std::path::Path::new("model.toml");
    let a = isoverify::model::Model::from_toml(&text, path, String::new()).unwrap();
    let b = isoverify::model::Model::from_toml(&saved, path, String::new()).unwrap();
    assert_eq!(a, b);
}

#[test]
fn no_file_outside_the_start_directory() {
    let (server, dir) = started("web-files");
    // A CSV beside the start directory, not inside it.
    let outside = dir.parent().unwrap().join("isoverify-web-outside.csv");
    std::fs::write(&outside, "f,S\n1,0.01\n2000,0.01\n").unwrap();
    let text = vane_text().replace(
        "asd = { unit = \"g2/Hz\", points = [[1.0, 0.01], [2000.0, 0.01]] }",
        "asd = { unit = \"g2/Hz\", csv = \"../isoverify-web-outside.csv\" }",
    );
    let (status, body) = server.post("/api/modes?name=model.toml", text.as_bytes());
    assert_eq!(status, 422);
    let v: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(v["key"], "excitation.flat-z.asd.csv", "{v}");
    // Inside it, the same CSV is read.
    std::fs::copy(&outside, dir.join("flat.csv")).unwrap();
    let text = text.replace("../isoverify-web-outside.csv", "flat.csv");
    let (status, body) = server.post("/api/random?name=model.toml", text.as_bytes());
    assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body));
    let (status, _) = server.post("/api/modes?name=../model.toml", text.as_bytes());
    assert_eq!(status, 422);
    let _ = std::fs::remove_file(outside);
}

/// The decks the page downloads are the files `isoverify deck` writes.
#[test]
fn decks_are_the_cli_decks() {
    let (server, dir) = started("web-deck");
    let v = server.post_json(
        "/api/deck?name=model.toml&dialect=nastran95&analysis=random",
        vane_text().as_bytes(),
    );
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args([
            "deck",
            "model.toml",
            "--dialect",
            "nastran95",
            "--analysis",
            "random",
            "-o",
            "decks",
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_exit(&out, 0);
    let files = v["files"].as_array().unwrap();
    assert_eq!(files.len(), stdout(&out).lines().count());
    for f in files {
        let written =
            std::fs::read_to_string(dir.join("decks").join(f["name"].as_str().unwrap())).unwrap();
        assert_eq!(f["text"].as_str().unwrap(), written);
    }
}

/// Verify as a job: started, followed through server-sent events to its report, which is served.
#[test]
fn verify_runs_as_a_job() {
    let Some(_) = skip::env_path(
        "ISOVERIFY_MYSTRAN",
        "verify_runs_as_a_job",
        "`.ci/run` installs MYSTRAN",
    ) else {
        return;
    };
    let (server, _dir) = started("web-verify");
    let job = server.post_json(
        "/api/verify?name=model.toml&solver=mystran",
        vane_text().as_bytes(),
    );
    let v: serde_json::Value = serde_json::from_str(&job_answer(&server, &job)).unwrap();
    assert_eq!(v["exit"], 0, "{v}");
    // MYSTRAN's first frequency as the report prints it (SPEC §5: 14.99768 Hz).
    assert!(v["report"].as_str().unwrap().contains("14.997680"), "{v}");
    let (status, html) = server.get(v["html"].as_str().unwrap());
    assert_eq!(status, 200);
    assert!(String::from_utf8_lossy(&html).contains("<html"));
    let (status, _) = server.get("/api/report/verify-mystran/..%2Fmodel_mystran_modes.F06");
    assert_eq!(status, 404, "nothing but the report's own files");
}

/// Follows a started job's events to its `done` answer (after at least one `progress`).
fn job_answer(server: &Server, job: &serde_json::Value) -> String {
    let (status, events) = server.get(&format!("/api/jobs/{}/events", job["job"]));
    assert_eq!(status, 200);
    let events = String::from_utf8(events).unwrap();
    let done = events
        .split("event: done\n")
        .nth(1)
        .unwrap_or_else(|| panic!("{events}"));
    done.lines()
        .filter_map(|l| l.strip_prefix("data: ").or(l.strip_prefix("data:")))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn optimise_runs_as_a_job_and_answers_the_cli_json() {
    let dir = temp_dir("web-optimise");
    for file in ["model.toml", "mounts.csv"] {
        std::fs::copy(
            fixture(&format!("vane1958-optimise/{file}")),
            dir.join(file),
        )
        .unwrap();
    }
    let server = Server::start(&dir);
    let text = std::fs::read_to_string(dir.join("model.toml")).unwrap();
    let job = server.post_json("/api/optimise?name=model.toml", text.as_bytes());
    let answer = job_answer(&server, &job);
    let cli = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args(["optimise", "model.toml", "-o", "cli-out", "--json"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_exit(&cli, 0);
    let cli_json = stdout(&cli);
    // The CLI's JSON, as the answer's `result`: the same typed result serialised.
    let v: serde_json::Value = serde_json::from_str(&answer).unwrap();
    let expected: serde_json::Value = serde_json::from_str(&cli_json).unwrap();
    assert_eq!(v["result"], expected);
    assert_eq!(v["result"]["converged"], true, "{v}");
    // "Apply" loads the optimised model the CLI writes.
    let cli_model = std::fs::read_to_string(dir.join("cli-out/model.toml")).unwrap();
    assert_eq!(v["model"].as_str().unwrap(), cli_model);
    let plots = v["plots"].as_array().unwrap();
    assert!(
        plots
            .iter()
            .any(|p| p.as_str().unwrap().ends_with("/frequencies.png")),
        "{v}"
    );
    for url in plots.iter().chain([&v["html"]]) {
        let (status, _) = server.get(url.as_str().unwrap());
        assert_eq!(status, 200, "{url}");
    }
}

#[test]
fn optimise_refuses_a_catalogue_outside_the_start_directory() {
    let (server, _dir) = started("web-optimise-outside");
    let text = format!(
        "{}\n[optimise]\n[[optimise.variable]]\nname = \"m\"\nkind = \"catalogue\"\n\
         isolators = [\"I\"]\ncatalogue = \"/etc/passwd\"\n",
        vane_text()
    );
    let (status, body) = server.post("/api/optimise?name=model.toml", text.as_bytes());
    assert_eq!(status, 422);
    let v: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(v["key"], "optimise.variable.m.catalogue", "{v}");
}

#[test]
fn an_uploaded_deck_imports_as_the_cli_imports_it() {
    let dir = temp_dir("web-import");
    let server = Server::start(&dir);
    let deck = std::fs::read(fixture("import/box_four_mounts.bdf")).unwrap();
    let (status, body) = server.post("/api/import?name=box_four_mounts.bdf&units=mm,Mg,s", &deck);
    assert_eq!(status, 200, "{}", String::from_utf8_lossy(&body));
    let v: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(v["name"], "box_four_mounts.toml");
    // The CLI on the deck the server kept, by the same relative name.
    let cli = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args([
            "import",
            "isoverify-gui/import/box_four_mounts.bdf",
            "-o",
            "cli.toml",
            "--units",
            "mm,Mg,s",
            "--json",
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_exit(&cli, 0);
    let cli_toml = std::fs::read_to_string(dir.join("cli.toml")).unwrap();
    assert_eq!(v["toml"].as_str().unwrap(), cli_toml);
    let summary: serde_json::Value = serde_json::from_str(&stdout(&cli)).unwrap();
    assert_eq!(v["summary"], summary);
    assert_eq!(v["summary"]["isolators"].as_array().unwrap().len(), 4);
    // A bad unit triple is refused with a message, not a model.
    let (status, body) = server.post("/api/import?name=box_four_mounts.bdf&units=mm,Mg", &deck);
    assert_eq!(status, 422, "{}", String::from_utf8_lossy(&body));
}

/// A problem of the `[optimise]` section is that section's: the model still solves (the same
/// modes as the CLI prints for the model without it), and `/api/sections` names the key.
#[test]
fn a_study_section_problem_does_not_stop_the_solve() {
    let (server, dir) = started("web-sections");
    let text = format!("{}\n[optimise]\nmax_evaluatons = 10\n", vane_text());
    let page = server.post_json("/api/modes?name=model.toml", text.as_bytes());
    let cli = std::process::Command::new(env!("CARGO_BIN_EXE_isoverify"))
        .args(["modes", "model.toml", "--json"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_exit(&cli, 0);
    let cli: serde_json::Value = serde_json::from_slice(&cli.stdout).unwrap();
    assert_eq!(page["modes"], cli["modes"]);
    let problems = server.post_json("/api/sections?name=model.toml", text.as_bytes());
    assert!(problems["uncertainty"].is_null(), "{problems}");
    let error = problems["optimise"]["error"].as_str().unwrap_or_default();
    assert!(error.contains("max_evaluatons"), "{problems}");
    // A catalogue outside the start directory is the optimisation's refusal, not the model's.
    let outside = format!(
        "{}\n[optimise]\n[[optimise.variable]]\nname = \"m\"\nkind = \"catalogue\"\n\
         isolators = [\"I\"]\ncatalogue = \"/etc/passwd\"\n",
        vane_text()
    );
    let (status, _) = server.post("/api/modes?name=model.toml", outside.as_bytes());
    assert_eq!(status, 200);
    let problems = server.post_json("/api/sections?name=model.toml", outside.as_bytes());
    assert_eq!(
        problems["optimise"]["key"], "optimise.variable.m.catalogue",
        "{problems}"
    );
}

/// Open and import by path read only files inside the start directory.
#[test]
fn paths_stay_inside_the_start_directory() {
    let (server, dir) = started("web-paths");
    let (status, text) = server.get("/api/file?path=model.toml");
    assert_eq!(status, 200);
    assert_eq!(String::from_utf8(text).unwrap(), vane_text());
    for path in ["../model.toml", "/etc/passwd", "missing.toml"] {
        let (status, _) = server.get(&format!("/api/file?path={path}"));
        assert_eq!(status, 422, "{path}");
        let (status, _) = server.post(&format!("/api/import-path?path={path}&units=mm,Mg,s"), b"");
        assert_eq!(status, 422, "{path}");
    }
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("/etc/hostname", dir.join("link.toml")).unwrap();
        let (status, _) = server.get("/api/file?path=link.toml");
        assert_eq!(status, 422, "a link out of the start directory");
    }
    let (status, listing) = server.get("/api/files");
    assert_eq!(status, 200);
    let listing: serde_json::Value = serde_json::from_slice(&listing).unwrap();
    assert_eq!(
        listing["models"],
        serde_json::json!(["model.toml"]),
        "{listing}"
    );
}

/// Save after an edit: the user's comments and layout stay, only the edited value's text
/// changes; saving without an edit gives the opened file back to the byte.
#[test]
fn saving_keeps_the_users_comments() {
    let (server, _dir) = started("web-save");
    let text = vane_text();
    let (status, json) = server.post("/api/document", text.as_bytes());
    assert_eq!(status, 200);
    let mut doc: serde_json::Value = serde_json::from_slice(&json).unwrap();
    let save = |doc: &serde_json::Value| {
        let body = serde_json::json!({ "document": doc, "original": text }).to_string();
        let (status, saved) = server.post("/api/save?name=model.toml", body.as_bytes());
        assert_eq!(status, 200, "{}", String::from_utf8_lossy(&saved));
        String::from_utf8(saved).unwrap()
    };
    assert_eq!(save(&doc), text);
    doc["body"]["mass"] = serde_json::json!(2.0);
    let saved = save(&doc);
    let changed: Vec<(&str, &str)> = text
        .lines()
        .zip(saved.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(text.lines().count(), saved.lines().count(), "{saved}");
    assert_eq!(changed.len(), 1, "{changed:?}");
    assert!(changed[0].1.contains("2.0"), "{changed:?}");
    assert!(saved.starts_with("# Vane (1958)"), "{saved}");
    let again: toml::Table = toml::from_str(&saved).unwrap();
    assert_eq!(again["body"]["mass"].as_float(), Some(2.0));
}
