//! Small-rotation relative kinematics of two rigid bodies, and the load one applies to the
//! other.
//!
//! Body B moves relative to body A by a translation `t = (x, y, z)` of the reference point
//! and a small rotation `θ = (roll, pitch, yaw)` about the element frame's x, y and z axes.
//! A point of B at `p` (element frame, relative to the reference point, metres) then moves
//! by the linearised rigid-body displacement
//!
//! ```text
//! u(p) = t + θ × p = ( x + pitch·p_z − yaw·p_y,
//!                      y + yaw·p_x   − roll·p_z,
//!                      z + roll·p_y  − pitch·p_x )
//! ```
//!
//! and likewise for velocities. A force `f` applied to B at `p` is equivalent to `f` at the
//! reference point plus the moment `p × f`. This is the same first-order kinematics as the
//! wagon model's (docs/models.md §1: element kinematics are linearised); it is valid
//! for rotations of a few tens of milliradians.

/// Displacement of the upper body B relative to the lower body A at an element's reference
/// point, from the nominal position, in the element frame (x forward, y left, z up).
///
/// Rotations are small angles about the element frame's axes, right-handed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Displacement {
    /// Longitudinal translation (m), positive forward. Nominal 0.
    pub x_m: f64,
    /// Lateral translation (m), positive to the left. Nominal 0.
    pub y_m: f64,
    /// Vertical translation (m), positive up (B moving up = the element extending). Nominal 0.
    pub z_m: f64,
    /// Rotation about x (rad), right-handed: positive roll raises the left (+y) side of B,
    /// a point at `p_y` by `roll·p_y`. Nominal 0.
    pub roll_rad: f64,
    /// Rotation about y (rad), right-handed: positive pitch lowers points ahead (+x) by
    /// `pitch·p_x`. Nominal 0.
    pub pitch_rad: f64,
    /// Rotation about z (rad), right-handed: positive yaw turns B to the left. Nominal 0.
    pub yaw_rad: f64,
}

/// Velocity of the upper body B relative to the lower body A at an element's reference
/// point, in the element frame. Same axes and signs as [`Displacement`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Velocity {
    /// Longitudinal velocity (m/s), positive forward.
    pub x_mps: f64,
    /// Lateral velocity (m/s), positive to the left.
    pub y_mps: f64,
    /// Vertical velocity (m/s), positive up.
    pub z_mps: f64,
    /// Roll rate (rad/s), right-handed about x.
    pub roll_rad_s: f64,
    /// Pitch rate (rad/s), right-handed about y.
    pub pitch_rad_s: f64,
    /// Yaw rate (rad/s), right-handed about z.
    pub yaw_rad_s: f64,
}

/// The load an element applies to the upper body B, reduced to the element's reference
/// point, in the element frame. The lower body A receives [`Load::reaction`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Load {
    /// Longitudinal force on B (N), positive forward.
    pub x_n: f64,
    /// Lateral force on B (N), positive to the left.
    pub y_n: f64,
    /// Vertical force on B (N), positive up (a compressed support pushes B up).
    pub z_n: f64,
    /// Moment about x on B (N m), right-handed.
    pub roll_n_m: f64,
    /// Moment about y on B (N m), right-handed.
    pub pitch_n_m: f64,
    /// Moment about z on B (N m), right-handed.
    pub yaw_n_m: f64,
}

/// Cross product `a × b` of two 3-vectors.
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Displacement {
    /// No relative motion: the nominal position.
    pub const ZERO: Self = Self {
        x_m: 0.0,
        y_m: 0.0,
        z_m: 0.0,
        roll_rad: 0.0,
        pitch_rad: 0.0,
        yaw_rad: 0.0,
    };

    /// Displacement (m) of the point of B at `point_m` = [x, y, z] (m, relative to the
    /// reference point), `t + θ × p`.
    ///
    /// ```
    /// use railslip_core::wagon::elements::motion::Displacement;
    /// let d = Displacement { yaw_rad: 0.01, ..Displacement::ZERO };
    /// // A point 0.2 m ahead moves 2 mm to the left under a 10 mrad left yaw.
    /// let u = d.point_m([0.2, 0.0, 0.0]);
    /// assert!((u[1] - 0.002).abs() < 1e-15);
    /// ```
    pub fn point_m(&self, point_m: [f64; 3]) -> [f64; 3] {
        let r = cross([self.roll_rad, self.pitch_rad, self.yaw_rad], point_m);
        [self.x_m + r[0], self.y_m + r[1], self.z_m + r[2]]
    }
}

impl Velocity {
    /// No relative motion.
    pub const ZERO: Self = Self {
        x_mps: 0.0,
        y_mps: 0.0,
        z_mps: 0.0,
        roll_rad_s: 0.0,
        pitch_rad_s: 0.0,
        yaw_rad_s: 0.0,
    };

    /// Velocity (m/s) of the point of B at `point_m` = [x, y, z] (m), `v + ω × p`.
    pub fn point_mps(&self, point_m: [f64; 3]) -> [f64; 3] {
        let r = cross([self.roll_rad_s, self.pitch_rad_s, self.yaw_rad_s], point_m);
        [self.x_mps + r[0], self.y_mps + r[1], self.z_mps + r[2]]
    }
}

impl Load {
    /// No load.
    pub const ZERO: Self = Self {
        x_n: 0.0,
        y_n: 0.0,
        z_n: 0.0,
        roll_n_m: 0.0,
        pitch_n_m: 0.0,
        yaw_n_m: 0.0,
    };

    /// The load on the lower body A: the exact opposite, at the same reference point.
    pub fn reaction(&self) -> Self {
        Self {
            x_n: -self.x_n,
            y_n: -self.y_n,
            z_n: -self.z_n,
            roll_n_m: -self.roll_n_m,
            pitch_n_m: -self.pitch_n_m,
            yaw_n_m: -self.yaw_n_m,
        }
    }

    /// Adds the force `force_n` = [x, y, z] (N) applied to B at `point_m` (m, relative to the
    /// reference point): the force itself plus its moment `p × f`.
    pub fn add_force_at(&mut self, point_m: [f64; 3], force_n: [f64; 3]) {
        let m = cross(point_m, force_n);
        self.x_n += force_n[0];
        self.y_n += force_n[1];
        self.z_n += force_n[2];
        self.roll_n_m += m[0];
        self.pitch_n_m += m[1];
        self.yaw_n_m += m[2];
    }

    /// The sum of two loads at the same reference point.
    pub fn plus(&self, other: &Self) -> Self {
        Self {
            x_n: self.x_n + other.x_n,
            y_n: self.y_n + other.y_n,
            z_n: self.z_n + other.z_n,
            roll_n_m: self.roll_n_m + other.roll_n_m,
            pitch_n_m: self.pitch_n_m + other.pitch_n_m,
            yaw_n_m: self.yaw_n_m + other.yaw_n_m,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_displacement_is_translation_plus_small_rotation() {
        let d = Displacement {
            x_m: 1e-3,
            y_m: 2e-3,
            z_m: -3e-3,
            roll_rad: 0.01,
            pitch_rad: 0.02,
            yaw_rad: 0.03,
        };
        let p = [0.5, -0.4, 0.1];
        let u = d.point_m(p);
        // Hand-expanded θ × p.
        let ex = 1e-3 + 0.02 * 0.1 - 0.03 * (-0.4);
        let ey = 2e-3 + 0.03 * 0.5 - 0.01 * 0.1;
        let ez = -3e-3 + 0.01 * (-0.4) - 0.02 * 0.5;
        assert!((u[0] - ex).abs() < 1e-15);
        assert!((u[1] - ey).abs() < 1e-15);
        assert!((u[2] - ez).abs() < 1e-15);
    }

    #[test]
    fn moment_of_a_point_force_does_work_on_the_matching_rotation() {
        // Virtual work: f·u(p) == F·t + M·θ for any small motion, so loads and
        // displacements are energy-conjugate.
        let d = Displacement {
            x_m: 0.3,
            y_m: -0.2,
            z_m: 0.1,
            roll_rad: 0.7,
            pitch_rad: -0.5,
            yaw_rad: 0.2,
        };
        let p = [0.165, -0.55, 0.02];
        let f = [120.0, -40.0, 9000.0];
        let mut l = Load::ZERO;
        l.add_force_at(p, f);
        let u = d.point_m(p);
        let w_point = f[0] * u[0] + f[1] * u[1] + f[2] * u[2];
        let w_load = l.x_n * d.x_m
            + l.y_n * d.y_m
            + l.z_n * d.z_m
            + l.roll_n_m * d.roll_rad
            + l.pitch_n_m * d.pitch_rad
            + l.yaw_n_m * d.yaw_rad;
        assert!((w_point - w_load).abs() < 1e-9 * w_point.abs());
    }

    #[test]
    fn reaction_cancels() {
        let mut l = Load::ZERO;
        l.add_force_at([1.0, 2.0, 3.0], [4.0, 5.0, 6.0]);
        assert_eq!(l.plus(&l.reaction()), Load::ZERO);
    }
}
