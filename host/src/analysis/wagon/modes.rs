//! The wagon's linearised modes: frequencies, modal damping ratios and names.
//!
//! # Method
//!
//! `K φ = ω² M φ` with M diagonal, as the symmetric eigenproblem of `M⁻¹ᐟ² K M⁻¹ᐟ²`
//! (nalgebra `SymmetricEigen`, K symmetrised against round-off). Shapes are mass-normalised
//! (`φᵀMφ = 1`). Modes below [`RIGID_HZ`] are rigid-body modes (longitudinal translation,
//! the wheelsets' common spin: nothing holds them without creep) and are counted, not
//! listed. The damping ratio of each mode is its modal projection `ζ = φᵀCφ / (2ω)`: exact
//! for proportional damping, and the diagonal-dominance approximation otherwise (the
//! element damping here is light and nearly stiffness-proportional).
//!
//! # Naming rule (modal participation)
//!
//! A named mode is defined by a pattern `ψ` of DOFs, and a mode's participation in it is the
//! mass-weighted cosine² `(φᵀMψ)² / (ψᵀMψ)` (with `φᵀMφ = 1`): the share of the mode's
//! kinetic energy in that pattern. For a pattern with several orthogonal parts (one per
//! bogie or wheelset) the shares add. Names are assigned in the order of [`MODE_NAMES`],
//! each to the not yet named mode of highest participation:
//!
//! | name | pattern |
//! |---|---|
//! | `wheelset_torsion` | each wheelset's spin difference (left +1, right −1) |
//! | `bogie_warp` | each bogie's lozenge: its side frames moving longitudinally against each other (±1) with its wheelsets yawing to follow them (`∓1/y_j` on every wheel's yaw), so that the square of side frames and wheelsets turns into a parallelogram |
//! | `carbody_bounce` | car body z |
//! | `carbody_pitch` | car body pitch |
//! | `carbody_yaw` | car body yaw |
//! | `carbody_roll` | car body roll |
//! | `carbody_lateral` | car body y |
//!
//! Every other mode is listed as `mode_<k>` (k its rank by frequency) with its dominant DOF,
//! the DOF holding the largest share of its kinetic energy.

use nalgebra::{DMatrix, DVector};
use railslip_core::Side;
use railslip_core::wagon::WAGON_DOF;
use railslip_core::wagon::dof::{self, Axis, BolsterId, WheelsetId};

use super::linear::LinearWagon;

/// Frequency below which a mode counts as a rigid-body mode (Hz). The softest elastic
/// mode of the standing wagon is above 0.5 Hz; round-off leaves the rigid ones below 1e-3 Hz.
pub const RIGID_HZ: f64 = 0.05;

/// The named modes, in the order they are assigned (see the module docs).
pub const MODE_NAMES: [&str; 7] = [
    "wheelset_torsion",
    "bogie_warp",
    "carbody_bounce",
    "carbody_pitch",
    "carbody_yaw",
    "carbody_roll",
    "carbody_lateral",
];

/// One elastic mode.
#[derive(Debug, Clone, PartialEq)]
pub struct WagonMode {
    /// Its name: one of [`MODE_NAMES`], or `mode_<k>`.
    pub name: String,
    /// Undamped natural frequency (Hz).
    pub frequency_hz: f64,
    /// Modal damping ratio, dimensionless.
    pub damping_ratio: f64,
    /// The DOF with the largest share of the mode's kinetic energy.
    pub dominant_dof: &'static str,
    /// For a named mode, its participation in the name's pattern; otherwise the dominant
    /// DOF's share. Dimensionless, in [0, 1].
    pub participation: f64,
}

/// All elastic modes of the linearised wagon, ascending in frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeSet {
    /// The elastic modes, ascending.
    pub modes: Vec<WagonMode>,
    /// How many rigid-body modes were found below [`RIGID_HZ`].
    pub rigid_modes: usize,
}

impl ModeSet {
    /// The mode called `name`, if any.
    pub fn get(&self, name: &str) -> Option<&WagonMode> {
        self.modes.iter().find(|m| m.name == name)
    }
}

/// The pattern vectors (one or more orthogonal parts) of a named mode; `y_j` is the
/// journals' half-spacing (m).
fn patterns(name: &str, y_j: f64) -> Vec<Vec<(usize, f64)>> {
    match name {
        "wheelset_torsion" => WheelsetId::ALL
            .iter()
            .map(|&w| {
                vec![
                    (dof::wheel_spin(w.wheel(Side::Left)).get(), 1.0),
                    (dof::wheel_spin(w.wheel(Side::Right)).get(), -1.0),
                ]
            })
            .collect(),
        "bogie_warp" => BolsterId::ALL
            .iter()
            .map(|&b| {
                // The left journal moving forward by 1 turns the wheelset right: x = −ψ·y.
                let mut part = vec![
                    (dof::sideframe(b.sideframe(Side::Left), Axis::X).get(), 1.0),
                    (
                        dof::sideframe(b.sideframe(Side::Right), Axis::X).get(),
                        -1.0,
                    ),
                ];
                for w in b.wheelsets() {
                    for side in Side::BOTH {
                        part.push((dof::wheel_yaw(w.wheel(side)).get(), -1.0 / y_j));
                    }
                }
                part
            })
            .collect(),
        "carbody_bounce" => vec![vec![(dof::carbody(Axis::Z).get(), 1.0)]],
        "carbody_pitch" => vec![vec![(dof::carbody(Axis::Pitch).get(), 1.0)]],
        "carbody_yaw" => vec![vec![(dof::carbody(Axis::Yaw).get(), 1.0)]],
        "carbody_roll" => vec![vec![(dof::carbody(Axis::Roll).get(), 1.0)]],
        "carbody_lateral" => vec![vec![(dof::carbody(Axis::Y).get(), 1.0)]],
        _ => Vec::new(),
    }
}

/// Participation of the mass-normalised shape `phi` in the pattern parts `parts`.
fn participation(mass: &DVector<f64>, phi: &[f64], parts: &[Vec<(usize, f64)>]) -> f64 {
    parts
        .iter()
        .map(|part| {
            let dot: f64 = part.iter().map(|&(i, a)| mass[i] * phi[i] * a).sum();
            let norm: f64 = part.iter().map(|&(i, a)| mass[i] * a * a).sum();
            dot * dot / norm
        })
        .sum()
}

/// The modes of `lin` (see the module docs).
pub fn wagon_modes(lin: &LinearWagon) -> ModeSet {
    let m = &lin.mass;
    let inv_sqrt: DVector<f64> = m.map(|x| 1.0 / x.sqrt());
    let k = &lin.stiffness;
    let a = DMatrix::from_fn(WAGON_DOF, WAGON_DOF, |i, j| {
        inv_sqrt[i] * 0.5 * (k[(i, j)] + k[(j, i)]) * inv_sqrt[j]
    });
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..WAGON_DOF).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));

    struct Raw {
        f_hz: f64,
        zeta: f64,
        shape: Vec<f64>,
    }
    let mut raw = Vec::new();
    let mut rigid = 0;
    for &col in &order {
        let lambda = eig.eigenvalues[col];
        let omega = lambda.abs().sqrt() * lambda.signum();
        let f_hz = omega / (2.0 * std::f64::consts::PI);
        if f_hz.abs() < RIGID_HZ {
            rigid += 1;
            continue;
        }
        let shape: Vec<f64> = (0..WAGON_DOF)
            .map(|r| eig.eigenvectors[(r, col)] * inv_sqrt[r])
            .collect();
        let phi = DVector::from_column_slice(&shape);
        let zeta = (phi.transpose() * &lin.damping * &phi)[(0, 0)] / (2.0 * omega.abs());
        raw.push(Raw { f_hz, zeta, shape });
    }

    let mut names: Vec<Option<(&'static str, f64)>> = vec![None; raw.len()];
    for name in MODE_NAMES {
        let parts = patterns(name, lin.params.geometry.journal_half_spacing_m);
        let best = raw
            .iter()
            .enumerate()
            .filter(|(i, _)| names[*i].is_none())
            .map(|(i, r)| (i, participation(m, &r.shape, &parts)))
            .max_by(|x, y| x.1.total_cmp(&y.1));
        if let Some((i, share)) = best {
            names[i] = Some((name, share));
        }
    }

    let modes = raw
        .iter()
        .enumerate()
        .map(|(rank, r)| {
            let (dominant, share) = (0..WAGON_DOF)
                .map(|i| (i, m[i] * r.shape[i] * r.shape[i]))
                .max_by(|x, y| x.1.total_cmp(&y.1))
                .unwrap_or((0, 0.0));
            let (name, participation) = match names[rank] {
                Some((n, p)) => (n.to_string(), p),
                None => (format!("mode_{}", rank + 1), share),
            };
            WagonMode {
                name,
                frequency_hz: r.f_hz,
                damping_ratio: r.zeta,
                dominant_dof: dof::DOF_NAMES[dominant],
                participation,
            }
        })
        .collect();
    ModeSet {
        modes,
        rigid_modes: rigid,
    }
}

#[cfg(test)]
mod tests {
    use super::super::linear::{WedgeLinearisation, linearise};
    use super::*;
    use railslip_core::wagon::WagonParams;

    #[test]
    fn torsion_is_75_6_hz_and_every_name_is_present() {
        let set =
            wagon_modes(&linearise(&WagonParams::loaded(), WedgeLinearisation::Slide).unwrap());
        for name in MODE_NAMES {
            assert!(set.get(name).is_some(), "{name} missing");
        }
        let t = set.get("wheelset_torsion").unwrap();
        assert!(
            (t.frequency_hz / 75.6 - 1.0).abs() < 1e-6,
            "{}",
            t.frequency_hz
        );
        // Longitudinal translation and four common spins.
        assert_eq!(set.rigid_modes, 5);
    }
}
