//! Elasto-plastic friction: a tangential spring in series with a Coulomb slider.
//!
//! Every friction contact of the wagon (wedge column faces, centre-bowl points, side-bearer
//! caps) is this element, never a `sign(v)` switch: a sign switch flips its force every step
//! when the sliding velocity hovers around zero at a fixed step, and it has no sticking
//! state at all. Here sticking is elastic and sliding is a return to the friction limit.
//!
//! # Law
//!
//! Body B moves by `x` (m) relative to body A along the contact (a scalar in 1-D, a vector
//! `[u, v]` of two orthogonal tangential axes in the planar version). A tangential spring of
//! stiffness `k_t` joins B to a slider at `s` (m, the state), and the slider can only move
//! when the spring force reaches the Coulomb capacity `C = μ·N` for the normal force `N ≥ 0`
//! given with each call. One update, from the slider position `sₙ` and the new
//! displacement `x`:
//!
//! ```text
//! trial (elastic predictor):   F* = −k_t (x − sₙ)                 force on B
//! stick  if |F*| ≤ C:          F = F*,            sₙ₊₁ = sₙ
//! slip   otherwise:            F = C · F*/|F*|,   sₙ₊₁ = x + F/k_t  (spring back on the limit)
//! no contact (N ≤ 0):          F = 0,             sₙ₊₁ = x          (elastic deflection released)
//! ```
//!
//! In the plane the return is radial (the closest point on the circle |F| = C), so the
//! friction force always points against the slider's motion, as Coulomb's law requires for
//! an isotropic contact. The direction of return comes from the trial *force*, a continuous
//! function of the state, not from the sign of a velocity.
//!
//! An optional viscous term `−c·v` acts in parallel with the whole element while the contact
//! is closed (N > 0). It is outside the Coulomb limit: with `c > 0` the total force may exceed
//! `μN` by `c|v|`. The default is `c = 0`.
//!
//! # Properties (tested below)
//!
//! - `|F| ≤ μN` always (friction part), and `F = −k_t x` exactly while sticking from rest.
//! - The slider moves only along `F`, so the dissipation of every step, `−F·(sₙ₊₁ − sₙ)`,
//!   is ≥ 0, and the work done on the element is never less than the change of its stored
//!   energy `½ k_t |x − s|²`: the element never gains energy, at any step size.
//! - A symmetric displacement cycle of amplitude `X > C/k_t` encloses the closed-form
//!   hysteresis area `4·C·(X − C/k_t)`.
//!
//! SOURCE: the return-mapping form of rate-independent friction: Simo & Hughes,
//! *Computational Inelasticity* (Springer 1998), ch. 1 (the 1-D frictional device and its
//! return map); Wriggers, *Computational Contact Mechanics* (2nd ed., Springer 2006), ch. 5
//! (penalty-regularised Coulomb friction with radial return) \[L\].
//!
//! # Units and state
//!
//! SI throughout. The state is the slider position in the same coordinate as `x`, a plain
//! `Copy` struct that the simulation keeps in its `State` (snapshot, hash). The nominal
//! state, slider at 0, is the relaxed element at the nominal position.

use crate::{ParamError, ValidRange};

/// Parameters of one spring–slider contact.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Params {
    /// Tangential (pre-sliding) stiffness `k_t` (N/m), > 0. Default 1e8 N/m: the centre-bowl
    /// contact point's value (calibrated, see [`centre_bowl`](super::centre_bowl)); each
    /// element that uses the slider sets its own.
    pub stiffness_n_per_m: f64,
    /// Coulomb friction coefficient μ (dimensionless), in [0, 1]. Default 0.3: the centre-bowl
    /// value (docs/parameters.md §1.2, dry 0.2–0.4).
    pub mu: f64,
    /// Viscous damping `c` in parallel with the element while in contact (N s/m), ≥ 0.
    /// Default 0 (calibrated: dry contacts; set > 0 only to damp the pre-sliding oscillation).
    pub damping_n_s_per_m: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            stiffness_n_per_m: 1.0e8,
            mu: 0.3,
            damping_n_s_per_m: 0.0,
        }
    }
}

/// Slider position of a 1-D element (m): the displacement at which the tangential spring is
/// relaxed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct State {
    /// Slider position (m), same coordinate as the displacement `x`. Nominal 0.
    pub slider_m: f64,
}

/// Slider position of a planar element (m), `[u, v]` along the contact's two tangential axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PlanarState {
    /// Slider position (m), `[u, v]`, same coordinates as the displacement. Nominal [0, 0].
    pub slider_m: [f64; 2],
}

/// The result of one 1-D return map.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Update {
    /// Friction force on B (N), `|force_n| ≤ capacity`.
    pub force_n: f64,
    /// The new slider state.
    pub state: State,
    /// Whether the slider moved (the contact slid) in this update.
    pub sliding: bool,
}

/// The result of one planar return map.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PlanarUpdate {
    /// Friction force on B (N), `[u, v]`, `|force_n| ≤ capacity`.
    pub force_n: [f64; 2],
    /// The new slider state.
    pub state: PlanarState,
    /// Whether the slider moved (the contact slid) in this update.
    pub sliding: bool,
}

impl State {
    /// The relaxed element at displacement `x_m` (slider under B).
    pub const fn relaxed_at(x_m: f64) -> Self {
        Self { slider_m: x_m }
    }

    /// The elastic (pre-sliding) deflection `x − s` (m) at displacement `x_m`.
    pub fn deflection_m(&self, x_m: f64) -> f64 {
        x_m - self.slider_m
    }
}

impl PlanarState {
    /// The relaxed element at displacement `x_m`.
    pub const fn relaxed_at(x_m: [f64; 2]) -> Self {
        Self { slider_m: x_m }
    }

    /// The elastic deflection `x − s` (m) at displacement `x_m`.
    pub fn deflection_m(&self, x_m: [f64; 2]) -> [f64; 2] {
        [x_m[0] - self.slider_m[0], x_m[1] - self.slider_m[1]]
    }

    /// The elastic predictor `F* = −k_t (x − s)` (N) at displacement `x_m`.
    pub fn trial_force_n(&self, stiffness_n_per_m: f64, x_m: [f64; 2]) -> [f64; 2] {
        let e = self.deflection_m(x_m);
        [-stiffness_n_per_m * e[0], -stiffness_n_per_m * e[1]]
    }

    /// The state whose spring holds force `force_n` on B at displacement `x_m`:
    /// `s = x + F/k_t`. Used by elements with their own yield surface (the wedge).
    pub fn holding(x_m: [f64; 2], force_n: [f64; 2], stiffness_n_per_m: f64) -> Self {
        Self {
            slider_m: [
                x_m[0] + force_n[0] / stiffness_n_per_m,
                x_m[1] + force_n[1] / stiffness_n_per_m,
            ],
        }
    }
}

/// One 1-D return map onto `|F| ≤ capacity_n` (N, ≥ 0), without damping. See the module
/// docs for the law. A NaN displacement or capacity gives a NaN force.
///
/// ```
/// use railslip_core::wagon::elements::spring_slider::{return_map, State};
/// // k_t = 1e6 N/m, capacity 1 kN: 0.5 mm sticks, 3 mm slides.
/// let u = return_map(1e6, &State::default(), 0.5e-3, 1000.0);
/// assert_eq!(u.force_n, -500.0);
/// let u = return_map(1e6, &u.state, 3e-3, 1000.0);
/// assert_eq!(u.force_n, -1000.0);
/// assert!(u.sliding && (u.state.slider_m - 2e-3).abs() < 1e-15);
/// ```
pub fn return_map(stiffness_n_per_m: f64, state: &State, x_m: f64, capacity_n: f64) -> Update {
    let trial = -stiffness_n_per_m * (x_m - state.slider_m);
    if trial.abs() > capacity_n {
        let force_n = libm::copysign(capacity_n, trial);
        return Update {
            force_n,
            state: State {
                slider_m: x_m + force_n / stiffness_n_per_m,
            },
            sliding: true,
        };
    }
    // NOTE: a NaN trial or capacity fails the comparison above and lands here; it must come
    // out as a NaN force, never be clamped to a finite one.
    Update {
        force_n: if capacity_n.is_nan() { f64::NAN } else { trial },
        state: *state,
        sliding: false,
    }
}

/// One planar (isotropic) return map onto `|F| ≤ capacity_n` (N, ≥ 0), radial return,
/// without damping. A NaN input gives a NaN force.
pub fn return_map_planar(
    stiffness_n_per_m: f64,
    state: &PlanarState,
    x_m: [f64; 2],
    capacity_n: f64,
) -> PlanarUpdate {
    let trial = state.trial_force_n(stiffness_n_per_m, x_m);
    let magnitude = crate::numerics::norm2(trial[0], trial[1]);
    if magnitude > capacity_n {
        // magnitude > capacity ≥ 0, so the division is safe.
        let scale = capacity_n / magnitude;
        let force_n = [trial[0] * scale, trial[1] * scale];
        return PlanarUpdate {
            force_n,
            state: PlanarState::holding(x_m, force_n, stiffness_n_per_m),
            sliding: true,
        };
    }
    // NOTE: NaN inputs land here (see `return_map`) and give a NaN force.
    PlanarUpdate {
        force_n: if capacity_n.is_nan() {
            [f64::NAN; 2]
        } else {
            trial
        },
        state: *state,
        sliding: false,
    }
}

/// How a normal force argument is read: closed contact, open contact, or NaN.
enum Contact {
    Closed(f64),
    Open,
    Invalid,
}

fn contact(normal_n: f64) -> Contact {
    if normal_n > 0.0 {
        Contact::Closed(normal_n)
    } else if normal_n <= 0.0 {
        Contact::Open
    } else {
        Contact::Invalid
    }
}

impl Params {
    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`ParamError`] naming `spring_slider.stiffness_n_per_m` (not > 0), `spring_slider.mu`
    /// (outside [0, 1]) or `spring_slider.damping_n_s_per_m` (negative), or any NaN.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::positive("spring_slider.stiffness_n_per_m", self.stiffness_n_per_m)?;
        ParamError::check("spring_slider.mu", self.mu, ValidRange::closed(0.0, 1.0))?;
        ParamError::check(
            "spring_slider.damping_n_s_per_m",
            self.damping_n_s_per_m,
            ValidRange::NON_NEGATIVE,
        )?;
        Ok(())
    }

    /// The 1-D element: total force on B (N) and the new state, for displacement `x_m` (m),
    /// velocity `v_mps` (m/s) of B relative to A and normal force `normal_n` (N; ≤ 0 means
    /// the contact is open).
    ///
    /// ```
    /// use railslip_core::wagon::elements::spring_slider::{Params, State};
    /// let p = Params { stiffness_n_per_m: 1e6, mu: 0.5, damping_n_s_per_m: 0.0 };
    /// let (f, s) = p.force(&State::default(), 0.01, 0.0, 1000.0);
    /// assert_eq!(f, -500.0); // μN = 500 N, sliding
    /// let (f, s) = p.force(&s, 0.01, 0.0, 0.0);
    /// assert_eq!((f, s), (0.0, State::relaxed_at(0.01))); // contact lost: released
    /// ```
    pub fn force(&self, state: &State, x_m: f64, v_mps: f64, normal_n: f64) -> (f64, State) {
        match contact(normal_n) {
            Contact::Closed(n) => {
                let u = return_map(self.stiffness_n_per_m, state, x_m, self.mu * n);
                (u.force_n - self.damping_n_s_per_m * v_mps, u.state)
            }
            Contact::Open => (0.0, State::relaxed_at(x_m)),
            Contact::Invalid => (f64::NAN, *state),
        }
    }

    /// The planar element: total force on B (N, `[u, v]`) and the new state, for
    /// displacement `x_m` (m), velocity `v_mps` (m/s) and normal force `normal_n` (N).
    pub fn force_planar(
        &self,
        state: &PlanarState,
        x_m: [f64; 2],
        v_mps: [f64; 2],
        normal_n: f64,
    ) -> ([f64; 2], PlanarState) {
        match contact(normal_n) {
            Contact::Closed(n) => {
                let u = return_map_planar(self.stiffness_n_per_m, state, x_m, self.mu * n);
                let c = self.damping_n_s_per_m;
                (
                    [u.force_n[0] - c * v_mps[0], u.force_n[1] - c * v_mps[1]],
                    u.state,
                )
            }
            Contact::Open => ([0.0; 2], PlanarState::relaxed_at(x_m)),
            Contact::Invalid => ([f64::NAN; 2], *state),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    use proptest::prelude::*;

    const K: f64 = 1.0e6;
    fn params() -> Params {
        Params {
            stiffness_n_per_m: K,
            mu: 0.4,
            damping_n_s_per_m: 0.0,
        }
    }

    #[test]
    fn elastic_below_the_limit_is_exactly_linear() {
        let p = params();
        // Capacity 0.4·2500 = 1000 N, so |x| ≤ 1 mm sticks.
        for &x in &[-1.0e-3, -3.7e-4, 0.0, 2.2e-4, 9.99e-4] {
            let (f, s) = p.force(&State::default(), x, 0.0, 2500.0);
            assert_eq!(f, -K * x);
            assert_eq!(s, State::default());
        }
        let (f, s) = p.force_planar(&PlanarState::default(), [3e-4, -4e-4], [0.0; 2], 2500.0);
        assert_eq!(f, [-K * 3e-4, K * 4e-4]);
        assert_eq!(s, PlanarState::default());
    }

    /// A normal force: mostly in 0 … `max_n` N, sometimes exactly 0 (contact lost).
    fn normal(max_n: f64) -> impl Strategy<Value = f64> {
        prop_oneof![1 => Just(0.0), 19 => 0.0..max_n]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(200))]

        /// Over sequences of motions (state carried from one to the next) and normal forces
        /// with contact loss, the force never exceeds μN, in one and in two dimensions.
        #[test]
        fn force_never_exceeds_mu_n(
            steps in proptest::collection::vec(
                (normal(5000.0), -2e-3..2e-3_f64, -2e-3..2e-3_f64, -2e-3..2e-3_f64),
                1..100,
            ),
        ) {
            let p = params();
            let mut s1 = State::default();
            let mut s2 = PlanarState::default();
            for (n, x, y0, y1) in steps {
                let (f, s) = p.force(&s1, x, 0.0, n);
                prop_assert!(f.abs() <= p.mu * n * (1.0 + 1e-12), "{f} > μ·{n}");
                s1 = s;
                let (f, s) = p.force_planar(&s2, [y0, y1], [0.0; 2], n);
                prop_assert!(libm::hypot(f[0], f[1]) <= p.mu * n * (1.0 + 1e-12));
                s2 = s;
            }
        }

        /// Work done on the element over a step, with the end-of-step force (the discrete
        /// rule the return map is consistent with), is never less than the change of the
        /// stored energy ½k|x − s|², for random motion, random normal force and contact loss.
        #[test]
        fn never_gains_energy_at_any_step(
            steps in proptest::collection::vec(
                (normal(4000.0), -5e-4..5e-4_f64, -5e-4..5e-4_f64, -5e-4..5e-4_f64),
                1..100,
            ),
        ) {
            let p = params();
            let mut s1 = State::default();
            let mut s2 = PlanarState::default();
            let (mut x1, mut x2) = (0.0, [0.0; 2]);
            for (n, dx1, dx2a, dx2b) in steps {
                let nx1 = x1 + dx1;
                let (f, s) = p.force(&s1, nx1, 0.0, n);
                let work_in = -f * (nx1 - x1);
                let e0 = 0.5 * K * s1.deflection_m(x1).powi(2);
                let e1 = 0.5 * K * s.deflection_m(nx1).powi(2);
                prop_assert!(work_in - (e1 - e0) >= -1e-12 * (e0 + e1 + 1e-9));
                // The slider moves only along the force: dissipation ≥ 0 (to rounding, 1e-12 J).
                prop_assert!(-f * (s.slider_m - s1.slider_m) >= -1e-12);
                s1 = s;
                x1 = nx1;

                let nx2 = [x2[0] + dx2a, x2[1] + dx2b];
                let (f, s) = p.force_planar(&s2, nx2, [0.0; 2], n);
                let work_in = -(f[0] * (nx2[0] - x2[0]) + f[1] * (nx2[1] - x2[1]));
                let d0 = s2.deflection_m(x2);
                let d1 = s.deflection_m(nx2);
                let e0 = 0.5 * K * (d0[0] * d0[0] + d0[1] * d0[1]);
                let e1 = 0.5 * K * (d1[0] * d1[0] + d1[1] * d1[1]);
                prop_assert!(work_in - (e1 - e0) >= -1e-12 * (e0 + e1 + 1e-9));
                s2 = s;
                x2 = nx2;
            }
        }
    }

    #[test]
    fn hysteresis_loop_area_matches_closed_form() {
        // SOURCE: the rigid-plastic-with-elastic-spring loop is a parallelogram of height
        // 2C and width 2(X − C/k): area 4·C·(X − C/k).
        let p = params();
        let n = 2500.0;
        let cap = p.mu * n; // 1000 N, yield at 1 mm
        let amp = 5.0e-3;
        let expected = 4.0 * cap * (amp - cap / K); // 16 J
        let steps = 20_000;
        let mut s = State::default();
        let mut x_prev = 0.0;
        let (mut f_prev, _) = p.force(&s, 0.0, 0.0, n);
        let mut area = 0.0;
        // Three cycles; the first starts from rest and is not a closed loop, the last is
        // the steady one that is checked.
        for _ in 0..3 {
            area = 0.0;
            for i in 1..=steps {
                let x = amp * libm::sin(2.0 * PI * i as f64 / steps as f64);
                let (f, s_new) = p.force(&s, x, 0.0, n);
                // Work done by the element on B is ∫F dx; the loop's area is its negative.
                area -= 0.5 * (f + f_prev) * (x - x_prev);
                s = s_new;
                f_prev = f;
                x_prev = x;
            }
        }
        let rel = (area - expected).abs() / expected;
        // Tolerance 1e-6 (the brief allowed 1 %): the trapezoid rule is exact on the
        // elastic and the sliding branches and misses only a sliver at the two yield points
        // per cycle; measured 2e-8 at 20 000 steps per cycle.
        assert!(rel < 1e-6, "area {area} J vs {expected} J ({rel:e})");

        // The planar element along any fixed direction is the same loop.
        let dir = [libm::cos(0.5), libm::sin(0.5)];
        let mut s = PlanarState::default();
        let mut area2 = 0.0;
        let mut xp = [0.0; 2];
        let mut fp = [0.0; 2];
        for _ in 0..3 {
            area2 = 0.0;
            for i in 1..=steps {
                let a = amp * libm::sin(2.0 * PI * i as f64 / steps as f64);
                let x = [a * dir[0], a * dir[1]];
                let (f, s_new) = p.force_planar(&s, x, [0.0; 2], n);
                area2 -= 0.5 * ((f[0] + fp[0]) * (x[0] - xp[0]) + (f[1] + fp[1]) * (x[1] - xp[1]));
                s = s_new;
                fp = f;
                xp = x;
            }
        }
        assert!((area2 - area).abs() < 1e-9 * expected, "{area2} vs {area}");
    }

    #[test]
    fn planar_return_is_radial() {
        let p = params();
        // Trial force 5 kN at 3-4-5 angles, capacity 1 kN: returned force keeps the direction.
        let (f, s) = p.force_planar(&PlanarState::default(), [3e-3, 4e-3], [0.0; 2], 2500.0);
        assert!((f[0] + 600.0).abs() < 1e-9 && (f[1] + 800.0).abs() < 1e-9);
        // The slider sits on the line of the motion, 1 mm (C/k) behind B.
        let e = s.deflection_m([3e-3, 4e-3]);
        assert!((e[0] - 0.6e-3).abs() < 1e-15 && (e[1] - 0.8e-3).abs() < 1e-15);
    }

    #[test]
    fn loss_of_contact_gives_zero_force_and_releases_the_spring() {
        let p = params();
        let (_, s) = p.force(&State::default(), 5e-4, 0.0, 2500.0); // elastic, 500 N
        let (f, s) = p.force(&s, 6e-4, 1.0, 0.0);
        assert_eq!(f, 0.0);
        assert_eq!(s.deflection_m(6e-4), 0.0);
        // Contact closes again: the spring starts relaxed at the new position.
        let (f, _) = p.force(&s, 6e-4, 0.0, 2500.0);
        assert_eq!(f, 0.0);
        let (f, s) = p.force_planar(&PlanarState::default(), [1e-4, 0.0], [0.0; 2], -3.0);
        assert_eq!(f, [0.0; 2]);
        assert_eq!(s.deflection_m([1e-4, 0.0]), [0.0; 2]);
    }

    #[test]
    fn viscous_term_acts_in_parallel_only_in_contact() {
        let p = Params {
            damping_n_s_per_m: 2000.0,
            ..params()
        };
        let (f, _) = p.force(&State::default(), 1e-4, 0.1, 2500.0);
        assert_eq!(f, -K * 1e-4 - 200.0);
        let (f, _) = p.force(&State::default(), 1e-4, 0.1, 0.0);
        assert_eq!(f, 0.0);
    }

    #[test]
    fn nan_in_gives_nan_out() {
        let p = params();
        assert!(p.force(&State::default(), f64::NAN, 0.0, 1.0).0.is_nan());
        assert!(p.force(&State::default(), 0.0, 0.0, f64::NAN).0.is_nan());
        assert!(
            p.force_planar(&PlanarState::default(), [0.0, f64::NAN], [0.0; 2], 1.0)
                .0[1]
                .is_nan()
        );
        assert!(
            return_map(K, &State::default(), 0.0, f64::NAN)
                .force_n
                .is_nan()
        );
    }

    #[test]
    fn validate_rejects_bad_fields() {
        assert_eq!(Params::default().validate(), Ok(()));
        let bad = [
            (
                Params {
                    stiffness_n_per_m: 0.0,
                    ..Params::default()
                },
                "spring_slider.stiffness_n_per_m",
            ),
            (
                Params {
                    mu: 1.2,
                    ..Params::default()
                },
                "spring_slider.mu",
            ),
            (
                Params {
                    mu: -0.1,
                    ..Params::default()
                },
                "spring_slider.mu",
            ),
            (
                Params {
                    mu: f64::NAN,
                    ..Params::default()
                },
                "spring_slider.mu",
            ),
            (
                Params {
                    damping_n_s_per_m: -1.0,
                    ..Params::default()
                },
                "spring_slider.damping_n_s_per_m",
            ),
        ];
        for (p, name) in bad {
            assert_eq!(p.validate().map_err(|e| e.name), Err(name));
        }
    }
}
