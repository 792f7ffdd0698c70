//! The co-simulation (mechanics and pneumatics integrated apart, exchanging every H) converges
//! toward the monolithic solution as H shrinks: an explicit zero-order-hold coupling is first
//! order in H, so the deviation from a tight-tolerance monolithic reference must fall from
//! H = 5 ms to H = 1 ms (thesis §4.1.4 uses 1 ms). Short ΔQ/Q twist (thesis §4.2.1, all valves,
//! h_eq 0): a 50 mm lift over 1 s, so that the levelling valves and the coupling work.

use pneumetro_experiment::experiments::cosim_study::{CosimStudy, deviation};
use pneumetro_experiment::experiments::dqq::standing_car::DqqScenario;
use pneumetro_track::rig::RampShape;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::cosim::{CosimOptions, PortExtrapolation};
use std::path::Path;

#[test]
fn cosimulation_converges_to_the_monolithic_solution_as_the_exchange_shrinks() {
    let spec = VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap();
    let sc = DqqScenario {
        heat_transfer_w_per_k: Some(0.0),
        t_end_s: 2.0,
        rig_start_s: 0.5,
        rig_end_s: 1.5,
        output_interval_s: 0.01,
        // smooth lift: the explicit exchange has no impact restart (CosimStudy::new)
        ramp: RampShape::Smooth,
        ..Default::default()
    };
    let study = CosimStudy::new(&spec, &sc).unwrap();
    let reference = study.monolithic(1e-7).unwrap();
    assert!(reference.continuous_switches > 0);
    assert_eq!(reference.event_ic_failures, 0);
    let run = |h: f64| {
        let opts = CosimOptions {
            exchange_interval_s: h,
            extrapolation: PortExtrapolation::Linear,
            rtol: 1e-6,
        };
        let (r, stats) = study.cosimulated(&opts).unwrap();
        // the levelling valves switch in the pneumatic part at zero flow (Fig. 2.22): every
        // switch keeps the history, none re-initialises
        let p = &stats.pneumatics;
        println!("pneumatics: {p}");
        assert!(p.continuous_switches > 0, "{p}");
        assert_eq!((p.restarts, p.event_ic_failures), (0, 0), "{p}");
        assert_eq!(r.event_ic_failures, 0);
        let d = deviation(&r.trajectory, &reference.trajectory);
        println!(
            "H = {:.0e} s: ΔQ/Q {:.2e}, roll {:.2e} rad, pressure {:.2e} Pa, air {:.2e} kg; {} exchanges, wall {:.2} s",
            h,
            d.dqq,
            d.roll_rad,
            d.bellows_pressure_pa,
            d.air_injected_kg,
            stats.exchanges,
            r.wall_time_s
        );
        d
    };
    let coarse = run(5e-3);
    let fine = run(1e-3);
    println!(
        "reference: ΔQ/Q max {:.4}, roll max {:.2e} rad, wall {:.2} s",
        reference.trajectory.dqq_max(),
        reference.trajectory.roll_max_rad(),
        reference.wall_time_s
    );
    // the twist produces a ΔQ/Q of order 0.1 (Fig. 4.16): the comparison is not between zeros
    assert!(reference.trajectory.dqq_max() > 0.05);
    assert!(fine.dqq < coarse.dqq, "ΔQ/Q: {fine:?} vs {coarse:?}");
    assert!(fine.bellows_pressure_pa < coarse.bellows_pressure_pa);
    assert!(fine.roll_rad < coarse.roll_rad);
    // and the 1 ms co-simulation is the same model: within 1 % of ΔQ/Q
    assert!(fine.dqq < 0.01, "{fine:?}");
}

/// A deflated front-right bellows (thesis §4.3.5) with damped switched bumpstops (§4.1.2):
/// the corner drops onto its emergency spring, whose contact force jumps by d |ż| at the touch.
/// The co-simulated mechanics re-initialise their accelerations and multipliers at each such
/// switch themselves (no failed re-initialisation), the pneumatics keep their history at the
/// valve switches, and the result stays that of the monolithic run: the same roll towards the
/// deflated corner, the burst bellows at atmospheric pressure.
#[test]
fn cosimulated_mechanics_reinitialise_at_damped_bumpstop_contacts() {
    use pneumetro_experiment::experiments::leak::failure_cases::{
        Failure, LeakScenario, failure_spec,
    };
    use pneumetro_vehicle::spec::BumpstopLawEntry;
    let mut spec = VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    )))
    .unwrap();
    for b in &mut spec.bumpstops {
        b.law = BumpstopLawEntry::Switched;
        b.damping_n_s_per_m = 20e3;
    }
    let leak = LeakScenario {
        failure: Failure::DeflatedBellows,
        ..Default::default()
    };
    let spec = failure_spec(&spec, &leak).unwrap();
    let sc = DqqScenario {
        rig_height_m: 0.0,
        t_end_s: 4.0,
        output_interval_s: 0.01,
        ramp: RampShape::Smooth,
        ..leak.car.clone()
    };
    let study = CosimStudy::new(&spec, &sc).unwrap();
    let reference = study.monolithic(1e-6).unwrap();
    let (r, stats) = study
        .cosimulated(&CosimOptions {
            exchange_interval_s: 1e-3,
            extrapolation: PortExtrapolation::Linear,
            rtol: 1e-6,
        })
        .unwrap();
    let (m, p) = (&stats.mechanics, &stats.pneumatics);
    println!("mechanics: {m}\npneumatics: {p}");
    assert!(m.restarts > 0, "the corner never touched its stop: {m}");
    assert_eq!((m.event_ic_failures, p.event_ic_failures), (0, 0));
    assert_eq!(p.restarts, 0, "{p}");
    assert_eq!(reference.event_ic_failures, 0);
    let d = deviation(&r.trajectory, &reference.trajectory);
    let roll_end = *reference.trajectory.roll_rad.last().unwrap();
    let p_fr = reference.trajectory.bellows_pressure_pa.last().unwrap()[1];
    println!(
        "roll at 4 s {roll_end:.3e} rad, front-right bellows {p_fr:.0} Pa; co-simulation deviation: roll {:.2e} rad, pressure {:.2e} Pa",
        d.roll_rad, d.bellows_pressure_pa
    );
    // the burst bellows sits at atmospheric pressure (101 325 Pa of the circuit file) ...
    assert!((p_fr - 101_325.0).abs() < 2e3, "front-right {p_fr} Pa");
    // ... the carbody rolls towards it, and the co-simulation follows within a few % of that
    assert!(roll_end.abs() > 1e-3, "roll {roll_end}");
    assert!(d.roll_rad < 0.05 * roll_end.abs(), "{d:?}");
}
