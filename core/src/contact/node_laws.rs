//! Hertz and Kalker constants for every contact-table node, precomputed at construction.
//!
//! The contact ellipse's shape depends only on the curvatures at the contact point, which
//! the table fixes per node; only its size depends on the load. So per node and point we
//! keep the Hertz approach constant G (δ = G·N^{2/3}), the semi-axis constants
//! a = c_a·N^{1/3}, b = c_b·N^{1/3} (Johnson 1985, §4.2) and Kalker's coefficients at that
//! a/b. The step interpolates them linearly with the same (node, fraction) as the geometry,
//! instead of solving the Hertz eccentricity equation (about 2 µs per contact) every step.
//!
//! A node whose curvatures are conformal (B ≤ 0: a hollow tread wrapped round the rail)
//! is outside Hertz theory. Its lateral relative curvature is floored at
//! [`MIN_LATERAL_RELATIVE_PER_M`], which keeps the ellipse finite and long laterally.

use super::hertz::{Curvatures, Elastic, HertzContact};
use super::kalker::KalkerCoefficients;
use super::table::{ContactPoint, ContactTable, FLANGE, LEN, TREAD};
use crate::ParamError;
use crate::Side;

/// Floor on the lateral relative curvature B = ½(κ_wheel + κ_rail), 1/m: the conformity of
/// a 2 m relative radius. Calibrated: below it Hertz's half-space assumption fails anyway,
/// and the floor only touches worn-profile nodes in near-conformal contact.
pub const MIN_LATERAL_RELATIVE_PER_M: f64 = 0.25;

/// The load-independent contact constants of one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLaw {
    /// Hertz approach constant G in δ = G·N^{2/3}, m/N^{2/3}.
    pub approach_m_per_n23: f64,
    /// a = c_a·N^{1/3} (rolling direction), m/N^{1/3}.
    pub a_m_per_n13: f64,
    /// b = c_b·N^{1/3} (lateral), m/N^{1/3}.
    pub b_m_per_n13: f64,
    /// Kalker's coefficients at this a/b and the steel's ν.
    pub kalker: KalkerCoefficients,
}

impl PointLaw {
    const ZERO: Self = Self {
        approach_m_per_n23: 0.0,
        a_m_per_n13: 0.0,
        b_m_per_n13: 0.0,
        kalker: KalkerCoefficients {
            c11: 0.0,
            c22: 0.0,
            c23: 0.0,
            c33: 0.0,
        },
    };

    fn of(point: &ContactPoint, elastic: Elastic) -> Result<Self, ParamError> {
        let mut c = Curvatures {
            wheel_rolling_per_m: 1.0 / point.rolling_radius_m,
            wheel_transverse_per_m: point.wheel_curvature_per_m,
            rail_transverse_per_m: point.rail_curvature_per_m,
        };
        let lateral = c.lateral_relative_per_m();
        if lateral < MIN_LATERAL_RELATIVE_PER_M {
            c.wheel_transverse_per_m += 2.0 * (MIN_LATERAL_RELATIVE_PER_M - lateral);
        }
        let hertz = HertzContact::new(c, elastic)?;
        // Semi-axes scale as N^{1/3}: evaluate at 1 N.
        let unit = hertz.ellipse(1.0);
        Ok(Self {
            approach_m_per_n23: hertz.approach_constant_m_per_n23(),
            a_m_per_n13: unit.a_m,
            b_m_per_n13: unit.b_m,
            kalker: KalkerCoefficients::new(unit.a_m / unit.b_m, elastic.poisson)?,
        })
    }

    fn lerp(a: &Self, b: &Self, t: f64) -> Self {
        let l = |x: f64, y: f64| x + t * (y - x);
        Self {
            approach_m_per_n23: l(a.approach_m_per_n23, b.approach_m_per_n23),
            a_m_per_n13: l(a.a_m_per_n13, b.a_m_per_n13),
            b_m_per_n13: l(a.b_m_per_n13, b.b_m_per_n13),
            kalker: KalkerCoefficients {
                c11: l(a.kalker.c11, b.kalker.c11),
                c22: l(a.kalker.c22, b.kalker.c22),
                c23: l(a.kalker.c23, b.kalker.c23),
                c33: l(a.kalker.c33, b.kalker.c33),
            },
        }
    }
}

/// Per side, node and point, the [`PointLaw`]. Where a point is absent at a node, the law
/// of the nearest node that has it stands in, so interpolation next to a point that fades
/// in or out uses its real shape.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactLaws {
    laws: [[[PointLaw; 2]; LEN]; 2],
}

impl ContactLaws {
    /// Precomputes the laws of every node of `table`.
    ///
    /// # Errors
    ///
    /// A [`ParamError`] from Hertz or Kalker for a node whose geometry they reject (a
    /// non-positive rolling radius cannot occur: the table rejects it).
    pub fn new(table: &ContactTable, elastic: Elastic) -> Result<Self, ParamError> {
        let mut laws = [[[PointLaw::ZERO; 2]; LEN]; 2];
        for (side_laws, side) in laws.iter_mut().zip(Side::BOTH) {
            let nodes = table.nodes(side);
            for slot in [TREAD, FLANGE] {
                let point = |i: usize| {
                    if slot == TREAD {
                        nodes[i].tread
                    } else {
                        nodes[i].flange
                    }
                };
                let mut present = [false; LEN];
                for i in 0..LEN {
                    if let Some(p) = point(i) {
                        side_laws[i][slot] = PointLaw::of(&p, elastic)?;
                        present[i] = true;
                    }
                }
                fill_absent(side_laws, slot, &present);
            }
        }
        Ok(Self { laws })
    }

    /// The smallest Hertz approach constant G of any point of any node, m/N^{2/3}: the
    /// stiffest contact the table can put under a wheel (a flange point, on a worn-shape
    /// profile, is several times stiffer than the tread at the centre).
    pub fn stiffest_approach_m_per_n23(&self) -> f64 {
        self.laws
            .iter()
            .flatten()
            .flatten()
            .map(|l| l.approach_m_per_n23)
            .filter(|&g| g > 0.0)
            .fold(f64::INFINITY, f64::min)
    }

    /// The laws of `side`'s two points at node interval `i` and fraction `t`, as returned
    /// by [`ContactTable::locate`].
    pub fn at(&self, side: Side, i: usize, t: f64) -> [PointLaw; 2] {
        let nodes = &self.laws[side_index(side)];
        let (a, b) = (&nodes[i], &nodes[(i + 1).min(LEN - 1)]);
        [
            PointLaw::lerp(&a[TREAD], &b[TREAD], t),
            PointLaw::lerp(&a[FLANGE], &b[FLANGE], t),
        ]
    }
}

const fn side_index(side: Side) -> usize {
    match side {
        Side::Left => 0,
        Side::Right => 1,
    }
}

/// Copies the nearest present node's law into each absent node of `slot`.
fn fill_absent(laws: &mut [[PointLaw; 2]; LEN], slot: usize, present: &[bool; LEN]) {
    let mut nearest = [usize::MAX; LEN];
    let mut last = usize::MAX;
    for i in 0..LEN {
        if present[i] {
            last = i;
        }
        nearest[i] = last;
    }
    let mut next = usize::MAX;
    for i in (0..LEN).rev() {
        if present[i] {
            next = i;
        }
        let from_left = nearest[i];
        let pick = match (from_left, next) {
            (usize::MAX, n) => n,
            (l, usize::MAX) => l,
            (l, n) => {
                if i - l <= n - i {
                    l
                } else {
                    n
                }
            }
        };
        if pick != usize::MAX && !present[i] {
            laws[i][slot] = laws[pick][slot];
        }
    }
}
