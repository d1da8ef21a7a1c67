//! The field's closed forms against independent oracles: `K_nu` against its recurrence and
//! the half-order closed form; `f`, `g` against their integrals, incompressibility and the
//! checked values of docs/spatial-turbulence.md; the cross-spectrum `G_ij` (Hankel
//! transforms of the spectral tensor) against a direct Fourier quadrature of the correlation
//! tensor `R_ij` built from `f` and `g` alone; one point against turb-spectra's MIL spectra.

use turb_field::bessel::{bessel_k, gamma};
use turb_field::isotropic::Isotropic;
use turb_spectra::{
    Component, LengthUnit, Model, Specification, Spectra, TurbulenceParams, VonKarmanConstant,
};

#[test]
fn bessel_k_obeys_its_recurrence_and_the_half_order_closed_form() {
    for &x in &[1e-9, 1e-6, 1e-3, 0.05, 0.3, 1.0, 2.5, 7.0, 30.0, 120.0, 600.0] {
        let exact = (std::f64::consts::PI / (2.0 * x)).sqrt() * (-x).exp();
        let k = bessel_k(0.5, x);
        assert!((k / exact - 1.0).abs() < 1e-13, "K_1/2({x}) = {k}, closed form {exact}");
        for &nu in &[1.0 / 6.0, 1.0 / 3.0, 5.0 / 6.0, 1.0, 11.0 / 6.0] {
            let lhs = bessel_k(nu + 1.0, x);
            let rhs = bessel_k(nu - 1.0, x) + 2.0 * nu / x * bessel_k(nu, x);
            assert!(
                (lhs / rhs - 1.0).abs() < 1e-12,
                "recurrence at nu {nu}, x {x}: {lhs} vs {rhs}"
            );
        }
    }
    // the tabulated form is the same sum
    let table = turb_field::bessel::KTable::new([11.0 / 6.0, 5.0 / 6.0, -1.0 / 6.0]);
    for &x in &[1e-12, 1e-4, 0.3, 5.0, 12.0, 13.0, 80.0] {
        let (a, b) = (
            table.eval(x),
            turb_field::bessel::bessel_k_orders([11.0 / 6.0, 5.0 / 6.0, -1.0 / 6.0], x),
        );
        for (p, q) in a.iter().zip(&b) {
            assert!((p / q - 1.0).abs() < 1e-14, "table at {x}: {p} vs {q}");
        }
    }
    // Gamma against factorials and Gamma(1/2) = sqrt(pi)
    assert!((gamma(5.0) - 24.0).abs() < 1e-12);
    assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-14);
}

/// Trapezoid of `h` over `[0, r_max]` in `n` steps (the integrands are smooth but for a
/// `r^(2/3)` cusp at 0, which the step makes negligible).
fn integral(h: impl Fn(f64) -> f64, r_max: f64, n: usize) -> f64 {
    let d = r_max / n as f64;
    (0..=n).map(|k| if k == 0 || k == n { 0.5 } else { 1.0 } * h(k as f64 * d)).sum::<f64>() * d
}

#[test]
fn correlations_integrate_to_l_and_half_l_and_are_incompressible() {
    for model in [Model::Dryden, Model::VonKarman] {
        let field = Isotropic::new(model, 1.0, 1.0);
        let int_f = integral(|r| field.f_g(r).0, 60.0, 600_000);
        let int_g = integral(|r| field.f_g(r).1, 60.0, 600_000);
        assert!((int_f - 1.0).abs() < 1e-4, "{model:?}: int f = {int_f}");
        assert!((int_g - 0.5).abs() < 1e-4, "{model:?}: int g = {int_g}");
        for &r in &[0.1, 0.7, 2.0] {
            let h = 1e-5;
            let df = (field.f_g(r + h).0 - field.f_g(r - h).0) / (2.0 * h);
            let (f, g) = field.f_g(r);
            assert!((g - (f + 0.5 * r * df)).abs() < 1e-8, "{model:?}: g = f + r f'/2 at {r}");
        }
    }
    let vk = Isotropic::new(Model::VonKarman, 1.0, 1.0);
    assert!((vk.f_g(0.7).1 - 0.30909).abs() < 5e-6, "g(0.7) = {}", vk.f_g(0.7).1);
}

#[test]
fn one_point_is_the_mil_spectrum() {
    let checked_u = [(0.1, 0.627262), (1.0, 0.270502), (5.0, 0.026282)];
    let checked_w = [(0.1, 0.322838), (1.0, 0.279957), (5.0, 0.034564)];
    let vk = Isotropic::new(Model::VonKarman, 1.0, 1.0);
    for ((k, u), (_, w)) in checked_u.iter().zip(&checked_w) {
        assert!((vk.one_sided(0, *k) - u).abs() < 1e-6, "Phi_11({k}) = {}", vk.one_sided(0, *k));
        assert!((vk.one_sided(2, *k) - w).abs() < 1e-6, "Phi_33({k}) = {}", vk.one_sided(2, *k));
    }
    for model in [Model::Dryden, Model::VonKarman] {
        let p = TurbulenceParams::isotropic(
            Specification::MilF8785C,
            6.0,
            1750.0,
            40.0,
            LengthUnit::Feet,
        )
        .unwrap();
        let mil = Spectra::new(model, p).with_constant(VonKarmanConstant::Exact);
        let field = Isotropic::new(model, 6.0, 1750.0);
        for &k in &[1e-5, 1e-4, 1e-3, 1e-2, 0.1] {
            for (axis, comp) in [(0, Component::U), (1, Component::V), (2, Component::W)] {
                let (ours, theirs) = (field.one_sided(axis, k), mil.spatial(comp, k));
                assert!(
                    (ours / theirs - 1.0).abs() < 1e-12,
                    "{model:?} {comp:?} at {k}: {ours} vs {theirs}"
                );
            }
        }
    }
}

/// `G_ij(k1, d) = (1 / 2 pi) int R_ij(x, d_y, d_z) e^{-i k1 x} dx` by the trapezoid on
/// `[-x_max, x_max]`: an oracle that knows only `f` and `g`.
fn fourier_of_correlation(
    field: &Isotropic,
    k1: f64,
    (dy, dz): (f64, f64),
    i: usize,
    j: usize,
) -> (f64, f64) {
    let (x_max, n) = (40.0 * field.a(), 100_000);
    let h = 2.0 * x_max / n as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for m in 0..=n {
        let x = -x_max + m as f64 * h;
        let w = if m == 0 || m == n { 0.5 } else { 1.0 };
        let r = field.correlation([x, dy, dz])[i][j];
        re += w * r * (k1 * x).cos();
        im -= w * r * (k1 * x).sin();
    }
    let s = h / (2.0 * std::f64::consts::PI);
    (re * s, im * s)
}

#[test]
fn cross_spectrum_is_the_fourier_transform_of_the_correlation_tensor() {
    for model in [Model::Dryden, Model::VonKarman] {
        let field = Isotropic::new(model, 1.3, 2.0);
        for &(dy, dz) in &[(0.2, 0.0), (1.0, 0.5), (0.0, 3.0), (4.0, -1.5)] {
            for &k1 in &[0.0, 0.05, 0.4, 2.0] {
                let g = field.cross_spectrum(k1, (dy, dz));
                let scale = field.cross_spectrum(k1, (0.0, 0.0))[0][0].re;
                for (i, row) in g.iter().enumerate() {
                    for (j, gij) in row.iter().enumerate() {
                        let (re, im) = fourier_of_correlation(&field, k1, (dy, dz), i, j);
                        let err = (gij.re - re).hypot(gij.im - im);
                        assert!(
                            err < 2e-6 * scale,
                            "{model:?} G_{i}{j}(k1 {k1}, d ({dy}, {dz})) = {gij} vs quadrature {re} + {im}i"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn the_energy_spectrum_and_the_tensor_carry_the_variance() {
    // int E dk = 3 sigma^2 / 2 (trapezoid in ln k), and the trace of Phi_ij is E / (2 pi k^2)
    for model in [Model::Dryden, Model::VonKarman] {
        let field = Isotropic::new(model, 1.7, 3.0);
        let (lo, hi, n) = ((1e-6f64).ln(), (1e6f64).ln(), 200_000);
        let d = (hi - lo) / n as f64;
        let int: f64 = (0..=n)
            .map(|k| {
                let kk = (lo + k as f64 * d).exp();
                (if k == 0 || k == n { 0.5 } else { 1.0 }) * field.energy(kk) * kk
            })
            .sum::<f64>()
            * d;
        // and the power-law tail beyond k = 1e6: E ~ k^-p, p = 5/3 (von Karman) or 2
        // (Dryden), so int_K^inf E = E(K) K / (p - 1) (to order (a K)^-2)
        let p = if model == Model::VonKarman { 5.0 / 3.0 } else { 2.0 };
        let total = int + field.energy(1e6) * 1e6 / (p - 1.0);
        assert!((total / (1.5 * 1.7f64.powi(2)) - 1.0).abs() < 1e-6, "{model:?}: int E = {total}");
        let k = [0.3, -0.2, 0.5];
        let t = field.tensor(k);
        let k2: f64 = k.iter().map(|x| x * x).sum();
        let trace = t[0][0] + t[1][1] + t[2][2];
        let expected = field.energy(k2.sqrt()) / (2.0 * std::f64::consts::PI * k2);
        assert!((trace / expected - 1.0).abs() < 1e-12, "{model:?}: trace {trace} vs {expected}");
        // incompressible: Phi_ij k_j = 0
        for row in t {
            let s: f64 = row.iter().zip(k).map(|(a, b)| a * b).sum();
            assert!(s.abs() < 1e-14 * expected, "{model:?}: Phi k = {s}");
        }
    }
}
