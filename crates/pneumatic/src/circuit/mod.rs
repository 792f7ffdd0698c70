//! Pneumatic circuits built from TOML: chambers and flow elements connected by name, compiled into
//! an immutable [`Circuit`] that owns a contiguous block of DAE unknowns.
//!
//! Volumes (chambers, pipe cells) own the states and their balance rows; flow elements add mass
//! and enthalpy flows into the volumes they connect and own no state unless their law has one
//! (differential pipes own their mass flow, the discretised pipe its cells and faces), after
//! the volume/flow split of the `Modelica.Fluid` library. Flows are positive from port a
//! (`from`) to port b (`to`).
//!
//! # Contract with the assembler of a larger DAE
//!
//! - **Unknowns.** [`Circuit::n_unknowns`] unknowns with kinds [`Circuit::var_kinds`] and names
//!   [`Circuit::unknown_names`] (differential: chamber mass M and internal energy U, wall
//!   temperatures, differential pipe flows, pipe cells and faces, air-accounting masses, and for
//!   a hydraulic system its oil masses, accumulator gas volumes and line flows; index-1
//!   algebraic: the pressures of hydraulic junctions). Place them anywhere as one contiguous
//!   block at `offset` and pass the block's slices of y, y', r. Absolute tolerances:
//!   [`Circuit::unknown_scales`] gives a typical magnitude of each unknown (atol_i = rtol ·
//!   scale_i works well).
//! - **Inputs.** [`Circuit::n_inputs`] values supplied by the mechanics at every evaluation:
//!   for moving chamber b (bellows, cylinder chamber, oil chamber of a hydraulic cylinder) its
//!   displacement z [m] at [`Circuit::bellows_z_input`] and velocity ż [m/s] at
//!   [`Circuit::bellows_zdot_input`] (z positive when the upper plate moves up, §2.1); then one
//!   lever displacement [m] per lever name ([`Circuit::lever_input`]; positive = air spring
//!   crushed = admission).
//! - **Rows.** [`Circuit::residual`] fills the block's rows r = y' − f(t, y, inputs) for the
//!   differential unknowns and r = −g(t, y, inputs) for the algebraic ones; it does not
//!   allocate. [`Circuit::initial_state`] gives a consistent (y, y') at rest.
//! - **Pattern.** [`Circuit::pattern_entries`] lists (row, [`Column`]) pairs, union over every
//!   valve mode; a [`Column::Input`] must be mapped to every global unknown that input depends
//!   on. [`Circuit::add_to_pattern`] does both with an offset and a map of inputs to columns.
//! - **Outputs.** [`Circuit::bellows_force`] gives F = A_e(z)(p − p_a) (Eq. 2.2) with ∂F/∂z and
//!   the derivative with respect to the one circuit unknown it depends on
//!   ([`Circuit::bellows_force_unknown`]: an air chamber's internal energy, an oil chamber's
//!   oil mass).
//! - **Events.** Valve dead bands and set points are zones with root functions
//!   ([`Circuit::num_roots`], [`Circuit::roots`]); [`Circuit::handle_roots`] applies the fired
//!   roots to the mode flags of the [`CircuitWorkspace`] and says whether to restart the BDF.
//!   A fresh workspace takes its modes from the state of its first evaluation;
//!   [`Circuit::update_modes`] sets them explicitly. With `options.switching = "smooth"` there
//!   are no roots and the C¹ characteristics are evaluated everywhere.
//! - **Logs.** [`Circuit::log_channels`], [`Circuit::log_values`]: pressures, temperatures,
//!   masses, wall temperatures, bellows forces and volumes, element flows, valve modes,
//!   pipe-cell pressures, air supplied per source element, exhausted per exhaust element, and
//!   the totals; [`Circuit::stored_mass_kg`], [`Circuit::air_supplied_kg`],
//!   [`Circuit::air_exhausted_kg`] close the air balance (stored − stored₀ = supplied −
//!   exhausted to round-off).

pub(crate) mod compile;
pub mod double_acting;
mod eval;
mod log;
mod model;
mod pattern;
pub mod spec;
mod switching;

pub use eval::{BellowsForce, CircuitWorkspace};
pub use model::{BoundaryRole, Circuit, Column, LogChannel};
pub use switching::RootInfo;

use pneumetro_dae::{PatternBuilder, VarKind};

use crate::error::BuildError;
use crate::gas::{Ambient, Gas};

impl Circuit {
    /// Reads, validates and compiles a circuit TOML file.
    pub fn from_file(path: &std::path::Path) -> Result<Circuit, BuildError> {
        let spec = spec::CircuitSpec::from_file(path)?;
        Circuit::compile(&spec, &path.display().to_string())
    }

    /// Parses and compiles a circuit from TOML text; `file` names it in errors.
    pub fn from_toml_str(text: &str, file: &str) -> Result<Circuit, BuildError> {
        Circuit::compile(&spec::CircuitSpec::from_toml_str(text, file)?, file)
    }

    /// File the circuit was compiled from.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Circuit name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Gas properties.
    pub fn gas(&self) -> &Gas {
        &self.gas
    }

    /// Ambient conditions.
    pub fn ambient(&self) -> &Ambient {
        &self.ambient
    }

    /// Number of unknowns of the circuit's block.
    pub fn n_unknowns(&self) -> usize {
        self.var_kinds.len()
    }

    /// Kind of each unknown.
    pub fn var_kinds(&self) -> &[VarKind] {
        &self.var_kinds
    }

    /// Name of each unknown (`component.quantity_unit`).
    pub fn unknown_names(&self) -> &[String] {
        &self.unknown_names
    }

    /// Number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.input_names.len()
    }

    /// Name of each input.
    pub fn input_names(&self) -> &[String] {
        &self.input_names
    }

    /// Number of moving chambers (bellows and cylinder chambers).
    pub fn n_bellows(&self) -> usize {
        self.bellows.len()
    }

    /// Name of moving chamber `b`.
    pub fn bellows_name(&self, b: usize) -> &str {
        &self.bellows[b].name
    }

    /// Index of the moving chamber called `name`.
    pub fn bellows_index(&self, name: &str) -> Option<usize> {
        self.bellows.iter().position(|p| p.name == name)
    }

    /// Input index of the displacement z [m] of moving chamber `b`.
    pub fn bellows_z_input(&self, b: usize) -> usize {
        self.bellows[b].z_input
    }

    /// Input index of the velocity ż [m/s] of moving chamber `b`.
    pub fn bellows_zdot_input(&self, b: usize) -> usize {
        self.bellows[b].zdot_input
    }

    /// Chamber index of moving chamber `b` (for [`Circuit::chamber_pressure`]); `usize::MAX`
    /// for an oil chamber of the hydraulic system, which is not an air chamber.
    pub fn bellows_chamber(&self, b: usize) -> usize {
        self.bellows[b].chamber
    }

    /// Local unknown the force of moving chamber `b` depends on (besides its z): the internal
    /// energy of an air chamber, the oil mass of an oil chamber.
    pub fn bellows_force_unknown(&self, b: usize) -> usize {
        let port = &self.bellows[b];
        match (port.hydraulic, &self.hydraulic) {
            (Some(k), Some(h)) => h.port_force_unknown(k),
            _ => self.chambers[port.chamber].energy,
        }
    }

    /// The hydraulic system, when the circuit has one (its accessors take the circuit's block
    /// of unknowns and inputs).
    pub fn hydraulic(&self) -> Option<&crate::hydraulic::HydraulicNetwork> {
        self.hydraulic.as_ref()
    }

    /// Lever names, in input order.
    pub fn lever_names(&self) -> &[String] {
        &self.levers
    }

    /// Input index of the lever called `name`.
    pub fn lever_input(&self, name: &str) -> Option<usize> {
        self.levers
            .iter()
            .position(|l| l == name)
            .map(|i| 2 * self.bellows.len() + i)
    }

    /// Number of chambers.
    pub fn n_chambers(&self) -> usize {
        self.chambers.len()
    }

    /// Index of the chamber called `name`.
    pub fn chamber_index(&self, name: &str) -> Option<usize> {
        self.chambers.iter().position(|c| c.name == name)
    }

    /// Name of chamber `c`.
    pub fn chamber_name(&self, c: usize) -> &str {
        &self.chambers[c].name
    }

    /// Local indices (mass, internal energy) of chamber `c`'s unknowns.
    pub fn chamber_unknowns(&self, c: usize) -> (usize, usize) {
        (self.chambers[c].mass, self.chambers[c].energy)
    }

    /// Names of the flow elements (a levelling valve contributes `NAME.supply` and `NAME.exhaust`).
    pub fn element_names(&self) -> Vec<&str> {
        self.elements.iter().map(|e| e.name.as_str()).collect()
    }

    /// Whether a pipe uses the discretised model (Eqs. 2.30–2.34).
    pub fn has_discretised_pipe(&self) -> bool {
        self.elements
            .iter()
            .any(|e| matches!(e.law, model::Law::Discretised { .. }))
    }

    /// Index of the flow element called `name`.
    pub fn element_index(&self, name: &str) -> Option<usize> {
        self.elements.iter().position(|e| e.name == name)
    }

    /// Typical magnitude of each unknown, for absolute tolerances (atol_i = rtol · scale_i):
    /// the initial value for masses, energies and temperatures; the stored air mass per second
    /// for flows; the stored air mass for the accounting states.
    pub fn unknown_scales(&self, y0: &[f64]) -> Vec<f64> {
        let total = self.stored_mass_kg(y0);
        self.unknown_names
            .iter()
            .enumerate()
            .map(|(i, name)| {
                if let Some(h) = self.hydraulic.as_ref().filter(|h| i >= h.first_unknown()) {
                    return h.unknown_scale(i, y0);
                }
                let flow = name.ends_with("mass_flow_kg_per_s");
                let account = name.ends_with("supplied_kg") || name.ends_with("exhausted_kg");
                let energy_account = name.ends_with("work_j") || name.ends_with("heat_lost_j");
                if flow || account {
                    total
                } else if energy_account {
                    self.stored_energy_j(y0)
                } else {
                    y0[i].abs().max(1e-30)
                }
            })
            .collect()
    }

    /// Slowest thermal time constant of each chamber's air at state `y0` [s]: M c_v/h_eq for
    /// Newton exchange (Eq. 2.13), the slow eigenvalue of the air–wall pair for the lumped wall
    /// (Eq. 2.14), ∞ when adiabatic or insulated.
    pub fn thermal_time_constants(&self, y0: &[f64]) -> Vec<f64> {
        use crate::chamber::HeatTransfer;
        self.chambers
            .iter()
            .map(|c| {
                let ca = y0[c.mass] * self.gas.cv();
                match c.heat {
                    HeatTransfer::Adiabatic => f64::INFINITY,
                    HeatTransfer::Newton { h_w_per_k } if h_w_per_k > 0.0 => ca / h_w_per_k,
                    HeatTransfer::Newton { .. } => f64::INFINITY,
                    HeatTransfer::Wall {
                        inner_w_per_k: hi,
                        outer_w_per_k: ha,
                        heat_capacity_j_per_k: cw,
                    } => {
                        let tr = hi / ca + (hi + ha) / cw;
                        let det = hi * ha / (ca * cw);
                        let slow = 0.5 * (tr - (tr * tr - 4.0 * det).max(0.0).sqrt());
                        if slow > 0.0 {
                            1.0 / slow
                        } else {
                            f64::INFINITY
                        }
                    }
                }
            })
            .collect()
    }

    /// Structural entries (row, column) of the block, sorted; includes the diagonal.
    pub fn pattern_entries(&self) -> &[(usize, Column)] {
        &self.pattern
    }

    /// Adds the block's entries to a global pattern: local unknown i is global `offset + i`;
    /// input k depends on the global unknowns `input_columns(k)`.
    pub fn add_to_pattern(
        &self,
        builder: &mut PatternBuilder,
        offset: usize,
        input_columns: &dyn Fn(usize) -> Vec<usize>,
    ) {
        let per_input: Vec<Vec<usize>> = (0..self.n_inputs()).map(input_columns).collect();
        for &(row, col) in &self.pattern {
            match col {
                Column::Unknown(i) => {
                    builder.add(offset + row, offset + i);
                }
                Column::Input(k) => {
                    for &g in &per_input[k] {
                        builder.add(offset + row, g);
                    }
                }
            }
        }
    }
}
