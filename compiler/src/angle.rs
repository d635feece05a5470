//! Angle strings of the model format: `"90 deg"`, `"-45deg"`, `"pi/2"`, `"-pi/2"`, `"3*pi/4"`.

use std::f64::consts::PI;

/// Parses an angle string of the model format (`"90 deg"`, `"-pi/2"`, `"3*pi/4"`) into
/// radians; `None` for anything else (plain numbers included:
/// those are not strings in the model format).
pub fn parse(text: &str) -> Option<f64> {
    let t = text.trim();
    if let Some(deg) = t.strip_suffix("deg") {
        let v: f64 = number(deg.trim_end())?;
        return Some(v.to_radians()).filter(|v| v.is_finite());
    }
    pi_expression(t)
}

/// `[sign] [k [*]] pi [/ m]`.
fn pi_expression(t: &str) -> Option<f64> {
    let (sign, rest) = match t.strip_prefix('-') {
        Some(r) => (-1.0, r.trim_start()),
        None => (1.0, t.strip_prefix('+').unwrap_or(t).trim_start()),
    };
    let at = rest.find("pi")?;
    let (before, after) = (rest[..at].trim(), rest[at + 2..].trim());
    let k = if before.is_empty() {
        1.0
    } else {
        number(before.strip_suffix('*').unwrap_or(before).trim_end())?
    };
    let m = if after.is_empty() { 1.0 } else { number(after.strip_prefix('/')?.trim_start())? };
    if m == 0.0 {
        return None;
    }
    Some(sign * k * PI / m).filter(|v| v.is_finite())
}

fn number(s: &str) -> Option<f64> {
    if s.is_empty()
        || !s.starts_with(|c: char| c.is_ascii_digit() || c == '.' || c == '-' || c == '+')
    {
        return None;
    }
    s.parse::<f64>().ok().filter(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table() {
        let cases: &[(&str, Option<f64>)] = &[
            ("90 deg", Some(PI / 2.0)),
            ("-45deg", Some(-PI / 4.0)),
            ("1.5e1 deg", Some(15f64.to_radians())),
            ("pi/2", Some(PI / 2.0)),
            ("-pi/2", Some(-PI / 2.0)),
            ("3*pi/4", Some(3.0 * PI / 4.0)),
            ("pi", Some(PI)),
            ("2pi", Some(2.0 * PI)),
            ("- pi / 3", Some(-PI / 3.0)),
            ("pi/0", None),
            ("90", None),
            ("90 rad", None),
            ("deg", None),
            ("pie", None),
            ("x*pi", None),
            ("nan deg", None),
            ("inf deg", None),
            ("1e308*pi", None),
            ("pi/1e-310", None),
        ];
        for (text, want) in cases {
            let got = parse(text);
            match (got, want) {
                (Some(g), Some(w)) => assert!((g - w).abs() < 1e-15, "{text}: {g} != {w}"),
                (None, None) => {}
                _ => panic!("{text}: got {got:?}, want {want:?}"),
            }
        }
    }
}
