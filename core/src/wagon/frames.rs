//! Each body's local track frame, and where the frames of connected bodies sit relative to
//! each other.
//!
//! # What it computes
//!
//! Every body's DOFs are measured in the track-following frame at the body's own station
//! ([`dof`](super::dof)). Given the car body's station `s` (m along the centre line) and the
//! speed, [`wagon_frames`] places the bodies at their nominal stations
//!
//! ```text
//! car body        s
//! bolster b       s ± a                     (front +, rear −; a = bogie half-distance)
//! side frames     the bolster's station     (they share the bogie's frame)
//! wheelset w      s ± a ± l                 (l = half wheelbase)
//! ```
//!
//! and evaluates the alignment there ([`TrackState`]: curvature, heading, roll and roll
//! rate, for the body loads). For every connection between two bodies at different stations
//! it gives the frame of the upper body B seen from the frame of the lower body A
//! ([`RelativeFrame`]): car body on each bolster, bogie (side frames) on each wheelset. With
//! A's frame `R_A = R_z(ψ_A) R_x(φ_A)` at plan position `P_A`, and B's likewise,
//!
//! ```text
//! offset    = R_A⁻¹ (P_B − P_A) − (s_B − s_A)·x̂
//!           = (d_x − Δs,  d_y cos φ_A,  −d_y sin φ_A)      d = plan offset in A's level frame
//! rotation  = (φ_B − φ_A,  Δψ sin φ_A,  Δψ cos φ_A)         Δψ = ψ_B − ψ_A
//! ```
//!
//! On the 240 m arc, the car body frame is yawed by `∓a/R ≈ ∓0.021 rad` relative to the
//! front/rear bolster frame and its origin lies `a²/(2R) ≈ 52 mm` to the inside (the
//! versine); the wheelsets are yawed `±l/R ≈ 3.5 mrad` against their bogie. The element
//! kinematics ([`assembly`](super::assembly)) add these to the bodies' own motions, so the
//! car body turns relative to the bogies on a curve and its equilibrium lies a versine
//! inward of its own frame.
//!
//! # Approximations
//!
//! - The relative rotation is linearised: first order in `Δψ` and `Δφ` (≤ 0.021 rad on the
//!   paper's curve, so relative errors ≈ 2e-4). The offset itself is exact for a planar
//!   alignment.
//! - Stations are the nominal ones: the bodies' own longitudinal displacements (millimetres)
//!   do not move the frames.
//! - The track centre line is level (no gradient or vertical curve, as in
//!   [`crate::alignment`]); the cant rolls the plane about the centre line.
//! - The frames' rates are not added to the element velocities: only viscous element terms
//!   would see them (the relative yaw rate in a transition is `V a/(R L_t)` ≈ 6 mrad/s at
//!   50 km/h); the friction contacts are displacement-driven and see the offsets in full.
//!
//! Cost: seven alignment evaluations, seven roll-rate evaluations and fourteen `sincos` per
//! call (≈ 0.5 µs on the 2-core x86_64 build machine).

use crate::alignment::{Alignment, TrackPoint};
use crate::wagon::GeometryParams;

/// The track under one body: its station and the track's geometry there.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TrackState {
    /// Station along the centre line (m).
    pub s_m: f64,
    /// Plan curvature (1/m), positive turning left.
    pub curvature_per_m: f64,
    /// Heading of the tangent (rad), counter-clockwise from the initial tangent.
    pub heading_rad: f64,
    /// Roll of the track plane (rad), positive lifting the left rail (a left-hand curve has
    /// negative roll). See [`TrackPoint::roll_rad`].
    pub roll_rad: f64,
    /// Roll rate of the track plane in time (rad/s) at the frames' speed.
    pub roll_rate_rad_s: f64,
}

impl TrackState {
    /// Straight, level track at station `s_m` (m).
    pub const fn straight(s_m: f64) -> Self {
        Self {
            s_m,
            curvature_per_m: 0.0,
            heading_rad: 0.0,
            roll_rad: 0.0,
            roll_rate_rad_s: 0.0,
        }
    }
}

/// The track under every body, and the speed: the input of the body loads.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct BodyFrames {
    /// Forward speed of the track-following frames (m/s).
    pub speed_mps: f64,
    /// Under the car body.
    pub car_body: TrackState,
    /// Under each bogie centre (bolster and side frames), front first.
    pub bogies: [TrackState; 2],
    /// Under each wheelset, front to back.
    pub wheelsets: [TrackState; 4],
}

impl BodyFrames {
    /// Straight level track at speed `speed_mps` (m/s), car body at station 0 (the stations
    /// of the others follow `geometry`).
    pub fn straight(geometry: &GeometryParams, speed_mps: f64) -> Self {
        let st = Stations::new(geometry, 0.0);
        Self {
            speed_mps,
            car_body: TrackState::straight(st.car_body),
            bogies: st.bogies.map(TrackState::straight),
            wheelsets: st.wheelsets.map(TrackState::straight),
        }
    }
}

/// The frame of an upper body B seen from the frame of the lower body A it is connected
/// to, as deviations from straight track (see the module docs for the formulas).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct RelativeFrame {
    /// B's frame origin in A's frame, minus the nominal station difference along x (m),
    /// `[x, y, z]`. Zero on straight track.
    pub offset_m: [f64; 3],
    /// Small rotation of B's frame relative to A's, about A's axes (rad),
    /// `[roll, pitch, yaw]`. Zero on straight track.
    pub rotation_rad: [f64; 3],
    /// Plan heading of B's tangent minus A's (rad), `ψ_B − ψ_A`, for reporting: the yaw
    /// component is `heading_rad · cos φ_A`.
    pub heading_rad: f64,
    /// The exact rotation from B's frame to A's, `R_x(φ_A)ᵀ R_z(Δψ) R_x(φ_B)` (row-major).
    /// The kinematics use it for the nominal attachment points only, where the lever is
    /// metres long and the second-order term `a Δψ²/2` (1.1 mm at the bowls on the 240 m
    /// arc) would otherwise be lost while `Δψ × t` of the body's own versine shift is kept;
    /// see `wagon/joint.rs`.
    pub rotation_matrix: [[f64; 3]; 3],
}

impl RelativeFrame {
    /// Coincident frames (straight track, or bodies at the same station).
    pub const ZERO: Self = Self {
        offset_m: [0.0; 3],
        rotation_rad: [0.0; 3],
        heading_rad: 0.0,
        rotation_matrix: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    };

    /// B's frame at `b` seen from A's frame at `a`.
    pub fn between(a: &TrackPoint, b: &TrackPoint) -> Self {
        Self::between_stations(&Station::new(*a), &Station::new(*b))
    }

    /// As [`between`](Self::between), with the stations' sines and cosines computed once.
    fn between_stations(a: &Station, b: &Station) -> Self {
        let (sin_psi, cos_psi) = a.heading_sin_cos;
        let (sin_phi, cos_phi) = a.roll_sin_cos;
        let (sin_phb, cos_phb) = b.roll_sin_cos;
        let (pa, pb) = (&a.point, &b.point);
        let (gx, gy) = (pb.x_m - pa.x_m, pb.y_m - pa.y_m);
        let dx = cos_psi * gx + sin_psi * gy;
        let dy = -sin_psi * gx + cos_psi * gy;
        let d_heading = pb.heading_rad - pa.heading_rad;
        // sin and cos of ψ_B − ψ_A from the stations' own, by the difference formulas.
        let (sin_b, cos_b) = b.heading_sin_cos;
        let sin_dpsi = sin_b * cos_psi - cos_b * sin_psi;
        let cos_dpsi = cos_b * cos_psi + sin_b * sin_psi;
        // R_x(−φ_A)·R_z(Δψ), then ·R_x(φ_B).
        let ra = [
            [cos_dpsi, -sin_dpsi, 0.0],
            [cos_phi * sin_dpsi, cos_phi * cos_dpsi, sin_phi],
            [-sin_phi * sin_dpsi, -sin_phi * cos_dpsi, cos_phi],
        ];
        let mut r = [[0.0; 3]; 3];
        for (row, ra_row) in r.iter_mut().zip(ra.iter()) {
            row[0] = ra_row[0];
            row[1] = ra_row[1] * cos_phb + ra_row[2] * sin_phb;
            row[2] = -ra_row[1] * sin_phb + ra_row[2] * cos_phb;
        }
        Self {
            offset_m: [dx - (pb.s_m - pa.s_m), dy * cos_phi, -dy * sin_phi],
            rotation_rad: [
                pb.roll_rad - pa.roll_rad,
                d_heading * sin_phi,
                d_heading * cos_phi,
            ],
            heading_rad: d_heading,
            rotation_matrix: r,
        }
    }
}

/// A track point with the sines and cosines of its heading and roll.
struct Station {
    point: TrackPoint,
    heading_sin_cos: (f64, f64),
    roll_sin_cos: (f64, f64),
}

impl Station {
    fn new(point: TrackPoint) -> Self {
        Self {
            point,
            heading_sin_cos: libm::sincos(point.heading_rad),
            roll_sin_cos: libm::sincos(point.roll_rad),
        }
    }

    /// As [`new`](Self::new), with the roll's sine and cosine from the cant itself:
    /// `φ = −sign·asin(h/b_c)` ([`TrackPoint::roll_rad`]), so `sin φ = −sign·h/b_c` and
    /// `cos φ = √(1 − (h/b_c)²)`, one square root instead of a `sincos`.
    fn on(alignment: &Alignment, s_m: f64) -> Self {
        let point = alignment.at(s_m);
        let c = alignment.params();
        let ratio = point.cant_m / c.cant_base_m;
        Self {
            point,
            heading_sin_cos: libm::sincos(point.heading_rad),
            roll_sin_cos: (-c.direction.sign() * ratio, libm::sqrt(1.0 - ratio * ratio)),
        }
    }
}

/// Where the frames of connected bodies at different stations sit relative to each other:
/// the input of the element kinematics.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct FrameOffsets {
    /// The car body's frame seen from bolster b's frame (centre bowl and side bearers),
    /// front first.
    pub car_body_on_bolster: [RelativeFrame; 2],
    /// The frame of wheelset w's bogie (its side frames) seen from the wheelset's frame
    /// (bearing adapters), front to back.
    pub bogie_on_wheelset: [RelativeFrame; 4],
}

impl FrameOffsets {
    /// Straight track: all frames aligned.
    pub const ZERO: Self = Self {
        car_body_on_bolster: [RelativeFrame::ZERO; 2],
        bogie_on_wheelset: [RelativeFrame::ZERO; 4],
    };
}

/// The body frames and the frame offsets at one position of the wagon.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WagonFrames {
    /// The track under every body.
    pub bodies: BodyFrames,
    /// The connected frames relative to each other.
    pub offsets: FrameOffsets,
}

/// Nominal stations of the bodies (m).
struct Stations {
    car_body: f64,
    bogies: [f64; 2],
    wheelsets: [f64; 4],
}

impl Stations {
    fn new(g: &GeometryParams, s_m: f64) -> Self {
        let (a, l) = (g.bogie_half_distance_m, g.half_wheelbase_m);
        let bogies = [s_m + a, s_m - a];
        Self {
            car_body: s_m,
            bogies,
            wheelsets: [bogies[0] + l, bogies[0] - l, bogies[1] + l, bogies[1] - l],
        }
    }
}

/// The frames of every body with the car body at station `car_body_s_m` (m), running at
/// `speed_mps` (m/s), on `alignment`, with the stations of `geometry`.
///
/// ```
/// use railslip_core::alignment::{Alignment, CurveParams};
/// use railslip_core::wagon::WagonParams;
/// use railslip_core::wagon::frames::wagon_frames;
/// let track = Alignment::new(CurveParams::paper_240m())?;
/// let p = WagonParams::loaded();
/// // Mid-arc: the car body is turned a/R = 5/240 rad against the front bolster.
/// let f = wagon_frames(&track, &p.geometry, 150.0, 50.0 / 3.6);
/// let yaw = f.offsets.car_body_on_bolster[0].heading_rad;
/// assert!((yaw + 5.0 / 240.0).abs() < 1e-12);
/// # Ok::<(), railslip_core::ParamError>(())
/// ```
pub fn wagon_frames(
    alignment: &Alignment,
    geometry: &GeometryParams,
    car_body_s_m: f64,
    speed_mps: f64,
) -> WagonFrames {
    let st = Stations::new(geometry, car_body_s_m);
    let station = |s_m: f64| Station::on(alignment, s_m);
    let car_body = station(st.car_body);
    let bogies = st.bogies.map(station);
    let wheelsets = st.wheelsets.map(station);
    let state = |st: &Station| {
        let p = &st.point;
        TrackState {
            s_m: p.s_m,
            curvature_per_m: p.curvature_per_m,
            heading_rad: p.heading_rad,
            roll_rad: p.roll_rad,
            roll_rate_rad_s: alignment.roll_rate_rad_per_s(p.s_m, speed_mps),
        }
    };
    WagonFrames {
        bodies: BodyFrames {
            speed_mps,
            car_body: state(&car_body),
            bogies: [state(&bogies[0]), state(&bogies[1])],
            wheelsets: [
                state(&wheelsets[0]),
                state(&wheelsets[1]),
                state(&wheelsets[2]),
                state(&wheelsets[3]),
            ],
        },
        offsets: FrameOffsets {
            car_body_on_bolster: [
                RelativeFrame::between_stations(&bogies[0], &car_body),
                RelativeFrame::between_stations(&bogies[1], &car_body),
            ],
            bogie_on_wheelset: [
                RelativeFrame::between_stations(&wheelsets[0], &bogies[0]),
                RelativeFrame::between_stations(&wheelsets[1], &bogies[0]),
                RelativeFrame::between_stations(&wheelsets[2], &bogies[1]),
                RelativeFrame::between_stations(&wheelsets[3], &bogies[1]),
            ],
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::alignment::{CurveDirection, CurveParams};

    const V_MPS: f64 = 50.0 / 3.6;

    fn paper() -> Alignment {
        Alignment::new(CurveParams::paper_240m()).unwrap()
    }

    #[test]
    fn straight_track_gives_zero_offsets() {
        let g = GeometryParams::DEFAULT;
        let f = wagon_frames(&paper(), &g, 20.0, V_MPS);
        for r in f
            .offsets
            .car_body_on_bolster
            .iter()
            .chain(f.offsets.bogie_on_wheelset.iter())
        {
            assert_eq!(r.offset_m, [0.0; 3]);
            assert_eq!(r.rotation_rad, [0.0; 3]);
        }
        assert_eq!(f.bodies.bogies[0].s_m, 25.0);
        assert_eq!(f.bodies.wheelsets[3].s_m, 20.0 - 5.0 - 0.838);
        let s = BodyFrames::straight(&g, V_MPS);
        assert_eq!(s.wheelsets[0].s_m, 5.838);
    }

    #[test]
    fn arc_turns_the_car_body_against_the_bolsters() {
        // Mid-arc of the paper curve (arc 100–200 m): every station of the wagon on the arc.
        let g = GeometryParams::DEFAULT;
        let track = paper();
        let f = wagon_frames(&track, &g, 150.0, V_MPS);
        let (a, l, r) = (g.bogie_half_distance_m, g.half_wheelbase_m, 240.0);
        let phi = f.bodies.car_body.roll_rad;
        assert!(phi < 0.0, "left-hand curve rolls the left rail down");
        for (b, sign) in [(0, -1.0), (1, 1.0)] {
            let rel = f.offsets.car_body_on_bolster[b];
            // Relative heading ∓a/R, yaw about the canted z: ∓(a/R)·cos φ.
            assert!(
                libm::fabs(rel.heading_rad - sign * a / r) < 1e-12,
                "{rel:?}"
            );
            assert!(libm::fabs(rel.rotation_rad[2] - sign * a / r * libm::cos(phi)) < 1e-12);
            assert!(libm::fabs(rel.rotation_rad[2] - sign * 0.020_833) < 1e-4);
            // The car body's origin lies inside the chord by the versine R(1 − cos(a/R)).
            let versine = r * (1.0 - libm::cos(a / r));
            assert!(libm::fabs(rel.offset_m[1] - versine * libm::cos(phi)) < 1e-9);
            assert!(libm::fabs(rel.offset_m[2] + versine * libm::sin(phi)) < 1e-9);
            // Chord shortening R sin(a/R) − a ≈ −a³/(6R²), under 0.4 mm.
            let chord = sign * (r * libm::sin(a / r) - a);
            assert!(libm::fabs(rel.offset_m[0] - chord) < 1e-9, "{rel:?}");
            assert_eq!(rel.rotation_rad[0], 0.0, "same cant on the arc");
        }
        for (w, sign) in [(0, -1.0), (1, 1.0), (2, -1.0), (3, 1.0)] {
            let rel = f.offsets.bogie_on_wheelset[w];
            assert!(libm::fabs(rel.heading_rad - sign * l / r) < 1e-12);
        }
        assert!(libm::fabs(f.bodies.car_body.curvature_per_m - 1.0 / r) < 1e-15);
        assert_eq!(f.bodies.car_body.roll_rate_rad_s, 0.0);
    }

    #[test]
    fn transition_gives_relative_roll() {
        // Car body mid-transition (entry 50–100 m): the front bolster stands on more cant.
        let g = GeometryParams::DEFAULT;
        let track = paper();
        let f = wagon_frames(&track, &g, 75.0, V_MPS);
        let rel = f.offsets.car_body_on_bolster[0];
        let expected = track.at(75.0).roll_rad - track.at(80.0).roll_rad;
        assert!(libm::fabs(rel.rotation_rad[0] - expected) < 1e-15);
        assert!(
            rel.rotation_rad[0] > 0.0,
            "the car body is less rolled than the front bogie"
        );
        assert!(f.bodies.car_body.roll_rate_rad_s < 0.0);
    }

    #[test]
    fn right_hand_curve_mirrors() {
        let g = GeometryParams::DEFAULT;
        let left = wagon_frames(&paper(), &g, 150.0, V_MPS);
        let right_track = Alignment::new(CurveParams {
            direction: CurveDirection::Right,
            ..CurveParams::paper_240m()
        })
        .unwrap();
        let right = wagon_frames(&right_track, &g, 150.0, V_MPS);
        let (l, r) = (
            left.offsets.car_body_on_bolster[0],
            right.offsets.car_body_on_bolster[0],
        );
        assert!(libm::fabs(l.offset_m[1] + r.offset_m[1]) < 1e-9);
        assert!(libm::fabs(l.offset_m[2] - r.offset_m[2]) < 1e-9);
        assert!(libm::fabs(l.rotation_rad[2] + r.rotation_rad[2]) < 1e-12);
    }
}
