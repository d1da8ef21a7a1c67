//! Sine and cosine of many phases at once, written so the compiler vectorizes them: the
//! modal field's hot loop (`M` modes per station and step, [`crate::modes`]).
//!
//! **Why by hand.** `f64::sin_cos` calls the C library once per value (about 15 ns here,
//! 4 ns of it the call and its branches); the loop below has no calls and no branches, so
//! LLVM turns it into SIMD code (two lanes with the baseline x86-64 SSE2, more with wider
//! targets) at about a third of the cost per value (`cargo bench -p turb-field --bench
//! modal`). No well-kept crate offers a branch-free, vectorizable `sin_cos` over slices of
//! `f64` without nightly `std::simd`.
//!
//! **Method** (the reduction and kernels of fdlibm's `__kernel_sin`, `__kernel_cos`, as
//! in musl). `n = round(2 x / pi)` (by the `1.5 2^52` trick), `r = x - n pi/2` with `pi/2`
//! in three 33-bit parts (the products with `n` exact for `|n| < 2^20`, so the reduction
//! adds about `|n| 1e-31`), then `sin r`, `cos r` on `[-pi/4, pi/4]` by fdlibm's minimax
//! polynomials (degree 13 and 14, error below `2^-58`), and the quadrant `k = n mod 4`
//! applied by arithmetic instead of branches: with `k` in `{-2 .. 2}`, `m = |k|`, the
//! swap weight `m (2 - m)` (1 for odd `k`, else 0) and the sign `1 - m` (for even `k`).
//! The error is a few `1e-16` for `|x|` up to about `1.6e6` (tested against
//! `f64::sin_cos`).

/// `1.5 2^52`: adding and subtracting it rounds to the nearest integer.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// `pi / 2` in three parts of 33 bits (fdlibm's `pio2_1, pio2_2, pio2_3`).
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;

/// fdlibm's `__kernel_sin` coefficients.
const S: [f64; 6] = [
    -1.666_666_666_666_663_2e-1,
    8.333_333_333_322_49e-3,
    -1.984_126_982_985_795e-4,
    2.755_731_370_707_006_8e-6,
    -2.505_076_025_340_686_3e-8,
    1.589_690_995_211_55e-10,
];

/// fdlibm's `__kernel_cos` coefficients.
const C: [f64; 6] = [
    4.166_666_666_666_66e-2,
    -1.388_888_888_887_411e-3,
    2.480_158_728_947_673e-5,
    -2.755_731_435_139_066_3e-7,
    2.087_572_321_298_175e-9,
    -1.135_964_755_778_819_5e-11,
];

/// `(sin x, cos x)` (module docs): branch-free, for the vectorized loop.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let n = (x * std::f64::consts::FRAC_2_PI + ROUND) - ROUND;
    let r = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
    let z = r * r;
    let sin_r = r + r * z * (S[0] + z * (S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5])))));
    let cos_r = 1.0 - 0.5 * z
        + z * z * (C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * C[5])))));
    // the quadrant k = n mod 4 in {-2 .. 2}
    let k = n - 4.0 * ((0.25 * n + ROUND) - ROUND);
    let m = k.abs();
    let swap = m * (2.0 - m);
    let even = (1.0 - swap) * (1.0 - m);
    let odd = swap * k;
    (even * sin_r + odd * cos_r, even * cos_r - odd * sin_r)
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    #[test]
    fn equals_the_library_sin_cos_to_a_few_ulps_of_one() {
        let mut worst = (0.0f64, 0.0f64);
        // a dense grid over [-20, 20] and scattered large arguments
        for k in -200_000..=200_000 {
            let x = k as f64 * 1e-4 + 1e-7 * (k % 7) as f64;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst.0 = worst.0.max((s - s0).abs().max((c - c0).abs()));
        }
        for k in 0..10_000 {
            let x = (k as f64 * 0.618_033_988_749_895).fract() * 1e6 - 5e5;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst.1 = worst.1.max((s - s0).abs().max((c - c0).abs()));
        }
        // the kernels' 2^-58 and the final roundings: a few ulps of 1; the library's own
        // error is below one ulp
        assert!(worst.0 < 1e-15, "|x| <= 20: {:e}", worst.0);
        assert!(worst.1 < 1e-15, "|x| <= 5e5: {:e}", worst.1);
    }
}
