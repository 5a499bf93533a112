//! The small pure functions of a test–analysis curve comparison: decibels, the measurement's
//! noise floor and dynamic range, FRAC and peak picking (the 1/3-octave bands
//! are compare's, [`crate::compare::psd`]). Each works on plain slices of frequency and value,
//! so they can serve any comparison.

/// 10·log10(a/b), the dB difference of two powers (PSDs, mean squares).
pub fn power_db(a: f64, b: f64) -> f64 {
    10.0 * (a / b).log10()
}

/// The measurement's noise floor: the median of the lowest tenth of its positive levels. A
/// response PSD falls to its floor well away from the isolation modes (above the last mode the
/// response rolls off at 40 dB/decade or more until the instrument's floor holds it up), and the
/// lowest tenth of the lines sample that floor without reaching its lowest outliers.
pub fn noise_floor(y: &[f64]) -> Option<f64> {
    let mut levels: Vec<f64> = y
        .iter()
        .copied()
        .filter(|v| *v > 0.0 && v.is_finite())
        .collect();
    if levels.is_empty() {
        return None;
    }
    levels.sort_by(f64::total_cmp);
    let tenth = (levels.len() / 10).max(1);
    Some(levels[tenth / 2])
}

/// Which lines of a measured PSD are inside its dynamic range: at least `margin_db` above its
/// noise floor and no more than `range_db` below its peak.
pub fn in_dynamic_range(y: &[f64], floor: f64, margin_db: f64, range_db: f64) -> Vec<bool> {
    let peak = y.iter().copied().fold(0.0, f64::max);
    let low = (floor * 10f64.powf(margin_db / 10.0)).max(peak * 10f64.powf(-range_db / 10.0));
    y.iter().map(|v| *v >= low && *v > 0.0).collect()
}

/// FRAC of two real curves over the chosen lines: (Σab)² / (Σa²·Σb²), 1 for proportional curves.
pub fn frac(a: &[f64], b: &[f64], keep: &[bool]) -> f64 {
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for ((a, b), k) in a.iter().zip(b).zip(keep) {
        if *k {
            ab += a * b;
            aa += a * a;
            bb += b * b;
        }
    }
    if aa > 0.0 && bb > 0.0 {
        ab * ab / (aa * bb)
    } else {
        0.0
    }
}

/// The largest value of `y` and its frequency, refined by a parabola through the three lines
/// around it (on the log of the level, the shape of a resonance peak), so a peak between lines
/// is not moved to the nearest line.
pub fn peak(x: &[f64], y: &[f64]) -> Option<(f64, f64)> {
    let (i, _) = y
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    if i == 0 || i + 1 >= y.len() || y[i - 1] <= 0.0 || y[i + 1] <= 0.0 {
        return Some((x[i], y[i]));
    }
    let (l0, l1, l2) = (y[i - 1].ln(), y[i].ln(), y[i + 1].ln());
    let (x0, x1, x2) = (x[i - 1], x[i], x[i + 1]);
    // Vertex of the parabola through the three points (uneven spacing allowed).
    let d0 = (l1 - l0) / (x1 - x0);
    let d1 = (l2 - l1) / (x2 - x1);
    let curvature = (d1 - d0) / (x2 - x0);
    if curvature >= 0.0 {
        return Some((x1, y[i]));
    }
    let xv = 0.5 * (x0 + x1) - d0 / (2.0 * curvature);
    let xv = xv.clamp(x0, x2);
    let lv = l1 + d0 * (xv - x1) + curvature * (xv - x0) * (xv - x1);
    Some((xv, lv.exp().max(y[i])))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frac_and_peak() {
        let keep = [true; 3];
        assert!((frac(&[1.0, 2.0, 3.0], &[2.0, 4.0, 6.0], &keep) - 1.0).abs() < 1e-15);
        assert!(frac(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0], &keep).abs() < 1e-15);
        // A Gaussian in ln is a parabola: exp(-(f-10.3)²) on lines 9, 10, 11, 12 peaks at 10.3.
        let x = [9.0, 10.0, 11.0, 12.0];
        let y: Vec<f64> = x
            .iter()
            .map(|f: &f64| (-(f - 10.3f64).powi(2)).exp())
            .collect();
        let (f, v) = peak(&x, &y).unwrap();
        assert!(
            (f - 10.3).abs() < 1e-12 && (v - 1.0).abs() < 1e-12,
            "{f} {v}"
        );
    }

    #[test]
    fn floor_and_range() {
        let mut y = vec![1e-6; 90];
        y.extend([1.0; 10]);
        assert_eq!(noise_floor(&y), Some(1e-6));
        let keep = in_dynamic_range(&y, 1e-6, 10.0, 60.0);
        assert_eq!(keep.iter().filter(|k| **k).count(), 10);
    }
}
