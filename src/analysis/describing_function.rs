//! The chapter's first-harmonic (describing-function) solution of the nonlinear quarter car
//! (section 26.7.1, Eqs. 26.132–26.156 with the errata in docs/chapter-notes.md): the bilinear
//! shock absorber of Eq. 26.131 and dry friction (Example 26.13), on the one-DOF car of
//! Eq. 26.132 or the two-DOF car of Example 26.13 (no tire damping), under the road
//! h = h_0 sin ωt.
//!
//! The suspension force on the body is F = −c ż [1 + μ sgn(ż)] − F_f sgn(ż), ż the relative
//! velocity of the body from the wheel (z = z_s − z_u, the z_r of Eq. 26.133 and the z_2 of
//! Eq. 26.151: positive in rebound): f_e = +c μ ż sgn(ż) (Eq. 26.142; errata for Eq. 26.153)
//! and f_o = F_f sgn(ż). With z = z_0 + Im(Z e^{iωt}):
//! - the mean (Eq. 26.141): K z_0 = −⟨f_e⟩ = −2 c μ ω |Z| / π (Eq. 26.143): the car sits lower
//!   when the rebound is stiffer; f_o has no mean;
//! - the first harmonic: f_e has none (Eq. 26.147) and f_o's is (4 F_f/π) sgn-cosine
//!   (Eq. 26.148 with its 1/π, errata for Eq. 26.149), an equivalent damping
//!   c_eq = c + 4 F_f / (π ω |Z|);
//! - the one-DOF equation (a + iωc_eq d) Z = g h_0, squared (Eq. 26.149):
//!   a²|Z|² + d²(ωc|Z| + 4F_f/π)² = g² h_0², with a = K − ω²m, d = 1, g = ω²m (Eq. 26.144,
//!   26.148), or for the two-DOF car, Eq. 26.156 (errata: m_s(P − ω²m_u)/(P − ω²m_T) for m,
//!   h_0 P/(P − ω²m_u) for h_0) multiplied through by D = P − ω²m_T so that the tire mode is
//!   no singularity: a = K D − ω² m_s (P − ω² m_u), d = D, g = ω² m_s P.
//!
//! Without a positive root (d²(4F_f/π)² ≥ g²h_0²) the friction locks the suspension in the
//! first-harmonic sense: z = 0, and the car moves as one mass on the road (one DOF) or on the
//! tire (two DOF, Z_s = Z_u = P h_0 / D). (The exact condition for a suspension stuck the whole
//! period has F_f where this one has 4F_f/π: between the two the motion is stick-slip.)
//! With μ = 0 and F_f = 0 the solution is the linear frequency response exactly.

use std::f64::consts::PI;

use super::response::Complex;

/// The wheel of the two-DOF quarter car of Example 26.13 (no tire damping).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wheel {
    /// m_u \[kg\]
    pub unsprung_mass: f64,
    /// P \[N/m\]
    pub tire_stiffness: f64,
}

/// A quarter car with the bilinear damper of Eq. 26.131 and dry friction, in chapter terms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NonlinearQuarterCar {
    /// m (one DOF) or m_s \[kg\]
    pub sprung_mass: f64,
    /// K \[N/m\]
    pub spring_stiffness: f64,
    /// c \[N s/m\]
    pub damping_coefficient: f64,
    /// μ \[1\] of Eq. 26.131: c(1 + μ) in rebound (extension), c(1 − μ) in jounce; |μ| < 1.
    pub asymmetry: f64,
    /// F_f \[N\]: the dry friction f_o = F_f sgn(ż) of Example 26.13.
    pub friction_force: f64,
    /// None: the one-DOF car on the road (Eq. 26.132); Some: Example 26.13's two-DOF car.
    pub wheel: Option<Wheel>,
}

/// The first-harmonic steady state under h = h_0 sin ωt. A displacement is
/// x(t) = x_0 + Im(X e^{iωt}): |X| is its amplitude, arg X its phase lead over the road.
#[derive(Clone, Copy, Debug)]
pub struct FirstHarmonic {
    /// ω \[rad/s\]
    pub omega: f64,
    /// The friction locks the suspension (no positive root of Eq. 26.149).
    pub locked: bool,
    /// z_0 \[m\] (Eq. 26.143): the centre of z_s − z_u, and of z_s (z_u has no mean).
    pub extension_offset: f64,
    /// Z \[m\]: z_s − z_u, the z_r of Eq. 26.135 (the FMUs' `suspension.deflection` is −z).
    pub extension: Complex,
    /// Z_s \[m\]: the body.
    pub body: Complex,
    /// Z_u \[m\]: the wheel (the road h_0 for the one-DOF car).
    pub wheel: Complex,
}

impl FirstHarmonic {
    /// φ of Eq. 26.135 (h = h_0 sin(ωt − φ) when z_r = z_1 sin ωt) \[rad\].
    pub fn phase(&self) -> f64 {
        self.extension.arg()
    }

    /// Amplitude of the body acceleration, ω² |Z_s| \[m/s²\].
    pub fn body_acceleration(&self) -> f64 {
        self.omega * self.omega * self.body.norm()
    }
}

fn c(x: f64) -> Complex {
    Complex::new(x, 0.0)
}

impl NonlinearQuarterCar {
    /// The same car with the linear damper c and no friction (μ = 0, F_f = 0).
    pub fn linearised(&self) -> NonlinearQuarterCar {
        NonlinearQuarterCar {
            asymmetry: 0.0,
            friction_force: 0.0,
            ..*self
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{name} = {v} must be positive and finite"))
            }
        };
        let non_negative = |name: &str, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(format!("{name} = {v} must be non-negative and finite"))
            }
        };
        positive("sprung_mass", self.sprung_mass)?;
        positive("spring_stiffness", self.spring_stiffness)?;
        non_negative("damping_coefficient", self.damping_coefficient)?;
        non_negative("friction_force", self.friction_force)?;
        if self.asymmetry.is_nan() || self.asymmetry.abs() >= 1.0 {
            return Err(format!(
                "asymmetry mu = {} must be in (-1, 1) (Eq. 26.131: both damping coefficients \
                 positive)",
                self.asymmetry
            ));
        }
        if let Some(w) = self.wheel {
            positive("unsprung_mass", w.unsprung_mass)?;
            positive("tire_stiffness", w.tire_stiffness)?;
        }
        Ok(())
    }

    /// (a, d, g) of the one-DOF form (a + iωc_eq d) Z = g h_0 (module documentation).
    fn one_dof_form(&self, omega: f64) -> (f64, f64, f64) {
        let (m, k, w2) = (self.sprung_mass, self.spring_stiffness, omega * omega);
        match self.wheel {
            None => (k - w2 * m, 1.0, w2 * m),
            Some(Wheel {
                unsprung_mass: mu,
                tire_stiffness: p,
            }) => {
                let d = p - w2 * (m + mu);
                (k * d - w2 * m * (p - w2 * mu), d, w2 * m * p)
            }
        }
    }

    /// The first-harmonic solution for the road amplitude h_0 \[m\] at `frequency_hz`.
    ///
    /// ```
    /// use ride_comfort::analysis::describing_function::{NonlinearQuarterCar, Wheel};
    /// // Example 26.13.
    /// let car = NonlinearQuarterCar {
    ///     sprung_mass: 240.0,
    ///     spring_stiffness: 20_800.0,
    ///     damping_coefficient: 1800.0,
    ///     asymmetry: 0.65,
    ///     friction_force: 60.0,
    ///     wheel: Some(Wheel { unsprung_mass: 25.0, tire_stiffness: 125_000.0 }),
    /// };
    /// assert!(car.first_harmonic(0.01, 0.5)?.locked); // 10 mm at 0.5 Hz: friction locks
    /// let fh = car.first_harmonic(0.1, 1.5)?;
    /// assert!(!fh.locked && fh.extension_offset < 0.0); // the car sits lower
    /// # Ok::<(), String>(())
    /// ```
    pub fn first_harmonic(
        &self,
        road_amplitude: f64,
        frequency_hz: f64,
    ) -> Result<FirstHarmonic, String> {
        self.validate()?;
        let h0 = road_amplitude;
        if !(h0.is_finite() && h0 >= 0.0) {
            return Err(format!(
                "road amplitude {h0} m must be non-negative and finite"
            ));
        }
        if !(frequency_hz.is_finite() && frequency_hz > 0.0) {
            return Err(format!("frequency {frequency_hz} Hz must be positive"));
        }
        let omega = 2.0 * PI * frequency_hz;
        let (a, d, g) = self.one_dof_form(omega);
        // First harmonic of f_o = F_f sgn(ω|Z| cos ωt): (1/π)∫F_f |cos| dθ = 4F_f/π (Eq. 26.148).
        let q = 4.0 * self.friction_force / PI;
        let wc = omega * self.damping_coefficient;
        // A|Z|² + B|Z| + C = 0 (Eq. 26.149).
        let big_a = a * a + d * d * wc * wc;
        let big_b = 2.0 * d * d * wc * q;
        let big_c = d * d * q * q - g * g * h0 * h0;
        if big_c >= 0.0 && q > 0.0 {
            return self.locked(omega, h0);
        }
        if big_a == 0.0 {
            return Err(format!(
                "undamped resonance at {frequency_hz} Hz: no steady state"
            ));
        }
        // The positive root, written without cancellation (0 without a road).
        let amplitude = if big_c < 0.0 {
            -2.0 * big_c / (big_b + (big_b * big_b - 4.0 * big_a * big_c).sqrt())
        } else {
            0.0
        };
        let equivalent = if amplitude > 0.0 {
            wc + q / amplitude
        } else {
            wc
        };
        // Z = g h_0 / (a + iωc_eq d) (Eqs. 26.144, 26.148).
        let extension = c(g * h0) / Complex::new(a, equivalent * d);
        let k = self.spring_stiffness;
        // Eq. 26.143 (with the errata's sign of f_e).
        let extension_offset =
            -2.0 * self.damping_coefficient * self.asymmetry * omega * amplitude / (PI * k);
        let (body, wheel) = match self.wheel {
            None => (extension + c(h0), c(h0)),
            Some(_) => {
                // m_s z̈_s = −(K z + c_eq ż) in the first harmonic.
                let body =
                    Complex::new(k, equivalent) * extension / (omega * omega * self.sprung_mass);
                (body, body - extension)
            }
        };
        Ok(FirstHarmonic {
            omega,
            locked: false,
            extension_offset,
            extension,
            body,
            wheel,
        })
    }

    /// The locked suspension: the car is one mass on the road or on the tire.
    fn locked(&self, omega: f64, h0: f64) -> Result<FirstHarmonic, String> {
        let body = match self.wheel {
            None => c(h0),
            Some(w) => {
                let d = w.tire_stiffness - omega * omega * (self.sprung_mass + w.unsprung_mass);
                if d == 0.0 {
                    return Err("the locked car resonates on its tire: no steady state".into());
                }
                c(w.tire_stiffness * h0 / d)
            }
        };
        Ok(FirstHarmonic {
            omega,
            locked: true,
            extension_offset: 0.0,
            extension: c(0.0),
            body,
            wheel: body,
        })
    }
}
