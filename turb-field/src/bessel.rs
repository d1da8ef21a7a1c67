//! The modified Bessel function of the second kind `K_nu(x)`, real order, `x > 0`, from its
//! integral representation (Abramowitz and Stegun 9.6.24)
//!
//! `K_nu(x) = int_0^inf exp(-x cosh t) cosh(nu t) dt`,
//!
//! by the trapezoidal rule with step `h = min(STEP, 0.7 / sqrt(x))` ([`STEP`]). The
//! integrand is analytic in the strip `|Im t| < pi / 2` and decays double-exponentially, so
//! the rule converges geometrically: for small `x` its error is of order `exp(-pi^2 / h)`;
//! for large `x` the integrand is near a Gaussian of variance `1 / x` in `t`, whose
//! trapezoid error is `exp(-2 pi^2 / (x h^2))`, hence the step shrinking as `1 / sqrt(x)`
//! (about 14 nodes whatever `x`). It stops where `x (cosh t - 1) - |nu| t` exceeds
//! [`CUTOFF`]. SciPy's `scipy.special.kv` is the
//! equivalent; the tests compare with the recurrence `K_{nu+1} = K_{nu-1} + (2 nu / x) K_nu`
//! and with closed forms (`K_{1/2}(x) = sqrt(pi / (2 x)) e^{-x}`).
//!
//! Several orders at one `x` share the exponentials ([`bessel_k_orders`]); that is the
//! field's hot loop (three orders per pair of points per frequency), hence by hand rather
//! than a general special-function crate.

/// Trapezoidal step in `t`.
pub const STEP: f64 = 0.2;
/// Where the scaled integrand `exp(-x (cosh t - 1)) cosh(nu t)` is below `exp(-CUTOFF)`.
pub const CUTOFF: f64 = 45.0;

/// `[K_nu(x) for nu in orders]` for `x > 0` (finite): one pass over the nodes. `x <= 0` or
/// not finite gives NaN (the callers check the separation first).
pub fn bessel_k_orders<const M: usize>(orders: [f64; M], x: f64) -> [f64; M] {
    if !(x > 0.0 && x.is_finite()) {
        return [f64::NAN; M];
    }
    let nu_max = orders.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut sum = [0.0; M];
    let step = STEP.min(0.7 / x.sqrt());
    let mut k = 0usize;
    loop {
        let t = k as f64 * step;
        let e = x * (t.cosh() - 1.0);
        if e - nu_max * t > CUTOFF {
            break;
        }
        let w = if k == 0 { 0.5 } else { 1.0 } * (-e).exp();
        for (s, nu) in sum.iter_mut().zip(orders) {
            *s += w * (nu * t).cosh();
        }
        k += 1;
    }
    let scale = step * (-x).exp();
    sum.map(|s| s * scale)
}

/// `K_nu(x)` (see [`bessel_k_orders`]).
pub fn bessel_k(nu: f64, x: f64) -> f64 {
    bessel_k_orders([nu], x)[0]
}

/// Lanczos approximation of the gamma function (g = 7, 9 terms; relative error about 1e-15
/// for `x > 0`), with the reflection formula below 1/2.
pub fn gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    use std::f64::consts::PI;
    if x < 0.5 {
        return PI / ((PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let t = x + 7.5;
    let s: f64 = G[0] + (1..9).map(|i| G[i] / (x + i as f64)).sum::<f64>();
    (2.0 * PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * s
}

/// Nodes of [`KTable`]: `t` up to 40 (enough for `x` down to about `1e-15`).
const TABLE_NODES: usize = 201;

/// [`bessel_k_orders`] for three fixed orders with the nodes' `cosh t - 1` and
/// `cosh(nu t)` tabulated at the fixed step [`STEP`] (used for `x < (0.7 / STEP)^2`, where
/// that step applies): one exponential per node instead of four hyperbolic functions. The
/// same sums, in the same order, as [`bessel_k_orders`].
#[derive(Debug, Clone)]
pub struct KTable {
    orders: [f64; 3],
    nu_max: f64,
    nodes: Vec<[f64; 4]>,
}

impl KTable {
    /// The table of `orders`.
    pub fn new(orders: [f64; 3]) -> Self {
        let nodes = (0..TABLE_NODES)
            .map(|k| {
                let t = k as f64 * STEP;
                [
                    t.cosh() - 1.0,
                    (orders[0] * t).cosh(),
                    (orders[1] * t).cosh(),
                    (orders[2] * t).cosh(),
                ]
            })
            .collect();
        let nu_max = orders.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        Self { orders, nu_max, nodes }
    }

    /// `[K_nu(x) for nu in orders]`, `x > 0` finite (else NaN).
    pub fn eval(&self, x: f64) -> [f64; 3] {
        if !(x > 0.0 && x.is_finite()) || x >= (0.7 / STEP).powi(2) {
            return bessel_k_orders(self.orders, x);
        }
        let mut sum = [0.0; 3];
        for (k, node) in self.nodes.iter().enumerate() {
            let e = x * node[0];
            if e - self.nu_max * (k as f64 * STEP) > CUTOFF {
                let scale = STEP * (-x).exp();
                return sum.map(|s| s * scale);
            }
            let w = if k == 0 { 0.5 } else { 1.0 } * (-e).exp();
            for (s, c) in sum.iter_mut().zip(&node[1..]) {
                *s += w * c;
            }
        }
        bessel_k_orders(self.orders, x) // beyond the table: x below about 1e-15
    }
}
