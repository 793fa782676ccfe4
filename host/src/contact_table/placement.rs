//! Placing the wheels and rails in the track frame, and the vertical-gap function between
//! a wheel and its rail for a given wheelset shift and roll.
//!
//! Everything here is computed for the **left** wheel in the track frame (y to the left,
//! which for the left wheel is also "outwards", towards its field side). The right wheel
//! is the same computation with shift and roll negated, because the track, the rails and
//! the wheelset are mirror images: that makes the tables mirror-symmetric to the bit.

use railslip_core::{ParamError, ValidRange};

use super::ProfileError;
use super::profile::{Profile, SAMPLE_STEP_M, Sampled};

/// The paper's gauge, 1065 mm (Sun, Dhanasekar et al.; 1067 mm is the nominal Cape gauge).
pub const DEFAULT_GAUGE_M: f64 = 1.065;
/// Gauge minus back-to-back spacing, m: 76 mm, i.e. 38 mm from each flange back to its
/// rail's gauge face with the wheelset centred.
///
/// SOURCE: \[L\] 1067 mm-gauge wheelsets are commonly set to a 991 mm back-to-back
/// (1067 − 991 = 76 mm); railslip keeps the difference when the gauge changes.
pub const GAUGE_MINUS_BACK_TO_BACK_M: f64 = 0.076;
/// Nominal rolling radius, m: the QR 18 bogie wheel, Ø 851 mm (docs/parameters.md §1.2).
pub const DEFAULT_WHEEL_RADIUS_M: f64 = 0.425;
/// Rail inclination (tangent of the cant of the rail in the sleeper towards the track
/// centre): 1:20.
///
/// SOURCE: \[L\] Australian concrete-sleeper track is laid with 1:20 rail inclination, and
/// it is what a 1:20 coned wheel is designed for.
pub const DEFAULT_RAIL_INCLINATION: f64 = 0.05;
/// Depth below the top of rail at which the gauge is measured, m: 14 mm.
///
/// SOURCE: EN 13848-1 (14 mm below the running surface); railslip applies it to every
/// gauge.
pub const GAUGE_DEPTH_M: f64 = 0.014;

/// How the wheelset sits on the track. Defaults: [`Wheelset::default`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheelset {
    /// Track gauge between the rails' gauge faces at [`GAUGE_DEPTH_M`], m.
    pub gauge_m: f64,
    /// Distance between the two wheels' flange backs, m. `None`: gauge −
    /// [`GAUGE_MINUS_BACK_TO_BACK_M`].
    pub back_to_back_m: Option<f64>,
    /// Nominal rolling radius (the radius at the wheel profile's z = 0), m.
    pub wheel_radius_m: f64,
    /// Rail inclination towards the track centre, as a tangent (0.05 = 1:20, 0 = upright).
    pub rail_inclination: f64,
}

impl Default for Wheelset {
    fn default() -> Self {
        Self {
            gauge_m: DEFAULT_GAUGE_M,
            back_to_back_m: None,
            wheel_radius_m: DEFAULT_WHEEL_RADIUS_M,
            rail_inclination: DEFAULT_RAIL_INCLINATION,
        }
    }
}

impl Wheelset {
    /// Checks every field's range and resolves the back-to-back spacing.
    ///
    /// # Errors
    ///
    /// [`ParamError`] naming the first field out of range: gauge in [0.5, 2] m,
    /// back-to-back in (gauge − 0.2 m, gauge), wheel radius in [0.2, 0.7] m, inclination in
    /// [0, 0.1].
    pub fn validated(&self) -> Result<Self, ParamError> {
        let gauge_m =
            ParamError::check("table.gauge_m", self.gauge_m, ValidRange::closed(0.5, 2.0))?;
        let back_to_back_m = ParamError::check(
            "table.back_to_back_m",
            self.back_to_back_m
                .unwrap_or(gauge_m - GAUGE_MINUS_BACK_TO_BACK_M),
            ValidRange::open(gauge_m - 0.2, gauge_m),
        )?;
        let wheel_radius_m = ParamError::check(
            "table.wheel_radius_m",
            self.wheel_radius_m,
            ValidRange::closed(0.2, 0.7),
        )?;
        let rail_inclination = ParamError::check(
            "table.rail_inclination",
            self.rail_inclination,
            ValidRange::closed(0.0, 0.1),
        )?;
        Ok(Self {
            gauge_m,
            back_to_back_m: Some(back_to_back_m),
            wheel_radius_m,
            rail_inclination,
        })
    }
}

/// The left wheel and rail, placed, with the rail's envelope on the search grid.
#[derive(Debug, Clone)]
pub struct Placement {
    /// The wheel profile, sampled (wheel frame).
    pub wheel: Sampled,
    /// The rail profile, sampled (upright rail frame).
    pub rail: Sampled,
    /// Where the wheel came from, for errors.
    pub wheel_source: String,
    /// Where the rail came from, for errors.
    pub rail_source: String,
    /// Half the back-to-back spacing, m.
    pub half_back_to_back_m: f64,
    /// Nominal rolling radius, m.
    pub wheel_radius_m: f64,
    /// Rail cant angle, rad (positive: head towards the track centre).
    pub cant_rad: f64,
    /// Track y of the rail profile's origin, m.
    pub rail_offset_m: f64,
    /// Index of the first search-grid node: node k is at y = (first_node + k)·h.
    pub first_node: i64,
    /// Rail surface height at each node, m (upper envelope of the inclined rail).
    pub rail_height_m: Vec<f64>,
    /// Wheel samples relative to the roll pivot at zero roll: (y, z), m.
    wheel_points: Vec<(f64, f64)>,
}

/// A gap function: the vertical distance from rail up to wheel at the search-grid nodes
/// where both exist (a contiguous run), for a wheel height datum of zero.
#[derive(Debug, Clone)]
pub struct Gap {
    /// Index (in [`Placement::rail_height_m`]) of the first node in `g_m`.
    pub first: usize,
    /// The gaps, m.
    pub g_m: Vec<f64>,
}

impl Placement {
    /// Places `wheel` on `rail` for the (validated) `wheelset`.
    ///
    /// # Errors
    ///
    /// [`ProfileError`] when the rail profile does not reach [`GAUGE_DEPTH_M`] below its
    /// top on the gauge side, so that the gauge cannot be measured on it.
    pub fn new(wheel: &Profile, rail: &Profile, wheelset: &Wheelset) -> Result<Self, ProfileError> {
        let wheel_s = Sampled::new(wheel);
        let rail_s = Sampled::new(rail);
        let cant_rad = wheelset.rail_inclination.atan();
        let (sin_a, cos_a) = cant_rad.sin_cos();
        // Inclined rail, in the rail's frame turned by the cant (head towards -y).
        let canted: Vec<(f64, f64)> = rail_s
            .y_m
            .iter()
            .zip(&rail_s.z_m)
            .map(|(&y, &z)| (y * cos_a - z * sin_a, y * sin_a + z * cos_a))
            .collect();
        let top = canted.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let gauge_y = gauge_point(&canted, top - GAUGE_DEPTH_M).ok_or_else(|| ProfileError {
            path: rail.source.clone(),
            line: None,
            message: format!(
                "the rail profile must reach {} mm below its top on the gauge side (y < 0) \
                 so that the gauge can be measured",
                GAUGE_DEPTH_M * 1e3
            ),
        })?;
        let rail_offset_m = 0.5 * wheelset.gauge_m - gauge_y;
        let track: Vec<(f64, f64)> = canted
            .iter()
            .map(|&(y, z)| (y + rail_offset_m, z))
            .collect();
        let lo = track.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let hi = track.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
        let first_node = (lo / SAMPLE_STEP_M).ceil() as i64;
        let last_node = (hi / SAMPLE_STEP_M).floor() as i64;
        let n = (last_node - first_node + 1).max(0) as usize;
        let mut rail_height_m = vec![f64::NEG_INFINITY; n];
        envelope(&track, first_node, &mut rail_height_m, f64::max);
        let half_b = 0.5
            * wheelset
                .back_to_back_m
                .unwrap_or(wheelset.gauge_m - GAUGE_MINUS_BACK_TO_BACK_M);
        let wheel_points = wheel_s
            .y_m
            .iter()
            .zip(&wheel_s.z_m)
            .map(|(&y, &z)| (half_b + y, -z))
            .collect();
        Ok(Self {
            wheel: wheel_s,
            rail: rail_s,
            wheel_source: wheel.source.clone(),
            rail_source: rail.source.clone(),
            half_back_to_back_m: half_b,
            wheel_radius_m: wheelset.wheel_radius_m,
            cant_rad,
            rail_offset_m,
            first_node,
            rail_height_m,
            wheel_points,
        })
    }

    /// The track y of search-grid node `k`, m.
    pub fn node_y_m(&self, k: usize) -> f64 {
        (self.first_node + k as i64) as f64 * SAMPLE_STEP_M
    }

    /// The left wheel's surface in the track frame for shift `shift_m` and roll
    /// `roll_rad` about the pivot (nominal contact level, wheelset centre plane), with the
    /// pivot at height 0: the points (y, z), m.
    pub fn wheel_in_track(&self, shift_m: f64, roll_rad: f64) -> Vec<(f64, f64)> {
        let (s, c) = roll_rad.sin_cos();
        self.wheel_points
            .iter()
            .map(|&(y, z)| (shift_m + y * c - z * s, y * s + z * c))
            .collect()
    }

    /// The gap function of the left wheel for a shift and a roll, pivot at height 0.
    pub fn gap(&self, shift_m: f64, roll_rad: f64) -> Gap {
        self.gap_of(&self.wheel_in_track(shift_m, roll_rad))
    }

    /// The gap function of a wheel surface given in the track frame.
    pub fn gap_of(&self, wheel: &[(f64, f64)]) -> Gap {
        let mut low = vec![f64::INFINITY; self.rail_height_m.len()];
        envelope(wheel, self.first_node, &mut low, f64::min);
        let first = low.iter().position(|h| h.is_finite()).unwrap_or(low.len());
        let end = low
            .iter()
            .rposition(|h| h.is_finite())
            .map_or(first, |i| i + 1);
        let g_m = (first..end)
            .map(|k| low[k] - self.rail_height_m[k])
            .collect();
        Gap { first, g_m }
    }

    /// A track-frame point of the left wheel back in the wheel profile's frame: the
    /// profile's lateral coordinate, m.
    pub fn wheel_y_of(&self, y: f64, z: f64, shift_m: f64, roll_rad: f64) -> f64 {
        let (s, c) = roll_rad.sin_cos();
        let (dy, dz) = (y - shift_m, z);
        dy * c + dz * s - self.half_back_to_back_m
    }

    /// A track-frame point of the left rail back in the upright rail profile's frame: the
    /// profile's lateral coordinate, m.
    pub fn rail_y_of(&self, y: f64, z: f64) -> f64 {
        let (s, c) = self.cant_rad.sin_cos();
        let dy = y - self.rail_offset_m;
        dy * c + z * s
    }

    /// The rail surface height at track y (linear between nodes), m.
    pub fn rail_height_at(&self, y: f64) -> f64 {
        let x = y / SAMPLE_STEP_M - self.first_node as f64;
        let n = self.rail_height_m.len();
        let k = (x.floor().max(0.0) as usize).min(n.saturating_sub(2));
        let t = x - k as f64;
        self.rail_height_m[k] + t * (self.rail_height_m[k + 1] - self.rail_height_m[k])
    }
}

/// The gauge-side point of an inclined rail at height `depth_z`: the smallest y among the
/// rail's points at or above that height (including where the surface crosses it).
fn gauge_point(rail: &[(f64, f64)], depth_z: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    let mut reaches = false;
    for w in rail.windows(2) {
        let ((y0, z0), (y1, z1)) = (w[0], w[1]);
        if z0 < depth_z && y0 < 0.0 {
            reaches = true;
        }
        let mut take = |y: f64| best = Some(best.map_or(y, |b: f64| b.min(y)));
        if z0 >= depth_z {
            take(y0);
        }
        if z1 >= depth_z {
            take(y1);
        }
        if (z0 - depth_z) * (z1 - depth_z) < 0.0 {
            take(y0 + (depth_z - z0) / (z1 - z0) * (y1 - y0));
        }
    }
    if reaches { best } else { None }
}

/// Folds the polyline `pts` into `out` at the grid nodes `(first_node + k)·h` it spans,
/// combining with `pick` (max: upper envelope of a rail; min: lower envelope of a wheel).
/// Works for any polyline, including overhangs and vertical pieces.
fn envelope(pts: &[(f64, f64)], first_node: i64, out: &mut [f64], pick: fn(f64, f64) -> f64) {
    let n = out.len() as i64;
    for w in pts.windows(2) {
        let ((y0, z0), (y1, z1)) = (w[0], w[1]);
        let (lo, hi) = if y0 <= y1 { (y0, y1) } else { (y1, y0) };
        let k0 = ((lo / SAMPLE_STEP_M).ceil() as i64 - first_node).max(0);
        let k1 = ((hi / SAMPLE_STEP_M).floor() as i64 - first_node).min(n - 1);
        for k in k0..=k1 {
            let y = (first_node + k) as f64 * SAMPLE_STEP_M;
            let z = if hi - lo > 1e-15 {
                z0 + (y - y0) / (y1 - y0) * (z1 - z0)
            } else {
                pick(z0, z1)
            };
            let slot = &mut out[k as usize];
            *slot = pick(*slot, z);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn profile(pts: &[(f64, f64)]) -> Profile {
        Profile::from_points_mm(pts, "test").unwrap()
    }

    #[test]
    fn gauge_faces_sit_at_half_the_gauge() {
        let rail = Profile::rail("default").unwrap();
        let wheel = Profile::wheel("new").unwrap();
        for incl in [0.0, 0.05] {
            let ws = Wheelset {
                rail_inclination: incl,
                ..Wheelset::default()
            }
            .validated()
            .unwrap();
            let p = Placement::new(&wheel, &rail, &ws).unwrap();
            // Rail surface at gauge depth, found on the envelope: the first node at or
            // above top - 14 mm.
            let top = p
                .rail_height_m
                .iter()
                .fold(f64::NEG_INFINITY, |a, &b| a.max(b));
            let k = p
                .rail_height_m
                .iter()
                .position(|&h| h >= top - GAUGE_DEPTH_M)
                .unwrap();
            let y = p.node_y_m(k);
            assert!(
                (y - 0.5 * DEFAULT_GAUGE_M).abs() <= SAMPLE_STEP_M,
                "{incl}: {y}"
            );
        }
    }

    #[test]
    fn wheelset_validation_names_the_field() {
        let e = Wheelset {
            gauge_m: -1.0,
            ..Wheelset::default()
        }
        .validated()
        .unwrap_err();
        assert_eq!(e.to_string(), "table.gauge_m = -1 is outside [0.5, 2]");
        let e = Wheelset {
            gauge_m: f64::NAN,
            ..Wheelset::default()
        }
        .validated()
        .unwrap_err();
        assert!(e.to_string().starts_with("table.gauge_m is NaN"), "{e}");
        let w = Wheelset::default().validated().unwrap();
        assert!((w.back_to_back_m.unwrap() - 0.989).abs() < 1e-12);
        assert!(
            Wheelset {
                rail_inclination: 0.2,
                ..Wheelset::default()
            }
            .validated()
            .is_err()
        );
    }

    #[test]
    fn shallow_rail_profile_is_rejected() {
        let rail = profile(
            &(0..20)
                .map(|i| (i as f64 * 2.0 - 19.0, -0.01 * ((i as f64) - 9.5).powi(2)))
                .collect::<Vec<_>>(),
        );
        let wheel = Profile::wheel("new").unwrap();
        let e =
            Placement::new(&wheel, &rail, &Wheelset::default().validated().unwrap()).unwrap_err();
        assert!(e.message.contains("14 mm below its top"), "{e}");
    }

    #[test]
    fn envelope_takes_the_upper_side_of_an_overhang() {
        // A Z-shaped polyline: at y = 0.5 mm it passes three times; max must win.
        let pts = [(0.0, 0.0), (1e-3, 1e-3), (0.0, 2e-3), (1e-3, 3e-3)];
        let mut out = vec![f64::NEG_INFINITY; 11];
        envelope(&pts, 0, &mut out, f64::max);
        assert!((out[5] - 2.5e-3).abs() < 1e-12, "{}", out[5]);
    }
}
