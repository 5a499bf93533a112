//! Whether an FE random run's frequency lines resolve the model's own analysis grid. Both sides
//! evaluated on lines too coarse for the resonances miss the peaks together and agree, so the
//! native RMS is taken on the model's grid and the FE lines are judged against it.

use super::fe::FeFile;
use crate::model::Excitation;
use crate::nastran::results::Curve;

/// An FE line stands for a model line within this share of its frequency: the solvers print
/// frequencies to 7 significant digits (OP2: float32), and the narrowest half-power band 2ζf a
/// model has (ζ ≥ 0.1 %) is 20 times wider.
pub const LINE_TOLERANCE: f64 = 1e-4;

/// How the FE lines of one file cover the model's grid inside the excitation band.
#[derive(Debug, Clone, PartialEq)]
pub struct LineCoverage {
    pub fe_file: String,
    pub excitation: String,
    /// The model's lines inside the excitation band (the ASD is defined and positive there).
    pub model_lines: usize,
    /// Those with no FE line within [`LINE_TOLERANCE`].
    pub uncovered: usize,
    /// The first and last FE line.
    pub fe_span_hz: [f64; 2],
    /// The widest gap between FE lines over an uncovered model line.
    pub worst: Option<Gap>,
}

/// An uncovered model line between two FE lines, and the model's spacing there.
#[derive(Debug, Clone, PartialEq)]
pub struct Gap {
    pub model_hz: f64,
    pub fe_hz: [f64; 2],
    pub model_spacing_hz: f64,
}

impl LineCoverage {
    /// Share of the model's lines in the band without an FE line, in per cent.
    pub fn uncovered_pct(&self) -> f64 {
        if self.model_lines == 0 {
            0.0
        } else {
            100.0 * self.uncovered as f64 / self.model_lines as f64
        }
    }

    /// What is missing, for the check's subject.
    pub fn describe(&self) -> String {
        let [first, last] = self.fe_span_hz;
        let head = format!(
            "{} of {} model lines in the excitation band have no FE line within {} % \
             (FE lines {first}–{last} Hz)",
            self.uncovered,
            self.model_lines,
            LINE_TOLERANCE * 100.0
        );
        let Some(g) = &self.worst else { return head };
        let [a, b] = g.fe_hz;
        format!(
            "{head}; widest at {} Hz: FE lines {a} and {b} Hz, spacing {:.4} Hz against the \
             model's {:.4} Hz",
            g.model_hz,
            b - a,
            g.model_spacing_hz
        )
    }
}

/// Coverage of the model's lines `band` (ascending, inside the excitation band; `grid` is the
/// whole model grid, for its spacing) by the FE's ascending `fe` lines: a model line is covered
/// when an FE line lies within [`LINE_TOLERANCE`] of it. Extra FE lines are harmless; model
/// lines past the FE's ends are uncovered (the span says so), with no gap.
pub fn coverage(grid: &[f64], band: &[f64], fe: &[f64]) -> (usize, Option<Gap>) {
    let mut uncovered = 0;
    let mut worst: Option<Gap> = None;
    for &f in band {
        let above = fe.partition_point(|&x| x < f);
        let below_hz = above.checked_sub(1).map(|i| fe[i]);
        let above_hz = fe.get(above).copied();
        let near = [below_hz, above_hz]
            .iter()
            .flatten()
            .any(|&x| (x - f).abs() <= LINE_TOLERANCE * f);
        if near {
            continue;
        }
        uncovered += 1;
        let (Some(a), Some(b)) = (below_hz, above_hz) else {
            continue;
        };
        // Wider beyond the printed digits, so that the first of equal gaps is named.
        if worst
            .as_ref()
            .is_none_or(|g| b - a > (g.fe_hz[1] - g.fe_hz[0]) * (1.0 + LINE_TOLERANCE))
        {
            let at = grid.partition_point(|&x| x < f);
            let spacing = [at.checked_sub(1), Some(at + 1)]
                .iter()
                .flatten()
                .filter_map(|&i| grid.get(i))
                .map(|&x| (x - f).abs())
                .fold(f64::INFINITY, f64::min);
            worst = Some(Gap {
                model_hz: f,
                fe_hz: [a, b],
                model_spacing_hz: spacing,
            });
        }
    }
    (uncovered, worst)
}

/// How each distinct set of lines among a file's curves covers the model's grid inside the
/// excitation band (where the ASD is defined and positive).
pub fn file_coverage(
    file: &FeFile,
    excitation_name: &str,
    excitation: &Excitation,
    grid: &[f64],
    curves: &[&Curve],
) -> Vec<LineCoverage> {
    let band: Vec<f64> = grid
        .iter()
        .copied()
        .filter(|&f| excitation.asd.level(f).is_some_and(|s| s > 0.0))
        .collect();
    let mut seen: Vec<Vec<f64>> = Vec::new();
    for c in curves.iter().filter(|c| c.points.len() >= 2) {
        let mut fe: Vec<f64> = c.points.iter().map(|p| p[0]).collect();
        fe.sort_by(f64::total_cmp);
        if !seen.contains(&fe) {
            seen.push(fe);
        }
    }
    seen.iter()
        .map(|fe| {
            let (uncovered, worst) = coverage(grid, &band, fe);
            LineCoverage {
                fe_file: file.path.display().to_string(),
                excitation: excitation_name.to_string(),
                model_lines: band.len(),
                uncovered,
                fe_span_hz: [fe[0], fe[fe.len() - 1]],
                worst,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(start: f64, stop: f64, step: f64) -> Vec<f64> {
        let n = ((stop - start) / step).round() as usize;
        (0..=n).map(|i| start + i as f64 * step).collect()
    }

    #[test]
    fn every_twentieth_hertz_covers_one_line_in_twenty() {
        let model = lines(10.0, 1990.0, 1.0);
        let fe = lines(10.0, 1990.0, 20.0);
        let (uncovered, worst) = coverage(&model, &model, &fe);
        // 1981 lines, 100 of them on the FE's 20 Hz lines.
        assert_eq!(uncovered, 1981 - 100);
        let g = worst.unwrap();
        assert_eq!((g.model_hz, g.fe_hz), (11.0, [10.0, 30.0]));
        assert_eq!(g.model_spacing_hz, 1.0);
    }

    #[test]
    fn printed_digits_and_extra_lines_cover() {
        let model = [5.0, 5.075647557406755, 5.15243962540182];
        // Seven printed digits, and FE lines beyond and between the model's.
        let fe = [1.0, 5.0, 5.075648, 5.1, 5.15244, 3000.0];
        assert_eq!(coverage(&model, &model, &fe), (0, None));
        // An FE run that stops short leaves the model's last line past its end.
        assert_eq!(coverage(&model, &model, &fe[..3]), (1, None));
    }
}
