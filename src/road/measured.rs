//! Measured road profiles: CSV text `x,z_left[,z_right]` (m) parsed into a
//! [`MeasuredProfile`], sampled by linear interpolation and zero outside its stretch.

use crate::error::InputError;
use crate::message::Message;
use crate::msg;
use crate::text::sheet::Sheet;
use serde::{Deserialize, Serialize};

/// A measured profile: stations x (m, strictly increasing) and the heights (m) of the left and
/// (optionally) right wheel tracks there. Without `right`, both tracks use `left`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeasuredProfile {
    /// Stations along the road (m), strictly increasing, at least 2.
    pub x: Vec<f64>,
    /// Left-track heights (m) at `x`.
    pub left: Vec<f64>,
    /// Right-track heights (m) at `x`; `None` = the same as `left`.
    pub right: Option<Vec<f64>>,
}

impl MeasuredProfile {
    /// Parses CSV text `x,z_left[,z_right]` (m), one row a line.
    ///
    /// The text is tokenised by the engine's one CSV reader
    /// ([`crate::text::sheet`]): blank lines and `#` comments (to the end of a
    /// line) are skipped; the delimiter is sniffed (comma, else `;` or tab, where a comma in a
    /// number is its decimal mark); cells may be quoted; the first remaining line may be a
    /// header if none of its fields is a number. Every row must have the same number of
    /// columns (2 or 3), finite numbers, and x strictly increasing; at least 2 rows. A refusal
    /// names the line as field `csv line N` (N counted from 1), or `csv` for the file as a
    /// whole.
    pub fn parse_csv(text: &str) -> Result<Self, InputError> {
        let mut sheet = Sheet::open(text, None)?;
        let mut x = Vec::new();
        let mut left = Vec::new();
        let mut right = Vec::new();
        let mut columns = 0usize;
        let mut prev_line = 0usize;
        while let Some(row) = sheet.next_row()? {
            let line_no = row.line;
            let field = || format!("csv line {line_no}");
            if columns == 0 {
                if !(2..=3).contains(&row.len()) {
                    return Err(InputError::new(
                        field(),
                        msg!(
                            "expected 2 or 3 columns (x,z_left[,z_right]), found {row_len}",
                            row_len = row.len()
                        ),
                    ));
                }
                columns = row.len();
            } else if row.len() != columns {
                return Err(InputError::new(
                    field(),
                    msg!(
                        "expected {columns} columns like the first row, found {row_len}",
                        columns = columns,
                        row_len = row.len()
                    ),
                ));
            }
            let names = ["x", "z_left", "z_right"];
            let mut values = [0.0; 3];
            for (j, value) in values.iter_mut().enumerate().take(columns) {
                *value = row.number(j).map_err(|m| {
                    InputError::new(field(), msg!("column {column} ({name}): {why}", column = j + 1, name = names[j], why => m))
                })?;
            }
            if let Some(&last) = x.last()
                && values[0] <= last
            {
                return Err(InputError::new(
                    field(),
                    msg!(
                        "x = {value} must be greater than the previous x = {last} (line {prev_line})",
                        value = values[0],
                        last = last,
                        prev_line = prev_line
                    ),
                ));
            }
            x.push(values[0]);
            left.push(values[1]);
            if columns == 3 {
                right.push(values[2]);
            }
            prev_line = line_no;
        }
        if x.len() < 2 {
            return Err(InputError::new(
                "csv",
                msg!(
                    "needs at least 2 data rows of x,z_left[,z_right], found {x_len}",
                    x_len = x.len()
                ),
            ));
        }
        let profile = Self {
            x,
            left,
            right: (columns == 3).then_some(right),
        };
        profile.validate()?;
        Ok(profile)
    }

    /// Checks the invariants (for profiles built or deserialized directly); field `csv`.
    pub fn validate(&self) -> Result<(), InputError> {
        let err = |m: Message| Err(InputError::new("csv", m));
        if self.x.len() < 2 {
            return err(msg!(
                "needs at least 2 stations, found {x_len}",
                x_len = self.x.len()
            ));
        }
        if self.left.len() != self.x.len() {
            return err(msg!(
                "{left_len} left heights for {x_len} stations",
                left_len = self.left.len(),
                x_len = self.x.len()
            ));
        }
        if let Some(r) = &self.right
            && r.len() != self.x.len()
        {
            return err(msg!(
                "{r_len} right heights for {x_len} stations",
                r_len = r.len(),
                x_len = self.x.len()
            ));
        }
        let all = self
            .x
            .iter()
            .chain(&self.left)
            .chain(self.right.iter().flatten());
        if let Some(v) = all.into_iter().find(|v| !v.is_finite()) {
            return err(msg!("{v} is not a finite number", v = v));
        }
        if let Some(w) = self.x.windows(2).find(|w| w[1] <= w[0]) {
            return err(msg!(
                "x must be strictly increasing ({x1} then {x2})",
                x1 = w[0],
                x2 = w[1]
            ));
        }
        for z in std::iter::once(&self.left).chain(self.right.as_ref()) {
            for (w, h) in self.x.windows(2).zip(z.windows(2)) {
                if !((h[1] - h[0]) / (w[1] - w[0])).is_finite() {
                    return err(msg!(
                        "the slope between x = {x1} and x = {x2} is not finite",
                        x1 = w[0],
                        x2 = w[1]
                    ));
                }
            }
        }
        Ok(())
    }
}

/// One track of a measured profile, ready to sample.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Table {
    x: Vec<f64>,
    z: Vec<f64>,
}

impl Table {
    /// From validated stations and heights.
    pub(crate) fn new(x: Vec<f64>, z: Vec<f64>) -> Self {
        Self { x, z }
    }

    /// Linear interpolation: height (m) and the segment's slope (m/m); at a station the slope
    /// of the segment to its right (the last station: the last segment); (0, 0) outside.
    pub(crate) fn eval(&self, x: f64) -> (f64, f64) {
        let n = self.x.len();
        let (x0, xn) = (self.x[0], self.x[n - 1]);
        if !(x0..=xn).contains(&x) {
            return (0.0, 0.0);
        }
        // first station > x, so segment i = j − 1 has x_i ≤ x < x_{i+1}
        let j = self.x.partition_point(|&xi| xi <= x).min(n - 1);
        let i = j - 1;
        let (xa, xb, za, zb) = (self.x[i], self.x[j], self.z[i], self.z[j]);
        let slope = (zb - za) / (xb - xa);
        let h = if x == xb {
            zb
        } else if x == xa {
            za
        } else {
            za + (zb - za) * ((x - xa) / (xb - xa))
        };
        (h, slope)
    }

    pub(crate) fn span(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    pub(crate) fn shortest_spacing(&self) -> f64 {
        self.x
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_interpolates() {
        let t = Table::new(vec![0.0, 1.0, 3.0], vec![0.0, 0.2, -0.2]);
        assert_eq!(t.eval(-0.1), (0.0, 0.0));
        assert_eq!(t.eval(3.1), (0.0, 0.0));
        assert_eq!(t.eval(0.0), (0.0, 0.2));
        assert_eq!(t.eval(1.0), (0.2, -0.2));
        assert_eq!(t.eval(3.0), (-0.2, -0.2));
        let (h, d) = t.eval(2.0);
        assert!((h - 0.0).abs() < 1e-15 && (d + 0.2).abs() < 1e-15);
        assert_eq!(t.span(), (0.0, 3.0));
        assert_eq!(t.shortest_spacing(), 1.0);
    }

    #[test]
    fn header_and_comments() {
        let p = MeasuredProfile::parse_csv("# survey\nx,z_left\n0,0 # start\n\n1,0.01\n").unwrap();
        assert_eq!(p.x, vec![0.0, 1.0]);
        assert_eq!(p.left, vec![0.0, 0.01]);
        assert_eq!(p.right, None);
        // a header is only allowed before the data
        let e = MeasuredProfile::parse_csv("0,0\nx,z\n1,1").unwrap_err();
        assert_eq!(e.field, "csv line 2");
    }

    #[test]
    fn shared_reader_variants() {
        // the CSV variants the record reader takes read the same profile
        let comma = MeasuredProfile::parse_csv("x,z_left\n0,0\n1.5,0.01\n").unwrap();
        for text in [
            "\"x (m)\";\"z (m)\"\n0;0\n1,5;0,01\n",
            "x\tz\n0\t0\n1.5\t0.01\n",
            "\u{feff}x,z\r\n0,0\r\n1.5,0.01\r\n",
        ] {
            assert_eq!(MeasuredProfile::parse_csv(text).unwrap(), comma, "{text:?}");
        }
    }

    #[test]
    fn validate_catches_direct_construction() {
        let p = MeasuredProfile {
            x: vec![0.0, 1.0],
            left: vec![0.0],
            right: None,
        };
        assert_eq!(p.validate().unwrap_err().field, "csv");
        let p = MeasuredProfile {
            x: vec![0.0, 0.0],
            left: vec![0.0, 0.0],
            right: None,
        };
        assert!(p.validate().is_err());
    }
}
