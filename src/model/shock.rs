//! Shock pulses and sustained load factors on the base (SPEC §16): what the model says, in the
//! model's units (time in s, acceleration in length/s²). The solution is `crate::shock`.

use nalgebra::Vector3;
use serde::Serialize;

/// One piece of a pulse between two times; the pulse is zero outside its pieces.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Segment {
    /// a(t) linear from `a0` at `t0` to `a1` at `t1`.
    Linear { t0: f64, t1: f64, a0: f64, a1: f64 },
    /// a(t) = peak·sin(π (t − t0)/(t1 − t0)).
    HalfSine { t0: f64, t1: f64, peak: f64 },
}

impl Segment {
    pub fn start(&self) -> f64 {
        match *self {
            Segment::Linear { t0, .. } | Segment::HalfSine { t0, .. } => t0,
        }
    }

    pub fn end(&self) -> f64 {
        match *self {
            Segment::Linear { t1, .. } | Segment::HalfSine { t1, .. } => t1,
        }
    }

    /// The acceleration at t inside the piece.
    pub fn at(&self, t: f64) -> f64 {
        match *self {
            Segment::Linear { t0, t1, a0, a1 } => a0 + (a1 - a0) * (t - t0) / (t1 - t0),
            Segment::HalfSine { t0, t1, peak } => {
                peak * (std::f64::consts::PI * (t - t0) / (t1 - t0)).sin()
            }
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PulseShape {
    HalfSine,
    /// Linear rise over the duration, then an instantaneous drop (DO-160, MIL-STD-810).
    TerminalPeakSawtooth,
    /// Instantaneous rise, then a linear fall over the duration.
    InitialPeakSawtooth,
    Trapezoid,
    /// A piecewise-linear table from a CSV file.
    Table,
}

impl PulseShape {
    pub const NAMES: [&str; 5] = [
        "half-sine",
        "terminal-peak-sawtooth",
        "initial-peak-sawtooth",
        "trapezoid",
        "table",
    ];

    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }

    pub fn parse(name: &str) -> Option<PulseShape> {
        let all = [
            PulseShape::HalfSine,
            PulseShape::TerminalPeakSawtooth,
            PulseShape::InitialPeakSawtooth,
            PulseShape::Trapezoid,
            PulseShape::Table,
        ];
        Self::NAMES.iter().position(|n| *n == name).map(|i| all[i])
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Pulse {
    pub shape: PulseShape,
    /// The largest |a| of the pulse, model units.
    pub peak: f64,
    /// The time of the pulse's last piece's end, s.
    pub duration_s: f64,
    pub segments: Vec<Segment>,
}

impl Pulse {
    /// The base acceleration at t (zero outside the pieces; at a jump, the later piece's value).
    pub fn at(&self, t: f64) -> f64 {
        self.segments
            .iter()
            .rev()
            .find(|s| s.start() <= t && t <= s.end())
            .map_or(0.0, |s| s.at(t))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SrsSpec {
    pub q: f64,
    /// 12 for 1/12-octave centre frequencies.
    pub octave_fraction: u32,
    pub min_hz: f64,
    pub max_hz: f64,
}

impl Default for SrsSpec {
    fn default() -> Self {
        SrsSpec {
            q: 10.0,
            octave_fraction: 12,
            min_hz: 1.0,
            max_hz: 2000.0,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Shock {
    pub name: String,
    /// Unit direction of the base acceleration.
    pub direction: Vector3<f64>,
    pub pulse: Pulse,
    /// Response time after t = 0; None takes the pulse plus ten periods of mode 1.
    pub window_s: Option<f64>,
    pub srs: SrsSpec,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sustained {
    pub name: String,
    /// The inertia load on the body along the model's x, y, z, in length/s² (9 g forward is
    /// +9 g along forward: it pushes the body forward).
    pub acceleration: Vector3<f64>,
}
