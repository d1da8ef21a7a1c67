//! Single-input single-output transfer functions `G(s) = num(s) / den(s)`, coefficients
//! highest power first (the SciPy / MATLAB convention).

use crate::error::{LtiError, Result};
use crate::matrix::{Matrix, check_finite_slice, check_positive};
use crate::state_space::{StateSpace, eigenvalues};
use faer::{Mat, c64};

/// A SISO transfer function `num / den`, continuous (`dt == None`) or discrete in `z`.
///
/// Construction strips leading zeros, rejects an all-zero or non-finite denominator and
/// normalizes the denominator to be monic (leading coefficient 1), as `scipy.signal`'s
/// `normalize` does.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    num: Vec<f64>,
    den: Vec<f64>,
    dt: Option<f64>,
}

fn strip(v: &[f64]) -> Vec<f64> {
    let first = v.iter().position(|&x| x != 0.0).unwrap_or(v.len());
    let out = v[first..].to_vec();
    if out.is_empty() { vec![0.0] } else { out }
}

/// Product of two polynomials (highest power first).
pub fn poly_mul(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// Sum of two polynomials (highest power first), aligned at the constant term.
pub fn poly_add(a: &[f64], b: &[f64]) -> Vec<f64> {
    let n = a.len().max(b.len());
    let mut out = vec![0.0; n];
    for (i, &x) in a.iter().enumerate() {
        out[n - a.len() + i] += x;
    }
    for (i, &x) in b.iter().enumerate() {
        out[n - b.len() + i] += x;
    }
    out
}

/// Evaluates a real polynomial (highest power first) at a complex point, by Horner.
pub fn poly_eval(p: &[f64], s: c64) -> c64 {
    p.iter().fold(c64::new(0.0, 0.0), |acc, &c| acc * s + c)
}

/// Roots of a polynomial (highest power first) as the eigenvalues of its companion matrix,
/// as `numpy.roots` computes them. Leading zeros are ignored.
pub fn poly_roots(p: &[f64]) -> Result<Vec<c64>> {
    let p = strip(p);
    let trailing = p.iter().rev().take_while(|&&x| x == 0.0).count().min(p.len() - 1);
    let q = &p[..p.len() - trailing];
    let n = q.len() - 1;
    let mut roots = vec![c64::new(0.0, 0.0); trailing];
    if n > 0 {
        let comp = Mat::from_fn(n, n, |i, j| {
            if i == 0 {
                -q[j + 1] / q[0]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        roots.extend(eigenvalues(&comp)?);
    }
    Ok(roots)
}

impl TransferFunction {
    /// A continuous transfer function in s.
    pub fn new(num: &[f64], den: &[f64]) -> Result<Self> {
        Self::build(num, den, None)
    }

    /// A discrete transfer function in z with sample time `dt` > 0 s.
    pub fn new_discrete(num: &[f64], den: &[f64], dt: f64) -> Result<Self> {
        check_positive("dt", dt)?;
        Self::build(num, den, Some(dt))
    }

    fn build(num: &[f64], den: &[f64], dt: Option<f64>) -> Result<Self> {
        check_finite_slice("num", num)?;
        check_finite_slice("den", den)?;
        let den = strip(den);
        if den == [0.0] {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "den",
                "a non-zero polynomial",
                0.0,
            )));
        }
        let lead = den[0];
        let num: Vec<f64> = strip(num).iter().map(|x| x / lead).collect();
        let den: Vec<f64> = den.iter().map(|x| x / lead).collect();
        Ok(Self { num, den, dt })
    }

    /// Numerator coefficients, highest power first (denominator made monic).
    pub fn num(&self) -> &[f64] {
        &self.num
    }
    /// Denominator coefficients, highest power first, monic.
    pub fn den(&self) -> &[f64] {
        &self.den
    }
    /// Sample time in seconds, `None` if continuous.
    pub fn dt(&self) -> Option<f64> {
        self.dt
    }

    /// Poles (roots of the denominator).
    pub fn poles(&self) -> Result<Vec<c64>> {
        poly_roots(&self.den)
    }

    /// Zeros (roots of the numerator).
    pub fn zeros(&self) -> Result<Vec<c64>> {
        if self.num == [0.0] {
            return Ok(Vec::new());
        }
        poly_roots(&self.num)
    }

    /// DC gain `num(0) / den(0)` (continuous) or `num(1) / den(1)` (discrete).
    pub fn dc_gain(&self) -> Result<f64> {
        let x = if self.dt.is_some() { c64::new(1.0, 0.0) } else { c64::new(0.0, 0.0) };
        let d = poly_eval(&self.den, x);
        if d.norm() == 0.0 {
            return Err(LtiError::Singular { what: "denominator at s = 0 (z = 1)" });
        }
        Ok((poly_eval(&self.num, x) / d).re)
    }

    /// Complex frequency response at `omega` rad/s (`s = j omega` or `z = exp(j omega dt)`).
    pub fn freq_response(&self, omega_rad_s: &[f64]) -> Vec<c64> {
        omega_rad_s
            .iter()
            .map(|&w| {
                let s = match self.dt {
                    None => c64::new(0.0, w),
                    Some(dt) => c64::new((w * dt).cos(), (w * dt).sin()),
                };
                poly_eval(&self.num, s) / poly_eval(&self.den, s)
            })
            .collect()
    }

    /// Series connection `self * other`.
    pub fn series(&self, other: &TransferFunction) -> Result<TransferFunction> {
        let dt = self.same_dt(other)?;
        Self::build(&poly_mul(&self.num, &other.num), &poly_mul(&self.den, &other.den), dt)
    }

    /// Parallel connection `self + other`.
    pub fn parallel(&self, other: &TransferFunction) -> Result<TransferFunction> {
        let dt = self.same_dt(other)?;
        let num = poly_add(&poly_mul(&self.num, &other.den), &poly_mul(&other.num, &self.den));
        Self::build(&num, &poly_mul(&self.den, &other.den), dt)
    }

    /// Feedback `self / (1 - sign * self * h)`; `sign = -1.0` is negative feedback.
    pub fn feedback(&self, h: &TransferFunction, sign: f64) -> Result<TransferFunction> {
        let dt = self.same_dt(h)?;
        if !(sign == 1.0 || sign == -1.0) {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "sign", "+1 or -1", sign,
            )));
        }
        let num = poly_mul(&self.num, &h.den);
        let loop_num: Vec<f64> = poly_mul(&self.num, &h.num).iter().map(|x| -sign * x).collect();
        let den = poly_add(&poly_mul(&self.den, &h.den), &loop_num);
        Self::build(&num, &den, dt)
    }

    fn same_dt(&self, other: &TransferFunction) -> Result<Option<f64>> {
        match (self.dt, other.dt) {
            (None, None) => Ok(None),
            (Some(a), Some(b)) if a == b => Ok(Some(a)),
            (Some(a), Some(b)) => Err(LtiError::SampleTimeMismatch(a, b)),
            _ => Err(LtiError::WrongDomain {
                operation: "connecting transfer functions",
                needed: "matching continuous/discrete",
            }),
        }
    }

    /// State-space realization in controller canonical form, exactly as `scipy.signal.tf2ss`:
    /// `A = [[-a1 .. -an], [I 0]]`, `B = e1`, `C = b[1..] - b0 a[1..]`, `D = b0`, where the
    /// numerator `b` is padded to the denominator's length. Improper functions are an error.
    pub fn to_state_space(&self) -> Result<StateSpace> {
        let n = self.den.len() - 1;
        if self.num.len() > self.den.len() {
            return Err(LtiError::Improper { num: self.num.len() - 1, den: n });
        }
        let mut b = vec![0.0; self.den.len() - self.num.len()];
        b.extend_from_slice(&self.num);
        let d0 = b[0];
        let a = Mat::from_fn(n, n, |i, j| {
            if i == 0 {
                -self.den[j + 1]
            } else if i == j + 1 {
                1.0
            } else {
                0.0
            }
        });
        let bm = Mat::from_fn(n, 1, |i, _| if i == 0 { 1.0 } else { 0.0 });
        let c = Mat::from_fn(1, n, |_, j| b[j + 1] - d0 * self.den[j + 1]);
        let d: Matrix = Mat::from_fn(1, 1, |_, _| d0);
        match self.dt {
            None => StateSpace::new(a, bm, c, d),
            Some(dt) => StateSpace::new_discrete(a, bm, c, d, dt),
        }
    }
}
