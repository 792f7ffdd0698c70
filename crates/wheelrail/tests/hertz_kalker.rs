//! Hertz ellipse and Kalker coefficients against the tables of docs/wheel-rail.md
//! (#kalker-coefficients, #hertz).

use pneumetro_wheelrail::hertz::{HertzShape, curvature_ratio, elliptic_k_e};
use pneumetro_wheelrail::{KalkerCoefficients, Material};
use std::f64::consts::PI;

#[test]
fn elliptic_integrals() {
    // Abramowitz & Stegun Table 17.1: K(k² = 0.5) = 1.854074677, E(k² = 0.5) = 1.350643881
    let (k, e) = elliptic_k_e(0.5f64.sqrt());
    assert!((k - 1.854_074_677).abs() < 1e-9 && (e - 1.350_643_881).abs() < 1e-9);
    let (k, e) = elliptic_k_e(0.0);
    assert!((k - PI / 2.0).abs() < 1e-15 && (e - PI / 2.0).abs() < 1e-15);
}

#[test]
fn hertz_m_n_match_the_table_of_the_notes() {
    // docs/wheel-rail.md#hertz table (exact Johnson relations): θ with cos θ = |B−A|/(A+B);
    // a = m Q', b = n Q', Q'³ = 3N(1−ν²)/(2E(A+B)) = 3N/(4E*(A+B)).
    let table = [
        (1.0, 36.93, 0.1313),
        (10.0, 6.612, 0.3110),
        (30.0, 2.731, 0.4931),
        (60.0, 1.486, 0.7171),
        (90.0, 1.0, 1.0),
    ];
    let e_star = Material::steel().e_star_pa();
    let n = 1e5;
    for (theta_deg, m, nn) in table {
        let c: f64 = (theta_deg * PI / 180.0f64).cos();
        // A + B = 1; B − A = cos θ (B > A: the major axis lies along the rolling direction)
        let (a_c, b_c) = (0.5 * (1.0 - c), 0.5 * (1.0 + c));
        let s = HertzShape::new(a_c, b_c, e_star);
        let (a, b) = s.semi_axes(n);
        let q = (3.0 * n / (4.0 * e_star * (a_c + b_c))).cbrt();
        assert!(
            (a / q / m - 1.0).abs() < 2e-3,
            "θ = {theta_deg}: m = {} vs {m}",
            a / q
        );
        assert!(
            (b / q / nn - 1.0).abs() < 2e-3,
            "θ = {theta_deg}: n = {} vs {nn}",
            b / q
        );
        // swapping the curvatures turns the ellipse by 90°
        let t = HertzShape::new(b_c, a_c, e_star);
        assert!((t.ab_ratio * s.ab_ratio - 1.0).abs() < 1e-9);
        // curvature ratio of the tabulated b/a
        if theta_deg < 90.0 {
            assert!((curvature_ratio(nn / m) / (b_c / a_c) - 1.0).abs() < 1e-2);
        }
    }
}

#[test]
fn hertz_sphere_on_plane_and_wheel_on_rail_reference() {
    // Johnson, Contact Mechanics eq. (4.22)–(4.23): sphere of radius R on a plane,
    // a = (3NR/(4E*))^{1/3}, δ = a²/R.
    let m = Material::steel();
    let (r, n) = (0.46, 1e5);
    let s = HertzShape::new(0.5 / r, 0.5 / r, m.e_star_pa());
    let a_ref = (3.0 * n * r / (4.0 * m.e_star_pa())).cbrt();
    let (a, b) = s.semi_axes(n);
    assert!((a / a_ref - 1.0).abs() < 1e-9 && (b / a_ref - 1.0).abs() < 1e-9);
    assert!((s.approach(n) / (a_ref * a_ref / r) - 1.0).abs() < 1e-9);
    // round trip N ↔ δ (CONTACT hzcalc3d inverse, docs/wheel-rail.md#hertz)
    assert!((s.load(s.approach(n)) / n - 1.0).abs() < 1e-12);
    // a cylindrical wheel r0 = 0.46 m on a R300 crown: A = 1/(2·0.46), B = 1/(2·0.3),
    // B/A = 1.533, cos θ = 0.211, θ = 77.8°: between the 70° and 80° rows of the table of
    // docs/wheel-rail.md#hertz, b/a between 0.6225 and 0.7915 with the major axis along the
    // rolling direction
    let w = HertzShape::new(0.5 / 0.46, 0.5 / 0.3, m.e_star_pa());
    assert!(
        w.ab_ratio > 1.0 / 0.7915 && w.ab_ratio < 1.0 / 0.6225,
        "a/b = {}",
        w.ab_ratio
    );
}

#[test]
fn kalker_table_values_at_nu_025() {
    // Kalker's Table E.3 via CONTACT linrol (docs/wheel-rail.md#kalker-coefficients): nodes
    // reproduced exactly
    let cases = [
        // (a/b, C11, C22, C23, C33)
        (0.1, 3.31, 2.52, 0.473, 8.28),
        (0.3, 3.44, 2.75, 0.715, 2.96),
        (0.5, 3.62, 3.01, 0.929, 1.93),
        (0.8, 3.91, 3.41, 1.25, 1.37),
        (1.0, 4.12, 3.67, 1.47, 1.19),
        (1.0 / 0.8, 4.36, 3.99, 1.75, 1.04),
        (1.0 / 0.5, 5.10, 4.90, 2.62, 0.819),
        (1.0 / 0.2, 7.78, 8.14, 6.63, 0.601),
        (1.0 / 0.1, 11.7, 12.8, 14.6, 0.526),
    ];
    for (ab, c11, c22, c23, c33) in cases {
        let k = KalkerCoefficients::new(ab, 0.25);
        for (got, want, name) in [
            (k.c11, c11, "C11"),
            (k.c22, c22, "C22"),
            (k.c23, c23, "C23"),
            (k.c33, c33, "C33"),
        ] {
            assert!(
                (got - want).abs() < 1e-9,
                "a/b = {ab}: {name} = {got} vs {want}"
            );
        }
    }
    // between nodes: linear in g
    let k = KalkerCoefficients::new(0.55, 0.25);
    assert!((k.c11 - 0.5 * (3.62 + 3.72)).abs() < 1e-9);
}

#[test]
fn kalker_values_at_nu_030_match_the_notes() {
    // docs/wheel-rail.md#kalker-coefficients, ν = 0.30 values (CONTACT's quadratic rule in
    // 1/C), as printed
    let cases: [(f64, [&str; 4]); 9] = [
        (0.1, ["3.535", "2.522", "0.512", "8.79"]),
        (0.2, ["3.585", "2.637", "0.635", "4.49"]),
        (0.5, ["3.813", "3.036", "0.953", "1.98"]),
        (0.7, ["3.996", "3.319", "1.166", "1.52"]),
        (1.0, ["4.300", "3.729", "1.500", "1.185"]),
        (1.0 / 0.9, ["4.399", "3.876", "1.623", "1.100"]),
        (1.0 / 0.6, ["4.955", "4.599", "2.280", "0.864"]),
        (1.0 / 0.3, ["6.519", "6.596", "4.443", "0.625"]),
        (1.0 / 0.1, ["11.92", "13.33", "15.18", "0.444"]),
    ];
    for (ab, printed) in cases {
        let k = KalkerCoefficients::new(ab, 0.30);
        for (got, text, name) in [
            (k.c11, printed[0], "C11"),
            (k.c22, printed[1], "C22"),
            (k.c23, printed[2], "C23"),
            (k.c33, printed[3], "C33"),
        ] {
            // our value must round to the printed digits (half a unit of the last decimal)
            let want: f64 = text.parse().unwrap();
            let decimals = text.split('.').nth(1).map_or(0, |d| d.len()) as i32;
            let tol = 0.5 * 10f64.powi(-decimals) + 1e-9;
            assert!(
                (got - want).abs() <= tol,
                "a/b = {ab}: {name} = {got:.5} vs {text}"
            );
        }
    }
}

#[test]
fn kalker_asymptotes_below_the_table() {
    // CONTACT linrol asymptotes: a/b → 0: C11 = π²/(4(1−ν)), C22 = π²/4
    let k = KalkerCoefficients::new(0.01, 0.3);
    assert!((k.c11 - PI * PI / (4.0 * 0.7)).abs() < 1e-12 && (k.c22 - PI * PI / 4.0).abs() < 1e-12);
    // b/a → 0: C11 = 2π/((Λ−2ν)g)·[1 + (3−ln4)/(Λ−2ν)], Λ = ln(16/g²), reached at g ≤ 0.05
    let g: f64 = 0.02;
    let lam = (16.0 / (g * g)).ln();
    let c11 = 2.0 * PI / ((lam - 0.5) * g) * (1.0 + (3.0 - 4f64.ln()) / (lam - 0.5));
    let k = KalkerCoefficients::new(1.0 / g, 0.25);
    assert!((k.c11 / c11 - 1.0).abs() < 1e-12, "{} vs {c11}", k.c11);
    // the join to the table at g = 0.1 is continuous on both sides
    for ab in [0.1, 10.0] {
        let t = KalkerCoefficients::new(ab, 0.25);
        let x = KalkerCoefficients::new(if ab < 1.0 { ab * 0.99999 } else { ab * 1.00001 }, 0.25);
        for (p, q) in [(t.c11, x.c11), (t.c22, x.c22), (t.c23, x.c23)] {
            assert!((p - q).abs() < 1e-3 * p, "a/b = {ab}: {p} vs {q}");
        }
    }
}
