//! The rigid wheelset on the rails: the roll and height at which both wheels touch, and
//! the contact points (local minima of the gap function) at that pose.

use railslip_core::contact::table::ContactPoint;

use super::ProfileError;
use super::placement::{Gap, Placement};

/// Bisection bracket for the roll, rad. A wheel climbing its whole 28 mm flange rolls the
/// wheelset by about 0.03 rad; 0.1 rad is far outside anything a table can contain.
pub const ROLL_BRACKET_RAD: f64 = 0.1;
/// Bisection steps on the roll: the bracket shrinks to 0.2 rad / 2^52 ≈ 4e-17 rad, below
/// the rounding of the roll itself, so the count is fixed and the result deterministic.
pub const ROLL_BISECTIONS: usize = 52;
/// A local minimum of the gap counts only if the gap rises at least this much on both
/// sides before it falls below it again: 1 µm.
///
/// SOURCE: railslip's choice. Far above the ripple (a few nm) that sampling two nearly
/// conformal profiles leaves in the gap function, far below any real second contact, whose
/// hump between the two points is a tenth of a millimetre or more.
pub const MIN_PROMINENCE_M: f64 = 1.0e-6;
/// Half-width, in grid nodes, of the least-squares parabola that refines a minimum:
/// ±5 nodes = ±0.5 mm.
const REFINE_HALF_NODES: usize = 5;

/// The rigid pose at one shift: roll about the pivot and the pivot's height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// The wheelset shift, m (positive left).
    pub shift_m: f64,
    /// Roll, rad (positive: left wheel up).
    pub roll_rad: f64,
    /// Height of the pivot (nominal contact level) at which the gaps' minimum is zero, m.
    pub pivot_z_m: f64,
}

/// One local minimum of a gap function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Minimum {
    /// Track y of the minimum (for the left wheel: positive outwards), m.
    pub y_m: f64,
    /// The gap there, for the pivot at height 0, m.
    pub g_m: f64,
    /// Whether it is the global minimum.
    pub global: bool,
}

/// The least-squares parabola through the nodes around `k`: (fractional node, value).
fn refine(g: &[f64], k: usize) -> (f64, f64) {
    let lo = k.saturating_sub(REFINE_HALF_NODES);
    let hi = (k + REFINE_HALF_NODES).min(g.len() - 1);
    if hi - lo < 2 {
        return (k as f64, g[k]);
    }
    // Fit g = a + b·x + c·x², x = node − k.
    let (mut s0, mut s1, mut s2, mut s3, mut s4) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let (mut t0, mut t1, mut t2) = (0.0, 0.0, 0.0);
    for (i, &v) in g.iter().enumerate().take(hi + 1).skip(lo) {
        let x = i as f64 - k as f64;
        let x2 = x * x;
        s0 += 1.0;
        s1 += x;
        s2 += x2;
        s3 += x2 * x;
        s4 += x2 * x2;
        t0 += v;
        t1 += v * x;
        t2 += v * x2;
    }
    // Cramer's rule on the 3×3 normal equations.
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let a = [[s0, s1, s2], [s1, s2, s3], [s2, s3, s4]];
    let d = det(a);
    if d.abs() < 1e-300 {
        return (k as f64, g[k]);
    }
    let ca = det([[t0, s1, s2], [t1, s2, s3], [t2, s3, s4]]) / d;
    let cb = det([[s0, t0, s2], [s1, t1, s3], [s2, t2, s4]]) / d;
    let cc = det([[s0, s1, t0], [s1, s2, t1], [s2, s3, t2]]) / d;
    if cc <= 0.0 {
        return (k as f64, g[k]);
    }
    let x = (-cb / (2.0 * cc)).clamp(-1.0, 1.0);
    let v = (ca + cb * x + cc * x * x).min(g[k]);
    (k as f64 + x, v)
}

/// The smallest gap, refined; `None` for an empty gap function.
fn min_gap(gap: &Gap) -> Option<f64> {
    let k = argmin(&gap.g_m)?;
    Some(refine(&gap.g_m, k).1)
}

fn argmin(g: &[f64]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, &v) in g.iter().enumerate() {
        if best.is_none_or(|b| v < g[b]) {
            best = Some(i);
        }
    }
    best
}

/// Solves the rigid pose at `shift_m`: the roll at which the left and right wheels' lowest
/// gaps are equal (fixed-count bisection), then the height that makes them zero. `left`
/// and `right` are the two wheel–rail placements; both are computed in the left wheel's
/// frame, the right one mirrored (shift and roll negated), so a wheelset on two equal rails
/// passes the same placement twice.
///
/// # Errors
///
/// [`ProfileError`] (on the wheel) when the wheel does not overlap its rail, or when the
/// roll bracket does not hold a solution.
pub fn solve(left: &Placement, right: &Placement, shift_m: f64) -> Result<Pose, ProfileError> {
    let no_overlap = || ProfileError {
        path: left.wheel_source.clone(),
        line: None,
        message: format!(
            "at shift {:+.2} mm the wheel does not lie over the rail profile",
            shift_m * 1e3
        ),
    };
    let left_gap = |roll: f64| min_gap(&left.gap(shift_m, roll)).ok_or_else(no_overlap);
    // NOTE: the right wheel is the left one mirrored: shift and roll negated.
    let right_gap = |roll: f64| min_gap(&right.gap(-shift_m, -roll)).ok_or_else(no_overlap);
    let diff = |roll: f64| -> Result<f64, ProfileError> { Ok(left_gap(roll)? - right_gap(roll)?) };
    let (mut lo, mut hi) = (-ROLL_BRACKET_RAD, ROLL_BRACKET_RAD);
    if diff(lo)? >= 0.0 || diff(hi)? <= 0.0 {
        return Err(ProfileError {
            path: left.wheel_source.clone(),
            line: None,
            message: format!(
                "at shift {:+.2} mm no roll within ±{ROLL_BRACKET_RAD} rad puts both wheels on the rails",
                shift_m * 1e3
            ),
        });
    }
    for _ in 0..ROLL_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        let d = diff(mid)?;
        if d == 0.0 {
            lo = mid;
            hi = mid;
            break;
        }
        if d < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let roll_rad = 0.5 * (lo + hi);
    Ok(Pose {
        shift_m,
        roll_rad,
        pivot_z_m: -left_gap(roll_rad)?,
    })
}

/// The prominent local minima of a gap function, left to right (by track y).
pub fn minima(p: &Placement, gap: &Gap) -> Vec<Minimum> {
    let g = &gap.g_m;
    let n = g.len();
    let Some(global) = argmin(g) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for k in 0..n {
        let left_ok = k == 0 || g[k] < g[k - 1];
        let right_ok = k + 1 == n || g[k] <= g[k + 1];
        if !(left_ok && right_ok) {
            continue;
        }
        if k != global && !(prominent(g, k, true) && prominent(g, k, false)) {
            continue;
        }
        // Minima at the ends of the overlap are edges, not contacts, unless global (the
        // caller rejects that case).
        if k != global && (k == 0 || k + 1 == n) {
            continue;
        }
        let (x, v) = refine(g, k);
        out.push(Minimum {
            y_m: p.node_y_m(gap.first) + x * super::profile::SAMPLE_STEP_M,
            g_m: v,
            global: k == global,
        });
    }
    out
}

/// Whether the gap rises by [`MIN_PROMINENCE_M`] from node `k` in one direction before it
/// drops below `g[k]` (or the end is reached).
fn prominent(g: &[f64], k: usize, leftwards: bool) -> bool {
    let mut peak = g[k];
    let mut i = k;
    loop {
        if leftwards {
            if i == 0 {
                break;
            }
            i -= 1;
        } else {
            if i + 1 == g.len() {
                break;
            }
            i += 1;
        }
        if g[i] < g[k] {
            break;
        }
        peak = peak.max(g[i]);
        if peak - g[k] >= MIN_PROMINENCE_M {
            return true;
        }
    }
    peak - g[k] >= MIN_PROMINENCE_M
}

/// A located contact point: its geometry and its track y (for tracking).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located {
    /// The geometry; `gap_m` is relative to the side's lowest point.
    pub point: ContactPoint,
    /// Track y of the point (left-wheel frame), m.
    pub track_y_m: f64,
}

/// The contact candidates of the left wheel at `shift_m`, `roll_rad` (the right wheel:
/// call with both negated), left to right.
///
/// # Errors
///
/// [`ProfileError`] when the lowest gap lies at the edge of a profile, i.e. the profiles
/// do not cover the contact.
pub fn contacts(
    p: &Placement,
    shift_m: f64,
    roll_rad: f64,
    side: &str,
) -> Result<Vec<Located>, ProfileError> {
    let gap = p.gap(shift_m, roll_rad);
    let mins = minima(p, &gap);
    let lowest = mins.iter().find(|m| m.global).copied();
    let Some(lowest) = lowest else {
        return Err(ProfileError {
            path: p.wheel_source.clone(),
            line: None,
            message: format!(
                "at shift {:+.2} mm the {side} wheel does not lie over the rail",
                shift_m * 1e3
            ),
        });
    };
    let first_y = p.node_y_m(gap.first);
    let last_y = p.node_y_m(gap.first + gap.g_m.len().saturating_sub(1));
    let step = super::profile::SAMPLE_STEP_M;
    if lowest.y_m <= first_y + 0.5 * step || lowest.y_m >= last_y - 0.5 * step {
        // Which profile ends there: the rail's grid covers the rail exactly.
        let at_rail_edge = gap.first == 0 && lowest.y_m <= first_y + 0.5 * step
            || gap.first + gap.g_m.len() == p.rail_height_m.len()
                && lowest.y_m >= last_y - 0.5 * step;
        let (path, frame_y) = if at_rail_edge {
            (
                &p.rail_source,
                p.rail_y_of(lowest.y_m, p.rail_height_at(lowest.y_m)),
            )
        } else {
            (
                &p.wheel_source,
                p.wheel_y_of(
                    lowest.y_m,
                    p.rail_height_at(lowest.y_m) + lowest.g_m,
                    shift_m,
                    roll_rad,
                ),
            )
        };
        return Err(ProfileError {
            path: path.clone(),
            line: None,
            message: format!(
                "at wheelset shift {:+.2} mm the {side} wheel's contact falls on the end of the profile \
                 (y = {:.2} mm); extend the profile to cover the contact region",
                shift_m * 1e3,
                frame_y * 1e3
            ),
        });
    }
    // NOTE: gaps are measured from the smallest *refined* minimum, not from the global
    // node's: where two points are nearly level (the onset of two-point contact), the
    // parabola can put the other one a few nm lower, and a negative gap is one core
    // refuses.
    let datum = mins.iter().map(|m| m.g_m).fold(lowest.g_m, f64::min);
    Ok(mins
        .iter()
        .map(|m| locate(p, m, datum, shift_m, roll_rad))
        .collect())
}

/// The geometry of a minimum.
fn locate(p: &Placement, m: &Minimum, lowest_g_m: f64, shift_m: f64, roll_rad: f64) -> Located {
    let rail_z = p.rail_height_at(m.y_m);
    let wheel_z = rail_z + m.g_m;
    let rail_y_m = p.rail_y_of(m.y_m, rail_z);
    let wheel_y_m = p.wheel_y_of(m.y_m, wheel_z, shift_m, roll_rad);
    let (radius_offset, _) = p.wheel.pchip.eval(wheel_y_m);
    let (wheel_angle, wheel_k) = p.wheel.tangent_and_curvature(wheel_y_m);
    let (_, rail_k) = p.rail.tangent_and_curvature(rail_y_m);
    Located {
        point: ContactPoint {
            rolling_radius_m: p.wheel_radius_m + radius_offset,
            // The wheel surface hangs below the axle: its track-frame slope is the
            // profile's, negated, turned by the roll.
            contact_angle_rad: -wheel_angle + roll_rad,
            wheel_curvature_per_m: wheel_k,
            rail_curvature_per_m: rail_k,
            wheel_y_m,
            rail_y_m,
            gap_m: m.g_m - lowest_g_m,
        },
        track_y_m: m.y_m,
    }
}
