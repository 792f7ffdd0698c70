//! Frequency response of the linearised car (crates/vehicle/src/frequency_response.rs):
//! the descriptor-system machinery against textbook closed forms, and the reference car's
//! response against its eigenmodes.

use nalgebra::{DMatrix, DVector};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::frequency_response::{
    BaseInput, C64, CarLinearModel, DescriptorSystem, LinearModelOptions, log_grid, trapezoid,
};
use std::f64::consts::PI;

/// Mass m on a spring k and a damper c to a moving base u: unknowns (z, v), rows
/// z' − v = 0 and m v' + c (v − u̇) + k (z − u) = 0.
fn one_dof(m: f64, k: f64, c: f64) -> DescriptorSystem {
    DescriptorSystem {
        a: DMatrix::from_row_slice(2, 2, &[0.0, -1.0, k, c]),
        e: DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, m]),
        inputs: vec![BaseInput {
            name: "base".into(),
            a_coordinate: DVector::from_vec(vec![0.0, -k]),
            e_coordinate: DVector::zeros(2),
            a_rate: DVector::from_vec(vec![0.0, -c]),
            e_rate: DVector::zeros(2),
        }],
        outputs: vec![("z".into(), DVector::from_vec(vec![1.0, 0.0]))],
    }
}

/// Base-excitation transmissibility |Z/U| = √((k² + (cω)²)/((k − mω²)² + (cω)²)) and its
/// phase (e.g. Rao, Mechanical Vibrations, Eq. 3.68–3.69), against the descriptor solve.
#[test]
fn one_dof_base_transmissibility_matches_the_textbook_formula() {
    let (m, k, c) = (1000.0, 4.0e4, 800.0);
    let sys = one_dof(m, k, c);
    for f in [0.1, 0.5, 1.0, 1.007, 2.0, 5.0, 20.0] {
        let w = 2.0 * PI * f;
        let h = sys.response(w, &[vec![C64::from(1.0)]]).unwrap()[0][0];
        let exact = C64::new(k, c * w) / C64::new(k - m * w * w, c * w);
        assert!(
            (h - exact).norm() < 1e-12 * exact.norm(),
            "f = {f} Hz: {h} against {exact}"
        );
    }
}

/// Two masses in series on a base (quarter car: m₂ on k₂, c₂ over m₁ on k₁ to the base):
/// |Z₂/U| from the closed-form 2×2 dynamic stiffness inverse, against the descriptor solve.
#[test]
fn two_dof_quarter_car_matches_the_dynamic_stiffness_inverse() {
    let (m1, m2, k1, k2, c1, c2) = (400.0, 4000.0, 1.0e6, 1.6e5, 4.0e3, 6.0e3);
    // unknowns (z1, z2, v1, v2)
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(4, 4, &[
        0.0, 0.0, -1.0, 0.0,
        0.0, 0.0, 0.0, -1.0,
        k1 + k2, -k2, c1 + c2, -c2,
        -k2, k2, -c2, c2,
    ]);
    let e = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, 1.0, m1, m2]));
    let sys = DescriptorSystem {
        a,
        e,
        inputs: vec![BaseInput {
            name: "base".into(),
            a_coordinate: DVector::from_vec(vec![0.0, 0.0, -k1, 0.0]),
            e_coordinate: DVector::zeros(4),
            a_rate: DVector::from_vec(vec![0.0, 0.0, -c1, 0.0]),
            e_rate: DVector::zeros(4),
        }],
        outputs: vec![("z2".into(), DVector::from_vec(vec![0.0, 1.0, 0.0, 0.0]))],
    };
    for f in [0.3, 1.0, 1.5, 8.0, 12.0] {
        let w = 2.0 * PI * f;
        let jw = C64::new(0.0, w);
        let d11 = C64::from(k1 + k2 - m1 * w * w) + jw * (c1 + c2);
        let d12 = -(C64::from(k2) + jw * c2);
        let d22 = C64::from(k2 - m2 * w * w) + jw * c2;
        let f1 = C64::from(k1) + jw * c1;
        // Cramer: z2 = −d12 f1 / (d11 d22 − d12²)
        let exact = -d12 * f1 / (d11 * d22 - d12 * d12);
        let h = sys.response(w, &[vec![C64::from(1.0)]]).unwrap()[0][0];
        assert!(
            (h - exact).norm() < 1e-10 * exact.norm(),
            "f = {f}: {h} vs {exact}"
        );
    }
}

/// PSD integral: the relative displacement x = z − u of a 1-dof oscillator under white base
/// acceleration of two-sided PSD S₀ (per rad/s) has σ² = π S₀/(2 ζ ω_n³) (Crandall & Mark,
/// Random Vibration in Mechanical Systems, Eq. 2.46; Newland, Random Vibrations, Eq. 7.20:
/// ∫|H|² dω = π/(k c) for H = 1/(k − mω² + jcω)). With the one-sided PSD per Hz
/// G₀ = 4π S₀ of the base acceleration, the base displacement has G₀/(2πf)⁴.
#[test]
fn psd_integral_of_white_base_acceleration_matches_the_closed_form() {
    let (m, k, zeta) = (1.0, (2.0 * PI * 1.3_f64).powi(2), 0.04);
    let wn = (k / m).sqrt();
    let c = 2.0 * zeta * wn * m;
    let sys = one_dof(m, k, c);
    let s0 = 0.01; // m²/s⁴ per rad/s, two-sided
    let g0 = 4.0 * PI * s0;
    let fn_hz = wn / (2.0 * PI);
    let f = log_grid(1e-3 * fn_hz, 1e3 * fn_hz, 6000);
    let g: Vec<f64> = f
        .iter()
        .map(|&fh| {
            let w = 2.0 * PI * fh;
            let h = sys.response(w, &[vec![C64::from(1.0)]]).unwrap()[0][0];
            (h - C64::from(1.0)).norm_sqr() * g0 / w.powi(4)
        })
        .collect();
    let sigma2 = trapezoid(&f, &g);
    let exact = PI * s0 / (2.0 * zeta * wn.powi(3));
    assert!(
        (sigma2 / exact - 1.0).abs() < 2e-3,
        "σ² = {sigma2:.6e} against π S₀/(2ζω_n³) = {exact:.6e}"
    );
}

/// The reference car: with the four wheelsets moving together (no delay), the carbody-centre
/// acceleration per m of input peaks at the carbody bounce mode of `pneumetro modes`
/// (the same linearisation with fixed wheelsets), and it is the ~1 m/s² per mm of a
/// suspension transmitting the base motion below its resonance.
#[test]
fn reference_car_bounce_peak_sits_at_the_bounce_mode() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../vehicles/metro_reference.toml");
    let spec = VehicleSpec::from_file(&path).unwrap();
    let car = CarLinearModel::build(&spec, &LinearModelOptions::default()).unwrap();
    assert_eq!(car.wheelsets.len(), 4);
    assert_eq!(car.sensors.len(), 3);
    let modes = pneumetro_vehicle::modes::modes_of_file(&path, None).unwrap();
    let bounce = modes
        .analysis
        .modes
        .iter()
        .find(|m| m.dominant == "carbody.z")
        .expect("a carbody bounce mode")
        .clone();
    let ni = car.system.inputs.len();
    let mut w = vec![C64::from(0.0); ni];
    for ws in &car.wheelsets {
        w[ws.vertical_input] = C64::from(1.0);
    }
    let centre = car
        .sensors
        .iter()
        .find(|(_, n)| n == "floor_centre")
        .unwrap()
        .0;
    let f = log_grid(0.5, 4.0, 400);
    let (mut best, mut best_f) = (0.0, 0.0);
    let mut at_low = 0.0;
    for &fh in &f {
        let om = 2.0 * PI * fh;
        let h = car.system.response(om, std::slice::from_ref(&w)).unwrap()[0][centre];
        let a = h.norm() * om * om;
        if a > best {
            (best, best_f) = (a, fh);
        }
        if fh == f[0] {
            at_low = h.norm();
        }
    }
    eprintln!(
        "bounce mode {:.4} Hz ζ {:.4}; FRF peak {best_f:.4} Hz, |a/u| {best:.1} 1/s², |z/u|(0.5 Hz) {at_low:.3}",
        bounce.natural_frequency_hz, bounce.damping_ratio
    );
    assert!(
        (best_f / bounce.natural_frequency_hz - 1.0).abs() < 0.02,
        "peak at {best_f} Hz, bounce mode at {} Hz",
        bounce.natural_frequency_hz
    );
    // below the resonance the carbody follows the track: |z/u| → 1 (static transmissibility)
    assert!((at_low - 1.0).abs() < 0.25, "|z/u| at 0.5 Hz = {at_low}");
}

/// Statistical linearisation of Δp = q|q|/k² for a Gaussian flow of RMS σ:
/// R_eq = E[dΔp/dq] = 2 E|q|/k² = 2√(2/π) σ/k² (Roberts & Spanos, §5.2), checked by
/// quadrature of E|q| = ∫|q| φ(q) dq; then k/√δ_eq = 1/R_eq.
#[test]
fn equivalent_orifice_resistance_is_the_gaussian_mean_slope() {
    use pneumetro_vehicle::frequency_response::equivalent_dp_small_pa;
    let (sigma, k) = (6e-3, 2.5e-3);
    let q = (0..=200_000).map(|i| -10.0 * sigma + 20.0 * sigma * i as f64 / 200_000.0);
    let q: Vec<f64> = q.collect();
    let g: Vec<f64> = q
        .iter()
        .map(|&x| {
            2.0 * x.abs() / (k * k) * (-(x * x) / (2.0 * sigma * sigma)).exp()
                / (sigma * (2.0 * PI).sqrt())
        })
        .collect();
    let r_eq = trapezoid(&q, &g);
    let dp = equivalent_dp_small_pa(sigma, k);
    let r_model = dp.sqrt() / k;
    assert!((r_model / r_eq - 1.0).abs() < 1e-6, "{r_model} vs {r_eq}");
}
