//! Acceptance limits. Two presets: `identical-model` for the same model in two codes (the paper's
//! 0.0 % bar) and `test-analysis` for the looser test–analysis correlation practice. A TOML file
//! may start from a preset and override any limit.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Tolerances {
    pub name: String,
    /// |f_FE − f_native| / f_native, in per cent.
    pub frequency_pct: f64,
    /// Minimum MAC of a paired mode (of the subspace, inside a repeated root).
    pub mac_min: f64,
    /// Minimum diagonal of the cross-orthogonality Φ_nativeᵀ M Φ_FE (absolute value).
    pub cross_orthogonality_diagonal_min: f64,
    /// Maximum off-diagonal of the cross-orthogonality (absolute value).
    pub cross_orthogonality_off_diagonal_max: f64,
    /// |RMS_FE − RMS_native| / RMS_native, in per cent.
    pub rms_pct: f64,
    /// Maximum |10·log10(PSD_FE / PSD_native)|, in dB, over the frequencies where the curve is
    /// within `psd_dynamic_range_db` of its peak; and of the mean square of each 1/3-octave band
    /// holding at least `psd_band_share` of the whole.
    pub psd_db: f64,
    /// How far below its own peak a PSD is compared dB by dB; lower values are round-off.
    pub psd_dynamic_range_db: f64,
    /// The share of the mean square (0…1) a 1/3-octave band must hold to be compared.
    pub psd_band_share: f64,
    /// |generalised mass − 1| for mass-normalised FE shapes.
    pub generalized_mass: f64,
    /// Relative difference of the grid point weight generator's mass and inertia to the model's.
    pub mass_properties: f64,
    /// A sustained load's static deflection or isolator force, FE − native, relative to the
    /// largest of its kind in the load, in per cent.
    pub static_pct: f64,
    /// A shock response's peak |value|, FE − native, relative to the native peak, in per cent.
    pub shock_peak_pct: f64,
    /// The time of that peak, FE − native, in per cent of the pulse's duration (judged only
    /// where the next-highest peak is lower by more than the peak's floor).
    pub shock_time_pct: f64,
    /// The largest |FE − native| over the history at the FE's output times, relative to the
    /// native peak, in per cent.
    pub shock_history_pct: f64,
    /// Maximum |20·log10(SRS_FE / SRS_native)| over the model's SRS band, in dB.
    pub shock_srs_db: f64,
}

impl Tolerances {
    pub const PRESETS: [&'static str; 2] = ["identical-model", "test-analysis"];

    pub fn identical_model() -> Self {
        Tolerances {
            name: "identical-model".into(),
            frequency_pct: 1e-3,
            mac_min: 0.9999,
            cross_orthogonality_diagonal_min: 0.9999,
            cross_orthogonality_off_diagonal_max: 1e-3,
            rms_pct: 1e-2,
            psd_db: 0.01,
            psd_dynamic_range_db: 60.0,
            psd_band_share: 0.01,
            generalized_mass: 1e-4,
            mass_properties: 1e-5,
            static_pct: 1e-3,
            // The FE integrates with a time step (NASTRAN-95's Newmark β = 1/3), the native
            // solution exactly: these bars sit above the step's error at the deck's Δt.
            shock_peak_pct: 2.0,
            shock_time_pct: 2.0,
            shock_history_pct: 5.0,
            shock_srs_db: 0.25,
        }
    }

    pub fn test_analysis() -> Self {
        Tolerances {
            name: "test-analysis".into(),
            frequency_pct: 5.0,
            mac_min: 0.9,
            cross_orthogonality_diagonal_min: 0.9,
            cross_orthogonality_off_diagonal_max: 0.1,
            rms_pct: 10.0,
            psd_db: 3.0,
            psd_dynamic_range_db: 40.0,
            psd_band_share: 0.01,
            generalized_mass: 0.1,
            mass_properties: 0.05,
            static_pct: 10.0,
            shock_peak_pct: 10.0,
            shock_time_pct: 10.0,
            shock_history_pct: 20.0,
            shock_srs_db: 1.5,
        }
    }

    pub fn preset(name: &str) -> Option<Self> {
        match name {
            "identical-model" => Some(Self::identical_model()),
            "test-analysis" => Some(Self::test_analysis()),
            _ => None,
        }
    }

    /// `None` → identical-model; a preset name; or a TOML file.
    pub fn resolve(arg: Option<&str>) -> Result<Self> {
        match arg {
            None => Ok(Self::identical_model()),
            Some(name) => match Self::preset(name) {
                Some(t) => Ok(t),
                None => Self::load(Path::new(name)),
            },
        }
    }

    /// A tolerance file: `preset = "…"` (default identical-model), then any limit to override.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Self::from_toml(&text, path)
    }

    pub fn from_toml(text: &str, path: &Path) -> Result<Self> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            preset: Option<String>,
            frequency_pct: Option<f64>,
            mac_min: Option<f64>,
            cross_orthogonality_diagonal_min: Option<f64>,
            cross_orthogonality_off_diagonal_max: Option<f64>,
            rms_pct: Option<f64>,
            psd_db: Option<f64>,
            psd_dynamic_range_db: Option<f64>,
            psd_band_share: Option<f64>,
            generalized_mass: Option<f64>,
            mass_properties: Option<f64>,
            static_pct: Option<f64>,
            shock_peak_pct: Option<f64>,
            shock_time_pct: Option<f64>,
            shock_history_pct: Option<f64>,
            shock_srs_db: Option<f64>,
        }
        let f: File = toml::from_str(text)
            .map_err(|e| Error::model(path, "(tolerances)", e.to_string().trim().to_string()))?;
        let base_name = f.preset.as_deref().unwrap_or("identical-model");
        let mut t = Self::preset(base_name).ok_or_else(|| {
            Error::model(
                path,
                "preset",
                format!(
                    "expected one of {}, found \"{base_name}\"",
                    Self::PRESETS.join(", ")
                ),
            )
        })?;
        t.name = format!("{} ({base_name} with overrides)", path.display());
        override_limits(
            path,
            [
                ("frequency_pct", f.frequency_pct, &mut t.frequency_pct),
                ("mac_min", f.mac_min, &mut t.mac_min),
                (
                    "cross_orthogonality_diagonal_min",
                    f.cross_orthogonality_diagonal_min,
                    &mut t.cross_orthogonality_diagonal_min,
                ),
                (
                    "cross_orthogonality_off_diagonal_max",
                    f.cross_orthogonality_off_diagonal_max,
                    &mut t.cross_orthogonality_off_diagonal_max,
                ),
                ("rms_pct", f.rms_pct, &mut t.rms_pct),
                ("psd_db", f.psd_db, &mut t.psd_db),
                (
                    "psd_dynamic_range_db",
                    f.psd_dynamic_range_db,
                    &mut t.psd_dynamic_range_db,
                ),
                ("psd_band_share", f.psd_band_share, &mut t.psd_band_share),
                (
                    "generalized_mass",
                    f.generalized_mass,
                    &mut t.generalized_mass,
                ),
                ("mass_properties", f.mass_properties, &mut t.mass_properties),
                ("static_pct", f.static_pct, &mut t.static_pct),
                ("shock_peak_pct", f.shock_peak_pct, &mut t.shock_peak_pct),
                ("shock_time_pct", f.shock_time_pct, &mut t.shock_time_pct),
                (
                    "shock_history_pct",
                    f.shock_history_pct,
                    &mut t.shock_history_pct,
                ),
                ("shock_srs_db", f.shock_srs_db, &mut t.shock_srs_db),
            ],
        )?;
        if t.psd_band_share > 1.0 {
            return Err(Error::model(
                path,
                "psd_band_share",
                format!(
                    "expected a share of the mean square between 0 and 1, found {}",
                    t.psd_band_share
                ),
            ));
        }
        Ok(t)
    }
}

/// Each limit a tolerance file gives replaces its preset's (`slot`); a limit must be a finite
/// number ≥ 0, refused under its own key otherwise. Compare's and correlate's files both do this.
pub(crate) fn override_limits<'a>(
    path: &Path,
    overrides: impl IntoIterator<Item = (&'static str, Option<f64>, &'a mut f64)>,
) -> Result<()> {
    for (key, value, slot) in overrides {
        if let Some(v) = value {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::model(
                    path,
                    key,
                    format!("expected a finite number ≥ 0, found {v}"),
                ));
            }
            *slot = v;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_and_overrides() {
        let t = Tolerances::resolve(None).unwrap();
        assert_eq!(
            (t.frequency_pct, t.mac_min, t.rms_pct, t.psd_db),
            (1e-3, 0.9999, 1e-2, 0.01)
        );
        assert_eq!((t.psd_dynamic_range_db, t.psd_band_share), (60.0, 0.01));
        let t = Tolerances::resolve(Some("test-analysis")).unwrap();
        assert_eq!((t.frequency_pct, t.mac_min), (5.0, 0.9));
        assert_eq!(t.psd_dynamic_range_db, 40.0);
        assert_eq!(
            (
                t.cross_orthogonality_diagonal_min,
                t.cross_orthogonality_off_diagonal_max
            ),
            (0.9, 0.1)
        );
        let t = Tolerances::from_toml(
            "preset = \"test-analysis\"\nmac_min = 0.95\n",
            Path::new("t.toml"),
        )
        .unwrap();
        assert_eq!((t.frequency_pct, t.mac_min), (5.0, 0.95));
        let e = Tolerances::from_toml("mac_minimum = 0.95\n", Path::new("t.toml")).unwrap_err();
        assert!(e.to_string().contains("mac_minimum"), "{e}");
        let e = Tolerances::from_toml("psd_band_share = 10\n", Path::new("t.toml")).unwrap_err();
        assert!(e.to_string().contains("t.toml: psd_band_share"), "{e}");
        let e = Tolerances::from_toml("rms_pct = -1.0\n", Path::new("t.toml")).unwrap_err();
        assert!(e.to_string().contains("t.toml: rms_pct"), "{e}");
    }
}
