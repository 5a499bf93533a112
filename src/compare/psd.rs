//! Comparing two PSD curves as test engineers do: dB by dB only where a curve carries its
//! response — within a dynamic range of its own peak — and band by band, as the mean square in
//! the 1/3-octave bands that hold a stated share of the whole.
//!
//! Below a curve's dynamic range the values are the solver's round-off (NASTRAN-95 computes in
//! single precision; a 16-decade cross-axis curve differs by 0.02 dB at −154 dB), and a
//! difference there says nothing about the model. Small pure functions, shared by every caller
//! that compares spectra.

use crate::solve::random::trapezoid_segment;

/// The level `range_db` below the largest value of `values` (0 when none is positive).
pub fn range_floor(values: &[f64], range_db: f64) -> f64 {
    values.iter().copied().fold(0.0, f64::max) * 10f64.powf(-range_db / 10.0)
}

/// dB differences of `other` against `reference` over the frequencies where either curve lies
/// within `range_db` of its own peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DbDifference {
    /// Largest |10·log10(other / reference)|.
    pub max_db: f64,
    /// Frequency of that largest difference (0 when nothing was compared).
    pub max_at_hz: f64,
    /// RMS of the dB difference over the compared frequencies.
    pub rms_db: f64,
    /// Frequencies compared.
    pub compared: usize,
    /// Share of the frequencies left out (below the range, or a value ≤ 0), 0…1.
    pub excluded_share: f64,
}

pub fn db_difference(
    frequencies: &[f64],
    reference: &[f64],
    other: &[f64],
    range_db: f64,
) -> DbDifference {
    let floor_reference = range_floor(reference, range_db);
    let floor_other = range_floor(other, range_db);
    let mut d = DbDifference {
        max_db: 0.0,
        max_at_hz: 0.0,
        rms_db: 0.0,
        compared: 0,
        excluded_share: 0.0,
    };
    let mut sum_db2 = 0.0;
    let n = frequencies.len().min(reference.len()).min(other.len());
    for i in 0..n {
        let (r, o) = (reference[i], other[i]);
        let in_range = r >= floor_reference || o >= floor_other;
        if !(in_range && r > 0.0 && o > 0.0) {
            continue;
        }
        let db = 10.0 * (o / r).log10();
        if db.abs() > d.max_db {
            d.max_db = db.abs();
            d.max_at_hz = frequencies[i];
        }
        sum_db2 += db * db;
        d.compared += 1;
    }
    if d.compared > 0 {
        d.rms_db = (sum_db2 / d.compared as f64).sqrt();
    }
    if n > 0 {
        d.excluded_share = 1.0 - d.compared as f64 / n as f64;
    }
    d
}

/// A 1/3-octave band (base-10 series: centres 10^(n/10) Hz, edges at ±1/20 decade).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    pub lower_hz: f64,
    pub centre_hz: f64,
    pub upper_hz: f64,
}

/// The 1/3-octave bands that overlap `[low_hz, high_hz]`.
pub fn third_octave_bands(low_hz: f64, high_hz: f64) -> Vec<Band> {
    if !(low_hz > 0.0 && high_hz > low_hz && high_hz.is_finite()) {
        return Vec::new();
    }
    let first = (10.0 * low_hz.log10()).round() as i32;
    let last = (10.0 * high_hz.log10()).round() as i32;
    (first..=last)
        .map(|n| Band {
            lower_hz: 10f64.powf((f64::from(n) - 0.5) / 10.0),
            centre_hz: 10f64.powf(f64::from(n) / 10.0),
            upper_hz: 10f64.powf((f64::from(n) + 0.5) / 10.0),
        })
        .collect()
}

/// The 1/3-octave bands that lie wholly inside `[low_hz, high_hz]`: those a measured spectrum
/// covers from edge to edge.
pub fn third_octave_bands_within(low_hz: f64, high_hz: f64) -> Vec<Band> {
    third_octave_bands(low_hz, high_hz)
        .into_iter()
        .filter(|b| b.lower_hz >= low_hz * (1.0 - 1e-12) && b.upper_hz <= high_hz * (1.0 + 1e-12))
        .collect()
}

/// The mean square of `psd` in each band: the trapezoid rule on the curve, each interval split
/// at the band edges by linear interpolation.
pub fn band_mean_squares(frequencies: &[f64], psd: &[f64], bands: &[Band]) -> Vec<f64> {
    let mut out = vec![0.0; bands.len()];
    let points = frequencies.iter().zip(psd);
    for ((&fa, &ya), (&fb, &yb)) in points.clone().zip(points.skip(1)) {
        if fb <= fa {
            continue;
        }
        let at = |f: f64| ya + (yb - ya) * (f - fa) / (fb - fa);
        for (band, ms) in bands.iter().zip(out.iter_mut()) {
            let (lo, hi) = (fa.max(band.lower_hz), fb.min(band.upper_hz));
            if hi > lo {
                *ms += trapezoid_segment(lo, hi, at(lo), at(hi));
            }
        }
    }
    out
}

/// One band's mean squares, reference and other, and their difference.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandDifference {
    pub band: Band,
    /// The band's share of the reference's whole mean square, 0…1.
    pub share: f64,
    pub reference: f64,
    pub other: f64,
    /// 10·log10(other / reference).
    pub db: f64,
}

/// The bands holding at least `min_share` of the reference's mean square, with the dB
/// difference of their mean squares.
pub fn band_differences(
    frequencies: &[f64],
    reference: &[f64],
    other: &[f64],
    min_share: f64,
) -> Vec<BandDifference> {
    let (Some(&low), Some(&high)) = (frequencies.first(), frequencies.last()) else {
        return Vec::new();
    };
    let bands = third_octave_bands(low, high);
    let reference_ms = band_mean_squares(frequencies, reference, &bands);
    let other_ms = band_mean_squares(frequencies, other, &bands);
    let total: f64 = reference_ms.iter().sum();
    if total <= 0.0 {
        return Vec::new();
    }
    bands
        .iter()
        .zip(reference_ms.iter().zip(&other_ms))
        .map(|(&band, (&r, &o))| BandDifference {
            band,
            share: r / total,
            reference: r,
            other: o,
            db: if r > 0.0 && o > 0.0 {
                10.0 * (o / r).log10()
            } else {
                f64::MAX
            },
        })
        .filter(|b| b.share >= min_share)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_are_the_preferred_third_octaves() {
        let b = third_octave_bands(5.0, 2000.0);
        let centres: Vec<f64> = b.iter().map(|b| b.centre_hz).collect();
        // 10^0.7 = 5.01 Hz … 10^3.3 = 1995 Hz: 27 bands.
        assert_eq!(centres.len(), 27);
        assert!((centres[0] - 5.011872336).abs() < 1e-9);
        assert!((centres[10] - 50.11872336).abs() < 1e-8);
        // Adjacent bands share an edge; a band spans 10^(1/10) = 1.2589.
        assert_eq!(b[0].upper_hz, b[1].lower_hz);
        assert!((b[3].upper_hz / b[3].lower_hz - 10f64.powf(0.1)).abs() < 1e-12);
        assert!(third_octave_bands(0.0, 10.0).is_empty());
    }

    #[test]
    fn bands_within_a_span() {
        let bands = third_octave_bands_within(10.0, 2000.0);
        // 12.5 Hz (lower edge 11.1) through 1600 Hz (upper edge 1796): 22 bands.
        assert_eq!(bands.len(), 22);
        assert!((bands[0].centre_hz - 12.589).abs() < 1e-3);
        assert!(third_octave_bands_within(0.0, 10.0).is_empty());
    }

    #[test]
    fn band_mean_square_of_a_flat_and_a_ramp() {
        // A flat 2 units/Hz from 1 to 100 Hz: the mean square in a band is 2 × its width.
        let f: Vec<f64> = (1..=100).map(f64::from).collect();
        let flat = vec![2.0; f.len()];
        let bands = third_octave_bands(1.0, 100.0);
        let ms = band_mean_squares(&f, &flat, &bands);
        for (b, m) in bands.iter().zip(&ms) {
            let width = b.upper_hz.min(100.0) - b.lower_hz.max(1.0);
            assert!((m - 2.0 * width.max(0.0)).abs() < 1e-9, "{b:?}: {m}");
        }
        // A ramp y = f: the linear interpolation integrates it exactly, f²/2 between edges.
        let ms = band_mean_squares(&f, &f, &bands);
        let b = bands[12];
        assert!((ms[12] - 0.5 * (b.upper_hz.powi(2) - b.lower_hz.powi(2))).abs() < 1e-9);
        let total: f64 = ms.iter().sum();
        assert!((total - 0.5 * (100.0f64.powi(2) - 1.0)).abs() < 1e-9);
        // A band inside one interval: the curve interpolated at both edges.
        let inside = Band {
            lower_hz: 2.5,
            centre_hz: 5.0,
            upper_hz: 7.5,
        };
        assert!((band_mean_squares(&[0.0, 10.0], &[1.0, 1.0], &[inside])[0] - 5.0).abs() < 1e-12);
    }

    #[test]
    fn dynamic_range_leaves_out_round_off() {
        let f = [1.0, 2.0, 3.0, 4.0];
        let reference = [1.0, 1e-3, 1e-9, 1e-12];
        // 0.5 dB off at −30 dB, 10 dB off at −90 and −120 dB.
        let other = [1.0, 1e-3 * 10f64.powf(0.05), 1e-8, 1e-11];
        let d = db_difference(&f, &reference, &other, 60.0);
        assert_eq!((d.compared, d.max_at_hz), (2, 2.0));
        assert!((d.max_db - 0.5).abs() < 1e-12);
        assert!((d.excluded_share - 0.5).abs() < 1e-15);
        let all = db_difference(&f, &reference, &other, 200.0);
        assert!((all.max_db - 10.0).abs() < 1e-9);
        assert_eq!(range_floor(&reference, 30.0), 1e-3);
    }

    #[test]
    fn band_differences_keep_the_bands_that_matter() {
        let f: Vec<f64> = (10..=1000).map(f64::from).collect();
        // A resonance-like bump at 100 Hz on a low floor.
        let reference: Vec<f64> = f
            .iter()
            .map(|&x| 1e-4 + 1.0 / (1.0 + ((x - 100.0) / 8.0).powi(2)))
            .collect();
        let other: Vec<f64> = f
            .iter()
            .zip(&reference)
            .map(|(&x, &r)| if x > 89.0 && x < 112.0 { r * 1.1 } else { r })
            .collect();
        let bands = band_differences(&f, &reference, &other, 0.1);
        assert!(bands.iter().all(|b| b.share >= 0.1));
        let worst = bands.iter().map(|b| b.db.abs()).fold(0.0, f64::max);
        // The 100 Hz band holds most of the bump and sees most of the +10 %.
        assert!(
            worst > 0.3 && worst <= 10.0 * 1.1f64.log10() + 1e-12,
            "{worst}"
        );
        let shares: f64 = band_differences(&f, &reference, &reference, 0.0)
            .iter()
            .map(|b| b.share)
            .sum();
        assert!((shares - 1.0).abs() < 1e-12);
    }
}
