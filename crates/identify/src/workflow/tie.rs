//! Ties between the two best passing candidates of a round (→ `ambiguous`), and the test
//! that would separate them.

use super::candidate::RefittedCandidate;
use super::thresholds::{TIE_DELTA_BIC, TIE_Z};
use crate::mechanism::Mechanism;

/// Two passing candidates the data cannot tell apart.
pub struct Tie {
    /// The better of the two by BIC.
    pub first: String,
    pub second: String,
    /// The measurement that would separate them.
    pub separating_test: String,
    /// ΔBIC(first) − ΔBIC(second), dimensionless.
    pub bic_gap: f64,
    /// The gap below which they tie, dimensionless.
    pub limit: f64,
}

/// Whether the best passing candidate `best` and the next `second` tie. Non-nested
/// comparison (Vuong 1989): J_a − J_b has a noise standard deviation of about 2·|r_a − r_b|
/// (the weighted residuals' difference), so a BIC gap below `TIE_Z` times that is not
/// evidence for either; below `TIE_DELTA_BIC` neither. `lib` is the mechanism library.
pub fn tie(best: &RefittedCandidate, second: &RefittedCandidate, lib: &[Mechanism]) -> Option<Tie> {
    let d: f64 = best
        .fit
        .residuals
        .iter()
        .zip(&second.fit.residuals)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt();
    let gap = best.report.delta_bic - second.report.delta_bic;
    let limit = TIE_DELTA_BIC.max(TIE_Z * 2.0 * d);
    (gap < limit).then(|| {
        let (a, b) = (&best.report.mechanism, &second.report.mechanism);
        Tie {
            separating_test: separating_test(lib, a, b),
            first: a.clone(),
            second: b.clone(),
            bic_gap: gap,
            limit,
        }
    })
}

/// The test that would separate two tied mechanisms: the amplitude series when exactly one
/// of them depends on the amplitude (friction: loss ∝ 1/X), else both discriminating tests.
fn separating_test(lib: &[Mechanism], a: &str, b: &str) -> String {
    let amplitude_dependent = |n: &str| n == "rubber_friction" || n == "emergency_spring_contact";
    if amplitude_dependent(a) != amplitude_dependent(b) {
        let (dep, indep) = if amplitude_dependent(a) {
            (a, b)
        } else {
            (b, a)
        };
        return format!(
            "sine dwells at a second amplitude: {dep} changes the loss stiffness with the amplitude, {indep} does not"
        );
    }
    let test = |n: &str| {
        lib.iter()
            .find(|m| m.name == n)
            .map(|m| m.discriminating_test)
            .unwrap_or("")
    };
    format!("{a}: {}; {b}: {}", test(a), test(b))
}
