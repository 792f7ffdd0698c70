//! Creep force laws: linear limit, saturation, symmetry (docs/wheel-rail.md#creep-laws).

use pneumetro_wheelrail::{
    CreepInput, CreepLaw, Fastsim, KalkerCoefficients, Material, TractionBound,
};

/// A tread contact of a 0.46 m wheel on a 60E1 crown under 50 kN (a/b from the geometry).
fn contact(xi: f64, eta: f64, spin: f64, mu: f64) -> CreepInput {
    let m = Material::steel();
    let h = pneumetro_wheelrail::HertzShape::new(0.5 / 0.46, 0.5 / 0.3, m.e_star_pa());
    let n = 5e4;
    let (a, b) = h.semi_axes(n);
    CreepInput {
        a_m: a,
        b_m: b,
        normal_force_n: n,
        xi,
        eta,
        spin_per_m: spin,
        friction: mu,
        shear_modulus_pa: m.shear_modulus_pa,
        kalker: KalkerCoefficients::new(a / b, m.poisson),
    }
}

fn laws() -> Vec<CreepLaw> {
    vec![
        CreepLaw::Fastsim(Fastsim::new(20, 20, TractionBound::Elliptic).unwrap()),
        CreepLaw::Fastsim(Fastsim::new(20, 20, TractionBound::Parabolic).unwrap()),
        CreepLaw::Polach,
        CreepLaw::ShenHedrickElkins {
            scale_spin_moment: true,
        },
    ]
}

#[test]
fn small_creep_equals_linear_theory() {
    // FASTSIM with the three flexibilities of CONTACT simpflex reproduces Kalker's linear
    // theory at small creepage (docs/wheel-rail.md#creep-laws); the issue asks 2 %. Polach and SHE
    // reduce to the linear law by construction (ε → 0, u → 0); Polach only for pure creepages,
    // since its combined-creep coefficient c_jj = |(C11 ξ/s, C22 η/s)| blends C11 and C22 by
    // design.
    for law in laws() {
        let cases: &[(f64, f64, f64)] = if matches!(law, CreepLaw::Polach) {
            &[(1e-6, 0.0, 0.0), (0.0, 1e-6, 0.0), (0.0, 0.0, 1e-5)]
        } else {
            &[
                (1e-6, 0.0, 0.0),
                (0.0, 1e-6, 0.0),
                (0.0, 0.0, 1e-5),
                (7e-7, -5e-7, 3e-6),
            ]
        };
        for &(xi, eta, spin) in cases {
            let i = contact(xi, eta, spin, 0.3);
            let lin = CreepLaw::KalkerLinear.forces(&i);
            let f = law.forces(&i);
            let scale = lin.fx_n.hypot(lin.fy_n);
            for (got, want, what) in [(f.fx_n, lin.fx_n, "Fx"), (f.fy_n, lin.fy_n, "Fy")] {
                assert!(
                    (got - want).abs() <= 0.02 * scale,
                    "{} ({xi}, {eta}, {spin}) {what}: {got} vs linear {want}",
                    law.name()
                );
            }
            if matches!(law, CreepLaw::Fastsim(_)) && spin == 0.0 && xi == 0.0 {
                // FASTSIM spin moment from lateral creep: same sign as G (ab)^{3/2} C23 η
                assert!(f.mz_nm * lin.mz_nm > 0.0);
            }
        }
    }
}

#[test]
fn large_creep_saturates_to_mu_n() {
    for law in laws() {
        for mu in [0.2, 0.4] {
            for (xi, eta) in [(0.05, 0.0), (0.0, -0.05), (0.03, 0.04)] {
                let i = contact(xi, eta, 0.0, mu);
                let f = law.forces(&i);
                let total = f.fx_n.hypot(f.fy_n);
                assert!(
                    (total / (mu * i.normal_force_n) - 1.0).abs() < 0.02,
                    "{} μ = {mu}: |F| = {total} vs μN = {}",
                    law.name(),
                    mu * i.normal_force_n
                );
                // the force opposes the creepage
                assert!(f.fx_n * xi <= 0.0 && f.fy_n * eta <= 0.0);
                // and never exceeds μN (Polach approaches it from below, FASTSIM element-wise bound)
                assert!(total <= mu * i.normal_force_n * 1.0001);
            }
        }
    }
}

#[test]
fn creep_curves_are_monotone_and_sign_symmetric() {
    for law in laws().into_iter().chain([CreepLaw::KalkerLinear]) {
        let mut prev = 0.0f64;
        for k in 1..40 {
            let xi = 2.5e-4 * k as f64;
            let p = law.forces(&contact(xi, 0.0, 0.0, 0.3));
            let m = law.forces(&contact(-xi, 0.0, 0.0, 0.3));
            assert!(
                (p.fx_n + m.fx_n).abs() <= 1e-9 * p.fx_n.abs(),
                "{}: odd in ξ",
                law.name()
            );
            assert!(
                -p.fx_n >= prev - 1e-6 * prev.abs(),
                "{}: monotone",
                law.name()
            );
            prev = -p.fx_n;
            // lateral and spin flip together
            let a = law.forces(&contact(0.0, 1e-3 * k as f64, 0.05, 0.3));
            let b = law.forces(&contact(0.0, -1e-3 * k as f64, -0.05, 0.3));
            assert!(
                (a.fy_n + b.fy_n).abs() <= 1e-9 * a.fy_n.abs().max(1.0),
                "{}: odd in (η, φ)",
                law.name()
            );
            assert!((a.mz_nm + b.mz_nm).abs() <= 1e-9 * a.mz_nm.abs().max(1.0));
        }
    }
}

#[test]
fn polach_and_she_saturation_levels() {
    // Polach: F = (2Qμ/π)[ε/(1+ε²) + atan ε]; at ε = 1, F = (2Qμ/π)(1/2 + π/4)
    let i0 = contact(1.0, 0.0, 0.0, 0.3);
    let cjj = i0.kalker.c11;
    let g = i0.shear_modulus_pa;
    let xi = 4.0 * i0.normal_force_n * 0.3 / (std::f64::consts::PI * g * i0.a_m * i0.b_m * cjj);
    let f = CreepLaw::Polach.forces(&contact(xi, 0.0, 0.0, 0.3));
    let q =
        2.0 * i0.normal_force_n * 0.3 / std::f64::consts::PI * (0.5 + std::f64::consts::FRAC_PI_4);
    assert!((-f.fx_n / q - 1.0).abs() < 1e-12);
    // SHE: u = 1 gives μN (1 − 1/3 + 1/27); u ≥ 3 gives μN
    let lin = CreepLaw::KalkerLinear.forces(&contact(1e-3, 0.0, 0.0, 0.3));
    let u1 = 0.3 * 5e4 / -lin.fx_n * 1e-3;
    let f = CreepLaw::ShenHedrickElkins {
        scale_spin_moment: true,
    }
    .forces(&contact(u1, 0.0, 0.0, 0.3));
    assert!((-f.fx_n / (0.3 * 5e4) - (1.0 - 1.0 / 3.0 + 1.0 / 27.0)).abs() < 1e-9);
    let f = CreepLaw::ShenHedrickElkins {
        scale_spin_moment: true,
    }
    .forces(&contact(3.5 * u1, 0.0, 0.0, 0.3));
    assert!((-f.fx_n / (0.3 * 5e4) - 1.0).abs() < 1e-12);
}

#[test]
fn zero_load_gives_zero_force_and_bad_grid_is_rejected() {
    let mut i = contact(0.01, 0.01, 0.1, 0.3);
    i.normal_force_n = 0.0;
    for law in laws() {
        assert_eq!(law.forces(&i), Default::default());
    }
    let e = Fastsim::new(1, 20, TractionBound::Elliptic)
        .unwrap_err()
        .to_string();
    assert!(e.contains("nx") && e.contains("2 … 200"), "{e}");
}
