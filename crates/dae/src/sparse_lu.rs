//! Sparse LU of the Newton matrix on faer: the symbolic analysis (COLAMD ordering, elimination
//! structure) is done once per pattern in [`SparseLu::new`]; each refresh is a numeric
//! refactorisation into reused storage and one reused scratch buffer
//! (docs/numerics.md#sparse-lu).
//!
//! Up to [`SIMPLICIAL_MAX_DIM`] unknowns the factorisation is faer's simplicial
//! (left-looking, partial pivoting) LU, whose factors are copied into [`TriangularFactors`]
//! for the solves; larger patterns use faer's own choice (supernodal when the elimination
//! is dense enough) and its solve (docs/performance.md#linear-solves has the measurements on the
//! running car).

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::sparse::linalg::lu::simplicial::{
    SimplicialLu, factorize_simplicial_numeric_lu, factorize_simplicial_numeric_lu_scratch,
};
use faer::sparse::linalg::lu::{
    LuRef, LuSymbolicParams, NumericLu, SymbolicLu, factorize_symbolic_lu,
};
use faer::sparse::linalg::{LuError, SupernodalThreshold};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par};

use crate::triangular::TriangularFactors;
use crate::{Pattern, SolverError};

/// Largest dimension factorised by the simplicial LU with the compact triangular solves.
pub(crate) const SIMPLICIAL_MAX_DIM: usize = 1000;

/// Why a factorisation or a solve failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum LuFailure {
    /// A column has no structural pivot: fatal (the pattern is wrong).
    StructurallySingular(usize),
    /// The factors or the solution contain NaN/inf: the matrix is numerically singular; the
    /// caller treats it like a Newton failure.
    NonFinite,
}

/// LU factors of one fixed sparsity pattern, refactorised in place.
pub(crate) struct SparseLu {
    structure: SymbolicSparseColMat<usize>,
    symbolic: SymbolicLu<usize>,
    numeric: Numeric,
    scratch: MemBuffer,
    factorised: bool,
}

/// The numeric factors.
enum Numeric {
    /// faer's simplicial LU, with its row permutation and the compact copy solved with.
    Simplicial {
        lu: Box<SimplicialLu<usize, f64>>,
        row_perm: Vec<usize>,
        row_perm_inv: Vec<usize>,
        factors: Box<TriangularFactors>,
    },
    /// faer's automatic choice (large patterns).
    Faer(Box<NumericLu<usize, f64>>),
}

const PAR: Par = Par::Seq;

impl SparseLu {
    /// Symbolic analysis of `pattern` (done once).
    pub(crate) fn new(pattern: &Pattern) -> Result<Self, SolverError> {
        let n = pattern.dim();
        let structure = SymbolicSparseColMat::new_checked(
            n,
            n,
            pattern.col_ptr().to_vec(),
            None,
            pattern.row_idx().to_vec(),
        );
        let simplicial = n <= SIMPLICIAL_MAX_DIM;
        let mut params = LuSymbolicParams::default();
        if simplicial {
            params.supernodal_flop_ratio_threshold = SupernodalThreshold::FORCE_SIMPLICIAL;
        }
        let symbolic = factorize_symbolic_lu(structure.as_ref(), params).map_err(|e| {
            SolverError::BadModel(format!("symbolic LU of the pattern failed: {e:?}"))
        })?;
        let (numeric, scratch) = if simplicial {
            let numeric = Numeric::Simplicial {
                lu: Box::new(SimplicialLu::new()),
                row_perm: vec![0; n],
                row_perm_inv: vec![0; n],
                factors: Box::default(),
            };
            let scratch = factorize_simplicial_numeric_lu_scratch::<usize, f64>(n, n);
            (numeric, MemBuffer::new(scratch))
        } else {
            let scratch = StackReq::any_of(&[
                symbolic.factorize_numeric_lu_scratch::<f64>(PAR, Default::default()),
                symbolic.solve_in_place_scratch::<f64>(1, PAR),
            ]);
            (
                Numeric::Faer(Box::new(NumericLu::new())),
                MemBuffer::new(scratch),
            )
        };
        Ok(Self {
            structure,
            symbolic,
            numeric,
            scratch,
            factorised: false,
        })
    }

    /// Numeric factorisation of the matrix with the pattern's structure and these values.
    pub(crate) fn factorise(&mut self, values: &[f64]) -> Result<(), LuFailure> {
        self.factorised = false;
        if values.iter().any(|v| !v.is_finite()) {
            return Err(LuFailure::NonFinite);
        }
        let a = SparseColMatRef::new(self.structure.as_ref(), values);
        let stack = MemStack::new(&mut self.scratch);
        let result = match &mut self.numeric {
            Numeric::Simplicial {
                lu,
                row_perm,
                row_perm_inv,
                factors,
            } => {
                let r = factorize_simplicial_numeric_lu(
                    row_perm,
                    row_perm_inv,
                    lu,
                    a,
                    self.symbolic.col_perm(),
                    stack,
                );
                if r.is_ok() {
                    let (_, col_perm_inv) = self.symbolic.col_perm().arrays();
                    factors.copy_from(
                        lu.l_factor_unsorted(),
                        lu.u_factor_unsorted(),
                        row_perm,
                        col_perm_inv,
                    );
                }
                r
            }
            Numeric::Faer(numeric) => self
                .symbolic
                .factorize_numeric_lu(numeric, a, PAR, stack, Default::default())
                .map(|_| ()),
        };
        match result {
            Ok(()) => {
                self.factorised = true;
                Ok(())
            }
            Err(LuError::SymbolicSingular { index }) => Err(LuFailure::StructurallySingular(index)),
            Err(LuError::Generic(_)) => Err(LuFailure::NonFinite),
        }
    }

    /// Solves A x = b in place (`rhs` holds b on entry, x on return) and checks that x is finite
    /// (a numerically singular matrix factorises without error in faer; the solve gives NaN).
    pub(crate) fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LuFailure> {
        if !self.factorised {
            return Err(LuFailure::NonFinite);
        }
        match &mut self.numeric {
            Numeric::Simplicial { factors, .. } => factors.solve_in_place(rhs),
            Numeric::Faer(numeric) => {
                let lu = LuRef::new_unchecked(&self.symbolic, numeric);
                let n = rhs.len();
                let stack = MemStack::new(&mut self.scratch);
                lu.solve_in_place_with_conj(
                    Conj::No,
                    MatMut::from_column_major_slice_mut(rhs, n, 1),
                    PAR,
                    stack,
                );
            }
        }
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LuFailure::NonFinite)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::PatternBuilder;

    #[test]
    fn solves_a_saddle_point_system_and_flags_singular_ones() {
        // [2 1 1; 1 3 0; 1 0 0] x = [4, 4, 1] → x = [1, 1, 1]
        let mut b = PatternBuilder::new(3);
        b.add_block(0..3, 0..3);
        let p = b.build();
        let mut lu = SparseLu::new(&p).unwrap();
        let vals = [2.0, 1.0, 1.0, 1.0, 3.0, 0.0, 1.0, 0.0, 0.0];
        lu.factorise(&vals).unwrap();
        let mut x = [4.0, 4.0, 1.0];
        lu.solve_in_place(&mut x).unwrap();
        for v in x {
            assert!((v - 1.0).abs() < 1e-14);
        }
        // numerically singular: two equal columns
        let vals = [1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let r = lu
            .factorise(&vals)
            .and_then(|_| lu.solve_in_place(&mut [1.0, 2.0, 3.0]));
        assert_eq!(r, Err(LuFailure::NonFinite));
    }

    /// The compact triangular solves give faer's simplicial solution to the bit, on an
    /// unsymmetric 60 × 60 pattern whose pivoting permutes rows.
    #[test]
    fn compact_solves_match_faer_to_the_bit() {
        let n = 60;
        let mut b = PatternBuilder::new(n);
        for i in 0..n {
            b.add(i, i);
            b.add(i, (i * 7 + 3) % n);
            b.add((i * 11 + 5) % n, i);
            b.add(i, (i + 1) % n);
        }
        let p = b.build();
        // deterministic values with small diagonals, so that partial pivoting swaps rows
        let mut state = 0x2545_f491_u64;
        let values: Vec<f64> = (0..p.nnz())
            .map(|_| {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1);
                ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
            })
            .collect();
        let rhs: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();

        let mut lu = SparseLu::new(&p).unwrap();
        assert!(matches!(lu.numeric, Numeric::Simplicial { .. }));
        lu.factorise(&values).unwrap();
        let mut ours = rhs.clone();
        lu.solve_in_place(&mut ours).unwrap();

        let structure = SymbolicSparseColMat::new_checked(
            n,
            n,
            p.col_ptr().to_vec(),
            None,
            p.row_idx().to_vec(),
        );
        let params = LuSymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        };
        let symbolic = factorize_symbolic_lu(structure.as_ref(), params).unwrap();
        let mut numeric = NumericLu::new();
        let mut mem = MemBuffer::new(StackReq::any_of(&[
            symbolic.factorize_numeric_lu_scratch::<f64>(PAR, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, PAR),
        ]));
        let a = SparseColMatRef::new(structure.as_ref(), &values[..]);
        symbolic
            .factorize_numeric_lu(
                &mut numeric,
                a,
                PAR,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .unwrap();
        let mut theirs = rhs.clone();
        LuRef::new_unchecked(&symbolic, &numeric).solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut theirs, n, 1),
            PAR,
            MemStack::new(&mut mem),
        );
        let row_perm_is_identity = match &lu.numeric {
            Numeric::Simplicial { row_perm, .. } => {
                row_perm.iter().enumerate().all(|(i, &r)| i == r)
            }
            Numeric::Faer(_) => unreachable!(),
        };
        assert!(
            !row_perm_is_identity,
            "the test matrix should make the LU pivot"
        );
        for (i, (x, y)) in ours.iter().zip(&theirs).enumerate() {
            assert_eq!(x.to_bits(), y.to_bits(), "component {i}: {x} vs {y}");
        }
        // and it solves the system: residual of A x − b
        let mut r = rhs.clone();
        for j in 0..n {
            for k in p.col_ptr()[j]..p.col_ptr()[j + 1] {
                r[p.row_idx()[k]] -= values[k] * ours[j];
            }
        }
        assert!(r.iter().all(|v| v.abs() < 1e-10), "residual {r:?}");
    }
}
