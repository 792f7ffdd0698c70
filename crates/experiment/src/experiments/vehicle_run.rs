//! Pieces shared by the sampled full-car runs (loading, ΔQ/Q, track runs): the solver start
//! from the static equilibrium, the circuit's log columns of a sample row and the
//! air-accounting columns among them.

use pneumetro_dae::{Bdf, Dae, SolverOptions};
use pneumetro_pneumatic::Circuit;
use pneumetro_vehicle::VehicleDae;
use pneumetro_vehicle::secondary::{PneumaticSecondary, PortState, Secondary};

/// The vehicle DAE with its pneumatic circuit.
pub(crate) type PneumaticDae = VehicleDae<PneumaticSecondary>;
/// Its workspace.
pub(crate) type PneumaticWorkspace = <PneumaticDae as Dae>::Workspace;

/// The BDF started at t = 0 from a consistent (y0, y'0), with the valve modes set from y0; the
/// error is the solver's message.
pub(crate) fn start_solver<'a>(
    dae: &'a PneumaticDae,
    options: SolverOptions,
    y0: &[f64],
    yp0: &[f64],
) -> Result<Bdf<&'a PneumaticDae>, String> {
    // a Newton failure with a matrix of an earlier c_j first tries the stored dF/dy, dF/dy'
    // re-combined at the current c_j: ΔQ/Q all valves 25 300 → 21 800 residual evaluations
    // (12 500 → 9900 for finite-difference columns), loading 58 200 → 52 900, ΔQ/Q max
    // 0.4218 → 0.4217, comfort 20 m/s a_w z front 0.09658 → 0.09656 m/s²
    let options = SolverOptions {
        recombine_before_new_jacobian: true,
        ..options
    };
    let mut solver = Bdf::new(dae, options).map_err(|e| e.to_string())?;
    solver.init(0.0, y0, yp0).map_err(|e| e.to_string())?;
    dae.init_modes(0.0, y0, solver.workspace_mut())
        .map_err(|e| e.to_string())?;
    Ok(solver)
}

/// Appends the circuit's log values (in the order of its `log_channels`) to `row`, at the
/// ports of the last `dae.ports` call on `ws`; `circuit_log` is scratch of that length.
///
/// `ws` is a recording workspace, not the integrator's: its valve modes (open/closed zones)
/// are set here from the sign of the root functions at the recorded state, so the logged
/// valve flows and `*.open` flags are those of the state (a workspace's modes are otherwise
/// fixed by its first evaluation, and every valve opened later would log a zero flow).
pub(crate) fn push_circuit_log(
    dae: &PneumaticDae,
    y: &[f64],
    ws: &mut PneumaticWorkspace,
    circuit_log: &mut [f64],
    row: &mut Vec<f64>,
) {
    let ports = PortState {
        z: &ws.z,
        zdot: &ws.zdot,
        lever: &ws.lever,
    };
    let y_secondary = &y[dae.secondary_offset()..];
    dae.secondary()
        .update_modes(y_secondary, &ports, &mut ws.secondary);
    dae.secondary()
        .log_values(y_secondary, &ports, &mut ws.secondary, circuit_log);
    row.extend_from_slice(circuit_log);
}

/// Columns of the air accounting (kg) in a sample row that ends with the circuit's log.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AirColumns {
    supplied: Option<usize>,
    exhausted: Option<usize>,
    stored: Option<usize>,
}

impl AirColumns {
    /// The columns for rows of `n_channels` values whose last ones are `circuit`'s log.
    pub(crate) fn new(circuit: &Circuit, n_channels: usize) -> Self {
        let base = n_channels - circuit.log_channels().len();
        let col = |name: &str| circuit.log_channel_index(name).map(|i| base + i);
        Self {
            supplied: col("air.supplied_kg"),
            exhausted: col("air.exhausted_kg"),
            stored: col("air.stored_kg"),
        }
    }

    fn pick(row: &[f64], col: Option<usize>) -> f64 {
        col.map(|i| row[i]).unwrap_or(f64::NAN)
    }

    /// Air supplied by the sources so far, kg (NaN without accounting).
    pub(crate) fn supplied(&self, row: &[f64]) -> f64 {
        Self::pick(row, self.supplied)
    }

    /// Air exhausted to the atmosphere so far, kg.
    pub(crate) fn exhausted(&self, row: &[f64]) -> f64 {
        Self::pick(row, self.exhausted)
    }

    /// Air stored in the circuit, kg.
    pub(crate) fn stored(&self, row: &[f64]) -> f64 {
        Self::pick(row, self.stored)
    }
}
