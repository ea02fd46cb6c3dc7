//! Road roughness spectra: Eq. 26.1 (S̄ = c ω̄⁻ⁿ in space), the ISO 8606/8608 classes of
//! Table 26.1, the two-slope form of the old ISO proposal, and the conversion to time at a
//! speed V (Eqs. 26.3, 26.4).
//!
//! Units: spatial frequency `n` in cycles/m, spatial PSD in m²/(cycles/m), one-sided. In time,
//! S(f) = S̄(f/V)/V in m²/Hz (Eq. 26.3) and S(ω) = S(f)/(2π) in m²/(rad/s), so for n = 2,
//! S(ω) = 2π c V ω⁻² (Eq. 26.30 with Table 26.1's c multiplied by 2π; errata for Ex. 26.1).

use std::f64::consts::PI;

/// ISO 8608 road class (Table 26.1): A is a very smooth road, H a highly irregular surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RoadClass {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
}

/// Which value of a class's c (Table 26.1): its lower bound, geometric mean or upper bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClassLevel {
    Lower,
    Mean,
    Upper,
}

impl RoadClass {
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// The class named by a letter `A`..`H` (either case).
    pub fn from_letter(letter: &str) -> Option<RoadClass> {
        let index = "ABCDEFGH".find(letter.to_ascii_uppercase().as_str())?;
        (letter.len() == 1).then(|| RoadClass::ALL[index])
    }

    /// 0 for A .. 7 for H.
    pub fn index(self) -> usize {
        self as usize
    }

    /// c of Table 26.1 [m² (cycles/m)] for the exponent n = 2. The mean of class A is
    /// 1.6e-7 and each class is 4 times the one before (a factor 2 in amplitude); the bounds
    /// lie a factor 2 either side. A's lower and H's upper bound are not given (None).
    pub fn coefficient(self, level: ClassLevel) -> Option<f64> {
        let mean = 1.6e-7 * 4f64.powi(self.index() as i32);
        match (self, level) {
            (RoadClass::A, ClassLevel::Lower) | (RoadClass::H, ClassLevel::Upper) => None,
            (_, ClassLevel::Lower) => Some(mean / 2.0),
            (_, ClassLevel::Mean) => Some(mean),
            (_, ClassLevel::Upper) => Some(mean * 2.0),
        }
    }

    /// The class's spectrum S̄ = c n⁻² (Eq. 26.1 with n = 2, as ISO prescribes).
    pub fn spectrum(self, level: ClassLevel) -> Option<RoadSpectrum> {
        self.coefficient(level)
            .map(|c| RoadSpectrum::single(c, 2.0))
    }
}

/// A spatial road PSD S̄(n) [m²/(cycles/m)], one or two straight lines on a log-log plot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadSpectrum {
    /// c of Eq. 26.1, in m²/(cycles/m) · (cycles/m)^exponent.
    pub coefficient: f64,
    /// n of Eq. 26.1 below `break_frequency`.
    pub exponent: f64,
    /// Above this spatial frequency [cycles/m] the slope is `high_exponent`; the line is
    /// continuous there. Infinite for a single slope.
    pub break_frequency: f64,
    pub high_exponent: f64,
}

impl RoadSpectrum {
    /// S̄ = c n^(−exponent) everywhere (Eqs. 26.1, 26.2).
    pub fn single(coefficient: f64, exponent: f64) -> RoadSpectrum {
        RoadSpectrum {
            coefficient,
            exponent,
            break_frequency: f64::INFINITY,
            high_exponent: exponent,
        }
    }

    /// The old ISO proposal's two slopes: `exponent` for undulations (wavelength above
    /// 1/`break_frequency`, 6 m there) and `high_exponent` for irregularities (1.37 there).
    pub fn two_slope(
        coefficient: f64,
        exponent: f64,
        break_frequency: f64,
        high_exponent: f64,
    ) -> RoadSpectrum {
        RoadSpectrum {
            coefficient,
            exponent,
            break_frequency,
            high_exponent,
        }
    }

    /// Why this spectrum is not physical, if it is not.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.coefficient.is_finite() && self.coefficient > 0.0) {
            return Err(format!(
                "the roughness coefficient c must be positive and finite, got {}",
                self.coefficient
            ));
        }
        for (name, n) in [
            ("exponent", self.exponent),
            ("high exponent", self.high_exponent),
        ] {
            if !(n.is_finite() && (0.0..=5.0).contains(&n)) {
                return Err(format!("the {name} must lie in [0, 5], got {n}"));
            }
        }
        if self.break_frequency.is_nan() || self.break_frequency <= 0.0 {
            return Err(format!(
                "the break frequency must be positive, got {}",
                self.break_frequency
            ));
        }
        Ok(())
    }

    /// S̄(n) [m²/(cycles/m)] at spatial frequency `n` [cycles/m] (Eq. 26.1).
    pub fn spatial_psd(&self, n: f64) -> f64 {
        if n <= self.break_frequency {
            self.coefficient * libm::pow(n, -self.exponent)
        } else {
            let at_break = self.coefficient * libm::pow(self.break_frequency, -self.exponent);
            at_break * libm::pow(n / self.break_frequency, -self.high_exponent)
        }
    }

    /// S(f) [m²/Hz] of the height seen at speed `speed` [m/s], temporal frequency `f` \[Hz\]
    /// (Eq. 26.3: ω = V ω̄, S = S̄/V; Eq. 26.4 for one slope).
    pub fn temporal_psd_hz(&self, f: f64, speed: f64) -> f64 {
        self.spatial_psd(f / speed) / speed
    }

    /// S(ω) [m²/(rad/s)] at speed `speed`, circular frequency `omega` [rad/s]: S(f)/(2π),
    /// = 2π c V ω⁻² for n = 2 (Eq. 26.30 with c in SI units).
    pub fn temporal_psd_rad(&self, omega: f64, speed: f64) -> f64 {
        self.temporal_psd_hz(omega / (2.0 * PI), speed) / (2.0 * PI)
    }

    /// Variance of the height \[m²\] over the spatial band [n1, n2] cycles/m: ∫ S̄ dn, closed form.
    pub fn variance(&self, band: SpatialBand) -> f64 {
        let (n1, n2) = (band.low, band.high);
        let nb = self.break_frequency;
        let low = power_integral(self.coefficient, self.exponent, n1, n2.min(nb));
        let high = if n2 > nb {
            let at_break = self.coefficient * libm::pow(nb, -self.exponent);
            let c = at_break * libm::pow(nb, self.high_exponent);
            power_integral(c, self.high_exponent, n1.max(nb), n2)
        } else {
            0.0
        };
        low + high
    }
}

/// ∫_a^b c n^(−w) dn (0 when b ≤ a).
fn power_integral(c: f64, w: f64, a: f64, b: f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    if (w - 1.0).abs() < 1e-12 {
        c * libm::log(b / a)
    } else {
        c * (libm::pow(b, 1.0 - w) - libm::pow(a, 1.0 - w)) / (1.0 - w)
    }
}

/// A band of spatial frequencies [cycles/m]; the chapter's is 0.01–10 (wavelengths 100 m to
/// 0.1 m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialBand {
    pub low: f64,
    pub high: f64,
}

impl Default for SpatialBand {
    fn default() -> Self {
        SpatialBand {
            low: 0.01,
            high: 10.0,
        }
    }
}

impl SpatialBand {
    /// Why this band is empty or not finite, if it is.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.low > 0.0 && self.high.is_finite() && self.high > self.low) {
            return Err(format!(
                "the spatial band must satisfy 0 < low < high < inf, got [{}, {}] cycles/m",
                self.low, self.high
            ));
        }
        Ok(())
    }

    /// The band in circular temporal frequency at speed `speed` [rad/s] (Eq. 26.31).
    pub fn circular_at(&self, speed: f64) -> (f64, f64) {
        (2.0 * PI * self.low * speed, 2.0 * PI * self.high * speed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Table 26.1, every printed value, to its printed digits.
    #[test]
    fn table_26_1() {
        use ClassLevel::*;
        let printed: [(RoadClass, Option<f64>, f64, Option<f64>); 8] = [
            (RoadClass::A, None, 1.6e-7, Some(3.2e-7)),
            (RoadClass::B, Some(3.2e-7), 6.4e-7, Some(1.28e-6)),
            (RoadClass::C, Some(1.28e-6), 2.56e-6, Some(5.12e-6)),
            (RoadClass::D, Some(5.12e-6), 1.024e-5, Some(2.048e-5)),
            (RoadClass::E, Some(2.048e-5), 4.096e-5, Some(8.192e-5)),
            (RoadClass::F, Some(8.192e-5), 1.6384e-4, Some(3.2768e-4)),
            (RoadClass::G, Some(3.2768e-4), 6.5536e-4, Some(1.31072e-3)),
            (RoadClass::H, Some(1.31072e-3), 2.62144e-3, None),
        ];
        let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => (a - b).abs() <= 1e-12 * b,
            (None, None) => true,
            _ => false,
        };
        for (class, lower, mean, upper) in printed {
            assert!(close(class.coefficient(Lower), lower), "{class:?} lower");
            assert!(close(class.coefficient(Mean), Some(mean)), "{class:?} mean");
            assert!(close(class.coefficient(Upper), upper), "{class:?} upper");
        }
    }

    #[test]
    fn letters() {
        assert_eq!(RoadClass::from_letter("c"), Some(RoadClass::C));
        assert_eq!(RoadClass::from_letter("H"), Some(RoadClass::H));
        assert_eq!(RoadClass::from_letter("I"), None);
        assert_eq!(RoadClass::from_letter("AB"), None);
        assert_eq!(RoadClass::from_letter(""), None);
    }

    /// Eq. 26.30 (n = 2): S(ω) = 2π c V ω⁻², and the Hz form c V f⁻² (errata, Ex. 26.1).
    #[test]
    fn time_domain_forms() {
        let road = RoadClass::C.spectrum(ClassLevel::Mean).unwrap();
        let (c, speed) = (2.56e-6, 25.0);
        for omega in [0.5, 3.0, 70.0] {
            let expected = 2.0 * PI * c * speed / (omega * omega);
            let got = road.temporal_psd_rad(omega, speed);
            assert!((got - expected).abs() <= 1e-12 * expected);
            let f = omega / (2.0 * PI);
            let hz = road.temporal_psd_hz(f, speed);
            assert!((hz - c * speed / (f * f)).abs() <= 1e-12 * hz);
        }
    }

    /// The closed-form variance equals a fine trapezoidal integral in log space, for one and
    /// two slopes and an exponent of 1 (the logarithmic case). Tolerance: the trapezoid's
    /// error at 20000 log-spaced points, below 1e-7 relative.
    #[test]
    fn variance_is_the_integral_of_the_psd() {
        let band = SpatialBand::default();
        let spectra = [
            RoadClass::B.spectrum(ClassLevel::Upper).unwrap(),
            RoadSpectrum::single(4.7e-6, 2.1),
            RoadSpectrum::two_slope(1e-6, 2.0, 1.0 / 6.0, 1.37),
            RoadSpectrum::single(1e-6, 1.0),
        ];
        for road in spectra {
            road.validate().unwrap();
            let k = 20000;
            let (a, b) = (band.low.ln(), band.high.ln());
            let mut sum = 0.0;
            for i in 0..=k {
                let u = a + (b - a) * i as f64 / k as f64;
                let weight = if i == 0 || i == k { 0.5 } else { 1.0 };
                sum += weight * road.spatial_psd(u.exp()) * u.exp();
            }
            let numeric = sum * (b - a) / k as f64;
            let exact = road.variance(band);
            assert!((numeric - exact).abs() <= 1e-7 * exact, "{road:?}");
        }
    }

    #[test]
    fn refusals() {
        assert!(RoadSpectrum::single(0.0, 2.0).validate().is_err());
        assert!(RoadSpectrum::single(1e-6, f64::NAN).validate().is_err());
        assert!(RoadSpectrum::two_slope(1e-6, 2.0, 0.0, 1.37)
            .validate()
            .is_err());
        assert!(SpatialBand {
            low: 1.0,
            high: 1.0
        }
        .validate()
        .is_err());
        assert!(SpatialBand {
            low: 0.0,
            high: 1.0
        }
        .validate()
        .is_err());
        assert!(SpatialBand::default().validate().is_ok());
    }
}
