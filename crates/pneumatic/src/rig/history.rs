//! Time histories of rig tests: steps (§3.2.1, Fig. 3.6), quasi-static ramps (Fig. 3.5),
//! temperature histories under sine excitation (Fig. 2.10).

use std::sync::Arc;
use std::time::Instant;

use pneumetro_dae::SolverStats;

use super::extension::RigExtension;
use super::motion::Motion;
use super::solve::{RigError, RigRun, SolveSettings};
use super::system::{OUTPUTS, Plant, RigSystem};

/// Sampled outputs of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct History {
    /// Channel names: [`OUTPUTS`], then the circuit's log channels when requested.
    pub channels: Vec<String>,
    /// Sample times [s].
    pub time_s: Vec<f64>,
    /// One row per sample, one value per channel.
    pub rows: Vec<Vec<f64>>,
    /// Integrator work.
    pub stats: SolverStats,
    /// Wall-clock time [s].
    pub wall_s: f64,
}

impl History {
    /// Values of channel `name` over time.
    pub fn channel(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.channels.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[i]).collect())
    }
}

/// Simulates `plant` under `motion` from rest to `t_end_s`, sampling every `dt_out_s`; with
/// `circuit_logs` the circuit's log channels are added to the rig outputs.
pub fn time_history(
    plant: &Plant,
    extensions: &[Arc<dyn RigExtension>],
    motion: Motion,
    t_end_s: f64,
    dt_out_s: f64,
    solve: &SolveSettings,
    circuit_logs: bool,
) -> Result<History, RigError> {
    let system = RigSystem::new(plant.clone(), motion, extensions.to_vec());
    system_history(system, t_end_s, dt_out_s, solve, circuit_logs)
}

/// [`time_history`] of a prepared system (e.g. with a lever motion).
pub fn system_history(
    system: RigSystem,
    t_end_s: f64,
    dt_out_s: f64,
    solve: &SolveSettings,
    circuit_logs: bool,
) -> Result<History, RigError> {
    if !(t_end_s > 0.0 && dt_out_s > 0.0 && t_end_s.is_finite()) {
        return Err(RigError::Usage(format!(
            "time history: duration {t_end_s} s and output step {dt_out_s} s must be > 0"
        )));
    }
    let wall = Instant::now();
    let mut channels: Vec<String> = OUTPUTS.iter().map(|s| s.to_string()).collect();
    let circuit = system.circuit().cloned();
    if circuit_logs && let Some(c) = &circuit {
        channels.extend(c.log_channels().iter().map(|l| l.name.clone()));
    }
    let mut run = RigRun::start(system, solve, dt_out_s.max(1e-9), "time history")?;
    let n = (t_end_s / dt_out_s).round() as usize;
    let mut time_s = Vec::with_capacity(n + 1);
    let mut rows = Vec::with_capacity(n + 1);
    let mut out = vec![0.0; OUTPUTS.len()];
    let mut inputs = circuit
        .as_ref()
        .map(|c| vec![0.0; c.n_inputs()])
        .unwrap_or_default();
    let mut logs = circuit
        .as_ref()
        .map(|c| vec![0.0; c.log_channels().len()])
        .unwrap_or_default();
    for k in 0..=n {
        let t = (k as f64 * dt_out_s).min(t_end_s);
        if k > 0 {
            run.advance_to(t)?;
        }
        run.outputs(&mut out)?;
        let mut row = out.clone();
        if circuit_logs && let Some(c) = &circuit {
            run.solver.dae().circuit_inputs(t, &mut inputs);
            let y = run.solver.y()[..c.n_unknowns()].to_vec();
            let Some(ws) = run.output_workspace().circuit_mut() else {
                return Err(RigError::Model {
                    context: "time history".into(),
                    message: "the rig workspace has no circuit workspace".into(),
                });
            };
            c.log_values(t, &y, &inputs, ws, &mut logs)
                .map_err(|e| RigError::Model {
                    context: "time history".into(),
                    message: e.to_string(),
                })?;
            row.extend_from_slice(&logs);
        }
        time_s.push(t);
        rows.push(row);
    }
    Ok(History {
        channels,
        time_s,
        rows,
        stats: run.stats(),
        wall_s: wall.elapsed().as_secs_f64(),
    })
}
