//! The base excitations: a direction and an ASD table, given inline, from a CSV file or by the
//! name of a standard profile.

use super::Builder;
use crate::error::Result;
use crate::model::schema::ExcitationFile;
use crate::model::*;

impl Builder<'_> {
    pub(super) fn excitation(&self, e: &ExcitationFile, units: &Units) -> Result<Excitation> {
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
        let duration_s = self.optional_positive(&key("duration_s"), e.duration_s)?;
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
        let table = self.pairs_csv(key, name, "frequency in Hz, level")?;
        Ok(table.rows.into_iter().map(|(_, pair)| pair).collect())
    }
}
