//! Left/right coherence of an isotropic road surface.
//!
//! Model: the surface is a homogeneous, isotropic 2-D random field (Dodds & Robson, "The
//! description of road surface roughness", J. Sound Vib. 31(2), 1973; Kamash & Robson, "The
//! application of isotropy in road surface modelling", J. Sound Vib. 57(1), 1978). For a track
//! PSD S̄(n) = c n^(−w), the 2-D spectrum is ∝ |κ|^(−(w+1)) and the cross-spectral density of two
//! parallel tracks a distance B apart is real, S̄_LR(n) = γ(n) S̄(n) with
//! γ(n) = 2^(1−ν) z^ν K_ν(z) / Γ(ν), ν = w/2, z = 2π n B
//! (from ∫ (n² + m²)^(−(w+1)/2) cos(2π m B) dm, Gradshteyn & Ryzhik 3.771.2). γ → 1 for z → 0,
//! γ = e^(−z) for w = 1 and γ = z K₁(z) for ISO's w = 2. For the two-slope spectrum the local
//! exponent of the branch is used (exact for one slope, an approximation near the break). Exponents
//! below 0.1 are taken as 0.1 (γ tends to 0 there for any B > 0).

/// γ(n) of the isotropic model for local exponent `w`, spatial frequency `n` [cycles/m] and track
/// distance `track` \[m\].
pub fn isotropic(w: f64, n: f64, track: f64) -> f64 {
    let z = 2.0 * std::f64::consts::PI * n * track;
    if z <= 0.0 {
        return 1.0;
    }
    if z > 700.0 {
        return 0.0;
    }
    let nu = (w / 2.0).max(0.05);
    let value = libm::pow(2f64, 1.0 - nu) * libm::pow(z, nu) * bessel_k(nu, z) / libm::tgamma(nu);
    value.clamp(0.0, 1.0)
}

/// The modified Bessel function K_ν(z) = ∫₀^∞ e^(−z cosh t) cosh(ν t) dt, z > 0, by the
/// trapezoidal rule, which converges geometrically for this analytic, doubly decaying integrand
/// (step 0.1: the error is of order e^(−π²/(4h)) ≈ e^(−25) relative, Trefethen & Weideman,
/// SIAM Review 56(3), 2014).
pub fn bessel_k(nu: f64, z: f64) -> f64 {
    let mut sum = 0.5 * libm::exp(-z);
    let mut k = 1;
    loop {
        let t = k as f64 * STEP;
        let cosh_t = cosh_node(k, t);
        let term = libm::exp(-z * cosh_t) * libm::cosh(nu * t);
        sum += term;
        if z * cosh_t > 750.0 || (term < 1e-18 * sum && z * cosh_t > 40.0) {
            break;
        }
        k += 1;
    }
    sum * STEP
}

/// The trapezoidal step h of [`bessel_k`].
const STEP: f64 = 0.1;

/// Nodes t_k = k h whose cosh is kept (t up to 25.6: z cosh t > 750 there for z > 1e-8).
const KEPT_NODES: usize = 256;

/// cosh(t_k), t = k h: the same for every ν and z, so formed once per process for the first
/// `KEPT_NODES` nodes (the same `libm` call on the same argument: the same bits). They were
/// formed three times per node and per call, most of a random road's set-up (issue 13).
fn cosh_node(k: usize, t: f64) -> f64 {
    static KEPT: std::sync::OnceLock<Box<[f64]>> = std::sync::OnceLock::new();
    let kept = KEPT.get_or_init(|| {
        (0..KEPT_NODES)
            .map(|k| libm::cosh(k as f64 * STEP))
            .collect()
    });
    kept.get(k).copied().unwrap_or_else(|| libm::cosh(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tabulated K values (Abramowitz & Stegun, Table 9.8): K₀(1) = 0.4210244382,
    /// K₁(1) = 0.6019072302, K₁(0.1) = 9.853844780; and K_{1/2}(z) = √(π/2z) e^(−z).
    #[test]
    fn bessel_values() {
        assert!((bessel_k(0.0, 1.0) - 0.421_024_438_2).abs() < 1e-9);
        assert!((bessel_k(1.0, 1.0) - 0.601_907_230_2).abs() < 1e-9);
        assert!((bessel_k(1.0, 0.1) - 9.853_844_780).abs() < 1e-8);
        for z in [1e-4, 0.3, 5.0, 60.0] {
            let exact = (std::f64::consts::PI / (2.0 * z)).sqrt() * (-z).exp();
            assert!((bessel_k(0.5, z) - exact).abs() < 1e-10 * exact, "z = {z}");
        }
    }

    /// γ = e^(−z) for w = 1, z K₁(z) for w = 2, 1 at zero distance, decreasing in n.
    #[test]
    fn isotropic_forms() {
        let track = 1.5;
        let mut last = 1.0;
        for n in [1e-4, 0.01, 0.1, 0.5, 2.0] {
            let z = 2.0 * std::f64::consts::PI * n * track;
            assert!((isotropic(1.0, n, track) - (-z).exp()).abs() < 1e-10);
            let g2 = isotropic(2.0, n, track);
            assert!((g2 - z * bessel_k(1.0, z)).abs() < 1e-12);
            assert!(g2 <= last);
            last = g2;
        }
        assert_eq!(isotropic(2.0, 3.0, 0.0), 1.0);
        assert!((isotropic(2.0, 1e-6, 1.5) - 1.0).abs() < 1e-4);
    }
}
