//! serde for [`ModalVector`], by hand: serde's derives cannot size an array by a const
//! generic, so the 10·`MODES` coordinates go as one tuple in storage order (rail, field,
//! mode; [`ModalVector::flat_index`]). In postcard a tuple carries no length prefix: the
//! bytes are the coordinates' IEEE bits, little-endian, and nothing else.

use core::fmt;

use serde::de::{Error, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::state::ModalVector;

impl<const MODES: usize> Serialize for ModalVector<MODES> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(Self::LEN)?;
        for x in self.values.iter().flatten().flatten() {
            t.serialize_element(x)?;
        }
        t.end()
    }
}

impl<'de, const MODES: usize> Deserialize<'de> for ModalVector<MODES> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_tuple(Self::LEN, ModalVisitor::<MODES>)
    }
}

struct ModalVisitor<const MODES: usize>;

impl<'de, const MODES: usize> Visitor<'de> for ModalVisitor<MODES> {
    type Value = ModalVector<MODES>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} modal coordinates", ModalVector::<MODES>::LEN)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut out = ModalVector::<MODES>::ZERO;
        for (i, slot) in out.values.iter_mut().flatten().flatten().enumerate() {
            *slot = seq
                .next_element()?
                .ok_or_else(|| A::Error::invalid_length(i, &self))?;
        }
        Ok(out)
    }
}
