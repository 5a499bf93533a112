//! `isoverify import DECK -o MODEL.toml --units LENGTH,MASS,TIME [--subcase N] [--json]`

use super::{Outcome, to_json};
use crate::app::import::{Options, Summary, import_into};
use crate::error::Result;
use std::fmt::Write;
use std::path::PathBuf;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Nastran deck (bulk data with executive and case control, or bulk data alone)
    pub deck: PathBuf,
    /// Model file to write (TOML)
    #[arg(short, long, value_name = "MODEL.toml")]
    pub output: PathBuf,
    /// The deck's units as the model names them: LENGTH,MASS,TIME, e.g. mm,Mg,s or in,lbf-s2/in,s
    #[arg(long, value_name = "L,M,T")]
    pub units: String,
    /// The subcase whose selections are used (default: the first)
    #[arg(long, value_name = "N")]
    pub subcase: Option<i64>,
    /// Print JSON instead of text
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &Args) -> Result<Outcome> {
    let options = Options {
        units: Options::parse_units(&args.units)?,
        subcase: args.subcase,
    };
    let imported = import_into(&args.deck, &args.output, &options)?;
    let stdout = if args.json {
        to_json(&imported.summary)
    } else {
        text(&imported.summary, &args.output)
    };
    Ok(Outcome::ok(stdout, Vec::new()))
}

fn text(s: &Summary, output: &std::path::Path) -> String {
    let mut t = String::new();
    let _ = writeln!(t, "imported {} (sha256 {})", s.deck, s.sha256);
    if let Some(sol) = &s.sol {
        let _ = writeln!(
            t,
            "  SOL {sol}{}",
            s.subcase
                .map_or(String::new(), |c| format!(", subcase {c}"))
        );
    }
    let i = &s.inertia;
    let _ = writeln!(
        t,
        "  body: mass {:e}, CG ({}, {}, {})",
        s.mass, s.cg[0], s.cg[1], s.cg[2]
    );
    let _ = writeln!(
        t,
        "  inertia at the CG: Ixx {:e}, Iyy {:e}, Izz {:e}, Ixy {:e}, Ixz {:e}, Iyz {:e}",
        i.xx, i.yy, i.zz, i.xy, i.xz, i.yz
    );
    let _ = writeln!(t, "  isolators ({}):", s.isolators.len());
    for iso in &s.isolators {
        let _ = writeln!(t, "    {iso}");
    }
    let list = |v: &[String]| {
        if v.is_empty() {
            "none".to_string()
        } else {
            v.join(", ")
        }
    };
    let _ = writeln!(t, "  points: {}", list(&s.points));
    let _ = writeln!(t, "  excitations: {}", list(&s.excitations));
    for n in &s.notes {
        let _ = writeln!(t, "  note: {n}");
    }
    let _ = writeln!(t, "wrote {}", output.display());
    t
}
