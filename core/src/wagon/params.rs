//! The wagon's parameter set: a 26.5 t-axle-load narrow-gauge coal wagon on two three-piece
//! bogies, loaded (106 t gross) and tare.
//!
//! # Sources
//!
//! No public table of the Queensland coal wagon (nor the paper's Appendix Table 1) exists
//! (docs/parameters.md §9). The defaults therefore combine docs/parameters.md §1.1 (the public
//! Barber-truck model), §1.2 (derived narrow-gauge values) and railslip's own calibration,
//! each field saying which. Element parameters are the elements' own defaults
//! ([`crate::wagon::elements`]), whose preloads are balanced for
//! [`StaticBasis::LOADED`]/[`StaticBasis::TARE`]: the masses here are those bases' masses,
//! so that the nominal position of the secondary suspension is an exact static equilibrium.
//!
//! # Geometry convention
//!
//! Heights are above the top of the rails, in each body's own track frame (z normal to the
//! canted track plane). Lateral positions are half-spacings, symmetric about the centre
//! line. Longitudinal positions are from the bogie centre (the bolster's station) or from
//! the car body's centre (its station).
//!
//! # Loaded total mass
//!
//! 98 000 (car body and payload) + 2 × 650 (bolsters) + 4 × 450 (side frames) + 4 × 1 200
//! (wheelsets) = 105 900 kg, 0.09 % below the 106 t (26.5 t × 4 axles) of docs/parameters.md §1.2;
//! the difference is §1.2's rounding of the car body mass.

use super::elements::static_load::{SIDE_BEARERS_PER_BOLSTER, StaticBasis, WEDGES_PER_SIDE};
use super::elements::{centre_bowl, primary, side_bearing, spring_nest, wedge};
use crate::{ParamError, ValidRange};
use core::f64::consts::PI;

/// Torsional frequency of the wheelset the default axle stiffness is set for (Hz). SOURCE:
/// the paper (wheelset torsional mode 75.6 Hz), docs/parameters.md §1.2 and §8.
pub const WHEELSET_TORSION_HZ: f64 = 75.6;

/// Young's modulus of axle steel (Pa) for the default bending stiffness. SOURCE:
/// docs/parameters.md §2.1 (rail steel 2.06–2.1e11 Pa; the low end, as the Hertz contact uses).
const AXLE_YOUNG_PA: f64 = 2.06e11;

/// Axle diameter (m) for the default bending stiffness. SOURCE: docs/parameters.md §1.2 (the
/// torsion cross-check: d ≈ 0.165 m).
const AXLE_DIAMETER_M: f64 = 0.165;

/// Damping ratio of the three axle modes (torsion, roll bending, yaw bending) in the
/// defaults, dimensionless. Calibrated: structural damping of a steel axle, 0.5–2 % \[L\];
/// 1 % keeps the free 75.6 Hz torsion from ringing for ever without masking the creep
/// damping the paper studies.
const AXLE_DAMPING_RATIO: f64 = 0.01;

/// Mass and inertias of one rigid body, with its centre of gravity's height.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BodyParams {
    /// Mass (kg), > 0.
    pub mass_kg: f64,
    /// Moment of inertia about the longitudinal axis through the CoG (kg m²), > 0.
    pub roll_inertia_kg_m2: f64,
    /// Moment of inertia about the lateral axis through the CoG (kg m²), > 0.
    pub pitch_inertia_kg_m2: f64,
    /// Moment of inertia about the vertical axis through the CoG (kg m²), > 0.
    pub yaw_inertia_kg_m2: f64,
    /// Height of the CoG above the top of the rails (m), > 0.
    pub cog_height_m: f64,
}

/// One wheelset: its masses, the two wheels' inertias, the flexible axle and the wheel and
/// contact geometry.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WheelsetParams {
    /// Mass of the whole wheelset (kg), > 0, on its three translations. Default 1 200 kg
    /// (docs/parameters.md §1.2, 1 100–1 400 kg narrow-gauge heavy-haul axle).
    pub mass_kg: f64,
    /// Roll inertia of the whole wheelset about its centre (kg m²), > 0. Each wheel's roll
    /// DOF carries half, so the rigid (mean) roll has the whole. Default 420 kg m²
    /// (docs/parameters.md §1.2, 400–450).
    pub roll_inertia_kg_m2: f64,
    /// Yaw inertia of the whole wheelset (kg m²), > 0; each wheel's yaw carries half.
    /// Default 420 kg m² (docs/parameters.md §1.2, roll = yaw ≈ 400–450).
    pub yaw_inertia_kg_m2: f64,
    /// Spin inertia of one wheel with its half of the axle `J_w` (kg m²), > 0. Default
    /// 45 kg m² (docs/parameters.md §1.2, ≈ 45 kg m² per wheel).
    pub wheel_spin_inertia_kg_m2: f64,
    /// Nominal rolling radius `r0` (m), > 0: also the axle's height above the rails.
    /// Default 0.425 m (docs/parameters.md §1.2, QR 18 bogie wheel Ø 2 ft 9½ in \[V\]).
    pub wheel_radius_m: f64,
    /// Half the lateral distance between the two nominal contact points `b0` (m), > 0.
    /// Default 0.5675 m (docs/parameters.md §1.2, 2b0 ≈ 1.135 m = 1 065 mm gauge + 70 mm head).
    pub contact_half_spacing_m: f64,
    /// Axle torsional stiffness `k_t` on the wheels' spin difference (N m/rad), > 0.
    /// Default (2π·75.6 Hz)²·J_w/2 = 5.077e6 N m/rad, which puts the torsional mode of the
    /// free wheelset at 75.6 Hz (docs/parameters.md §1.2, §8; the paper).
    pub axle_torsion_n_m_per_rad: f64,
    /// Axle torsional damping on the spin-difference rate (N m s/rad), ≥ 0. Default
    /// ζ·√(2 k_t J_w) = 213.8 N m s/rad for ζ = 1 % (calibrated: steel axle structural
    /// damping 0.5–2 % \[L\]).
    pub axle_torsion_n_m_s_per_rad: f64,
    /// Axle bending stiffness on the wheels' roll difference (N m/rad), > 0. Default
    /// 2·E·I/b0 = 2.642e7 N m/rad (calibrated: an axle of Ø 0.165 m (docs/parameters.md §1.2),
    /// E = 2.06e11 Pa (§2.1)). A wheel's roll DOF turns it about the wheelset centre, so
    /// a roll difference both tilts the wheel and moves its contact by b0·φ relative to the
    /// axle centre: each half axle is a cantilever of length b0 whose tip has deflection
    /// b0·θ and slope θ, which takes a generalised moment 4EI/b0·θ; over Δφ = 2θ on two
    /// halves that is k = 2EI/b0. (The earlier EI/(2b0) counted the tilt alone; it let
    /// flange forces bend the wheels by 6 mrad and drove a 28 Hz wheel-bounce limit cycle
    /// on the 240 m curve.)
    pub axle_roll_bending_n_m_per_rad: f64,
    /// Damping on the roll-difference rate (N m s/rad), ≥ 0. Default ζ·√(2k·I_roll/2) =
    /// 1053 N m s/rad for ζ = 1 % (calibrated, as the torsion).
    pub axle_roll_bending_n_m_s_per_rad: f64,
    /// Axle bending stiffness on the wheels' yaw difference (N m/rad), > 0. Default
    /// 2.642e7 N m/rad (calibrated: the round axle bends alike in both planes).
    pub axle_yaw_bending_n_m_per_rad: f64,
    /// Damping on the yaw-difference rate (N m s/rad), ≥ 0. Default 1053 N m s/rad
    /// (calibrated, ζ = 1 %).
    pub axle_yaw_bending_n_m_s_per_rad: f64,
}

/// Where the bodies and elements sit (m). See the module docs for the frames.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct GeometryParams {
    /// Half the distance between the bogie centres `a` (m), > 0. Default 5.0 m
    /// (docs/parameters.md §1.2, bogie centre distance 10.0 m \[L\], range 9–11.5 m).
    pub bogie_half_distance_m: f64,
    /// Half the bogie wheelbase `l` (m), > 0. Default 0.838 m (docs/parameters.md §1.2, QR 18
    /// bogie wheelbase 1.676 m = 5 ft 6 in \[V\]).
    pub half_wheelbase_m: f64,
    /// Half the lateral distance between the journal centres (bearing adapters), which is
    /// also the side frames' lateral position (m), > 0. Default 0.825 m (docs/parameters.md §1.2,
    /// journal-centre spacing ≈ 1.65 m for 1 067 mm gauge).
    pub journal_half_spacing_m: f64,
    /// Half the lateral distance between the two spring nests of a bogie (m), > 0. Default
    /// 0.825 m (docs/parameters.md §1.2, side-frame (spring nest) lateral spacing ≈ 1.65 m).
    pub nest_half_spacing_m: f64,
    /// Height of the spring nests' reference point, the middle of the coils (m), > 0.
    /// Default 0.40 m (calibrated: spring seat ≈ 0.28 m and bolster underside ≈ 0.52 m,
    /// a standard-gauge Barber bogie's heights scaled by the wheel ratio 0.425/0.457; no
    /// narrow-gauge drawing is public).
    pub nest_height_m: f64,
    /// Longitudinal distance of each friction wedge's column contact from the bogie centre
    /// (m), > 0: the front wedge at +x, the rear at −x. Default 0.20 m (calibrated: half a
    /// ≈ 0.28 m bolster end plus the 0.12 m wedge depth of docs/parameters.md §1.1, halved).
    pub wedge_half_spacing_m: f64,
    /// Height of the wedges' column contact (m), > 0. Default 0.45 m (calibrated: the middle
    /// of a 0.20 m wedge (docs/parameters.md §1.1) standing on the spring seat's top, beside the
    /// nest's upper half).
    pub wedge_height_m: f64,
    /// Height of the centre-bowl plane, where the car body's centre plate bears on the
    /// bolster and where the side bearers act (m), > 0. Default 0.62 m (calibrated: a
    /// standard-gauge centre-plate height of ≈ 0.66 m over 0.457 m wheels, scaled by the
    /// wheel ratio).
    pub centre_bowl_height_m: f64,
}

/// The whole wagon: bodies, geometry, connection elements and flexible axles.
///
/// # Invariants
///
/// None by construction; [`validate`](Self::validate) checks every field and every element,
/// and the assembly assumes it has passed. The nominal position (all DOFs zero) is an exact
/// equilibrium of the secondary suspension and the bowls only when the element preloads
/// match the masses ([`with_balanced_preloads`](Self::with_balanced_preloads)); the primary
/// adapters carry their load by deflecting, which
/// [`static_equilibrium`](crate::wagon::statics::static_equilibrium) finds.
///
/// # Example
///
/// ```
/// use railslip_core::wagon::WagonParams;
/// let p = WagonParams::loaded();
/// p.validate()?;
/// assert!((p.total_mass_kg() / 106_000.0 - 1.0).abs() < 0.005);
/// # Ok::<(), railslip_core::ParamError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WagonParams {
    /// Gravitational acceleration (m/s²), > 0, acting down. Default 9.81 m/s²: the
    /// elements' [`StaticBasis`] value and [`crate::alignment::GRAVITY_MPS2`], so the
    /// preloads balance exactly.
    pub gravity_mps2: f64,
    /// The car body with its payload. Loaded: 98 000 kg (docs/parameters.md §1.2 \[D\]); roll,
    /// pitch, yaw 1.4e5, 1.9e6, 1.8e6 kg m² (§1.2, uniform 15 × 2.8 × 3.2 m box \[D\]); CoG
    /// 1.9 m (§1.2, 1.8–2.0 m loaded \[L\]: the middle). Tare: 13 000 kg ([`StaticBasis::TARE`],
    /// calibrated there); inertias the loaded ones × 13/98 (calibrated: the same radii of
    /// gyration, the empty shell being the loaded box's outline); CoG 1.4 m (calibrated:
    /// underframe ≈ 1.0 m and walls to 3.2 m, mostly low steel).
    pub car_body: BodyParams,
    /// One bolster (both alike). 650 kg (docs/parameters.md §1.2 \[D\]); roll 270, pitch 13,
    /// yaw 270 kg m² (§1.2 \[D\], the Barber values scaled); CoG 0.55 m (calibrated: between
    /// the nest tops ≈ 0.52 m and the bowl plane 0.62 m).
    pub bolster: BodyParams,
    /// One side frame (all four alike). 450 kg (docs/parameters.md §1.2); roll 65, pitch 240,
    /// yaw 230 kg m² (§1.2 \[D\]); CoG 0.45 m (calibrated: just above the journals at r0,
    /// the spring seat below balancing the top chord above).
    pub sideframe: BodyParams,
    /// The wheelsets and their flexible axles (all four alike).
    pub wheelset: WheelsetParams,
    /// Where the bodies and elements sit.
    pub geometry: GeometryParams,
    /// One bearing adapter (eight alike). Default: [`primary::Params::default`]
    /// (docs/parameters.md §1.1 Barber wheelbox).
    pub primary: primary::Params,
    /// One spring nest (four alike). Default: [`spring_nest::Params::loaded`] /
    /// [`tare`](spring_nest::Params::tare) (docs/parameters.md §1.2).
    pub spring_nest: spring_nest::Params,
    /// One friction wedge (eight alike, two per nest). Default: [`wedge::Params::loaded`] /
    /// [`tare`](wedge::Params::tare) (docs/parameters.md §1.1, §1.2), whose μ is
    /// [`CALIBRATED_WEDGE_MU`](wedge::CALIBRATED_WEDGE_MU).
    pub wedge: wedge::Params,
    /// One centre bowl (two alike). Default: [`centre_bowl::Params::loaded`] /
    /// [`tare`](centre_bowl::Params::tare) (docs/parameters.md §1.2), whose μ is
    /// [`CALIBRATED_CENTRE_BOWL_MU`](centre_bowl::CALIBRATED_CENTRE_BOWL_MU).
    pub centre_bowl: centre_bowl::Params,
    /// One bolster's pair of side bearers (two pairs alike). Default:
    /// [`side_bearing::Params::default`] (docs/parameters.md §1.2), loaded and tare.
    pub side_bearing: side_bearing::Params,
}

impl Default for WagonParams {
    /// The loaded wagon, [`WagonParams::loaded`].
    fn default() -> Self {
        Self::loaded()
    }
}

impl WheelsetParams {
    /// The default wheelset of the field docs.
    pub fn default_narrow_gauge() -> Self {
        let j_w = 45.0;
        let omega = 2.0 * PI * WHEELSET_TORSION_HZ;
        let k_t = omega * omega * j_w / 2.0;
        let b0 = 0.5675;
        let i_axle = PI * libm::pow(AXLE_DIAMETER_M, 4.0) / 64.0;
        let k_bend = 2.0 * AXLE_YOUNG_PA * i_axle / b0;
        let i_roll = 420.0;
        let i_yaw = 420.0;
        Self {
            mass_kg: 1_200.0,
            roll_inertia_kg_m2: i_roll,
            yaw_inertia_kg_m2: i_yaw,
            wheel_spin_inertia_kg_m2: j_w,
            wheel_radius_m: 0.425,
            contact_half_spacing_m: b0,
            axle_torsion_n_m_per_rad: k_t,
            axle_torsion_n_m_s_per_rad: axle_damping(k_t, j_w),
            axle_roll_bending_n_m_per_rad: k_bend,
            axle_roll_bending_n_m_s_per_rad: axle_damping(k_bend, 0.5 * i_roll),
            axle_yaw_bending_n_m_per_rad: k_bend,
            axle_yaw_bending_n_m_s_per_rad: axle_damping(k_bend, 0.5 * i_yaw),
        }
    }
}

/// The damping (N m s/rad) that gives [`AXLE_DAMPING_RATIO`] to the difference mode of two
/// equal inertias `j` (kg m²) joined by `k` (N m/rad): `J Δ̈ + 2c Δ̇ + 2k Δ = 0`, so
/// `ω² = 2k/J` and `c = ζ·√(2kJ)`.
fn axle_damping(k: f64, j: f64) -> f64 {
    AXLE_DAMPING_RATIO * libm::sqrt(2.0 * k * j)
}

impl GeometryParams {
    /// The default geometry of the field docs.
    pub const DEFAULT: Self = Self {
        bogie_half_distance_m: 5.0,
        half_wheelbase_m: 0.838,
        journal_half_spacing_m: 0.825,
        nest_half_spacing_m: 0.825,
        nest_height_m: 0.40,
        wedge_half_spacing_m: 0.20,
        wedge_height_m: 0.45,
        centre_bowl_height_m: 0.62,
    };
}

impl WagonParams {
    /// The loaded wagon, 105.9 t (see the field docs for every value's source).
    pub fn loaded() -> Self {
        Self::for_basis(&StaticBasis::LOADED)
    }

    /// The empty wagon, 20.9 t (see the field docs).
    pub fn tare() -> Self {
        let mut p = Self::for_basis(&StaticBasis::TARE);
        let scale = StaticBasis::TARE.car_body_mass_kg / StaticBasis::LOADED.car_body_mass_kg;
        p.car_body.roll_inertia_kg_m2 *= scale;
        p.car_body.pitch_inertia_kg_m2 *= scale;
        p.car_body.yaw_inertia_kg_m2 *= scale;
        p.car_body.cog_height_m = 1.4;
        p
    }

    /// The default wagon with the masses of `basis` and the element preloads balanced for
    /// them; the car body's inertias and CoG height are the loaded ones ([`tare`](Self::tare)
    /// scales them).
    fn for_basis(basis: &StaticBasis) -> Self {
        Self {
            gravity_mps2: basis.gravity_mps2,
            car_body: BodyParams {
                mass_kg: basis.car_body_mass_kg,
                roll_inertia_kg_m2: 1.4e5,
                pitch_inertia_kg_m2: 1.9e6,
                yaw_inertia_kg_m2: 1.8e6,
                cog_height_m: 1.9,
            },
            bolster: BodyParams {
                mass_kg: basis.bolster_mass_kg,
                roll_inertia_kg_m2: 270.0,
                pitch_inertia_kg_m2: 13.0,
                yaw_inertia_kg_m2: 270.0,
                cog_height_m: 0.55,
            },
            sideframe: BodyParams {
                mass_kg: 450.0,
                roll_inertia_kg_m2: 65.0,
                pitch_inertia_kg_m2: 240.0,
                yaw_inertia_kg_m2: 230.0,
                cog_height_m: 0.45,
            },
            wheelset: WheelsetParams::default_narrow_gauge(),
            geometry: GeometryParams::DEFAULT,
            primary: primary::Params::default(),
            spring_nest: spring_nest::Params::for_basis(basis),
            wedge: wedge::Params::for_basis(basis),
            centre_bowl: centre_bowl::Params::for_basis(
                basis,
                side_bearing::Params::default().preload_n,
            ),
            side_bearing: side_bearing::Params::default(),
        }
    }

    /// The masses and gravity the element preloads are balanced for, taken from this set.
    pub fn static_basis(&self) -> StaticBasis {
        StaticBasis {
            car_body_mass_kg: self.car_body.mass_kg,
            bolster_mass_kg: self.bolster.mass_kg,
            gravity_mps2: self.gravity_mps2,
        }
    }

    /// This set with the nest, wedge-spring and centre-bowl preloads recomputed for its own
    /// masses and stiffnesses (the load paths of [`StaticBasis`]), so that the nominal
    /// position of the secondary suspension and the bowls is again an exact equilibrium
    /// after a mass or stiffness has been changed. The side bearers' preload is an installed
    /// height and is kept.
    pub fn with_balanced_preloads(mut self) -> Self {
        let basis = self.static_basis();
        let k_nest = self.spring_nest.vertical_n_per_m;
        let k_wedge = self.wedge.spring_n_per_m;
        let deflection = basis.secondary_deflection_m(k_nest, k_wedge);
        self.spring_nest.preload_n = k_nest * deflection;
        self.wedge.spring_preload_n = k_wedge * deflection;
        self.centre_bowl.preload_n = 0.25 * basis.centre_bowl_load_n(self.side_bearing.preload_n);
        self
    }

    /// This set with every viscous term at zero (adapters, nests, centre bowls, flexible
    /// axles); the friction contacts are kept. With friction off too (`mu` 0 in the wedges,
    /// bowls and side bearers) the elements are conservative: the energy tests' wagon.
    pub fn undamped(mut self) -> Self {
        let pr = &mut self.primary;
        pr.longitudinal_n_s_per_m = 0.0;
        pr.lateral_n_s_per_m = 0.0;
        pr.vertical_n_s_per_m = 0.0;
        pr.roll_n_m_s_per_rad = 0.0;
        pr.yaw_n_m_s_per_rad = 0.0;
        self.spring_nest.damping_factor_s = 0.0;
        self.centre_bowl.vertical_n_s_per_m = 0.0;
        let w = &mut self.wheelset;
        w.axle_torsion_n_m_s_per_rad = 0.0;
        w.axle_roll_bending_n_m_s_per_rad = 0.0;
        w.axle_yaw_bending_n_m_s_per_rad = 0.0;
        self
    }

    /// Total mass of the wagon (kg): car body, 2 bolsters, 4 side frames, 4 wheelsets.
    pub fn total_mass_kg(&self) -> f64 {
        self.car_body.mass_kg
            + 2.0 * self.bolster.mass_kg
            + 4.0 * self.sideframe.mass_kg
            + 4.0 * self.wheelset.mass_kg
    }

    /// Total weight of the wagon (N), `total_mass_kg · g`.
    pub fn total_weight_n(&self) -> f64 {
        self.total_mass_kg() * self.gravity_mps2
    }

    /// The vertical load the secondary suspension of one bogie side carries at nominal
    /// (N): the sum of the nest and wedge-spring preloads. Equal to
    /// [`StaticBasis::side_load_n`] when the preloads are balanced.
    pub fn side_preload_n(&self) -> f64 {
        self.spring_nest.preload_n + WEDGES_PER_SIDE as f64 * self.wedge.spring_preload_n
    }

    /// The vertical load one bolster's bowl and side bearers carry at nominal (N). Equal
    /// to [`StaticBasis::bogie_load_n`] when the preloads are balanced.
    pub fn bowl_preload_n(&self) -> f64 {
        4.0 * self.centre_bowl.preload_n
            + SIDE_BEARERS_PER_BOLSTER as f64 * self.side_bearing.preload_n
    }

    /// Checks every field and every element.
    ///
    /// # Errors
    ///
    /// The first [`ParamError`], named `wagon.<group>.<field>` (e.g.
    /// `wagon.car_body.mass_kg`, `wagon.wheelset.axle_torsion_n_m_per_rad`,
    /// `wagon.geometry.half_wheelbase_m`) or by the element's own name (e.g.
    /// `wedge.angle_rad`), for a NaN, infinite, zero where a positive value is required, or
    /// negative value. Also `wagon.centre_bowl_height_m_above_nests` when the bowl plane is
    /// not above the nests and wedges, which would put the load path upside down.
    pub fn validate(&self) -> Result<(), ParamError> {
        let pos = ParamError::positive;
        let nn = |name, v| ParamError::check(name, v, ValidRange::NON_NEGATIVE);
        pos("wagon.gravity_mps2", self.gravity_mps2)?;

        let c = &self.car_body;
        pos("wagon.car_body.mass_kg", c.mass_kg)?;
        pos("wagon.car_body.roll_inertia_kg_m2", c.roll_inertia_kg_m2)?;
        pos("wagon.car_body.pitch_inertia_kg_m2", c.pitch_inertia_kg_m2)?;
        pos("wagon.car_body.yaw_inertia_kg_m2", c.yaw_inertia_kg_m2)?;
        pos("wagon.car_body.cog_height_m", c.cog_height_m)?;
        let b = &self.bolster;
        pos("wagon.bolster.mass_kg", b.mass_kg)?;
        pos("wagon.bolster.roll_inertia_kg_m2", b.roll_inertia_kg_m2)?;
        pos("wagon.bolster.pitch_inertia_kg_m2", b.pitch_inertia_kg_m2)?;
        pos("wagon.bolster.yaw_inertia_kg_m2", b.yaw_inertia_kg_m2)?;
        pos("wagon.bolster.cog_height_m", b.cog_height_m)?;
        let s = &self.sideframe;
        pos("wagon.sideframe.mass_kg", s.mass_kg)?;
        pos("wagon.sideframe.roll_inertia_kg_m2", s.roll_inertia_kg_m2)?;
        pos("wagon.sideframe.pitch_inertia_kg_m2", s.pitch_inertia_kg_m2)?;
        pos("wagon.sideframe.yaw_inertia_kg_m2", s.yaw_inertia_kg_m2)?;
        pos("wagon.sideframe.cog_height_m", s.cog_height_m)?;

        let w = &self.wheelset;
        pos("wagon.wheelset.mass_kg", w.mass_kg)?;
        pos("wagon.wheelset.roll_inertia_kg_m2", w.roll_inertia_kg_m2)?;
        pos("wagon.wheelset.yaw_inertia_kg_m2", w.yaw_inertia_kg_m2)?;
        pos(
            "wagon.wheelset.wheel_spin_inertia_kg_m2",
            w.wheel_spin_inertia_kg_m2,
        )?;
        pos("wagon.wheelset.wheel_radius_m", w.wheel_radius_m)?;
        pos(
            "wagon.wheelset.contact_half_spacing_m",
            w.contact_half_spacing_m,
        )?;
        pos(
            "wagon.wheelset.axle_torsion_n_m_per_rad",
            w.axle_torsion_n_m_per_rad,
        )?;
        nn(
            "wagon.wheelset.axle_torsion_n_m_s_per_rad",
            w.axle_torsion_n_m_s_per_rad,
        )?;
        pos(
            "wagon.wheelset.axle_roll_bending_n_m_per_rad",
            w.axle_roll_bending_n_m_per_rad,
        )?;
        nn(
            "wagon.wheelset.axle_roll_bending_n_m_s_per_rad",
            w.axle_roll_bending_n_m_s_per_rad,
        )?;
        pos(
            "wagon.wheelset.axle_yaw_bending_n_m_per_rad",
            w.axle_yaw_bending_n_m_per_rad,
        )?;
        nn(
            "wagon.wheelset.axle_yaw_bending_n_m_s_per_rad",
            w.axle_yaw_bending_n_m_s_per_rad,
        )?;

        let g = &self.geometry;
        pos(
            "wagon.geometry.bogie_half_distance_m",
            g.bogie_half_distance_m,
        )?;
        pos("wagon.geometry.half_wheelbase_m", g.half_wheelbase_m)?;
        pos(
            "wagon.geometry.journal_half_spacing_m",
            g.journal_half_spacing_m,
        )?;
        pos("wagon.geometry.nest_half_spacing_m", g.nest_half_spacing_m)?;
        pos("wagon.geometry.nest_height_m", g.nest_height_m)?;
        pos(
            "wagon.geometry.wedge_half_spacing_m",
            g.wedge_half_spacing_m,
        )?;
        pos("wagon.geometry.wedge_height_m", g.wedge_height_m)?;
        pos(
            "wagon.geometry.centre_bowl_height_m",
            g.centre_bowl_height_m,
        )?;
        // NOTE: the bogie wheelbase must fit inside the bogie centre distance, or the two
        // bogies' wheelsets would overlap and their stations cross.
        ParamError::check(
            "wagon.geometry.half_wheelbase_m",
            g.half_wheelbase_m,
            ValidRange::open(0.0, g.bogie_half_distance_m),
        )?;
        ParamError::check(
            "wagon.centre_bowl_height_m_above_nests",
            g.centre_bowl_height_m - libm::fmax(g.nest_height_m, g.wedge_height_m),
            ValidRange::POSITIVE,
        )?;

        self.primary.validate()?;
        self.spring_nest.validate()?;
        self.wedge.validate()?;
        self.centre_bowl.validate()?;
        self.side_bearing.validate()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        libm::fabs(a - b) / libm::fabs(b)
    }

    #[test]
    fn loaded_mass_is_106_t_within_half_a_percent() {
        let p = WagonParams::loaded();
        assert!(
            rel(p.total_mass_kg(), 106_000.0) < 0.005,
            "{}",
            p.total_mass_kg()
        );
        assert_eq!(p.total_mass_kg(), 105_900.0);
        assert_eq!(WagonParams::tare().total_mass_kg(), 20_900.0);
        assert_eq!(WagonParams::default(), WagonParams::loaded());
    }

    #[test]
    fn defaults_validate() {
        assert_eq!(WagonParams::loaded().validate(), Ok(()));
        assert_eq!(WagonParams::tare().validate(), Ok(()));
    }

    #[test]
    fn masses_match_the_elements_static_basis() {
        assert_eq!(WagonParams::loaded().static_basis(), StaticBasis::LOADED);
        assert_eq!(WagonParams::tare().static_basis(), StaticBasis::TARE);
        // The element sets are the elements' own loaded and tare defaults, the calibrated
        // friction coefficients among them.
        let (l, t) = (WagonParams::loaded(), WagonParams::tare());
        assert_eq!(l.spring_nest, spring_nest::Params::loaded());
        assert_eq!(t.spring_nest, spring_nest::Params::tare());
        assert_eq!(l.wedge, wedge::Params::loaded());
        assert_eq!(t.wedge, wedge::Params::tare());
        assert_eq!(l.centre_bowl, centre_bowl::Params::loaded());
        assert_eq!(t.centre_bowl, centre_bowl::Params::tare());
        assert_eq!(l.wedge.mu, 0.4);
        assert_eq!(l.centre_bowl.mu, 0.2);
        assert_eq!(t.side_bearing, side_bearing::Params::tare());
        assert_eq!(l.primary, primary::Params::default());
        for p in [WagonParams::loaded(), WagonParams::tare()] {
            let basis = p.static_basis();
            assert!(rel(p.side_preload_n(), basis.side_load_n()) < 1e-12);
            assert!(rel(p.bowl_preload_n(), basis.bogie_load_n()) < 1e-12);
            // Rebalancing the defaults changes nothing beyond rounding.
            let r = p.with_balanced_preloads();
            assert!(rel(r.spring_nest.preload_n, p.spring_nest.preload_n) < 1e-12);
            assert!(rel(r.wedge.spring_preload_n, p.wedge.spring_preload_n) < 1e-12);
            assert!(rel(r.centre_bowl.preload_n, p.centre_bowl.preload_n) < 1e-12);
        }
    }

    #[test]
    fn rebalancing_follows_a_changed_mass() {
        let mut p = WagonParams::loaded();
        p.car_body.mass_kg = 90_000.0;
        let r = p.with_balanced_preloads();
        let basis = r.static_basis();
        assert!(rel(r.side_preload_n(), basis.side_load_n()) < 1e-12);
        assert!(rel(r.bowl_preload_n(), basis.bogie_load_n()) < 1e-12);
    }

    #[test]
    fn axle_defaults_match_their_formulas() {
        let w = WheelsetParams::default_narrow_gauge();
        // k_t = (2π·75.6)²·45/2 = 5.0768e6 N m/rad (docs/parameters.md §8: ≈ 5.1e6).
        assert!(rel(w.axle_torsion_n_m_per_rad, 5.0768e6) < 1e-4);
        let f =
            libm::sqrt(2.0 * w.axle_torsion_n_m_per_rad / w.wheel_spin_inertia_kg_m2) / (2.0 * PI);
        assert!(rel(f, 75.6) < 1e-12);
        // 2EI/b0 = 2 · 2.06e11 · π·0.165⁴/64 / 0.5675 = 2.642e7 N m/rad.
        assert!(rel(w.axle_roll_bending_n_m_per_rad, 2.642e7) < 1e-3);
        assert!(rel(w.axle_torsion_n_m_s_per_rad, 213.75) < 1e-3);
    }

    #[test]
    fn validate_names_the_bad_field() {
        let d = WagonParams::loaded();
        let mut cases: Vec<(WagonParams, &str)> = Vec::new();
        let mut p = d;
        p.car_body.mass_kg = -1.0;
        cases.push((p, "wagon.car_body.mass_kg"));
        let mut p = d;
        p.bolster.mass_kg = 0.0;
        cases.push((p, "wagon.bolster.mass_kg"));
        let mut p = d;
        p.sideframe.yaw_inertia_kg_m2 = f64::NAN;
        cases.push((p, "wagon.sideframe.yaw_inertia_kg_m2"));
        let mut p = d;
        p.wheelset.wheel_spin_inertia_kg_m2 = 0.0;
        cases.push((p, "wagon.wheelset.wheel_spin_inertia_kg_m2"));
        let mut p = d;
        p.wheelset.axle_torsion_n_m_per_rad = 0.0;
        cases.push((p, "wagon.wheelset.axle_torsion_n_m_per_rad"));
        let mut p = d;
        p.wheelset.axle_yaw_bending_n_m_s_per_rad = -1.0;
        cases.push((p, "wagon.wheelset.axle_yaw_bending_n_m_s_per_rad"));
        let mut p = d;
        p.geometry.half_wheelbase_m = 6.0;
        cases.push((p, "wagon.geometry.half_wheelbase_m"));
        let mut p = d;
        p.geometry.centre_bowl_height_m = 0.3;
        cases.push((p, "wagon.centre_bowl_height_m_above_nests"));
        let mut p = d;
        p.gravity_mps2 = f64::INFINITY;
        cases.push((p, "wagon.gravity_mps2"));
        let mut p = d;
        p.primary.vertical_n_per_m = 0.0;
        cases.push((p, "primary.vertical_n_per_m"));
        let mut p = d;
        p.wedge.mu = 2.0;
        cases.push((p, "wedge.mu"));
        for (p, name) in cases {
            assert_eq!(p.validate().map_err(|e| e.name), Err(name));
        }
    }
}
