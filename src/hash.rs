//! One fixed hash function for the crate's internal hash maps and sets.
//!
//! The maps of the arrangements, views and scene checks are keyed by small integers, exact
//! rationals and polynomials of the crate's own computations, never by outside input that
//! could be chosen to collide, so they need neither std's per-process random keys nor
//! SipHash's strength. A fixed multiplicative hash (the `FxHash` of the Rust compiler, one
//! rotate, xor and multiply per word) is several times faster on such keys, and being the
//! same in every run it makes the work done — the instructions counted in the benchmarks
//! (`docs/bench/incremental.md`) — the same in every run, where std's random keys change the
//! maps' orders and collisions. Results never depend on a map's order: every map here is
//! read by key, or its contents sorted before use.
//!
//! Maps in public fields (e.g. `visibility::View::edge_front`) keep std's hasher.

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

/// The multiplier of `FxHash` (from the golden ratio, odd).
const SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

/// The `FxHash` hasher: `h ← (rotl(h, 5) ⊕ w) · SEED` for every 64-bit word `w` written.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct FxHasher {
    hash: u64,
}

impl FxHasher {
    fn add(&mut self, w: u64) {
        self.hash = (self.hash.rotate_left(5) ^ w).wrapping_mul(SEED);
    }
}

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            self.add(u64::from_le_bytes(c.try_into().expect("8 bytes")));
        }
        let rest = chunks.remainder();
        if !rest.is_empty() {
            let mut w = [0u8; 8];
            w[..rest.len()].copy_from_slice(rest);
            self.add(u64::from_le_bytes(w)); // slices' `Hash` writes their length first
        }
    }

    fn write_u8(&mut self, i: u8) {
        self.add(i as u64);
    }

    fn write_u16(&mut self, i: u16) {
        self.add(i as u64);
    }

    fn write_u32(&mut self, i: u32) {
        self.add(i as u64);
    }

    fn write_u64(&mut self, i: u64) {
        self.add(i);
    }

    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }

    fn finish(&self) -> u64 {
        self.hash
    }
}

/// A hash map with [`FxHasher`].
pub(crate) type FxHashMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;

/// A hash set with [`FxHasher`].
pub(crate) type FxHashSet<K> = HashSet<K, BuildHasherDefault<FxHasher>>;

#[cfg(test)]
mod tests {
    use super::*;
    use std::hash::{BuildHasher, Hash};

    fn hash_of<T: Hash + ?Sized>(x: &T) -> u64 {
        BuildHasherDefault::<FxHasher>::default().hash_one(x)
    }

    #[test]
    fn one_word_by_hand() {
        // (rotl(0, 5) ^ 1) * SEED = SEED
        let mut h = FxHasher::default();
        h.write_u64(1);
        assert_eq!(h.finish(), SEED);
        // then (rotl(SEED, 5) ^ 2) * SEED, wrapping
        h.write_u64(2);
        assert_eq!(h.finish(), (SEED.rotate_left(5) ^ 2).wrapping_mul(SEED));
    }

    #[test]
    fn the_same_in_every_run_and_apart_on_near_keys() {
        // fixed: no per-process keys
        assert_eq!(hash_of(&(3usize, 4usize)), hash_of(&(3usize, 4usize)));
        // slices of zeros of each length hash apart (their length is hashed first)
        let mut seen = std::collections::BTreeSet::new();
        for n in 0..=17 {
            assert!(
                seen.insert(hash_of(&vec![0u8; n][..])),
                "{n} zero bytes collide"
            );
        }
        // small pairs, as the maps' keys are: no collision among 64 × 64
        let mut pairs = FxHashSet::default();
        for i in 0..64usize {
            for j in 0..64usize {
                assert!(pairs.insert(hash_of(&(i, j))));
            }
        }
    }
}
