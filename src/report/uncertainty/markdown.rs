//! The uncertainty report as Markdown: the study, the parameters, the statistics, the
//! exceedance table, the Sobol indices and the plots.

use super::Section;
use crate::uncertainty::Method;
use crate::uncertainty::distribution::Shape;
use crate::uncertainty::distribution::truncation_note;
use std::fmt::Write as _;

/// Four significant digits, as a reviewer reads them.
fn g(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    format!("{v:.4e}")
}

pub fn markdown(s: &Section) -> String {
    let (study, r) = (s.study, s.results);
    let n = r.values.len() / r.outputs.len().max(1);
    let mut md = String::new();
    let _ = writeln!(md, "# Uncertainty: {}\n", s.model.title);
    let method = match study.method {
        Method::MonteCarlo => format!("Monte Carlo: {n} samples"),
        Method::Sobol => format!(
            "Sobol (Saltelli design): N = {} rows, statistics over their {n} A and B samples",
            study.samples
        ),
    };
    let _ = writeln!(
        md,
        "{method}, seed {}, {} model runs. Model `{}` (sha256 `{}`).\n",
        study.seed,
        r.runs,
        s.model.source.path.display(),
        s.model.source.sha256
    );
    let _ = writeln!(md, "Truncation: {}.\n", truncation_note());
    md.push_str("## Parameters\n\n| parameter | distribution | truncated to |\n|---|---|---|\n");
    for v in &study.variables {
        let d = &v.distribution;
        let what = if d.scale { "factor" } else { "shift" };
        let shape = match d.shape {
            Shape::Normal { mean, std } => format!("normal {what}, mean {mean}, std {std}"),
            Shape::Lognormal { mu, sigma } => format!("lognormal {what}, μ {mu:.6}, σ {sigma:.6}"),
            Shape::Uniform { low, high } => format!("uniform {what} on [{low}, {high}]"),
            Shape::Triangular { low, mode, high } => {
                format!("triangular {what} on [{low}, {high}], mode {mode}")
            }
        };
        let truncation = d
            .truncation
            .map(|[a, b]| format!("[{}, {}]", g(a), g(b)))
            .unwrap_or_else(|| "—".into());
        let _ = writeln!(md, "| `{}` | {shape} | {truncation} |", v.parameter);
    }
    md.push_str(
        "\n## Statistics\n\n| output | nominal | mean | std | min | p01 | p05 | p50 | p95 | p99 | max | 95/50 upper | 99/90 upper |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (o, m) in r.outputs.iter().zip(&r.summaries) {
        let wilks = |b: Option<crate::uncertainty::statistics::Bounds>| {
            b.map(|b| g(b.upper)).unwrap_or_else(|| "—".into())
        };
        let _ = writeln!(
            md,
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            o.name,
            g(o.nominal),
            g(m.mean),
            g(m.std),
            g(m.min),
            g(m.p01),
            g(m.p05),
            g(m.p50),
            g(m.p95),
            g(m.p99),
            g(m.max),
            wilks(m.wilks_95_50),
            wilks(m.wilks_99_90)
        );
    }
    if !study.limits.is_empty() {
        md.push_str(
            "\n## Exceedance\n\n| output | limit | samples violating | probability | 95 % interval (Wilson) |\n|---|---|---|---|---|\n",
        );
        for (l, p) in study.limits.iter().zip(&r.limits) {
            let limit = [
                l.below.map(|b| format!("below {b}")),
                l.above.map(|a| format!("above {a}")),
            ]
            .into_iter()
            .flatten()
            .collect::<Vec<_>>()
            .join(", ");
            let _ = writeln!(
                md,
                "| `{}` | {limit} | {} of {n} | {:.5} | {:.5} – {:.5} |",
                l.output, p.count, p.probability, p.ci95[0], p.ci95[1]
            );
        }
    }
    if !r.sensitivity.is_empty() {
        md.push_str(
            "\n## Sobol indices\n\nFirst order (Saltelli 2010) and total (Jansen 1999), 95 % bootstrap intervals.\n\n| output | parameter | first order | interval | total | interval |\n|---|---|---|---|---|---|\n",
        );
        for &o in &s.key_outputs {
            for (v, i) in study.variables.iter().zip(&r.sensitivity[o]) {
                let _ = writeln!(
                    md,
                    "| `{}` | `{}` | {:.4} | {:.4} – {:.4} | {:.4} | {:.4} – {:.4} |",
                    r.outputs[o].name,
                    v.parameter,
                    i.first_order,
                    i.first_order_ci[0],
                    i.first_order_ci[1],
                    i.total,
                    i.total_ci[0],
                    i.total_ci[1]
                );
            }
        }
    }
    md.push_str("\n## Plots\n\n");
    for p in &s.plots {
        let _ = writeln!(md, "![{}]({})\n", p.title, p.file_name);
    }
    md
}
