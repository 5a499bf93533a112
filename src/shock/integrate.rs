//! Exact integration of ü + D·u̇ + K·u = g·a(t) for a piecewise pulse a(t) (SPEC §16).
//!
//! The state z = [u; u̇] obeys ż = A·z + b·a(t) with A = [[0, I], [−K, −D]], b = [0; g]. Over a
//! step h inside one piece of the pulse the response is a particular solution z_p plus free
//! vibration: z(t + h) = P(h)·(z(t) − z_p(t)) + z_p(t + h), P(h) = exp(A·h). For a linear piece
//! z_p is linear in time (the ramp-invariant recursion of Nigam and Jennings), for a half-sine
//! piece it is the steady harmonic response, so no step carries a time-step error: the step only
//! sets where the response is sampled. The modal path has D, K diagonal (6 uncoupled modes), the
//! direct path D = M⁻¹C, K = M⁻¹K with the dampers' non-proportional C.

use crate::error::{Error, Result};
use crate::model::Segment;
use nalgebra::{Matrix6, SMatrix, SVector, Vector6};
use std::collections::HashMap;

pub type State = SVector<f64, 12>;
/// The substeps (t, z) across the step ending at each sample refined so far, by sample.
pub type Substeps = HashMap<usize, Vec<(f64, State)>>;
type System = SMatrix<f64, 12, 12>;

/// The equations of motion in state form.
pub struct Equations {
    stiffness: Matrix6<f64>,
    damping: Matrix6<f64>,
    a: System,
    b: State,
    /// A⁻¹·b and A⁻¹·A⁻¹·b: the ramp's particular solution.
    w1: State,
    w2: State,
    /// K and D are diagonal: the modes are uncoupled.
    uncoupled: bool,
}

/// Substeps per sample step when a peak is refined between samples.
const REFINE: usize = 16;

/// The sampled response: times and states, with a sample at every breakpoint of the pulse.
pub struct History {
    pub times: Vec<f64>,
    pub states: Vec<State>,
    /// The span of the step that ends at each sample (index 0 unused).
    span_of: Vec<usize>,
    spans: Vec<Span>,
    pieces: Vec<Piece>,
}

/// A run of equal steps inside one piece of the pulse (or after it).
struct Span {
    /// None after the pulse: free vibration.
    piece: Option<usize>,
    /// exp(A·h/REFINE), for refining peaks.
    sub: System,
    h: f64,
}

#[derive(Debug, Clone, Copy)]
enum Piece {
    /// a = a0 + slope·(t − t0).
    Ramp { t0: f64, a0: f64, slope: f64 },
    /// z_p = sin·sin(Ω(t − t0)) + cos·cos(Ω(t − t0)).
    Sine {
        t0: f64,
        omega: f64,
        sin: State,
        cos: State,
    },
}

impl Equations {
    /// `stiffness` K and `damping` D act on u, `load` g is the input's influence on ü.
    pub fn new(
        stiffness: &Matrix6<f64>,
        damping: &Matrix6<f64>,
        load: &Vector6<f64>,
    ) -> Result<Self> {
        let mut a = System::zeros();
        a.fixed_view_mut::<6, 6>(0, 6)
            .copy_from(&Matrix6::identity());
        a.fixed_view_mut::<6, 6>(6, 0).copy_from(&(-stiffness));
        a.fixed_view_mut::<6, 6>(6, 6).copy_from(&(-damping));
        let mut b = State::zeros();
        b.fixed_rows_mut::<6>(6).copy_from(load);
        let lu = a.lu();
        let w1 = lu.solve(&b).ok_or_else(|| {
            Error::Numerics(
                "the stiffness matrix is singular: a mechanism has no shock response".into(),
            )
        })?;
        let w2 = lu.solve(&w1).ok_or_else(|| {
            Error::Numerics(
                "the stiffness matrix is singular: a mechanism has no shock response".into(),
            )
        })?;
        let diagonal =
            |m: &Matrix6<f64>| (0..6).all(|i| (0..6).all(|j| i == j || m[(i, j)] == 0.0));
        Ok(Equations {
            uncoupled: diagonal(stiffness) && diagonal(damping),
            stiffness: *stiffness,
            damping: *damping,
            a,
            b,
            w1,
            w2,
        })
    }

    /// K and D, acting on u.
    pub fn blocks(&self) -> (Matrix6<f64>, Matrix6<f64>) {
        (self.stiffness, self.damping)
    }

    /// P·z. With K and D diagonal (the modal path) P = exp(A·h) couples each u_i only with its
    /// own u̇_i, the other entries are exact zeros, so the 2×2 blocks give the same sums as the
    /// full product in a sixth of the work.
    fn step(&self, p: &System, z: &State) -> State {
        if !self.uncoupled {
            return p * z;
        }
        let mut out = State::zeros();
        for i in 0..6 {
            let j = i + 6;
            out[i] = p[(i, i)] * z[i] + p[(i, j)] * z[j];
            out[j] = p[(j, i)] * z[i] + p[(j, j)] * z[j];
        }
        out
    }

    fn propagator(&self, h: f64) -> System {
        (self.a * h).exp()
    }

    /// The particular solution of a piece at time t inside it.
    fn particular(&self, piece: &Piece, t: f64) -> State {
        match *piece {
            Piece::Ramp { t0, a0, slope } => {
                // A·z_p + b·(a0 + s·τ) = ż_p with z_p = c0 + c1·τ: c1 = −s·w1, c0 = −a0·w1 − s·w2.
                let tau = t - t0;
                -(self.w1 * (a0 + slope * tau)) - self.w2 * slope
            }
            Piece::Sine {
                t0,
                omega,
                sin,
                cos,
            } => {
                let phase = omega * (t - t0);
                sin * phase.sin() + cos * phase.cos()
            }
        }
    }

    /// The piece's particular-solution data.
    fn piece(&self, segment: &Segment) -> Result<Piece> {
        Ok(match *segment {
            Segment::Linear { t0, t1, a0, a1 } => Piece::Ramp {
                t0,
                a0,
                slope: (a1 - a0) / (t1 - t0),
            },
            Segment::HalfSine { t0, t1, peak } => {
                // z_p = s·sin Ωτ + c·cos Ωτ: Ω·s = A·c and −Ω·c = A·s + b·peak, so
                // (A² + Ω²)·c = −Ω·b·peak and s = A·c/Ω.
                let omega = std::f64::consts::PI / (t1 - t0);
                let lhs = self.a * self.a + System::identity() * (omega * omega);
                let cos = lhs.lu().solve(&(self.b * (-omega * peak))).ok_or_else(|| {
                    Error::Numerics(format!(
                        "an undamped mode resonates with the half-sine's {:.4} Hz: give the model damping",
                        omega / (2.0 * std::f64::consts::PI)
                    ))
                })?;
                Piece::Sine {
                    t0,
                    omega,
                    sin: self.a * cos / omega,
                    cos,
                }
            }
        })
    }

    /// The response from rest at t = 0 to `window`, sampled at most `max_step` apart, with a
    /// sample at every breakpoint of the pulse.
    pub fn integrate(&self, segments: &[Segment], window: f64, max_step: f64) -> Result<History> {
        let pieces = segments
            .iter()
            .map(|s| self.piece(s))
            .collect::<Result<Vec<_>>>()?;
        let mut times = vec![0.0];
        let mut states = vec![State::zeros()];
        let mut span_of = vec![0];
        let mut spans: Vec<Span> = Vec::new();
        let mut cache: Vec<(f64, System)> = Vec::new();
        let mut propagator = |h: f64| -> System {
            if let Some((_, p)) = cache.iter().find(|(k, _)| *k == h) {
                return *p;
            }
            let p = self.propagator(h);
            cache.push((h, p));
            p
        };
        let pulse_end = segments.last().map_or(0.0, |s| s.end());
        let runs = segments
            .iter()
            .enumerate()
            .map(|(i, s)| (s.start(), s.end().min(window), Some(i)))
            .filter(|(start, end, _)| end > start)
            .chain((window > pulse_end).then_some((pulse_end, window, None)));
        for (start, end, piece) in runs {
            let steps = ((end - start) / max_step).ceil().max(1.0) as usize;
            let h = (end - start) / steps as f64;
            let p = propagator(h);
            spans.push(Span {
                piece,
                sub: propagator(h / REFINE as f64),
                h,
            });
            for n in 1..=steps {
                let t = if n == steps {
                    end
                } else {
                    start + h * n as f64
                };
                let z = states[states.len() - 1];
                let next = match piece {
                    None => self.step(&p, &z),
                    Some(i) => {
                        let before = times[times.len() - 1];
                        self.step(&p, &(z - self.particular(&pieces[i], before)))
                            + self.particular(&pieces[i], t)
                    }
                };
                times.push(t);
                states.push(next);
                span_of.push(spans.len() - 1);
            }
        }
        Ok(History {
            times,
            states,
            span_of,
            spans,
            pieces,
        })
    }

    fn cached_substeps<'a>(
        &self,
        history: &History,
        substeps: &'a mut Substeps,
        k: usize,
    ) -> &'a [(f64, State)] {
        substeps.entry(k).or_insert_with(|| {
            let mut out = Vec::with_capacity(REFINE);
            self.substeps(history, k, &mut out);
            out
        })
    }

    /// The exact states at REFINE substeps across the step that ends at sample k.
    fn substeps(&self, history: &History, k: usize, out: &mut Vec<(f64, State)>) {
        let span = &history.spans[history.span_of[k]];
        let (t0, mut z) = (history.times[k - 1], history.states[k - 1]);
        let h = span.h / REFINE as f64;
        for n in 1..=REFINE {
            let (before, t) = (t0 + h * (n - 1) as f64, t0 + h * n as f64);
            z = match span.piece {
                None => self.step(&span.sub, &z),
                Some(i) => {
                    let piece = &history.pieces[i];
                    self.step(&span.sub, &(z - self.particular(piece, before)))
                        + self.particular(piece, t)
                }
            };
            out.push((t, z));
        }
    }

    /// The extremum of c·z near sample k (a sampled maximum when `sign` is 1, a minimum when −1),
    /// refined between the samples: exact substeps across the two neighbouring steps, then the
    /// vertex of the parabola through the best substep and its neighbours. Returns (t, value).
    /// `substeps` keeps the substeps of every step refined so far: they depend on the step
    /// alone, and the outputs of one shock mostly peak at the same few samples.
    pub fn refine(
        &self,
        history: &History,
        substeps: &mut Substeps,
        c: &State,
        k: usize,
        sign: f64,
    ) -> (f64, f64) {
        let mut points = Vec::with_capacity(2 * REFINE + 1);
        if k > 0 {
            points.push((history.times[k - 1], history.states[k - 1]));
            points.extend_from_slice(self.cached_substeps(history, substeps, k));
        } else {
            points.push((history.times[0], history.states[0]));
        }
        if k + 1 < history.times.len() {
            points.extend_from_slice(self.cached_substeps(history, substeps, k + 1));
        }
        let values: Vec<f64> = points.iter().map(|(_, z)| sign * c.dot(z)).collect();
        let best = (0..values.len())
            .max_by(|&i, &j| values[i].total_cmp(&values[j]))
            .unwrap_or(0);
        let (t, v) = (points[best].0, values[best]);
        if best == 0 || best + 1 == values.len() {
            return (t, sign * v);
        }
        let (ta, tb) = (points[best - 1].0, points[best + 1].0);
        let (va, vb) = (values[best - 1], values[best + 1]);
        // The parabola through three points spaced (nearly) equally by h.
        let h = 0.5 * (tb - ta);
        let curvature = va - 2.0 * v + vb;
        if curvature >= 0.0 {
            return (t, sign * v);
        }
        let shift = 0.5 * (va - vb) / curvature;
        (t + shift * h, sign * (v - 0.25 * (va - vb) * shift))
    }
}
