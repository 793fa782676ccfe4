//! [`ModalTrack`]: the two rails' modal state in a moving window, and its step.
//!
//! - this file: the type, its construction and validation, configuration and state
//!   accessors, and the vehicle's interface (rail motion at a point, contact loads);
//! - [`step`](self::step): the step's stages, in order, and the window jump;
//! - [`matrices`](self::matrices): matrix-free mass, stiffness and damping products and the
//!   energies, for analysis and tests.

mod matrices;
mod step;

use super::error::TrackError;
use super::modes::{Harmonics, PointShapes, scatter, series_sum, series_sums};
use super::newmark;
use super::params::{TIME_STEP_RANGE_S, TrackParams};
use super::projection::Projection;
use super::state::{Field, ModalVector, RailContactPoint, RailLoad, RailPoint, TrackState};
use super::support::SupportEquivalent;
use super::timoshenko::{BendingMode, Plane, TorsionMode};
use crate::numerics::newmark::{BETA, GAMMA};
use crate::{ParamError, Side};

const LAT: usize = Field::Lateral.index();
const VERT: usize = Field::Vertical.index();
const PITCH: usize = Field::Pitch.index();
const YAW: usize = Field::Yaw.index();
const TORS: usize = Field::Torsion.index();

/// The bending modes of one plane with their Newmark effective inverses (precomputed at
/// construction), each quantity an array over the modes: the step's per-mode solve then
/// runs in SIMD lanes (fields of [`BendingMode`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct BendingSolve<const MODES: usize> {
    mass_kg: [f64; MODES],
    inertia_kg_m2: [f64; MODES],
    stiffness_dd_n_per_m: [f64; MODES],
    stiffness_dr_n_per_rad: [f64; MODES],
    stiffness_rr_n_m_per_rad: [f64; MODES],
    /// (M + (γhα + βh²)K)⁻¹ as [s11, s12, s22].
    inverse: [[f64; MODES]; 3],
}

impl<const MODES: usize> BendingSolve<MODES> {
    const ZERO: Self = Self {
        mass_kg: [0.0; MODES],
        inertia_kg_m2: [0.0; MODES],
        stiffness_dd_n_per_m: [0.0; MODES],
        stiffness_dr_n_per_rad: [0.0; MODES],
        stiffness_rr_n_m_per_rad: [0.0; MODES],
        inverse: [[0.0; MODES]; 3],
    };

    /// Stores mode index `n` (0-based).
    fn set(&mut self, n: usize, block: &BendingMode, inverse: [f64; 3]) {
        self.mass_kg[n] = block.mass_kg;
        self.inertia_kg_m2[n] = block.inertia_kg_m2;
        self.stiffness_dd_n_per_m[n] = block.stiffness_dd_n_per_m;
        self.stiffness_dr_n_per_rad[n] = block.stiffness_dr_n_per_rad;
        self.stiffness_rr_n_m_per_rad[n] = block.stiffness_rr_n_m_per_rad;
        for (s, x) in self.inverse.iter_mut().zip(inverse) {
            s[n] = x;
        }
    }

    /// The block of mode index `n` (0-based, < `MODES`).
    fn block(&self, n: usize) -> BendingMode {
        BendingMode {
            mass_kg: self.mass_kg[n],
            inertia_kg_m2: self.inertia_kg_m2[n],
            stiffness_dd_n_per_m: self.stiffness_dd_n_per_m[n],
            stiffness_dr_n_per_rad: self.stiffness_dr_n_per_rad[n],
            stiffness_rr_n_m_per_rad: self.stiffness_rr_n_m_per_rad[n],
        }
    }
}

/// The torsion modes with their Newmark effective inverses, as [`BendingSolve`].
#[derive(Debug, Clone, Copy, PartialEq)]
struct TorsionSolve<const MODES: usize> {
    inertia_kg_m2: [f64; MODES],
    stiffness_n_m_per_rad: [f64; MODES],
    /// 1/(I + (γhα + βh²)K), 1/(kg m²).
    inverse: [f64; MODES],
}

/// Energies of the track's current state, J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrackEnergy {
    /// ½ q̇ᵀ M q̇, J.
    pub kinetic_j: f64,
    /// ½ qᵀ (K_beam + K_support) q, J.
    pub strain_j: f64,
    /// The modified Newmark scheme's invariant E* = ½ q̇ᵀ M* q̇ + ½ qᵀ K q with
    /// M* = M − h²/4 K_s − h/2 C_s, J: conserved exactly without damping and non-increasing
    /// with it, when no load acts ([`super::newmark`]).
    pub newmark_j: f64,
}

/// Two Timoshenko rails with torsion on discrete one-layer supports, as `MODES` Fourier
/// modes per field over a moving window of `SUPPORTS + 1` sleeper bays.
///
/// 10·`MODES` degrees of freedom (2 rails × 5 fields × `MODES`). Sleepers sit at
/// xⱼ = j·s, j = 1 … `SUPPORTS`, in window coordinates; the window ends, at j = 0 and
/// `SUPPORTS + 1`, are the simple supports of the Fourier series.
///
/// # Size
///
/// Everything is inline: the `SUPPORTS × MODES` sleeper mode shapes, four modal vectors
/// (state and load), the per-mode blocks and point flexibilities and the factored
/// projection, 8·(SUPPORTS + 65)·MODES bytes: 96 KiB for [`super::DefaultTrack`] (128 modes,
/// 32 bays), 160 KiB for 256 modes on 16 bays, 640 KiB for 256 modes on 256 bays. Place
/// large ones in a `static` or a `Box`.
///
/// # Invariants
///
/// Built only by [`ModalTrack::new`], which validated the parameters; nothing on the step
/// path can fail except a contact position outside the window, which is reported.
///
/// # Example
///
/// ```
/// use railslip_core::Side;
/// use railslip_core::track::{ModalTrack, PointLoad, RailLoad, TrackParams};
/// // 32 modes per field over 16 bays (10.96 m), default AS 60 track.
/// let mut track = ModalTrack::<32, 15>::new(TrackParams::default(), 1e-4)?; // h = 0.1 ms
/// let x = 5.0; // m, ground position (the window starts at 0)
/// let wheel = [PointLoad { rail: Side::Left, x_m: x, load: RailLoad::vertical(100e3) }];
/// for _ in 0..2000 {
///     track.step(&wheel)?;
/// }
/// let w = track.rail_point(Side::Left, x)?.vertical_m;
/// assert!(w > 0.5e-3 && w < 1.5e-3, "{w}"); // about 1 mm under 100 kN, downwards
/// # Ok::<(), railslip_core::track::TrackError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ModalTrack<const MODES: usize, const SUPPORTS: usize> {
    params: TrackParams,
    /// The time step h, s.
    time_step_s: f64,
    support: SupportEquivalent,
    window_m: f64,
    jump_m: f64,
    aliases: usize,
    explicit_ratio: f64,
    vertical: BendingSolve<MODES>,
    lateral: BendingSolve<MODES>,
    torsion: TorsionSolve<MODES>,
    /// Φ: `shapes[j][n − 1]` = sin(nπ(j + 1)/bays), the sine modes at sleeper j.
    shapes: [[f64; MODES]; SUPPORTS],
    /// Per mode, the Newmark inverses that make up [`Self::point_flexibility_per_kg`]:
    /// `[s₁₁(lateral) + e_head²·s_t, s₁₁(vertical)]`, 1/kg.
    flexibility_per_kg: [[f64; MODES]; 2],
    projection: Projection<MODES>,
    state: TrackState<MODES>,
    /// Generalised forces accumulated for the current step (N, N m).
    load: ModalVector<MODES>,
    /// Whether `predict` has run and `solve` has not yet.
    predicted: bool,
}

impl<const MODES: usize, const SUPPORTS: usize> ModalTrack<MODES, SUPPORTS> {
    /// Sleeper bays in the window, `SUPPORTS + 1`.
    pub const BAYS: usize = SUPPORTS + 1;

    /// Validates `params` and the time step h = `time_step_s` (s) against the sizes and
    /// builds the track at rest, to be stepped by h. In a simulation h is the simulation's
    /// step (`SimParams::step_s`).
    ///
    /// Precomputes the per-mode blocks and their Newmark inverses, the mode shapes at the
    /// sleepers and the jump projections. O(MODES² + SUPPORTS·MODES) time.
    ///
    /// # Errors
    ///
    /// - [`TrackError::Param`] for any out-of-range parameter (non-positive stiffness,
    ///   spacing, density, section constant, …), or a step outside [`TIME_STEP_RANGE_S`]
    ///   (named `track.time_step_s`);
    /// - [`TrackError::TooFewBays`] if `SUPPORTS` = 0;
    /// - [`TrackError::TooFewModes`] if `MODES` < bays (a bay would not be resolved);
    /// - [`TrackError::JumpBays`], [`TrackError::LeadMargin`] for a jump rule that would
    ///   leave the leading contact outside the window;
    /// - [`TrackError::StepTooLarge`] if the explicit support terms would be unstable
    ///   (ratio ρ_e ≥ 1, [`super::newmark`]).
    pub fn new(params: TrackParams, time_step_s: f64) -> Result<Self, TrackError> {
        params.validate()?;
        ParamError::check("track.time_step_s", time_step_s, TIME_STEP_RANGE_S)?;
        let bays = Self::BAYS;
        if SUPPORTS == 0 {
            return Err(TrackError::TooFewBays { bays });
        }
        if MODES < bays {
            return Err(TrackError::TooFewModes { modes: MODES, bays });
        }
        let win = params.window;
        if win.jump_bays == 0 || win.jump_bays >= bays {
            return Err(TrackError::JumpBays {
                jump_bays: win.jump_bays,
                bays,
            });
        }
        let s = params.sleeper_spacing_m;
        let window_m = bays as f64 * s;
        let jump_m = win.jump_bays as f64 * s;
        let max_m = window_m - jump_m;
        if win.lead_margin_m >= max_m {
            return Err(TrackError::LeadMargin {
                lead_margin_m: win.lead_margin_m,
                max_m,
            });
        }
        let support = params.support.equivalent();
        let rail = params.rail;
        let h = time_step_s;
        let alpha = rail.stiffness_damping_s;
        let aliases = newmark::alias_count(MODES, bays);
        let explicit_ratio = newmark::support_ratio(&params, h, MODES, bays);
        if explicit_ratio.is_nan() || explicit_ratio >= 1.0 {
            return Err(TrackError::StepTooLarge {
                time_step_s: h,
                ratio: explicit_ratio,
            });
        }

        let mut track = Self {
            params,
            time_step_s: h,
            support,
            window_m,
            jump_m,
            aliases,
            explicit_ratio,
            vertical: BendingSolve::ZERO,
            lateral: BendingSolve::ZERO,
            torsion: TorsionSolve {
                inertia_kg_m2: [0.0; MODES],
                stiffness_n_m_per_rad: [0.0; MODES],
                inverse: [0.0; MODES],
            },
            shapes: [[0.0; MODES]; SUPPORTS],
            flexibility_per_kg: [[0.0; MODES]; 2],
            projection: Projection::new(jump_m, window_m),
            state: TrackState::at_rest(win.start_m),
            load: ModalVector::ZERO,
            predicted: false,
        };
        for n in 1..=MODES {
            for (plane, solve) in [
                (Plane::Vertical, &mut track.vertical),
                (Plane::Lateral, &mut track.lateral),
            ] {
                let block = BendingMode::new(&rail, plane, n, window_m);
                let inverse = newmark::effective_inverse(
                    [block.mass_kg, block.inertia_kg_m2],
                    [
                        block.stiffness_dd_n_per_m,
                        block.stiffness_dr_n_per_rad,
                        block.stiffness_rr_n_m_per_rad,
                    ],
                    h,
                    alpha,
                );
                solve.set(n - 1, &block, inverse);
            }
            let block = TorsionMode::new(&rail, n, window_m);
            let t = &mut track.torsion;
            t.inertia_kg_m2[n - 1] = block.inertia_kg_m2;
            t.stiffness_n_m_per_rad[n - 1] = block.stiffness_n_m_per_rad;
            t.inverse[n - 1] = 1.0
                / (block.inertia_kg_m2
                    + (GAMMA * h * alpha + BETA * h * h) * block.stiffness_n_m_per_rad);
        }
        let e = track.params.rail.head_offset_m;
        for n in 0..MODES {
            track.flexibility_per_kg[0][n] =
                track.lateral.inverse[0][n] + e * e * track.torsion.inverse[n];
            track.flexibility_per_kg[1][n] = track.vertical.inverse[0][n];
        }
        for (j, row) in track.shapes.iter_mut().enumerate() {
            // SOURCE: θ = π·xⱼ/L = π(j + 1)/bays exactly, whatever the spacing.
            let theta = core::f64::consts::PI * (j + 1) as f64 / bays as f64;
            for (slot, (sin, _)) in row.iter_mut().zip(Harmonics::of_angle(theta)) {
                *slot = sin;
            }
        }
        Ok(track)
    }

    // ----- configuration -------------------------------------------------------------

    /// The parameters the track was built with.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// The time step h the track was built for, s.
    pub fn time_step_s(&self) -> f64 {
        self.time_step_s
    }

    /// The one-layer equivalent support per rail seat.
    pub fn support_equivalent(&self) -> &SupportEquivalent {
        &self.support
    }

    /// Window length L_w = bays·s, m.
    pub fn window_length_m(&self) -> f64 {
        self.window_m
    }

    /// Jump length, `jump_bays`·s, m.
    pub fn jump_length_m(&self) -> f64 {
        self.jump_m
    }

    /// The explicit-support stability ratio ρ_e (< 1; [`super::newmark`]), dimensionless.
    pub fn explicit_ratio(&self) -> f64 {
        self.explicit_ratio
    }

    /// c_max, the modes per sleeper pattern ([`newmark::alias_count`]).
    pub fn alias_count(&self) -> usize {
        self.aliases
    }

    /// The modal block of bending mode `mode_index` + 1 (0-based index) in `plane`.
    pub fn bending_mode(&self, plane: Plane, mode_index: usize) -> Option<BendingMode> {
        let blocks = match plane {
            Plane::Vertical => &self.vertical,
            Plane::Lateral => &self.lateral,
        };
        (mode_index < MODES).then(|| blocks.block(mode_index))
    }

    /// The modal block of torsion mode `mode_index` + 1 (0-based index).
    pub fn torsion_mode(&self, mode_index: usize) -> Option<TorsionMode> {
        let t = &self.torsion;
        (mode_index < MODES).then(|| TorsionMode {
            inertia_kg_m2: t.inertia_kg_m2[mode_index],
            stiffness_n_m_per_rad: t.stiffness_n_m_per_rad[mode_index],
        })
    }

    /// Φ, the sine mode shapes at the sleepers: `[j][n − 1]` = sin(nπxⱼ/L) for sleeper
    /// j = 0 … SUPPORTS − 1 at window coordinate (j + 1)·s. Dimensionless.
    pub fn sleeper_shapes(&self) -> &[[f64; MODES]; SUPPORTS] {
        &self.shapes
    }

    /// Window coordinate of sleeper `j` (0-based), (j + 1)·s, m.
    pub fn sleeper_window_position_m(&self, j: usize) -> Option<f64> {
        (j < SUPPORTS).then(|| (j + 1) as f64 * self.params.sleeper_spacing_m)
    }

    /// The jump projection.
    pub fn projection(&self) -> &Projection<MODES> {
        &self.projection
    }

    // ----- state ---------------------------------------------------------------------

    /// The modal state and the window position.
    pub fn state(&self) -> &TrackState<MODES> {
        &self.state
    }

    /// The modal state, to set initial conditions. Call [`Self::settle_acceleration`]
    /// after changing displacements or velocities so the Newmark predictor starts from
    /// the matching acceleration.
    pub fn state_mut(&mut self) -> &mut TrackState<MODES> {
        &mut self.state
    }

    /// Back to rest at the initial window position; clears any accumulated load.
    pub fn reset(&mut self) {
        self.state = TrackState::at_rest(self.params.window.start_m);
        self.load = ModalVector::ZERO;
        self.predicted = false;
    }

    /// Ground position of the window's rear end x₀, m.
    pub fn window_start_m(&self) -> f64 {
        self.state.window_start_m
    }

    /// The window coordinate ξ = x − x₀ of ground position `x_m`.
    ///
    /// # Errors
    ///
    /// [`TrackError::OutsideWindow`] unless 0 ≤ ξ ≤ L (NaN included).
    pub fn window_coordinate_m(&self, x_m: f64) -> Result<f64, TrackError> {
        let xi = x_m - self.state.window_start_m;
        if (0.0..=self.window_m).contains(&xi) {
            Ok(xi)
        } else {
            Err(TrackError::OutsideWindow {
                x_m,
                start_m: self.state.window_start_m,
                end_m: self.state.window_start_m + self.window_m,
            })
        }
    }

    /// The generalised forces accumulated so far for this step (N, N m).
    pub fn load(&self) -> &ModalVector<MODES> {
        &self.load
    }

    // ----- the vehicle's interface -----------------------------------------------------

    /// The mode shapes at ground position `x_m`: one `libm::sincos`, O(MODES). A contact
    /// evaluates them once per step and passes them to [`Self::rail_point_at`] and
    /// [`Self::add_load_at`].
    ///
    /// # Errors
    ///
    /// [`TrackError::OutsideWindow`].
    // NOTE: inlined so the caller's `?` does not copy the shapes out of a `Result`.
    #[inline]
    pub fn point_shapes(&self, x_m: f64) -> Result<PointShapes<MODES>, TrackError> {
        let xi = self.window_coordinate_m(x_m)?;
        Ok(PointShapes::at(xi, self.window_m))
    }

    /// The rail's motion at ground position `x_m` on `rail`: all five fields, their rates,
    /// and the head's lateral motion v + e_head·θx. Between [`Self::predict`] and
    /// [`Self::solve`] this is the **predicted** state, which is what the contact forces of
    /// the modified Newmark scheme must use. O(MODES), one `libm::sincos`.
    ///
    /// # Errors
    ///
    /// [`TrackError::OutsideWindow`].
    pub fn rail_point(&self, rail: Side, x_m: f64) -> Result<RailPoint, TrackError> {
        Ok(self.rail_point_at(rail, &self.point_shapes(x_m)?))
    }

    /// How the step's implicit solve answers a unit force at a point: the rail head's
    /// lateral and the rail's vertical acceleration per newton of lateral (at the head) and
    /// vertical force there, `[lateral, vertical]` in 1/kg:
    ///
    /// `f_lat = Σₙ φₙ²·(s₁₁,ₙ + e_head²·s_t,ₙ)`, `f_vert = Σₙ φₙ²·s₁₁,ₙ(vertical)`,
    ///
    /// with s the per-mode Newmark inverses (M + (γhα + βh²)K)⁻¹ and φ the sine modes at
    /// the point. A coupled step uses it to treat a contact's velocity-proportional forces
    /// on the rail implicitly: the rail's effective mass at a point is small (tens of kg for
    /// the head's lateral motion with torsion), too small for explicit creep damping at a
    /// practical step. O(MODES).
    pub fn point_flexibility_per_kg(&self, shapes: &PointShapes<MODES>) -> [f64; 2] {
        let mut phi2 = [0.0; MODES];
        for (p, s) in phi2.iter_mut().zip(shapes.sin.iter()) {
            *p = s * s;
        }
        let [lateral, vertical] = &self.flexibility_per_kg;
        series_sums([lateral, vertical], &phi2)
    }

    /// [`Self::rail_point`] with the shapes already evaluated (no `sincos`). The shapes must
    /// come from [`Self::point_shapes`] of this track since the last window jump.
    pub fn rail_point_at(&self, rail: Side, shapes: &PointShapes<MODES>) -> RailPoint {
        let q = &self.state.displacement.values[rail.index()];
        let v = &self.state.velocity.values[rail.index()];
        // NOTE: one pass over each series' shapes for all its fields (modes.rs): v, w and θx
        // are sine series, θy and θz cosine ones (`Field::series`).
        let [lat, vert, tors, lat_r, vert_r, tors_r] = series_sums(
            [&q[LAT], &q[VERT], &q[TORS], &v[LAT], &v[VERT], &v[TORS]],
            &shapes.sin,
        );
        let [pitch, yaw, pitch_r, yaw_r] =
            series_sums([&q[PITCH], &q[YAW], &v[PITCH], &v[YAW]], &shapes.cos);
        let e = self.params.rail.head_offset_m;
        RailPoint {
            lateral_m: lat,
            vertical_m: vert,
            pitch_rad: pitch,
            yaw_rad: yaw,
            torsion_rad: tors,
            head_lateral_m: lat + e * tors,
            lateral_mps: lat_r,
            vertical_mps: vert_r,
            pitch_rad_s: pitch_r,
            yaw_rad_s: yaw_r,
            torsion_rad_s: tors_r,
            head_lateral_mps: lat_r + e * tors_r,
        }
    }

    /// The fields of [`Self::rail_point_at`] that a wheel contact reads, bit for bit the
    /// same values, from seven series sums instead of ten (the step's contacts use it).
    pub fn rail_contact_at(&self, rail: Side, shapes: &PointShapes<MODES>) -> RailContactPoint {
        let q = &self.state.displacement.values[rail.index()];
        let v = &self.state.velocity.values[rail.index()];
        let [lat, vert, tors, lat_r, vert_r, tors_r] = series_sums(
            [&q[LAT], &q[VERT], &q[TORS], &v[LAT], &v[VERT], &v[TORS]],
            &shapes.sin,
        );
        let e = self.params.rail.head_offset_m;
        RailContactPoint {
            head_lateral_m: lat + e * tors,
            head_lateral_mps: lat_r + e * tors_r,
            vertical_m: vert,
            vertical_mps: vert_r,
            torsion_rad: tors,
            torsion_rad_s: tors_r,
            yaw_rad_s: series_sum(&v[YAW], &shapes.cos),
        }
    }

    /// Adds a wheel–rail force at ground position `x_m` on `rail` to this step's
    /// generalised forces: Qₙ += F·φₙ(ξ) per field, the lateral force also twisting the rail
    /// by F_y·e_head. O(MODES), one `libm::sincos`. Any number of contacts may be added.
    ///
    /// # Errors
    ///
    /// [`TrackError::OutsideWindow`]; nothing is added then.
    pub fn add_load(&mut self, rail: Side, x_m: f64, load: &RailLoad) -> Result<(), TrackError> {
        let shapes = self.point_shapes(x_m)?;
        self.add_load_at(rail, &shapes, load);
        Ok(())
    }

    /// [`Self::add_load`] with the shapes already evaluated (no `sincos`).
    pub fn add_load_at(&mut self, rail: Side, shapes: &PointShapes<MODES>, load: &RailLoad) {
        let torsion = load.torsion_n_m + self.params.rail.head_offset_m * load.lateral_n;
        let f = &mut self.load.values[rail.index()];
        scatter(&mut f[LAT], &shapes.sin, load.lateral_n);
        scatter(&mut f[VERT], &shapes.sin, load.vertical_n);
        // NOTE: a wheel puts no bending moment on the rail; adding 0·φ would change nothing
        // (but the sign of a zero), so the two passes are skipped.
        if load.pitch_n_m != 0.0 {
            scatter(&mut f[PITCH], &shapes.cos, load.pitch_n_m);
        }
        if load.yaw_n_m != 0.0 {
            scatter(&mut f[YAW], &shapes.cos, load.yaw_n_m);
        }
        scatter(&mut f[TORS], &shapes.sin, torsion);
    }
}

#[cfg(test)]
mod tests;
