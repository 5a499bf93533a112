//! The isolators: position, spring axes and stiffnesses, from `[[isolator]]` tables or a CSV file.

use super::Builder;
use crate::error::{Error, Result};
use crate::model::schema::{IsolatorFile, PqrFile};
use crate::model::*;
use nalgebra::{Matrix3, Vector3};

impl Builder<'_> {
    pub(super) fn isolator(&self, iso: &IsolatorFile, shape: Option<&Shape>) -> Result<Isolator> {
        let name = self.name("isolator.name", &iso.name)?;
        let key = |k: &str| format!("isolator.{name}.{k}");
        let position = match (iso.position, iso.natural, shape) {
            (Some(p), None, _) => p,
            (None, Some(n), Some(s)) if s.kind != ShapeKind::Point => {
                self.vector(&key("natural"), n)?;
                s.natural_point(n).into()
            }
            (None, Some(_), _) => {
                return Err(self.err(
                    key("natural"),
                    "natural coordinates need a solid `body.shape` to be relative to",
                ));
            }
            (Some(_), Some(_), _) => {
                return Err(self.err(
                    key("natural"),
                    "give either `position` or `natural`, not both",
                ));
            }
            (None, None, _) => {
                return Err(self.err(key("position"), "missing: give `position` or `natural`"));
            }
        };
        let s = &iso.stiffness;
        let stiffness = match (s.axial, s.radial, s.p, s.q, s.r) {
            (Some(a), Some(r), None, None, None) => [a, r, r],
            (None, None, Some(p), Some(q), Some(r)) => [p, q, r],
            _ => {
                return Err(self.err(
                    key("stiffness"),
                    "expected { axial = …, radial = … } or { p = …, q = …, r = … }",
                ));
            }
        };
        let rotational = [s.rp, s.rq, s.rr].map(|k| k.unwrap_or(0.0));
        let damping = iso.damping.as_ref().map(|d| [d.p, d.q, d.r]);
        let mut isolator = self.isolator_from_parts(
            &name,
            &key,
            Springs {
                position,
                axial: iso.axial,
                radial: iso.radial,
                stiffness,
                rotational,
                damping,
            },
        )?;
        let limit = |k: &str, v: Option<&PqrFile>| -> Result<Option<[f64; 3]>> {
            let Some(v) = v else { return Ok(None) };
            let values = [v.p, v.q, v.r];
            for (i, axis) in ["p", "q", "r"].iter().enumerate() {
                self.positive(&key(&format!("{k}.{axis}")), values[i])?;
            }
            Ok(Some(values))
        };
        isolator.rated_load = limit("rated_load", iso.rated_load.as_ref())?;
        isolator.allowed_deflection = limit("allowed_deflection", iso.allowed_deflection.as_ref())?;
        Ok(isolator)
    }

    fn isolator_from_parts(
        &self,
        name: &str,
        key: &dyn Fn(&str) -> String,
        springs: Springs,
    ) -> Result<Isolator> {
        let Springs {
            position,
            axial,
            radial,
            stiffness,
            rotational,
            damping,
        } = springs;
        let position = self.vector(&key("position"), position)?;
        let p = self.unit_vector(&key("axial"), axial)?;
        for (i, k) in ["p", "q", "r"].iter().enumerate() {
            self.non_negative(&key(&format!("stiffness.{k}")), stiffness[i])?;
            self.non_negative(&key(&format!("stiffness.r{k}")), rotational[i])?;
        }
        if let Some(c) = damping {
            for (i, k) in ["p", "q", "r"].iter().enumerate() {
                self.non_negative(&key(&format!("damping.{k}")), c[i])?;
            }
        }
        let q = match radial {
            Some(r) => {
                let q = self.unit_vector(&key("radial"), r)?;
                let dot = p.dot(&q);
                if dot.abs() > 1e-6 {
                    return Err(self.err(
                        key("radial"),
                        format!("expected a radial axis perpendicular to the axial one; |p·q| = {:.3e} > 1e-6", dot.abs()),
                    ));
                }
                q
            }
            None if stiffness[1] == stiffness[2] => default_radial(&p),
            None => {
                return Err(self.err(
                    key("radial"),
                    "missing: the radial stiffnesses q and r differ, so the q axis must be given",
                ));
            }
        };
        let r = p.cross(&q).normalize();
        Ok(Isolator {
            name: name.to_string(),
            position,
            axes: Matrix3::from_columns(&[p, q, r]),
            stiffness,
            rotational,
            damping,
            rated_load: None,
            allowed_deflection: None,
        })
    }

    pub(super) fn isolators_csv(&self, name: &str) -> Result<Vec<Isolator>> {
        let path = self.relative(name);
        let csv_err = |line: u64, m: String| Error::Model {
            file: path.clone(),
            key: format!("line {line}"),
            message: m,
        };
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_path(&path)
            .map_err(|e| {
                Error::model(
                    self.file,
                    "isolators",
                    format!("cannot read {}: {e}", path.display()),
                )
            })?;
        let headers = reader
            .headers()
            .map_err(|e| csv_err(1, e.to_string()))?
            .clone();
        let required = ["name", "x", "y", "z", "px", "py", "pz", "kp", "kq", "kr"];
        let optional = ["qx", "qy", "qz", "krp", "krq", "krr", "cp", "cq", "cr"];
        let known = [&required[..], &optional[..]].concat();
        for h in headers.iter() {
            if !known.contains(&h) {
                return Err(csv_err(
                    1,
                    format!("unknown column \"{h}\"; expected {}", known.join(",")),
                ));
            }
        }
        for r in required {
            if !headers.iter().any(|h| h == r) {
                return Err(csv_err(
                    1,
                    format!("missing column \"{r}\"; expected {}", known.join(",")),
                ));
            }
        }
        let mut out = Vec::new();
        for record in reader.records() {
            let record =
                record.map_err(|e| csv_err(e.position().map_or(0, |p| p.line()), e.to_string()))?;
            let line = record.position().map_or(0, |p| p.line());
            let field = |col: &str| -> Option<&str> {
                headers
                    .iter()
                    .position(|h| h == col)
                    .and_then(|i| record.get(i))
                    .filter(|s| !s.is_empty())
            };
            let number = |col: &str| -> Result<Option<f64>> {
                field(col)
                    .map(|s| {
                        s.parse::<f64>().map_err(|_| {
                            csv_err(
                                line,
                                format!("column {col}: expected a number, found \"{s}\""),
                            )
                        })
                    })
                    .transpose()
            };
            let need = |col: &str| -> Result<f64> {
                number(col)?.ok_or_else(|| csv_err(line, format!("column {col}: missing value")))
            };
            let triple = |cols: [&str; 3]| -> Result<Option<[f64; 3]>> {
                let v = [number(cols[0])?, number(cols[1])?, number(cols[2])?];
                match v {
                    [Some(a), Some(b), Some(c)] => Ok(Some([a, b, c])),
                    [None, None, None] => Ok(None),
                    _ => Err(csv_err(
                        line,
                        format!("columns {}: give all three or none", cols.join(",")),
                    )),
                }
            };
            let name =
                field("name").ok_or_else(|| csv_err(line, "column name: missing value".into()))?;
            let name = self.name(&format!("{} line {line}: name", path.display()), name)?;
            let key = |k: &str| format!("isolator.{name}.{k} ({} line {line})", path.display());
            let springs = Springs {
                position: [need("x")?, need("y")?, need("z")?],
                axial: [need("px")?, need("py")?, need("pz")?],
                radial: triple(["qx", "qy", "qz"])?,
                stiffness: [need("kp")?, need("kq")?, need("kr")?],
                rotational: triple(["krp", "krq", "krr"])?.unwrap_or([0.0; 3]),
                damping: triple(["cp", "cq", "cr"])?,
            };
            out.push(self.isolator_from_parts(&name, &key, springs)?);
        }
        Ok(out)
    }
}

/// An isolator as the file gives it, before validation.
struct Springs {
    position: [f64; 3],
    axial: [f64; 3],
    radial: Option<[f64; 3]>,
    stiffness: [f64; 3],
    rotational: [f64; 3],
    damping: Option<[f64; 3]>,
}

/// The q axis when the model leaves it free: the basic axis least aligned with p, made
/// perpendicular to p. For p along z this is x, so r = p × q is y.
fn default_radial(p: &Vector3<f64>) -> Vector3<f64> {
    let mut best = 0;
    for i in 1..3 {
        if p[i].abs() < p[best].abs() {
            best = i;
        }
    }
    let e = Vector3::ith(best, 1.0);
    (e - p * p.dot(&e)).normalize()
}
