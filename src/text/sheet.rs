//! CSV text → rows of cells, shared by the accelerometer-record reader and the road-profile
//! reader: delimiter sniffing, `#` comments, blank lines, quoted cells, decimal commas and
//! header detection, with the line number of every row.
//!
//! Rules (the same for every file the engine reads):
//! - A leading UTF-8 byte-order mark is ignored.
//! - `#` starts a comment to the end of its line (outside double quotes); blank lines and
//!   lines holding only a comment are skipped. Line numbers count every line from 1.
//! - The delimiter is sniffed on the first line with content (outside quotes, before a
//!   comment): a tab if it has one, else `;` if it has one, else `,`. So phyphox's "Comma,
//!   decimal point", "Tabulator, decimal point/comma" and "Semicolon, decimal point/comma"
//!   exports and plain comma CSV all read.
//! - Cells may be double-quoted (`"Time (s)"`, `""` for a quote inside); every cell is
//!   trimmed of surrounding white space (so `\r\n` line ends are fine).
//! - Numbers: Rust's float syntax (`-1.5`, `3.05E-5`, `.5`); in a file whose delimiter is
//!   not a comma, a comma inside a number is its decimal mark (`3,05E-5`: phyphox's "decimal
//!   comma" exports). NaN and infinities are refused.
//! - The first row with content is a header if none of its cells has a number's syntax
//!   (`NaN` and `inf` count as numbers, to be refused as such); a header is only recognised
//!   there.

use csv::{ReaderBuilder, StringRecord, Terminator};

use crate::error::InputError;
use crate::message::Message;
use crate::msg;

/// A CSV text opened for reading: the sniffed delimiter, the header (if the first row is one)
/// and the data rows, read one at a time with [`next_row`](Sheet::next_row).
pub struct Sheet<'a> {
    reader: csv::Reader<CommentStripper<'a>>,
    record: StringRecord,
    delimiter: u8,
    header: Option<Header>,
    /// The first row, when it is data (already read to decide about the header).
    pending: Option<(usize, StringRecord)>,
    /// Where messages name the text: `"<name>: csv"` or `"csv"`.
    origin: String,
}

/// The header row: its line and its cells (trimmed, quotes removed).
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    /// Line number (from 1) of the header.
    pub line: usize,
    /// The header's cells, in column order.
    pub cells: Vec<String>,
}

/// One data row: its line number and cells.
#[derive(Debug, Clone, Copy)]
pub struct Row<'r> {
    /// Line number (from 1) where the row starts.
    pub line: usize,
    record: &'r StringRecord,
    decimal_comma: bool,
}

impl<'r> Row<'r> {
    /// Number of cells in the row.
    pub fn len(&self) -> usize {
        self.record.len()
    }

    /// True if the row has no cells (never the case for a returned row).
    pub fn is_empty(&self) -> bool {
        self.record.is_empty()
    }

    /// True if a comma inside a number is its decimal mark (the file's delimiter is not a
    /// comma).
    pub fn decimal_comma(&self) -> bool {
        self.decimal_comma
    }

    /// Cell `i` (trimmed), `None` beyond the row's end.
    pub fn cell(&self, i: usize) -> Option<&'r str> {
        self.record.get(i).map(str::trim)
    }

    /// Cell `i` as a finite number; the error is the reason in words ("missing value",
    /// "'abc' is not a number", …).
    pub fn number(&self, i: usize) -> Result<f64, Message> {
        match self.cell(i) {
            None => Err(msg!("missing value (the row is too short)")),
            Some(c) => parse_cell(c, self.decimal_comma),
        }
    }
}

impl<'a> Sheet<'a> {
    /// Opens `text`; `name` (a file name, or `None`) prefixes the `csv` of error fields.
    /// Reads the first row to decide whether it is a header. An empty text is not an error
    /// here: it has no header and no rows.
    pub fn open(text: &'a str, name: Option<&str>) -> Result<Self, InputError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let delimiter = sniff_delimiter(text);
        let reader = ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .terminator(Terminator::Any(b'\n'))
            .delimiter(delimiter)
            .from_reader(CommentStripper::new(text.as_bytes()));
        let origin = match name {
            Some(n) => format!("{n}: csv"),
            None => "csv".to_owned(),
        };
        let mut sheet = Sheet {
            reader,
            record: StringRecord::new(),
            delimiter,
            header: None,
            pending: None,
            origin,
        };
        if let Some(line) = sheet.advance()? {
            let decimal_comma = sheet.decimal_comma();
            let is_header = !sheet
                .record
                .iter()
                .any(|c| looks_like_number(c.trim(), decimal_comma));
            if is_header {
                sheet.header = Some(Header {
                    line,
                    cells: sheet.record.iter().map(|c| c.trim().to_owned()).collect(),
                });
            } else {
                sheet.pending = Some((line, sheet.record.clone()));
            }
        }
        Ok(sheet)
    }

    /// The delimiter in use (`b','`, `b';'` or `b'\t'`).
    pub fn delimiter(&self) -> u8 {
        self.delimiter
    }

    /// True if a comma inside a number is read as the decimal mark (delimiter not a comma).
    pub fn decimal_comma(&self) -> bool {
        self.delimiter != b','
    }

    /// Number of cells of the first row when it is data (no header), `None` otherwise or for
    /// an empty text.
    pub fn first_row_len(&self) -> Option<usize> {
        self.pending.as_ref().map(|(_, r)| r.len())
    }

    /// The header, if the first row is one.
    pub fn header(&self) -> Option<&Header> {
        self.header.as_ref()
    }

    /// The error field for line `line`: `"<name>: csv line N"`.
    pub fn line_field(&self, line: usize) -> String {
        format!("{} line {line}", self.origin)
    }

    /// The error field for the text as a whole: `"<name>: csv"`.
    pub fn file_field(&self) -> &str {
        &self.origin
    }

    /// The next data row, `None` at the end. Rows whose cells are all empty are skipped.
    pub fn next_row(&mut self) -> Result<Option<Row<'_>>, InputError> {
        let decimal_comma = self.decimal_comma();
        if let Some((line, rec)) = self.pending.take() {
            self.record = rec;
            return Ok(Some(Row {
                line,
                record: &self.record,
                decimal_comma,
            }));
        }
        match self.advance()? {
            Some(line) => Ok(Some(Row {
                line,
                record: &self.record,
                decimal_comma,
            })),
            None => Ok(None),
        }
    }

    /// Reads the next non-blank record into `self.record`; returns its line.
    fn advance(&mut self) -> Result<Option<usize>, InputError> {
        loop {
            match self.reader.read_record(&mut self.record) {
                Ok(false) => return Ok(None),
                Ok(true) => {
                    if self.record.iter().all(|c| c.trim().is_empty()) {
                        continue;
                    }
                    let line = self
                        .record
                        .position()
                        .map_or(0, |p| usize::try_from(p.line()).unwrap_or(usize::MAX));
                    return Ok(Some(line));
                }
                Err(e) => {
                    let line = e.position().map_or(0, |p| p.line());
                    return Err(InputError::new(
                        format!("{} line {line}", self.origin),
                        msg!("broken CSV: {e}", e = e),
                    ));
                }
            }
        }
    }
}

/// Parses one trimmed cell as a finite number; with `decimal_comma`, a `,` is the decimal
/// mark.
pub fn parse_cell(cell: &str, decimal_comma: bool) -> Result<f64, Message> {
    if cell.is_empty() {
        return Err(msg!("missing value"));
    }
    let parsed = if decimal_comma && cell.contains(',') {
        cell.replace(',', ".").parse::<f64>()
    } else {
        cell.parse::<f64>()
    };
    match parsed {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(msg!("'{text}' is not a finite number", text = shown(cell))),
        Err(_) => Err(msg!("'{text}' is not a number", text = shown(cell))),
    }
}

/// `text` as messages show it: on one line (control characters escaped) and at most 40
/// characters (an unclosed quote can make a cell of the rest of the file).
pub fn shown(text: &str) -> String {
    let mut out = String::new();
    for (i, c) in text.chars().enumerate() {
        if i == 40 {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// True if `cell` has a number's syntax (NaN and infinities included: a header is text).
fn looks_like_number(cell: &str, decimal_comma: bool) -> bool {
    if decimal_comma && cell.contains(',') {
        cell.replace(',', ".").parse::<f64>().is_ok()
    } else {
        cell.parse::<f64>().is_ok()
    }
}

/// The delimiter of the first line with content: tab, else `;`, else `,`.
fn sniff_delimiter(text: &str) -> u8 {
    for line in text.lines() {
        let content = strip_comment(line);
        if content.trim().is_empty() {
            continue;
        }
        let mut in_quotes = false;
        let (mut tab, mut semi) = (false, false);
        for b in content.bytes() {
            match b {
                b'"' => in_quotes = !in_quotes,
                b'\t' if !in_quotes => tab = true,
                b';' if !in_quotes => semi = true,
                _ => {}
            }
        }
        return if tab {
            b'\t'
        } else if semi {
            b';'
        } else {
            b','
        };
    }
    b','
}

/// The part of `line` before a `#` that is outside double quotes.
fn strip_comment(line: &str) -> &str {
    let mut in_quotes = false;
    for (i, b) in line.bytes().enumerate() {
        match b {
            b'"' => in_quotes = !in_quotes,
            b'#' if !in_quotes => return &line[..i],
            _ => {}
        }
    }
    line
}

/// An `io::Read` over the text that drops `#` comments (outside quotes) up to the end of
/// their line. A line left empty (blank, or only a comment) becomes a single space: the CSV
/// reader would silently drop an empty line and then misplace the next record's line
/// number; a one-space line is a record of one empty cell, which [`Sheet`] skips. The quote
/// state restarts at every line.
struct CommentStripper<'a> {
    text: &'a [u8],
    pos: usize,
    in_quotes: bool,
    in_comment: bool,
    /// Bytes written for the current line (comments excluded).
    line_bytes: usize,
    /// A newline still to write after the space of an empty line.
    pending_newline: bool,
}

impl<'a> CommentStripper<'a> {
    fn new(text: &'a [u8]) -> Self {
        Self {
            text,
            pos: 0,
            in_quotes: false,
            in_comment: false,
            line_bytes: 0,
            pending_newline: false,
        }
    }
}

impl std::io::Read for CommentStripper<'_> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let mut n = 0;
        while n < buf.len() {
            if self.pending_newline {
                self.pending_newline = false;
                buf[n] = b'\n';
                n += 1;
                continue;
            }
            let rest = &self.text[self.pos..];
            if rest.is_empty() {
                break;
            }
            // copy a run of ordinary bytes at once (or skip it inside a comment)
            let special = |b: &u8| matches!(b, b'\n' | b'"' | b'#');
            let run = rest
                .iter()
                .position(special)
                .unwrap_or(rest.len())
                .min(if self.in_comment {
                    usize::MAX
                } else {
                    buf.len() - n
                });
            if run > 0 {
                if !self.in_comment {
                    buf[n..n + run].copy_from_slice(&rest[..run]);
                    n += run;
                    self.line_bytes += run;
                }
                self.pos += run;
                continue;
            }
            let b = rest[0];
            self.pos += 1;
            match b {
                b'\n' => {
                    self.in_quotes = false;
                    self.in_comment = false;
                    let empty = self.line_bytes == 0;
                    self.line_bytes = 0;
                    if empty {
                        buf[n] = b' ';
                        self.pending_newline = true;
                    } else {
                        buf[n] = b'\n';
                    }
                    n += 1;
                }
                _ if self.in_comment => {}
                b'#' if !self.in_quotes => self.in_comment = true,
                _ => {
                    if b == b'"' {
                        self.in_quotes = !self.in_quotes;
                    }
                    buf[n] = b;
                    n += 1;
                    self.line_bytes += 1;
                }
            }
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(text: &str) -> (Option<Header>, Vec<(usize, Vec<String>)>) {
        let mut s = Sheet::open(text, None).unwrap();
        let header = s.header().cloned();
        let mut out = Vec::new();
        while let Some(r) = s.next_row().unwrap() {
            let cells = (0..r.len())
                .map(|i| r.cell(i).unwrap().to_owned())
                .collect();
            out.push((r.line, cells));
        }
        (header, out)
    }

    #[test]
    fn lines_are_counted_across_comments_and_blanks() {
        let (h, r) = rows("# survey\nx,z_left\n0,0 # start\n\n   \n1,0.01\r\n# end\n2,3");
        let h = h.unwrap();
        assert_eq!(h.line, 2);
        assert_eq!(h.cells, vec!["x", "z_left"]);
        assert_eq!(r.len(), 3);
        assert_eq!(r[0], (3, vec!["0".to_owned(), "0".to_owned()]));
        assert_eq!(r[1], (6, vec!["1".to_owned(), "0.01".to_owned()]));
        assert_eq!(r[2].0, 8);
    }

    #[test]
    fn line_numbers_hold_across_reader_buffers() {
        // 6000 lines (≫ the CSV reader's 8 KiB buffer) with comments, blanks and quotes
        let mut text = String::from("\"t\",\"a # not a comment\"\n");
        let mut want = Vec::new();
        for i in 2..6000 {
            match i % 7 {
                0 => text.push_str("# a comment line with \"quotes\n"),
                3 => text.push('\n'),
                _ => {
                    text.push_str(&format!("{i},{} # note {i}\n", i * 2));
                    want.push(i);
                }
            }
        }
        let (h, r) = rows(&text);
        assert_eq!(h.unwrap().cells, vec!["t", "a # not a comment"]);
        let got: Vec<usize> = r.iter().map(|(l, _)| *l).collect();
        assert_eq!(got, want);
        for (line, cells) in &r {
            assert_eq!(cells, &vec![line.to_string(), (line * 2).to_string()]);
        }
    }

    #[test]
    fn delimiters_quotes_and_decimal_commas() {
        let tab = "\"Time (s)\"\t\"Acceleration x (m/s^2)\"\n0.0\t1.5E-1\n";
        let (h, r) = rows(tab);
        assert_eq!(h.unwrap().cells, vec!["Time (s)", "Acceleration x (m/s^2)"]);
        assert_eq!(r[0].1, vec!["0.0", "1.5E-1"]);
        let mut s = Sheet::open("\"t\";\"a\"\n0,5;-1,25E-1\n", Some("f.csv")).unwrap();
        assert_eq!(s.delimiter(), b';');
        let row = s.next_row().unwrap().unwrap();
        assert_eq!(row.number(0), Ok(0.5));
        assert_eq!(row.number(1), Ok(-0.125));
        assert!(row.number(2).is_err());
        assert_eq!(s.line_field(2), "f.csv: csv line 2");
        // a comma file never reads a comma as a decimal mark
        let mut s = Sheet::open("0,5\n", None).unwrap();
        let row = s.next_row().unwrap().unwrap();
        assert_eq!((row.number(0), row.number(1)), (Ok(0.0), Ok(5.0)));
    }

    #[test]
    fn header_only_when_no_cell_is_a_number() {
        assert!(rows("t,a\n0,1\n").0.is_some());
        let (h, r) = rows("0,abc\n1,2\n");
        assert!(h.is_none());
        assert_eq!(r.len(), 2);
        assert!(rows("\u{feff}t,a\n").0.is_some());
        assert!(rows("inf,NaN\n").0.is_none());
        let (h, r) = rows("");
        assert!(h.is_none() && r.is_empty());
    }

    #[test]
    fn cells_refuse_non_finite() {
        assert!(parse_cell("NaN", false).is_err());
        assert!(parse_cell("inf", false).is_err());
        assert!(parse_cell("", false).is_err());
        assert!(parse_cell("1,5", false).is_err());
        assert_eq!(parse_cell("1,5", true), Ok(1.5));
        assert_eq!(parse_cell("3.051757813E-5", false), Ok(3.051757813E-5));
        // an unclosed quote swallows the rest of the file: the message stays short, one line
        let e = parse_cell(&"1\n0.01,2\n".repeat(20), false).unwrap_err();
        let e = e.to_string();
        assert!(!e.contains('\n') && e.chars().count() < 100, "{e}");
    }
}
