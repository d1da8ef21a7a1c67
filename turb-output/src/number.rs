//! Numbers as text: the shortest form that reads back exactly, for files and messages.

/// Appends the finite `v` in Rust's shortest round-trip form: plain decimals (`Display`:
/// `0`, `-3`, `0.0123`) for magnitudes in [1e-5, 1e16), exponent notation (`ryu`: `1e-320`,
/// `2.5e20`) outside, where plain decimals would run to hundreds of digits. Both read back
/// exactly.
pub fn push_number(s: &mut String, v: f64) {
    use std::fmt::Write as _;
    let a = v.abs();
    if v == 0.0 || (1e-5..1e16).contains(&a) {
        let _ = write!(s, "{v}");
    } else {
        let mut buf = ryu::Buffer::new();
        s.push_str(buf.format_finite(v));
    }
}

/// `v` as [`push_number`] writes it (`inf` and `NaN` as themselves): for messages, where
/// a user's `1e308` must not come back as 309 digits.
pub fn number(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    let mut s = String::new();
    push_number(&mut s, v);
    s
}
