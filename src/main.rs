//! `isoverify`: the command line over the library. Argument parsing only; each command's
//! arguments and work live in `isoverify::cli::<command>`, `serve` in `isoverify::web`.

use clap::{Parser, Subcommand};
use isoverify::cli::{self, EXIT_ERROR, Outcome};
use std::io::Write;
use std::process::ExitCode;

/// `isoverify serve`, with the `web` feature (the default).
#[cfg(feature = "web")]
mod serve {
    use isoverify::cli::Outcome;
    use isoverify::error::{Error, Result};
    use std::net::IpAddr;

    /// `isoverify serve [--port N] [--bind ADDR] [--open]`: the GUI as a local web application. The
    /// first line on stdout is the URL to open, with this launch's token.
    #[derive(Debug, clap::Args)]
    pub struct Args {
        /// Port to listen on (0: any free port)
        #[arg(long, default_value_t = 0)]
        pub port: u16,
        /// Address to bind; anything but loopback exposes the GUI to the network (token still needed)
        #[arg(long, default_value = "127.0.0.1")]
        pub bind: IpAddr,
        /// Open the page in the default browser
        #[arg(long)]
        pub open: bool,
    }

    /// The GUI serves the directory it is started in.
    pub fn run(args: &Args) -> Result<Outcome> {
        let root = std::env::current_dir().map_err(|e| Error::io(".", e))?;
        isoverify::web::serve(isoverify::web::Options {
            bind: args.bind,
            port: args.port,
            open: args.open,
            root,
        })?;
        Ok(Outcome::default())
    }
}

#[derive(Parser)]
#[command(
    name = "isoverify",
    version,
    about = "Cross-verify the vibration analysis of isolated avionics against Nastran"
)]
struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Natural frequencies and mass-normalised mode shapes of the model
    Modes(cli::modes::Args),
    /// Random response (PSD, RMS) to the model's base excitations
    Random(cli::random::Args),
    /// Write Nastran input decks of the model
    Deck(cli::deck::Args),
    /// Read a solver's f06, punch or OP2 output, or measured UFF 58 data
    Parse(cli::parse::Args),
    /// Compare FE results with the native solution against tolerances
    Compare(cli::compare::Args),
    /// Write the verification report (plots, HTML, Markdown)
    Report(cli::report::Args),
    /// Write decks, run a solver, compare and report
    Verify(cli::verify::Args),
    /// Re-solve a stored case natively and compare with its stored FE results
    Check(cli::check::Args),
    /// Read an existing Nastran deck of a rigid body on isolators into a model file
    Import(cli::import::Args),
    /// Correlate measured shaker data (UFF 58/58b, CSV) with the analysis
    Correlate(cli::correlate::Args),
    /// Monte Carlo and Sobol sensitivity over the model's [uncertainty] tolerances
    Uncertainty(cli::uncertainty::Args),
    /// Shock pulses, SRS and sustained crash loads with the isolators' margins (exit 1 when a margin is negative, 2 on bad input)
    Shock(cli::shock::Args),
    /// Optimise the isolators' stiffness, tilt, position or catalogue part against the model's goals
    Optimise(cli::optimise::Args),
    /// The tool's own qualification kit: requirements, verification cases, configuration index
    Qualify(cli::qualify::Args),
    /// The GUI: a local web application over the same model and library
    #[cfg(feature = "web")]
    Serve(serve::Args),
}

fn main() -> ExitCode {
    let args = Args::parse();
    let result = match &args.command {
        Command::Modes(a) => cli::modes::run(a),
        Command::Random(a) => cli::random::run(a),
        Command::Deck(a) => cli::deck::run(a),
        Command::Parse(a) => cli::parse::run(a),
        Command::Compare(a) => cli::compare::run(a),
        Command::Report(a) => cli::report::run(a),
        Command::Verify(a) => cli::verify::run(a),
        Command::Check(a) => cli::check::run(a),
        Command::Import(a) => cli::import::run(a),
        Command::Correlate(a) => cli::correlate::run(a),
        Command::Shock(a) => cli::shock::run(a),
        Command::Optimise(a) => cli::optimise::run(a),
        Command::Qualify(a) => cli::qualify::run(a),
        #[cfg(feature = "web")]
        Command::Serve(a) => serve::run(a),
        Command::Uncertainty(a) => cli::uncertainty::run(a),
    };
    match result {
        Ok(outcome) => finish(outcome),
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(EXIT_ERROR)
        }
    }
}

fn finish(outcome: Outcome) -> ExitCode {
    for w in &outcome.warnings {
        eprintln!("warning: {w}");
    }
    let mut out = std::io::stdout().lock();
    // A closed pipe (`| head`) is not an error worth a panic.
    let _ = out.write_all(outcome.stdout.as_bytes());
    if let Some(stream) = outcome.stream {
        // Buffered: stdout flushes at every newline otherwise.
        let mut buffered = std::io::BufWriter::with_capacity(1 << 20, &mut out);
        let _ = (stream.0)(&mut buffered);
        let _ = buffered.flush();
    }
    let _ = out.flush();
    ExitCode::from(outcome.exit)
}
