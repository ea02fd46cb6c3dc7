//! Repeated timing: min and median over repetitions (the machine is shared, so min is the figure
//! least disturbed by other processes).

use std::time::Instant;

/// ns per step of each repetition, sorted.
pub struct Sample(pub Vec<f64>);

impl Sample {
    pub fn min(&self) -> f64 {
        self.0[0]
    }
    pub fn median(&self) -> f64 {
        self.0[self.0.len() / 2]
    }
}

/// `reps` rounds of `body(kind, steps)` for every kind in 0..kinds, interleaved so that every
/// kind sees the same load of the (shared) machine: one sample per kind.
pub fn interleaved(
    kinds: usize,
    reps: usize,
    steps: usize,
    mut body: impl FnMut(usize, usize),
) -> Vec<Sample> {
    let mut ns = vec![Vec::with_capacity(reps); kinds];
    for _ in 0..reps {
        for (kind, ns) in ns.iter_mut().enumerate() {
            let start = Instant::now();
            body(kind, steps);
            ns.push(start.elapsed().as_nanos() as f64 / steps as f64);
        }
    }
    ns.into_iter()
        .map(|mut v| {
            v.sort_by(f64::total_cmp);
            Sample(v)
        })
        .collect()
}

/// Median of single timings of `body` in ns.
pub fn median_each(count: usize, mut body: impl FnMut() -> u128) -> f64 {
    let mut ns: Vec<u128> = (0..count).map(|_| body()).collect();
    ns.sort_unstable();
    ns[count / 2] as f64
}

/// Resident set size in bytes (/proc/self/statm, second field, in pages).
pub fn resident_bytes() -> f64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: f64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as f64
}
