//! Shared helpers of the frequency-domain analysis tests (`analysis_*.rs`): a model set by its
//! FMU parameter names, the road cases of the chapter's examples, and a Simpson rule in ln ω
//! for the independent quadratures.

use ride_comfort::analysis::response::wheelbase;
use ride_comfort::analysis::{Model, RoadCase, Setting};
use ride_comfort::road::{ClassLevel, RoadClass, RoadSpectrum, SpatialBand};

/// The analysis model of FMU `id` with parameters set by their FMU variable names (checked as
/// the FMU checks them: a refused one panics the test).
pub fn model(id: &str, settings: &[(&str, f64)]) -> Model {
    let settings: Vec<Setting> = settings
        .iter()
        .map(|(name, value)| Setting {
            name: name.to_string(),
            value: *value,
        })
        .collect();
    Model::new(id, &settings).unwrap()
}

/// `spectrum` at `speed` [m/s] over the chapter's band 0.01-10 cycles/m (Eq. 26.31), the
/// model's own wheelbase (RoadProfile's 2.66 m where it has none), tracks `track` [m] apart.
pub fn road_case(m: &Model, spectrum: RoadSpectrum, speed: f64, track: f64) -> RoadCase {
    RoadCase {
        spectrum,
        speed,
        band: SpatialBand::default(),
        wheelbase: wheelbase(m, 2.66),
        track,
    }
}

/// ISO 8608 class C, geometric mean of Table 26.1.
pub fn class_c(m: &Model, speed: f64, track: f64) -> RoadCase {
    road_case(
        m,
        RoadClass::C.spectrum(ClassLevel::Mean).unwrap(),
        speed,
        track,
    )
}

/// ∫ f(ω) dω over [ω₁, ω₂] by composite Simpson in u = ln ω with `panels` (even) panels.
pub fn simpson_ln(f: impl Fn(f64) -> f64, (w1, w2): (f64, f64), panels: usize) -> f64 {
    assert!(
        panels.is_multiple_of(2),
        "Simpson needs an even number of panels"
    );
    let (a, b) = (w1.ln(), w2.ln());
    let h = (b - a) / panels as f64;
    let g = |u: f64| {
        let w = u.exp();
        f(w) * w
    };
    let mut sum = g(a) + g(b);
    for i in 1..panels {
        sum += g(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}
