//! The contact table used on the running-car path (bilinear lookup over lateral position u and
//! roll φ, `ContactTable::lookup`, 0.1 mm × 0.5 mrad in the running range) against the online
//! contact search it is built from (`SideContactProblem::solve`), at the centres of the table
//! cells, where the interpolation error is largest: gap (the constraint value), contact point,
//! rolling radius, contact angle and the Hertz ellipse size that follows from the curvature
//! radii.
//!
//! What limits the table: a roll step of 0.5 mrad moves the wheel point over the rail by
//! r₀ Δφ ≈ 0.2 mm, and where wheel and rail are nearly conformal the contact point runs over
//! the profiles many times faster than the wheelset moves (S1002/60E1 has such places on the
//! tread near ±1, ±2.5 and ±4.5 mm and at the flange root,
//! docs/wheel-rail.md#manchester-contact-benchmark), so inside those
//! cells the table blends two contact points. Tolerances (measured values in the comments):
//! on the tread (contact angle below 0.1 rad) the gap within 5 µm (3.5 µm), the rolling radius
//! within 0.05 mm (0.04 mm), the contact angle within 5 mrad (3.3 mrad), and nine cells in ten
//! within 0.1 mm of contact point and 2 % of Hertz size (548 of 604); at the flange root (angle up to
//! 1.2 rad) the gap within 0.2 mm (0.1 mm).

use pneumetro_wheelrail::geometry::ContactPoint;
use pneumetro_wheelrail::{WheelsetGeometry, WheelsetGeometrySpec};

/// The contact of the lowest zone.
fn lowest(points: &[ContactPoint]) -> ContactPoint {
    let mut k = 0;
    for i in 1..points.len() {
        if points[i].gap_m < points[k].gap_m {
            k = i;
        }
    }
    points[k]
}

#[test]
fn table_lookup_matches_the_online_search_between_the_nodes() {
    let g = WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(0.42)).unwrap();
    let table = g.left_table();
    let problem = g.left_problem();
    let mut searched = vec![ContactPoint::default(); table.zones()];
    // errors: gap, contact point (lateral), rolling radius, contact angle, Hertz size (rel.)
    let mut worst_tread = [0.0f64; 5];
    let mut worst_flange = [0.0f64; 5];
    let (mut tread, mut tread_tight, mut flange) = (0usize, 0usize, 0usize);
    // u from −8 mm (towards the track centre) to +8 mm (flange), at the cell centres; roll
    // at cell centres of the running range
    for iu in -80..80 {
        let u = (iu as f64 + 0.5) * 1e-4;
        for roll in [-2.75e-3, -1.25e-3, -0.25e-3, 0.25e-3, 1.75e-3] {
            let l = table.lookup(u, roll);
            assert!(!l.clamped, "u = {u}, roll = {roll} lies inside the table");
            let t = l.zone[l.lowest()];
            problem.solve(u, roll, &mut searched);
            let s = lowest(&searched);
            let e = [
                (t.gap_m - s.gap_m).abs(),
                (t.dy_m - s.dy_m).abs(),
                (t.rolling_radius_m - s.rolling_radius_m).abs(),
                (t.contact_angle_rad - s.contact_angle_rad).abs(),
                ((t.size_coef - s.size_coef) / s.size_coef).abs(),
            ];
            assert!(e.iter().all(|v| v.is_finite()), "u = {u}, roll = {roll}");
            let on_tread = t.contact_angle_rad.abs() < 0.1 && s.contact_angle_rad.abs() < 0.1;
            let worst = if on_tread {
                tread += 1;
                if e[1] <= 1e-4 && e[4] <= 0.02 {
                    tread_tight += 1;
                }
                &mut worst_tread
            } else {
                flange += 1;
                &mut worst_flange
            };
            for k in 0..5 {
                worst[k] = worst[k].max(e[k]);
            }
        }
    }
    let show = |w: &[f64; 5]| {
        format!(
            "gap {:.1e} m, contact point {:.1e} m, rolling radius {:.1e} m, contact angle \
             {:.1e} rad, Hertz size {:.1e}",
            w[0], w[1], w[2], w[3], w[4]
        )
    };
    println!(
        "tread, {tread} poses ({tread_tight} within 0.1 mm and 2 %): worst {}",
        show(&worst_tread)
    );
    println!("flange, {flange} poses: worst {}", show(&worst_flange));
    assert!(
        tread > 500 && flange > 50,
        "{tread} tread, {flange} flange poses"
    );
    assert!(worst_tread[0] < 5e-6, "tread gap {}", show(&worst_tread));
    assert!(
        worst_tread[2] < 5e-5,
        "tread rolling radius {}",
        show(&worst_tread)
    );
    assert!(
        worst_tread[3] < 5e-3,
        "tread contact angle {}",
        show(&worst_tread)
    );
    assert!(
        tread_tight as f64 >= 0.9 * tread as f64,
        "{tread_tight} of {tread} tread poses within 0.1 mm and 2 %"
    );
    assert!(worst_flange[0] < 2e-4, "flange gap {}", show(&worst_flange));
}
