//! Information criteria and the multiplicity correction used in candidate acceptance
//! (docs/identification.md#criteria).

/// BIC for a Gaussian likelihood with known (estimated beforehand) weights:
/// BIC = J + k ln N, where J = Σ r² is −2 ln L up to a constant.
pub fn bic(objective: f64, n_params: usize, n_residuals: usize) -> f64 {
    objective + n_params as f64 * (n_residuals as f64).ln()
}

/// Holm's step-down adjustment of p-values (family-wise error control): returns adjusted
/// p-values in the input order.
pub fn holm_adjust(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut idx: Vec<usize> = (0..m).collect();
    idx.sort_by(|&a, &b| p[a].partial_cmp(&p[b]).unwrap());
    let mut adj = vec![0.0; m];
    let mut running: f64 = 0.0;
    for (rank, &i) in idx.iter().enumerate() {
        let v = ((m - rank) as f64 * p[i]).min(1.0);
        running = running.max(v);
        adj[i] = running;
    }
    adj
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn holm_matches_hand_computation() {
        // p = (0.01, 0.04, 0.03): sorted 0.01·3 = 0.03, 0.03·2 = 0.06, 0.04·1 → max(0.06, 0.04)
        let a = holm_adjust(&[0.01, 0.04, 0.03]);
        assert!((a[0] - 0.03).abs() < 1e-12);
        assert!((a[2] - 0.06).abs() < 1e-12);
        assert!((a[1] - 0.06).abs() < 1e-12);
    }
}
