//! The "beyond the paper" views of RideLab: seat-tuning map, frequency response, modes, the
//! animated car and a page about the model.
//!
//! Every view calls the engine (`crate::analysis::tune`, `crate::analysis::frf`, `crate::analysis::modes`, …) and caches
//! its results, recomputing only when its inputs (the vehicle, the scenario, its own
//! settings) change. Nothing here uses a clock or threads, so it runs unchanged in the browser.

mod about;
pub mod car;
mod car_drawing;
pub mod car_pose;
pub mod frf;
pub mod heatmap;
pub mod modes;
pub mod tune;

pub use car::CarView;
pub use car_pose::{CarPose, ContactMarks, car_pose, interpolate_row};
pub use frf::FrfView;
pub use heatmap::{Heatmap, cell_at, cell_rect};
pub use modes::ModesView;
pub use tune::TuneView;

use egui::Color32;

use crate::model::vehicle::Vehicle;
use crate::pipeline::response::Response;
use crate::pipeline::scenario::Scenario;

/// A change the extras views ask the core interface to make.
#[derive(Debug, Clone, PartialEq)]
pub enum ExtrasAction {
    /// Set the vehicle parameter `param` to `value`.
    SetVehicle {
        /// The parameter.
        param: crate::model::vehicle::Param,
        /// New value, in the parameter's unit.
        value: f64,
    },
}

/// State of all the extras views (their settings and cached results).
#[derive(Debug, Default)]
pub struct Extras {
    /// The seat-tuning map.
    pub tune: TuneView,
    /// The frequency response.
    pub frf: FrfView,
    /// The natural modes.
    pub modes: ModesView,
    /// The animated car.
    pub car: CarView,
}

impl Extras {
    /// The seat-tuning map. A click on a cell returns two actions: `k_seat` then `c_seat`.
    pub fn tune_ui(
        &mut self,
        ui: &mut egui::Ui,
        vehicle: &Vehicle,
        scenario: &Scenario,
    ) -> Vec<ExtrasAction> {
        self.tune.ui(ui, vehicle, scenario)
    }

    /// The frequency response at the scenario's speed.
    pub fn frf_ui(&mut self, ui: &mut egui::Ui, vehicle: &Vehicle, scenario: &Scenario) {
        self.frf.ui(ui, vehicle, scenario);
    }

    /// The table of modes and the animated mode shape.
    pub fn modes_ui(&mut self, ui: &mut egui::Ui, vehicle: &Vehicle) {
        self.modes.ui(ui, vehicle);
    }

    /// The car, animated at `*time_s` of `response`, with a scrubber writing `*time_s`.
    pub fn car_ui(
        &mut self,
        ui: &mut egui::Ui,
        vehicle: &Vehicle,
        response: &Response,
        time_s: &mut f64,
    ) {
        self.car.ui(ui, vehicle, response, time_s);
    }

    /// About the model: the 8 DOF, the equations, the parameters, the departures from the paper.
    pub fn about_ui(&mut self, ui: &mut egui::Ui) {
        about::ui(ui);
    }
}

/// A perceptually ordered colour scale (viridis, five stops), `t` in 0..=1.
pub fn colour_scale(t: f32) -> Color32 {
    const STOPS: [[f32; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * 4.0;
    let i = (x.floor() as usize).min(3);
    let f = x - i as f32;
    let c = |k: usize| (STOPS[i][k] + (STOPS[i + 1][k] - STOPS[i][k]) * f).round() as u8;
    Color32::from_rgb(c(0), c(1), c(2))
}

/// Tick values 1, 2, 5 × 10ⁿ between `lo` and `hi` (both > 0).
pub fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let mut out = Vec::new();
    if !(lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite()) {
        return out;
    }
    let d0 = lo.log10().floor() as i32;
    let d1 = hi.log10().ceil() as i32;
    for d in d0..=d1 {
        for m in [1.0, 2.0, 5.0] {
            let v = m * 10f64.powi(d);
            if v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9) {
                out.push(v);
            }
        }
    }
    out
}

/// A short label of a positive number: 2000 → "2k", 500 → "500", 0.5 → "0.5".
pub fn short_number(v: f64) -> String {
    if v.abs() >= 1000.0 {
        let k = v / 1000.0;
        if (k - k.round()).abs() < 1e-9 {
            format!("{}k", k.round())
        } else {
            format!("{k:.1}k")
        }
    } else if (v - v.round()).abs() < 1e-9 {
        format!("{}", v.round())
    } else {
        format!("{v:.2}")
    }
}
