//! The seat-tuning map computed a row at a time elsewhere — by a job rebuilt from the request's
//! text, as the page's web workers do, its rows back in any order — is the map `ridelab tune`
//! computes in one go, bit for bit, refused cells and the first refusal included.

use ridelab::analysis::tune::{Combine, Metric, TuneSettings};
use ridelab::app::tune_request::{FlatRow, TuneRequest};
use ridelab::pipeline::tune::tune;
use ridelab::settings::Settings;

/// A conditionally stable Newmark member (β < γ/2) at a fixed step: at 0.02 s the stiffest
/// seats make the fastest mode too fast for the step, so some cells are refused. The paper's
/// five speeds need a finer step (the 1 m bump passes in 0.02 s at 180 km/h), and every cell runs.
fn request(paper_speeds: bool) -> TuneRequest {
    let mut settings = Settings::default();
    let dt = if paper_speeds { "0.008" } else { "0.02" };
    for (k, v) in [
        ("dt", dt),
        ("beta", "0.01"),
        ("duration", "2"),
        ("k_front", "31234.5678"),
    ] {
        settings.set_text(k, v).unwrap();
    }
    let mut request = TuneRequest::new(settings);
    request.paper_speeds = paper_speeds;
    request.tune = TuneSettings {
        k_range: (2000.0, 2e6),
        c_range: (100.0, 4000.0),
        grid: 5,
        metric: Metric::Aw,
        combine: Combine::Mean,
        ..TuneSettings::default()
    };
    request
}

#[test]
fn rows_of_a_rebuilt_job_in_any_order_give_the_command_lines_map() {
    for paper_speeds in [false, true] {
        let request = request(paper_speeds);
        let cli = tune(
            &request.settings.vehicle,
            request.scenarios(),
            request.tune.clone(),
        )
        .unwrap();
        let refused = if paper_speeds { 0..1 } else { 1..25 };
        assert!(
            refused.contains(&cli.failed_cells),
            "{} cells refused",
            cli.failed_cells
        );
        let worker = TuneRequest::from_text(&request.to_text().unwrap())
            .unwrap()
            .job()
            .unwrap();
        let mut job = request.job().unwrap();
        // Rows in reverse order (the stiffest, refused ones first), through the flat form
        // a worker's message carries.
        for i in (0..5).rev() {
            assert!(!job.row_done(i));
            job.put_row(i, FlatRow::of(&worker.row(i)).row()).unwrap();
            assert!(job.row_done(i));
        }
        assert!(job.is_done());
        assert_eq!(
            serde_json::to_string(job.map()).unwrap(),
            serde_json::to_string(&cli).unwrap(),
            "paper_speeds = {paper_speeds}"
        );
    }
}

#[test]
fn cells_stepped_here_and_rows_from_elsewhere_mix() {
    let request = request(false);
    let mut alone = request.job().unwrap();
    while alone.step() {}
    let mut mixed = request.job().unwrap();
    for _ in 0..7 {
        assert!(mixed.step());
    }
    // Row 1 is partly computed here already; the rest of it comes from elsewhere.
    mixed.put_row(1, request.job().unwrap().row(1)).unwrap();
    assert_eq!(mixed.cells_done(), 10);
    while mixed.step() {}
    // (As JSON: a refused cell is NaN, which is not equal to itself.)
    let json = |job: &ridelab::pipeline::tune::TuneJob| serde_json::to_string(job.map()).unwrap();
    assert_eq!(json(&mixed), json(&alone));
    // A row that does not fit the map is refused.
    assert_eq!(mixed.put_row(5, Vec::new()).unwrap_err().field, "grid");
    assert_eq!(mixed.put_row(0, Vec::new()).unwrap_err().field, "grid");
}
