//! Distributions of a parameter about its nominal value. A scale target (a stiffness, a mass, a
//! damping ratio) draws a factor on the nominal with mean 1; an offset target (a position) draws
//! a shift in the model's length unit with mean 0.
//!
//! A draw is the distribution's quantile at a uniform number u in (0, 1), so that Monte Carlo
//! (pseudo-random u) and Sobol (quasi-random u) share one mapping. Truncation: a normal draw is
//! kept within ±4σ of its mean unless `truncate` gives other bounds, by mapping u onto the
//! probabilities between the bounds (the truncated normal, stated in the output). A scale
//! whose bounds would allow a factor ≤ 0 — a stiffness, mass or damping that is not positive — is
//! refused when the model is read.

use serde::Serialize;
use statrs::distribution::{ContinuousCDF, LogNormal, Normal, Triangular, Uniform};

/// Normal draws are truncated at this many standard deviations about the mean.
pub const NORMAL_TRUNCATION_SIGMAS: f64 = 4.0;

/// How draws that would make a value non-positive are handled, for the outputs.
pub fn truncation_note() -> String {
    format!(
        "normal draws are truncated at ±{NORMAL_TRUNCATION_SIGMAS}σ (or at `truncate`); a factor \
         that could reach 0 (a stiffness, mass or damping ≤ 0) is refused when the model is read"
    )
}

/// The spread keys of a parameter as written.
#[derive(Debug, Clone, Default)]
pub struct Spread {
    pub cov: Option<f64>,
    pub std: Option<f64>,
    pub tolerance: Option<f64>,
    pub bounds: Option<[f64; 2]>,
    pub truncate: Option<[f64; 2]>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Shape {
    Normal {
        mean: f64,
        std: f64,
    },
    /// ln X ~ N(mu, sigma²).
    Lognormal {
        mu: f64,
        sigma: f64,
    },
    Uniform {
        low: f64,
        high: f64,
    },
    Triangular {
        low: f64,
        mode: f64,
        high: f64,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Distribution {
    pub shape: Shape,
    /// Draws are limited to [low, high].
    pub truncation: Option<[f64; 2]>,
    /// A factor on the nominal (true) or a shift from it (false).
    pub scale: bool,
    /// The cumulative probabilities of the support's ends: u maps onto this range.
    #[serde(skip)]
    probabilities: [f64; 2],
}

impl Distribution {
    /// Validates a parameter's distribution; the error names the offending key (`cov`,
    /// `tolerance`, …) and says what was expected.
    pub fn new(
        name: &str,
        s: &Spread,
        scale: bool,
    ) -> std::result::Result<Distribution, (&'static str, String)> {
        let centre = if scale { 1.0 } else { 0.0 };
        let positive = |key: &'static str, v: Option<f64>| match v {
            Some(v) if v > 0.0 && v.is_finite() => Ok(v),
            Some(v) => Err((key, format!("expected a positive number, found {v}"))),
            None => Err((key, "missing".to_string())),
        };
        // Uniform and triangular take ±tolerance about the nominal or explicit bounds.
        let range = || -> std::result::Result<(f64, f64, &'static str), (&'static str, String)> {
            match (s.tolerance, s.bounds) {
                (Some(_), Some(_)) => Err((
                    "bounds",
                    "give either tolerance or bounds, not both".to_string(),
                )),
                (Some(t), None) => {
                    let t = positive("tolerance", Some(t))?;
                    Ok((centre - t, centre + t, "tolerance"))
                }
                (None, Some([a, b])) if a < b && a.is_finite() && b.is_finite() => {
                    Ok((a, b, "bounds"))
                }
                (None, Some([a, b])) => Err((
                    "bounds",
                    format!("expected [low, high] with low < high, found [{a}, {b}]"),
                )),
                (None, None) => Err((
                    "tolerance",
                    format!("missing: a {name} distribution needs tolerance or bounds"),
                )),
            }
        };
        if !["normal", "lognormal", "uniform", "triangular"].contains(&name) {
            return Err((
                "distribution",
                format!("expected normal, lognormal, uniform or triangular, found \"{name}\""),
            ));
        }
        // The key the distribution takes on this kind of target; any other spread key is refused
        // first, so that `cov` on a position is named rather than a missing `std`.
        let takes = match (name, scale) {
            ("normal", false) => "std",
            ("normal" | "lognormal", _) => "cov",
            _ if s.bounds.is_some() => "bounds",
            _ => "tolerance",
        };
        let what = if scale {
            "factor"
        } else {
            "position (a shift in length units)"
        };
        if let Some((k, _)) = [
            ("cov", s.cov.is_some()),
            ("std", s.std.is_some()),
            ("tolerance", s.tolerance.is_some() && s.bounds.is_none()),
            ("bounds", s.bounds.is_some() && s.tolerance.is_none()),
        ]
        .into_iter()
        .find(|(k, given)| *given && *k != takes)
        {
            return Err((
                k,
                format!("not used by a {name} distribution on a {what} target (it takes {takes})"),
            ));
        }
        let (shape, default_truncation, key) = match name {
            "normal" => {
                let (std, key) = if scale {
                    (positive("cov", s.cov)?, "cov")
                } else {
                    (positive("std", s.std)?, "std")
                };
                let t = NORMAL_TRUNCATION_SIGMAS * std;
                (
                    Shape::Normal { mean: centre, std },
                    Some([centre - t, centre + t]),
                    key,
                )
            }
            "lognormal" => {
                if !scale {
                    return Err((
                        "distribution",
                        "a lognormal draw is a positive factor: use it on a stiffness, mass, \
                         inertia or damping, not on a position"
                            .to_string(),
                    ));
                }
                let cov = positive("cov", s.cov)?;
                // Mean 1 and the given coefficient of variation.
                let sigma2 = (1.0 + cov * cov).ln();
                (
                    Shape::Lognormal {
                        mu: -0.5 * sigma2,
                        sigma: sigma2.sqrt(),
                    },
                    None,
                    "cov",
                )
            }
            "uniform" => {
                let (low, high, key) = range()?;
                (Shape::Uniform { low, high }, None, key)
            }
            // "triangular", the last of the names checked above.
            _ => {
                let (low, high, key) = range()?;
                let mode = if key == "tolerance" {
                    centre
                } else {
                    0.5 * (low + high)
                };
                (Shape::Triangular { low, mode, high }, None, key)
            }
        };
        let truncation = match s.truncate {
            Some([a, b]) if a < b && a.is_finite() && b.is_finite() => Some([a, b]),
            Some([a, b]) => {
                return Err((
                    "truncate",
                    format!("expected [low, high] with low < high, found [{a}, {b}]"),
                ));
            }
            None => default_truncation,
        };
        let mut distribution = Distribution {
            shape,
            truncation,
            scale,
            probabilities: [0.0, 1.0],
        };
        let (low, high) = distribution.support();
        distribution.probabilities = [distribution.cdf(low), distribution.cdf(high)];
        if distribution.probabilities[1] <= distribution.probabilities[0] {
            return Err((
                "truncate",
                format!("[{low}, {high}] leaves no probability to draw from"),
            ));
        }
        // A lognormal factor is positive whatever its bounds; the others must stay above 0.
        if scale && !matches!(shape, Shape::Lognormal { .. }) {
            let (low, _) = distribution.support();
            if low <= 0.0 {
                let (k, fix) = if s.truncate.is_some() {
                    ("truncate", "raise its lower bound above 0")
                } else if key == "cov" {
                    (
                        key,
                        "use cov < 0.25, or truncate = [low, high] with low > 0",
                    )
                } else {
                    (key, "keep the factor above 0")
                };
                return Err((
                    k,
                    format!("draws down to a factor of {low} would make the value ≤ 0: {fix}"),
                ));
            }
        }
        Ok(distribution)
    }

    /// The smallest and largest value a draw can take.
    pub fn support(&self) -> (f64, f64) {
        let (low, high) = match self.shape {
            Shape::Normal { .. } => (f64::NEG_INFINITY, f64::INFINITY),
            Shape::Lognormal { .. } => (0.0, f64::INFINITY),
            Shape::Uniform { low, high } | Shape::Triangular { low, high, .. } => (low, high),
        };
        match self.truncation {
            Some([a, b]) => (low.max(a), high.min(b)),
            None => (low, high),
        }
    }

    /// The draw for a uniform number u in (0, 1).
    pub fn quantile(&self, u: f64) -> f64 {
        let [p0, p1] = self.probabilities;
        let p = p0 + u * (p1 - p0);
        let x = self.with_cdf(|d| d.inverse_cdf(p));
        let (low, high) = self.support();
        x.clamp(low, high)
    }

    fn cdf(&self, x: f64) -> f64 {
        self.with_cdf(|d| d.cdf(x))
    }

    /// `g` of the distribution's statrs form; the parameters were checked in `new`, so the
    /// constructors succeed (NaN otherwise).
    fn with_cdf(&self, g: impl Fn(&dyn ContinuousCDF<f64, f64>) -> f64) -> f64 {
        let value = match self.shape {
            Shape::Normal { mean, std } => Normal::new(mean, std).ok().map(|d| g(&d)),
            Shape::Lognormal { mu, sigma } => LogNormal::new(mu, sigma).ok().map(|d| g(&d)),
            Shape::Uniform { low, high } => Uniform::new(low, high).ok().map(|d| g(&d)),
            Shape::Triangular { low, mode, high } => {
                Triangular::new(low, high, mode).ok().map(|d| g(&d))
            }
        };
        value.unwrap_or(f64::NAN)
    }
}
