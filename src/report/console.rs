//! Plain-text tables for the terminal, laid out like the paper's tables.

use crate::model::Model;
use crate::solve::Modes;
use crate::solve::modal::DOF_NAMES;
use std::fmt::Write;

/// Natural frequencies (paper Table 6), mass-normalised constituents (Table 7), effective mass and
/// kinetic-energy decoupling, and the 1 g static deflection.
pub fn modes_table(model: &Model, modes: &Modes) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", model.title);
    let _ = writeln!(s, "Natural frequencies");
    let _ = writeln!(
        s,
        "{:>5} {:>14} {:>16} {:>14}",
        "mode", "frequency [Hz]", "eigenvalue", "omega [rad/s]"
    );
    for m in &modes.modes {
        let repeated = if m.repeated_with.is_empty() {
            String::new()
        } else {
            format!("  repeated root with {:?}", m.repeated_with)
        };
        let _ = writeln!(
            s,
            "{:>5} {:>14.5} {:>16.8e} {:>14.6}{}",
            m.number, m.frequency_hz, m.eigenvalue, m.angular_frequency, repeated
        );
    }
    let _ = writeln!(
        s,
        "\nMass-normalised eigenvectors at the CG (x y z [1/sqrt(mass)], rx ry rz [1/sqrt(inertia)])"
    );
    let _ = write!(s, "{:>5} {:>14}", "mode", "frequency [Hz]");
    for d in DOF_NAMES {
        let _ = write!(s, " {d:>13}");
    }
    let _ = writeln!(s);
    for m in &modes.modes {
        let _ = write!(s, "{:>5} {:>14.5}", m.number, m.frequency_hz);
        for c in m.shape {
            let _ = write!(s, " {:>13.6e}", clean(c));
        }
        let _ = writeln!(s);
    }
    for (title, pick) in [
        (
            "Modal effective mass fraction",
            (|m: &crate::solve::Mode| m.effective_mass_fraction)
                as fn(&crate::solve::Mode) -> [f64; 6],
        ),
        ("Kinetic energy fraction", |m| m.kinetic_energy_fraction),
    ] {
        let _ = writeln!(s, "\n{title}");
        let _ = write!(s, "{:>5} {:>14}", "mode", "frequency [Hz]");
        for d in DOF_NAMES {
            let _ = write!(s, " {d:>8}");
        }
        let _ = writeln!(s);
        for m in &modes.modes {
            let _ = write!(s, "{:>5} {:>14.5}", m.number, m.frequency_hz);
            for c in pick(m) {
                let _ = write!(s, " {:>8.4}", clean(c));
            }
            let _ = writeln!(s);
        }
    }
    if let Some(d) = &modes.static_deflection_1g {
        let u = &model.units;
        let _ = writeln!(
            s,
            "\nStatic CG deflection under 1 g (translations [{}], rotations [rad])",
            u.length_symbol()
        );
        for (axis, row) in ["x", "y", "z"].iter().zip(d) {
            let _ = write!(s, "  1 g along {axis}:");
            for c in row {
                let _ = write!(s, " {:>13.6e}", clean(*c));
            }
            let _ = writeln!(s);
        }
    }
    s
}

/// Round-off below 1e-12 of the vector's scale prints as 0 rather than as noise like -3.1e-17.
fn clean(v: f64) -> f64 {
    if v.abs() < 1e-13 { 0.0 } else { v }
}
