//! A junction of hydraulic lines (thesis §4.5.1: "the flows are calculated by imposing a
//! constraint such that no oil accumulates at the connection node; this approach is more
//! reliable than small virtual volumes that would lead to time-integration problems due to the
//! very low fluid compressibility").
//!
//! The junction pressure p_j is an algebraic unknown of the DAE. The conservation Σ sₖ qₖ = 0
//! (sₖ = +1 for a line whose port b is the junction, −1 for port a) would make p_j an index-2
//! unknown, like a Lagrange multiplier; its time derivative Σ sₖ dqₖ/dt = 0, with each dqₖ/dt
//! from its line equation, involves p_j directly with the coefficient −Σ Aₖ/Lₖ, so the row
//!
//!   g_j = Σₖ sₖ (dqₖ/dt) / Σₖ (Aₖ/Lₖ) = 0   [Pa]
//!
//! is index 1 (∂g_j/∂p_j = −1). Starting from Σ sₖ qₖ = 0, the BDF formula (linear in the
//! q history) keeps the sum at zero up to the Newton tolerance of every step.

/// A compiled junction.
#[derive(Clone, Debug, PartialEq)]
pub struct Junction {
    /// (line index, sₖ) of every line ending at the junction.
    pub lines: Vec<(usize, f64)>,
    /// Σ Aₖ/Lₖ [m].
    pub admittance_sum_m: f64,
}

impl Junction {
    /// Net mass flow into the junction Σ sₖ qₖ [kg/s] for the line flows `flow(k)`.
    pub fn imbalance(&self, flow: impl Fn(usize) -> f64) -> f64 {
        self.lines.iter().map(|&(k, s)| s * flow(k)).sum()
    }
}
