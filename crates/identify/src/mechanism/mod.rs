//! The library of candidate mechanisms (docs/identification.md#mechanisms): each a named
//! extension of the baseline rig model with parameters, bounds, a null value at which it
//! reduces to the baseline, an explanation sentence, the data it touches, the test that
//! separates it from its confusable neighbours, and whether it changes the gas dynamics.

use crate::dataset::{Assembly, Manifest, TestKind, TestSpec};
use crate::model::RigParameters;
use serde::Serialize;

/// One parameter of a mechanism.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParamSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub lower: f64,
    pub upper: f64,
    /// Value at which the mechanism vanishes (or, for a shape parameter, `NaN`: it has no
    /// null of its own and only matters when the magnitude parameter is away from null).
    pub null: f64,
    /// Starting value of a refit.
    pub start: f64,
}

/// A named extension of the baseline model.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mechanism {
    pub name: &'static str,
    pub explanation: &'static str,
    pub params: Vec<ParamSpec>,
    /// The measurement that separates it from the mechanisms it is confused with.
    pub discriminating_test: &'static str,
    pub confusable_with: Vec<&'static str>,
    /// Whether it changes the simulated gas states (else only the force post-processing).
    pub gas_side: bool,
    /// Extra states it adds to the model (cost; ties prefer cheaper mechanisms).
    pub extra_states: usize,
}

impl Mechanism {
    /// Writes the mechanism's parameter values into the rig parameters.
    pub fn apply(&self, values: &[f64], p: &mut RigParameters) {
        match self.name {
            "wall_thermal_inertia" => {
                p.wall_bellows.capacity_j_per_k = values[0];
                p.wall_tank.capacity_j_per_k = values[1];
                p.wall_split = values[2];
            }
            "pipe_wave" => p.pipe_distributed_fraction = values[0],
            "leakage" => p.leak_conductance = values[0] * 1e-12,
            "rubber_friction" => {
                p.friction_force_n = values[0];
                p.friction_x2_m = values[1];
            }
            "rubber_viscoelastic" => {
                p.ve_stiffness_n_per_m = values[0];
                p.ve_exponent = values[1];
            }
            "sensor_delay" => p.force_delay_s = values[0],
            "eff_area_nonlinearity" => p.d2ae_dz2 = values[0],
            "emergency_spring_contact" => {
                p.contact_stiffness_n_per_m = values[0];
                p.contact_gap_m = values[1];
            }
            other => unreachable!("unknown mechanism {other}"),
        }
    }

    /// Whether the mechanism can change the prediction of a test.
    pub fn touches(&self, t: &TestSpec) -> bool {
        match self.name {
            // waves matter in the dynamic tests only; slow tests keep the lumped line
            "pipe_wave" => t.assembly == Assembly::BellowsTank && t.kind == TestKind::Sine,
            "wall_thermal_inertia" | "leakage" => t.kind != TestKind::Deflate,
            "rubber_friction" | "rubber_viscoelastic" | "sensor_delay" => {
                t.kind != TestKind::Deflate
            }
            _ => true,
        }
    }

    /// Whether the dataset can inform the mechanism at all (e.g. no line long enough for
    /// waves, no tank for a tank wall).
    pub fn applicable(&self, m: &Manifest) -> bool {
        match self.name {
            "pipe_wave" => m
                .tests
                .iter()
                .any(|t| t.kind == TestKind::Sine && t.line.is_some()),
            _ => true,
        }
    }
}

/// The library, in a fixed order.
pub fn library(m: &Manifest) -> Vec<Mechanism> {
    let gap = m.bellows.emergency_spring_gap_m.unwrap_or(0.02);
    let stroke = m.bellows.stroke_m;
    vec![
        Mechanism {
            name: "wall_thermal_inertia",
            explanation: "The chamber walls store heat: the gas exchanges heat with a wall of finite heat capacity that in turn exchanges with the ambient (thesis Eq. 2.14), so the pressure relaxes after a step with two time constants instead of the single one of Newton's law.",
            params: vec![
                ParamSpec {
                    name: "wall_capacity_bellows_j_per_k",
                    unit: "J/K",
                    lower: 0.0,
                    upper: 5000.0,
                    null: 0.0,
                    start: 100.0,
                },
                ParamSpec {
                    name: "wall_capacity_tank_j_per_k",
                    unit: "J/K",
                    lower: 0.0,
                    upper: 5000.0,
                    null: 0.0,
                    start: 150.0,
                },
                ParamSpec {
                    name: "wall_gas_side_resistance_share",
                    unit: "-",
                    lower: 0.05,
                    upper: 0.95,
                    null: f64::NAN,
                    start: 0.5,
                },
            ],
            discriminating_test: "steps of both signs held for at least five slow time constants, with the mass balance checked (a leak never returns to the initial pressure)",
            confusable_with: vec!["leakage"],
            gas_side: true,
            extra_states: 2,
        },
        Mechanism {
            name: "pipe_wave",
            explanation: "The air in the line is compressible along its length: pressure waves travel in the pipe (1-D discretised pipe, thesis §2.5.3) and give a second resonance near c/2L that a lumped inertance cannot produce.",
            params: vec![ParamSpec {
                name: "distributed_compliance_fraction",
                unit: "-",
                // kept away from 0, where the cells' wave speed c/√φ would force tiny steps
                lower: 0.2,
                upper: 1.3,
                null: 0.0,
                start: 0.8,
            }],
            discriminating_test: "sine dwells with two line lengths: the extra resonance moves as 1/L",
            confusable_with: vec!["fixture resonance (not in the library)"],
            gas_side: true,
            extra_states: 60,
        },
        Mechanism {
            name: "leakage",
            explanation: "Air leaks out of the bellows through the diaphragm seat or fittings (ṁ = −G (p_b − p_a)), so the pressure keeps decaying below thermal equilibrium and the mass is not conserved.",
            params: vec![ParamSpec {
                name: "leak_conductance_1e_12_kg_per_s_pa",
                unit: "1e-12 kg/(s·Pa)",
                lower: 0.0,
                upper: 500.0,
                null: 0.0,
                start: 2.0,
            }],
            discriminating_test: "a long hold after a step and the mass balance: the pressure does not return to its initial value",
            confusable_with: vec!["wall_thermal_inertia"],
            gas_side: true,
            extra_states: 0,
        },
        Mechanism {
            name: "rubber_friction",
            explanation: "The rubber diaphragm has dry friction (Berg's smooth friction element): a rate-independent hysteresis whose loss angle is flat in frequency and falls with amplitude, with an up/down-stroke force gap in slow tests.",
            params: vec![
                ParamSpec {
                    name: "friction_force_n",
                    unit: "N",
                    lower: 0.0,
                    upper: 3000.0,
                    null: 0.0,
                    start: 100.0,
                },
                ParamSpec {
                    name: "friction_x2_m",
                    unit: "m",
                    lower: 2e-5,
                    upper: 0.01,
                    null: f64::NAN,
                    start: 5e-4,
                },
            ],
            discriminating_test: "sine dwells at two amplitudes (friction loss ∝ 1/X) and a quasi-static loop",
            confusable_with: vec!["rubber_viscoelastic", "sensor_delay"],
            gas_side: false,
            extra_states: 0,
        },
        Mechanism {
            name: "rubber_viscoelastic",
            explanation: "The rubber diaphragm is viscoelastic (a set of Maxwell branches with a power-law relaxation spectrum): a loss stiffness nearly flat in frequency and independent of amplitude, absent in slow tests.",
            params: vec![
                ParamSpec {
                    name: "loss_stiffness_n_per_m",
                    unit: "N/m",
                    lower: 0.0,
                    upper: 3e5,
                    null: 0.0,
                    start: 1e4,
                },
                ParamSpec {
                    name: "spectrum_exponent",
                    unit: "-",
                    lower: -0.6,
                    upper: 0.6,
                    null: f64::NAN,
                    start: 0.0,
                },
            ],
            discriminating_test: "sine dwells at two amplitudes (viscoelastic loss does not change with amplitude) and a quasi-static loop (no gap)",
            confusable_with: vec!["rubber_friction"],
            gas_side: false,
            extra_states: 10,
        },
        Mechanism {
            name: "sensor_delay",
            explanation: "The force channel lags the displacement channel by a constant delay (acquisition skew or filter), which adds a phase of 360°·f·τ: linear in frequency and identical in every configuration.",
            params: vec![ParamSpec {
                name: "force_delay_s",
                unit: "s",
                lower: -0.005,
                upper: 0.005,
                null: 0.0,
                start: 2e-4,
            }],
            discriminating_test: "phase against frequency over a wide band, or a rigid-specimen calibration run",
            confusable_with: vec!["rubber_friction", "rubber_viscoelastic"],
            gas_side: false,
            extra_states: 0,
        },
        Mechanism {
            name: "eff_area_nonlinearity",
            explanation: "The effective area varies non-linearly with height (A_e = A_e0 + A_e'z + ½A_e''z²): the quasi-static force–height curve bends and the force gets a second harmonic beyond the gas law.",
            params: vec![ParamSpec {
                name: "d2ae_dz2",
                unit: "m⁰ (m²/m²)",
                lower: -60.0,
                upper: 60.0,
                null: 0.0,
                start: 5.0,
            }],
            discriminating_test: "quasi-static isobaric force–height curves at two pressures (EN 13597 axial isobar characteristic)",
            confusable_with: vec!["emergency_spring_contact"],
            gas_side: false,
            extra_states: 0,
        },
        Mechanism {
            name: "emergency_spring_contact",
            explanation: "The emergency spring or bump stop touches the upper plate beyond a crushing gap, adding a stiff one-sided force: a kink in the quasi-static curve and strong harmonics only at large crushing.",
            params: vec![
                ParamSpec {
                    name: "contact_stiffness_n_per_m",
                    unit: "N/m",
                    lower: 0.0,
                    upper: 5e6,
                    null: 0.0,
                    start: 2e5,
                },
                ParamSpec {
                    name: "contact_gap_m",
                    unit: "m",
                    lower: 0.3 * gap.min(stroke),
                    upper: 1.5 * gap,
                    null: f64::NAN,
                    start: 0.9 * gap.min(stroke),
                },
            ],
            discriminating_test: "an amplitude ramp or a quasi-static test reaching the full crushing stroke",
            confusable_with: vec!["eff_area_nonlinearity"],
            gas_side: false,
            extra_states: 0,
        },
    ]
}

/// The names every library must hold (issue list).
pub const REQUIRED_NAMES: [&str; 8] = [
    "wall_thermal_inertia",
    "pipe_wave",
    "rubber_friction",
    "rubber_viscoelastic",
    "leakage",
    "sensor_delay",
    "eff_area_nonlinearity",
    "emergency_spring_contact",
];
