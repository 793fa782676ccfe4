//! Point receptance and static deflection of the modal track.
//!
//! # Method
//!
//! Harmonic motion x·e^{iωt} under a unit point force b·e^{iωt} (b from
//! [`TrackModel::point_vector`]) solves (D(ω) + U·Z(ω)·Uᵀ)·x = b with
//! D = (1 + iωα)·K_beam − ω²M the rails (α the rail's stiffness-proportional damping;
//! block-diagonal per mode) and Z = diag(kⱼ + iωcⱼ) the supports. The receptance is the
//! response at the load point, H(ω) = bᵀx (m/N; w for vertical, head lateral for lateral).
//! The Woodbury identity gives
//!
//! ```text
//! y = D⁻¹b,   g = Uᵀy,   S = Z⁻¹ + UᵀD⁻¹U,   H = bᵀy − gᵀS⁻¹g
//! ```
//!
//! (D and Z are complex symmetric, so bᵀD⁻¹U = (UᵀD⁻¹b)ᵀ). A frequency costs
//! O(n_loc²·n_m) (n_loc support coordinates) plus an n_loc × n_loc complex LU, instead of a
//! dense solve of the whole group. Sign convention e^{iωt}: the phase is 0 for a static
//! (stiffness-like) response and tends to −π above resonance.
//!
//! The static deflection solves K x = b P by a dense Cholesky factorisation of K (an
//! independent path; the tests check H(ω → 0) against it).

use nalgebra::{Complex, DMatrix, DVector};

use super::model::{Coefficient, Direction, TrackModel};

type C64 = Complex<f64>;

/// Where along the window a point load acts: near the window centre.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Position {
    /// Mid-way between the two sleepers just past the centre: ξ = (⌊N/2⌋ + ½)·s.
    Midspan,
    /// Above the centre sleeper: ξ = ⌊N/2⌋·s.
    Sleeper,
}

impl Position {
    /// The window coordinate, m.
    pub fn window_coordinate_m(self, model: &TrackModel) -> f64 {
        let centre = (model.bays / 2) as f64;
        match self {
            Position::Midspan => (centre + 0.5) * model.spacing_m,
            Position::Sleeper => centre * model.spacing_m,
        }
    }
}

/// H(ω) at window coordinate `xi_m` for each frequency in `frequency_hz` (m/N, complex).
pub fn receptance(model: &TrackModel, dir: Direction, xi_m: f64, frequency_hz: &[f64]) -> Vec<C64> {
    let b = model.point_vector(dir, xi_m);
    let u = model.support_basis(dir);
    let k = model.support_local(dir, Coefficient::Stiffness);
    let c = model.support_local(dir, Coefficient::Damping);
    frequency_hz
        .iter()
        .map(|&f| {
            let omega = 2.0 * std::f64::consts::PI * f;
            point_receptance(model, dir, omega, &b, &u, &k, &c)
        })
        .collect()
}

fn point_receptance(
    model: &TrackModel,
    dir: Direction,
    omega: f64,
    b: &DVector<f64>,
    u: &DMatrix<f64>,
    k: &DVector<f64>,
    c: &DVector<f64>,
) -> C64 {
    let real = |m: &DMatrix<f64>| m.map(|x| C64::new(x, 0.0));
    let bc = real(&DMatrix::from_column_slice(b.len(), 1, b.as_slice()));
    let uc = real(u);
    let mut y = bc.clone();
    let mut du = uc.clone();
    block_solve(model, dir, omega, &mut y);
    block_solve(model, dir, omega, &mut du);
    let ut = uc.transpose();
    let g = &ut * &y;
    let mut s = &ut * &du;
    for j in 0..s.nrows() {
        s[(j, j)] += C64::new(1.0, 0.0) / C64::new(k[j], omega * c[j]);
    }
    let direct = (bc.transpose() * &y)[(0, 0)];
    let gv = g.column(0).into_owned();
    // NOTE: nalgebra's `dot` does not conjugate (that is `dotc`), as the complex symmetric
    // Woodbury form needs.
    match s.lu().solve(&gv) {
        Some(t) => direct - gv.dot(&t),
        None => C64::new(f64::NAN, f64::NAN),
    }
}

/// rhs ← D(ω)⁻¹·rhs, block by block (2 × 2 per bending mode, 1 × 1 per torsion mode), with
/// D = (1 + iωα)K − ω²M. With α > 0 no block is singular at a real frequency; with α = 0 an
/// exact block resonance gives inf, as the undamped model does.
fn block_solve(model: &TrackModel, dir: Direction, omega: f64, rhs: &mut DMatrix<C64>) {
    let m = model.modes;
    let w2 = C64::new(omega * omega, 0.0);
    let damp = C64::new(1.0, omega * model.rail.stiffness_damping_s);
    let blocks = match dir {
        Direction::Vertical => &model.vertical,
        Direction::Lateral => &model.lateral,
    };
    for (n, bl) in blocks.iter().enumerate().take(m) {
        let a = damp * bl.stiffness_dd_n_per_m - w2 * bl.mass_kg;
        let bb = damp * bl.stiffness_dr_n_per_rad;
        let d = damp * bl.stiffness_rr_n_m_per_rad - w2 * bl.inertia_kg_m2;
        let det = a * d - bb * bb;
        for col in 0..rhs.ncols() {
            let (r1, r2) = (rhs[(n, col)], rhs[(m + n, col)]);
            rhs[(n, col)] = (d * r1 - bb * r2) / det;
            rhs[(m + n, col)] = (a * r2 - bb * r1) / det;
        }
        if dir == Direction::Lateral {
            let t = &model.torsion[n];
            let dt = damp * t.stiffness_n_m_per_rad - w2 * t.inertia_kg_m2;
            for col in 0..rhs.ncols() {
                rhs[(2 * m + n, col)] /= dt;
            }
        }
    }
}

/// Static response (m) at window coordinate `xi_m` to a point load `load_n` (N) there:
/// vertical deflection w, or lateral head displacement. Dense Cholesky of K.
///
/// Returns `None` if K is not positive definite (not for any track core accepts).
pub fn static_deflection(
    model: &TrackModel,
    dir: Direction,
    xi_m: f64,
    load_n: f64,
) -> Option<f64> {
    let k = model.stiffness(dir);
    let b = model.point_vector(dir, xi_m);
    let chol = k.cholesky()?;
    let x = chol.solve(&(&b * load_n));
    Some(b.dot(&x))
}

/// The static modal displacement vector of the group under `load_n` at `xi_m`.
pub fn static_solution(
    model: &TrackModel,
    dir: Direction,
    xi_m: f64,
    load_n: f64,
) -> Option<DVector<f64>> {
    let k = model.stiffness(dir);
    let b = model.point_vector(dir, xi_m);
    Some(k.cholesky()?.solve(&(&b * load_n)))
}
