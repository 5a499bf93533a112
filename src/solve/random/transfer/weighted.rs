//! Σ_k W_k |H_o(f_k)|² for every output at once on a fixed grid, for the modal path: the
//! trapezoid rule's mean square with W_k = w_k·S(f_k) computed once per study. The PSD is never
//! stored, and two things make it cheaper than [`Transfer::gains`] followed by a sum:
//!
//! - the six modal receptances need 1/(a_r² + b_r²); three of them share one division
//!   (1/(q₀q₁q₂), then multiplications), so two divisions a frequency instead of six;
//! - velocity and displacement take 1/ω² and 1/ω⁴ from the study instead of dividing.
//!
//! Both change the last bits against [`Transfer::gains`] (round-off only, ~1e-16 relative); the
//! ordinary random solve keeps its own kernel and its bits.

use super::{Gain, Path, Transfer};

/// Frequencies a step; the grid is padded to a multiple with zero weights.
pub const LANES: usize = 8;

/// The study's fixed grid: ω, 1/ω² and 1/ω⁴, padded to a multiple of [`LANES`].
pub struct WeightedGrid {
    omega: Vec<f64>,
    per_omega2: Vec<f64>,
    per_omega4: Vec<f64>,
}

impl WeightedGrid {
    pub fn new(frequencies_hz: &[f64]) -> WeightedGrid {
        let padded = frequencies_hz.len().div_ceil(LANES) * LANES;
        let last = frequencies_hz.last().copied().unwrap_or(1.0);
        let omega: Vec<f64> = (0..padded)
            .map(|k| 2.0 * std::f64::consts::PI * frequencies_hz.get(k).copied().unwrap_or(last))
            .collect();
        let per_omega2: Vec<f64> = omega.iter().map(|w| 1.0 / (w * w)).collect();
        let per_omega4 = per_omega2.iter().map(|p| p * p).collect();
        WeightedGrid {
            omega,
            per_omega2,
            per_omega4,
        }
    }

    /// Weights per grid point, padded with zeros to the grid's length.
    pub fn pad(&self, weights: &mut Vec<f64>) {
        weights.resize(self.omega.len(), 0.0);
    }
}

impl Transfer {
    /// Σ_k weights_k |H_o(f_k)|² of every output into `sums`; false (nothing written) when the
    /// damping is not proportional and the direct path is needed.
    pub fn weighted_sums(&self, grid: &WeightedGrid, weights: &[f64], sums: &mut [f64]) -> bool {
        if !matches!(self.path, Path::Modal { .. }) {
            return false;
        }
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the CPU has AVX-512F, checked just above.
                unsafe { self.weighted_avx512(grid, weights, sums) };
                return true;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU has AVX2, checked just above.
                unsafe { self.weighted_avx2(grid, weights, sums) };
                return true;
            }
        }
        self.weighted_portable(grid, weights, sums);
        true
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn weighted_avx512(&self, grid: &WeightedGrid, weights: &[f64], sums: &mut [f64]) {
        self.weighted_portable(grid, weights, sums);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn weighted_avx2(&self, grid: &WeightedGrid, weights: &[f64], sums: &mut [f64]) {
        self.weighted_portable(grid, weights, sums);
    }

    /// Lane-wise code the compiler vectorises; without FMA contraction every build gives the
    /// same bits.
    #[inline(always)]
    fn weighted_portable(&self, grid: &WeightedGrid, weights: &[f64], sums: &mut [f64]) {
        let Path::Modal {
            omega2,
            viscous,
            hysteretic,
        } = &self.path
        else {
            return;
        };
        let g = self.structural;
        let mut lanes = [[0.0; LANES]; 64];
        let outputs = self.outputs.len();
        for start in (0..outputs).step_by(64) {
            let group = &self.outputs[start..(start + 64).min(outputs)];
            let lanes = &mut lanes[..group.len()];
            lanes.iter_mut().for_each(|l| *l = [0.0; LANES]);
            let steps = grid
                .omega
                .chunks_exact(LANES)
                .zip(grid.per_omega2.chunks_exact(LANES))
                .zip(grid.per_omega4.chunks_exact(LANES))
                .zip(weights.chunks_exact(LANES));
            for (((w, p2), p4), weight) in steps {
                let mut h_re = [[0.0; LANES]; 6];
                let mut h_im = [[0.0; LANES]; 6];
                for triple in [0, 3] {
                    let mut a = [[0.0; LANES]; 3];
                    let mut b = [[0.0; LANES]; 3];
                    let mut q = [[0.0; LANES]; 3];
                    for j in 0..3 {
                        let r = triple + j;
                        for l in 0..LANES {
                            a[j][l] = omega2[r] - w[l] * w[l];
                            b[j][l] = w[l] * viscous[r] + hysteretic[r];
                            q[j][l] = a[j][l] * a[j][l] + b[j][l] * b[j][l];
                        }
                    }
                    for l in 0..LANES {
                        // 1/q₀, 1/q₁, 1/q₂ from one division.
                        let q01 = q[0][l] * q[1][l];
                        let inverse = 1.0 / (q01 * q[2][l]);
                        let d2 = q01 * inverse;
                        let inverse01 = q[2][l] * inverse;
                        let d = [q[1][l] * inverse01, q[0][l] * inverse01, d2];
                        for j in 0..3 {
                            h_re[triple + j][l] = a[j][l] * d[j];
                            h_im[triple + j][l] = -b[j][l] * d[j];
                        }
                    }
                }
                for (o, sum) in group.iter().zip(lanes.iter_mut()) {
                    let p = &o.participation;
                    let mut re = [0.0; LANES];
                    let mut im = [0.0; LANES];
                    for r in 0..6 {
                        for l in 0..LANES {
                            re[l] += p[r] * h_re[r][l];
                            im[l] += p[r] * h_im[r][l];
                        }
                    }
                    let mut gain = [0.0; LANES];
                    match o.gain {
                        Gain::Absolute { base, per_omega2 } => {
                            let per = match per_omega2 {
                                0 => None,
                                1 => Some(p2),
                                _ => Some(p4),
                            };
                            for l in 0..LANES {
                                let w2 = w[l] * w[l];
                                let (acc_re, acc_im) = (base - w2 * re[l], -w2 * im[l]);
                                gain[l] = acc_re * acc_re + acc_im * acc_im;
                            }
                            if let Some(per) = per {
                                for l in 0..LANES {
                                    gain[l] *= per[l];
                                }
                            }
                        }
                        Gain::Deflection => {
                            for l in 0..LANES {
                                gain[l] = re[l] * re[l] + im[l] * im[l];
                            }
                        }
                        Gain::Force { k, c } => {
                            for l in 0..LANES {
                                let loss = k * g + w[l] * c;
                                gain[l] = (re[l] * re[l] + im[l] * im[l]) * (k * k + loss * loss);
                            }
                        }
                    }
                    for l in 0..LANES {
                        sum[l] += weight[l] * gain[l];
                    }
                }
            }
            for (lanes, total) in lanes.iter().zip(&mut sums[start..]) {
                *total = lanes.iter().sum();
            }
        }
    }
}
