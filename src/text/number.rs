//! Numbers in messages: short, and exact enough to recognise the value typed.

/// The shortest text that reads back as `v`, in exponent form (`1e308`, `2.5e-7`) from 1e6
/// and below 1e-4 in magnitude, so that no message spells out hundreds of digits.
pub fn short_number(v: f64) -> String {
    let size = v.abs();
    if v == 0.0 {
        "0".to_string()
    } else if v.is_finite() && !(1e-4..1e6).contains(&size) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn large_and_small_numbers_are_short() {
        assert_eq!(short_number(1e308), "1e308");
        assert_eq!(short_number(-2.5e-7), "-2.5e-7");
        assert_eq!(short_number(2.0e6), "2e6");
        assert_eq!(short_number(999999.5), "999999.5");
        assert_eq!(short_number(0.0001), "0.0001");
        assert_eq!(short_number(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(short_number(-0.0), "0");
        assert_eq!(short_number(f64::INFINITY), "inf");
        assert_eq!(short_number(f64::NAN), "NaN");
    }

    #[test]
    fn every_number_reads_back() {
        for v in [
            1e308,
            1.234567e-300,
            5000.0,
            0.47,
            123456.789,
            f64::MIN_POSITIVE,
        ] {
            assert_eq!(short_number(v).parse::<f64>().unwrap(), v);
        }
    }
}
