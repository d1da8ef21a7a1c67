//! Linear descriptor systems `E x' = A x + B u + G x_g` assembled equation by equation from
//! linear forms, and their singular-perturbation reduction.
//!
//! A [`Form`] is a linear combination of the states, their derivatives, the controls and
//! the gust inputs (the six point-model inputs `u_g v_g w_g p_g q_g r_g`, then, in a model
//! built with per-rotor inputs, `u v w` at each rotor's hub: [`Shape::gusts`]). An equation `c x_i' = f` becomes row i of the descriptor with
//! `E(i, i) = c`, `E(i, j) -= f.xd(j)`, `A(i, :) = f.x`, `B(i, :) = f.u`, `G(i, :) = f.g`.
//! Rotor equations carry body accelerations (`pbar*`, `qbar*`, `wdot_hub`), hence E; it is
//! factored once when the model is made explicit ([`Descriptor::explicit`]).
//!
//! **Residualization** ([`Descriptor::residualize`]): for fast states f (the rest s), set
//! `x_f' = 0` in their rows and eliminate them:
//! `x_f = A_ff^-1 (E_fs x_s' - A_fs x_s - B_f u - G_f x_g)`, so that
//! `(E_ss - A_sf A_ff^-1 E_fs) x_s' = (A_ss - A_sf A_ff^-1 A_fs) x_s + (B_s - A_sf A_ff^-1 B_f) u
//! + (G_s - A_sf A_ff^-1 G_f) x_g`. With `mass_coupling = false` the `E_fs` terms are dropped
//! (the quasi-static convention: a 9-state model has no acceleration feedback), which leaves
//! every static derivative unchanged (`docs/rotor-dynamics.md` section 4). Slow rows must not
//! contain derivatives of fast states (`E_sf = 0`); the builder never writes such terms.

use crate::error::{Result, VehicleError};
use faer::Mat;
use turb_lti_sim::Matrix;

/// The sizes of a form's parts: states, controls and gust inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shape {
    /// Number of states n.
    pub states: usize,
    /// Number of controls m.
    pub controls: usize,
    /// Number of gust inputs (6, or `6 + 3 N` with per-rotor inputs).
    pub gusts: usize,
}

/// A linear form over `[x (n) | x' (n) | u (m) | x_g (gusts)]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Form {
    shape: Shape,
    c: Vec<f64>,
}

impl Form {
    /// The zero form of `shape`.
    pub fn zero(shape: Shape) -> Self {
        Form { shape, c: vec![0.0; 2 * shape.states + shape.controls + shape.gusts] }
    }
    fn unit(shape: Shape, k: usize, value: f64) -> Self {
        let mut f = Form::zero(shape);
        f.c[k] = value;
        f
    }
    /// `k x_i`.
    pub fn state(shape: Shape, i: usize, k: f64) -> Self {
        Form::unit(shape, i, k)
    }
    /// `k x_i'`.
    pub fn rate(shape: Shape, i: usize, k: f64) -> Self {
        Form::unit(shape, shape.states + i, k)
    }
    /// `k u_j`.
    pub fn input(shape: Shape, j: usize, k: f64) -> Self {
        Form::unit(shape, 2 * shape.states + j, k)
    }
    /// `k x_g,j`.
    pub fn gust(shape: Shape, j: usize, k: f64) -> Self {
        Form::unit(shape, 2 * shape.states + shape.controls + j, k)
    }
    /// `self + k other`.
    pub fn plus(mut self, k: f64, other: &Form) -> Self {
        debug_assert_eq!(self.shape, other.shape, "forms of one model");
        for (a, b) in self.c.iter_mut().zip(&other.c) {
            *a += k * b;
        }
        self
    }
    /// `k self`.
    pub fn times(mut self, k: f64) -> Self {
        self.c.iter_mut().for_each(|a| *a *= k);
        self
    }
    /// `sum_k coef_k forms_k`.
    pub fn combination(shape: Shape, terms: &[(f64, &Form)]) -> Self {
        terms.iter().fold(Form::zero(shape), |acc, (k, f)| acc.plus(*k, f))
    }
    /// The coefficient of `x'_j`.
    pub fn rate_coefficient(&self, j: usize) -> f64 {
        self.c[self.shape.states + j]
    }
}

/// Component-wise linear maps on form triples (vectors of forms).
pub type Vec3 = [Form; 3];

/// `sum_j m[i][j] v[j]` for a 3x3 matrix of numbers and a vector of forms.
pub fn apply(m: &[[f64; 3]; 3], v: &Vec3) -> Vec3 {
    let shape = v[0].shape;
    [0, 1, 2]
        .map(|i| Form::combination(shape, &[(m[i][0], &v[0]), (m[i][1], &v[1]), (m[i][2], &v[2])]))
}

/// `sum_i m[i][j] v[i]` (the transpose of `m` applied).
pub fn apply_transpose(m: &[[f64; 3]; 3], v: &Vec3) -> Vec3 {
    let t = [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[j][i]));
    apply(&t, v)
}

/// `w x r` for a vector of forms w and a constant vector r.
pub fn cross_const(w: &Vec3, r: [f64; 3]) -> Vec3 {
    let shape = w[0].shape;
    [
        Form::combination(shape, &[(r[2], &w[1]), (-r[1], &w[2])]),
        Form::combination(shape, &[(r[0], &w[2]), (-r[2], &w[0])]),
        Form::combination(shape, &[(r[1], &w[0]), (-r[0], &w[1])]),
    ]
}

/// `r x F` for a constant vector r and a vector of forms F.
pub fn const_cross(r: [f64; 3], f: &Vec3) -> Vec3 {
    cross_const(f, r).map(|x| x.times(-1.0))
}

/// A descriptor system with named states.
#[derive(Debug, Clone)]
pub struct Descriptor {
    /// E (n x n).
    pub e: Matrix,
    /// A (n x n).
    pub a: Matrix,
    /// B (n x m).
    pub b: Matrix,
    /// G (n x gusts), the gust matrix: the point-model columns `u_g .. r_g` first.
    pub g: Matrix,
}

impl Descriptor {
    /// Builds the descriptor from one equation per state: `rows[i] = (c_i, f_i)` for
    /// `c_i x_i' = f_i` (the builder writes exactly one per state).
    pub(crate) fn from_rows(shape: Shape, rows: &[(f64, Form)]) -> Self {
        let Shape { states: n, controls: m, gusts: ng } = shape;
        assert_eq!(rows.len(), n, "one equation per state");
        let mut e = Matrix::zeros(n, n);
        let mut a = Matrix::zeros(n, n);
        let mut b = Matrix::zeros(n, m);
        let mut g = Matrix::zeros(n, ng);
        for (i, (c, f)) in rows.iter().enumerate() {
            e[(i, i)] = *c;
            for j in 0..n {
                e[(i, j)] -= f.c[n + j];
                a[(i, j)] = f.c[j];
            }
            for j in 0..m {
                b[(i, j)] = f.c[2 * n + j];
            }
            for j in 0..ng {
                g[(i, j)] = f.c[2 * n + m + j];
            }
        }
        Descriptor { e, a, b, g }
    }

    /// `(A, B, G)` of the explicit system `x' = E^-1 A x + E^-1 B u + E^-1 G x_g`.
    pub fn explicit(&self) -> Result<(Matrix, Matrix, Matrix)> {
        let n = self.e.nrows();
        let (m, ng) = (self.b.ncols(), self.g.ncols());
        let mut rhs = Mat::zeros(n, n + m + ng);
        rhs.as_mut().submatrix_mut(0, 0, n, n).copy_from(&self.a);
        rhs.as_mut().submatrix_mut(0, n, n, m).copy_from(&self.b);
        rhs.as_mut().submatrix_mut(0, n + m, n, ng).copy_from(&self.g);
        let x = solve(&self.e, &rhs, "the mass matrix E of the rotor equations")?;
        Ok((
            x.as_ref().submatrix(0, 0, n, n).to_owned(),
            x.as_ref().submatrix(0, n, n, m).to_owned(),
            x.as_ref().submatrix(0, n + m, n, ng).to_owned(),
        ))
    }

    /// Residualizes the states with `fast[i] = true` (see the module docs); returns the
    /// reduced descriptor over the remaining states, in their order.
    pub fn residualize(&self, fast: &[bool], mass_coupling: bool) -> Result<Descriptor> {
        let n = self.e.nrows();
        if fast.len() != n {
            return Err(VehicleError::Field {
                field: "descriptor",
                problem: format!("{} fast-state flags for {n} states", fast.len()),
            });
        }
        let (m, ng) = (self.b.ncols(), self.g.ncols());
        let slow_idx: Vec<usize> = (0..n).filter(|&i| !fast[i]).collect();
        let fast_idx: Vec<usize> = (0..n).filter(|&i| fast[i]).collect();
        let (ns, nf) = (slow_idx.len(), fast_idx.len());
        let pick = |mat: &Matrix, rows: &[usize], cols: &[usize]| {
            Matrix::from_fn(rows.len(), cols.len(), |i, j| mat[(rows[i], cols[j])])
        };
        let all_m: Vec<usize> = (0..m).collect();
        let all_g: Vec<usize> = (0..ng).collect();
        let e_sf = pick(&self.e, &slow_idx, &fast_idx);
        if (0..ns).any(|i| (0..nf).any(|j| e_sf[(i, j)] != 0.0)) {
            return Err(VehicleError::Field {
                field: "descriptor",
                problem: "a slow equation contains the derivative of a fast state".into(),
            });
        }
        let a_ff = pick(&self.a, &fast_idx, &fast_idx);
        // rhs = [A_fs, B_f, G_f, E_fs]
        let mut rhs = Matrix::zeros(nf, ns + m + ng + ns);
        rhs.as_mut().submatrix_mut(0, 0, nf, ns).copy_from(pick(&self.a, &fast_idx, &slow_idx));
        rhs.as_mut().submatrix_mut(0, ns, nf, m).copy_from(pick(&self.b, &fast_idx, &all_m));
        rhs.as_mut().submatrix_mut(0, ns + m, nf, ng).copy_from(pick(&self.g, &fast_idx, &all_g));
        if mass_coupling {
            rhs.as_mut()
                .submatrix_mut(0, ns + m + ng, nf, ns)
                .copy_from(pick(&self.e, &fast_idx, &slow_idx));
        }
        let sol = solve(&a_ff, &rhs, "A_ff of the residualized states")?;
        let a_sf = pick(&self.a, &slow_idx, &fast_idx);
        let corr = &a_sf * &sol; // A_sf A_ff^-1 [A_fs, B_f, G_f, E_fs]
        let sub = |k0: usize, w: usize| corr.as_ref().submatrix(0, k0, ns, w).to_owned();
        Ok(Descriptor {
            e: &pick(&self.e, &slow_idx, &slow_idx) - &sub(ns + m + ng, ns),
            a: &pick(&self.a, &slow_idx, &slow_idx) - &sub(0, ns),
            b: &pick(&self.b, &slow_idx, &all_m) - &sub(ns, m),
            g: &pick(&self.g, &slow_idx, &all_g) - &sub(ns + m, ng),
        })
    }
}

fn solve(a: &Matrix, b: &Matrix, what: &'static str) -> Result<Matrix> {
    Ok(turb_lti_sim::matrix::solve(a, b, what)?)
}
