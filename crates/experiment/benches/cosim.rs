//! Monolithic DAE against co-simulation (thesis §4.1.4: SIMPACK and Simulink exchanging z, ż,
//! the levers and the bellows forces every 1 ms), on the ΔQ/Q twist test of §4.2.1 with all
//! valves and h_eq = 0 (the thesis's run: 50 mm lift of the front-right rail from 5 s to 10 s,
//! 60 s simulated, during which the safety valves keep the car oscillating, Fig. 4.18; sampled
//! every 10 ms). Every run is compared with a monolithic reference at rtol 1e-8: largest
//! deviation of ΔQ/Q (over wheels and samples), carbody roll angle, bellows pressure and air
//! injected, and the wall time of the integration on one core.
//!
//! Run with `cargo bench -p pneumetro-experiment --bench cosim`.

use pneumetro_experiment::experiments::cosim_study::{CosimStudy, StudyRun, deviation};
use pneumetro_experiment::experiments::dqq::standing_car::DqqScenario;
use pneumetro_track::rig::RampShape;
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::cosim::{CosimOptions, PortExtrapolation};
use std::path::PathBuf;

fn main() {
    let path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../vehicles/metro_reference.toml"
    ));
    let spec = VehicleSpec::from_file(&path).expect("vehicle file");
    let sc = DqqScenario {
        heat_transfer_w_per_k: Some(0.0),
        t_end_s: 60.0,
        rig_start_s: 5.0,
        rig_end_s: 10.0,
        output_interval_s: 0.01,
        // smooth lift: the explicit exchange has no impact restart (CosimStudy::new)
        ramp: RampShape::Smooth,
        ..Default::default()
    };
    println!(
        "ΔQ/Q twist, {} (all valves, h_eq 0, lift {} mm over {}–{} s, {} s simulated)",
        path.display(),
        sc.rig_height_m * 1e3,
        sc.rig_start_s,
        sc.rig_end_s,
        sc.t_end_s
    );
    let study = CosimStudy::new(&spec, &sc).expect("standing car");
    let reference = study.monolithic(1e-8).expect("reference run");
    println!(
        "reference: monolithic rtol 1e-8, wall {:.2} s, {} steps, {} events ({} continuous, {} failed re-initialisations); ΔQ/Q max {:.4}, roll max {:.3} mrad, air injected {:.3e} kg",
        reference.wall_time_s,
        reference.steps,
        reference.events,
        reference.continuous_switches,
        reference.event_ic_failures,
        reference.trajectory.dqq_max(),
        reference.trajectory.roll_max_rad() * 1e3,
        reference
            .trajectory
            .air_injected_kg
            .last()
            .copied()
            .unwrap_or(f64::NAN)
    );
    println!(
        "{:<34} {:>9} {:>9} {:>11} {:>11} {:>10} {:>8} {:>9} {:>10}",
        "run",
        "wall s",
        "ΔQ/Q max",
        "err ΔQ/Q",
        "err roll",
        "err p Pa",
        "err air",
        "steps",
        "res evals"
    );
    println!(
        "{:<34} {:>9} {:>9} {:>11} {:>11} {:>10} {:>8} {:>9} {:>10}",
        "", "", "", "1", "rad", "Pa", "kg", "", ""
    );
    let row = |name: &str, r: &StudyRun| {
        let d = deviation(&r.trajectory, &reference.trajectory);
        println!(
            "{:<34} {:>9.2} {:>9.4} {:>11.2e} {:>11.2e} {:>10.1} {:>8.1e} {:>9} {:>10}",
            name,
            r.wall_time_s,
            r.trajectory.dqq_max(),
            d.dqq,
            d.roll_rad,
            d.bellows_pressure_pa,
            d.air_injected_kg,
            r.steps,
            r.residual_evals
        );
    };
    for rtol in [1e-4, 1e-6] {
        let r = study.monolithic(rtol).expect("monolithic run");
        row(&format!("monolithic rtol {rtol:.0e}"), &r);
    }
    let cases = [
        (1e-4, PortExtrapolation::Linear, 1e-4),
        (1e-3, PortExtrapolation::Linear, 1e-4),
        (5e-3, PortExtrapolation::Linear, 1e-4),
        (1e-3, PortExtrapolation::Hold, 1e-4),
    ];
    for (h, extrapolation, rtol) in cases {
        let opts = CosimOptions {
            exchange_interval_s: h,
            extrapolation,
            rtol,
        };
        let (r, stats) = study.cosimulated(&opts).expect("co-simulation");
        let hold = match extrapolation {
            PortExtrapolation::Hold => "hold",
            PortExtrapolation::Linear => "linear",
        };
        row(
            &format!("co-sim H {:.1} ms {hold} rtol {rtol:.0e}", h * 1e3),
            &r,
        );
        println!(
            "{:<34} mechanics {} steps, {} Jacobians; pneumatics {} steps, {} Jacobians, {} events ({} continuous, {} failed re-initialisations)",
            "",
            stats.mechanics.steps,
            stats.mechanics.jacobian_evals,
            stats.pneumatics.steps,
            stats.pneumatics.jacobian_evals,
            stats.pneumatics.events,
            stats.pneumatics.continuous_switches,
            stats.pneumatics.event_ic_failures
        );
    }
}
