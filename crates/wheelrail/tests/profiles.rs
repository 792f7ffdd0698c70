//! Profiles against their definitions and the Manchester contact benchmark profile files.

use pneumetro_wheelrail::profile::{
    conical_wheel, rail_60e1, round_rail, s1002, s1002_offset_mm, wheel_from_csv,
};

#[test]
fn s1002_flange_height_is_28_mm_and_sections_join() {
    // docs/wheel-rail.md#profiles: F(0) = 0, flange tip F(−55) = 28.0 mm, joins continuous
    // to 1e-4 mm
    assert_eq!(s1002_offset_mm(0.0).0, 0.0);
    assert!((s1002_offset_mm(-55.0).0 - 28.0).abs() < 1e-9);
    let w = s1002(0.46);
    assert!(
        (w.flange_height_m() - 0.028).abs() < 1e-6,
        "{}",
        w.flange_height_m()
    );
    for b in [
        32.15796,
        -26.0,
        -35.0,
        -38.426669071,
        -39.764473993,
        -49.662510381,
        -62.764705882,
    ] {
        let (a, _) = s1002_offset_mm(b - 1e-9);
        let (c, _) = s1002_offset_mm(b + 1e-9);
        assert!((a - c).abs() < 2e-4, "join at {b}: {a} vs {c}");
    }
    // tread slope at the nominal rolling circle ≈ 1:30 (dF/ds = −0.0336)
    assert!((s1002_offset_mm(0.0).1 + 0.03358537058).abs() < 1e-12);
}

#[test]
fn s1002_matches_the_manchester_benchmark_wheel_file() {
    // points of eve70a/CONTACT examples/MBench_S1002_v3.prw (mirrored: s = −y), z = F(s) (mm)
    let pts = [
        (69.612628, 13.485642),
        (59.928328, 26.941279),
        (50.244029, 27.017293),
        (42.039956, 20.110714),
        (40.747062, 17.932114),
        (37.814698, 10.585419),
        (32.254015, 4.9261168),
        (24.940124, 2.4962203),
        (16.226081, 1.1019054),
        (6.3226037, 0.28229325),
        (-4.4933683, -0.12185443),
        (-15.540845, -0.26044927),
        (-25.681054, -0.44883835),
        (-34.549661, -0.9389871),
        (-43.26553, -1.5200451),
        (-51.9814, -2.101103),
    ];
    for (y, z) in pts {
        let f = s1002_offset_mm(-y).0;
        assert!((f - z).abs() < 1e-5, "s = {}: {f} vs {z}", -y);
    }
    // and the sampled profile reproduces the analytic one
    let w = s1002(0.46);
    for s in [-60.0, -45.1, -37.0, -30.0, -10.0, 0.0, 25.0, 55.0] {
        let (r, _) = w.radius(1e-3 * s).unwrap();
        assert!((r - 0.46 - 1e-3 * s1002_offset_mm(s).0).abs() < 1e-9);
    }
}

#[test]
fn rail_60e1_head_width_and_inclined_benchmark_rail() {
    // docs/wheel-rail.md#profiles: head width 71.97 mm at 14 mm below the crown
    let r = rail_60e1();
    let h = r.head();
    let (mut a, mut b) = (0.0, 0.037);
    for _ in 0..60 {
        let c = 0.5 * (a + b);
        if h.value_slope(c).unwrap().0 > -0.014 {
            a = c;
        } else {
            b = c;
        }
    }
    assert!((2e3 * a - 71.97).abs() < 0.02, "head width {}", 2e3 * a);
    // inclined 1:40: eve70a/CONTACT examples/MBench_UIC60_v3.prr (already canted, z down,
    // y towards the field side of a right rail, origin at the highest point)
    let placed = r.place(1.0 / 40.0, 1.435, 0.014).unwrap();
    let pts = [
        (-43.008077, 13.810643),
        (-42.346773, 11.134261),
        (-40.187826, 7.3390271),
        (-36.673910, 4.3414760),
        (-31.512448, 2.5231803),
        (-20.310968, 0.71377119),
        (-10.468881, 0.18292609),
        (0.23126776, 8.4530419e-5),
        (9.2383556, 0.32048098),
        (19.236379, 1.8608951),
        (26.744430, 7.2687739),
    ];
    for (y, z) in pts {
        // distance normal to the surface (the vertical difference is large on the steep corner)
        let (zr, slope) = placed.head().value_slope(1e-3 * y).unwrap();
        let normal = (1e3 * zr + z).abs() / (1.0 + slope * slope).sqrt();
        println!(
            "η = {y:8.3} mm: ours {:9.4} mm, benchmark {:9.4} mm, normal distance {normal:.4} mm",
            1e3 * zr,
            -z
        );
        assert!(normal < 0.05, "η = {y}: {} vs {}", 1e3 * zr, -z);
    }
    // rail origin in the track: CONTACT places the benchmark contact at YCP(TR) = 751.8726 mm
    // with YCP(R) = −8.6600 mm (mbench_a22_right.ref_out, case 1), i.e. at 760.5326 mm
    assert!(
        (1e3 * placed.origin_m() - 760.5326).abs() < 0.02,
        "{}",
        placed.origin_m()
    );
}

#[test]
fn textbook_profiles() {
    let w = conical_wheel(0.45, 0.05).unwrap();
    assert!((w.radius(0.01).unwrap().0 - (0.45 - 0.0005)).abs() < 1e-15);
    let r = round_rail(0.3, 0.03).unwrap();
    assert!(
        (r.head().value_slope(0.01).unwrap().0 - ((0.09f64 - 1e-4).sqrt() - 0.3)).abs() < 1e-12
    );
    assert!(conical_wheel(0.45, -0.1).is_err());
    assert!(round_rail(0.01, 0.02).is_err());
}

#[test]
fn tabulated_wheel_from_csv_rejects_non_monotone_files() {
    let dir = std::env::temp_dir().join(format!("pneumetro-wr-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("s1002_measured.csv");
    let mut text = String::from("s_mm, F_mm\n");
    let mut s = -60.0;
    while s <= 60.0 {
        text.push_str(&format!("{s}, {}\n", s1002_offset_mm(s).0));
        s += 0.5;
    }
    std::fs::write(&good, &text).unwrap();
    let w = wheel_from_csv(&good, 0.46, -0.070).unwrap();
    // the spline through 0.5 mm samples follows the analytic tread to a few µm
    for s in [-20.0, -5.25, 0.0, 12.3, 30.0] {
        let r = w.radius(1e-3 * s).unwrap().0;
        assert!(
            (r - 0.46 - 1e-3 * s1002_offset_mm(s).0).abs() < 5e-6,
            "s = {s}"
        );
    }
    let bad = dir.join("worn.csv");
    std::fs::write(&bad, "0 0\n1 0.1\n2 0.2\n1.5 0.3\n3 0.3\n4 0.4\n").unwrap();
    let e = wheel_from_csv(&bad, 0.46, -0.070).unwrap_err().to_string();
    assert!(
        e.contains("worn.csv") && e.contains("line 4") && e.contains("strictly monotone"),
        "{e}"
    );
    let e = wheel_from_csv(&dir.join("missing.csv"), 0.46, -0.070)
        .unwrap_err()
        .to_string();
    assert!(e.contains("missing.csv"), "{e}");
    // a flange back inside the profile is rejected, with the allowed range
    let e = wheel_from_csv(&good, 0.46, -0.050).unwrap_err().to_string();
    assert!(e.contains("flange_back_s_m"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
