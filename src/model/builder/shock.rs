//! The shock pulses and the sustained load factors: every duration, peak and table point checked,
//! each refusal naming its key.

use super::Builder;
use crate::error::{Error, Result};
use crate::model::schema::{ShockFile, SrsFile, SustainedFile};
use crate::model::*;

impl Builder<'_> {
    pub(super) fn shock(&self, s: &ShockFile, units: &Units) -> Result<Shock> {
        let name = self.name("shock.name", &s.name)?;
        let key = |k: &str| format!("shock.{name}.{k}");
        let direction = self.unit_vector(&key("direction"), s.direction)?;
        let pulse = self.pulse(s, &key, units)?;
        let window_s = self.optional_positive(&key("window_s"), s.window_s)?;
        if let Some(w) = window_s
            && w < pulse.duration_s
        {
            return Err(self.err(
                key("window_s"),
                format!(
                    "expected a window at least as long as the pulse ({} s), found {w} s",
                    pulse.duration_s
                ),
            ));
        }
        let srs = self.srs(s.srs.as_ref(), &key)?;
        Ok(Shock {
            name,
            direction,
            pulse,
            window_s,
            srs,
        })
    }

    fn pulse(&self, s: &ShockFile, key: &dyn Fn(&str) -> String, units: &Units) -> Result<Pulse> {
        let p = &s.pulse;
        let shape = PulseShape::parse(&p.shape).ok_or_else(|| {
            self.err(
                key("pulse.shape"),
                format!(
                    "expected one of {}, found \"{}\"",
                    PulseShape::NAMES.join(", "),
                    p.shape
                ),
            )
        })?;
        let to_model = self.acceleration_unit(&key("pulse.unit"), p.unit.as_deref(), units)?;
        let unused = |k: &str, given: bool| -> Result<()> {
            if given {
                Err(self.err(
                    key(&format!("pulse.{k}")),
                    format!("not read by a {} pulse; remove it", p.shape),
                ))
            } else {
                Ok(())
            }
        };
        if shape != PulseShape::Trapezoid {
            unused("rise_ms", p.rise_ms.is_some())?;
            unused("fall_ms", p.fall_ms.is_some())?;
        }
        if shape == PulseShape::Table {
            unused("peak", p.peak.is_some())?;
            unused("duration_ms", p.duration_ms.is_some())?;
            let file = p.file.as_deref().ok_or_else(|| {
                self.err(key("pulse.file"), "missing: a table pulse needs `file`")
            })?;
            let points = self.pulse_table(&key("pulse.file"), file, to_model)?;
            let segments: Vec<Segment> = points
                .windows(2)
                .map(|w| Segment::Linear {
                    t0: w[0][0],
                    t1: w[1][0],
                    a0: w[0][1],
                    a1: w[1][1],
                })
                .collect();
            let peak = points.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
            return Ok(Pulse {
                shape,
                peak,
                duration_s: points[points.len() - 1][0],
                segments,
            });
        }
        unused("file", p.file.is_some())?;
        let peak = p
            .peak
            .ok_or_else(|| self.err(key("pulse.peak"), "missing: the pulse's peak acceleration"))?;
        let peak = self.positive(&key("pulse.peak"), peak)? * to_model;
        let ms = |k: &str, v: Option<f64>| -> Result<f64> {
            let v = v.ok_or_else(|| {
                self.err(
                    key(&format!("pulse.{k}")),
                    format!("missing: a {} pulse needs `{k}`", p.shape),
                )
            })?;
            Ok(self.positive(&key(&format!("pulse.{k}")), v)? / 1000.0)
        };
        let t = ms("duration_ms", p.duration_ms)?;
        let segments = match shape {
            PulseShape::HalfSine => vec![Segment::HalfSine {
                t0: 0.0,
                t1: t,
                peak,
            }],
            PulseShape::TerminalPeakSawtooth => vec![Segment::Linear {
                t0: 0.0,
                t1: t,
                a0: 0.0,
                a1: peak,
            }],
            PulseShape::InitialPeakSawtooth => vec![Segment::Linear {
                t0: 0.0,
                t1: t,
                a0: peak,
                a1: 0.0,
            }],
            PulseShape::Trapezoid => {
                let rise = ms("rise_ms", p.rise_ms)?;
                let fall = ms("fall_ms", p.fall_ms)?;
                let hold = t - rise - fall;
                if hold < 0.0 {
                    return Err(self.err(
                        key("pulse.duration_ms"),
                        format!(
                            "expected a duration of at least rise_ms + fall_ms = {} ms, found {} ms",
                            (rise + fall) * 1000.0,
                            t * 1000.0
                        ),
                    ));
                }
                let mut pieces = vec![Segment::Linear {
                    t0: 0.0,
                    t1: rise,
                    a0: 0.0,
                    a1: peak,
                }];
                if hold > 0.0 {
                    pieces.push(Segment::Linear {
                        t0: rise,
                        t1: rise + hold,
                        a0: peak,
                        a1: peak,
                    });
                }
                pieces.push(Segment::Linear {
                    t0: rise + hold,
                    t1: t,
                    a0: peak,
                    a1: 0.0,
                });
                pieces
            }
            PulseShape::Table => unreachable!("returned above"),
        };
        Ok(Pulse {
            shape,
            peak,
            duration_s: t,
            segments,
        })
    }

    /// "g" (default) or "accel": the factor to the model's acceleration unit.
    fn acceleration_unit(&self, key: &str, unit: Option<&str>, units: &Units) -> Result<f64> {
        match unit {
            None | Some("g") => Ok(units.gravity),
            Some("accel") => Ok(1.0),
            Some(other) => Err(self.err(
                key,
                format!("expected \"g\" or \"accel\", found \"{other}\""),
            )),
        }
    }

    fn pulse_table(&self, key: &str, name: &str, to_model: f64) -> Result<Vec<[f64; 2]>> {
        let table = self.pairs_csv(key, name, "time in s, acceleration")?;
        let path = &table.path;
        let mut out: Vec<[f64; 2]> = Vec::new();
        for &(line, [t, a]) in &table.rows {
            let at_line = |m: String| Error::model(path, format!("line {line}"), m);
            if let Some(last) = out.last() {
                if t <= last[0] {
                    return Err(at_line(format!(
                        "times must strictly increase: {t} s follows {} s",
                        last[0]
                    )));
                }
            } else if t != 0.0 {
                return Err(at_line(format!(
                    "expected the table to start at time 0, found {t} s"
                )));
            }
            out.push([t, a * to_model]);
        }
        if out.len() < 2 {
            return Err(self.err(
                key,
                format!(
                    "{}: expected at least two (time, acceleration) rows",
                    path.display()
                ),
            ));
        }
        Ok(out)
    }

    fn srs(&self, s: Option<&SrsFile>, key: &dyn Fn(&str) -> String) -> Result<SrsSpec> {
        let d = SrsSpec::default();
        let Some(s) = s else { return Ok(d) };
        let q = self.optional_positive(&key("srs.q"), s.q)?.unwrap_or(d.q);
        if q <= 0.5 {
            return Err(self.err(
                key("srs.q"),
                format!("expected Q > 0.5 (an underdamped filter), found {q}"),
            ));
        }
        let octave_fraction = s.octave_fraction.unwrap_or(d.octave_fraction);
        if !(1..=48).contains(&octave_fraction) {
            return Err(self.err(
                key("srs.octave_fraction"),
                format!("expected 1 to 48 (12 for 1/12 octave), found {octave_fraction}"),
            ));
        }
        let min_hz = self
            .optional_positive(&key("srs.min_hz"), s.min_hz)?
            .unwrap_or(d.min_hz);
        let max_hz = self
            .optional_positive(&key("srs.max_hz"), s.max_hz)?
            .unwrap_or(d.max_hz);
        if max_hz <= min_hz {
            return Err(self.err(
                key("srs.max_hz"),
                format!("expected max_hz > min_hz = {min_hz}, found {max_hz}"),
            ));
        }
        Ok(SrsSpec {
            q,
            octave_fraction,
            min_hz,
            max_hz,
        })
    }

    pub(super) fn sustained(&self, s: &SustainedFile, units: &Units) -> Result<Sustained> {
        let name = self.name("sustained.name", &s.name)?;
        let key = |k: &str| format!("sustained.{name}.{k}");
        let to_model = self.acceleration_unit(
            &key("acceleration.unit"),
            s.acceleration.unit.as_deref(),
            units,
        )?;
        let value = self.vector(&key("acceleration.value"), s.acceleration.value)?;
        if value.norm() == 0.0 {
            return Err(self.err(
                key("acceleration.value"),
                "expected a load factor, found a zero vector",
            ));
        }
        Ok(Sustained {
            name,
            acceleration: value * to_model,
        })
    }
}
