//! Reading a sampled history: its largest peak, the next distinct one, and its value between
//! samples.

/// The index and |value| of the largest |value|.
pub(super) fn argmax_abs(values: &[f64]) -> (usize, f64) {
    values.iter().enumerate().fold(
        (0, 0.0),
        |best, (i, v)| if v.abs() > best.1 { (i, v.abs()) } else { best },
    )
}

/// The second-highest local maximum of |values| (a distinct peak, not the highest's
/// neighbour), if the history has one.
pub(super) fn next_peak(values: &[f64]) -> Option<f64> {
    let (top, _) = argmax_abs(values);
    let a = |i: usize| values[i].abs();
    (1..values.len().saturating_sub(1))
        .filter(|&i| i != top && a(i) >= a(i - 1) && a(i) >= a(i + 1) && a(i) > 0.0)
        .filter(|&i| i.abs_diff(top) > 1)
        .map(a)
        .reduce(f64::max)
}

/// The native history at `t`: cubic through the samples around it, never across a jump (two
/// samples at one time), where its slope may change abruptly.
pub(super) fn resample(times: &[f64], values: &[f64], t: f64) -> f64 {
    let n = times.len();
    let i = times.partition_point(|&x| x <= t).saturating_sub(1);
    if times[i] == t || i + 1 >= n {
        return values[i];
    }
    let mut stencil = vec![i, i + 1];
    if i > 0 && times[i - 1] < times[i] {
        stencil.insert(0, i - 1);
    }
    if i + 2 < n && times[i + 2] > times[i + 1] {
        stencil.push(i + 2);
    }
    stencil
        .iter()
        .map(|&j| {
            let weight: f64 = stencil
                .iter()
                .filter(|&&m| m != j)
                .map(|&m| (t - times[m]) / (times[j] - times[m]))
                .product();
            weight * values[j]
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resampling_is_cubic_and_stops_at_a_jump() {
        let times = [0.0, 1.0, 2.0, 3.0, 3.0, 4.0, 5.0];
        let cubic = |t: f64| t * t * t - 2.0 * t;
        let values: Vec<f64> = times.iter().map(|&t| cubic(t)).collect();
        assert!((resample(&times, &values, 1.5) - cubic(1.5)).abs() < 1e-12);
        assert_eq!(resample(&times, &values, 3.0), cubic(3.0));
        // Beside the jump only one side's samples are used: a quadratic through 3, 4, 5.
        let kinked: Vec<f64> = times
            .iter()
            .enumerate()
            .map(|(i, &t)| if i < 4 { 0.0 } else { t - 3.0 })
            .collect();
        assert!((resample(&times, &kinked, 3.5) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn next_peak_skips_the_highest_and_its_neighbours() {
        assert_eq!(next_peak(&[0.0, 1.0, 3.0, 1.0, 0.0, -2.0, 0.0]), Some(2.0));
        assert_eq!(next_peak(&[0.0, 1.0, 2.0, 3.0]), None);
    }
}
