//! Writing results: a closed pipe (`ridelab report | head`) is the reader's choice, not an error.

use crate::message::Message;
use std::io::Write;

use crate::error::InputError;
use crate::msg;

/// Writes `text` to `out`; a broken pipe ends quietly, any other failure is an error.
pub fn write_out<W: Write>(out: &mut W, text: &str) -> Result<(), InputError> {
    quiet_pipe(out.write_all(text.as_bytes()), "output")
}

/// `Ok` for a broken pipe, the error (named `field`) for any other I/O failure.
pub fn quiet_pipe(r: std::io::Result<()>, field: &str) -> Result<(), InputError> {
    match r {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r.map_err(|e| InputError::new(field, Message::verbatim(e.to_string()))),
    }
}

/// Reads a whole text file; the error names `field` and the path.
pub fn read_file(path: &std::path::Path, field: &str) -> Result<String, InputError> {
    std::fs::read_to_string(path).map_err(|e| {
        InputError::new(
            field,
            msg!("cannot read '{path}': {e}", path = path.display(), e = e),
        )
    })
}

/// Prefixes an error's field with the file it came from (`car.json: k_seat: …`).
pub fn in_file(path: &std::path::Path, e: InputError) -> InputError {
    InputError::new(format!("{}: {}", path.display(), e.field), e.message)
}
