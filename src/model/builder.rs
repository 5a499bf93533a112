//! Validation of the raw model file into a [`Model`]: every number checked, every name unique,
//! every key named in the message that refuses it.

use super::schema::*;
use super::*;
use crate::error::{Error, Result};
use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use std::path::{Path, PathBuf};

pub(super) struct Builder<'a> {
    pub(super) file: &'a Path,
}

impl Builder<'_> {
    fn err(&self, key: impl Into<String>, message: impl Into<String>) -> Error {
        Error::model(self.file, key, message)
    }

    fn finite(&self, key: &str, v: f64) -> Result<f64> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("expected a finite number, found {v}")))
        }
    }

    fn positive(&self, key: &str, v: f64) -> Result<f64> {
        let v = self.finite(key, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("expected a number > 0, found {v}")))
        }
    }

    fn non_negative(&self, key: &str, v: f64) -> Result<f64> {
        let v = self.finite(key, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("expected a number ≥ 0, found {v}")))
        }
    }

    fn vector(&self, key: &str, v: [f64; 3]) -> Result<Vector3<f64>> {
        for (i, c) in v.iter().enumerate() {
            self.finite(&format!("{key}[{i}]"), *c)?;
        }
        Ok(Vector3::from(v))
    }

    fn unit_vector(&self, key: &str, v: [f64; 3]) -> Result<Vector3<f64>> {
        let v = self.vector(key, v)?;
        let n = v.norm();
        if n <= f64::MIN_POSITIVE || !n.is_finite() {
            return Err(self.err(key, "expected a direction, found a zero-length vector"));
        }
        Ok(v / n)
    }

    fn relative(&self, name: &str) -> PathBuf {
        self.file.parent().unwrap_or(Path::new(".")).join(name)
    }

    pub(super) fn build(&self, raw: ModelFile, sha256: String) -> Result<Model> {
        let units = self.units(&raw.units)?;
        let body = self.body(&raw.body)?;
        let damping = self.damping(raw.damping.as_ref())?;
        let mut isolators = Vec::new();
        for iso in &raw.isolator {
            isolators.push(self.isolator(iso, body.shape.as_ref())?);
        }
        if let Some(csv) = &raw.isolators {
            isolators.extend(self.isolators_csv(csv)?);
        }
        if isolators.is_empty() {
            return Err(self.err(
                "isolator",
                "expected at least one [[isolator]] (or `isolators = \"file.csv\"`)",
            ));
        }
        unique_names(isolators.iter().map(|i| i.name.as_str()))
            .map_err(|n| self.err("isolator.name", format!("duplicate isolator name \"{n}\"")))?;
        let mut points = Vec::new();
        for p in &raw.point {
            points.push(Point {
                name: self.name("point.name", &p.name)?,
                position: self.vector(&format!("point.{}.position", p.name), p.position)?,
            });
        }
        unique_names(std::iter::once("cg").chain(points.iter().map(|p| p.name.as_str()))).map_err(
            |n| {
                self.err(
                    "point.name",
                    format!("duplicate point name \"{n}\" (\"cg\" is reserved)"),
                )
            },
        )?;
        let mut excitations = Vec::new();
        for e in &raw.excitation {
            excitations.push(self.excitation(e, &units)?);
        }
        unique_names(excitations.iter().map(|e| e.name.as_str())).map_err(|n| {
            self.err(
                "excitation.name",
                format!("duplicate excitation name \"{n}\""),
            )
        })?;
        let frequencies = match raw.frequencies {
            None => Vec::new(),
            Some(f) => {
                let pieces = f.into_vec();
                let mut specs = Vec::new();
                for (i, piece) in pieces.iter().enumerate() {
                    let key = if pieces.len() == 1 {
                        "frequencies".to_string()
                    } else {
                        format!("frequencies[{i}]")
                    };
                    specs.push(self.frequencies(&key, piece)?);
                }
                specs
            }
        };
        self.grid_inside_tables(&frequencies, &excitations)?;
        let rms_rule = match raw.random.as_ref().and_then(|r| r.rms_rule.as_deref()) {
            None | Some("trapezoid") => RmsRule::Trapezoid,
            Some("loglog") => RmsRule::Loglog,
            Some(other) => {
                return Err(self.err(
                    "random.rms_rule",
                    format!("expected \"trapezoid\" or \"loglog\", found \"{other}\""),
                ));
            }
        };
        let numbering = raw
            .numbering
            .map(|n| self.numbering(n, &isolators, &points))
            .transpose()?;
        Ok(Model {
            title: raw.title,
            units,
            body,
            damping,
            isolators,
            points,
            excitations,
            frequencies,
            rms_rule,
            uncertainty: raw.uncertainty,
            numbering,
            source: Source {
                path: self.file.to_path_buf(),
                sha256,
            },
        })
    }

    /// The deck numbering: every isolator and point it names must be the model's, and a grid's
    /// axes must be orthonormal.
    fn numbering(
        &self,
        n: NumberingFile,
        isolators: &[Isolator],
        points: &[Point],
    ) -> Result<Numbering> {
        let mut grids = Vec::new();
        for g in &n.grid {
            let key = format!("numbering.grid.{}", g.id);
            let position = self.vector(&format!("{key}.position"), g.position)?;
            let axes = match g.axes {
                None => Matrix3::identity(),
                Some(rows) => {
                    let columns = rows.map(Vector3::from);
                    let axes = Matrix3::from_columns(&columns);
                    let error = (axes.transpose() * axes - Matrix3::identity()).amax();
                    if error.is_nan() || error > 1e-9 {
                        return Err(self.err(
                            format!("{key}.axes"),
                            format!("expected three orthonormal axes; |AᵀA − I| = {error:.3e}"),
                        ));
                    }
                    axes
                }
            };
            grids.push(NumberedGrid {
                id: g.id,
                position,
                axes,
            });
        }
        for i in &n.isolator {
            if !isolators.iter().any(|m| m.name == i.name) {
                return Err(self.err(
                    "numbering.isolator.name",
                    format!("\"{}\" is not an isolator of the model", i.name),
                ));
            }
        }
        for p in &n.point {
            if !points.iter().any(|m| m.name == p.name) {
                return Err(self.err(
                    "numbering.point.name",
                    format!("\"{}\" is not a point of the model", p.name),
                ));
            }
        }
        Ok(Numbering {
            deck: n.deck,
            sha256: n.sha256,
            grids,
            isolators: n
                .isolator
                .into_iter()
                .map(|i| NumberedIsolator {
                    name: i.name,
                    body_grid: i.body_grid,
                    ground_grid: i.ground_grid,
                    elements: i.elements,
                })
                .collect(),
            points: n
                .point
                .into_iter()
                .map(|p| NumberedPoint {
                    name: p.name,
                    grid: p.grid,
                })
                .collect(),
        })
    }

    fn name(&self, key: &str, name: &str) -> Result<String> {
        let ok = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c));
        if ok {
            Ok(name.to_string())
        } else {
            Err(self.err(
                key,
                format!("expected a name of letters, digits, '-', '_' or '.', found \"{name}\""),
            ))
        }
    }

    fn units(&self, u: &UnitsFile) -> Result<Units> {
        let length = Length::parse(&u.length).ok_or_else(|| {
            self.err(
                "units.length",
                format!("expected \"mm\", \"m\" or \"in\", found \"{}\"", u.length),
            )
        })?;
        let mass = Mass::parse(&u.mass).ok_or_else(|| {
            self.err(
                "units.mass",
                format!(
                    "expected \"Mg\", \"kg\" or \"lbf-s2/in\", found \"{}\"",
                    u.mass
                ),
            )
        })?;
        if u.time != "s" {
            return Err(self.err(
                "units.time",
                format!("expected \"s\", found \"{}\"", u.time),
            ));
        }
        let gravity = match u.gravity {
            Some(g) => self.positive("units.gravity", g)?,
            None => length.standard_gravity(),
        };
        Ok(Units {
            length,
            mass,
            time: u.time.clone(),
            gravity,
        })
    }

    fn body(&self, b: &BodyFile) -> Result<Body> {
        let mass = self.positive("body.mass", b.mass)?;
        let shape = match &b.shape {
            None => None,
            Some(s) => Some(self.shape(s)?),
        };
        let cg = match (&b.cg, &shape) {
            (CgFile::At(v), _) => self.vector("body.cg", *v)?,
            (CgFile::Named(n), Some(s)) if n == "centroid" => s.origin + s.centroid_offset(),
            (CgFile::Named(n), None) if n == "centroid" => {
                return Err(self.err("body.cg", "cg = \"centroid\" needs a `shape`"));
            }
            (CgFile::Named(n), _) => {
                return Err(self.err(
                    "body.cg",
                    format!("expected [x, y, z] or \"centroid\", found \"{n}\""),
                ));
            }
        };
        let inertia = match (&b.inertia, &shape) {
            (Some(_), Some(_)) => {
                return Err(self.err("body.inertia", "give either `inertia` or `shape`, not both"));
            }
            (None, None) => {
                return Err(self.err("body.inertia", "missing: give `inertia` or `shape`"));
            }
            (Some(i), None) => Inertia {
                xx: self.finite("body.inertia.xx", i.xx)?,
                yy: self.finite("body.inertia.yy", i.yy)?,
                zz: self.finite("body.inertia.zz", i.zz)?,
                xy: self.finite("body.inertia.xy", i.xy)?,
                xz: self.finite("body.inertia.xz", i.xz)?,
                yz: self.finite("body.inertia.yz", i.yz)?,
            },
            (None, Some(s)) => {
                let p = s.principal_moments(mass);
                Inertia {
                    xx: p.x,
                    yy: p.y,
                    zz: p.z,
                    xy: 0.0,
                    xz: 0.0,
                    yz: 0.0,
                }
            }
        };
        let key = if shape.is_some() {
            "body.shape"
        } else {
            "body.inertia"
        };
        self.check_inertia(key, &inertia)?;
        Ok(Body {
            mass,
            cg,
            inertia,
            shape,
        })
    }

    fn check_inertia(&self, key: &str, inertia: &Inertia) -> Result<()> {
        let eig = SymmetricEigen::new(inertia.tensor());
        let mut p: Vec<f64> = eig.eigenvalues.iter().copied().collect();
        p.sort_by(f64::total_cmp);
        let scale = p[2].abs().max(f64::MIN_POSITIVE);
        if p[0] <= 1e-12 * scale {
            return Err(self.err(
                key,
                format!(
                    "the inertia tensor is not positive definite (principal moments {:.6e}, {:.6e}, {:.6e}); \
                     a rigid body on isolators needs rotary inertia about every axis",
                    p[0], p[1], p[2]
                ),
            ));
        }
        // Each principal moment ≤ the sum of the other two (equality for a thin plate).
        if p[0] + p[1] < p[2] * (1.0 - 1e-9) {
            return Err(self.err(
                key,
                format!(
                    "the principal moments {:.6e}, {:.6e}, {:.6e} break the triangle inequality \
                     (I1 + I2 ≥ I3): no physical body has them",
                    p[0], p[1], p[2]
                ),
            ));
        }
        Ok(())
    }

    fn shape(&self, s: &ShapeFile) -> Result<Shape> {
        let kind = ShapeKind::parse(&s.kind).ok_or_else(|| {
            let names: Vec<&str> = ShapeKind::ALL.iter().map(|(n, _, _)| *n).collect();
            self.err(
                "body.shape.kind",
                format!("expected one of {}, found \"{}\"", names.join(", "), s.kind),
            )
        })?;
        let axis = match s.axis.as_deref() {
            None | Some("z") => 2,
            Some("x") => 0,
            Some("y") => 1,
            Some(other) => {
                return Err(self.err(
                    "body.shape.axis",
                    format!("expected \"x\", \"y\" or \"z\", found \"{other}\""),
                ));
            }
        };
        let origin = self.vector("body.shape.origin", s.origin.unwrap_or([0.0; 3]))?;
        let shape = Shape {
            kind,
            dimensions: s.dimensions.clone(),
            origin,
            axis,
        };
        shape
            .check_dimensions()
            .map_err(|m| self.err("body.shape.dimensions", m))?;
        Ok(shape)
    }

    fn damping(&self, d: Option<&DampingFile>) -> Result<Damping> {
        let Some(d) = d else {
            return Ok(Damping::default());
        };
        let modal_ratio = match &d.modal_ratio {
            None => None,
            Some(z) => {
                let z = z.clone().into_vec();
                if z.is_empty() {
                    return Err(self.err(
                        "damping.modal_ratio",
                        "expected a ratio or a non-empty list of ratios",
                    ));
                }
                for (i, v) in z.iter().enumerate() {
                    let key = format!("damping.modal_ratio[{i}]");
                    let v = self.non_negative(&key, *v)?;
                    if v >= 1.0 {
                        return Err(self.err(
                            key,
                            format!("expected a ratio of critical damping < 1, found {v}"),
                        ));
                    }
                }
                Some(z)
            }
        };
        let rayleigh = match &d.rayleigh {
            None => None,
            Some(r) => Some((
                self.non_negative("damping.rayleigh.alpha", r.alpha)?,
                self.non_negative("damping.rayleigh.beta", r.beta)?,
            )),
        };
        let structural = match d.structural {
            None => None,
            Some(g) => Some(self.non_negative("damping.structural", g)?),
        };
        Ok(Damping {
            modal_ratio,
            rayleigh,
            structural,
        })
    }

    fn isolator(&self, iso: &IsolatorFile, shape: Option<&Shape>) -> Result<Isolator> {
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
        self.isolator_from_parts(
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
        )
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
        })
    }

    fn isolators_csv(&self, name: &str) -> Result<Vec<Isolator>> {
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

    fn excitation(&self, e: &ExcitationFile, units: &Units) -> Result<Excitation> {
        let name = self.name("excitation.name", &e.name)?;
        let key = |k: &str| format!("excitation.{name}.{k}");
        let direction = self.unit_vector(&key("direction"), e.direction)?;
        let (unit, to_model) = match e.asd.unit.as_deref() {
            None | Some("g2/Hz") => (AsdUnit::GSquaredPerHz, units.gravity * units.gravity),
            Some("accel2/Hz") => (AsdUnit::ModelUnits, 1.0),
            Some(other) => {
                return Err(self.err(
                    key("asd.unit"),
                    format!("expected \"g2/Hz\" or \"accel2/Hz\", found \"{other}\""),
                ));
            }
        };
        let points = match (&e.asd.points, &e.asd.csv, &e.asd.profile) {
            (Some(p), None, None) => p.clone(),
            (None, Some(csv), None) => self.asd_csv(&key("asd.csv"), csv)?,
            (None, None, Some(profile)) => PROFILES
                .iter()
                .find(|(n, _)| n == profile)
                .map(|(_, p)| p.to_vec())
                .ok_or_else(|| {
                    let names: Vec<&str> = PROFILES.iter().map(|(n, _)| *n).collect();
                    self.err(
                        key("asd.profile"),
                        format!("expected one of {}, found \"{profile}\"", names.join(", ")),
                    )
                })?,
            _ => {
                return Err(self.err(
                    key("asd"),
                    "expected exactly one of `points`, `csv` or `profile`",
                ));
            }
        };
        if points.is_empty() {
            return Err(self.err(
                key("asd.points"),
                "expected at least one [frequency, level] pair",
            ));
        }
        for (i, [f, y]) in points.iter().enumerate() {
            self.positive(&key(&format!("asd.points[{i}] frequency")), *f)?;
            self.positive(&key(&format!("asd.points[{i}] level")), *y)?;
        }
        if let Some(i) = points.windows(2).position(|w| w[1][0] <= w[0][0]) {
            return Err(self.err(
                key(&format!("asd.points[{}]", i + 1)),
                format!(
                    "frequencies must strictly increase: {} Hz follows {} Hz",
                    points[i + 1][0],
                    points[i][0]
                ),
            ));
        }
        let extrapolate = match e.asd.extrapolate.as_deref() {
            None | Some("error") => Extrapolation::Error,
            Some("hold") => Extrapolation::Hold,
            Some("slope") => Extrapolation::Slope,
            Some(other) => {
                return Err(self.err(
                    key("asd.extrapolate"),
                    format!("expected \"error\", \"hold\" or \"slope\", found \"{other}\""),
                ));
            }
        };
        let duration_s = e
            .duration_s
            .map(|d| self.positive(&key("duration_s"), d))
            .transpose()?;
        Ok(Excitation {
            name,
            direction,
            asd: Asd {
                unit,
                points,
                extrapolate,
                to_model,
            },
            duration_s,
        })
    }

    fn asd_csv(&self, key: &str, name: &str) -> Result<Vec<[f64; 2]>> {
        let path = self.relative(name);
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_path(&path)
            .map_err(|e| self.err(key, format!("cannot read {}: {e}", path.display())))?;
        let mut out = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| self.err(key, format!("{}: {e}", path.display())))?;
            let line = record.position().map_or(0, |p| p.line());
            let pair: Vec<Option<f64>> = record.iter().map(|s| s.parse::<f64>().ok()).collect();
            match pair.as_slice() {
                [Some(f), Some(y)] => out.push([*f, *y]),
                // A header line of words is allowed before the first pair.
                [None, None] if out.is_empty() => {}
                _ => {
                    return Err(Error::model(
                        &path,
                        format!("line {line}"),
                        "expected two numbers: frequency in Hz, level".to_string(),
                    ));
                }
            }
        }
        Ok(out)
    }

    fn frequencies(&self, key: &str, f: &FrequenciesFile) -> Result<FrequencySpec> {
        let k = |s: &str| format!("{key}.{s}");
        let spacing = match (f.spacing.as_deref(), &f.list) {
            (None, Some(_)) => "list",
            (None, None) => "linear",
            (Some(s), _) => s,
        };
        let allowed: &[&str] = match spacing {
            "linear" => &["start", "stop", "step"],
            "log" => &["start", "stop", "points"],
            "modal" => &["start", "stop", "spread", "points_per_mode"],
            "list" => &["list"],
            other => {
                return Err(self.err(
                    k("spacing"),
                    format!(
                        "expected \"linear\", \"log\", \"modal\" or \"list\", found \"{other}\""
                    ),
                ));
            }
        };
        let given = [
            ("start", f.start.is_some()),
            ("stop", f.stop.is_some()),
            ("step", f.step.is_some()),
            ("points", f.points.is_some()),
            ("list", f.list.is_some()),
            ("spread", f.spread.is_some()),
            ("points_per_mode", f.points_per_mode.is_some()),
        ];
        for (name, present) in given {
            if present && !allowed.contains(&name) {
                return Err(self.err(
                    k(name),
                    format!(
                        "not used by spacing \"{spacing}\" (it takes {})",
                        allowed.join(", ")
                    ),
                ));
            }
        }
        let need = |name: &str, v: Option<f64>| -> Result<f64> {
            let v = v.ok_or_else(|| {
                self.err(k(name), format!("missing: spacing \"{spacing}\" needs it"))
            })?;
            self.positive(&k(name), v)
        };
        let range = || -> Result<(f64, f64)> {
            let (start, stop) = (need("start", f.start)?, need("stop", f.stop)?);
            if stop < start {
                return Err(self.err(
                    k("stop"),
                    format!("expected stop ≥ start ({start}), found {stop}"),
                ));
            }
            Ok((start, stop))
        };
        Ok(match spacing {
            "linear" => {
                let (start, stop) = range()?;
                let step = need("step", f.step)?;
                if (stop - start) / step > 1e7 {
                    return Err(self.err(
                        k("step"),
                        format!("{step} gives more than 10 million frequencies"),
                    ));
                }
                FrequencySpec::Linear { start, stop, step }
            }
            "log" => {
                let (start, stop) = range()?;
                let points = f
                    .points
                    .ok_or_else(|| self.err(k("points"), "missing: spacing \"log\" needs it"))?;
                if !(2..=10_000_000).contains(&points) {
                    return Err(self.err(
                        k("points"),
                        format!("expected 2 to 10 000 000 points, found {points}"),
                    ));
                }
                FrequencySpec::Log {
                    start,
                    stop,
                    points,
                }
            }
            "modal" => {
                let (start, stop) = range()?;
                let spread = need("spread", Some(f.spread.unwrap_or(0.1)))?;
                if spread >= 1.0 {
                    return Err(self.err(
                        k("spread"),
                        format!("expected a fraction < 1, found {spread}"),
                    ));
                }
                let points_per_mode = f.points_per_mode.unwrap_or(21);
                if points_per_mode == 0 || points_per_mode > 100_000 {
                    return Err(self.err(
                        k("points_per_mode"),
                        format!("expected 1 to 100 000, found {points_per_mode}"),
                    ));
                }
                FrequencySpec::Modal {
                    start,
                    stop,
                    spread,
                    points_per_mode,
                }
            }
            _ => {
                let values = f.list.clone().unwrap_or_default();
                if values.is_empty() {
                    return Err(self.err(k("list"), "expected at least one frequency"));
                }
                for (i, v) in values.iter().enumerate() {
                    self.positive(&format!("{key}.list[{i}]"), *v)?;
                }
                FrequencySpec::List { values }
            }
        })
    }

    /// Every analysis frequency must lie inside every ASD table unless that table extrapolates.
    fn grid_inside_tables(
        &self,
        specs: &[FrequencySpec],
        excitations: &[Excitation],
    ) -> Result<()> {
        let bounds = specs.iter().map(|s| match s {
            FrequencySpec::Linear { start, .. } | FrequencySpec::Log { start, .. } => {
                let f = s.frequencies(&[]);
                (*start, *f.last().unwrap_or(start))
            }
            FrequencySpec::Modal { start, stop, .. } => (*start, *stop),
            FrequencySpec::List { values } => (
                values.iter().copied().fold(f64::INFINITY, f64::min),
                values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ),
        });
        let (lo, hi) = bounds.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (c, d)| {
            (a.min(c), b.max(d))
        });
        if !lo.is_finite() {
            return Ok(());
        }
        for e in excitations
            .iter()
            .filter(|e| e.asd.extrapolate == Extrapolation::Error)
        {
            let (f0, f1) = e.asd.range();
            if lo < f0 || hi > f1 {
                return Err(self.err(
                    format!("excitation.{}.asd", e.name),
                    format!(
                        "the analysis grid spans {lo} to {hi} Hz but the table covers {f0} to {f1} Hz; \
                         extend the table or set `extrapolate = \"hold\"` or `\"slope\"`"
                    ),
                ));
            }
        }
        Ok(())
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

fn unique_names<'a>(names: impl Iterator<Item = &'a str>) -> std::result::Result<(), String> {
    let mut seen = std::collections::BTreeSet::new();
    for n in names {
        if !seen.insert(n) {
            return Err(n.to_string());
        }
    }
    Ok(())
}
