//! Numbers as people read them, in every report and table.

/// A number in about six significant digits, like C's `%.6g` (trailing zeros dropped).
pub fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".to_string();
    }
    let a = x.abs();
    if (1e-4..1e6).contains(&a) {
        let digits = (5 - a.log10().floor() as i32).clamp(0, 10) as usize;
        let s = format!("{x:.digits$}");
        if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
    } else {
        format!("{x:.5e}")
    }
}

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn numbers_read_well() {
        assert_eq!(num(31.639906), "31.6399");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(-1.5), "-1.5");
        assert_eq!(num(2.8253e-2), "0.028253");
        assert_eq!(num(1.23e-9), "1.23000e-9");
    }
}
