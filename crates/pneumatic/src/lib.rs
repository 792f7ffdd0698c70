//! pneumetro-pneumatic: the pneumatic circuits of railway air-spring suspensions (Docquier,
//! chapters 2–3) as rows of one DAE, and the air-spring rig.
//!
//! # Components (one file each, thesis equation numbers in their docs)
//!
//! - [`chamber`]: bellows (V_b(z), A_e(z) linear, Eqs. 2.1, 2.3, or tabulated), tanks, cylinder
//!   chambers; mass and energy balances (Eqs. 2.10–2.12, 2.15) with the states (M, U); heat
//!   transfer none / Newton (Eq. 2.13) / lumped wall (Eq. 2.14).
//! - [`flow`]: incompressible algebraic (2.17) and differential (2.16) pipes, the Fanno line
//!   (2.20–2.26, tabulated per pipe, choked case included) and its differential form (2.27,
//!   α of 2.28), ISO 6358 restrictions (2.19, 2.35–2.37) with a C¹ laminar region, the
//!   discretised compressible pipe (2.30–2.34) on a staggered finite-volume grid, Colebrook
//!   (2.29) and the loss budget of Eq. 3.7, and the four entry-temperature hypotheses of §2.5.1.
//! - Valves (§2.6, compiled by [`circuit`]): levelling valve (supply and exhaust branches with a
//!   conductance table and dead band), safety valve, differential-pressure valve (between the
//!   chambers or venting to the atmosphere, Fig. 4.19b), leak, check valve; pressure sources and
//!   the atmosphere as boundary nodes; air-accounting states per boundary element.
//! - Double-acting pneumatic cylinders ("double cushions" of the pneumatic H2 system, §4.5.2,
//!   [`circuit::double_acting`]); [`hydraulic`]: the oil side of the hydraulic H2 system
//!   (§4.5.1: oil chambers with bulk modulus, adiabatic accumulators, incompressible lines,
//!   index-1 junction pressures) as a block of a circuit; [`h2`]: the H2 roll stiffness of
//!   Eqs. 4.3–4.4.
//! - [`mechanical`]: the reference models 1 (Berg) and 2 (oscillating air mass), parameters
//!   derived from the physical ones (Table 2.3).
//!
//! # Circuits
//!
//! A circuit is described in TOML ([`circuit::spec`]), validated (errors name the file, the
//! component and the field with its allowed range) and compiled into an immutable [`Circuit`]
//! that owns a contiguous block of DAE unknowns; [`CircuitWorkspace`] holds everything that
//! changes. The contract with a larger DAE (inputs z, ż and levers, bellows forces, pattern,
//! roots and modes, logs) is documented in [`circuit`].
//!
//! ```no_run
//! use pneumetro_pneumatic::Circuit;
//! let c = Circuit::from_file(std::path::Path::new("circuit.toml"))?;
//! let mut ws = c.workspace();
//! let (mut y, mut yp) = (vec![0.0; c.n_unknowns()], vec![0.0; c.n_unknowns()]);
//! let mut inputs = vec![0.0; c.n_inputs()];          // z, ż of every bellows, then levers
//! c.initial_state(&inputs, &mut ws, &mut y, &mut yp)?;
//! let mut r = vec![0.0; c.n_unknowns()];
//! c.residual(0.0, &y, &yp, &inputs, &mut ws, &mut r)?;   // r = 0 at the initial state
//! let force = c.bellows_force(0, &y, &inputs).force_n;    // Eq. 2.2
//! # let _ = (&mut inputs, force);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # The rig
//!
//! [`rig`] compiles a rig file (`vehicles/rigs/*.toml`: bellows, tank, named line
//! configurations) for one of the eight models into a [`rig::RigSystem`] driven by a prescribed
//! displacement, integrated by the project's BDF (`pneumetro-dae`): sine dwells
//! ([`rig::sine_dwell`], K_dyn, phase and D_z of Fig. 2.2), time histories
//! ([`rig::time_history`]), and the `pneumetro rig` command ([`rig::command`]).
//! [`rig::RigExtension`] adds mechanisms with their own states in parallel with the bellows.
//!
//! Units are SI throughout; pressures are absolute unless a name says `gauge`.
//!
//! Tests: `cargo test -p pneumetro-pneumatic --release` (thesis tables and figures in
//! `tests/thesis_chapter2.rs`, `tests/thesis_chapter3.rs`); benchmark:
//! `cargo bench -p pneumetro-pneumatic --bench rig_sweep` (`--features ida` adds SUNDIALS IDA).

pub mod chamber;
pub mod circuit;
pub mod error;
pub mod flow;
pub mod gas;
pub mod h2;
pub mod hydraulic;
pub mod mechanical;
pub mod regularise;
pub mod rig;
pub mod table;

pub use circuit::{Circuit, CircuitWorkspace};
pub use error::BuildError;
