//! Plain-text tables for the terminal, laid out like the paper's tables.

use super::number::figures;
use super::tables::{failing_lines, limit_text, verdict_line, worst_per_kind};
use crate::compare::Comparison;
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

/// The random response per excitation: RMS by the grid rule and converged, 3σ, N0 and the
/// expected peak for every output, then Miles' estimate as a sanity line.
pub fn random_table(model: &Model, solution: &crate::solve::RandomSolution) -> String {
    let mut s = String::new();
    let grid = &solution.frequencies_hz;
    let rule = match solution.rms_rule {
        crate::model::RmsRule::Trapezoid => "the trapezoid rule",
        crate::model::RmsRule::Loglog => "log-log integration",
    };
    let _ = writeln!(s, "{}", model.title);
    if let (Some(first), Some(last)) = (grid.first(), grid.last()) {
        let _ = writeln!(
            s,
            "Random response: RMS by {rule} over {} analysis frequencies, {first} to {last} Hz; \
             rms_exact is the PSD integrated to convergence over the same band",
            grid.len()
        );
    }
    for excitation in &model.excitations {
        let d = excitation.direction;
        let _ = writeln!(
            s,
            "\nExcitation {}: base acceleration along ({:.6}, {:.6}, {:.6})",
            excitation.name, d.x, d.y, d.z
        );
        let _ = writeln!(
            s,
            "{:<16} {:<13} {:<4} {:>13} {:>13} {:>13} {:>11} {:>13}  units",
            "point", "quantity", "comp", "rms", "rms_exact", "3 sigma", "N0 [Hz]", "peak"
        );
        for r in solution
            .responses
            .iter()
            .filter(|r| r.excitation == excitation.name)
        {
            let peak = r
                .expected_peak
                .map_or("-".to_string(), |p| format!("{p:.6e}"));
            let _ = writeln!(
                s,
                "{:<16} {:<13} {:<4} {:>13.6e} {:>13.6e} {:>13.6e} {:>11.4} {:>13}  {}",
                r.point,
                r.quantity.name(),
                r.component,
                r.rms,
                r.rms_exact,
                r.three_sigma,
                r.n0_hz,
                peak,
                r.units
            );
        }
        for m in solution
            .miles
            .iter()
            .filter(|m| m.excitation == excitation.name)
        {
            let _ = writeln!(
                s,
                "Miles' estimate: mode {} at {:.4} Hz, Q = {:.3}, S_a = {:.6} g^2/Hz: {:.5} g rms ({:.6e} {})",
                m.mode,
                m.frequency_hz,
                m.q,
                m.asd_g2_per_hz,
                m.grms,
                m.grms * model.units.gravity,
                model.units.acceleration_symbol()
            );
        }
    }
    s
}

/// What a CI log needs from a comparison: the verdict, the worst value of each check kind
/// against its limit, and every failing check. `check --full` prints the tables instead.
pub fn comparison_summary(model: &Model, c: &Comparison) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{}", model.title);
    let _ = writeln!(s, "tolerances: {}", c.tolerances.name);
    let _ = writeln!(s, "{}\n", verdict_line(c));
    let _ = writeln!(
        s,
        "{:<20} {:>6} {:>6} {:>14} {:>12} {:<4}  worst",
        "check", "count", "failed", "worst value", "limit", "unit"
    );
    for k in worst_per_kind(c) {
        let _ = writeln!(
            s,
            "{:<20} {:>6} {:>6} {:>14} {:>12} {:<4}  {}",
            k.kind,
            k.checks,
            k.failed,
            figures(k.worst.value, 6),
            limit_text(k.worst),
            k.worst.unit,
            k.worst.subject
        );
    }
    let failing = failing_lines(c, "  FAIL ", "");
    if !failing.is_empty() {
        let _ = writeln!(s, "\nFailing checks:\n{}", failing.join("\n"));
    }
    let _ = writeln!(s, "\n(--full prints every table)");
    s
}

/// One `wrote FILE` line per file a command wrote, after its tables.
pub fn wrote_lines(written: &[std::path::PathBuf]) -> String {
    written
        .iter()
        .map(|p| format!("wrote {}\n", p.display()))
        .collect()
}
