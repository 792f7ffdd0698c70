//! The co-simulation (mechanics and pneumatics integrated apart, exchanging every H) converges
//! toward the monolithic solution as H shrinks: an explicit zero-order-hold coupling is first
//! order in H, so the deviation from a tight-tolerance monolithic reference must fall from
//! H = 5 ms to H = 1 ms (thesis §4.1.4 uses 1 ms). Short ΔQ/Q twist (thesis §4.2.1, all valves,
//! h_eq 0): a 50 mm lift over 1 s, so that the levelling valves and the coupling work.

use pneumetro_track::rig::RampShape;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::cosim::study::{CosimStudy, deviation};
use pneumetro_vehicle::cosim::{CosimOptions, PortExtrapolation};
use pneumetro_vehicle::dqq::DqqScenario;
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
