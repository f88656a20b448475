//! The sizes a record may have, checked before anything is allocated from them: samples read,
//! samples the weighting filters run over, points of a plot series.
//!
//! (Issue 18 gathers every bound in one limits module; until then they are documented here.)

/// Most samples read from one record (rows with a time and accelerations). A row beyond it is
/// refused, naming the file and the line, before it is stored: reading keeps about 40 bytes
/// per sample and axis (time, line, value; the uniform grid), so this bounds a record's memory
/// near 200 MB for three axes — 66 min at 1 kHz, 11 h at 100 Hz.
pub const MAX_SAMPLES: usize = 4_000_000;

/// Most samples per axis the weighting filters run over, after upsampling to the analysis
/// rate (≥ 990 Hz): about 55 h at 1 kHz. A record whose duration × analysis rate exceeds it
/// is refused, naming the file and its last line, before the grid is built. Nothing of the
/// upsampled signal is stored (it is streamed through the filters): this bounds the time of
/// an assessment, not its memory.
pub const MAX_ANALYSIS_SAMPLES: f64 = 2e8;

/// Most points of each line of a plot series ([`super::RecordSeries`]), whatever the
/// record's rate or length: min and max of `PLOT_POINTS / 2` equal buckets, so every peak
/// stays visible.
pub const PLOT_POINTS: usize = 2000;
