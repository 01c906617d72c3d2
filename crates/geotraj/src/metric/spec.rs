//! Metrics written as text: a sum of weighted terms, `TERM[+TERM...]` with `TERM = [WEIGHT*]NAME`.
//!
//! Names: `pose` (the paper's pose metric with length scale `L`), `joint` (identity joint
//! metric; its weight defaults to `lambda`), `kinetic` (the kinetic-energy metric `M(q)`).
//! Examples: `pose`, `joint`, `pose+joint`, `pose+0.01*joint`, `kinetic`, `pose+0.1*kinetic`.
//! Units of the squared length `g(qd, qd)` of each term: pose `|dP|^2 / L^2 + |dR|_F^2`
//! (dimensionless per s^2); joint `|qd|^2` (rad^2/s^2); kinetic `qd^T M qd` = twice the kinetic
//! energy (kg m^2/s^2 = J). A weight multiplies its term's squared length, so it carries the
//! units that make the terms comparable (e.g. 1/J for a kinetic term beside a pose term).
//!
//! Grammar details: names are lower case; whitespace around terms, weights and names is
//! ignored; a weight is a positive finite decimal number (`0.1`, `1e-3`, `1e+3`: a `+` right
//! after a number's exponent marker belongs to the number, not the sum); each name appears at
//! most once.

use super::{JointMetric, Metric, MetricTerm, PoseMetric, WeightedTerm};
use thiserror::Error;

/// The term names, as listed in errors.
const KNOWN: &str = "pose, joint, kinetic";

/// Why a metric text does not parse; each message names the term and says what to write.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum MetricSpecError {
    /// Nothing but white space.
    #[error("empty metric; give a sum of terms such as pose, kinetic or pose+0.01*joint")]
    Empty,
    /// A `+` with nothing on one side.
    #[error("term {index} of {text:?} is empty: each '+' must join two terms")]
    EmptyTerm {
        /// 1-based index of the term.
        index: usize,
        /// The whole text.
        text: String,
    },
    /// `2*3*kinetic`.
    #[error(
        "term {term:?} has more than one '*'; a term is NAME or WEIGHT*NAME (give one weight)"
    )]
    SeveralWeights {
        /// The term.
        term: String,
    },
    /// `*kinetic`.
    #[error("term {term:?} has no weight before '*'")]
    MissingWeight {
        /// The term.
        term: String,
    },
    /// `0.1*`.
    #[error("term {term:?} has a weight but no name after '*'; known terms: {KNOWN}")]
    MissingName {
        /// The term.
        term: String,
    },
    /// `kinetic*0.1`.
    #[error("term {term:?}: the weight goes before the name, as in {weight}*{name}")]
    WeightAfterName {
        /// The term.
        term: String,
        /// Its name.
        name: String,
        /// Its weight, as written.
        weight: String,
    },
    /// `2e+3` alone.
    #[error(
        "term {name:?} is a number without a name; a weighted term is WEIGHT*NAME, as in \
         {name}*kinetic"
    )]
    NumberWithoutName {
        /// The number, as written.
        name: String,
    },
    /// `KINETIC`.
    #[error("unknown term {name:?}; term names are lower case: {}", name.to_ascii_lowercase())]
    UpperCaseName {
        /// The name, as written.
        name: String,
    },
    /// Not one of the names.
    #[error("unknown term {name:?}; known terms: {KNOWN}")]
    UnknownName {
        /// The name, as written.
        name: String,
    },
    /// A name given twice.
    #[error("term {name} appears twice; give one weight")]
    Repeated {
        /// The name.
        name: String,
    },
    /// `x*kinetic`.
    #[error("weight {text:?} of {name} is not a number")]
    NotANumber {
        /// The term's name.
        name: String,
        /// The weight, as written.
        text: String,
    },
    /// `nan*kinetic`, `inf*kinetic`.
    #[error("weight of {name} is {text}; a weight must be a positive finite number")]
    NotFinite {
        /// The term's name.
        name: String,
        /// The weight, as written.
        text: String,
    },
    /// A numeral that rounds to infinity.
    #[error(
        "weight {text} of {name} is too large to represent (overflows to infinity); a weight \
         must be at most {:e}",
        f64::MAX
    )]
    Overflow {
        /// The term's name.
        name: String,
        /// The weight, as written.
        text: String,
    },
    /// A numeral with non-zero digits that rounds to 0.
    #[error(
        "weight {text} of {name} is too small to represent (underflows to 0); a weight must be \
         at least {:e}",
        f64::from_bits(1)
    )]
    Underflow {
        /// The term's name.
        name: String,
        /// The weight, as written.
        text: String,
    },
    /// Zero or negative.
    #[error("weight of {name} must be positive, got {text}")]
    NotPositive {
        /// The term's name.
        name: String,
        /// The weight, as written.
        text: String,
    },
    /// A default weight (the `lambda` of `joint`) that is not positive and finite.
    #[error("weight of {name} must be positive and finite, got {weight}")]
    BadDefaultWeight {
        /// The term's name.
        name: String,
        /// The weight.
        weight: f64,
    },
}

/// The metric text that asks the planner to choose the metric per move
/// ([`crate::planner::PlanOptions::auto_metric`]): not a metric itself, so [`parse_metric`]
/// does not accept it; [`is_auto_metric`] recognises it.
pub const AUTO_METRIC: &str = "auto";

/// True when `text` (spaces around it ignored) is [`AUTO_METRIC`].
pub fn is_auto_metric(text: &str) -> bool {
    text.trim() == AUTO_METRIC
}

/// The metric of `text` for an `n`-joint robot: `pose` with length scale `length_scale` (m),
/// `joint` (identity) with default weight `lambda`, `kinetic`.
pub fn parse_metric(
    text: &str,
    n: usize,
    length_scale: f64,
    lambda: f64,
) -> Result<Metric, MetricSpecError> {
    if text.trim().is_empty() {
        return Err(MetricSpecError::Empty);
    }
    let mut terms = Vec::new();
    let mut seen: Vec<&str> = Vec::new();
    for (index, raw) in split_terms(text).into_iter().enumerate() {
        let item = raw.trim();
        let term = || item.to_string();
        if item.is_empty() {
            return Err(MetricSpecError::EmptyTerm {
                index: index + 1,
                text: text.to_string(),
            });
        }
        let (weight_text, name) = match item.split_once('*') {
            Some((_, rest)) if rest.contains('*') => {
                return Err(MetricSpecError::SeveralWeights { term: term() })
            }
            Some((w, name)) => (Some(w.trim()), name.trim()),
            None => (None, item),
        };
        if let Some(w) = weight_text {
            if w.is_empty() {
                return Err(MetricSpecError::MissingWeight { term: term() });
            }
            if name.is_empty() {
                return Err(MetricSpecError::MissingName { term: term() });
            }
            if is_name(w) && name.parse::<f64>().is_ok() {
                return Err(MetricSpecError::WeightAfterName {
                    term: term(),
                    name: w.to_string(),
                    weight: name.to_string(),
                });
            }
        }
        let (default_weight, metric_term) = match name {
            "pose" => (1.0, MetricTerm::Pose(PoseMetric { length_scale })),
            "joint" => (lambda, MetricTerm::Joint(JointMetric::identity(n))),
            "kinetic" => (1.0, MetricTerm::Kinetic),
            other => return Err(unknown_term(other)),
        };
        if seen.contains(&name) {
            return Err(MetricSpecError::Repeated {
                name: name.to_string(),
            });
        }
        seen.push(name);
        let weight = match weight_text {
            Some(w) => parse_weight(w, name)?,
            None => default_weight,
        };
        if !(weight > 0.0 && weight.is_finite()) {
            // Only a default weight can get here.
            return Err(MetricSpecError::BadDefaultWeight {
                name: name.to_string(),
                weight,
            });
        }
        terms.push(WeightedTerm {
            weight,
            term: metric_term,
        });
    }
    Ok(Metric::from_terms(terms))
}

/// Splits `text` at the `+` signs that join terms. A `+` right after the `e` or `E` of a
/// number (the exponent's sign, as in `1e+3`) belongs to that number.
fn split_terms(text: &str) -> Vec<&str> {
    let mut pieces = Vec::new();
    let mut start = 0;
    for (i, c) in text.char_indices() {
        if c == '+' && !ends_in_exponent_marker(&text[start..i]) {
            pieces.push(&text[start..i]);
            start = i + 1;
        }
    }
    pieces.push(&text[start..]);
    pieces
}

/// True when `before` (a term up to a `+`) is a decimal mantissa followed by `e` or `E`:
/// optionally signed digits with at most one `.`, at least one digit.
fn ends_in_exponent_marker(before: &str) -> bool {
    let Some(mantissa) = before.trim_start().strip_suffix(['e', 'E']) else {
        return false;
    };
    let digits = mantissa.strip_prefix('-').unwrap_or(mantissa);
    digits.chars().any(|c| c.is_ascii_digit())
        && digits.chars().all(|c| c.is_ascii_digit() || c == '.')
        && digits.matches('.').count() <= 1
}

/// True for a known term name.
fn is_name(text: &str) -> bool {
    matches!(text, "pose" | "joint" | "kinetic")
}

/// The error for a name that is not a term: a number without a name and the wrong case get
/// their own.
fn unknown_term(name: &str) -> MetricSpecError {
    let name = name.to_string();
    if name.parse::<f64>().is_ok() {
        MetricSpecError::NumberWithoutName { name }
    } else if is_name(&name.to_ascii_lowercase()) {
        MetricSpecError::UpperCaseName { name }
    } else {
        MetricSpecError::UnknownName { name }
    }
}

/// The weight `text` of term `name`: a positive finite number. A numeral that rounds to 0 or to
/// infinity is named as too small or too large to represent, not as "0" or "inf".
fn parse_weight(text: &str, name: &str) -> Result<f64, MetricSpecError> {
    let (name, text_owned) = (name.to_string(), text.to_string());
    let w: f64 = text.parse().map_err(|_| MetricSpecError::NotANumber {
        name: name.clone(),
        text: text_owned.clone(),
    })?;
    let numeral = text.chars().any(|c| c.is_ascii_digit());
    let negative = text.starts_with('-');
    let (name, text) = (name, text_owned);
    if w.is_nan() || (w.is_infinite() && !negative && !numeral) {
        return Err(MetricSpecError::NotFinite { name, text });
    }
    if w.is_infinite() && !negative {
        return Err(MetricSpecError::Overflow { name, text });
    }
    if w == 0.0 && !negative && has_nonzero_mantissa(&text) {
        return Err(MetricSpecError::Underflow { name, text });
    }
    if w <= 0.0 {
        return Err(MetricSpecError::NotPositive { name, text });
    }
    Ok(w)
}

/// True when the digits before the exponent of `text` are not all zero.
fn has_nonzero_mantissa(text: &str) -> bool {
    text.split(['e', 'E'])
        .next()
        .is_some_and(|m| m.chars().any(|c| matches!(c, '1'..='9')))
}

#[cfg(test)]
mod tests {
    use super::*;

    const L: f64 = 1e-3;
    const LAMBDA: f64 = 0.25;

    /// `(name, weight)` of each term of `text`, for a 7-joint robot.
    fn terms(text: &str) -> Vec<(&'static str, f64)> {
        let metric =
            parse_metric(text, 7, L, LAMBDA).unwrap_or_else(|e| panic!("{text:?} refused: {e}"));
        metric
            .terms()
            .iter()
            .map(|t| {
                let name = match &t.term {
                    MetricTerm::Pose(p) => {
                        assert_eq!(p.length_scale, L);
                        "pose"
                    }
                    MetricTerm::Joint(j) => {
                        assert_eq!(j, &JointMetric::identity(7));
                        "joint"
                    }
                    MetricTerm::Kinetic => "kinetic",
                };
                (name, t.weight)
            })
            .collect()
    }

    fn error(text: &str) -> String {
        match parse_metric(text, 7, L, LAMBDA) {
            Ok(m) => panic!("{text:?} accepted as {m:?}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn valid_forms_give_their_terms_and_weights() {
        assert_eq!(terms("kinetic"), [("kinetic", 1.0)]);
        assert_eq!(terms("joint"), [("joint", LAMBDA)]);
        assert_eq!(terms("pose+kinetic"), [("pose", 1.0), ("kinetic", 1.0)]);
        assert_eq!(terms("pose+0.1*kinetic"), [("pose", 1.0), ("kinetic", 0.1)]);
        assert_eq!(
            terms("pose+1e-3*joint+kinetic"),
            [("pose", 1.0), ("joint", 1e-3), ("kinetic", 1.0)]
        );
        assert_eq!(terms("1e+3*kinetic"), [("kinetic", 1000.0)]);
        assert_eq!(
            terms("2.5E+2*pose+joint"),
            [("pose", 250.0), ("joint", LAMBDA)]
        );
        assert_eq!(
            terms("pose+.5e+1*kinetic"),
            [("pose", 1.0), ("kinetic", 5.0)]
        );
        assert_eq!(
            terms(" pose + 0.1 * kinetic + 2 *joint "),
            [("pose", 1.0), ("kinetic", 0.1), ("joint", 2.0)]
        );
        // A subnormal weight is positive and representable.
        assert_eq!(terms("1e-310*kinetic"), [("kinetic", 1e-310)]);
    }

    #[test]
    fn each_malformed_form_gives_its_own_error() {
        let cases = [
            ("pose+", "term 2 of \"pose+\" is empty"),
            ("pose++kinetic", "term 2 of \"pose++kinetic\" is empty"),
            ("+pose", "term 1 of \"+pose\" is empty"),
            ("", "empty metric"),
            ("   ", "empty metric"),
            ("0.1*", "has a weight but no name after '*'"),
            ("*kinetic", "has no weight before '*'"),
            ("-1*kinetic", "weight of kinetic must be positive, got -1"),
            ("0*kinetic", "weight of kinetic must be positive, got 0"),
            (
                "-1e-400*kinetic",
                "weight of kinetic must be positive, got -1e-400",
            ),
            (
                "-1e400*kinetic",
                "weight of kinetic must be positive, got -1e400",
            ),
            (
                "nan*kinetic",
                "weight of kinetic is nan; a weight must be a positive finite",
            ),
            (
                "inf*kinetic",
                "weight of kinetic is inf; a weight must be a positive finite",
            ),
            (
                "1e400*kinetic",
                "weight 1e400 of kinetic is too large to represent (overflows",
            ),
            (
                "1e-400*kinetic",
                "weight 1e-400 of kinetic is too small to represent (underflows to 0)",
            ),
            ("x*kinetic", "weight \"x\" of kinetic is not a number"),
            (
                "kinetic*0.1",
                "the weight goes before the name, as in 0.1*kinetic",
            ),
            (
                "KINETIC",
                "unknown term \"KINETIC\"; term names are lower case: kinetic",
            ),
            (
                "pose+kinetc",
                "unknown term \"kinetc\"; known terms: pose, joint, kinetic",
            ),
            ("2*3*kinetic", "has more than one '*'"),
            (
                "kinetic+kinetic",
                "term kinetic appears twice; give one weight",
            ),
            (
                "pose+0.1*joint+2*pose",
                "term pose appears twice; give one weight",
            ),
            ("kinetic+2e+3", "term \"2e+3\" is a number without a name"),
        ];
        for (text, expected) in cases {
            let e = error(text);
            assert!(e.contains(expected), "{text:?}: {e}");
        }
        // The default weight (lambda) is checked too.
        let e = parse_metric("pose+joint", 7, L, 0.0).unwrap_err();
        assert_eq!(
            e,
            MetricSpecError::BadDefaultWeight {
                name: "joint".into(),
                weight: 0.0
            }
        );
    }

    #[test]
    fn the_split_keeps_only_an_exponent_sign_inside_a_number() {
        assert_eq!(split_terms("1e+3*kinetic"), ["1e+3*kinetic"]);
        assert_eq!(split_terms("pose+1e-3*joint"), ["pose", "1e-3*joint"]);
        // `pose` ends in `e` but is not a number: its `+` joins terms.
        assert_eq!(split_terms("pose+kinetic"), ["pose", "kinetic"]);
        assert_eq!(split_terms("joint+1.5E+2*pose"), ["joint", "1.5E+2*pose"]);
        assert_eq!(split_terms("pose++kinetic"), ["pose", "", "kinetic"]);
        assert_eq!(split_terms("e+pose"), ["e", "pose"]);
        assert_eq!(split_terms("1.2.3e+pose"), ["1.2.3e", "pose"]);
    }
}
