//! Compilation of a rig description with one line configuration and one model into a runnable
//! system: a circuit (models 3–5, Fanno, discretised) or a reference mechanical model (1, 2).

use crate::circuit::Circuit;
use crate::circuit::compile::{Ctx, loss_budget};
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::flow::enthalpy::EntryTemperature;
use crate::gas::Gas;
use crate::mechanical::{BellowsTank, EquivalentMechanical, OscillatingMass};

use super::model::RigModel;
use super::spec::{RigLineSpec, RigSpec};

/// Name of the bellows chamber in rig circuits.
pub const BELLOWS: &str = "bellows";
/// Name of the tank chamber in rig circuits.
pub const TANK: &str = "tank";
/// Name of the flow element between them.
pub const LINE: &str = "line";

/// Run options that select what the rig compiles to.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigOptions {
    /// Line configuration (default: the rig's `defaults.line`, or its only line).
    pub line: Option<String>,
    /// Newton heat-transfer coefficient h_eq [W/K] for both chambers (Eq. 2.13), replacing the
    /// rig file's heat-transfer models.
    pub heat_transfer_w_per_k: Option<f64>,
    /// Temperature of entering air (§2.5.1), replacing the rig default.
    pub entry_temperature: Option<EntryTemperature>,
    /// Cells of the discretised pipe.
    pub cells: Option<usize>,
    /// Initial absolute pressure [Pa], replacing the rig file's.
    pub initial_pressure_pa: Option<f64>,
}

/// A compiled rig model.
#[derive(Clone, Debug)]
pub enum RigKind {
    /// A thermodynamic circuit with its bellows at index 0 and tank (if any) at index 1.
    Circuit(Box<Circuit>),
    /// Model 1.
    EquivalentMechanical(EquivalentMechanical),
    /// Model 2.
    OscillatingMass(OscillatingMass),
}

/// A rig compiled for one model and one line configuration.
#[derive(Clone, Debug)]
pub struct CompiledRig {
    /// The model.
    pub model: RigModel,
    /// The line configuration.
    pub line: String,
    /// What runs.
    pub kind: RigKind,
    /// Physical bellows–pipe–tank parameters (linear bellows with a tank only).
    pub physical: Option<BellowsTank>,
    /// The circuit description the rig compiled to (thermodynamic models).
    pub circuit_spec: Option<CircuitSpec>,
}

impl RigSpec {
    /// The line configuration selected by `options` (or the default).
    pub fn selected_line(
        &self,
        file: &str,
        options: &RigOptions,
    ) -> Result<&RigLineSpec, BuildError> {
        let name = options
            .line
            .clone()
            .or_else(|| self.defaults.line.clone())
            .or_else(|| (self.lines.len() == 1).then(|| self.lines[0].name.clone()));
        let Some(name) = name else {
            return Err(BuildError::Missing {
                file: file.into(),
                component: "defaults".into(),
                field: "line".into(),
                context: "(several line configurations and none chosen with --line)".into(),
            });
        };
        self.line(&name).ok_or_else(|| BuildError::UnknownNode {
            file: file.into(),
            component: "--line".into(),
            field: "line".into(),
            name: name.as_str().into(),
            known: self
                .lines
                .iter()
                .map(|l| l.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
                .into(),
        })
    }

    /// The circuit of a thermodynamic model on the selected line.
    pub fn circuit_spec(
        &self,
        file: &str,
        model: RigModel,
        options: &RigOptions,
    ) -> Result<CircuitSpec, BuildError> {
        let ctx = Ctx { file };
        let line = self.selected_line(file, options)?;
        let lc = format!("line `{}`", line.name);
        if model.is_mechanical() {
            return Err(ctx.topology(
                &lc,
                format!("model `{model}` is a mechanical model without a circuit"),
            ));
        }
        let b = &self.bellows;
        let heat = |own: Option<HeatTransferSpec>| match options.heat_transfer_w_per_k {
            Some(h) => Some(HeatTransferSpec::Newton { h_w_per_k: h }),
            None => own,
        };
        let mut bellows_volume = line.bellows_volume_m3.or(b.volume_m3);
        let mut tank_volume = match (&self.tank, line.tank) {
            (Some(t), true) => Some(line.tank_volume_m3.unwrap_or(t.volume_m3)),
            (None, true) => {
                return Err(ctx.missing(
                    &lc,
                    "tank",
                    "(the line connects a tank but the rig has no [tank])",
                ));
            }
            (_, false) => None,
        };
        let mut spec = CircuitSpec {
            name: format!("{} / {} / {model}", self.name, line.name),
            ambient: self.ambient,
            gas: self.gas,
            initial: self.initial,
            options: OptionsSpec::default(),
            ..Default::default()
        };
        if let Some(p) = options.initial_pressure_pa {
            spec.initial.pressure_pa = Some(p);
            spec.initial.gauge_pressure_pa = None;
        }
        if let Some(tv) = tank_volume {
            let length = ctx.required(&lc, "length_m", line.length_m, "for a line to the tank")?;
            let diameter =
                ctx.required(&lc, "diameter_m", line.diameter_m, "for a line to the tank")?;
            let pipe_model = match model {
                RigModel::IncompressibleDifferential => Some(PipeModel::IncompressibleDifferential),
                RigModel::IncompressibleAlgebraic => Some(PipeModel::IncompressibleAlgebraic),
                RigModel::FannoAlgebraic => Some(PipeModel::FannoAlgebraic),
                RigModel::FannoDifferential => Some(PipeModel::FannoDifferential),
                RigModel::Discretised => Some(PipeModel::Discretised),
                _ => None,
            };
            let lcoef = &self.loss_coefficients;
            let mut losses = Vec::new();
            for (name, count, zeta) in [
                ("elbow", line.elbows, lcoef.elbow),
                ("coupling", line.couplings, lcoef.coupling),
                ("orifice", line.orifices, lcoef.orifice),
            ] {
                if count > 0 {
                    losses.push(SingularLossSpec {
                        name: name.into(),
                        count,
                        zeta,
                    });
                }
            }
            let entry = options
                .entry_temperature
                .or(self.defaults.entry_temperature);
            if let Some(pm) = pipe_model {
                if pm == PipeModel::Discretised {
                    // The cells hold the line's air: take half its volume out of each chamber.
                    let half = 0.5 * std::f64::consts::PI * diameter * diameter / 4.0 * length;
                    bellows_volume = bellows_volume.map(|v| v - half);
                    tank_volume = Some(tv - half);
                }
                spec.pipes.push(PipeSpec {
                    name: LINE.into(),
                    from: BELLOWS.into(),
                    to: TANK.into(),
                    model: pm,
                    length_m: Some(length),
                    diameter_m: Some(diameter),
                    friction_factor: line.friction_factor,
                    roughness_m: line.roughness_m,
                    distributed_loss: line.distributed_loss,
                    singular_losses: losses,
                    exit_loss: line.exit_loss,
                    total_loss_coefficient: line.total_loss_coefficient,
                    density: None,
                    delay_per_kg: if pm == PipeModel::FannoDifferential {
                        line.delay_per_kg
                    } else {
                        None
                    },
                    cells: if pm == PipeModel::Discretised {
                        options.cells.or(line.cells).or(self.defaults.cells)
                    } else {
                        None
                    },
                    numerical_dissipation: None,
                    entry_temperature: if pm == PipeModel::Discretised {
                        None
                    } else {
                        entry
                    },
                    dp_small_pa: None,
                });
            } else {
                let c = ctx.required(
                    &lc,
                    "sonic_conductance_m3_per_s_pa",
                    line.sonic_conductance_m3_per_s_pa,
                    "for model iso6358",
                )?;
                spec.orifices.push(OrificeSpec {
                    name: LINE.into(),
                    from: BELLOWS.into(),
                    to: TANK.into(),
                    model: OrificeModel::Iso6358,
                    conductance_m3_per_s_pa: Some(c),
                    critical_ratio: line.critical_ratio,
                    subsonic_index: None,
                    laminar_ratio: None,
                    reference_density_kg_per_m3: None,
                    diameter_m: None,
                    loss_coefficient: None,
                    density: None,
                    entry_temperature: entry,
                    dp_small_pa: None,
                });
            }
            spec.chambers.push(ChamberSpec {
                name: TANK.into(),
                kind: ChamberKind::Tank,
                volume_m3: tank_volume,
                volume_gradient_m2: None,
                effective_area_m2: None,
                effective_area_gradient_m: None,
                volume_table: None,
                effective_area_table: None,
                piston_area_m2: None,
                side: None,
                initial_pressure_pa: None,
                initial_gauge_pressure_pa: None,
                initial_temperature_k: None,
                heat_transfer: heat(self.tank.as_ref().and_then(|t| t.heat_transfer)),
            });
        }
        spec.chambers.insert(
            0,
            ChamberSpec {
                name: BELLOWS.into(),
                kind: ChamberKind::Bellows,
                volume_m3: if b.volume_table.is_some() {
                    None
                } else {
                    bellows_volume
                },
                volume_gradient_m2: b.volume_gradient_m2,
                effective_area_m2: b.effective_area_m2,
                effective_area_gradient_m: b.effective_area_gradient_m,
                volume_table: b.volume_table.clone(),
                effective_area_table: b.effective_area_table.clone(),
                piston_area_m2: None,
                side: None,
                initial_pressure_pa: None,
                initial_gauge_pressure_pa: None,
                initial_temperature_k: None,
                heat_transfer: heat(b.heat_transfer),
            },
        );
        Ok(spec)
    }

    /// Physical bellows–pipe–tank parameters of the selected line (linear bellows and a tank).
    pub fn physical(&self, file: &str, options: &RigOptions) -> Result<BellowsTank, BuildError> {
        let ctx = Ctx { file };
        let line = self.selected_line(file, options)?;
        let lc = format!("line `{}`", line.name);
        let b = &self.bellows;
        let tank = match (&self.tank, line.tank) {
            (Some(t), true) => line.tank_volume_m3.unwrap_or(t.volume_m3),
            _ => {
                return Err(
                    ctx.topology(&lc, "the mechanical models need a tank connected by a line")
                );
            }
        };
        let length = ctx.required(&lc, "length_m", line.length_m, "for a line to the tank")?;
        let diameter = ctx.positive(
            &lc,
            "diameter_m",
            ctx.required(&lc, "diameter_m", line.diameter_m, "for a line")?,
        )?;
        let pipe = PipeSpec {
            name: lc.clone(),
            from: BELLOWS.into(),
            to: TANK.into(),
            model: PipeModel::IncompressibleDifferential,
            length_m: Some(length),
            diameter_m: Some(diameter),
            friction_factor: line.friction_factor,
            roughness_m: line.roughness_m,
            distributed_loss: line.distributed_loss,
            singular_losses: vec![
                SingularLossSpec {
                    name: "elbow".into(),
                    count: line.elbows,
                    zeta: self.loss_coefficients.elbow,
                },
                SingularLossSpec {
                    name: "coupling".into(),
                    count: line.couplings,
                    zeta: self.loss_coefficients.coupling,
                },
                SingularLossSpec {
                    name: "orifice".into(),
                    count: line.orifices,
                    zeta: self.loss_coefficients.orifice,
                },
            ],
            exit_loss: line.exit_loss,
            total_loss_coefficient: line.total_loss_coefficient,
            density: None,
            delay_per_kg: None,
            cells: None,
            numerical_dissipation: None,
            entry_temperature: None,
            dp_small_pa: None,
        };
        let budget = loss_budget(&ctx, &pipe, length, diameter)?;
        let need = |field: &str, v: Option<f64>| {
            ctx.required(
                "bellows",
                field,
                v,
                "(linear bellows) for the mechanical models",
            )
        };
        let p0 = match (
            options.initial_pressure_pa,
            self.initial.pressure_pa,
            self.initial.gauge_pressure_pa,
        ) {
            (Some(p), _, _) | (None, Some(p), _) => p,
            (None, None, Some(g)) => g + self.ambient.pressure_pa,
            (None, None, None) => {
                return Err(ctx.missing("initial", "pressure_pa", "for the mechanical models"));
            }
        };
        Ok(BellowsTank {
            gas: Gas {
                gamma: self.gas.gamma,
                gas_constant_j_per_kg_k: self.gas.gas_constant_j_per_kg_k,
            },
            ambient_pressure_pa: self.ambient.pressure_pa,
            initial_pressure_pa: p0,
            initial_temperature_k: self
                .initial
                .temperature_k
                .unwrap_or(self.ambient.temperature_k),
            bellows_volume_m3: ctx.positive(
                "bellows",
                "volume_m3",
                line.bellows_volume_m3
                    .map_or_else(|| need("volume_m3", b.volume_m3), Ok)?,
            )?,
            volume_gradient_m2: need("volume_gradient_m2", b.volume_gradient_m2)?,
            effective_area_m2: need("effective_area_m2", b.effective_area_m2)?,
            effective_area_gradient_m: b.effective_area_gradient_m.unwrap_or(0.0),
            tank_volume_m3: ctx.positive("tank", "volume_m3", tank)?,
            pipe_length_m: length,
            pipe_area_m2: std::f64::consts::PI * diameter * diameter / 4.0,
            loss_coefficient: budget.total(),
        })
    }

    /// Compiles the rig for `model` with `options`.
    pub fn compile(
        &self,
        file: &str,
        model: RigModel,
        options: &RigOptions,
    ) -> Result<CompiledRig, BuildError> {
        let ctx = Ctx { file };
        let line = self.selected_line(file, options)?.name.clone();
        let physical = self.physical(file, options).ok();
        let kind = match model {
            RigModel::EquivalentMechanical => {
                let p = self.physical(file, options)?;
                let mut m = EquivalentMechanical::from_physical(&p);
                let o = &self.equivalent_mechanical;
                let c = "equivalent_mechanical";
                if let Some(v) = o.parallel_stiffness_n_per_m {
                    m.parallel_stiffness_n_per_m =
                        ctx.positive(c, "parallel_stiffness_n_per_m", v)?;
                }
                if let Some(v) = o.serial_stiffness_n_per_m {
                    m.serial_stiffness_n_per_m = ctx.positive(c, "serial_stiffness_n_per_m", v)?;
                }
                if let Some(v) = o.serial_mass_kg {
                    m.serial_mass_kg = ctx.positive(c, "serial_mass_kg", v)?;
                }
                if let Some(v) = o.damping_coefficient {
                    m.damping_coefficient = ctx.non_negative(c, "damping_coefficient", v)?;
                }
                if let Some(v) = o.damping_exponent {
                    m.damping_exponent = ctx.check(
                        c,
                        "damping_exponent",
                        v,
                        (1.0..=2.0).contains(&v),
                        "1 <= β <= 2",
                    )?;
                }
                RigKind::EquivalentMechanical(m)
            }
            RigModel::OscillatingMass => {
                let p = self.physical(file, options)?;
                // Adiabatic (k = γ) as in §2.3.2; heat transfer applies to the circuit models only.
                let k = p.gas.gamma;
                RigKind::OscillatingMass(OscillatingMass {
                    physical: p,
                    polytropic_exponent: k,
                })
            }
            _ => {
                let spec = self.circuit_spec(file, model, options)?;
                let circuit = Circuit::compile(&spec, file)?;
                return Ok(CompiledRig {
                    model,
                    line,
                    kind: RigKind::Circuit(Box::new(circuit)),
                    physical,
                    circuit_spec: Some(spec),
                });
            }
        };
        Ok(CompiledRig {
            model,
            line,
            kind,
            physical,
            circuit_spec: None,
        })
    }
}
