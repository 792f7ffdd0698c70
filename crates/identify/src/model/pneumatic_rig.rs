//! The same bench as a rig of the pneumatic crate: [`rig_spec`] writes a
//! `pneumetro_pneumatic::rig::RigSpec` of a setup and baseline parameters (bellows with the
//! linear V_b(z) and A_e(z) of Eqs. 2.1 and 2.3, tank, the test's line with its total loss
//! coefficient, Newton heat transfer of Eq. 2.13 or the lumped wall of Eq. 2.14, half the
//! line's air in each chamber as in §3.3.2), compiled for model 3 (incompressible
//! differential line, Eq. 2.16), and [`simulate_pneumatic`] integrates it with the project's
//! BDF. It is the reference the fitted model is checked against (`tests/rig_crosscheck.rs`).

use std::sync::Arc;

use pneumetro_pneumatic::BuildError;
use pneumetro_pneumatic::chamber::HeatTransfer;
use pneumetro_pneumatic::circuit::Circuit;
use pneumetro_pneumatic::circuit::spec::{
    AmbientSpec, CircuitSpec, DensitySpec, HeatTransferSpec, InitialSpec,
};
use pneumetro_pneumatic::rig::spec::{
    EquivalentMechanicalSpec, LossCoefficientsSpec, RigBellowsSpec, RigDefaultsSpec, RigLineSpec,
    RigTankSpec,
};
use pneumetro_pneumatic::rig::{
    Motion, OUTPUTS, Plant, RigModel, RigOptions, RigRun, RigSpec, RigSystem, SolveSettings,
};

use super::parameters::RigParameters;
use super::rig::{GasTrajectory, RigSetup, heat_law};

/// Name of the rig's single line configuration.
const LINE: &str = "line";

/// The fitted model's heat-transfer law ([`heat_law`]) as a circuit spec.
fn heat(h: f64, wall_capacity: f64, split: f64) -> HeatTransferSpec {
    match heat_law(h, wall_capacity, split) {
        HeatTransfer::Adiabatic => HeatTransferSpec::Adiabatic,
        HeatTransfer::Newton { h_w_per_k } => HeatTransferSpec::Newton { h_w_per_k },
        HeatTransfer::Wall {
            inner_w_per_k,
            outer_w_per_k,
            heat_capacity_j_per_k,
        } => HeatTransferSpec::Wall {
            inner_w_per_k,
            outer_w_per_k,
            heat_capacity_j_per_k,
        },
    }
}

/// The rig description of a setup (baseline parameters: the extensions are not part of it).
pub fn rig_spec(setup: &RigSetup, p: &RigParameters) -> RigSpec {
    let mut line = RigLineSpec {
        name: LINE.into(),
        description: String::new(),
        tank: false,
        length_m: None,
        diameter_m: None,
        friction_factor: None,
        roughness_m: None,
        distributed_loss: None,
        elbows: 0,
        couplings: 0,
        orifices: 0,
        exit_loss: None,
        total_loss_coefficient: None,
        bellows_volume_m3: None,
        tank_volume_m3: None,
        sonic_conductance_m3_per_s_pa: None,
        critical_ratio: None,
        delay_per_kg: None,
        cells: None,
    };
    if let Some((vt, l)) = setup.tank {
        line.tank = true;
        line.length_m = Some(l.length_m);
        line.diameter_m = Some(l.diameter_m);
        line.total_loss_coefficient = Some(p.line_loss[l.index]);
        line.bellows_volume_m3 = Some(p.v_b0_m3 + 0.5 * l.volume_m3());
        line.tank_volume_m3 = Some(vt + 0.5 * l.volume_m3());
    }
    RigSpec {
        name: "bench".into(),
        description: String::new(),
        ambient: AmbientSpec {
            pressure_pa: setup.ambient_pa,
            temperature_k: setup.ambient_k,
        },
        gas: Default::default(),
        initial: InitialSpec {
            pressure_pa: Some(setup.ambient_pa + setup.p0_gauge_pa),
            gauge_pressure_pa: None,
            temperature_k: Some(setup.ambient_k),
        },
        bellows: RigBellowsSpec {
            volume_m3: Some(p.v_b0_m3),
            volume_gradient_m2: Some(p.dvb_dz_m2),
            effective_area_m2: Some(p.ae0_m2),
            effective_area_gradient_m: Some(p.dae_dz_m),
            volume_table: None,
            effective_area_table: None,
            heat_transfer: Some(heat(
                p.h_bellows_w_per_k,
                p.wall_bellows.capacity_j_per_k,
                p.wall_split,
            )),
        },
        tank: setup.tank.map(|(vt, _)| RigTankSpec {
            volume_m3: vt,
            heat_transfer: Some(heat(
                p.h_tank_w_per_k,
                p.wall_tank.capacity_j_per_k,
                p.wall_split,
            )),
        }),
        defaults: RigDefaultsSpec::default(),
        loss_coefficients: LossCoefficientsSpec::default(),
        lines: vec![line],
        equivalent_mechanical: EquivalentMechanicalSpec::default(),
    }
}

/// The circuit of a setup for model 3, with the line density the mean of its end densities
/// (as the fitted model's) and the flow regularisation width `q_small_kg_per_s` (upwind blend
/// and smoothed q|q|).
pub fn circuit_spec(
    setup: &RigSetup,
    p: &RigParameters,
    q_small_kg_per_s: f64,
) -> Result<CircuitSpec, BuildError> {
    let options = RigOptions {
        line: Some(LINE.into()),
        ..Default::default()
    };
    let mut spec =
        rig_spec(setup, p).circuit_spec("bench", RigModel::IncompressibleDifferential, &options)?;
    spec.options.q_small_kg_per_s = q_small_kg_per_s;
    for pipe in &mut spec.pipes {
        pipe.density = Some(DensitySpec::Mean);
    }
    Ok(spec)
}

/// Integrates the pneumatic rig of a setup from rest at t = 0 under `motion` and records
/// z, the gauge pressures and the temperatures at `out_times` (non-decreasing, ≥ 0), and the
/// rig's bellows force A_e(z)(p_b − p_a), N (Eq. 2.2).
pub fn simulate_pneumatic(
    setup: &RigSetup,
    p: &RigParameters,
    motion: Motion,
    q_small_kg_per_s: f64,
    settings: &SolveSettings,
    max_step_s: f64,
    out_times: &[f64],
) -> Result<(GasTrajectory, Vec<f64>), String> {
    let spec = circuit_spec(setup, p, q_small_kg_per_s).map_err(|e| e.to_string())?;
    let circuit = Circuit::compile(&spec, "bench").map_err(|e| e.to_string())?;
    let system = RigSystem::new(Plant::circuit(Arc::new(circuit)), motion, Vec::new());
    let mut run =
        RigRun::start(system, settings, max_step_s, "bench").map_err(|e| e.to_string())?;
    let pa = setup.ambient_pa;
    let mut out = [0.0; OUTPUTS.len()];
    let mut tr = GasTrajectory::default();
    let mut force = Vec::with_capacity(out_times.len());
    for &t in out_times {
        if t > run.solver.t() {
            run.advance_to(t).map_err(|e| e.to_string())?;
        }
        run.outputs(&mut out).map_err(|e| e.to_string())?;
        force.push(out[0]);
        tr.time_s.push(t);
        tr.z_m.push(out[1]);
        tr.zdd_m_per_s2.push(0.0);
        tr.p_bellows_pa.push(out[2] - pa);
        tr.t_bellows_k.push(out[4]);
        if setup.tank.is_some() {
            tr.p_tank_pa.push(out[3] - pa);
            tr.t_tank_k.push(out[5]);
        }
    }
    Ok((tr, force))
}
