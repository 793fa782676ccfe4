//! The static wheel loads of the wagon on straight level track (core's
//! [`static_equilibrium`]), summarised.

use railslip_core::wagon::WagonParams;
use railslip_core::wagon::statics::{
    StaticEquilibrium, StaticsError, WHEEL_NAMES, static_equilibrium,
};

/// The static wheel loads and their balance.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticsSummary {
    /// Each wheel's vertical load (N), wheel order 1L, 1R, 2L, …, 4R.
    pub wheel_loads_n: [f64; 8],
    /// The wagon's weight `Σ m · g` (N).
    pub total_weight_n: f64,
    /// `max |N_i − N̄| / N̄` over the wheels, dimensionless.
    pub max_imbalance: f64,
    /// The full equilibrium (displacements, contact stiffness, residual).
    pub equilibrium: StaticEquilibrium,
}

/// The wheel names in output order.
pub const WHEELS: [&str; 8] = WHEEL_NAMES;

/// The static wheel loads of `p`.
///
/// # Errors
///
/// [`StaticsError::Param`] for a bad parameter, another [`StaticsError`] if no equilibrium
/// exists (a wheel would lift) or the solve fails.
pub fn wagon_statics(p: &WagonParams) -> Result<StaticsSummary, StaticsError> {
    let eq = static_equilibrium(p)?;
    let loads = eq.wheel_loads_n;
    let mean = loads.iter().sum::<f64>() / loads.len() as f64;
    let max_imbalance = loads
        .iter()
        .map(|n| (n - mean).abs() / mean)
        .fold(0.0, f64::max);
    Ok(StaticsSummary {
        wheel_loads_n: loads,
        total_weight_n: p.total_weight_n(),
        max_imbalance,
        equilibrium: eq,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loaded_wheel_loads_are_an_eighth_of_the_weight() {
        let s = wagon_statics(&WagonParams::loaded()).unwrap();
        let eighth = s.total_weight_n / 8.0;
        for n in s.wheel_loads_n {
            assert!((n / eighth - 1.0).abs() < 1e-9);
        }
        assert!(s.max_imbalance < 1e-9);
    }
}
