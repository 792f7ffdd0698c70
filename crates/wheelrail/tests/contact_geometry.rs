//! Contact geometry against the Manchester contact benchmark (CONTACT reference results) and
//! equivalent conicity against EN 15302.

use pneumetro_wheelrail::geometry::{equivalent_conicity, equivalent_conicity_regression};
use pneumetro_wheelrail::profile::{conical_wheel, round_rail, s1002_offset_mm};
use pneumetro_wheelrail::{WheelsetGeometry, WheelsetGeometrySpec};
use std::sync::OnceLock;

/// S1002/60E1 1:40, gauge 1435 mm, back-to-back 1360 mm, r0 = 460 mm: the Manchester contact
/// benchmark wheelset (docs/wheel-rail.md#manchester-contact-benchmark), built once for all
/// tests.
fn benchmark() -> &'static WheelsetGeometry {
    static G: OnceLock<WheelsetGeometry> = OnceLock::new();
    G.get_or_init(|| WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(0.46)).unwrap())
}

/// Manchester contact benchmark case, the 21 lateral positions y = 0 … 10 mm towards the
/// right rail: CONTACT's reference results `eve70a/CONTACT: examples/mbench_a22_left.ref_out`
/// and `mbench_a22_right.ref_out` (Apache-2.0; elastic contact, 10 kN per wheel, yaw
/// 0 … 24 mrad). Per case: wheelset roll (input of the case, from CONTACT's static iteration),
/// then for the left and the right wheel YCP(W) (contact position on the wheel profile, mm),
/// DELTCP(TR) (contact angle, rad) and YCP(R) (position on the rail from its top, mm).
const MBENCH: [(f64, f64, [f64; 3], [f64; 3]); 21] = [
    (
        0.0,
        0.0,
        [-1.8726, 0.0290, 8.6600],
        [1.8726, -0.0290, -8.6600],
    ),
    (
        0.5,
        -2.304e-5,
        [-4.7204, 0.0211, 6.3233],
        [-6.0075, -0.0568, -16.0300],
    ),
    (
        1.0,
        -5.049e-5,
        [-6.2694, 0.0176, 5.2886],
        [-9.0305, -0.0696, -18.5418],
    ),
    (
        1.5,
        -8.103e-5,
        [-7.5089, 0.0152, 4.5657],
        [-10.1558, -0.0753, -19.1554],
    ),
    (
        2.0,
        -1.128e-4,
        [-8.5660, 0.0134, 4.0270],
        [-11.1296, -0.0806, -19.6178],
    ),
    (
        2.5,
        -1.457e-4,
        [-9.4982, 0.0121, 3.6148],
        [-12.0933, -0.0862, -20.0706],
    ),
    (
        3.0,
        -1.803e-4,
        [-10.3382, 0.0110, 3.2967],
        [-13.0963, -0.0923, -20.5627],
    ),
    (
        3.5,
        -2.168e-4,
        [-11.1063, 0.0102, 3.0525],
        [-14.1700, -0.0994, -21.1254],
    ),
    (
        4.0,
        -2.557e-4,
        [-11.8167, 0.0096, 2.8681],
        [-15.3505, -0.1078, -21.7944],
    ),
    (
        4.5,
        -2.977e-4,
        [-12.4799, 0.0091, 2.7335],
        [-16.7104, -0.1185, -22.6421],
    ),
    (
        5.0,
        -3.554e-4,
        [-13.1136, 0.0088, 2.6368],
        [-28.0471, -0.2905, -33.4470],
    ),
    (
        5.5,
        -4.777e-4,
        [-13.7601, 0.0085, 2.5580],
        [-29.5701, -0.3363, -34.4157],
    ),
    (
        6.0,
        -6.272e-4,
        [-14.3878, 0.0084, 2.5116],
        [-31.1222, -0.4176, -35.3954],
    ),
    (
        6.5,
        -4.376e-3,
        [-17.2354, 0.0064, 1.9083],
        [-40.2622, -1.1591, -42.0394],
    ),
    (
        7.0,
        -6.393e-3,
        [-18.6704, 0.0064, 1.9234],
        [-41.1389, -1.0634, -41.4881],
    ),
    (
        7.5,
        -7.642e-3,
        [-19.6018, 0.0070, 2.0885],
        [-41.8043, -1.0006, -41.0693],
    ),
    (
        8.0,
        -8.606e-3,
        [-20.3458, 0.0077, 2.3103],
        [-42.3894, -0.9501, -40.7010],
    ),
    (
        8.5,
        -9.408e-3,
        [-20.9835, 0.0086, 2.5645],
        [-42.9279, -0.9065, -40.3617],
    ),
    (
        9.0,
        -1.010e-2,
        [-21.5501, 0.0095, 2.8403],
        [-43.4346, -0.8676, -40.0422],
    ),
    (
        9.5,
        -1.071e-2,
        [-22.0650, 0.0105, 3.1318],
        [-43.9174, -0.8321, -39.7376],
    ),
    (
        10.0,
        -1.126e-2,
        [-22.5401, 0.0115, 3.4351],
        [-44.3815, -0.7992, -39.4446],
    ),
];

/// Reference quantities in our convention. The benchmark wheelset moves towards the right
/// rail; by symmetry we move ours by the same amount towards the left rail, so CONTACT's right
/// wheel is our flanging (left) wheel. CONTACT's left rail uses left-handed coordinates.
/// Rolling radii follow from the wheel contact positions through the S1002 definition:
/// r = r0 + F(s), s = YCP(W) (right wheel) or −YCP(W) (left wheel).
struct Reference {
    y_mm: f64,
    roll: f64,
    delta_r_mm: f64,
    angle_flange: f64,
    angle_other: f64,
    s_flange_mm: f64,
}

fn reference() -> Vec<Reference> {
    MBENCH
        .iter()
        .map(|&(y, roll, left, right)| Reference {
            y_mm: y,
            roll: -roll,
            delta_r_mm: s1002_offset_mm(right[0]).0 - s1002_offset_mm(-left[0]).0,
            angle_flange: -right[1],
            angle_other: left[1],
            s_flange_mm: right[0],
        })
        .collect()
}

/// Contact zone by wheel coordinate: tread, flange root, flange flank.
fn zone(s_mm: f64) -> &'static str {
    if s_mm > -25.0 {
        "tread"
    } else if s_mm > -35.0 {
        "root"
    } else {
        "flank"
    }
}

#[test]
fn manchester_contact_benchmark_rolling_radius_difference_and_contact_angle() {
    // Tolerances (ours; the published benchmark tolerance is not in our sources): our rigid
    // contact (zero yaw, 0.02 mm virtual penetration) against CONTACT's elastic solution with
    // yaw: Δr within 0.1 mm + 5 %, contact angle within 0.01 rad + 5 % on the flanging wheel and
    // 0.002 rad + 5 % on the other, roll within 0.05 mrad + 5 %.
    let g = benchmark();
    let mut worst = (0.0f64, 0.0f64);
    for r in reference() {
        let c = g.rigid_contact(1e-3 * r.y_mm);
        let dr = 1e3 * c.delta_r_m();
        let (af, ao) = (c.left.contact_angle_rad, c.right.contact_angle_rad);
        println!(
            "y {:4.1} mm  Δr {:7.3} / {:7.3} mm   δ_flange {:6.4} / {:6.4}   δ_other {:6.4} / {:6.4}   roll {:7.3} / {:7.3} mrad   s {:6.1} / {:6.1} mm",
            r.y_mm,
            dr,
            r.delta_r_mm,
            af,
            r.angle_flange,
            ao,
            r.angle_other,
            1e3 * c.roll_rad,
            1e3 * r.roll,
            1e3 * c.left.wheel_s_m,
            r.s_flange_mm
        );
        if r.y_mm == 5.0 {
            // CONTACT's user guide: "two contact patches appear on the right rail at
            // y_ws = 5 mm" — the onset of flange-root contact. At this position our contact
            // is the blend of the tread and root contacts: Δr between the two.
            let tread = reference()[9].delta_r_mm;
            assert!(
                dr > tread && dr < r.delta_r_mm + 0.1,
                "y = 5 mm: Δr {dr} outside [{tread}, {}]",
                r.delta_r_mm
            );
            continue;
        }
        assert!(
            (dr - r.delta_r_mm).abs() <= 0.1 + 0.05 * r.delta_r_mm.abs(),
            "y = {} mm: Δr {dr} vs {}",
            r.y_mm,
            r.delta_r_mm
        );
        assert!(
            (af - r.angle_flange).abs() <= 0.01 + 0.05 * r.angle_flange.abs(),
            "y = {} mm: δ {af} vs {}",
            r.y_mm,
            r.angle_flange
        );
        assert!(
            (ao - r.angle_other).abs() <= 0.002 + 0.05 * r.angle_other.abs(),
            "y = {} mm: δ {ao} vs {}",
            r.y_mm,
            r.angle_other
        );
        assert!(
            (c.roll_rad - r.roll).abs() <= 5e-5 + 0.05 * r.roll.abs(),
            "y = {}: roll",
            r.y_mm
        );
        assert_eq!(
            zone(1e3 * c.left.wheel_s_m),
            zone(r.s_flange_mm),
            "y = {}: contact zone",
            r.y_mm
        );
        worst.0 = worst.0.max((dr - r.delta_r_mm).abs());
        worst.1 = worst.1.max((af - r.angle_flange).abs());
    }
    println!(
        "largest deviation outside y = 5 mm: Δr {:.3} mm, δ {:.4} rad",
        worst.0, worst.1
    );
}

#[test]
fn s1002_equivalent_conicity_at_3_mm() {
    // Reference: EN 15302 Annex B applied to the Δr(y) of CONTACT's benchmark contact points
    // (reference() above, linear between the 0.5 mm positions, odd in y): tan γe(3 mm) = 0.182
    // (computed); tolerance of EN 15302 Annex F: ±min(0.05, 0.5 tan γe).
    let reference_dr: Vec<(f64, f64)> = {
        let r = reference();
        let f = |y: f64| {
            let a = y.abs().min(9.999);
            let k = (a / 0.5) as usize;
            let t = (a - 0.5 * k as f64) / 0.5;
            let v = r[k].delta_r_mm + t * (r[k + 1].delta_r_mm - r[k].delta_r_mm);
            y.signum() * v
        };
        (-80..=80)
            .map(|i| (1e-4 * i as f64, 1e-3 * f(0.1 * i as f64)))
            .collect()
    };
    let expected = equivalent_conicity(&reference_dr, 3e-3, 1.5, 0.46).tan_gamma_e;
    assert!((expected - 0.182).abs() < 0.001, "{expected}");
    let ours = benchmark().equivalent_conicity(3e-3);
    println!(
        "tan γe(3 mm): ours {:.4}, from the CONTACT benchmark Δr {expected:.4}",
        ours.tan_gamma_e
    );
    let tol = 0.05f64.min(0.5 * expected);
    assert!((ours.tan_gamma_e - expected).abs() <= tol);
    // kinematic wavelength of the Klingel relation λ = 2π √(e r0 / (2 tan γe))
    assert!(ours.wavelength_m > 5.0 && ours.wavelength_m < 15.0);
}

fn read_en15302(name: &str) -> (Vec<(f64, f64)>, Vec<[f64; 4]>) {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    let mut dr = Vec::new();
    let mut bench = Vec::new();
    let mut in_bench = false;
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        if line.trim() == "tan_gamma_e" {
            in_bench = true;
            continue;
        }
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        if in_bench {
            bench.push([v[0], v[1], v[2], v[3]]);
        } else {
            let y = -6.8 + 0.1 * dr.len() as f64;
            dr.push((1e-3 * y, 1e-3 * v[0]));
        }
    }
    assert_eq!(dr.len(), 137);
    (dr, bench)
}

#[test]
fn en15302_reference_cases() {
    // EN 15302 Annex E cases E1 (symmetric), E5 (wheel diameters 920/918 mm) and E9 (different
    // wheel profiles): our Annex B integration of the reference Δr within the Annex F limits.
    for case in ["en15302_E1.txt", "en15302_E5.txt", "en15302_E9.txt"] {
        let (dr, bench) = read_en15302(case);
        for [amp, reference, upper, lower] in bench {
            if amp > 5.0 {
                continue; // the 137 samples reach ±6.8 mm: amplitude 6 mm is beyond an asymmetric case
            }
            let c = equivalent_conicity(&dr, 1e-3 * amp, 1.5, 0.46);
            println!(
                "{case} ŷ = {amp} mm: tan γe {:.4} (reference {reference}, limits {lower} … {upper})",
                c.tan_gamma_e
            );
            assert!(
                c.tan_gamma_e >= lower && c.tan_gamma_e <= upper,
                "{case} ŷ = {amp}"
            );
        }
    }
}

/// Closed-form rigid contact of a cone (radius r0 − γ s) on a rail whose head is a circle of
/// radius R centred at (ȳ0, −R), in the side frame: the cone's lowest line touches the circle
/// when its distance from the centre equals R. Returns the wheelset height and the contact
/// coordinate s* for lateral position u and roll φ.
fn cone_on_circle(u: f64, roll: f64, r0: f64, gamma: f64, bw: f64, y0: f64, rr: f64) -> (f64, f64) {
    let (sf, cf) = roll.sin_cos();
    // wheel point s = 0 relative to the centre height z_c = 0, and the line direction
    let p0 = (u + bw * cf + r0 * sf, bw * sf - r0 * cf);
    let d = (cf - gamma * sf, sf + gamma * cf);
    let nd = d.0.hypot(d.1);
    let n = (-d.1 / nd, d.0 / nd);
    let c = (y0, -rr);
    let z = (rr - ((p0.0 - c.0) * n.0 + (p0.1 - c.1) * n.1)) / n.1;
    let s = ((c.0 - p0.0) * d.0 + (c.1 - p0.1 - z) * d.1) / (nd * nd);
    (z, s)
}

#[test]
fn cone_on_round_rail_matches_the_closed_form() {
    // Reference: the closed form above (our own derivation, independent of the tables). For a
    // cone on round rails Δr = 2γ(y + (R + r0)φ) ≈ 2γy(1 + (R + r0)/b·γ/…): the roll term adds
    // a few per cent to the textbook 2γy; the equivalent conicity is checked against the
    // conicity of the closed-form Δr.
    let (gamma, r0, rr) = (0.05, 0.45, 0.3);
    let mut spec = WheelsetGeometrySpec::s1002_60e1(r0);
    spec.wheel_left = conical_wheel(r0, gamma).unwrap();
    spec.wheel_right = spec.wheel_left.clone();
    spec.rail_left = round_rail(rr, 0.03).unwrap();
    spec.rail_right = spec.rail_left.clone();
    spec.rail_inclination = 0.0;
    spec.gauge_depth_m = 0.001;
    let g = WheelsetGeometry::build(&spec).unwrap();
    let bw = g.left_problem().wheel_offset_m;
    let y0 = g.left_problem().rail.origin_m();
    let exact = |y: f64| {
        let f = |roll: f64| {
            cone_on_circle(y, roll, r0, gamma, bw, y0, rr).0
                - cone_on_circle(-y, -roll, r0, gamma, bw, y0, rr).0
        };
        let (mut a, mut b) = (-0.05, 0.05);
        for _ in 0..80 {
            let c = 0.5 * (a + b);
            if f(c) * f(a) > 0.0 {
                a = c;
            } else {
                b = c;
            }
        }
        let roll = 0.5 * (a + b);
        let sl = cone_on_circle(y, roll, r0, gamma, bw, y0, rr).1;
        let sr = cone_on_circle(-y, -roll, r0, gamma, bw, y0, rr).1;
        (-gamma * (sl - sr), roll)
    };
    let ours = g.delta_r(6e-3, 1e-4);
    let reference: Vec<(f64, f64)> = ours.iter().map(|&(y, _)| (y, exact(y).0)).collect();
    for (&(y, d), &(_, e)) in ours.iter().zip(&reference) {
        assert!(
            (d - e).abs() < 1e-3 * 2.0 * gamma * 6e-3,
            "y = {y}: Δr {d} vs {e}"
        );
        let (_, roll) = exact(y);
        assert!((g.rigid_contact(y).roll_rad - roll).abs() < 1e-7 + 1e-3 * roll.abs());
    }
    for amp in [1e-3, 3e-3, 5e-3] {
        let c = g.equivalent_conicity(amp).tan_gamma_e;
        let e = equivalent_conicity(&reference, amp, 2.0 * bw, r0).tan_gamma_e;
        println!("cone 1:20 on R300: tan γe({amp}) = {c:.5} (closed form {e:.5})");
        assert!((c / e - 1.0).abs() < 1e-3);
        // within a few per cent of the cone slope, above it (roll term)
        assert!(c > gamma && c < 1.1 * gamma);
        assert!((equivalent_conicity_regression(&ours, amp) / c - 1.0).abs() < 0.01);
    }
    // the contact angle follows the cone angle plus the roll
    let c = g.rigid_contact(2e-3);
    assert!((c.left.contact_angle_rad - gamma.atan() - c.roll_rad).abs() < 1e-4);
    assert!((c.right.contact_angle_rad - gamma.atan() + c.roll_rad).abs() < 1e-4);
}

#[test]
fn wheelset_lift_and_roll_follow_the_flange() {
    // Rigid flange climbing: beyond flange contact the flanging wheel rides up — CONTACT's
    // benchmark inputs give z_ws from −0.198 mm (y = 0) to +8.27 mm (10 mm), i.e. a lift of
    // 8.46 mm and a roll of 11.26 mrad at y = 10 mm.
    let g = benchmark();
    let c0 = g.rigid_contact(0.0);
    let c = g.rigid_contact(10e-3);
    let lift = 1e3 * (c.z_m - c0.z_m);
    println!("lift {lift:.3} mm, roll {:.3} mrad", 1e3 * c.roll_rad);
    assert!((lift - 8.46).abs() < 0.2, "lift {lift}");
    assert!((1e3 * c.roll_rad - 11.26).abs() < 0.3);
    // symmetric wheelset: mirror image
    let m = g.rigid_contact(-10e-3);
    assert!((m.roll_rad + c.roll_rad).abs() < 1e-9 && (m.z_m - c.z_m).abs() < 1e-12);
    assert!((m.delta_r_m() + c.delta_r_m()).abs() < 1e-12);
}
