//! Undamped natural frequencies of the modal track, and its pinned-pinned modes.
//!
//! # Method
//!
//! K x = ω² M x with M diagonal: the symmetric eigenproblem of M⁻¹ᐟ² K M⁻¹ᐟ² (nalgebra
//! `SymmetricEigen`), one group of one rail at a time ([`super::model`]).
//!
//! The **pinned-pinned mode** is the mode with nodes at the sleepers and antinodes at
//! mid-span. railslip identifies it from the eigenvectors alone, not from the closed form:
//! for each mode it evaluates the response (w, or head lateral v + e_head·θx) at every
//! sleeper and every mid-span and takes the ratio r = rms(sleepers)/rms(mid-spans); the
//! pinned-pinned mode is the **lowest** mode with r < [`NODE_RATIO`] whose kinetic energy is
//! mostly (> ½) in the bending coordinates of the group (this separates lateral bending from
//! the torsional pinned-pinned mode, which also has nodes at the sleepers). The shear-branch
//! and higher pinned-pinned modes have nodes at the sleepers too, but lie higher.

use nalgebra::{DMatrix, DVector};

use super::model::{Direction, TrackModel};

/// The largest sleeper/mid-span response ratio of a mode counted as pinned-pinned,
/// dimensionless. Exact pinned-pinned modes give ≈ 1e-14 (round-off); the next modes give
/// ratios of order 0.1 or more.
pub const NODE_RATIO: f64 = 1e-3;

/// Natural frequencies (Hz, ascending) and mass-normalised mode shapes (columns, modal
/// coordinates) of one group.
#[derive(Debug, Clone)]
pub struct Modes {
    /// Natural frequencies, Hz, ascending.
    pub frequency_hz: Vec<f64>,
    /// Mode shapes in the group's modal coordinates, one column per frequency.
    pub shapes: DMatrix<f64>,
}

/// The natural frequencies and mode shapes of `dir` (undamped).
pub fn natural_modes(model: &TrackModel, dir: Direction) -> Modes {
    let m = model.mass(dir);
    let k = model.stiffness(dir);
    let inv_sqrt: DVector<f64> = m.map(|x| 1.0 / x.sqrt());
    let a = DMatrix::from_fn(k.nrows(), k.ncols(), |i, j| {
        inv_sqrt[i] * k[(i, j)] * inv_sqrt[j]
    });
    // Symmetrise against round-off before the symmetric solver.
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let mut shapes = DMatrix::zeros(k.nrows(), order.len());
    let mut frequency_hz = Vec::with_capacity(order.len());
    for (col, &i) in order.iter().enumerate() {
        frequency_hz.push(eig.eigenvalues[i].max(0.0).sqrt() / (2.0 * std::f64::consts::PI));
        for r in 0..k.nrows() {
            shapes[(r, col)] = eig.eigenvectors[(r, i)] * inv_sqrt[r];
        }
    }
    Modes {
        frequency_hz,
        shapes,
    }
}

/// A pinned-pinned mode as identified from the model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PinnedPinned {
    /// Its natural frequency, Hz.
    pub frequency_hz: f64,
    /// Its sleeper/mid-span response ratio r, dimensionless.
    pub node_ratio: f64,
    /// Index of the mode in ascending order.
    pub mode_index: usize,
}

/// The pinned-pinned mode of `dir` (module doc), or `None` if no mode qualifies (the
/// window has fewer modes than bays, which core rejects anyway).
pub fn pinned_pinned(model: &TrackModel, dir: Direction, modes: &Modes) -> Option<PinnedPinned> {
    let s = model.spacing_m;
    let sleepers: Vec<f64> = (1..model.bays).map(|j| j as f64 * s).collect();
    let mids: Vec<f64> = (0..model.bays).map(|j| (j as f64 + 0.5) * s).collect();
    let mass = model.mass(dir);
    let m = model.modes;
    let bending = 2 * m; // v/w and θz/θy come first in both groups
    for (i, &f) in modes.frequency_hz.iter().enumerate() {
        let x = modes.shapes.column(i).into_owned();
        let at_sleepers = rms(&model.displacement_at(dir, &x, &sleepers));
        let at_mids = rms(&model.displacement_at(dir, &x, &mids));
        if at_mids == 0.0 {
            continue;
        }
        let ratio = at_sleepers / at_mids;
        let energy: Vec<f64> = (0..x.len()).map(|r| mass[r] * x[r] * x[r]).collect();
        let total: f64 = energy.iter().sum();
        let in_bending: f64 = energy[..bending].iter().sum();
        if ratio < NODE_RATIO && in_bending > 0.5 * total {
            return Some(PinnedPinned {
                frequency_hz: f,
                node_ratio: ratio,
                mode_index: i,
            });
        }
    }
    None
}

/// The torsional pinned-pinned mode: as [`pinned_pinned`] for the lateral group, but the
/// lowest node-at-sleeper mode whose energy is mostly torsion.
pub fn torsion_pinned_pinned(model: &TrackModel, modes: &Modes) -> Option<PinnedPinned> {
    let dir = Direction::Lateral;
    let s = model.spacing_m;
    let m = model.modes;
    let mass = model.mass(dir);
    // Torsion alone: evaluate θx at the points (head response would mix in v).
    let theta_at = |x: &DVector<f64>, xi: f64| -> f64 {
        let b = model.point_vector(Direction::Vertical, xi);
        (0..m).map(|n| b[n] * x[2 * m + n]).sum()
    };
    for (i, &f) in modes.frequency_hz.iter().enumerate() {
        let x = modes.shapes.column(i).into_owned();
        let at_sleepers = rms(&(1..model.bays)
            .map(|j| theta_at(&x, j as f64 * s))
            .collect::<Vec<_>>());
        let at_mids = rms(&(0..model.bays)
            .map(|j| theta_at(&x, (j as f64 + 0.5) * s))
            .collect::<Vec<_>>());
        let total: f64 = (0..x.len()).map(|r| mass[r] * x[r] * x[r]).sum();
        let torsion: f64 = (2 * m..3 * m).map(|r| mass[r] * x[r] * x[r]).sum();
        if at_mids > 0.0 && at_sleepers / at_mids < NODE_RATIO && torsion > 0.5 * total {
            return Some(PinnedPinned {
                frequency_hz: f,
                node_ratio: at_sleepers / at_mids,
                mode_index: i,
            });
        }
    }
    None
}

fn rms(v: &[f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}
