//! The live instances of this binary: the addresses `fmi2Instantiate` returned, each with the
//! marker of the model it belongs to (`ModelDescription::marker`, from the GUID).
//!
//! Every FMI call looks its component up here before touching it, so NULL, a freed instance, a
//! forged pointer and an instance of another model are refused without reading their memory.
//!
//! The lookup is the hot path of every call, so it takes no lock and writes nothing: the first
//! `FAST_SLOTS` instances live in a fixed table of atomics, searched in one cache line (a
//! window of `WINDOW` slots chosen by a hash of the address). Instances that find their window
//! full go to a map behind a lock, searched only when it is not empty. Inserts and removes take
//! the lock, so they are ordered with each other; a lookup sees an insert that happened before
//! it (the master got the address from fmi2Instantiate, which synchronises).

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard};

/// Slots of the lock-free table (8 bytes of address and 8 of marker each).
const FAST_SLOTS: usize = 1024;
/// Slots searched per address: one 64-byte cache line of addresses.
const WINDOW: usize = 8;

/// Hashes an address: Fibonacci multiplication, enough for distinct heap addresses.
#[derive(Default)]
pub struct AddressHasher(u64);

impl Hasher for AddressHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 = (self.0 ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    fn write_usize(&mut self, address: usize) {
        self.0 = fibonacci(address);
    }
}

#[inline(always)]
fn fibonacci(address: usize) -> u64 {
    (address as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
}

/// The first slot of the window of `address`.
#[inline(always)]
fn window(address: usize) -> usize {
    let windows = (FAST_SLOTS / WINDOW) as u64;
    // The high bits of the product are the well mixed ones.
    let w = (fibonacci(address) >> 32) % windows;
    w as usize * WINDOW
}

/// Addresses (0: free) and markers of the lock-free table, aligned so that a window is one
/// cache line.
#[repr(C, align(64))]
struct Table {
    addresses: [AtomicUsize; FAST_SLOTS],
    markers: [AtomicU64; FAST_SLOTS],
}

static TABLE: Table = Table {
    addresses: [const { AtomicUsize::new(0) }; FAST_SLOTS],
    markers: [const { AtomicU64::new(0) }; FAST_SLOTS],
};

type Live = HashMap<usize, u64, BuildHasherDefault<AddressHasher>>;

/// The instances that did not fit the table, and the lock of every insert and remove.
static OVERFLOW: Mutex<Option<Live>> = Mutex::new(None);
/// How many instances `OVERFLOW` holds (a lookup reads the map only when it is not 0).
static OVERFLOWED: AtomicUsize = AtomicUsize::new(0);

/// The map, even if a thread panicked while holding the lock (the map is never left half
/// updated: every operation is one insert, lookup or remove).
fn overflow() -> MutexGuard<'static, Option<Live>> {
    OVERFLOW
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Records a new instance of the model with `marker` at `address` (not 0).
pub fn insert(address: usize, marker: u64) {
    let mut guard = overflow();
    let base = window(address);
    for slot in base..base + WINDOW {
        if TABLE.addresses[slot].load(Ordering::Relaxed) == 0 {
            // The marker first: a lookup that sees the address sees its marker.
            TABLE.markers[slot].store(marker, Ordering::Relaxed);
            TABLE.addresses[slot].store(address, Ordering::Release);
            return;
        }
    }
    guard
        .get_or_insert_with(Live::default)
        .insert(address, marker);
    OVERFLOWED.fetch_add(1, Ordering::Release);
}

/// Whether `address` is a live instance of the model with `marker`.
#[inline(always)]
pub fn is_live(address: usize, marker: u64) -> bool {
    if address == 0 {
        return false;
    }
    let base = window(address);
    for slot in base..base + WINDOW {
        if TABLE.addresses[slot].load(Ordering::Acquire) == address {
            return TABLE.markers[slot].load(Ordering::Relaxed) == marker;
        }
    }
    OVERFLOWED.load(Ordering::Acquire) != 0 && in_overflow(address, marker)
}

/// The lookup in the map of the instances beyond the table (cold: only masters with more than
/// about a thousand live instances get there).
#[cold]
#[inline(never)]
fn in_overflow(address: usize, marker: u64) -> bool {
    overflow()
        .as_ref()
        .and_then(|map| map.get(&address))
        .is_some_and(|m| *m == marker)
}

/// Forgets `address` if it is a live instance of the model with `marker`; true if it was.
pub fn remove(address: usize, marker: u64) -> bool {
    let mut guard = overflow();
    if address == 0 {
        return false;
    }
    let base = window(address);
    for slot in base..base + WINDOW {
        if TABLE.addresses[slot].load(Ordering::Relaxed) == address {
            if TABLE.markers[slot].load(Ordering::Relaxed) != marker {
                return false;
            }
            TABLE.addresses[slot].store(0, Ordering::Release);
            return true;
        }
    }
    let Some(map) = guard.as_mut() else {
        return false;
    };
    if map.get(&address) != Some(&marker) {
        return false;
    }
    map.remove(&address);
    OVERFLOWED.fetch_sub(1, Ordering::Release);
    if map.is_empty() {
        // No instance left there: release the map, so that a master that unloads the binary
        // after freeing its instances (dlclose) leaves no heap block behind.
        *guard = None;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An address is live for its own marker only, and only until removed.
    #[test]
    fn lookups_follow_inserts_and_removes() {
        let (a, b) = (0x1000_usize, 0x2000_usize);
        insert(a, 7);
        insert(b, 9);
        assert!(is_live(a, 7) && is_live(b, 9));
        assert!(!is_live(a, 9) && !is_live(b, 7) && !is_live(0x3000, 7));
        assert!(!is_live(0, 7) && !remove(0, 7));
        assert!(!remove(a, 9), "another model's marker removes nothing");
        assert!(remove(a, 7));
        assert!(!is_live(a, 7) && !remove(a, 7));
        assert!(remove(b, 9));
    }

    /// Far more instances than the table holds, many in one window: every one is found with
    /// its marker until removed, in the table or in the overflow map. (Other tests of the
    /// process run at the same time, so the counts are not checked to return to 0.)
    #[test]
    fn instances_beyond_the_table_go_to_the_overflow_map() {
        // Addresses of one window (same hash window) and many others, away from the other
        // test's addresses.
        let same: Vec<usize> = (1..20_000usize)
            .map(|k| 0x7000_0000 + 16 * k)
            .filter(|a| window(*a) == window(0x7000_0010))
            .take(3 * WINDOW)
            .collect();
        assert_eq!(same.len(), 3 * WINDOW);
        let many: Vec<usize> = (0..3 * FAST_SLOTS).map(|k| 0x9000_0000 + 48 * k).collect();
        let all: Vec<usize> = same.iter().chain(&many).copied().collect();
        for (k, a) in all.iter().enumerate() {
            insert(*a, 100 + k as u64 % 3);
        }
        assert!(OVERFLOWED.load(Ordering::Relaxed) >= 2 * WINDOW);
        for (k, a) in all.iter().enumerate() {
            let marker = 100 + k as u64 % 3;
            assert!(is_live(*a, marker) && !is_live(*a, marker + 1), "{a:#x}");
        }
        for (k, a) in all.iter().enumerate() {
            assert!(remove(*a, 100 + k as u64 % 3));
            assert!(!is_live(*a, 100 + k as u64 % 3));
        }
    }
}
