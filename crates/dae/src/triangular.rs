//! The triangular solves of a simplicial sparse LU, P_r A P_c = L U, on compact copies of
//! faer's factors. Each Newton iteration solves once with the same factors (comfort run:
//! 52 000 solves for 145 factorisations of a 128 × 128 matrix), so the factors are copied
//! once per factorisation into flat arrays without the diagonal entries, with the reciprocals
//! of U's diagonal, and the solve is two plain column sweeps. Same operations in the same order
//! as faer's `SimplicialLu::solve_in_place_with_conj` (row permutation, unit-lower sweep,
//! upper sweep multiplying by the reciprocal pivot, inverse column permutation), so the
//! solution is the same to the bit (test `compact_solves_match_faer_to_the_bit`).

use faer::sparse::SparseColMatRef;

/// L (strictly lower part, unit diagonal) and U (strictly upper part and reciprocal
/// diagonal), column by column, with the permutations of the factorisation.
#[derive(Default)]
pub(crate) struct TriangularFactors {
    l_col_ptr: Vec<usize>,
    /// Row indices (< n, checked in `copy_from`), as u32 to keep the factors in cache.
    l_row: Vec<u32>,
    l_val: Vec<f64>,
    u_col_ptr: Vec<usize>,
    u_row: Vec<u32>,
    u_val: Vec<f64>,
    u_diag_inv: Vec<f64>,
    /// (P_r b)_i = b[row_perm[i]]
    row_perm: Vec<usize>,
    /// x_i = z[col_perm_inv[i]] for the solution z of L U z = P_r b
    col_perm_inv: Vec<usize>,
    work: Vec<f64>,
}

impl TriangularFactors {
    /// Copies the factors: `l` has its unit diagonal first in each column, `u` its diagonal
    /// last (faer's simplicial layout). Reuses the storage of the previous copy.
    pub(crate) fn copy_from(
        &mut self,
        l: SparseColMatRef<'_, usize, f64>,
        u: SparseColMatRef<'_, usize, f64>,
        row_perm: &[usize],
        col_perm_inv: &[usize],
    ) {
        let n = row_perm.len();
        self.l_col_ptr.clear();
        self.l_row.clear();
        self.l_val.clear();
        self.u_col_ptr.clear();
        self.u_row.clear();
        self.u_val.clear();
        self.u_diag_inv.clear();
        self.l_col_ptr.push(0);
        self.u_col_ptr.push(0);
        for j in 0..n {
            // L: skip the stored unit diagonal (first entry)
            let rows = l.row_idx_of_col_raw(j);
            let vals = l.val_of_col(j);
            self.l_row.extend(rows[1..].iter().map(|&i| i as u32));
            self.l_val.extend_from_slice(&vals[1..]);
            self.l_col_ptr.push(self.l_row.len());
            // U: the diagonal is the last entry
            let rows = u.row_idx_of_col_raw(j);
            let vals = u.val_of_col(j);
            let last = rows.len() - 1;
            self.u_row.extend(rows[..last].iter().map(|&i| i as u32));
            self.u_val.extend_from_slice(&vals[..last]);
            self.u_diag_inv.push(vals[last].recip());
            self.u_col_ptr.push(self.u_row.len());
        }
        self.row_perm.clear();
        self.row_perm.extend_from_slice(row_perm);
        self.col_perm_inv.clear();
        self.col_perm_inv.extend_from_slice(col_perm_inv);
        self.work.resize(n, 0.0);
        // the invariant the unchecked accesses of `solve_in_place` rely on
        assert!(
            u32::try_from(n).is_ok()
                && self
                    .l_row
                    .iter()
                    .chain(&self.u_row)
                    .all(|&i| (i as usize) < n)
                && self
                    .row_perm
                    .iter()
                    .chain(&self.col_perm_inv)
                    .all(|&i| i < n),
            "LU factors with an index outside 0..{n}"
        );
    }

    /// Solves A x = b in place (`b` holds b on entry and x on return).
    pub(crate) fn solve_in_place(&mut self, b: &mut [f64]) {
        let n = self.row_perm.len();
        let z = &mut self.work[..n];
        for (zi, &p) in z.iter_mut().zip(&self.row_perm) {
            *zi = b[p];
        }
        // L z = P_r b, column sweep
        for j in 0..n {
            let zj = z[j];
            let (start, end) = (self.l_col_ptr[j], self.l_col_ptr[j + 1]);
            for (&i, &lij) in self.l_row[start..end].iter().zip(&self.l_val[start..end]) {
                // SAFETY: every row index is < n = z.len() (checked in `copy_from`)
                unsafe { *z.get_unchecked_mut(i as usize) -= lij * zj };
            }
        }
        // U z = z, column sweep from the last column
        for j in (0..n).rev() {
            let zj = z[j] * self.u_diag_inv[j];
            z[j] = zj;
            let (start, end) = (self.u_col_ptr[j], self.u_col_ptr[j + 1]);
            for (&i, &uij) in self.u_row[start..end].iter().zip(&self.u_val[start..end]) {
                // SAFETY: as above
                unsafe { *z.get_unchecked_mut(i as usize) -= uij * zj };
            }
        }
        for (bi, &p) in b.iter_mut().zip(&self.col_perm_inv) {
            *bi = z[p];
        }
    }
}
