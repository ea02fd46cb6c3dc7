//! An in-place radix-2 complex FFT with a fixed order of operations (twiddles from the pure-Rust
//! `libm`), so the generated roads are the same bit for bit on every platform.

use std::f64::consts::PI;
use std::sync::OnceLock;

/// A complex number as (re, im).
pub type Complex = (f64, f64);

/// x_j ← Σ_k x_k e^{+2πi jk/N} (the inverse DFT without the 1/N factor). `N` must be a power
/// of two.
pub fn inverse_dft(x: &mut [Complex]) {
    let n = x.len();
    assert!(n.is_power_of_two(), "FFT length {n} is not a power of two");
    bit_reverse(x);
    let mut len = 2;
    while len <= n {
        let half = len / 2;
        let twiddles = twiddles(len);
        // The butterflies of each block as zipped halves (no index checks; the same
        // operations in the same order as indexing x[start + k], x[start + k + half]).
        for block in x.chunks_exact_mut(len) {
            let (low, high) = block.split_at_mut(half);
            for ((a, b), w) in low.iter_mut().zip(high.iter_mut()).zip(twiddles.iter()) {
                let (p, q) = (*a, *b);
                let t = (w.0 * q.0 - w.1 * q.1, w.0 * q.1 + w.1 * q.0);
                *a = (p.0 + t.0, p.1 + t.1);
                *b = (p.0 - t.0, p.1 - t.1);
            }
        }
        len *= 2;
    }
}

/// Largest log2 of a length whose twiddles are kept (beyond it they are formed per call).
const KEPT_LEVELS: usize = 16;

/// e^{+2πik/len} for k < len/2, formed once per length and kept for the process (the same
/// `libm` calls on the same arguments: the same bits). They were formed on every transform,
/// three per road segment: most of the random road's set-up time (issue 13).
fn twiddles(len: usize) -> std::borrow::Cow<'static, [Complex]> {
    static KEPT: [OnceLock<Box<[Complex]>>; KEPT_LEVELS + 1] =
        [const { OnceLock::new() }; KEPT_LEVELS + 1];
    let form = || -> Box<[Complex]> {
        (0..len / 2)
            .map(|k| {
                let angle = 2.0 * PI * k as f64 / len as f64;
                (libm::cos(angle), libm::sin(angle))
            })
            .collect()
    };
    match KEPT.get(len.trailing_zeros() as usize) {
        Some(kept) => std::borrow::Cow::Borrowed(&kept.get_or_init(form)[..]),
        None => std::borrow::Cow::Owned(form().into_vec()),
    }
}

fn bit_reverse(x: &mut [Complex]) {
    let n = x.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            x.swap(i, j);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the O(N²) sum for N = 64 with arbitrary data; round-off bound 1e-12.
    #[test]
    fn matches_direct_sum() {
        let n = 64;
        let data: Vec<Complex> = (0..n)
            .map(|i| ((i as f64 * 0.37).sin(), (i as f64 * 1.3).cos() - 0.2))
            .collect();
        let mut fast = data.clone();
        inverse_dft(&mut fast);
        for (j, got) in fast.iter().enumerate() {
            let mut want = (0.0, 0.0);
            for (k, v) in data.iter().enumerate() {
                let a = 2.0 * PI * (j * k) as f64 / n as f64;
                want.0 += v.0 * a.cos() - v.1 * a.sin();
                want.1 += v.0 * a.sin() + v.1 * a.cos();
            }
            assert!((got.0 - want.0).abs() < 1e-12 && (got.1 - want.1).abs() < 1e-12);
        }
    }
}
