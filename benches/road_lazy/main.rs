//! Lazy random road: cost per metre and memory over 100 m and over 100 km (issue 9).
//!
//! Drives two axles (2.66 m apart) on two tracks over an ISO class C road at 20 m/s with a
//! 0.5 ms communication step (1 cm of road per step), evaluating all four wheels at each step,
//! and reports the time per metre, the bytes of road samples held (`RandomRoad::cache_bytes`)
//! and the resident memory before and after. Run with
//! `cargo bench --bench road_lazy`.

use std::time::Instant;

use ride_comfort::road::{
    ClassLevel, Drive, Profile, RandomRoad, RandomRoadSpec, RoadClass, SpatialBand,
};

/// Resident set size [MB] from /proc/self/statm (Linux), or NaN elsewhere.
fn resident_mb() -> f64 {
    let pages = std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|s| s.split_whitespace().nth(1)?.parse::<f64>().ok());
    pages.map_or(f64::NAN, |p| p * 4096.0 / 1e6)
}

fn drive(length: f64) -> (f64, f64, f64, usize) {
    let road = RandomRoad::new(RandomRoadSpec {
        spectrum: RoadClass::C.spectrum(ClassLevel::Mean).unwrap(),
        band: SpatialBand::default(),
        seed: 1,
        track_width: 1.5,
    })
    .unwrap();
    let mut drive = Drive::new(Profile::Random(Box::new(road)), [0.0, 2.66, 0.0, 0.0], 1.5);
    let (speed, dt) = (20.0, 5e-4);
    let steps = (length / (speed * dt)) as usize;
    let before = resident_mb();
    let start = Instant::now();
    let mut sum = 0.0;
    for _ in 0..steps {
        drive.advance(speed, 0.0, dt).unwrap();
        for axle in 0..2 {
            let [left, right] = drive.wheels(axle);
            sum += left.value() + right.value();
        }
    }
    let seconds = start.elapsed().as_secs_f64();
    std::hint::black_box(sum);
    let bytes = match &drive.profile {
        Profile::Random(road) => road.cache_bytes().0,
        _ => 0,
    };
    (seconds / length * 1e6, before, resident_mb(), bytes)
}

fn main() {
    println!("| drive | µs per metre | road samples [kB] | RSS before [MB] | RSS after [MB] |");
    println!("|---|---|---|---|---|");
    for (label, length) in [
        ("100 m", 100.0),
        ("100 km", 100_000.0),
        ("100 m again", 100.0),
    ] {
        let (per_metre, before, after, bytes) = drive(length);
        let kb = bytes as f64 / 1e3;
        println!("| {label} | {per_metre:.2} | {kb:.0} | {before:.1} | {after:.1} |");
    }
}
