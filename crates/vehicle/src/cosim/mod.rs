//! Co-simulation of the car, for comparison with the monolithic DAE (thesis §1.2.2 and §4.1.4:
//! the thesis couples SIMPACK (mechanics) and Simulink (pneumatics), exchanging the bellows
//! displacement z, its rate ż, the valve lever displacements and the bellows forces every 1 ms).
//!
//! The assembled [`VehicleDae`] is cut at its air-spring ports into a mechanical subsystem
//! (multibody and wheel/rail; the bellows forces held constant over each exchange interval,
//! zero-order hold) and a pneumatic subsystem (every circuit state; z and the levers held or
//! extrapolated linearly, ż held), see [`parts`]. Each is integrated by its own BDF instance,
//! which keeps its history across the exchanges and stops exactly at each exchange time (the
//! thesis's integrators, Dormand–Prince in Simulink and DASSL-based SODASRT in SIMPACK, ran
//! with inner steps equal to the 1 ms exchange step, §4.1.4; here the inner steps are adaptive
//! within each exchange interval, so that the difference from the monolithic solution is the
//! coupling error and not an integration error).
//!
//! The exchange is explicit Jacobi (no iteration, as the SIMPACK–Simulink coupling): at each
//! exchange time t_n both subsystems hand over their outputs at t_n, then both integrate
//! over [t_n, t_n + H] with the other's outputs of t_n.
//!
//! The experiment crate's co-simulation study runs the ΔQ/Q twist test both ways and measures
//! the co-simulation error against a tight-tolerance monolithic reference.

pub mod parts;

pub use parts::{MechanicsPart, PneumaticPart, PortExtrapolation};

use crate::VehicleDae;
use crate::secondary::Secondary;
use parts::ExchangedKinematics;
use pneumetro_dae::{Bdf, Dae, SolverOptions, SolverStats, Tolerance};
use std::time::Instant;

/// Settings of a co-simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct CosimOptions {
    /// Exchange (macro) interval H, s (thesis: 1 ms).
    pub exchange_interval_s: f64,
    /// How the pneumatic subsystem sees z and the levers between exchanges.
    pub extrapolation: PortExtrapolation,
    /// Relative tolerance of both integrators.
    pub rtol: f64,
}

impl Default for CosimOptions {
    fn default() -> Self {
        Self {
            exchange_interval_s: 1e-3,
            extrapolation: PortExtrapolation::Hold,
            rtol: 1e-4,
        }
    }
}

/// Work of a co-simulation.
#[derive(Clone, Debug)]
pub struct CosimStats {
    /// Counters of the mechanics integrator.
    pub mechanics: SolverStats,
    /// Counters of the pneumatics integrator.
    pub pneumatics: SolverStats,
    /// Number of exchanges.
    pub exchanges: usize,
    /// Wall time of the integration, s.
    pub wall_time_s: f64,
}

/// Why a co-simulation failed.
#[derive(Debug, thiserror::Error)]
pub enum CosimError {
    /// A setting is out of range.
    #[error("co-simulation: {0}")]
    Parameter(String),
    /// An integrator or the exchange failed.
    #[error("co-simulation, {subsystem} at t = {t:.6} s: {message}")]
    Solver {
        /// `mechanics`, `pneumatics` or `exchange`.
        subsystem: &'static str,
        /// Time reached, s.
        t: f64,
        /// Message.
        message: String,
    },
}

/// Receiver of the full state: (time in s, y of the monolithic layout); an error stops the run.
pub type StateSink<'a> = dyn FnMut(f64, &[f64]) -> Result<(), String> + 'a;

/// Where a co-simulation starts, in the layout of the monolithic DAE.
#[derive(Clone, Copy, Debug)]
pub struct CosimStart<'a> {
    /// Consistent state at t = 0.
    pub y: &'a [f64],
    /// Its derivative.
    pub yp: &'a [f64],
    /// Absolute tolerances of the unknowns.
    pub atol: &'a [f64],
}

/// Co-simulates `dae` from `start` at t = 0 to `t_end_s`. `on_state` receives the joined state
/// (monolithic layout) at t = 0 and every `output_every` exchanges (and at the end).
pub fn cosimulate<S: Secondary>(
    dae: &VehicleDae<S>,
    start: CosimStart<'_>,
    opts: &CosimOptions,
    t_end_s: f64,
    output_every: usize,
    on_state: &mut StateSink<'_>,
) -> Result<CosimStats, CosimError> {
    let h = opts.exchange_interval_s;
    if !(h.is_finite() && h > 0.0 && t_end_s.is_finite() && t_end_s >= h) {
        return Err(CosimError::Parameter(format!(
            "exchange_interval_s = {h} must be > 0 and ≤ t_end_s = {t_end_s}"
        )));
    }
    let n_exchanges = (t_end_s / h).round() as usize;
    if ((n_exchanges as f64) * h - t_end_s).abs() > 1e-9 * t_end_s.max(1.0) {
        return Err(CosimError::Parameter(format!(
            "t_end_s = {t_end_s} must be a whole number of exchange intervals of {h} s"
        )));
    }
    if !(opts.rtol.is_finite() && opts.rtol > 0.0) || output_every == 0 {
        return Err(CosimError::Parameter(format!(
            "rtol = {} must be > 0 and output_every = {output_every} ≥ 1",
            opts.rtol
        )));
    }
    let CosimStart {
        y: y0,
        yp: yp0,
        atol,
    } = start;
    let so = dae.secondary_offset();
    let n = dae.dim();
    if y0.len() != n || yp0.len() != n || atol.len() != n {
        return Err(CosimError::Parameter(format!(
            "state, derivative and tolerances must have {n} values"
        )));
    }
    let solver_options = |atol: &[f64]| {
        let mut o =
            SolverOptions::with_tolerances(opts.rtol, Tolerance::PerComponent(atol.to_vec()));
        o.max_steps = 10_000_000;
        o
    };
    let fail = |subsystem: &'static str, t: f64| {
        move |e: pneumetro_dae::SolverError| CosimError::Solver {
            subsystem,
            t,
            message: e.to_string(),
        }
    };
    let mech_part = MechanicsPart::new(dae);
    let pneu_part = PneumaticPart::new(dae, opts.extrapolation);
    let mut mech =
        Bdf::new(&mech_part, solver_options(&atol[..so])).map_err(fail("mechanics", 0.0))?;
    let mut pneu =
        Bdf::new(&pneu_part, solver_options(&atol[so..])).map_err(fail("pneumatics", 0.0))?;
    mech.init(0.0, &y0[..so], &yp0[..so])
        .map_err(fail("mechanics", 0.0))?;
    pneu.init(0.0, &y0[so..], &yp0[so..])
        .map_err(fail("pneumatics", 0.0))?;

    // the exchange: outputs of both subsystems at t_n from the joined state
    let mut ws = dae.workspace();
    let mut y = y0.to_vec();
    let model = &dae.vehicle().model;
    let exchange = |t: f64,
                    y: &[f64],
                    ws: &mut <VehicleDae<S> as Dae>::Workspace,
                    kin: &mut ExchangedKinematics|
     -> Result<(), CosimError> {
        dae.ports(t, y, ws).map_err(|e| CosimError::Solver {
            subsystem: "exchange",
            t,
            message: e.to_string(),
        })?;
        kin.t_s = t;
        kin.z.copy_from_slice(&ws.z);
        kin.zdot.copy_from_slice(&ws.zdot);
        for (j, l) in dae.vehicle().levers.iter().enumerate() {
            let (x, rate) = ws.data.probe(model, l.probe);
            kin.lever[j] = x;
            kin.lever_rate[j] = rate;
        }
        Ok(())
    };
    let clock = Instant::now();
    for k in 0..=n_exchanges {
        let t = k as f64 * h;
        y[..so].copy_from_slice(mech.y());
        y[so..].copy_from_slice(pneu.y());
        {
            let pws = pneu.workspace_mut();
            exchange(t, &y, &mut ws, &mut pws.exchanged)?;
        }
        mech_part.hold_forces(&ws.forces, mech.workspace_mut());
        if k == 0 {
            mech_part.init_modes(0.0, &y[..so], mech.workspace_mut());
            pneu_part.init_modes(&y[so..], pneu.workspace_mut());
        }
        if k % output_every == 0 || k == n_exchanges {
            on_state(t, &y).map_err(|message| CosimError::Solver {
                subsystem: "exchange",
                t,
                message,
            })?;
        }
        if k == n_exchanges {
            break;
        }
        let t_next = (k + 1) as f64 * h;
        advance(&mut mech, t_next).map_err(fail("mechanics", t))?;
        advance(&mut pneu, t_next).map_err(fail("pneumatics", t))?;
    }
    Ok(CosimStats {
        mechanics: mech.stats(),
        pneumatics: pneu.stats(),
        exchanges: n_exchanges,
        wall_time_s: clock.elapsed().as_secs_f64(),
    })
}

/// Integrates `solver` to exactly `t_next` (stop time), through any events on the way.
fn advance<D: Dae>(solver: &mut Bdf<D>, t_next: f64) -> Result<(), pneumetro_dae::SolverError> {
    while solver.t() < t_next {
        if solver.t_internal() < t_next {
            solver.set_stop_time(t_next)?;
        }
        solver.solve_to(t_next)?;
    }
    Ok(())
}
