//! The fitted model against the pneumatic crate's rig (`pneumetro_pneumatic::rig`, model 3:
//! chambers with Newton heat transfer, Eq. 2.13, and the lumped incompressible differential
//! line, Eq. 2.16, integrated by the project's BDF at tight tolerances): on the bench protocol
//! (quasi-static loop, displacement step, sine dwells at 1 and 10 Hz; bellows alone, short
//! line, long line, long line with orifice; the step again with the lumped wall of Eq. 2.14)
//! both simulations of the same parameters and the same displacement agree on the bellows and
//! tank pressures and the force to 1e-4 of each channel's dynamic range. The fitted model
//! adds a laminar (Poiseuille) term to the line loss, which model 3 does not have: the
//! agreement is checked with that term off, and the size of its effect is printed and bounded.

use pneumetro_identify::model::air::MU_AIR;
use pneumetro_identify::model::pneumatic_rig::simulate_pneumatic;
use pneumetro_identify::model::{
    Excitation, LineGeometry, Numerics, RigParameters, RigSetup, simulate_gas,
};
use pneumetro_pneumatic::rig::{Motion, SolveSettings};

/// Agreement required, as a fraction of each channel's dynamic range over the test.
const TOLERANCE: f64 = 1e-4;
/// Bound on the effect of the Poiseuille term, same measure (it is a small correction of the
/// turbulent loss at the bench's flows; largest on the long line at 1 Hz).
const LAMINAR_EFFECT_BOUND: f64 = 1e-2;

/// Length, m, inner diameter, m, and total loss coefficient of a line.
type LineSize = (f64, f64, f64);

#[derive(Clone)]
struct Case {
    name: String,
    setup: RigSetup,
    motion: Motion,
    times: Vec<f64>,
    max_step_s: f64,
}

/// The bench of the synthetic protocol (`synth::Protocol`, thesis Table 3.2–3.6 sizes):
/// 23.9 l tank; long line 10.25 m × 15.5 mm (ξ 60), with orifice (ξ 90), short 1.35 m ×
/// 13.7 mm (ξ 18).
fn cases() -> Vec<(Case, RigParameters)> {
    let lines: [(&str, Option<LineSize>); 4] = [
        ("bellows", None),
        ("short", Some((1.35, 0.0137, 18.0))),
        ("long", Some((10.25, 0.0155, 60.0))),
        ("long_orifice", Some((10.25, 0.0155, 90.0))),
    ];
    let mut out = Vec::new();
    for (cfg, line) in lines {
        let mut p = RigParameters::baseline(1);
        p.v_b0_m3 = 0.015;
        p.dvb_dz_m2 = 0.13;
        p.ae0_m2 = 0.13;
        p.dae_dz_m = -0.3;
        p.h_bellows_w_per_k = 10.0;
        p.h_tank_w_per_k = 5.0;
        let tank = line.map(|(l, d, xi)| {
            p.line_loss[0] = xi;
            (
                0.0239,
                LineGeometry {
                    length_m: l,
                    diameter_m: d,
                    index: 0,
                },
            )
        });
        let setup = |p0: f64| RigSetup {
            ambient_pa: 101_300.0,
            ambient_k: 294.4,
            tank,
            p0_gauge_pa: p0,
            line_viscosity_pa_s: 0.0,
            vent: None,
        };
        let grid = |dt: f64, end: f64| -> Vec<f64> {
            let n = (end / dt).round() as usize;
            (1..=n).map(|k| k as f64 * dt).collect()
        };
        // Quasi-static loop 0 → −18 mm → +18 mm → 0 at 1 mm/s with 20 s holds (Fig. 3.5).
        let qs = Motion::quasi_static(0.018, 1e-3, 20.0);
        let qs_end = qs.duration_s();
        out.push((
            Case {
                name: format!("quasi-static {cfg}"),
                setup: setup(3e5),
                motion: qs,
                times: grid(0.1, qs_end),
                max_step_s: 0.1,
            },
            p.clone(),
        ));
        // Step of −18 mm in 1.5 s at 5 bar, then 40 s of relaxation (§3.2.1).
        out.push((
            Case {
                name: format!("step {cfg}"),
                setup: setup(5e5),
                motion: Motion::Step {
                    amplitude_m: -0.018,
                    rise_time_s: 1.5,
                    start_s: 2.0,
                },
                times: grid(0.05, 43.5),
                max_step_s: 0.05,
            },
            p.clone(),
        ));
        // Sine dwells of 2.5 mm at 1 and 10 Hz, two-period fade-in, eight periods.
        for f in [1.0, 10.0] {
            out.push((
                Case {
                    name: format!("sine {f} Hz {cfg}"),
                    setup: setup(3e5),
                    motion: Motion::Sine {
                        amplitude_m: 0.0025,
                        frequency_hz: f,
                        ramp_periods: 2.0,
                    },
                    times: grid(1.0 / (64.0 * f), 8.0 / f),
                    max_step_s: 1.0 / (64.0 * f),
                },
                p.clone(),
            ));
        }
    }
    // The lumped wall of Eq. 2.14 (`wall_thermal_inertia`, capacities of §3.2.2) on the long
    // line: the step, whose relaxation the wall shapes.
    let (mut case, mut p) = out
        .iter()
        .find(|(c, _)| c.name == "step long")
        .map(|(c, p)| (c.clone(), p.clone()))
        .expect("step on the long line");
    p.wall_bellows.capacity_j_per_k = 83.0;
    p.wall_tank.capacity_j_per_k = 150.0;
    p.wall_split = 0.4;
    case.name = "step long, wall".into();
    out.push((case, p));
    out
}

/// max |a − b| over the range of b.
fn relative_gap(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let lo = b.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = b.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let gap = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    gap / (hi - lo).max(1e-300)
}

#[test]
fn fitted_model_agrees_with_the_pneumatic_rig_on_the_bench_protocol() {
    let settings = SolveSettings {
        rtol: 1e-9,
        atol_fraction: 1e-9,
        ..SolveSettings::default()
    };
    let mut worst: f64 = 0.0;
    println!(
        "{:<28} {:>10} {:>10} {:>10}   with Poiseuille term: {:>8} {:>8}",
        "test", "p_bellows", "p_tank", "force", "p_b", "force"
    );
    for (case, p) in cases() {
        let (reference, ref_force) = simulate_pneumatic(
            &case.setup,
            &p,
            case.motion.clone(),
            1e-9,
            &settings,
            case.max_step_s,
            &case.times,
        )
        .unwrap_or_else(|e| panic!("{}: pneumatic rig: {e}", case.name));
        let run = |setup: &RigSetup| {
            let tr = simulate_gas(
                setup,
                &p,
                Numerics::model(),
                &Excitation::Motion(&case.motion),
                &case.times,
            )
            .unwrap_or_else(|e| panic!("{}: fitted model: {e}", case.name));
            let force: Vec<f64> = tr
                .z_m
                .iter()
                .zip(&tr.p_bellows_pa)
                .map(|(&z, &pg)| p.effective_area(z) * pg)
                .collect();
            (tr, force)
        };
        let (tr, force) = run(&case.setup);
        let e_pb = relative_gap(&tr.p_bellows_pa, &reference.p_bellows_pa);
        let e_pt = if tr.p_tank_pa.is_empty() {
            0.0
        } else {
            relative_gap(&tr.p_tank_pa, &reference.p_tank_pa)
        };
        let e_f = relative_gap(&force, &ref_force);
        // the fitted model as it is fitted: with the laminar term of the line
        let with_laminar = RigSetup {
            line_viscosity_pa_s: MU_AIR,
            ..case.setup.clone()
        };
        let (trl, forcel) = run(&with_laminar);
        let l_pb = relative_gap(&trl.p_bellows_pa, &reference.p_bellows_pa);
        let l_f = relative_gap(&forcel, &ref_force);
        println!(
            "{:<28} {:>10.2e} {:>10.2e} {:>10.2e}   {:>30.2e} {:>8.2e}",
            case.name, e_pb, e_pt, e_f, l_pb, l_f
        );
        assert!(
            l_pb < LAMINAR_EFFECT_BOUND && l_f < LAMINAR_EFFECT_BOUND,
            "{}: the Poiseuille term moves p_b by {l_pb:.2e}, F by {l_f:.2e} of the range",
            case.name
        );
        for (what, e) in [("p_bellows", e_pb), ("p_tank", e_pt), ("force", e_f)] {
            assert!(
                e < TOLERANCE,
                "{}: {what} differs by {e:.2e} of its range (tolerance {TOLERANCE:e})",
                case.name
            );
        }
        worst = worst.max(e_pb).max(e_pt).max(e_f);
    }
    println!("largest gap: {worst:.2e} of the dynamic range");
}
