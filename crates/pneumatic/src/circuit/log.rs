//! Named log channels of a circuit: pressures, temperatures, masses, wall temperatures, bellows
//! forces and volumes, element flows, valve modes, pipe-cell pressures and air accounting.

use pneumetro_dae::EvalError;

use super::eval::CircuitWorkspace;
use super::model::*;

pub(crate) fn channels(c: &mut Circuit) {
    let mut ch = Vec::new();
    let mut src = Vec::new();
    let mut add = |name: String, unit: &'static str, s: LogSource| {
        ch.push(LogChannel { name, unit });
        src.push(s);
    };
    for (i, cm) in c.chambers.iter().enumerate() {
        add(
            format!("{}.pressure_pa", cm.name),
            "Pa",
            LogSource::Pressure(i),
        );
        add(
            format!("{}.temperature_k", cm.name),
            "K",
            LogSource::Temperature(i),
        );
        add(format!("{}.mass_kg", cm.name), "kg", LogSource::Mass(i));
        if cm.wall.is_some() {
            add(
                format!("{}.wall_temperature_k", cm.name),
                "K",
                LogSource::WallTemperature(i),
            );
        }
    }
    for (b, port) in c.bellows.iter().enumerate() {
        add(
            format!("{}.force_n", port.name),
            "N",
            LogSource::BellowsForce(b),
        );
        add(
            format!("{}.volume_m3", port.name),
            "m^3",
            LogSource::BellowsVolume(b),
        );
    }
    for (i, e) in c.elements.iter().enumerate() {
        if let Law::Discretised { pipe, .. } = &e.law {
            add(
                format!("{}.mass_flow_a_kg_per_s", e.name),
                "kg/s",
                LogSource::FlowA(i),
            );
            add(
                format!("{}.mass_flow_b_kg_per_s", e.name),
                "kg/s",
                LogSource::FlowB(i),
            );
            for k in 0..pipe.cells {
                add(
                    format!("{}.cell{k}.pressure_pa", e.name),
                    "Pa",
                    LogSource::CellPressure {
                        element: i,
                        cell: k,
                    },
                );
            }
        } else {
            add(
                format!("{}.mass_flow_kg_per_s", e.name),
                "kg/s",
                LogSource::FlowA(i),
            );
        }
        if let Some(z) = e.zone {
            add(format!("{}.open", e.name), "1", LogSource::Open(z));
        }
        if let Some(acc) = &e.account {
            let what = match acc.role {
                BoundaryRole::Source => "supplied_kg",
                BoundaryRole::Atmosphere => "exhausted_kg",
            };
            add(
                format!("{}.{what}", e.name),
                "kg",
                LogSource::Unknown(acc.unknown),
            );
        }
    }
    for cm in c.chambers.iter() {
        if let Some(w) = cm.work {
            add(format!("{}.work_j", cm.name), "J", LogSource::Unknown(w));
        }
        if let Some(h) = cm.heat_lost {
            add(
                format!("{}.heat_lost_j", cm.name),
                "J",
                LogSource::Unknown(h),
            );
        }
    }
    add("air.stored_kg".into(), "kg", LogSource::StoredMass);
    add("air.supplied_kg".into(), "kg", LogSource::Supplied);
    add("air.exhausted_kg".into(), "kg", LogSource::Exhausted);
    if let Some(h) = &c.hydraulic {
        for (i, (name, unit)) in h.log_channels().enumerate() {
            add(name.to_string(), unit, LogSource::Hydraulic(i));
        }
    }
    c.log_channels = ch;
    c.log_sources = src;
}

impl Circuit {
    /// The log channels, in the order of [`Circuit::log_values`].
    pub fn log_channels(&self) -> &[LogChannel] {
        &self.log_channels
    }

    /// Index of the log channel called `name`.
    pub fn log_channel_index(&self, name: &str) -> Option<usize> {
        self.log_channels.iter().position(|c| c.name == name)
    }

    /// Values of every log channel at (t, y, inputs); re-evaluates the right-hand side to refresh
    /// the flows (no allocation).
    pub fn log_values(
        &self,
        t: f64,
        y: &[f64],
        inputs: &[f64],
        ws: &mut CircuitWorkspace,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        let mut f = std::mem::take(&mut ws.f);
        let res = self.rhs(t, y, inputs, ws, &mut f);
        ws.f = f;
        res?;
        for (o, s) in out.iter_mut().zip(&self.log_sources) {
            *o = match *s {
                LogSource::Pressure(i) => ws.p[self.chambers[i].node],
                LogSource::Temperature(i) => ws.t[self.chambers[i].node],
                LogSource::Mass(i) => y[self.chambers[i].mass],
                LogSource::WallTemperature(i) => {
                    self.chambers[i].wall.map(|w| y[w]).unwrap_or(f64::NAN)
                }
                LogSource::BellowsForce(b) => self.bellows_force(b, y, inputs).force_n,
                LogSource::BellowsVolume(b) => {
                    let port = &self.bellows[b];
                    match (port.hydraulic, &self.hydraulic) {
                        (Some(k), Some(h)) => h.port_volume(k, inputs),
                        _ => {
                            self.chambers[port.chamber]
                                .geometry
                                .volume(inputs[port.z_input])
                                .0
                        }
                    }
                }
                LogSource::FlowA(i) => ws.flow_a[i],
                LogSource::FlowB(i) => ws.flow_b[i],
                LogSource::CellPressure { element, cell } => match &self.elements[element].law {
                    Law::Discretised { scratch, .. } => ws.pipes[*scratch].cell_pressure(cell),
                    _ => f64::NAN,
                },
                LogSource::Open(z) => {
                    if ws.open[z] {
                        1.0
                    } else {
                        0.0
                    }
                }
                LogSource::Unknown(i) => y[i],
                LogSource::StoredMass => self.stored_mass_kg(y),
                LogSource::Supplied => self.air_supplied_kg(y),
                LogSource::Exhausted => self.air_exhausted_kg(y),
                LogSource::Hydraulic(i) => self
                    .hydraulic
                    .as_ref()
                    .map(|h| h.log_value(i, y, inputs))
                    .unwrap_or(f64::NAN),
            };
        }
        Ok(())
    }
}
