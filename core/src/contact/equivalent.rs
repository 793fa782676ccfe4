//! How a wheel with two contact points (tread and flange) meets friction: each point
//! against its own limit, or the wheel as one equivalent contact.
//!
//! # The rules ([`SaturationRule`])
//!
//! - **Point.** Each point has its own stick–slip state and saturates against its own
//!   μs·N_p ([`super::stick_slip`]). Two contact patches are two friction contacts.
//! - **Wheel.** The equivalent single contact of look-up-table codes such as VAMPIRE's,
//!   from which the paper's contact data came (the paper, §3): the wheel's tangential
//!   resultant is compared with μs·ΣN. The points' linear Kalker forces are resolved into
//!   the wheelset's track frame before they are combined, since their contact planes are
//!   tilted by their contact angles γ_p (a few mrad on the tread, 60–70° on the flange):
//!
//!   R = Σ_p [Fx,p·x̂ + Fy,p·t_p],  t_p = (0, cos γ_p, σ sin γ_p)
//!
//!   (σ = +1 for the left wheel, −1 for the right). The stick–slip law is applied to
//!   (|R|, ΣN) with one state per wheel, and the one factor it gives, F/F_lin, scales
//!   every point's forces and moment, so the points' resultant is the equivalent contact's
//!   force. With one point in contact the two rules agree (exactly on a tread at γ = 0, to
//!   rounding otherwise).
//!
//! The falling-friction law needs a slip velocity for the equivalent contact: the
//! normal-load-weighted mean of the points' slip velocities.
//!
//! Units: forces N, moments N m, velocities m/s, angles through their sine and cosine.

use super::kalker::CreepForces;
use super::stick_slip::{FrictionLaw, StickSlipState, TangentialForce};

/// Which contact a wheel's friction limit applies to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum SaturationRule {
    /// Each contact point saturates against its own μs·N_p, with its own state.
    Point,
    /// The wheel's tangential resultant saturates against μs·ΣN, with one state per
    /// wheel (the paper's look-up-table contact).
    #[default]
    Wheel,
}

/// One point's linear forces and what resolving them needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLinear {
    /// The linear Kalker forces in the point's own contact frame, N and N m.
    pub linear: CreepForces,
    /// Normal force, N (0: the point carries nothing).
    pub normal_n: f64,
    /// Slip-velocity magnitude, m/s.
    pub slip_velocity_mps: f64,
    /// σ·sin γ and cos γ of the point's contact angle: the lateral tangent's vertical and
    /// lateral components in the track frame.
    pub tangent_zy: [f64; 2],
}

/// A point's tangential force `f` (in its own contact plane, with the lateral tangent's
/// components `[t_z, t_y]`) in the track frame, `[x, y, z]`, N.
pub fn in_track_frame(f: &CreepForces, [t_z, t_y]: [f64; 2]) -> [f64; 3] {
    [f.fx_n, f.fy_n * t_y, f.fy_n * t_z]
}

/// The magnitude of a track-frame force `[x, y, z]`, N.
pub fn magnitude_n([x, y, z]: [f64; 3]) -> f64 {
    // NOTE: √(x² + y² + z²), not a scaled norm: contact forces are far from overflow.
    libm::sqrt(x * x + y * y + z * z)
}

/// Applies `law` to the wheel as one equivalent contact (rule [`SaturationRule::Wheel`])
/// and advances the wheel's `state`. `points` are the tread and flange points, `None`
/// where the table has no such point. Returns the tangential force of the equivalent
/// contact (its `forces` are of the resultant, `fy_n` the resultant's component across x);
/// the caller scales each point's linear forces by its `scale`.
pub fn update_wheel(
    law: &FrictionLaw,
    state: &mut StickSlipState,
    points: &[Option<PointLinear>; 2],
) -> TangentialForce {
    let mut r = [0.0; 3];
    let (mut normal_n, mut weighted_slip) = (0.0, 0.0);
    for p in points.iter().flatten() {
        // NOTE: a NaN normal force enters the sum too, and so reaches the output, where the
        // step guard detects it.
        if p.normal_n > 0.0 || p.normal_n.is_nan() {
            for (r, f) in r.iter_mut().zip(in_track_frame(&p.linear, p.tangent_zy)) {
                *r += f;
            }
            normal_n += p.normal_n;
            weighted_slip += p.normal_n * p.slip_velocity_mps;
        }
    }
    let slip_mps = if normal_n > 0.0 {
        weighted_slip / normal_n
    } else {
        0.0
    };
    let [x, y, z] = r;
    let resultant = CreepForces {
        fx_n: x,
        fy_n: crate::numerics::norm2(y, z),
        mz_n_m: 0.0,
    };
    state.update(law, resultant, normal_n, slip_mps)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::stick_slip::{Adhesion, StickSlipState};

    const MU_S: f64 = 0.3;
    const MU_K: f64 = 0.22;

    fn point(fx: f64, fy: f64, n: f64, gamma: f64, sigma: f64) -> PointLinear {
        PointLinear {
            linear: CreepForces {
                fx_n: fx,
                fy_n: fy,
                mz_n_m: 0.0,
            },
            normal_n: n,
            slip_velocity_mps: 0.0,
            tangent_zy: [sigma * libm::sin(gamma), libm::cos(gamma)],
        }
    }

    /// One point in contact: the wheel rule is the point rule, bit for bit.
    #[test]
    fn one_point_gives_the_point_rule_exactly() {
        let law = FrictionLaw::new_stick_slip(MU_S, MU_K).unwrap();
        for fy in [-5_000.0, 20_000.0, 60_000.0, 120_000.0] {
            let p = point(-3_000.0, fy, 80_000.0, 0.0, 1.0);
            let (mut a, mut b) = (StickSlipState::default(), StickSlipState::default());
            let wheel = update_wheel(&law, &mut a, &[Some(p), None]);
            let single = b.update(&law, p.linear, p.normal_n, 0.0);
            assert_eq!(wheel.scale, single.scale);
            assert_eq!(wheel.adhesion, single.adhesion);
        }
    }

    /// Two opposite lateral forces on planes 70° apart do not cancel as plain numbers
    /// would: the resultant of F on the tread (γ = 0) and −F on the flange (γ = 70°) has
    /// the magnitude 2F·sin 35° (law of cosines, 110° between t₁ and −t₂).
    #[test]
    fn the_resultant_is_resolved_into_one_frame() {
        let g = 70f64.to_radians();
        let f = 10_000.0;
        let forces = [
            CreepForces {
                fx_n: 0.0,
                fy_n: f,
                mz_n_m: 0.0,
            },
            CreepForces {
                fx_n: 0.0,
                fy_n: -f,
                mz_n_m: 0.0,
            },
        ];
        let tz = [[0.0, 1.0], [libm::sin(g), libm::cos(g)]];
        let [a, b] = [0, 1].map(|k| in_track_frame(&forces[k], tz[k]));
        let sum = [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
        let expected = 2.0 * f * (35f64.to_radians()).sin();
        assert!((magnitude_n(sum) - expected).abs() < 1e-9 * f);
    }

    /// The equivalent contact slides when the resultant's linear force reaches 3·μs·ΣN,
    /// though neither point alone would under the point rule: the sum of two points at
    /// u = 2 each, aligned, is u = 2 against the summed load, and at u = 3.3 each it slides.
    #[test]
    fn the_wheel_slides_against_the_summed_limit() {
        let law = FrictionLaw::new_stick_slip(MU_S, MU_K).unwrap();
        let (n1, n2) = (60_000.0, 90_000.0);
        let at = |u: f64| {
            [
                Some(point(0.0, u * MU_S * n1, n1, 0.0, 1.0)),
                Some(point(0.0, u * MU_S * n2, n2, 0.0, 1.0)),
            ]
        };
        let mut s = StickSlipState::default();
        let t = update_wheel(&law, &mut s, &at(2.0));
        assert_eq!(t.adhesion, Adhesion::Stick);
        // JV at u = 2: ε = 1 − 2/3 + 4/27.
        assert!((t.scale - (1.0 - 2.0 / 3.0 + 4.0 / 27.0)).abs() < 1e-15);
        let t = update_wheel(&law, &mut s, &at(3.3));
        assert_eq!(t.adhesion, Adhesion::Slip);
        // Sliding: μk·ΣN over |F_lin|.
        let expected = MU_K * (n1 + n2) / (3.3 * MU_S * (n1 + n2));
        assert!((t.scale - expected).abs() < 1e-15);
    }

    /// A point that carries nothing neither adds force nor load.
    #[test]
    fn an_unloaded_point_adds_nothing() {
        let law = FrictionLaw::new_stick_slip(MU_S, MU_K).unwrap();
        let p = point(-3_000.0, 20_000.0, 80_000.0, 0.0, 1.0);
        let open = point(0.0, 0.0, 0.0, 1.2, 1.0);
        let (mut a, mut b) = (StickSlipState::default(), StickSlipState::default());
        let two = update_wheel(&law, &mut a, &[Some(p), Some(open)]);
        let one = update_wheel(&law, &mut b, &[Some(p), None]);
        assert_eq!(two.scale, one.scale);
        assert_eq!(two.saturation_n, one.saturation_n);
    }
}
