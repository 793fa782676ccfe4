//! The wagon linearised about its static equilibrium, standing on rigid rails.
//!
//! # Model
//!
//! - **Elements:** `K = −∂F/∂q` and `C = −∂F/∂v` of core's `element_forces` by central
//!   differences (step [`DIFFERENCE_STEP`]) at the static equilibrium, straight track,
//!   friction state as found by the statics. The friction contacts of the centre bowls and
//!   side bearers are linearised **in stick**: their pre-sliding springs act. The friction
//!   wedges are linearised by [`WedgeLinearisation`]: by default **sliding** (column friction
//!   removed, the wedge's geometric stiffness `k_w cot²θ` and its spring kept), because the
//!   wedges' pre-sliding range (≈ 0.36 mm) is far below the amplitude of the ride modes, and
//!   a stuck wedge (column stiffness 5e7 N/m) locks the secondary suspension: the car-body
//!   bounce rises from ≈ 2.2 Hz to ≈ 10 Hz. Coulomb friction has no viscous equivalent
//!   independent of amplitude, so the sliding wedges add no damping here.
//! - **Contacts:** each wheel stands on a rigid rail through its contact point
//!   `(0, ±b0, −r0)` from the wheelset centre: vertically the linear Hertz spring of the
//!   statics (`dN/dδ` at `W/8`), laterally the contact patch's pre-sliding (Mindlin)
//!   stiffness `8 G c/(2 − ν)`, `c = √(ab)` of the Hertz ellipse at the static load
//!   (Johnson 1985, §7.2 \[L\]): the wagon stands, so the patches stick. Longitudinally and in
//!   spin there is no creep (the wagon is at rest and the wheels roll freely): the common
//!   spin of each wheelset and the wagon's longitudinal translation are rigid-body modes.
//! - **Not included:** creep (and so the kinematic and creep-damped wheelset modes), the
//!   gyroscopic terms (speed zero), the rails' flexibility, and the geometric (pendulum)
//!   stiffness of the weight on rotated bodies, which the first-order kinematics of core
//!   leave out (it would lower the car-body roll stiffness by about 10 %).
//!
//! M is core's diagonal mass matrix.

use nalgebra::{DMatrix, DVector};
use railslip_core::contact::hertz::Elastic;
use railslip_core::wagon::WAGON_DOF;
use railslip_core::wagon::WagonParams;
use railslip_core::wagon::assembly::contact_lever_m;
use railslip_core::wagon::body_loads::mass_diagonal;
use railslip_core::wagon::dof::{self, WheelId};
use railslip_core::wagon::element_forces;
use railslip_core::wagon::frames::FrameOffsets;
use railslip_core::wagon::statics::{
    StaticEquilibrium, StaticsError, static_contact, static_equilibrium,
};

/// Central-difference step (m, rad, m/s, rad/s). Far inside every element's linear range
/// at equilibrium (the smallest, a wedge or bowl point's pre-sliding range, is 0.15 mm) and
/// large enough that rounding of ≈ 1e6 N forces (≈ 1e-10 N) costs under 1e-3 N/m.
pub const DIFFERENCE_STEP: f64 = 1e-7;

/// How the friction wedges enter the linearisation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WedgeLinearisation {
    /// Sliding: the column friction removed (μ = 0), spring and wedge geometry kept.
    Slide,
    /// Sticking: the column contact's pre-sliding stiffness acts.
    Stick,
}

impl WedgeLinearisation {
    /// `"slide"` or `"stick"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Slide => "slide",
            Self::Stick => "stick",
        }
    }
}

/// The linearised wagon: `M q̈ + C q̇ + K q = 0` about the static equilibrium.
#[derive(Debug, Clone)]
pub struct LinearWagon {
    /// Diagonal of M (kg, kg m²), DOF order.
    pub mass: DVector<f64>,
    /// K (N/m, N, N m/rad), elements and contacts.
    pub stiffness: DMatrix<f64>,
    /// C (N s/m, …), elements only.
    pub damping: DMatrix<f64>,
    /// `max |K − Kᵀ| / max |K|`: how far the elements are from conservative (round-off
    /// for springs; the stuck wedges' and bowls' springs are symmetric too).
    pub stiffness_asymmetry: f64,
    /// Vertical contact stiffness per wheel (N/m).
    pub contact_vertical_n_per_m: f64,
    /// Lateral contact stiffness per wheel (N/m).
    pub contact_lateral_n_per_m: f64,
    /// The equilibrium linearised about.
    pub statics: StaticEquilibrium,
    /// The parameters linearised (for the mode patterns' geometry).
    pub params: WagonParams,
}

/// Linearises `p` about its static equilibrium (see the module docs).
///
/// # Errors
///
/// As [`static_equilibrium`]; a bad contact parameter as [`StaticsError::Param`].
pub fn linearise(p: &WagonParams, wedges: WedgeLinearisation) -> Result<LinearWagon, StaticsError> {
    let eq = static_equilibrium(p)?;
    let mut lp = *p;
    if wedges == WedgeLinearisation::Slide {
        lp.wedge.mu = 0.0;
    }
    let h = DIFFERENCE_STEP;
    let zero = [0.0; WAGON_DOF];
    let mut k = DMatrix::zeros(WAGON_DOF, WAGON_DOF);
    let mut c = DMatrix::zeros(WAGON_DOF, WAGON_DOF);
    let forces = |q: &[f64; WAGON_DOF], v: &[f64; WAGON_DOF]| {
        element_forces(&lp, q, v, &FrameOffsets::ZERO, &eq.state).0
    };
    for j in 0..WAGON_DOF {
        let (mut qp, mut qm) = (eq.q, eq.q);
        qp[j] += h;
        qm[j] -= h;
        let (fp, fm) = (forces(&qp, &zero), forces(&qm, &zero));
        let (mut vp, mut vm) = (zero, zero);
        vp[j] = h;
        vm[j] = -h;
        let (gp, gm) = (forces(&eq.q, &vp), forces(&eq.q, &vm));
        for i in 0..WAGON_DOF {
            k[(i, j)] = -(fp[i] - fm[i]) / (2.0 * h);
            c[(i, j)] = -(gp[i] - gm[i]) / (2.0 * h);
        }
    }
    let scale = k.amax();
    let stiffness_asymmetry = (&k - k.transpose()).amax() / scale;

    let hertz = static_contact(p)?;
    let wheel_load = p.total_weight_n() / 8.0;
    let kv = eq.contact_stiffness_n_per_m;
    let ellipse = hertz.ellipse(wheel_load);
    let steel = Elastic::STEEL;
    let kl =
        8.0 * steel.shear_modulus_pa() * (ellipse.a_m * ellipse.b_m).sqrt() / (2.0 - steel.poisson);
    for i in WheelId::ALL {
        let lever = contact_lever_m(p, i);
        let ws = i.wheelset();
        let y = dof::wheelset(ws, dof::Translation::Y).get();
        let z = dof::wheelset(ws, dof::Translation::Z).get();
        let roll = dof::wheel_roll(i).get();
        // Contact point motion (θ × r): vertical z + roll·r_y, lateral y − roll·r_z.
        add_spring(&mut k, kv, &[(z, 1.0), (roll, lever[1])]);
        add_spring(&mut k, kl, &[(y, 1.0), (roll, -lever[2])]);
    }
    Ok(LinearWagon {
        mass: DVector::from_column_slice(&mass_diagonal(p)),
        stiffness: k,
        damping: c,
        stiffness_asymmetry,
        contact_vertical_n_per_m: kv,
        contact_lateral_n_per_m: kl,
        statics: eq,
        params: *p,
    })
}

/// Adds a spring of stiffness `k` on the coordinate `u = Σ a_i q_i` to `m`: `k a aᵀ`.
fn add_spring(m: &mut DMatrix<f64>, k: f64, terms: &[(usize, f64)]) {
    for &(i, ai) in terms {
        for &(j, aj) in terms {
            m[(i, j)] += k * ai * aj;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stiffness_is_symmetric_and_positive_on_the_diagonal() {
        let lin = linearise(&WagonParams::loaded(), WedgeLinearisation::Slide).unwrap();
        assert!(
            lin.stiffness_asymmetry < 1e-6,
            "{}",
            lin.stiffness_asymmetry
        );
        for i in 0..WAGON_DOF {
            assert!(lin.stiffness[(i, i)] >= 0.0, "{}", dof::DOF_NAMES[i]);
        }
        // Mindlin lateral stiffness of a ≈ 6 mm patch: a few GN/m.
        assert!((5e8..5e9).contains(&lin.contact_lateral_n_per_m));
    }
}
