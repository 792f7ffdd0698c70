//! Every decision threshold of the workflow in one reviewed place
//! (docs/identification.md#criteria), fixed before the evaluation seeds were run.

/// Goodness of fit fails when the bootstrap p-value of J(θ̂) is below this (workflow step 3:
/// "J ≤ the 99th percentile → no significant discrepancy").
pub const GOF_ALPHA: f64 = 0.01;
/// Bootstrap replicates of the goodness-of-fit null.
pub const GOF_REPLICATES: usize = 200;
/// Bootstrap replicates of each likelihood-ratio null.
pub const LR_REPLICATES: usize = 200;
/// Family-wise level of the candidate LR tests (Holm over the candidates of a round).
pub const FAMILY_ALPHA: f64 = 0.05;
/// Minimum BIC improvement of an accepted candidate (Kass–Raftery "very strong").
pub const DELTA_BIC_MIN: f64 = 10.0;
/// Maximum held-out error ratio J_heldout(extended)/J_heldout(baseline) of an accepted
/// candidate (workflow step 5, docs/identification.md#workflow).
pub const HELDOUT_RATIO_MAX: f64 = 0.8;
/// Two accepted candidates whose BIC differ by less than this are tied (→ `ambiguous`).
pub const TIE_DELTA_BIC: f64 = 10.0;
/// Two accepted candidates also tie when their BIC gap is below this many noise standard
/// deviations of the objective difference, 2·|r_a − r_b| (Vuong's non-nested test, 95 %).
pub const TIE_Z: f64 = 1.96;
/// Relative Levenberg damping of the held-out refit step.
pub const HELDOUT_DAMPING: f64 = 0.01;
/// Forward-selection rounds.
pub const MAX_ROUNDS: usize = 3;
/// Candidates refitted per round, best signature scores first.
pub const MAX_REFITS_PER_ROUND: usize = 4;
/// Linearised objective decrease (score statistic) for a candidate to be plausible.
pub const SCORE_MIN: f64 = 25.0;
/// A candidate is refitted only when its score is at least this fraction of the round's best
/// (the others cannot win the round; they are scored again in the next one).
pub const SCORE_RELATIVE_MIN: f64 = 0.1;
/// Fraction of the transformed bound range within which an estimate counts as at a bound.
pub const AT_BOUND_FRACTION: f64 = 0.01;
