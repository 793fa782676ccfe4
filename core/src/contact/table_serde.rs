//! serde for [`ContactTable`], by hand: serde's derives stop at arrays of 32, the table's
//! are [`LEN`] = 161 long.
//!
//! The table goes as one tuple: the grid, the left wheel's nodes, the right wheel's nodes,
//! then the poses, each in grid order. Deserialising validates through
//! [`ContactTable::new`], so a table read from bytes holds the same invariants as one built
//! in memory. Two uses: the snapshot's configuration hash (`sim::snapshot`) reads the table
//! through [`Serialize`], and firmware without the host's table builder embeds a table as
//! postcard bytes and reads it back with [`Deserialize`].

use crate::Side;
use core::fmt;

use serde::de::{Error, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::table::{ContactGeometry, ContactTable, LEN, ShiftGrid, WheelsetPose};

/// Elements of the tuple: the grid, two wheels' nodes and the poses.
const ELEMENTS: usize = 1 + 3 * LEN;

impl Serialize for ContactTable {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(ELEMENTS)?;
        t.serialize_element(&self.grid())?;
        for side in Side::BOTH {
            for node in self.nodes(side) {
                t.serialize_element(node)?;
            }
        }
        for pose in self.poses() {
            t.serialize_element(pose)?;
        }
        t.end()
    }
}

impl<'de> Deserialize<'de> for ContactTable {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_tuple(ELEMENTS, TableVisitor)
    }
}

struct TableVisitor;

impl TableVisitor {
    fn next<'de, T: Deserialize<'de>, A: SeqAccess<'de>>(
        &self,
        seq: &mut A,
        index: usize,
    ) -> Result<T, A::Error> {
        seq.next_element()?
            .ok_or_else(|| A::Error::invalid_length(index, self))
    }
}

impl<'de> Visitor<'de> for TableVisitor {
    type Value = ContactTable;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a contact table: a grid, 2 × {LEN} nodes and {LEN} poses"
        )
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let grid: ShiftGrid = self.next(&mut seq, 0)?;
        let empty = ContactGeometry {
            tread: None,
            flange: None,
        };
        let mut wheels = [[empty; LEN]; 2];
        for (w, nodes) in wheels.iter_mut().enumerate() {
            for (i, node) in nodes.iter_mut().enumerate() {
                *node = self.next(&mut seq, 1 + w * LEN + i)?;
            }
        }
        let mut pose = [WheelsetPose {
            roll_rad: 0.0,
            rise_m: 0.0,
        }; LEN];
        for (i, p) in pose.iter_mut().enumerate() {
            *p = self.next(&mut seq, 1 + 2 * LEN + i)?;
        }
        let [left, right] = wheels;
        ContactTable::new(grid, left, right, pose).map_err(A::Error::custom)
    }
}
