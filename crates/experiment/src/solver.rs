//! The integrator settings of a vehicle run, one struct for every experiment: tolerances per
//! kind of unknown, Newton and Jacobian policy, and the numerical regularisation of the circuit.
//! Why each default is what it is, with the measurements, is in `docs/performance.md`
//! ("Solver settings of the vehicle runs").

use crate::experiments::vehicle_run::PneumaticDae;
use pneumetro_dae::{Bdf, Dae, SolverOptions, SolverStats, Tolerance};
use pneumetro_output::SolverTotals;
use pneumetro_vehicle::spec::with_circuit_option;
use pneumetro_vehicle::{VehicleError, VehicleSpec};

/// Integrator settings of a vehicle run (thesis Eq. 1.3 integrated by the BDF of
/// `pneumetro-dae`).
#[derive(Clone, Debug, PartialEq)]
pub struct SolverSettings {
    /// Relative tolerance of the local error test.
    pub rtol: f64,
    /// Absolute tolerance of the mechanical coordinates, m or rad.
    pub atol_mechanics: f64,
    /// Factor on `atol_mechanics` for the velocities (m/s, rad/s).
    pub velocity_atol_factor: f64,
    /// Factor on `atol_mechanics` for the wheelset velocities (their modes on the contact
    /// stiffness are the fastest of the car).
    pub wheelset_rate_atol_factor: f64,
    /// Factor on `atol_mechanics` for the velocities of the bodies named `bogie…`.
    pub bogie_rate_atol_factor: f64,
    /// Absolute tolerance of the constraint multipliers, N.
    pub atol_multipliers_n: f64,
    /// Width below which the circuit's √Δp flow laws are linear, Pa (the circuit's
    /// `options.dp_small_pa` for this run; `None` keeps the circuit file's value). Numerical.
    pub orifice_dp_small_pa: Option<f64>,
    /// Newton iterations per step before the step counts as a convergence failure.
    pub max_newton_iters: usize,
    /// Most integrator steps of a run.
    pub max_steps: usize,
    /// Keep the model Jacobian across events (valve zones, contact flags switch only a few of
    /// its terms); Newton failures refresh it.
    pub keep_jacobian_across_events: bool,
    /// Steps after which the model Jacobian is refreshed anyway.
    pub max_jacobian_age: u64,
    /// Floor of the Newton rate factor in the convergence test (0: IDA's test).
    pub newton_rate_factor_floor: f64,
    /// After a Newton failure with a matrix of an earlier c_j, first retry with the stored
    /// dF/dy and dF/dy' combined at the current c_j.
    pub recombine_before_new_jacobian: bool,
    /// Restart the integrator at every valve switch instead of keeping the BDF history (for
    /// speed comparisons).
    pub restart_on_valve_switches: bool,
}

impl SolverSettings {
    /// The standing car on its rails (ΔQ/Q, leak and failure cases).
    pub fn standing_car() -> Self {
        Self {
            rtol: 1e-5,
            atol_mechanics: 1e-7,
            velocity_atol_factor: 10.0,
            wheelset_rate_atol_factor: 100.0,
            bogie_rate_atol_factor: 10.0,
            atol_multipliers_n: 1e-3,
            orifice_dp_small_pa: Some(40.0),
            max_newton_iters: 8,
            max_steps: 10_000_000,
            keep_jacobian_across_events: true,
            max_jacobian_age: 1000,
            newton_rate_factor_floor: 1.0,
            recombine_before_new_jacobian: true,
            restart_on_valve_switches: false,
        }
    }

    /// The car running along a track (curve, comfort).
    pub fn running_car() -> Self {
        Self {
            rtol: 1e-4,
            atol_mechanics: 1e-6,
            velocity_atol_factor: 1.0,
            wheelset_rate_atol_factor: 100.0,
            bogie_rate_atol_factor: 10.0,
            atol_multipliers_n: 1e-3,
            orifice_dp_small_pa: Some(40.0),
            max_newton_iters: 4,
            max_steps: 100_000_000,
            keep_jacobian_across_events: true,
            max_jacobian_age: 1000,
            newton_rate_factor_floor: 0.0,
            recombine_before_new_jacobian: true,
            restart_on_valve_switches: false,
        }
    }

    /// One absolute tolerance `atol` for every mechanical unknown (coordinates, velocities,
    /// multipliers), the integrator's default Newton and Jacobian policy: the car on fixed
    /// wheelsets (loading in station: rtol 1e-6, atol 1e-8) and the co-simulation study.
    pub fn uniform(rtol: f64, atol: f64) -> Self {
        Self {
            rtol,
            atol_mechanics: atol,
            velocity_atol_factor: 1.0,
            wheelset_rate_atol_factor: 1.0,
            bogie_rate_atol_factor: 1.0,
            atol_multipliers_n: atol,
            orifice_dp_small_pa: None,
            max_newton_iters: 4,
            max_steps: 10_000_000,
            keep_jacobian_across_events: false,
            max_jacobian_age: 50,
            newton_rate_factor_floor: 1.0,
            recombine_before_new_jacobian: true,
            restart_on_valve_switches: false,
        }
    }

    /// Checks the ranges: every tolerance and factor finite and > 0, 1–50 Newton iterations.
    pub fn check(&self) -> Result<(), String> {
        let positive = [
            ("rtol", self.rtol),
            ("atol_mechanics_m", self.atol_mechanics),
            ("velocity_atol_factor", self.velocity_atol_factor),
            ("wheelset_rate_atol_factor", self.wheelset_rate_atol_factor),
            ("bogie_rate_atol_factor", self.bogie_rate_atol_factor),
            ("atol_multipliers_n", self.atol_multipliers_n),
        ];
        for (n, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{n} = {v} must be finite and > 0"));
            }
        }
        if let Some(v) = self.orifice_dp_small_pa
            && !(v.is_finite() && v > 0.0)
        {
            return Err(format!("orifice_dp_small_pa = {v} must be finite and > 0"));
        }
        if !(1..=50).contains(&self.max_newton_iters) {
            return Err(format!(
                "max_newton_iters = {} must be in 1 … 50",
                self.max_newton_iters
            ));
        }
        if !(self.newton_rate_factor_floor.is_finite() && self.newton_rate_factor_floor >= 0.0) {
            return Err(format!(
                "newton_rate_factor_floor = {} must be finite and ≥ 0",
                self.newton_rate_factor_floor
            ));
        }
        Ok(())
    }

    /// `spec` with the circuit's √Δp regularisation of these settings.
    pub fn apply_to(&self, spec: VehicleSpec) -> Result<VehicleSpec, VehicleError> {
        match self.orifice_dp_small_pa {
            Some(dp) => with_circuit_option(&spec, "dp_small_pa", dp.into()),
            None => Ok(spec),
        }
    }

    /// Absolute tolerances of `dae` about the state `y0`: the circuit's own scales × rtol
    /// (at least 1e-12), `atol_mechanics` for the coordinates, its multiples for the
    /// velocities, `atol_multipliers_n` for the constraint multipliers.
    pub fn absolute_tolerances(&self, dae: &PneumaticDae, y0: &[f64]) -> Vec<f64> {
        let so = dae.secondary_offset();
        let mut atol = vec![self.atol_mechanics; dae.dim()];
        let scales = dae.secondary().circuit().unknown_scales(&y0[so..]);
        for (i, s) in scales.iter().enumerate() {
            atol[so + i] = (self.rtol * s).max(1e-12);
        }
        let model = &dae.vehicle().model;
        let layout = *dae.layout();
        let (nv, nc) = (model.nv(), model.nc());
        atol[layout.q..layout.q + nv].fill(self.atol_mechanics);
        atol[layout.v..layout.v + nv].fill(self.atol_mechanics * self.velocity_atol_factor);
        for start in [layout.mu, layout.lambda] {
            atol[start..start + nc].fill(self.atol_multipliers_n);
        }
        let atol_bogie = self.atol_mechanics * self.bogie_rate_atol_factor;
        for k in 0..nv {
            if model.tree().coordinate_name(k).starts_with("bogie") {
                atol[layout.v + k] = atol_bogie;
            }
        }
        let atol_wheelset = self.atol_mechanics * self.wheelset_rate_atol_factor;
        for w in &dae.vehicle().wheelsets {
            let prefix = format!("{}.", model.tree().body(w.body).name);
            for k in 0..nv {
                if model.tree().coordinate_name(k).starts_with(&prefix) {
                    atol[layout.v + k] = atol_wheelset;
                }
            }
        }
        atol
    }

    /// The integrator options with the absolute tolerances `atol`.
    pub fn options(&self, atol: Vec<f64>) -> SolverOptions {
        let mut o = SolverOptions::with_tolerances(self.rtol, Tolerance::PerComponent(atol));
        o.max_steps = self.max_steps;
        o.max_newton_iters = self.max_newton_iters;
        o.keep_jacobian_across_events = self.keep_jacobian_across_events;
        o.max_jacobian_age = self.max_jacobian_age;
        o.newton_rate_factor_floor = self.newton_rate_factor_floor;
        o.recombine_before_new_jacobian = self.recombine_before_new_jacobian;
        o
    }

    /// The BDF started at t = 0 from the consistent (y0, y'0) with these settings (tolerances
    /// about y0), the valve modes set from y0; the error is the solver's message.
    pub fn start<'a>(
        &self,
        dae: &'a PneumaticDae,
        y0: &[f64],
        yp0: &[f64],
    ) -> Result<Bdf<&'a PneumaticDae>, String> {
        let options = self.options(self.absolute_tolerances(dae, y0));
        let mut solver = Bdf::new(dae, options).map_err(|e| e.to_string())?;
        solver.init(0.0, y0, yp0).map_err(|e| e.to_string())?;
        dae.init_modes(0.0, y0, solver.workspace_mut())
            .map_err(|e| e.to_string())?;
        Ok(solver)
    }
}

/// The summary's solver totals of a run that reached `t_s`.
pub fn totals(stats: &SolverStats, t_s: f64) -> SolverTotals {
    SolverTotals {
        simulated_time_s: t_s,
        steps: stats.steps,
        residual_evaluations: stats.residual_evals + stats.jacobian_residual_evals,
        jacobian_evaluations: stats.jacobian_evals,
        newton_iterations: stats.newton_iters,
        error_test_failures: stats.error_test_fails,
        convergence_failures: stats.newton_conv_fails,
    }
}
