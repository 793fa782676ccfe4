//! The configuration hash: FNV-1a-64 ([`StateHasher`]) over the postcard bytes of the mode
//! and sleeper counts, the parameters and the contact table, which is everything
//! [`Simulation::new`] builds from. Two simulations with equal hashes were built from the
//! same inputs, so everything `new()` derived (track matrices, static equilibrium, contact
//! constants) is the same in both, and a snapshot needs only the evolving state.
//!
//! postcard writes `f64` as its IEEE bits, so the hash is of the bit patterns (all finite:
//! `new()` validated them). The bytes stream through a hashing postcard flavor: nothing is
//! buffered.

use postcard::ser_flavors::Flavor;

use crate::sim::{Simulation, StateHasher};

/// A postcard output that hashes instead of storing.
struct HashFlavor(StateHasher);

impl Flavor for HashFlavor {
    type Output = u64;

    fn try_extend(&mut self, data: &[u8]) -> postcard::Result<()> {
        self.0.write_bytes(data);
        Ok(())
    }

    fn try_push(&mut self, data: u8) -> postcard::Result<()> {
        self.0.write_bytes(&[data]);
        Ok(())
    }

    fn finalize(self) -> postcard::Result<u64> {
        Ok(self.0.finish())
    }
}

impl<const MODES: usize, const SUPPORTS: usize> Simulation<MODES, SUPPORTS> {
    /// A hash of the configuration: `MODES`, `SUPPORTS`, the parameters and the contact
    /// table (module docs of `sim::snapshot`). A snapshot restores only into a simulation
    /// with the same hash.
    pub fn config_hash(&self) -> u64 {
        let config = (MODES as u64, SUPPORTS as u64, &self.params, &self.table);
        // NOTE: neither the flavor nor these Serialize impls have an error path; 0 would
        // only make every restore fail with `Config`, never a panic.
        postcard::serialize_with_flavor(&config, HashFlavor(StateHasher::new())).unwrap_or(0)
    }
}
