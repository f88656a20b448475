//! The human-readable form of a record report (what `ridelab comfort FILE` prints): the
//! single-column lines of old, or a table per axis with the totals, then SEAT and warnings.

use std::fmt::Write as _;

use super::assess::{SingleReport, TriaxialReport};
use super::prepared::RecordInfo;
use super::seat::{Alignment, SeatTransmissibility};
use super::{Axis, RecordReport};

impl RecordReport {
    /// The report as text; `file` names the record in the title.
    pub fn text(&self, file: &str) -> String {
        match self {
            RecordReport::ThreeAxis(r) => triaxial_text(r, file),
            RecordReport::Single(r) => single_text(r, file),
        }
    }
}

fn info_lines(s: &mut String, i: &RecordInfo) {
    let _ = writeln!(s, "  format           {}", i.source_format.label());
    let _ = writeln!(
        s,
        "  sample rate      {:.2} Hz (step {:.6} s, jitter {:.2} % r.m.s.{}); weighted at \
         {:.0} Hz",
        i.sample_rate_hz,
        i.jitter.step_s,
        i.jitter.rms_percent,
        if i.jitter.resampled {
            ", resampled"
        } else {
            ""
        },
        i.analysis_rate_hz
    );
}

fn single_text(c: &SingleReport, file: &str) -> String {
    let mut s = String::new();
    let k = &c.comfort;
    let _ = writeln!(s, "ISO 2631-1 (Wk) assessment of '{}' in {file}", c.column);
    let _ = writeln!(s, "  samples          {}", c.info.samples);
    let _ = writeln!(s, "  duration         {:.3} s", c.info.duration_s);
    let _ = writeln!(
        s,
        "  a_w (r.m.s.)     {:.4} m/s²  ({})",
        k.aw_rms,
        k.class.label()
    );
    let _ = writeln!(s, "  MTVV (1 s)       {:.4} m/s²", k.mtvv);
    let _ = writeln!(s, "  VDV              {:.4} m/s^1.75", k.vdv);
    let _ = writeln!(s, "  crest factor     {:.2}", k.crest_factor);
    let _ = writeln!(
        s,
        "  peak |a|         {:.4} m/s²  (paper's reading: {})",
        k.peak,
        k.peak_class.label()
    );
    info_lines(&mut s, &c.info);
    if c.info.gravity_removed {
        let _ = writeln!(
            s,
            "  gravity          {:.4} m/s² static offset removed",
            c.offset_removed
        );
    }
    if let Some(t) = &c.seat_transmissibility {
        seat_lines(&mut s, t);
    }
    for w in &c.warnings {
        let _ = writeln!(s, "  warning: {w}");
    }
    s
}

fn triaxial_text(r: &TriaxialReport, file: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "ISO 2631-1 assessment of {file} (three axes, seated)");
    let _ = writeln!(
        s,
        "  samples          {} over {:.3} s",
        r.info.samples, r.info.duration_s
    );
    info_lines(&mut s, &r.info);
    let _ = writeln!(
        s,
        "  axes             vertical {}, fore-aft {}, lateral {}{}",
        r.vertical,
        r.fore_aft,
        r.lateral,
        if r.info.gravity_removed {
            "; gravity removed"
        } else {
            ""
        }
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "  axis  role      weighting  a_w m/s²  MTVV m/s²  VDV m/s^1.75  crest  peak m/s²  class (a_w)"
    );
    for a in Axis::ALL {
        let f = r.axes.get(a);
        let c = &f.comfort;
        let _ = writeln!(
            s,
            "  {:<4}  {:<8}  {:<9}  {:>8.4}  {:>9.4}  {:>12.4}  {:>5.2}  {:>9.4}  {}",
            a.to_string(),
            f.role.label(),
            f.weighting.label(),
            c.aw_rms,
            c.mtvv,
            c.vdv,
            c.crest_factor,
            c.peak,
            c.class.label()
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "  vibration total value a_v  {:.4} m/s²  ({})   k = 1, 1, 1 (comfort)",
        r.vibration_total_value,
        r.class.label()
    );
    let _ = writeln!(
        s,
        "  health total value         {:.4} m/s²   k = 1.4, 1.4, 1 (horizontal, horizontal, vertical)",
        r.health_total_value
    );
    if let Some(t) = &r.seat_transmissibility {
        seat_lines(&mut s, t);
    }
    for w in &r.warnings {
        let _ = writeln!(s, "  warning: {w}");
    }
    s
}

fn seat_lines(s: &mut String, t: &SeatTransmissibility) {
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "  SEAT (ISO 10326-1, vertical, Wk)  {:.1} % (a_w)   {:.1} % (VDV)",
        t.aw_percent, t.vdv_percent
    );
    let _ = writeln!(
        s,
        "    seat {} a_w {:.4} m/s², VDV {:.4}; floor {} a_w {:.4} m/s², VDV {:.4}",
        t.seat_axis, t.seat_aw, t.seat_vdv, t.floor_axis, t.floor_aw, t.floor_vdv
    );
    let _ = writeln!(
        s,
        "    over {:.3} s in common from {:.3} s, aligned by {}",
        t.duration_s,
        t.start_s,
        match t.aligned_by {
            Alignment::Epoch => format!("timestamps (floor starts {:+.3} s)", t.floor_offset_s),
            Alignment::Start => "their starts".to_owned(),
        }
    );
}
