//! Input errors: every refusal names the field it is about.

use std::fmt;

use crate::message::Message;
use crate::msg;

/// A refused input: which field, and why. Displayed as `field: message`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError {
    /// The canonical name of the offending field (`k_seat`, `dt`, `road`, a CSV line, …).
    pub field: String,
    /// What is wrong with it, in words a user can act on (English as `Display`; the page says
    /// it in its language).
    pub message: Message,
}

impl InputError {
    /// Builds an error for `field`.
    pub fn new(field: impl Into<String>, message: Message) -> Self {
        Self {
            field: field.into(),
            message,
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
        .map_err(|_| InputError::new(field, msg!("'{text}' is not a number", text = text)))?;
    if !v.is_finite() {
        return Err(InputError::new(
            field,
            msg!("'{text}' is not a finite number", text = text),
        ));
    }
    Ok(v)
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(field: &str, value: f64) -> Result<f64, InputError> {
    if !value.is_finite() {
        Err(InputError::new(
            field,
            msg!("{value} is not a finite number", value = value),
        ))
    } else if value <= 0.0 {
        Err(InputError::new(
            field,
            msg!(
                "must be greater than 0 (got {value})",
                value = format!("{:?}", value)
            ),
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
            msg!("{value} is not a finite number", value = value),
        ))
    } else if value < 0.0 {
        Err(InputError::new(
            field,
            msg!(
                "must not be negative (got {value})",
                value = format!("{:?}", value)
            ),
        ))
    } else {
        Ok(value)
    }
}
