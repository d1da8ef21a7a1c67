//! `results/REPORT.md` from a template whose numbers are placeholders into `summary.json`.
//!
//! A placeholder is `{{path|format}}`: `path` is a dot-separated walk through the summary's
//! objects (keys) and arrays (indices); `format` is `f0`..`f6` (fixed decimals), `e1`..`e3`
//! (scientific), `pct` / `pct1` (a fraction shown in percent, 0 or 1 decimal), `int`, `yesno`
//! (a boolean) or `str` (a string value). Every placeholder must resolve: a missing value is an error, not a
//! blank, so the report cannot quote a number the run did not produce.

use serde_json::Value;

/// The value at a dot-separated path. An object key may itself hold dots (a sensitivity
/// point `lock-number-scale = 1.1`): at each object the longest run of the remaining steps
/// that is one of its keys is taken.
pub fn lookup<'a>(summary: &'a Value, path: &str) -> Result<&'a Value, String> {
    let steps: Vec<&str> = path.split('.').collect();
    let mut v = summary;
    let mut i = 0;
    while i < steps.len() {
        let (next, used) = match v {
            Value::Object(m) => (i + 1..=steps.len())
                .rev()
                .find_map(|j| m.get(&steps[i..j].join(".")).map(|x| (Some(x), j - i)))
                .unwrap_or((None, 1)),
            Value::Array(a) => (steps[i].parse::<usize>().ok().and_then(|k| a.get(k)), 1),
            _ => (None, 1),
        };
        v = next.ok_or_else(|| format!("no value at '{}' of '{path}'", steps[i]))?;
        i += used;
    }
    Ok(v)
}

/// Formats one value.
pub fn format_value(v: &Value, format: &str) -> Result<String, String> {
    if format == "str" {
        return v.as_str().map(str::to_string).ok_or_else(|| format!("{v} is not a string"));
    }
    if format == "yesno" {
        let b = v.as_bool().ok_or_else(|| format!("{v} is not a boolean"))?;
        return Ok(if b { "yes" } else { "no" }.to_string());
    }
    let x = v.as_f64().ok_or_else(|| format!("{v} is not a number"))?;
    let digits = |s: &str| s.parse::<usize>().map_err(|_| format!("unknown format '{format}'"));
    Ok(match format {
        "pct" => format!("{:.0} %", 100.0 * x),
        "pct1" => format!("{:.1} %", 100.0 * x),
        "int" => format!("{}", x.round() as i64),
        f if f.starts_with('f') => format!("{:.*}", digits(&f[1..])?, x),
        f if f.starts_with('e') => format!("{:.*e}", digits(&f[1..])?, x),
        _ => return Err(format!("unknown format '{format}'")),
    })
}

/// Replaces every `{{path|format}}` of `template` by the summary's value.
pub fn render(template: &str, summary: &Value) -> Result<String, String> {
    let mut out = String::with_capacity(template.len());
    let mut rest = template;
    while let Some(i) = rest.find("{{") {
        out.push_str(&rest[..i]);
        let after = &rest[i + 2..];
        let j = after.find("}}").ok_or_else(|| "unclosed '{{'".to_string())?;
        let inner = after[..j].trim();
        let (path, format) = inner.split_once('|').unwrap_or((inner, "str"));
        let v = lookup(summary, path.trim()).map_err(|e| format!("{{{{{inner}}}}}: {e}"))?;
        out.push_str(&format_value(v, format.trim()).map_err(|e| format!("{{{{{inner}}}}}: {e}"))?);
        rest = &after[j + 2..];
    }
    out.push_str(rest);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn placeholders_take_the_summary_values() {
        let s = json!({"a": {"rel": 0.3912, "list": [1.5, 2.25]}, "name": "x"});
        let t = "v {{a.rel|pct}} / {{a.rel|pct1}} / {{a.list.1|f2}} / {{a.list.0|e1}} / {{name}}";
        assert_eq!(render(t, &s).unwrap(), "v 39 % / 39.1 % / 2.25 / 1.5e0 / x");
        // A different summary gives a different report: nothing is typed into the template.
        let s2 = json!({"a": {"rel": 1.4, "list": [0.0, 7.0]}, "name": "y"});
        assert_eq!(render(t, &s2).unwrap(), "v 140 % / 140.0 % / 7.00 / 0.0e0 / y");
    }

    #[test]
    fn a_key_may_hold_dots() {
        let s = json!({"levels": {"x = 0.5": {"m": 2.0}, "x = 0": {"m": 9.0}}});
        assert_eq!(render("{{levels.x = 0.5.m|f1}}", &s).unwrap(), "2.0");
        // 'x = 0' is a key, '7' then is not: still an error, never another point's number
        assert!(render("{{levels.x = 0.7.m|f1}}", &s).unwrap_err().contains("no value at '7'"));
    }

    #[test]
    fn a_missing_value_or_format_is_an_error() {
        let s = json!({"a": {"b": 1.0}});
        assert!(render("{{a.c|f2}}", &s).unwrap_err().contains("no value at 'c'"));
        assert!(render("{{a.b|zz}}", &s).unwrap_err().contains("unknown format"));
        assert!(render("{{a.b|f2", &s).unwrap_err().contains("unclosed"));
        assert!(render("{{a|f2}}", &s).unwrap_err().contains("not a number"));
        assert!(render("{{a.b|yesno}}", &s).unwrap_err().contains("not a boolean"));
    }

    #[test]
    fn booleans_read_yes_or_no() {
        let s = json!({"in": true, "out": false});
        assert_eq!(render("{{in|yesno}} / {{out|yesno}}", &s).unwrap(), "yes / no");
    }
}
