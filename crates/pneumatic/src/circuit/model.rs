//! The compiled circuit: immutable after [`Circuit::compile`](super::Circuit::compile), shareable
//! between threads. Indices, parameters in SI, the unknown layout and the sparsity entries.

use pneumetro_dae::VarKind;

use crate::chamber::{ChamberGeometry, HeatTransfer};
use crate::flow::discretised::DiscretisedPipe;
use crate::flow::enthalpy::EntryTemperature;
use crate::flow::fanno::FannoTable;
use crate::flow::incompressible::IncompressiblePipe;
use crate::flow::iso6358::Iso6358;
use crate::gas::{Ambient, Gas};
use crate::table::MonotoneCubic;

/// A column of the circuit's Jacobian block: one of its own unknowns or one of its inputs
/// (bellows displacement and velocity, lever displacements), which the assembler maps to the
/// global unknowns they depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Column {
    /// Local unknown index.
    Unknown(usize),
    /// Input index.
    Input(usize),
}

/// Role of a boundary node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundaryRole {
    /// A compressed-air source: flows from it are counted as air supplied.
    Source,
    /// The atmosphere: flows into it are counted as air exhausted.
    Atmosphere,
}

/// What a node is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum NodeKind {
    /// A chamber (index into `chambers`).
    Chamber(usize),
    /// A boundary at fixed pressure and temperature.
    Boundary {
        pressure_pa: f64,
        temperature_k: f64,
        role: BoundaryRole,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Node {
    pub name: String,
    pub kind: NodeKind,
}

/// A compiled chamber and its unknowns.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Chamber {
    pub name: String,
    pub node: usize,
    pub geometry: ChamberGeometry,
    pub heat: HeatTransfer,
    /// Unknown M [kg].
    pub mass: usize,
    /// Unknown U [J].
    pub energy: usize,
    /// Unknown T_w [K] (lumped wall).
    pub wall: Option<usize>,
    /// Unknown ∫ p dV [J] (energy accounting).
    pub work: Option<usize>,
    /// Unknown ∫ dQ/dt [J] (energy accounting).
    pub heat_lost: Option<usize>,
    /// Bellows index when the chamber has a moving wall.
    pub bellows: Option<usize>,
    pub initial_pressure_pa: f64,
    pub initial_temperature_k: f64,
}

/// Inputs of a chamber with a moving wall.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BellowsPort {
    pub name: String,
    /// Air chamber index (`usize::MAX` for an oil chamber of the hydraulic system).
    pub chamber: usize,
    pub z_input: usize,
    pub zdot_input: usize,
    /// Port index in the hydraulic system, for an oil chamber.
    pub hydraulic: Option<usize>,
}

/// Density used by an incompressible law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Density {
    Constant(f64),
    Mean,
    Upstream,
}

/// Conductance of an ISO 6358 element.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Opening {
    /// The orifice's own conductance.
    Fixed,
    /// Conductance [m³/(s·Pa)] tabulated against a lever input.
    Lever { input: usize, table: MonotoneCubic },
}

/// Flow law of an element (positive flow from node a to node b).
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Law {
    /// Eq. 2.17.
    IncompressibleAlgebraic {
        pipe: IncompressiblePipe,
        density: Density,
        dp_small_pa: f64,
    },
    /// Eq. 2.16; owns the flow unknown.
    IncompressibleDifferential {
        pipe: IncompressiblePipe,
        density: Density,
        flow: usize,
    },
    /// Eqs. 2.20–2.26.
    FannoAlgebraic {
        table: FannoTable,
        area_m2: f64,
        dp_small_pa: f64,
    },
    /// Eq. 2.27; owns the flow unknown.
    FannoDifferential {
        table: FannoTable,
        area_m2: f64,
        alpha_per_kg: f64,
        flow: usize,
    },
    /// Eqs. 2.19/2.35–2.36.
    Iso { orifice: Iso6358, opening: Opening },
    /// Fig. 2.22b: q = table(p_plus − p_minus) ≥ 0.
    DifferentialValve {
        plus: usize,
        minus: usize,
        table: MonotoneCubic,
    },
    /// ISO 6358 from a to b only, opening over [cracking, cracking + span].
    CheckValve {
        orifice: Iso6358,
        cracking_pa: f64,
        span_pa: f64,
    },
    /// Eqs. 2.30–2.34; owns the block of unknowns starting at `first`.
    Discretised {
        pipe: Box<DiscretisedPipe>,
        first: usize,
        scratch: usize,
    },
}

impl Law {
    /// Whether the law owns unknowns.
    pub fn first_unknown(&self) -> Option<usize> {
        match self {
            Law::IncompressibleDifferential { flow, .. } | Law::FannoDifferential { flow, .. } => {
                Some(*flow)
            }
            Law::Discretised { first, .. } => Some(*first),
            _ => None,
        }
    }
}

/// Accounting of the air exchanged with a boundary node through one element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Account {
    /// Unknown holding the integrated mass [kg].
    pub unknown: usize,
    /// +1 when the boundary is port a, −1 when it is port b: `sign · q` enters the circuit.
    pub into_circuit_sign: f64,
    pub role: BoundaryRole,
}

/// A compiled flow element.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Element {
    pub name: String,
    /// Component the element belongs to (a levelling valve compiles to two elements).
    pub component: String,
    pub a: usize,
    pub b: usize,
    pub law: Law,
    pub entry: EntryTemperature,
    pub q_small_kg_per_s: f64,
    /// Switching zone (index into the circuit's roots and the workspace's flags).
    pub zone: Option<usize>,
    pub account: Option<Account>,
}

/// Root function of a switching zone; the zone is open while it is positive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum RootKind {
    /// g = sign·(lever − threshold).
    Lever {
        input: usize,
        threshold_m: f64,
        sign: f64,
    },
    /// g = p_plus − p_minus − threshold.
    PressureDifference {
        plus: usize,
        minus: usize,
        threshold_pa: f64,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Zone {
    pub element: usize,
    pub kind: RootKind,
}

/// A named log channel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogChannel {
    /// Channel name, `component.quantity_unit`.
    pub name: String,
    /// SI unit.
    pub unit: &'static str,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum LogSource {
    Pressure(usize),
    Temperature(usize),
    Mass(usize),
    WallTemperature(usize),
    BellowsForce(usize),
    BellowsVolume(usize),
    FlowA(usize),
    FlowB(usize),
    CellPressure {
        element: usize,
        cell: usize,
    },
    Open(usize),
    Unknown(usize),
    StoredMass,
    Supplied,
    Exhausted,
    /// Log channel of the hydraulic system.
    Hydraulic(usize),
}

/// A compiled pneumatic circuit (see the crate documentation for the contract).
#[derive(Clone, Debug)]
pub struct Circuit {
    pub(crate) file: String,
    pub(crate) name: String,
    pub(crate) gas: Gas,
    pub(crate) ambient: Ambient,
    pub(crate) nodes: Vec<Node>,
    pub(crate) chambers: Vec<Chamber>,
    pub(crate) bellows: Vec<BellowsPort>,
    pub(crate) levers: Vec<String>,
    pub(crate) elements: Vec<Element>,
    pub(crate) zones: Vec<Zone>,
    pub(crate) var_kinds: Vec<VarKind>,
    pub(crate) unknown_names: Vec<String>,
    pub(crate) input_names: Vec<String>,
    pub(crate) pattern: Vec<(usize, Column)>,
    pub(crate) log_channels: Vec<LogChannel>,
    pub(crate) log_sources: Vec<LogSource>,
    /// Hydraulic system (H2), its unknowns after the air unknowns.
    pub(crate) hydraulic: Option<crate::hydraulic::HydraulicNetwork>,
}
