//! Edits of a vehicle's pneumatic circuit made for one run: valves removed (thesis Figs.
//! 4.16–4.18), leaks added (§4.3.5) and circuit options overridden.

use crate::{VehicleError, VehicleSpec};

/// Changes to the vehicle's pneumatic circuit for one run: valves removed (thesis Figs.
/// 4.16–4.18 compare all valves, no valve and no safety valve) and leaks to the atmosphere
/// added (§4.3.5).
#[derive(Clone, Debug, PartialEq)]
pub struct CircuitEdits {
    /// Keep the levelling valves.
    pub levelling_valves: bool,
    /// Keep the safety valves.
    pub safety_valves: bool,
    /// Keep the differential-pressure valves.
    pub differential_valves: bool,
    /// Leaks to add: ISO 6358 orifices (Eq. 2.36) from a chamber to the atmosphere.
    pub leaks: Vec<LeakEdit>,
}

/// A leak added to a chamber.
#[derive(Clone, Debug, PartialEq)]
pub struct LeakEdit {
    /// Leaking chamber (circuit name, e.g. `front_right`).
    pub chamber: String,
    /// ISO 6358 sonic conductance C, m³/(s·Pa); 0 adds nothing.
    pub conductance_m3_per_s_pa: f64,
}

impl Default for CircuitEdits {
    fn default() -> Self {
        Self {
            levelling_valves: true,
            safety_valves: true,
            differential_valves: true,
            leaks: Vec::new(),
        }
    }
}

impl CircuitEdits {
    /// Every valve removed (thesis Fig. 4.16–4.17, "without any valves").
    pub fn no_valves() -> Self {
        Self {
            levelling_valves: false,
            safety_valves: false,
            differential_valves: false,
            leaks: Vec::new(),
        }
    }

    /// Whether the circuit is left as it is.
    pub fn is_identity(&self) -> bool {
        self.levelling_valves
            && self.safety_valves
            && self.differential_valves
            && self.leaks.iter().all(|l| l.conductance_m3_per_s_pa == 0.0)
    }

    /// The vehicle `spec` with its circuit edited (the circuit becomes an inline table).
    pub fn apply(&self, spec: &VehicleSpec) -> Result<VehicleSpec, VehicleError> {
        if self.is_identity() {
            return Ok(spec.clone());
        }
        let file = spec.file.as_str();
        let mut table = spec.circuit_table()?;
        for (keep, key) in [
            (self.levelling_valves, "levelling_valve"),
            (self.safety_valves, "safety_valve"),
            (self.differential_valves, "differential_valve"),
        ] {
            if !keep {
                table.remove(key);
            }
        }
        for l in &self.leaks {
            let c = l.conductance_m3_per_s_pa;
            if !(c.is_finite() && c >= 0.0) {
                return Err(VehicleError::invalid(
                    file,
                    "leak sonic conductance",
                    format!("{c} m³/(s·Pa) must be finite and ≥ 0"),
                ));
            }
            if c == 0.0 {
                continue;
            }
            let mut leak = toml::Table::new();
            leak.insert("name".into(), format!("leak_{}", l.chamber).into());
            leak.insert("chamber".into(), l.chamber.clone().into());
            leak.insert("conductance_m3_per_s_pa".into(), c.into());
            let list = table
                .entry("leak")
                .or_insert_with(|| toml::Value::Array(Vec::new()));
            match list {
                toml::Value::Array(a) => a.push(toml::Value::Table(leak)),
                _ => {
                    return Err(VehicleError::invalid(
                        file,
                        "pneumatic circuit, field leak",
                        "must be an array of tables",
                    ));
                }
            }
        }
        Ok(spec.with_inline_circuit(table))
    }
}

/// The vehicle `spec` with `options.<key> = value` set in its circuit (the circuit becomes
/// an inline table).
pub fn with_circuit_option(
    spec: &VehicleSpec,
    key: &str,
    value: toml::Value,
) -> Result<VehicleSpec, VehicleError> {
    let file = spec.file.as_str();
    let mut table = spec.circuit_table()?;
    match table
        .entry("options")
        .or_insert_with(|| toml::Value::Table(toml::Table::new()))
    {
        toml::Value::Table(o) => {
            o.insert(key.into(), value);
        }
        _ => {
            return Err(VehicleError::invalid(
                file,
                "pneumatic circuit, field options",
                "must be a table",
            ));
        }
    }
    Ok(spec.with_inline_circuit(table))
}
