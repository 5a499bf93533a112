//! Base excitation: a drive direction and an acceleration spectral density given as breakpoints
//! interpolated log-log (the way MIL-STD-810 tables are meant), and the analysis frequency grid.

use nalgebra::Vector3;
use serde::Serialize;

/// MIL-STD-810G jet aircraft, all other material (paper Table 1), in g²/Hz.
pub const MIL_STD_810G_JET: [[f64; 2]; 5] = [
    [15.0, 0.04],
    [89.0, 0.04],
    [300.0, 0.2],
    [1000.0, 0.2],
    [2000.0, 0.05],
];

/// Named profiles a model may ask for with `profile = "…"`.
pub const PROFILES: [(&str, &[[f64; 2]]); 1] = [("MIL-STD-810G-jet", &MIL_STD_810G_JET)];

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Extrapolation {
    /// A frequency outside the table is an error.
    Error,
    /// The end level continues flat.
    Hold,
    /// The end segment's log-log slope continues.
    Slope,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum AsdUnit {
    #[serde(rename = "g2/Hz")]
    GSquaredPerHz,
    /// (length/time²)²/Hz in the model's own units.
    #[serde(rename = "accel2/Hz")]
    ModelUnits,
}

/// An acceleration spectral density table. `points` are as the user gave them (in `unit`);
/// `to_model` is the factor that turns them into (length/time²)²/Hz.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Asd {
    pub unit: AsdUnit,
    pub points: Vec<[f64; 2]>,
    pub extrapolate: Extrapolation,
    pub to_model: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Excitation {
    pub name: String,
    /// Unit vector of the base translation, basic axes.
    pub direction: Vector3<f64>,
    pub asd: Asd,
    pub duration_s: Option<f64>,
}

impl Asd {
    /// Level in the table's own unit at `f` Hz, or None outside the table when extrapolation is
    /// refused.
    pub fn level(&self, f: f64) -> Option<f64> {
        let p = &self.points;
        let (first, last) = (p[0], p[p.len() - 1]);
        if p.len() == 1 {
            return (f == first[0] || self.extrapolate != Extrapolation::Error).then_some(first[1]);
        }
        let segment = if f < first[0] {
            match self.extrapolate {
                Extrapolation::Error => return None,
                Extrapolation::Hold => return Some(first[1]),
                Extrapolation::Slope => 0,
            }
        } else if f > last[0] {
            match self.extrapolate {
                Extrapolation::Error => return None,
                Extrapolation::Hold => return Some(last[1]),
                Extrapolation::Slope => p.len() - 2,
            }
        } else {
            // Last segment whose start is ≤ f.
            p.partition_point(|q| q[0] <= f)
                .saturating_sub(1)
                .min(p.len() - 2)
        };
        let ([f0, y0], [f1, y1]) = (p[segment], p[segment + 1]);
        if f == f0 {
            return Some(y0);
        }
        if f == f1 {
            return Some(y1);
        }
        let slope = (y1 / y0).ln() / (f1 / f0).ln();
        Some(y0 * (f / f0).powf(slope))
    }

    /// Levels in (length/time²)²/Hz at `frequencies` into `levels`: the values of
    /// [`Asd::level_model_units`], for many frequencies at once. Each run of frequencies strictly
    /// inside one table segment shares its log-log slope, worked out once (ascending frequencies
    /// make long runs), and a flat segment needs no power at all; breakpoints and extrapolated
    /// ends take [`Asd::level`]. None if a frequency is outside a table that may not be
    /// extrapolated.
    pub fn levels_model_units(&self, frequencies: &[f64], levels: &mut [f64]) -> Option<()> {
        let p = &self.points;
        let mut i = 0;
        while i < frequencies.len() {
            let f = frequencies[i];
            let segment = p.partition_point(|q| q[0] <= f);
            if segment == 0 || segment == p.len() || f == p[segment - 1][0] {
                levels[i] = self.level(f)? * self.to_model;
                i += 1;
                continue;
            }
            let ([f0, y0], [f1, y1]) = (p[segment - 1], p[segment]);
            let slope = (y1 / y0).ln() / (f1 / f0).ln();
            let run = frequencies[i..]
                .iter()
                .take_while(|&&f| f > f0 && f < f1)
                .count();
            let run_levels = &mut levels[i..i + run];
            if slope == 0.0 {
                run_levels.fill(y0 * self.to_model);
            } else {
                // The same operations in the same order as `level`, so the same bits.
                for (f, y) in frequencies[i..i + run].iter().zip(run_levels) {
                    *y = y0 * (f / f0).powf(slope) * self.to_model;
                }
            }
            i += run;
        }
        Some(())
    }

    /// Level in (length/time²)²/Hz.
    pub fn level_model_units(&self, f: f64) -> Option<f64> {
        self.level(f).map(|y| y * self.to_model)
    }

    /// Frequency range the table covers.
    pub fn range(&self) -> (f64, f64) {
        (self.points[0][0], self.points[self.points.len() - 1][0])
    }
}

/// One piece of the analysis frequency grid; a model's grid is the sorted union of its pieces.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "spacing", rename_all = "lowercase")]
pub enum FrequencySpec {
    /// start, start + step, … up to stop (FREQ1).
    Linear { start: f64, stop: f64, step: f64 },
    /// `points` log-spaced values from start to stop inclusive (FREQ2).
    Log { start: f64, stop: f64, points: u32 },
    /// Clusters around each natural frequency f_r in [start, stop]: `points_per_mode` values
    /// spread uniformly over f_r·(1 ± spread) (FREQ4 with FSPD = spread, NFM = points_per_mode).
    Modal {
        start: f64,
        stop: f64,
        spread: f64,
        points_per_mode: u32,
    },
    /// Exactly these frequencies (FREQ).
    List { values: Vec<f64> },
}

impl FrequencySpec {
    /// The frequencies of this piece; `natural_hz` serves the modal spacing.
    pub fn frequencies(&self, natural_hz: &[f64]) -> Vec<f64> {
        match *self {
            FrequencySpec::Linear { start, stop, step } => {
                // Count by index rather than accumulating, so 10 + 1990·1 is exactly 2000.
                let n = ((stop - start) / step * (1.0 + 1e-12)).floor() as usize;
                (0..=n).map(|i| start + i as f64 * step).collect()
            }
            FrequencySpec::Log {
                start,
                stop,
                points,
            } => {
                if points == 1 {
                    return vec![start];
                }
                let ratio = (stop / start).ln() / (points - 1) as f64;
                (0..points)
                    .map(|i| {
                        if i + 1 == points {
                            stop
                        } else {
                            start * (ratio * i as f64).exp()
                        }
                    })
                    .collect()
            }
            FrequencySpec::Modal {
                start,
                stop,
                spread,
                points_per_mode,
            } => {
                let mut out = Vec::new();
                for &fr in natural_hz.iter().filter(|f| (start..=stop).contains(*f)) {
                    let n = points_per_mode.max(1);
                    for i in 0..n {
                        let t = if n == 1 {
                            0.0
                        } else {
                            -1.0 + 2.0 * i as f64 / (n - 1) as f64
                        };
                        let f = fr * (1.0 + spread * t);
                        if (start..=stop).contains(&f) {
                            out.push(f);
                        }
                    }
                }
                out
            }
            FrequencySpec::List { ref values } => values.clone(),
        }
    }
}

/// The sorted union of several pieces, with values closer than 1e-9 relative merged.
pub fn frequency_grid(specs: &[FrequencySpec], natural_hz: &[f64]) -> Vec<f64> {
    let mut all: Vec<f64> = specs
        .iter()
        .flat_map(|s| s.frequencies(natural_hz))
        .collect();
    all.sort_by(f64::total_cmp);
    all.dedup_by(|b, a| (*b - *a).abs() <= 1e-9 * a.abs());
    all
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mil_std() -> Asd {
        Asd {
            unit: AsdUnit::GSquaredPerHz,
            points: MIL_STD_810G_JET.to_vec(),
            extrapolate: Extrapolation::Error,
            to_model: 1.0,
        }
    }

    #[test]
    fn mil_std_810g_breakpoints_and_midpoints() {
        let asd = mil_std();
        for [f, y] in MIL_STD_810G_JET {
            assert_eq!(asd.level(f), Some(y));
        }
        // Log-log midpoints: the level at the geometric mean is the geometric mean of the levels.
        let mid = (89.0f64 * 300.0).sqrt();
        assert!((asd.level(mid).unwrap() - (0.04f64 * 0.2).sqrt()).abs() < 1e-15);
        let mid = (1000.0f64 * 2000.0).sqrt();
        assert!((asd.level(mid).unwrap() - 0.1).abs() < 1e-15);
        assert_eq!(asd.level(50.0), Some(0.04));
        assert_eq!(asd.level(500.0), Some(0.2));
        // 89 → 300 Hz rises at 10·log10(5)/log2(300/89) = 3.97 dB/octave.
        let db_per_octave = 10.0 * (0.2f64 / 0.04).log10() / (300.0f64 / 89.0).log2();
        let y = asd.level(178.0).unwrap();
        assert!((10.0 * (y / 0.04).log10() - db_per_octave).abs() < 1e-12);
        assert_eq!(asd.level(10.0), None);
        assert_eq!(asd.level(2001.0), None);
    }

    #[test]
    fn levels_on_a_grid_equal_single_levels() {
        for extrapolate in [Extrapolation::Hold, Extrapolation::Slope] {
            let mut asd = mil_std();
            asd.extrapolate = extrapolate;
            asd.to_model = 9806.65f64.powi(2);
            let f: Vec<f64> = (0..=900)
                .map(|i| 10.0 + 2.5 * i as f64)
                .chain([15.0, 89.0, 7.0])
                .collect();
            let mut levels = vec![0.0; f.len()];
            asd.levels_model_units(&f, &mut levels).unwrap();
            for (f, y) in f.iter().zip(&levels) {
                assert_eq!(Some(*y), asd.level_model_units(*f), "{f} Hz");
            }
        }
        let mut levels = [0.0; 2];
        assert_eq!(
            mil_std().levels_model_units(&[20.0, 2001.0], &mut levels),
            None
        );
    }

    #[test]
    fn extrapolation_rules() {
        let mut asd = mil_std();
        asd.extrapolate = Extrapolation::Hold;
        assert_eq!(asd.level(10.0), Some(0.04));
        assert_eq!(asd.level(4000.0), Some(0.05));
        asd.extrapolate = Extrapolation::Slope;
        // −6 dB/octave beyond 2000 Hz continues: one octave up quarters the level.
        assert!((asd.level(4000.0).unwrap() - 0.0125).abs() < 1e-15);
    }

    #[test]
    fn linear_grid_is_exact_at_its_ends() {
        let g = FrequencySpec::Linear {
            start: 10.0,
            stop: 2000.0,
            step: 1.0,
        }
        .frequencies(&[]);
        assert_eq!(g.len(), 1991);
        assert_eq!(g[g.len() - 1], 2000.0);
        let g = FrequencySpec::Linear {
            start: 0.5,
            stop: 1.0,
            step: 0.1,
        }
        .frequencies(&[]);
        assert_eq!(g.len(), 6);
    }

    #[test]
    fn union_sorts_and_merges() {
        let specs = [
            FrequencySpec::List {
                values: vec![15.0, 5.0],
            },
            FrequencySpec::Linear {
                start: 1.0,
                stop: 20.0,
                step: 1.0,
            },
            FrequencySpec::Modal {
                start: 1.0,
                stop: 20.0,
                spread: 0.05,
                points_per_mode: 3,
            },
        ];
        let g = frequency_grid(&specs, &[10.0, 30.0]);
        assert_eq!(g.len(), 20 + 2);
        assert!(g.windows(2).all(|w| w[0] < w[1]));
        assert!(g.contains(&9.5) && g.contains(&10.5));
    }
}
