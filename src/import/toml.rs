//! The model file of an imported deck, written as TOML text section by section with the deck's
//! numbering at the end. Numbers are written with Rust's shortest round-trip digits, so reading
//! the file back gives the very doubles the import computed.

use super::Assembled;
use crate::model::Isolator;
use crate::model::file::{isolator, number, string, vector};
use nalgebra::Matrix3;
use std::fmt::Write;

fn axes_rows(a: &Matrix3<f64>) -> String {
    let rows: Vec<String> = (0..3).map(|k| vector(&a.column(k).into_owned())).collect();
    format!("[{}]", rows.join(", "))
}

/// `modal_ratio`: the damping of the model as ζ, one value or one per mode.
pub fn write(a: &Assembled, modal_ratio: Option<&[f64]>) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Imported by isoverify {} from {} (sha256 {}).",
        env!("CARGO_PKG_VERSION"),
        a.deck_name,
        a.sha256
    );
    for note in &a.notes {
        let _ = writeln!(s, "# note: {}", note.replace('\n', " "));
    }
    let _ = writeln!(s, "title = {}", string(&a.title));
    if !a.frequencies.is_empty() {
        let _ = writeln!(s, "frequencies = [\n  {},\n]", a.frequencies.join(",\n  "));
    }
    s.push('\n');
    let _ = writeln!(
        s,
        "[units]\nlength = {}\nmass = {}\ntime = {}\n",
        string(&a.units[0]),
        string(&a.units[1]),
        string(&a.units[2])
    );
    let i = &a.inertia;
    let _ = writeln!(
        s,
        "[body]\nmass = {}\ncg = {}\ninertia = {{ xx = {}, yy = {}, zz = {}, xy = {}, xz = {}, yz = {} }}\n",
        number(a.mass),
        vector(&a.cg),
        number(i.xx),
        number(i.yy),
        number(i.zz),
        number(i.xy),
        number(i.xz),
        number(i.yz)
    );
    if modal_ratio.is_some() || a.structural.is_some() {
        s.push_str("[damping]\n");
        match modal_ratio {
            Some([z]) => {
                let _ = writeln!(s, "modal_ratio = {}", number(*z));
            }
            Some(z) => {
                let list: Vec<String> = z.iter().map(|v| number(*v)).collect();
                let _ = writeln!(s, "modal_ratio = [{}]", list.join(", "));
            }
            None => {}
        }
        if let Some(g) = a.structural {
            let _ = writeln!(s, "structural = {}", number(g));
        }
        s.push('\n');
    }
    for iso in &a.isolators {
        let d = &iso.deck;
        s.push_str(&isolator(&Isolator {
            name: iso.name.clone(),
            position: d.position,
            axes: d.axes,
            stiffness: d.stiffness,
            rotational: d.rotational,
            damping: d.damping,
            rated_load: None,
            allowed_deflection: None,
        }));
    }
    for p in &a.points {
        let _ = writeln!(
            s,
            "[[point]]\nname = {}\nposition = {}\n",
            string(&p.name),
            vector(&p.position)
        );
    }
    if a.rms_loglog {
        s.push_str("[random]\nrms_rule = \"loglog\"\n\n");
    }
    for e in &a.excitations {
        let points: Vec<String> = e
            .points
            .iter()
            .map(|(f, y)| format!("[{}, {}]", number(*f), number(*y)))
            .collect();
        let _ = writeln!(
            s,
            "[[excitation]]\nname = {}\ndirection = {}\nasd = {{ unit = \"accel2/Hz\", points = [{}]{} }}\n",
            string(&e.name),
            vector(&e.direction),
            points.join(", "),
            if e.hold {
                ", extrapolate = \"hold\""
            } else {
                ""
            }
        );
    }
    s.push_str(
        "# The deck's own numbering: compare and report pair its FE output with the model.\n",
    );
    let _ = writeln!(
        s,
        "[numbering]\ndeck = {}\nsha256 = {}",
        string(&a.deck_name),
        string(&a.sha256)
    );
    if a.wtmass != 1.0 {
        let _ = writeln!(s, "wtmass = {}", number(a.wtmass));
    }
    if let Some(g) = a.grdpnt {
        let _ = writeln!(s, "grdpnt = {g}");
    }
    if !a.solution_deviations.is_empty() {
        let list: Vec<String> = a.solution_deviations.iter().map(|d| string(d)).collect();
        let _ = writeln!(s, "solution_deviations = [{}]", list.join(", "));
    }
    s.push('\n');
    numbering_extras(&mut s, a);
    for g in &a.grids {
        let _ = write!(
            s,
            "[[numbering.grid]]\nid = {}\nposition = {}\n",
            g.id,
            vector(&g.position)
        );
        if g.axes != Matrix3::identity() {
            let _ = writeln!(s, "axes = {}", axes_rows(&g.axes));
        }
        s.push('\n');
    }
    for iso in &a.isolators {
        let elements: Vec<String> = iso.deck.elements.iter().map(|e| string(e)).collect();
        let _ = write!(
            s,
            "[[numbering.isolator]]\nname = {}\nbody_grid = {}\n",
            string(&iso.name),
            iso.deck.body_grid
        );
        if let Some(g) = iso.deck.ground_grid {
            let _ = writeln!(s, "ground_grid = {g}");
        }
        let _ = writeln!(s, "elements = [{}]\n", elements.join(", "));
    }
    for p in &a.points {
        let _ = writeln!(
            s,
            "[[numbering.point]]\nname = {}\ngrid = {}\n",
            string(&p.name),
            p.grid
        );
    }
    s.trim_end().to_string() + "\n"
}

/// The GPWG prints and what the run was asked for, where the deck has them.
fn numbering_extras(s: &mut String, a: &Assembled) {
    if let Some(r) = &a.requested {
        s.push_str("[numbering.requested]\n");
        if let Some(n) = r.modes {
            let _ = writeln!(s, "modes = {n}");
        }
        if let Some([lo, hi]) = r.range_hz {
            let hi = if hi.is_finite() {
                number(hi)
            } else {
                "inf".into()
            };
            let _ = writeln!(s, "range = [{}, {hi}]", number(lo));
        }
        let outputs: Vec<String> = r.outputs.iter().map(|o| string(o)).collect();
        let _ = writeln!(s, "outputs = [{}]\n", outputs.join(", "));
    }
    for g in &a.gpwg {
        let i = &g.inertia;
        let deviations: Vec<String> = g.deviations.iter().map(|d| string(d)).collect();
        let _ = writeln!(
            s,
            "[[numbering.gpwg]]\nsolver = {}\nmass = {}\ncg = {}\ninertia = {{ xx = {}, yy = {}, zz = {}, xy = {}, xz = {}, yz = {} }}\ndeviations = [{}]\n",
            string(g.solver.name()),
            number(g.mass),
            vector(&g.cg),
            number(i.xx),
            number(i.yy),
            number(i.zz),
            number(i.xy),
            number(i.xz),
            number(i.yz),
            deviations.join(", ")
        );
    }
}
