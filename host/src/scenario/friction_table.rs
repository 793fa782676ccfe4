//! The kinetic friction coefficient that goes with a static one, interpolated from the
//! paper's Table 2 (dry steel on steel: μs 0.15 / 0.6 / 0.74 with μk 0.09 / 0.4 / 0.57), as
//! the paper does for its 420 m friction study (§4.3).
//!
//! Piecewise linear through the three pairs; below 0.15 and above 0.74 the end segments are
//! extended. That extension is railslip's reading (the paper does not say how it
//! extrapolated to μs = 0.1).

/// The paper's Table 2: (μs, μk) pairs, dimensionless.
pub const TABLE_2: [(f64, f64); 3] = [(0.15, 0.09), (0.6, 0.4), (0.74, 0.57)];

/// μk for `mu_s` by linear interpolation in [`TABLE_2`] (extended linearly past its ends).
pub fn kinetic_for(mu_s: f64) -> f64 {
    let seg = if mu_s <= TABLE_2[1].0 {
        (TABLE_2[0], TABLE_2[1])
    } else {
        (TABLE_2[1], TABLE_2[2])
    };
    let ((s0, k0), (s1, k1)) = seg;
    k0 + (mu_s - s0) * (k1 - k0) / (s1 - s0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_the_table_and_interpolates_between() {
        for (s, k) in TABLE_2 {
            assert!((kinetic_for(s) - k).abs() < 1e-15, "{s}");
        }
        // Midpoint of the first segment.
        assert!((kinetic_for(0.375) - 0.245).abs() < 1e-12);
        // Always below μs in the range the paper uses, as kinetic friction must be.
        for s in [0.1, 0.2, 0.3, 0.4, 0.5] {
            let k = kinetic_for(s);
            assert!(k > 0.0 && k < s, "μs {s}: μk {k}");
        }
    }
}
