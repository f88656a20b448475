//! The seat-tuning view with a row runner (the page's web workers, here a stand-in that
//! computes a row per frame from the job's text, as a worker does): the same map as the view
//! alone, the worker count shown while it runs, Cancel stops handing out rows, and a runner
//! that cannot start or fails midway leaves the map to the page's thread, with a notice.
#![cfg(all(feature = "app", not(target_arch = "wasm32")))]

use std::cell::RefCell;
use std::rc::Rc;

use egui::vec2;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use ridelab::app::extras::Extras;
use ridelab::app::tune_request::{FlatRow, RowRunner, TuneRequest};
use ridelab::model::vehicle::Vehicle;
use ridelab::pipeline::scenario::Scenario;
use ridelab::pipeline::tune::TuneRow;
use ridelab::road::{RoadKind, RoadSpec};

/// What the stand-in was asked and did.
#[derive(Default)]
struct Log {
    /// Jobs started: (id, text, rows, workers).
    jobs: Vec<(u64, String, Vec<usize>, usize)>,
    cancelled: Vec<u64>,
    rows_computed: usize,
    /// How many rows each job was started with.
    rows_at_start: Vec<usize>,
}

/// A runner computing one row per `poll` in a job rebuilt from the text (as a worker does),
/// refusing to start (`refuse`) or failing after `fail_after` rows.
struct StandIn {
    log: Rc<RefCell<Log>>,
    refuse: bool,
    fail_after: Option<usize>,
}

impl RowRunner for StandIn {
    fn start(&mut self, text: &str, rows: &[usize], workers: usize) -> Result<u64, String> {
        if self.refuse {
            return Err("no workers here".to_owned());
        }
        let mut log = self.log.borrow_mut();
        let id = log.jobs.len() as u64 + 100;
        log.jobs.push((id, text.to_owned(), rows.to_vec(), workers));
        log.rows_at_start.push(rows.len());
        Ok(id)
    }

    fn poll(&mut self, id: u64) -> Vec<(usize, TuneRow)> {
        if self.failure().is_some() {
            return Vec::new();
        }
        let mut log = self.log.borrow_mut();
        if log.cancelled.contains(&id) {
            return Vec::new();
        }
        let Some((_, text, rows, _)) = log.jobs.iter_mut().find(|j| j.0 == id) else {
            return Vec::new();
        };
        if rows.is_empty() {
            return Vec::new();
        }
        let i = rows.remove(0);
        let job = TuneRequest::from_text(text).unwrap().job().unwrap();
        let row = FlatRow::of(&job.row(i)).row();
        log.rows_computed += 1;
        vec![(i, row)]
    }

    fn cancel(&mut self, id: u64) {
        self.log.borrow_mut().cancelled.push(id);
    }

    fn failure(&self) -> Option<String> {
        let done = self.log.borrow().rows_computed;
        self.fail_after
            .filter(|&n| done >= n)
            .map(|_| "worker 1: it broke".to_owned())
    }

    fn workers(&self) -> usize {
        3
    }
}

struct State {
    extras: Extras,
    vehicle: Vehicle,
    scenario: Scenario,
}

fn harness(runner: Option<StandIn>) -> Harness<'static, State> {
    let mut extras = Extras::default();
    extras.tune.settings.grid = 8;
    extras.tune.runner = runner.map(|r| Box::new(r) as Box<dyn RowRunner>);
    Harness::builder()
        .with_size(vec2(1100.0, 900.0))
        .build_ui_state(
            |ui, s: &mut State| {
                let _ = s.extras.tune_ui(ui, &s.vehicle, &s.scenario);
            },
            State {
                extras,
                vehicle: Vehicle::paper(),
                // The paper's first road at 120 km/h: quick in a debug build.
                scenario: Scenario::new(RoadSpec::new(RoadKind::Paper1), 120.0),
            },
        )
}

fn run_to_end(h: &mut Harness<'static, State>) -> String {
    for _ in 0..400 {
        if h.state().extras.tune.is_done() {
            h.step();
            return serde_json::to_string(h.state().extras.tune.map().unwrap()).unwrap();
        }
        h.step();
    }
    panic!("the map did not complete");
}

fn stand_in(log: &Rc<RefCell<Log>>) -> StandIn {
    StandIn {
        log: Rc::clone(log),
        refuse: false,
        fail_after: None,
    }
}

#[test]
fn rows_from_the_runner_give_the_map_of_the_view_alone() {
    let alone = run_to_end(&mut harness(None));
    let log = Rc::new(RefCell::new(Log::default()));
    // (Building the harness runs a few frames already.)
    let mut h = harness(Some(stand_in(&log)));
    assert!(
        h.query_by_label_contains("on 3 workers").is_some(),
        "the progress bar names the workers"
    );
    assert_eq!(run_to_end(&mut h), alone);
    let log = log.borrow();
    assert_eq!(log.jobs.len(), 1);
    assert_eq!(log.jobs[0].3, 3, "on every worker");
    assert_eq!(log.rows_computed, 8, "every row on the runner, none twice");
    assert!(
        h.query_by_label_contains("computed on the page's thread")
            .is_none()
    );
}

#[test]
fn cancel_stops_handing_out_rows_and_resume_hands_out_the_rest() {
    let log = Rc::new(RefCell::new(Log::default()));
    let mut h = harness(Some(stand_in(&log)));
    h.get_by_label("Cancel").click();
    h.run_steps(5);
    let (id, done) = {
        let l = log.borrow();
        (l.jobs[0].0, l.rows_computed)
    };
    assert!(log.borrow().cancelled.contains(&id));
    assert!(done < 8 && !h.state().extras.tune.is_done());
    h.get_by_label("Resume").click();
    let alone = run_to_end(&mut harness(None));
    assert_eq!(run_to_end(&mut h), alone);
    let l = log.borrow();
    assert_eq!(l.jobs.len(), 2, "resumed as a new job");
    assert_eq!(
        l.rows_at_start[1] + done,
        8,
        "the new job holds the rows not yet computed"
    );
}

#[test]
fn a_runner_that_cannot_start_or_fails_leaves_the_map_to_the_page_with_a_notice() {
    let alone = run_to_end(&mut harness(None));
    for (refuse, fail_after) in [(true, None), (false, Some(2))] {
        let log = Rc::new(RefCell::new(Log::default()));
        let mut h = harness(Some(StandIn {
            log: Rc::clone(&log),
            refuse,
            fail_after,
        }));
        assert_eq!(run_to_end(&mut h), alone, "refuse {refuse}");
        assert!(
            h.query_by_label_contains("The map is computed on the page's thread")
                .is_some(),
            "a notice says why (refuse {refuse})"
        );
        assert_eq!(log.borrow().rows_computed, fail_after.unwrap_or(0));
    }
}
