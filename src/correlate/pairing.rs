//! Mode pairing from measured FRFs: the test's mode shapes by quadrature picking, each paired
//! with the analysis mode of highest MAC over the measured (point, component) set.
//!
//! Quadrature picking: near a resonance r the FRF of channel c is dominated by one term,
//! H_c(ω) ≈ ψ_c·A_r·ω²/(ω_r² − ω² + 2iζ_r ω_r ω), which at ω = ω_r is purely imaginary,
//! −ψ_c·A_r/(2iζ_r)·…, so Im H_c(ω_r) across the channels is the shape ψ up to one scale. For a
//! base-drive transmissibility the rigid motion adds a real 1 (the table's own acceleration), and
//! Im leaves it out. This holds while damping is light and modes are separated, so that the
//! other modes add little to Im H at ω_r. It breaks for close modes: when two peaks lie closer
//! than their half-power bandwidths, both modes contribute at each peak and the picked shape is
//! a mix — the pairing flags such a pair instead of trusting it.

use super::plan::{Channel, Kind, LoadedPlan};
use super::{ControlSummary, Tolerances, bands::peak, output_of};
use crate::compare::Check;
use crate::solve::{Modes, Output};
use crate::testdata::Values;
use serde::Serialize;

/// A local maximum of the summed |H| counts as a resonance when it stands this many dB above
/// the lower of the two valleys around it (its prominence): scatter of an averaged FRF stays well
/// below it, while two modes whose half-power bands overlap still leave a dip of a dB or more.
pub const PEAK_PROMINENCE_DB: f64 = 1.0;

/// An analysis mode whose amplitude on every measured DOF is below this fraction of the
/// largest modal amplitude there (over all modes) cannot be seen by the measured set.
pub const UNOBSERVABLE_FRACTION: f64 = 1e-6;

/// One test mode and the analysis mode it pairs with.
#[derive(Debug, Clone, Serialize)]
pub struct PairedMode {
    pub excitation: String,
    /// 1-based, in order of frequency.
    pub test_mode: usize,
    pub test_hz: f64,
    /// Between the half-power (−3 dB) points of the summed |H| around the peak.
    pub half_power_bandwidth_hz: f64,
    /// 1-based native mode.
    pub analysis_mode: usize,
    pub analysis_hz: f64,
    pub frequency_difference_percent: f64,
    pub mac: f64,
    /// A neighbouring peak lies closer than the two half-power bandwidths: the picked shape
    /// mixes both modes.
    pub close_modes: bool,
    /// `pairing-mac`, then `pairing-frequency`.
    pub checks: Vec<Check>,
}

/// The pairing of one excitation's complex FRF channels.
#[derive(Debug, Clone, Serialize)]
pub struct ModePairing {
    pub excitation: String,
    /// The measured DOF, "point component", in the order of the shape vectors.
    pub dofs: Vec<String>,
    /// Rows: test shapes (order of `pairs`); columns: `analysis_modes_in_matrix`.
    pub mac_matrix: Vec<Vec<f64>>,
    pub analysis_modes_in_matrix: Vec<usize>,
    /// Native modes the measured set cannot see; not paired.
    pub unobservable_modes: Vec<usize>,
    /// Pairs of test peaks closer than their half-power bandwidths, in Hz.
    pub close_peaks: Vec<[f64; 2]>,
    pub pairs: Vec<PairedMode>,
}

/// MAC of two real shapes over the same DOF: (aᵀb)²/(aᵀa·bᵀb).
pub fn mac(a: &[f64], b: &[f64]) -> f64 {
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let den = dot(a, a) * dot(b, b);
    if den > 0.0 {
        dot(a, b).powi(2) / den
    } else {
        0.0
    }
}

/// One complex FRF channel on the control's span.
struct Measured<'a> {
    output: &'a Output,
    frequencies: Vec<f64>,
    values: Vec<[f64; 2]>,
}

/// Every excitation with complex FRF or transmissibility channels at two or more DOF, paired;
/// and notes on what could not be paired.
pub fn pair_modes(
    modes: &Modes,
    plan: &LoadedPlan,
    controls: &[ControlSummary],
    all: &[Output],
    t: &Tolerances,
) -> (Vec<ModePairing>, Vec<String>) {
    let mut sets = Vec::new();
    let mut notes = Vec::new();
    for control in controls {
        let mut measured: Vec<Measured> = Vec::new();
        let mut magnitude_only = 0;
        for (i, ch) in plan.plan.channel.iter().enumerate() {
            if ch.excitation != control.excitation || ch.kind == Kind::Psd {
                continue;
            }
            let Ok(curve) = plan.curve(&ch.select, &format!("channel[{}]", i + 1)) else {
                continue;
            };
            let Values::Complex(values) = &curve.values else {
                magnitude_only += 1;
                continue;
            };
            let Some(output) = output_of(all, ch) else {
                continue;
            };
            if measured.iter().any(|m| same_dof(m.output, ch)) {
                continue;
            }
            let (frequencies, values) = curve
                .abscissa
                .iter()
                .zip(values)
                .filter(|(f, _)| **f >= control.start_hz && **f <= control.stop_hz)
                .map(|(f, v)| (*f, *v))
                .unzip();
            measured.push(Measured {
                output,
                frequencies,
                values,
            });
        }
        if let Some(first) = measured.first().map(|m| m.frequencies.clone()) {
            let before = measured.len();
            measured.retain(|m| m.frequencies == first);
            if measured.len() < before {
                notes.push(format!(
                    "{}: {} FRF channel(s) on other frequency lines than the first are left out of the mode pairing",
                    control.excitation,
                    before - measured.len()
                ));
            }
        }
        if measured.len() < 2 {
            if magnitude_only > 0 || !measured.is_empty() {
                notes.push(format!(
                    "{}: mode pairing needs complex FRF or transmissibility channels at two or more DOF; {} complex, {} magnitude-only",
                    control.excitation,
                    measured.len(),
                    magnitude_only
                ));
            }
            continue;
        }
        sets.push(pair(modes, &control.excitation, &measured, t));
    }
    if sets.is_empty() && notes.is_empty() {
        notes.push(
            "no complex FRF or transmissibility channels: no mode pairing (test shapes need the phase of FRFs at two or more DOF)"
                .into(),
        );
    }
    (sets, notes)
}

fn same_dof(o: &Output, ch: &Channel) -> bool {
    o.point == ch.point && o.component == ch.component
}

/// Peaks of Σ|H| with their refined frequency, the line they sit on, and half-power bandwidth.
struct Peak {
    line: usize,
    hz: f64,
    bandwidth: f64,
}

/// The resonances of a curve `sum` on `f`: local maxima of at least [`PEAK_PROMINENCE_DB`] prominence,
/// each refined by correlate's own parabola through its three lines.
fn resonances(f: &[f64], sum: &[f64]) -> Vec<Peak> {
    let n = sum.len();
    let prominence = 10f64.powf(PEAK_PROMINENCE_DB / 20.0);
    let mut out = Vec::new();
    for i in 1..n.saturating_sub(1) {
        if !(sum[i] > sum[i - 1] && sum[i] >= sum[i + 1]) {
            continue;
        }
        // The valley on each side: the lowest level before the curve rises above this peak.
        let valley = |range: &mut dyn Iterator<Item = usize>| {
            let mut low = sum[i];
            for j in range {
                if sum[j] > sum[i] {
                    break;
                }
                low = low.min(sum[j]);
            }
            low
        };
        let base = valley(&mut (0..i).rev()).max(valley(&mut (i + 1..n)));
        if sum[i] < prominence * base {
            continue;
        }
        let Some((hz, level)) = peak(&f[i - 1..=i + 1], &sum[i - 1..=i + 1]) else {
            continue;
        };
        let half = level / std::f64::consts::SQRT_2;
        // Walk out to the half-power level, interpolating the crossing between lines.
        let edge = |range: &mut dyn Iterator<Item = usize>, towards: isize| {
            let mut last = i;
            for j in range {
                if sum[j] < half {
                    let inner = (j as isize - towards) as usize;
                    let s = (sum[inner] - half) / (sum[inner] - sum[j]);
                    return f[inner] + s * (f[j] - f[inner]);
                }
                last = j;
            }
            f[last]
        };
        let lo = edge(&mut (0..i).rev(), -1);
        let hi = edge(&mut (i + 1..n), 1);
        out.push(Peak {
            line: i,
            hz,
            bandwidth: hi - lo,
        });
    }
    out
}

fn pair(modes: &Modes, excitation: &str, measured: &[Measured], t: &Tolerances) -> ModePairing {
    let f = &measured[0].frequencies;
    let sum: Vec<f64> = (0..f.len())
        .map(|i| {
            measured
                .iter()
                .map(|m| m.values[i][0].hypot(m.values[i][1]))
                .sum()
        })
        .collect();
    // Two modes closer than their half-power bandwidths leave no dip in Σ|H| (two equal
    // resonances 0.9 bandwidths apart differ from one by 0.01 dB), but channels that see one
    // mode more than the other still peak apart: a single channel's peak inside the half-power
    // band of a peak of the sum, yet more than a quarter bandwidth from every peak found, is a
    // resonance of its own. (Away from the sum's peaks a single channel's broad maxima between
    // antiresonances are no resonances.)
    let summed = resonances(f, &sum);
    let mut peaks = Vec::new();
    for m in measured {
        let magnitude: Vec<f64> = m.values.iter().map(|v| v[0].hypot(v[1])).collect();
        for p in resonances(f, &magnitude) {
            let inside = summed.iter().any(|q| (q.hz - p.hz).abs() < q.bandwidth);
            let apart = |q: &Peak| (q.hz - p.hz).abs() > 0.25 * q.bandwidth.max(p.bandwidth);
            if inside && summed.iter().chain(&peaks).all(apart) {
                peaks.push(p);
            }
        }
    }
    peaks.extend(summed);
    peaks.sort_by(|a, b| a.hz.total_cmp(&b.hz));
    // The analysis shape on the measured DOF: the same rigid-body row that gives the analysis
    // response at the channel's point, applied to the mass-normalised CG shape.
    let analysis: Vec<Vec<f64>> = modes
        .modes
        .iter()
        .map(|mode| {
            measured
                .iter()
                .map(|m| {
                    let row = m.output.kinematics().row;
                    row.iter().zip(&mode.shape).map(|(r, s)| r * s).sum()
                })
                .collect()
        })
        .collect();
    let largest = analysis
        .iter()
        .flatten()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    let (observable, unobservable): (Vec<usize>, Vec<usize>) = (0..analysis.len()).partition(|k| {
        analysis[*k]
            .iter()
            .any(|v| v.abs() >= UNOBSERVABLE_FRACTION * largest)
    });
    let close = |a: &Peak, b: &Peak| (b.hz - a.hz).abs() < 0.5 * (a.bandwidth + b.bandwidth);
    let close_peaks: Vec<[f64; 2]> = peaks
        .windows(2)
        .filter(|w| close(&w[0], &w[1]))
        .map(|w| [w[0].hz, w[1].hz])
        .collect();
    let mut mac_matrix = Vec::new();
    let mut pairs = Vec::new();
    for (n, p) in peaks.iter().enumerate() {
        let shape: Vec<f64> = measured.iter().map(|m| m.values[p.line][1]).collect();
        let row: Vec<f64> = observable
            .iter()
            .map(|k| mac(&shape, &analysis[*k]))
            .collect();
        let best = row
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(j, m)| (observable[j], *m));
        mac_matrix.push(row);
        let Some((k, mac_value)) = best else {
            continue;
        };
        let analysis_hz = modes.modes[k].frequency_hz;
        let pct = (analysis_hz - p.hz) / p.hz * 100.0;
        let subject = format!("{excitation} test mode {} ({:.4} Hz)", n + 1, p.hz);
        let checks = vec![
            Check::at_least("pairing-mac", subject.clone(), mac_value, t.pairing_mac, ""),
            Check::at_most(
                "pairing-frequency",
                subject,
                pct,
                t.pairing_frequency_percent,
                "%",
                None,
            ),
        ];
        pairs.push(PairedMode {
            excitation: excitation.to_string(),
            test_mode: n + 1,
            test_hz: p.hz,
            half_power_bandwidth_hz: p.bandwidth,
            analysis_mode: k + 1,
            analysis_hz,
            frequency_difference_percent: pct,
            mac: mac_value,
            close_modes: peaks.iter().enumerate().any(|(j, q)| j != n && close(p, q)),
            checks,
        });
    }
    ModePairing {
        excitation: excitation.to_string(),
        dofs: measured
            .iter()
            .map(|m| format!("{} {}", m.output.point, m.output.component))
            .collect(),
        mac_matrix,
        analysis_modes_in_matrix: observable.iter().map(|k| k + 1).collect(),
        unobservable_modes: unobservable.iter().map(|k| k + 1).collect(),
        close_peaks,
        pairs,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mac_of_rotated_shape() {
        let a = [1.0, 0.0, 0.0];
        let th: f64 = 0.3;
        let b = [th.cos(), th.sin(), 0.0];
        assert!((mac(&a, &b) - th.cos().powi(2)).abs() < 1e-15);
        assert_eq!(mac(&a, &[0.0; 3]), 0.0);
    }

    /// Two resonances at 20 and 40 Hz, ζ = 0.02, on 0.1 Hz lines: both found within a line, with
    /// the half-power bandwidth 2ζf of each.
    #[test]
    fn resonances_and_bandwidths() {
        let f: Vec<f64> = (50..=600).map(|i| i as f64 * 0.1).collect();
        let sdof = |fr: f64, x: f64| {
            let r = x / fr;
            1.0 / ((1.0 - r * r).powi(2) + (0.04 * r).powi(2)).sqrt()
        };
        let sum: Vec<f64> = f.iter().map(|x| sdof(20.0, *x) + sdof(40.0, *x)).collect();
        let p = resonances(&f, &sum);
        assert_eq!(p.len(), 2);
        for (p, fr) in p.iter().zip([20.0, 40.0]) {
            assert!((p.hz - fr).abs() < 0.1, "{}", p.hz);
            assert!(
                (p.bandwidth / (0.04 * fr) - 1.0).abs() < 0.05,
                "{}",
                p.bandwidth
            );
        }
    }
}
