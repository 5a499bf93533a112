//! Running a solver on a deck: MYSTRAN and MSC/NX Nastran (deck path on the command line,
//! output `<deck>.F06` / `<deck>.f06` beside it) and NASTRAN-95 (deck on stdin, output on stdout, punch at $PUNCHNM,
//! everything else from environment variables, SPEC §6). Both run in the deck's directory with a
//! timeout; a missing executable, a non-zero exit, a timeout or a FATAL message is an
//! [`Error::Solver`] carrying the solver's own words.

use crate::error::{Error, Result};
use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The files a run produced.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutput {
    /// The f06-like printed output.
    pub output: PathBuf,
    /// The punch file, for a solver that writes one.
    pub punch: Option<PathBuf>,
    /// The OP2 (MSC/NX with PARAM,POST,-1), when the run wrote one.
    pub op2: Option<PathBuf>,
}

/// Runs MYSTRAN on `deck`; its output is `<deck stem>.F06` beside the deck.
pub fn run_mystran(exe: &Path, deck: &Path, timeout: Duration) -> Result<RunOutput> {
    run_beside_deck("MYSTRAN", exe, deck, &[], "F06", timeout)
}

/// Runs MSC or NX Nastran — the site's `nastran` command — on `deck` in its directory, in the
/// foreground (`batch=no`) with scratch removed afterwards (`scr=yes`); its output is
/// `<deck stem>.f06` beside the deck, and `<deck stem>.op2` for a deck with PARAM,POST,-1.
pub fn run_msc(exe: &Path, deck: &Path, timeout: Duration) -> Result<RunOutput> {
    let (dir, stem) = deck_parts(deck)?;
    let op2 = dir.join(format!("{stem}.op2"));
    // A stale OP2 from an earlier run must not pass for this run's.
    remove_if_present(&op2)?;
    let mut output = run_beside_deck(
        "MSC/NX Nastran",
        exe,
        deck,
        &["batch=no", "scr=yes"],
        "f06",
        timeout,
    )?;
    output.op2 = op2.is_file().then_some(op2);
    Ok(output)
}

/// Runs `exe DECK ARGS…` in the deck's directory; the solver writes `<stem>.<extension>` there.
fn run_beside_deck(
    solver: &str,
    exe: &Path,
    deck: &Path,
    args: &[&str],
    extension: &str,
    timeout: Duration,
) -> Result<RunOutput> {
    let (dir, stem) = deck_parts(deck)?;
    let exe = absolute_exe(exe, solver)?;
    let output = dir.join(format!("{stem}.{extension}"));
    // A stale output from an earlier run must not pass for this run's.
    remove_if_present(&output)?;
    let log = dir.join(format!("{stem}.console.log"));
    let log_file = File::create(&log).map_err(|e| Error::io(&log, e))?;
    let err_file = log_file.try_clone().map_err(|e| Error::io(&log, e))?;
    let file_name = deck.file_name().map(PathBuf::from).unwrap_or_default();
    let child = Command::new(&exe)
        .arg(&file_name)
        .args(args)
        .current_dir(&dir)
        .stdin(Stdio::null())
        .stdout(log_file)
        .stderr(err_file)
        .spawn()
        .map_err(|e| Error::Solver(format!("cannot start {solver} at {}: {e}", exe.display())))?;
    let status = wait_with_timeout(child, timeout, solver)?;
    let text = std::fs::read_to_string(&output).map_err(|e| {
        Error::Solver(format!(
            "{solver} wrote no {} ({e}); its console said: {}",
            output.display(),
            tail(&std::fs::read_to_string(&log).unwrap_or_default())
        ))
    })?;
    check_messages(solver, &output, &text)?;
    if !status.success() {
        return Err(Error::Solver(format!(
            "{solver} exited with {status}; see {}",
            output.display()
        )));
    }
    Ok(RunOutput {
        output,
        punch: None,
        op2: None,
    })
}

/// Runs NASTRAN-95 (`exe` = the `nastrn` binary) on `deck`. `rf_dir` is the rigid-format
/// directory, by default `../rf` beside the executable. Output goes to `<deck stem>.out`, the
/// punch to `<deck stem>.pch`; scratch files to `<deck stem>.scratch/`, removed after the run.
pub fn run_nastran95(
    exe: &Path,
    rf_dir: Option<&Path>,
    deck: &Path,
    timeout: Duration,
) -> Result<RunOutput> {
    let (dir, stem) = deck_parts(deck)?;
    let exe = absolute_exe(exe, "NASTRAN-95")?;
    let rf = match rf_dir {
        Some(r) => r.to_path_buf(),
        None => exe
            .parent()
            .and_then(Path::parent)
            .map(|p| p.join("rf"))
            .unwrap_or_else(|| PathBuf::from("rf")),
    };
    // Absolute for the same reason as the deck's directory (see deck_parts).
    let rf = rf.canonicalize().unwrap_or(rf);
    if !rf.is_dir() {
        return Err(Error::Solver(format!(
            "NASTRAN-95 rigid formats not found at {}",
            rf.display()
        )));
    }
    let output = dir.join(format!("{stem}.out"));
    let punch = dir.join(format!("{stem}.pch"));
    let scratch = dir.join(format!("{stem}.scratch"));
    remove_if_present(&output)?;
    remove_if_present(&punch)?;
    std::fs::create_dir_all(&scratch).map_err(|e| Error::io(&scratch, e))?;
    let input = File::open(deck).map_err(|e| Error::io(deck, e))?;
    let out_file = File::create(&output).map_err(|e| Error::io(&output, e))?;
    let err_file = out_file.try_clone().map_err(|e| Error::io(&output, e))?;
    let s = |name: &str| scratch.join(name).display().to_string();
    let mut command = Command::new(&exe);
    command
        .current_dir(&scratch)
        .stdin(input)
        .stdout(out_file)
        .stderr(err_file)
        .env("RFDIR", &rf)
        .env("DBMEM", "12000000")
        .env("OCMEM", "2000000")
        .env("DIRCTY", &scratch)
        .env("LOGNM", s("run.log"))
        .env("NPTPNM", s("run.nptp"))
        .env("DICTNM", s("run.dic"))
        .env("PLTNM", s("plot.dat"))
        .env("PUNCHNM", &punch)
        .env("OPTPNM", "none");
    for i in 1..=10 {
        command.env(format!("SOF{i}"), "none");
    }
    for i in 11..=23 {
        command.env(format!("FTN{i}"), s(&format!("ftn{i}")));
    }
    let child = command
        .spawn()
        .map_err(|e| Error::Solver(format!("cannot start NASTRAN-95 at {}: {e}", exe.display())))?;
    let status = wait_with_timeout(child, timeout, "NASTRAN-95");
    let _ = std::fs::remove_dir_all(&scratch);
    let status = status?;
    let text = read_lossy(&output)?;
    check_messages("NASTRAN-95", &output, &text)?;
    if !status.success() {
        return Err(Error::Solver(format!(
            "NASTRAN-95 exited with {status}; the end of its output: {}",
            tail(&text)
        )));
    }
    if !text.contains("END OF JOB") {
        return Err(Error::Solver(format!(
            "NASTRAN-95 stopped before END OF JOB; the end of its output: {}",
            tail(&text)
        )));
    }
    Ok(RunOutput {
        output,
        punch: punch.is_file().then_some(punch),
        op2: None,
    })
}

fn deck_parts(deck: &Path) -> Result<(PathBuf, String)> {
    let stem = deck
        .file_stem()
        .and_then(|s| s.to_str())
        .ok_or_else(|| Error::Solver(format!("{}: not a deck file name", deck.display())))?;
    let dir = match deck.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    // Absolute, because NASTRAN-95 runs in its scratch directory and reads every path it is
    // given in the environment from there.
    let dir = dir.canonicalize().map_err(|e| Error::io(&dir, e))?;
    Ok((dir, stem.to_string()))
}

/// The executable as an absolute path: the solver runs in another directory, where a relative
/// path would name something else. A bare name (`nastran`) is looked up on PATH.
pub fn find_executable(exe: &Path) -> std::io::Result<PathBuf> {
    let on_path = || {
        let paths = std::env::var_os("PATH")?;
        std::env::split_paths(&paths)
            .map(|d| d.join(exe))
            .find(|p| p.is_file())
    };
    let found = if exe.components().count() == 1 && !exe.exists() {
        on_path()
    } else {
        Some(exe.to_path_buf())
    };
    found
        .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "not found on PATH"))
        .and_then(|p| p.canonicalize())
}

fn absolute_exe(exe: &Path, solver: &str) -> Result<PathBuf> {
    find_executable(exe)
        .map_err(|e| Error::Solver(format!("cannot start {solver} at {}: {e}", exe.display())))
}

fn remove_if_present(path: &Path) -> Result<()> {
    match std::fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(Error::io(path, e)),
        _ => Ok(()),
    }
}

fn read_lossy(path: &Path) -> Result<String> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// Waits for `child`, killing it once `timeout` has passed.
fn wait_with_timeout(
    mut child: Child,
    timeout: Duration,
    solver: &str,
) -> Result<std::process::ExitStatus> {
    let start = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Ok(status),
            Ok(None) if start.elapsed() >= timeout => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(Error::Solver(format!(
                    "{solver} did not finish within {} s and was stopped",
                    timeout.as_secs_f64()
                )));
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => return Err(Error::Solver(format!("waiting for {solver}: {e}"))),
        }
    }
}

/// A FATAL message (or MYSTRAN's `*ERROR`) in the output, with the lines that explain it.
fn check_messages(solver: &str, path: &Path, text: &str) -> Result<()> {
    let lines: Vec<&str> = text.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.contains("FATAL") || l.trim_start().starts_with("*ERROR"));
    match at {
        None => Ok(()),
        Some(i) => {
            let message: Vec<&str> = lines[i..(i + 4).min(lines.len())]
                .iter()
                .map(|l| l.trim())
                .filter(|l| !l.is_empty())
                .collect();
            Err(Error::Solver(format!(
                "{solver} ({}): {}",
                path.display(),
                message.join(" / ")
            )))
        }
    }
}

/// The last few non-blank lines of a text, joined, for a message.
fn tail(text: &str) -> String {
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    lines[lines.len().saturating_sub(5)..].join(" / ")
}
