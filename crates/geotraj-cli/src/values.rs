//! Parsing of numeric argument values: joint lists and numbers.

use crate::error::CliError;

/// A comma-separated list of finite numbers ([`geotraj::text::parse_values`]).
pub fn parse_list(flag: &str, text: &str) -> Result<Vec<f64>, CliError> {
    geotraj::text::parse_values(text).map_err(|e| CliError::argument(flag, e.to_string()))
}

/// A joint list in radians (or degrees with `deg`).
pub fn parse_joints(flag: &str, text: &str, deg: bool) -> Result<Vec<f64>, CliError> {
    let scale = if deg {
        std::f64::consts::PI / 180.0
    } else {
        1.0
    };
    Ok(parse_list(flag, text)?
        .into_iter()
        .map(|v| v * scale)
        .collect())
}

/// A positive finite number.
pub fn positive(flag: &str, value: f64) -> Result<f64, CliError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(CliError::argument(
            flag,
            format!("must be positive and finite, got {value}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_lists_and_rejects_bad_values() {
        assert_eq!(
            parse_list("--q", "1, 2.5,-3e-1").unwrap(),
            vec![1.0, 2.5, -0.3]
        );
        assert!(
            (parse_joints("--q", "180", true).unwrap()[0] - std::f64::consts::PI).abs() < 1e-15
        );
        for bad in ["", "1,,2", "1,x", "nan", "1,inf"] {
            assert!(parse_list("--q", bad).is_err(), "{bad:?} accepted");
        }
        assert!(positive("--duration", 0.0).is_err());
        assert!(positive("--duration", f64::NAN).is_err());
    }
}
