//! What a mode is made of: its kinetic energy shared out over named groups of DOFs.
//!
//! # Measure
//!
//! For an eigenvector with predicted velocities ṽ (complex), the kinetic energy of
//! coordinate k is m_k·|ṽ_k|² (the ½ cancels in a share), with m_k the wagon's diagonal
//! mass or inertia (`railslip_core::wagon::body_loads::mass_diagonal`) or the track's
//! diagonal modal mass (`ModalTrack::apply_mass`). Over a cycle the mean kinetic energy is
//! the mean potential energy for a lightly damped mode, so this share is the mode's energy
//! share. Shares sum to 1 over all groups.
//!
//! # Groups
//!
//! - `car body`; `bolster front|rear`; `side frames front|rear` (the bogie frames);
//! - per wheelset `wsN` (1 leading … 4 trailing): `longitudinal`, `lateral`, `vertical`
//!   (its translations); `roll`, `spin`, `yaw`, the **mean** of its two wheels' rotations
//!   (the rigid wheelset); `axle torsion`, `axle bending (roll)`, `axle bending (yaw)`, their
//!   **differences** (the flexible axle: `crate::wagon` couples the two wheels by these).
//!   With equal wheels of inertia I, I·(|a|² + |b|²) = 2I·|(a + b)/2|² + (I/2)·|a − b|², so
//!   the split of the two wheels' energy into mean and difference is exact;
//! - per rail (`high rail`, `low rail` on the curve; by the scenario's direction):
//!   `lateral` (v and the lateral-bending rotation θz), `vertical` (w and θy), `torsion`
//!   (θx), summed over all modes of the field.

use nalgebra::Complex;
use railslip_core::Side;
use railslip_core::track::{Field, ModalVector};
use railslip_core::wagon::dof::{self, WAGON_DOF, WheelRotation, WheelsetId};

/// One group's share of a mode's kinetic energy.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Share {
    /// The group's name (module docs).
    pub group: String,
    /// Its share, dimensionless, 0…1.
    pub share: f64,
}

/// The kinetic-energy share of every group with any energy, largest first.
///
/// `wagon_v` and `track_v` are the eigenvector's predicted velocities (wagon DOF order,
/// track flat modal order with `modes` modes per field), `wagon_mass` and `track_mass`
/// the diagonal masses (kg or kg m²), `left_is_high` which rail the left wheels run on.
pub fn kinetic_shares(
    wagon_v: &[Complex<f64>],
    track_v: &[Complex<f64>],
    wagon_mass: &[f64; WAGON_DOF],
    track_mass: &[f64],
    modes: usize,
    left_is_high: bool,
) -> Vec<Share> {
    let mut groups: Vec<(String, f64)> = Vec::new();
    let mut add = |name: String, e: f64| match groups.iter_mut().find(|(n, _)| *n == name) {
        Some(g) => g.1 += e,
        None => groups.push((name, e)),
    };
    let energy = |k: usize| wagon_mass[k] * wagon_v[k].norm_sqr();
    for k in 0..6 {
        add("car body".into(), energy(k));
    }
    for (b, name) in [(0, "front"), (1, "rear")] {
        for k in 0..6 {
            add(format!("bolster {name}"), energy(6 + 6 * b + k));
            for s in [2 * b, 2 * b + 1] {
                add(format!("side frames {name}"), energy(18 + 6 * s + k));
            }
        }
    }
    for w in WheelsetId::ALL {
        let n = w.index() + 1;
        for (t, name) in [
            (dof::Translation::X, "longitudinal"),
            (dof::Translation::Y, "lateral"),
            (dof::Translation::Z, "vertical"),
        ] {
            add(format!("ws{n} {name}"), energy(dof::wheelset(w, t).get()));
        }
        for (r, mean, diff) in [
            (WheelRotation::Roll, "roll", "axle bending (roll)"),
            (WheelRotation::Spin, "spin", "axle torsion"),
            (WheelRotation::Yaw, "yaw", "axle bending (yaw)"),
        ] {
            let l = dof::wheel(w.wheel(Side::Left), r).get();
            let rr = dof::wheel(w.wheel(Side::Right), r).get();
            // NOTE: the two wheels of a wheelset carry equal inertias (params::wagon).
            let i = 0.5 * (wagon_mass[l] + wagon_mass[rr]);
            let m = (wagon_v[l] + wagon_v[rr]) * 0.5;
            let d = wagon_v[l] - wagon_v[rr];
            add(format!("ws{n} {mean}"), 2.0 * i * m.norm_sqr());
            add(format!("ws{n} {diff}"), 0.5 * i * d.norm_sqr());
        }
    }
    for rail in Side::BOTH {
        let high = (rail == Side::Left) == left_is_high;
        let r = if high { "high rail" } else { "low rail" };
        for field in Field::ALL {
            let kind = match field {
                Field::Lateral | Field::Yaw => "lateral",
                Field::Vertical | Field::Pitch => "vertical",
                Field::Torsion => "torsion",
            };
            let start = (rail.index() * Field::ALL.len() + field.index()) * modes;
            let e: f64 = (start..start + modes)
                .map(|k| track_mass[k] * track_v[k].norm_sqr())
                .sum();
            add(format!("{r} {kind}"), e);
        }
    }
    let total: f64 = groups.iter().map(|g| g.1).sum();
    let mut out: Vec<Share> = groups
        .into_iter()
        .filter(|g| g.1 > 0.0)
        .map(|(group, e)| Share {
            group,
            share: if total > 0.0 { e / total } else { 0.0 },
        })
        .collect();
    out.sort_by(|a, b| b.share.total_cmp(&a.share));
    out
}

/// The track's diagonal modal masses in flat order (kg or kg m²), from `apply_mass` on a
/// vector of ones.
pub fn track_masses<const M: usize, const S: usize>(
    track: &railslip_core::track::ModalTrack<M, S>,
) -> Vec<f64> {
    let ones = ModalVector::<M> {
        values: [[[1.0; M]; 5]; 2],
    };
    let mut out = ModalVector::<M>::ZERO;
    track.apply_mass(&ones, &mut out);
    out.values.iter().flatten().flatten().copied().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Equal and opposite spin rates of one wheelset's wheels are all axle torsion; equal
    /// ones are all spin; the split conserves the energy.
    #[test]
    fn wheel_pairs_split_into_mean_and_difference() {
        let mass = [2.0; WAGON_DOF];
        let track_mass = vec![1.0; 10 * 32];
        let track_v = vec![Complex::new(0.0, 0.0); 10 * 32];
        let l = dof::wheel(WheelsetId::ALL[0].wheel(Side::Left), WheelRotation::Spin).get();
        let r = dof::wheel(WheelsetId::ALL[0].wheel(Side::Right), WheelRotation::Spin).get();
        let mut v = vec![Complex::new(0.0, 0.0); WAGON_DOF];
        v[l] = Complex::new(1.0, 0.0);
        v[r] = Complex::new(-1.0, 0.0);
        let s = kinetic_shares(&v, &track_v, &mass, &track_mass, 32, false);
        assert_eq!(s[0].group, "ws1 axle torsion");
        assert!((s[0].share - 1.0).abs() < 1e-12);
        v[r] = Complex::new(1.0, 0.0);
        let s = kinetic_shares(&v, &track_v, &mass, &track_mass, 32, false);
        assert_eq!(s[0].group, "ws1 spin");
        assert!((s[0].share - 1.0).abs() < 1e-12);
    }
}
