//! Input errors: every refusal names the field it is about.

use std::fmt;

/// A refused input: which field, and why. Displayed as `field: message`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError {
    /// The canonical name of the offending field (`k_seat`, `dt`, `road`, a CSV line, …).
    pub field: String,
    /// What is wrong with it, in words a user can act on.
    pub message: String,
}

impl InputError {
    /// Builds an error for `field`.
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for InputError {}

/// Parses a finite number for `field`, refusing text, NaN and infinities.
pub fn parse_number(field: &str, text: &str) -> Result<f64, InputError> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| InputError::new(field, format!("'{text}' is not a number")))?;
    if !v.is_finite() {
        return Err(InputError::new(
            field,
            format!("'{text}' is not a finite number"),
        ));
    }
    Ok(v)
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(field: &str, value: f64) -> Result<f64, InputError> {
    if !value.is_finite() {
        Err(InputError::new(
            field,
            format!("{value} is not a finite number"),
        ))
    } else if value <= 0.0 {
        Err(InputError::new(
            field,
            format!("must be greater than 0 (got {value:?})"),
        ))
    } else {
        Ok(value)
    }
}

/// Checks that `value` is finite and not negative.
pub fn require_non_negative(field: &str, value: f64) -> Result<f64, InputError> {
    if !value.is_finite() {
        Err(InputError::new(
            field,
            format!("{value} is not a finite number"),
        ))
    } else if value < 0.0 {
        Err(InputError::new(
            field,
            format!("must not be negative (got {value:?})"),
        ))
    } else {
        Ok(value)
    }
}
