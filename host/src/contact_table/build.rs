//! The table builder: the rigid pose and both wheels' contact points at every shift of
//! the core grid, sorted into tread and flange points by contact angle and kept within
//! the gap tolerance; and the conversion to core's fixed-array [`ContactTable`].

use railslip_core::Side;
use railslip_core::contact::table::{
    CENTRE, ContactGeometry, ContactTable, FLANGE_ANGLE_RAD, FLANGE_GAP_TOLERANCE_M, LEN,
    ShiftGrid, TableError, WheelsetPose,
};

use super::TableBuildError;
use super::conicity::{self, DEFAULT_AMPLITUDE_M};
use super::placement::{Placement, Wheelset};
use super::profile::Profile;
use super::rigid::{self, Located, Pose};

/// Depth below the tread contact from which the wheel counts as flange when measuring the
/// flangeway clearance: 5 mm.
///
/// SOURCE: railslip's choice. A coned or hollow tread drops less than 2 mm over the 40 mm
/// between its contact and the flange root; a flange contact lies 5–25 mm deep.
pub const CLEARANCE_DEPTH_M: f64 = 5.0e-3;

/// What to build.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableOptions {
    /// Gauge, back-to-back, nominal radius and rail inclination.
    pub wheelset: Wheelset,
    /// Amplitude of the equivalent-conicity linearisation, m (default 3 mm).
    pub conicity_amplitude_m: f64,
}

impl Default for TableOptions {
    fn default() -> Self {
        Self {
            wheelset: Wheelset::default(),
            conicity_amplitude_m: DEFAULT_AMPLITUDE_M,
        }
    }
}

/// A built table, in the host's own (serialisable) view.
#[derive(Debug, Clone, PartialEq)]
pub struct BuiltTable {
    /// Where the wheel profile came from.
    pub wheel_source: String,
    /// Where the left rail's profile came from.
    pub rail_source: String,
    /// Where the right rail's profile came from (the same as `rail_source` when both rails
    /// share a profile).
    pub right_rail_source: String,
    /// The wheelset as used (validated, back-to-back resolved).
    pub wheelset: Wheelset,
    /// The grid (core's).
    pub grid: ShiftGrid,
    /// Shift of each node, m.
    pub shift_m: Vec<f64>,
    /// Rigid pose at each node.
    pub pose: Vec<WheelsetPose>,
    /// Left wheel at each node.
    pub left: Vec<ContactGeometry>,
    /// Right wheel at each node.
    pub right: Vec<ContactGeometry>,
    /// Rolling radius at the rigid contact (the point with gap 0), left minus right, m.
    pub rolling_radius_difference_m: Vec<f64>,
    /// Equivalent conicity (dimensionless) at `conicity_amplitude_m`.
    pub equivalent_conicity: f64,
    /// The amplitude of the conicity, m.
    pub conicity_amplitude_m: f64,
    /// Horizontal clearance between flange and rail with the wheelset centred, m: the
    /// smaller of the two sides'; `None` when the wheel has no flange reaching
    /// [`CLEARANCE_DEPTH_M`].
    pub flangeway_clearance_m: Option<f64>,
    /// The same clearance for each side, left then right, m (they differ when the rails'
    /// profiles do).
    pub flangeway_clearance_per_side_m: [Option<f64>; 2],
}

impl BuiltTable {
    /// The wheel's nodes.
    pub fn nodes(&self, side: Side) -> &[ContactGeometry] {
        match side {
            Side::Left => &self.left,
            Side::Right => &self.right,
        }
    }

    /// The first shift, going from zero towards the wheel's own flange (positive for the
    /// left wheel, negative for the right), at which the wheel has a flange point within
    /// the gap tolerance; `None` if it has none on that half of the grid.
    pub fn flange_point_onset_m(&self, side: Side) -> Option<f64> {
        self.first_towards_flange(side, |g| g.flange.is_some())
    }

    /// The first shift, going from zero towards the wheel's own flange, at which the
    /// flange carries the rigid contact (its gap is 0): where a rigid wheelset's flange
    /// touches the rail. `None` if it does not on that half of the grid.
    pub fn flange_contact_onset_m(&self, side: Side) -> Option<f64> {
        self.first_towards_flange(side, |g| {
            g.rigid()
                .is_some_and(|p| p.contact_angle_rad >= FLANGE_ANGLE_RAD)
        })
    }

    fn first_towards_flange(
        &self,
        side: Side,
        hit: impl Fn(&ContactGeometry) -> bool,
    ) -> Option<f64> {
        let nodes = self.nodes(side);
        let order: Vec<usize> = match side {
            Side::Left => (CENTRE..LEN).collect(),
            Side::Right => (0..=CENTRE).rev().collect(),
        };
        order
            .into_iter()
            .find(|&i| hit(&nodes[i]))
            .map(|i| self.shift_m[i])
    }

    /// The fixed-array table core consumes.
    ///
    /// # Errors
    ///
    /// [`TableError`] if a node fails core's validation (a profile far outside what the
    /// builder was made for).
    pub fn to_core(&self) -> Result<ContactTable, TableError> {
        let left = std::array::from_fn(|i| self.left[i]);
        let right = std::array::from_fn(|i| self.right[i]);
        let pose = std::array::from_fn(|i| self.pose[i]);
        ContactTable::new(self.grid, left, right, pose)
    }
}

/// Builds the table of `wheel` on two rails of the profile `rail`.
///
/// # Errors
///
/// As [`build_per_rail`].
pub fn build(
    wheel: &Profile,
    rail: &Profile,
    options: &TableOptions,
) -> Result<BuiltTable, TableBuildError> {
    build_per_rail(wheel, rail, rail, options)
}

/// Builds the table of `wheel` on a left rail of profile `left_rail` and a right rail of
/// profile `right_rail`. Each rail is placed by its own gauge face (the gauge is measured
/// between the two faces, [`Placement::new`]); each wheel's contact geometry is that of its
/// own rail; the rigid pose couples them.
///
/// # Errors
///
/// [`TableBuildError::Param`] for options out of range, [`TableBuildError::Profile`] when
/// the profiles do not cover the contact or cannot be placed, [`TableBuildError::Fit`] when
/// the wheelset does not fit the gauge (no flangeway clearance).
pub fn build_per_rail(
    wheel: &Profile,
    left_rail: &Profile,
    right_rail: &Profile,
    options: &TableOptions,
) -> Result<BuiltTable, TableBuildError> {
    let wheelset = options.wheelset.validated()?;
    let amplitude = conicity::validated_amplitude(options.conicity_amplitude_m)?;
    let pl = Placement::new(wheel, left_rail, &wheelset)?;
    // NOTE: with one profile for both rails the right placement is the left one; building
    // it again would double the sampling cost for the same numbers.
    let pr_own = if std::ptr::eq(left_rail, right_rail) || left_rail == right_rail {
        None
    } else {
        Some(Placement::new(wheel, right_rail, &wheelset)?)
    };
    let pr = pr_own.as_ref().unwrap_or(&pl);
    let grid = ShiftGrid::DEFAULT;
    let shift_m: Vec<f64> = (0..LEN).map(|i| grid.shift_m(i)).collect();
    let poses: Vec<Pose> = shift_m
        .iter()
        .map(|&s| rigid::solve(&pl, pr, s))
        .collect::<Result<_, _>>()?;
    let mut candidates = Vec::with_capacity(LEN);
    for pose in &poses {
        let l = rigid::contacts(&pl, pose.shift_m, pose.roll_rad, "left")?;
        let r = rigid::contacts(pr, -pose.shift_m, -pose.roll_rad, "right")?;
        candidates.push((l, r));
    }
    let left: Vec<ContactGeometry> = candidates.iter().map(|c| assign(&c.0)).collect();
    let right: Vec<ContactGeometry> = candidates.iter().map(|c| assign(&c.1)).collect();
    let rigid_radius = |g: &ContactGeometry| g.rigid().map_or(f64::NAN, |p| p.rolling_radius_m);
    let rolling_radius_difference_m = (0..LEN)
        .map(|i| rigid_radius(&left[i]) - rigid_radius(&right[i]))
        .collect();
    let z0 = poses[CENTRE].pivot_z_m + wheelset.wheel_radius_m * poses[CENTRE].roll_rad.cos();
    let pose = poses
        .iter()
        .map(|q| WheelsetPose {
            roll_rad: q.roll_rad,
            rise_m: q.pivot_z_m + wheelset.wheel_radius_m * q.roll_rad.cos() - z0,
        })
        .collect();
    let centre = &poses[CENTRE];
    let mirrored = Pose {
        shift_m: -centre.shift_m,
        roll_rad: -centre.roll_rad,
        pivot_z_m: centre.pivot_z_m,
    };
    let per_side = [
        flangeway_clearance(&pl, centre, &candidates[CENTRE].0),
        flangeway_clearance(pr, &mirrored, &candidates[CENTRE].1),
    ];
    for (side, (p, node, clearance)) in [
        (&pl, &left[CENTRE], per_side[0]),
        (pr, &right[CENTRE], per_side[1]),
    ]
    .into_iter()
    .enumerate()
    {
        check_fits(p, node, clearance, &wheelset, Side::BOTH[side])?;
    }
    let clearance = match per_side {
        [Some(a), Some(b)] => Some(a.min(b)),
        [a, b] => a.or(b),
    };
    let equivalent_conicity = conicity::equivalent_conicity(&pl, pr, amplitude)?;
    Ok(BuiltTable {
        wheel_source: wheel.source.clone(),
        rail_source: left_rail.source.clone(),
        right_rail_source: right_rail.source.clone(),
        wheelset,
        grid,
        shift_m,
        pose,
        left,
        right,
        rolling_radius_difference_m,
        equivalent_conicity,
        conicity_amplitude_m: amplitude,
        flangeway_clearance_m: clearance,
        flangeway_clearance_per_side_m: per_side,
    })
}

/// Refuses a wheelset too wide for the gauge on one side.
fn check_fits(
    p: &Placement,
    centred: &ContactGeometry,
    clearance: Option<f64>,
    wheelset: &Wheelset,
    side: Side,
) -> Result<(), TableBuildError> {
    // NOTE: a wheelset too wide for the gauge rests on its flange tips; its centred rigid
    // contact is then within CLEARANCE_DEPTH_M of the flange crest in radius.
    let crest = p
        .wheel
        .z_m
        .iter()
        .enumerate()
        .fold((0, f64::NEG_INFINITY), |best, (i, &z)| {
            if z > best.1 { (i, z) } else { best }
        });
    let centred_on_flange = centred.flange.is_some()
        || (crest.0 > 0
            && centred
                .rigid()
                .is_some_and(|c| p.wheel.pchip.eval(c.wheel_y_m).0 > crest.1 - CLEARANCE_DEPTH_M));
    if centred_on_flange || clearance.is_some_and(|c| c <= 0.0) {
        return Err(TableBuildError::Fit(format!(
            "the wheelset does not fit the gauge: with back-to-back {:.1} mm on gauge {:.1} mm \
             the centred wheelset {} on the {side} rail",
            wheelset.back_to_back_m.unwrap_or_default() * 1e3,
            wheelset.gauge_m * 1e3,
            match clearance {
                Some(c) if c <= 0.0 => format!("has its flange {:.2} mm into the rail", -c * 1e3),
                _ => "touches the rail with its flange".to_owned(),
            }
        )));
    }
    Ok(())
}

/// Assigns each node's candidates to the tread and flange slots of one wheel: each slot
/// takes the candidate with the smallest gap among those of its class (contact angle below
/// [`FLANGE_ANGLE_RAD`]: tread; at or above: flange), and is present when that gap is at
/// most [`FLANGE_GAP_TOLERANCE_M`]. The rule needs no state, so it is the same for both
/// wheels and in both directions of shift.
fn assign(candidates: &[Located]) -> ContactGeometry {
    let lowest = |flange: bool| {
        candidates
            .iter()
            .filter(|l| (l.point.contact_angle_rad >= FLANGE_ANGLE_RAD) == flange)
            .min_by(|a, b| a.point.gap_m.total_cmp(&b.point.gap_m))
            .map(|l| l.point)
            .filter(|p| p.gap_m <= FLANGE_GAP_TOLERANCE_M)
    };
    ContactGeometry {
        tread: lowest(false),
        flange: lowest(true),
    }
}

/// The horizontal clearance between the left flange and the left rail with the wheelset
/// centred: the smallest horizontal distance from a wheel point at least
/// [`CLEARANCE_DEPTH_M`] below the tread contact, on the flange side, to the rail surface
/// at the same height. A pure horizontal shift of the wheel by this much brings the
/// flange to the rail.
fn flangeway_clearance(p: &Placement, pose: &Pose, centre: &[Located]) -> Option<f64> {
    let tread = centre.iter().find(|l| l.point.gap_m == 0.0)?;
    let contact_z = p.rail_height_at(tread.track_y_m);
    let wheel = p.wheel_in_track(0.0, pose.roll_rad);
    let mut best: Option<f64> = None;
    for &(y, z) in &wheel {
        let z = z + pose.pivot_z_m;
        if y >= tread.track_y_m || z > contact_z - CLEARANCE_DEPTH_M {
            continue;
        }
        // The rail's gauge side at height z: its smallest y at or above z.
        let face = p
            .rail_height_m
            .iter()
            .position(|&h| h >= z)
            .map(|k| p.node_y_m(k));
        if let Some(face) = face {
            let d = face - y;
            best = Some(best.map_or(d, |b: f64| b.min(d)));
        }
    }
    best
}
