//! Min–max decimation of a line for drawing.
//!
//! A run records tens of thousands of samples per wheel (2 kHz over 18 s), a panel is some
//! 500 pixels wide. Drawing every sample makes a 4 MB SVG that looks the same as one point
//! pair per pixel column; plain subsampling would alias the 20–50 Hz stick–slip
//! oscillation into a false, slower wave. Keeping each column's minimum and maximum, in
//! the order they occur, draws exactly the band the oscillation fills, and every peak.

/// `(x[i], y[i])` reduced to at most two points per bucket: the samples with the lowest
/// and the highest `y` in each of `buckets` consecutive, near-equal index slices, in index
/// order. Lines of at most `2 × buckets` points come back whole. `x` and `y` are zipped:
/// the shorter one sets the length.
pub fn min_max_envelope(x: &[f64], y: &[f64], buckets: usize) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    if n <= 2 * buckets || buckets == 0 {
        return x.iter().copied().zip(y.iter().copied()).take(n).collect();
    }
    let mut points = Vec::with_capacity(2 * buckets);
    for b in 0..buckets {
        let (start, end) = (b * n / buckets, (b + 1) * n / buckets);
        let (lo, hi) = extremes(&y[start..end]);
        let (first, second) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        points.push((x[start + first], y[start + first]));
        if second != first {
            points.push((x[start + second], y[start + second]));
        }
    }
    points
}

/// Indices of the minimum and the maximum of a non-empty slice (first occurrence).
fn extremes(y: &[f64]) -> (usize, usize) {
    let (mut lo, mut hi) = (0, 0);
    for (i, &v) in y.iter().enumerate() {
        if v < y[lo] {
            lo = i;
        }
        if v > y[hi] {
            hi = i;
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_lines_come_back_whole() {
        let x = [0.0, 1.0, 2.0];
        let y = [5.0, 4.0, 6.0];
        assert_eq!(
            min_max_envelope(&x, &y, 2),
            vec![(0.0, 5.0), (1.0, 4.0), (2.0, 6.0)]
        );
    }

    /// A fast oscillation keeps its full swing in every bucket, in sample order, and the
    /// output stays within two points per bucket.
    #[test]
    fn keeps_every_buckets_extremes_in_order() {
        let n = 10_000;
        let x: Vec<f64> = (0..n).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|&t| (t * 0.7).sin() + 0.001 * t).collect();
        let e = min_max_envelope(&x, &y, 100);
        assert!(e.len() <= 200, "{}", e.len());
        assert!(e.windows(2).all(|w| w[0].0 < w[1].0));
        for b in 0..100 {
            let slice = &y[b * 100..(b + 1) * 100];
            let max = slice.iter().copied().fold(f64::MIN, f64::max);
            let min = slice.iter().copied().fold(f64::MAX, f64::min);
            let kept: Vec<f64> = e
                .iter()
                .filter(|p| p.0 >= (b * 100) as f64 && p.0 < ((b + 1) * 100) as f64)
                .map(|p| p.1)
                .collect();
            assert!(kept.contains(&max) && kept.contains(&min), "bucket {b}");
        }
    }

    #[test]
    fn a_flat_bucket_gives_one_point() {
        let x: Vec<f64> = (0..8).map(f64::from).collect();
        let y = [1.0; 8];
        assert_eq!(min_max_envelope(&x, &y, 2), vec![(0.0, 1.0), (4.0, 1.0)]);
    }
}
