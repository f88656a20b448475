//! A prepared run: the road, the assembly, the modes, the plan and (for the linear model) the
//! factored Newmark integrator, built once and shared by the check, the run, the page's
//! five-speed overlay (the road and the modes) and every cell of the tuning map (the road).

use crate::analysis::comfort::ComfortMeter;
use crate::analysis::modes::Modes;
use crate::error::InputError;
use crate::limits::{Budget, Footprint};
use crate::model::assembly::Assembly;
use crate::model::vehicle::Vehicle;
use crate::pipeline::plan::{Plan, plan_within};
use crate::pipeline::row::Observer;
use crate::pipeline::scenario::Scenario;
use crate::road::Road;
use crate::solver::newmark::Newmark;

/// Everything a run needs that does not change while it goes, checked within a [`Budget`]:
/// the plan's steps, and the bytes of the rows the edge stores ([`Budget::stores_rows`]) and of
/// the seat's comfort window.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The vehicle (validated).
    pub vehicle: Vehicle,
    /// The scenario (validated).
    pub scenario: Scenario,
    /// The built road.
    pub road: Road,
    /// M, C, K and the elements of the vehicle.
    pub asm: Assembly,
    /// The vehicle's natural modes (of the linear assembly, what the page shows).
    pub modes: Modes,
    /// The resolved step and duration, checked within the budget.
    pub plan: Plan,
    /// The budget the plan was checked against; [`Prepared::run`] checks the observer's
    /// allocations against it too.
    pub budget: Budget,
    /// The factored integrator of the linear model (`None` with tyre lift-off or end stops,
    /// whose solver keeps per-run state).
    newmark: Option<Newmark<8>>,
}

impl Prepared {
    /// Builds the road and prepares the run of `scenario` with `vehicle` within `budget`.
    pub fn new(vehicle: &Vehicle, scenario: &Scenario, budget: Budget) -> Result<Self, InputError> {
        vehicle.validate()?;
        scenario.validate()?;
        let road = scenario.road.build()?;
        Self::on_road(vehicle, scenario, road, budget)
    }

    /// As [`Prepared::new`] on a road already built from `scenario.road` (shared, not rebuilt:
    /// the tuning map's cells, the five speeds of the overlay).
    pub fn on_road(
        vehicle: &Vehicle,
        scenario: &Scenario,
        road: Road,
        budget: Budget,
    ) -> Result<Self, InputError> {
        vehicle.validate()?;
        let asm = Assembly::new(vehicle);
        let modes = Modes::of(&asm);
        Self::with_parts(vehicle, scenario, road, asm, modes, budget)
    }

    /// As [`Prepared::on_road`] with the vehicle's assembly and modes already computed (the
    /// overlay's five speeds share them).
    pub fn with_parts(
        vehicle: &Vehicle,
        scenario: &Scenario,
        road: Road,
        asm: Assembly,
        modes: Modes,
        budget: Budget,
    ) -> Result<Self, InputError> {
        let plan = plan_within(vehicle, scenario, &asm, &modes, &road, budget)?;
        // What the edge's own observers will hold: its stored rows, the seat's comfort window.
        let rows = plan.steps.saturating_add(1);
        budget.check(&Footprint {
            rows_stored: if budget.stores_rows { rows } else { 0 },
            window_samples: ComfortMeter::window_samples(plan.dt, rows),
        })?;
        let newmark = if vehicle.contact.is_linear() {
            Some(Newmark::with_parameters(
                asm.m,
                asm.c,
                asm.k,
                plan.dt,
                scenario.gamma,
                scenario.beta,
            )?)
        } else {
            None
        };
        Ok(Self {
            vehicle: vehicle.clone(),
            scenario: scenario.clone(),
            road,
            asm,
            modes,
            plan,
            budget,
            newmark,
        })
    }

    /// Runs it, handing each row to `observer`, after checking what the observer will
    /// allocate against the budget. Returns the plan. Can be called again (same rows).
    pub fn run<O: Observer>(&self, observer: &mut O) -> Result<Plan, InputError> {
        self.budget.check(&observer.footprint(&self.plan))?;
        match &self.newmark {
            Some(nm) => crate::pipeline::linear::run(
                &self.asm,
                &self.road,
                &self.plan,
                self.vehicle.wheelbase(),
                nm,
                observer,
            )?,
            None => crate::pipeline::piecewise::run(
                &self.vehicle,
                &self.scenario,
                &self.asm,
                &self.road,
                &self.plan,
                observer,
            )?,
        }
        Ok(self.plan)
    }
}
