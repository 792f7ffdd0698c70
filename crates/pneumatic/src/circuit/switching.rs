//! Valve modes (docs/numerics.md#discontinuities): every valve opening with a dead band or a
//! set point is a *zone* with a root function g, open while g > 0. The flow law has a smooth
//! extension across the zone edge (the tabulated characteristic is exactly zero there), the
//! flag held in the workspace decides whether it is evaluated, and the integrator switches the
//! flag at the located root. With `options.switching = "smooth"` no zones exist.

use super::eval::CircuitWorkspace;
use super::model::*;

/// Description of one root function, for diagnostics and logs.
#[derive(Clone, Debug, PartialEq)]
pub struct RootInfo {
    /// Flow element the zone opens (e.g. `LV_FL.supply`).
    pub element: String,
    /// What the root measures.
    pub description: String,
}

impl Circuit {
    /// Number of root functions (one per switching zone).
    pub fn num_roots(&self) -> usize {
        self.zones.len()
    }

    /// What each root function is.
    pub fn root_info(&self) -> Vec<RootInfo> {
        self.zones
            .iter()
            .map(|z| RootInfo {
                element: self.elements[z.element].name.clone(),
                description: match z.kind {
                    RootKind::Lever {
                        input,
                        threshold_m,
                        sign,
                    } => format!(
                        "{} {} {threshold_m} m",
                        self.input_names[input],
                        if sign > 0.0 { ">" } else { "<" }
                    ),
                    RootKind::PressureDifference {
                        plus,
                        minus,
                        threshold_pa,
                    } => format!(
                        "p({}) − p({}) > {threshold_pa} Pa",
                        self.nodes[plus].name, self.nodes[minus].name
                    ),
                },
            })
            .collect()
    }

    /// Root functions g (length [`Circuit::num_roots`]); zone k is open while g[k] > 0.
    /// Pressure roots read the node pressures of the last [`Circuit::rhs`] evaluation at `y`,
    /// which this function refreshes.
    pub fn roots(&self, y: &[f64], inputs: &[f64], ws: &mut CircuitWorkspace, g: &mut [f64]) {
        self.refresh_pressures(y, inputs, ws);
        for (k, z) in self.zones.iter().enumerate() {
            g[k] = root_value(z, inputs, ws);
        }
    }

    /// Sets every zone flag from the sign of its root function (start of a run, after a jump).
    ///
    /// A fresh workspace has no modes yet: its first evaluation ([`Circuit::rhs`],
    /// [`Circuit::residual`]) sets them from the state it is given, so a workspace created by
    /// the integrator picks up the modes of the initial state.
    pub fn update_modes(&self, y: &[f64], inputs: &[f64], ws: &mut CircuitWorkspace) {
        self.refresh_pressures(y, inputs, ws);
        for (k, z) in self.zones.iter().enumerate() {
            ws.open[k] = root_value(z, inputs, ws) > 0.0;
        }
        ws.modes_set = true;
    }

    /// Applies located roots: `fired[k]` = +1 opens zone k, −1 closes it, 0 leaves it. Returns
    /// whether any flag changed (then the integrator must restart).
    pub fn handle_roots(&self, fired: &[i8], ws: &mut CircuitWorkspace) -> bool {
        ws.modes_set = true;
        let mut changed = false;
        for (k, &f) in fired.iter().enumerate().take(self.zones.len()) {
            let new = match f {
                1 => true,
                -1 => false,
                _ => continue,
            };
            if ws.open[k] != new {
                ws.open[k] = new;
                changed = true;
            }
        }
        changed
    }

    fn refresh_pressures(&self, y: &[f64], inputs: &[f64], ws: &mut CircuitWorkspace) {
        for c in &self.chambers {
            let z = c
                .bellows
                .map(|b| inputs[self.bellows[b].z_input])
                .unwrap_or(0.0);
            ws.p[c.node] = (self.gas.gamma - 1.0) * y[c.energy] / c.geometry.volume(z).0;
        }
    }
}

fn root_value(z: &Zone, inputs: &[f64], ws: &CircuitWorkspace) -> f64 {
    match z.kind {
        RootKind::Lever {
            input,
            threshold_m,
            sign,
        } => sign * (inputs[input] - threshold_m),
        RootKind::PressureDifference {
            plus,
            minus,
            threshold_pa,
        } => ws.p[plus] - ws.p[minus] - threshold_pa,
    }
}
