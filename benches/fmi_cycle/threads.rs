//! Throughput on two threads (issue 13): instances of one FMU, each stepped by its own thread,
//! against one instance on one thread, in the same run. FMI 2.0 lets every instance be used
//! from any thread; the FMU's shared state (the registry of live instances, the logger) must not
//! serialise them.
//!
//! Each worker is pinned to a CPU of its own (thread k to the k-th CPU the process may use), so
//! the scheduler does not stack both on one vCPU. A virtual machine's second vCPU is not always
//! there, though: every repetition also times a control, a plain arithmetic loop that shares
//! nothing and runs as long as the FMU's cycles, on one and on two threads. Its speed-up is the most the machine gave at that moment;
//! the FMU's speed-up is only conclusive where the control's reaches the target.

use std::hint::black_box;
use std::sync::Barrier;
use std::time::Instant;

use crate::cycle::{Master, DT};
use crate::fmu::Fmu;
use crate::timing::Sample;

/// The CPUs this process may run on, in order (empty if they cannot be read).
fn allowed_cpus() -> Vec<usize> {
    // SAFETY: `set` is a plain bit set, zero-initialised, of the size passed; pid 0 is the
    // calling thread.
    unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        if libc::sched_getaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &mut set) != 0 {
            return Vec::new();
        }
        (0..libc::CPU_SETSIZE as usize)
            .filter(|&cpu| libc::CPU_ISSET(cpu, &set))
            .collect()
    }
}

/// Pins the calling thread to `cpu` (best effort: an unpinned thread still measures).
fn pin(cpu: Option<usize>) {
    let Some(cpu) = cpu else { return };
    // SAFETY: as in `allowed_cpus`; CPU_SET writes a bit below CPU_SETSIZE (`cpu` came from
    // `allowed_cpus`).
    unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        libc::CPU_SET(cpu, &mut set);
        libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &set);
    }
}

/// ns of wall time for `threads` threads, thread k pinned to `cpus[k]`, each making a worker
/// of its own (`make`, before the clock starts) and running `steps` of it (`run`).
fn wall_ns<W>(
    threads: usize,
    cpus: &[usize],
    steps: usize,
    make: impl Fn() -> W + Sync,
    run: impl Fn(&mut W, usize) + Sync,
) -> f64 {
    let ready = Barrier::new(threads + 1);
    let done = Barrier::new(threads + 1);
    std::thread::scope(|scope| {
        for k in 0..threads {
            let (ready, done, make, run) = (&ready, &done, &make, &run);
            scope.spawn(move || {
                pin(cpus.get(k).copied());
                let mut worker = make();
                ready.wait();
                run(&mut worker, steps);
                done.wait();
            });
        }
        ready.wait();
        let start = Instant::now();
        done.wait();
        start.elapsed().as_nanos() as f64
    })
}

/// The control: `steps` rounds of a short dependent arithmetic chain in registers, sharing
/// nothing with the other thread.
fn spin(state: &mut u64, steps: usize) {
    let mut x = *state;
    for _ in 0..steps {
        for _ in 0..64 {
            // xorshift64
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
        }
        x = black_box(x);
    }
    *state = x;
}

/// Wall ns per cycle on one thread and on two (each thread `steps` cycles), and the same for
/// the control loop run as long, `reps` runs of each, interleaved.
pub struct Scaling {
    pub one: Sample,
    pub two: Sample,
    pub control_one: Sample,
    pub control_two: Sample,
}

impl Scaling {
    /// Steps per second on two threads over steps per second on one (mins of the same run).
    pub fn speedup(&self) -> f64 {
        2.0 * self.one.min() / self.two.min()
    }

    /// The control loop's speed-up in the same run: what the machine gave two threads.
    pub fn control_speedup(&self) -> f64 {
        2.0 * self.control_one.min() / self.control_two.min()
    }
}

fn sorted(mut v: Vec<f64>) -> Sample {
    v.sort_by(f64::total_cmp);
    Sample(v)
}

pub fn measure(fmu: &Fmu, steps: usize, reps: usize) -> Scaling {
    let cpus = allowed_cpus();
    let cycles = |threads| {
        let make = || {
            let mut master = Master::new(fmu);
            master.cycles(100, |_| DT);
            master
        };
        wall_ns(threads, &cpus, steps, make, |m, n| m.cycles(n, |_| DT)) / steps as f64
    };
    // The control runs as long as the FMU's run (exposed to the same hiccups): its rounds
    // scaled by one round's time against one cycle's, both on one thread.
    let fmu_ns = cycles(1);
    let round_ns = wall_ns(1, &cpus, 100_000, || 0x9e37_79b9_u64, spin) / 1e5;
    let rounds = ((steps as f64 * fmu_ns / round_ns) as usize).max(1000);
    let control =
        |threads| wall_ns(threads, &cpus, rounds, || 0x9e37_79b9_u64, spin) / steps as f64;
    let mut v: [Vec<f64>; 4] = Default::default();
    for _ in 0..reps {
        v[0].push(cycles(1));
        v[1].push(cycles(2));
        v[2].push(control(1));
        v[3].push(control(2));
    }
    let [one, two, control_one, control_two] = v.map(sorted);
    Scaling {
        one,
        two,
        control_one,
        control_two,
    }
}
