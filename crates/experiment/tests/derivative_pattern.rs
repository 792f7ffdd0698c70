//! The vehicle DAE's structure of dF/dy' (`Dae::derivative_pattern`, used to colour the y'
//! pass of the finite-difference Jacobian) holds every y' dependence of the residual: moving
//! one y'_j leaves every row outside column j of that structure bit for bit unchanged. Checked
//! on the standing car (wheel/rail contact, twist rig) of every circuit family: the four-point
//! reference, the long pipe, two-point, pneumatic and hydraulic H2 (algebraic junctions).

use pneumetro_dae::Dae;
use pneumetro_experiment::experiments::dqq::standing_car::{DqqScenario, DqqSetup};
use pneumetro_vehicle::VehicleSpec;
use std::path::PathBuf;

fn vehicles() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles")
}

#[test]
fn every_y_prime_dependence_is_in_the_derivative_structure() {
    for file in [
        "metro_reference.toml",
        "metro_pipe_ch2.toml",
        "metro_pneumatic_h2.toml",
        "metro_hydraulic_h2.toml",
        "metro_two_point.toml",
    ] {
        let spec = VehicleSpec::from_file(&vehicles().join(file)).unwrap();
        let setup = DqqSetup::new(&spec, &DqqScenario::default()).unwrap();
        let dae = setup.dae();
        let n = dae.dim();
        let d = dae
            .derivative_pattern()
            .expect("the vehicle gives its dF/dy' structure");
        let full = dae.pattern();
        // off the equilibrium (moving car, deformed suspension) so that no term vanishes by
        // symmetry: a deterministic spread of the state and derivative
        let eq = setup.equilibrium();
        let wobble = |k: usize| ((k as f64 * 0.618_034).fract() - 0.5) * 1e-4;
        let y: Vec<f64> =
            eq.y.iter()
                .enumerate()
                .map(|(k, v)| v * (1.0 + wobble(k)) + wobble(k + 7) * 1e-2)
                .collect();
        let yp: Vec<f64> = (0..n).map(|k| eq.yp[k] + wobble(k + 3)).collect();
        let mut ws = dae.workspace();
        let mut r0 = vec![0.0; n];
        dae.residual(0.5, &y, &yp, &mut ws, &mut r0).unwrap();
        let mut r = vec![0.0; n];
        let mut structural = 0;
        for j in 0..n {
            let mut ypj = yp.clone();
            ypj[j] += 1e-3 * (1.0 + yp[j].abs());
            dae.residual(0.5, &y, &ypj, &mut ws, &mut r).unwrap();
            let rows = &d.row_idx()[d.col_ptr()[j]..d.col_ptr()[j + 1]];
            let in_full = &full.row_idx()[full.col_ptr()[j]..full.col_ptr()[j + 1]];
            for &i in rows {
                assert!(
                    in_full.contains(&i),
                    "{file}: ({i}, {j}) not in the pattern"
                );
            }
            for i in 0..n {
                if r[i].to_bits() != r0[i].to_bits() {
                    assert!(
                        rows.contains(&i),
                        "{file}: row {i} depends on y'_{j} outside the dF/dy' structure"
                    );
                    structural += 1;
                }
            }
        }
        // the structure is much smaller than the pattern and not empty
        assert!(
            structural > 0 && d.nnz() * 4 < full.nnz(),
            "{file}: {} of {}",
            d.nnz(),
            full.nnz()
        );
    }
}
