//! Real-time factor (simulated seconds per wall second, one core) of every full-car scenario
//! on the reference car (`vehicles/metro_reference.toml`) with the scenario defaults, and the
//! result each one reports, to check that a speed change leaves the results alone:
//!
//! - ΔQ/Q twist test (thesis §4.2.1), all valves and no valves, 60 s: ΔQ/Q max;
//! - one leak point (§4.3.5, C = 1e-9 m³/(s·Pa), 120 s): unloading of the leaking corner;
//! - loading/unloading in station (§4.2.3, 180 s, h_eq = 10 W/K): air injected;
//! - curve R 100 m at 10 m/s (§4.2.2, valves, h_eq = 10 W/K): roll angle and air injected;
//! - comfort on the ORE low-level track at 20 m/s with FASTSIM (§4.2.4, 105 s): a_w z centre.
//!
//! Targets (issue 6): ≥ 50× for comfort at 20 m/s, ≥ 100× for the others.
//!
//! Baseline before the tolerance change of the standing car (commit 493569e, one core of the
//! 2-core CI machine, shared): dqq all valves 3.6×, no valves 15×; leak 2–5×; loading 60–130×;
//! curve 27–37×; comfort 20 m/s 7–10×.
//!
//! Standing car (dqq, leak; `DqqScenario`): at rtol 1e-5 the local error test was spent on the
//! wheelset pitch and longitudinal velocities and the bogie velocities, all near zero at rest,
//! so their absolute tolerance of 1e-8 m/s alone set 4–7 ms steps for the whole run. With the
//! running car's mechanical tolerances (1e-6 m, m/s; 1e-4 m/s on the wheelset velocities;
//! 1e-3 N on the multipliers), the Jacobian kept across the valve events and the valve
//! switches keeping the BDF history (`EventAction::ContinueSwitched`), measured on the same
//! shared machine, before (commit 1375557) → after: dqq all valves 27.5× → 54.3× (15 709 →
//! 5824 steps, 505 → 312 Jacobians, 126 → 72 error-test failures), ΔQ/Q max 0.4219 both; no
//! valves 59.7× → 195× (8569 → 1662 steps), ΔQ/Q max 0.1581 → 0.1580; leak 450× → 682×
//! (3143 → 2056 steps), unloading 0.0126 both. Then the √Δp laws regularised below 40 Pa
//! instead of 10 Pa for the standing car (`DqqScenario::orifice_dp_small_pa`; 10 Pa is the
//! 9 mm orifice's pressure drop at Re 4000, 40 Pa a numerical choice): Newton failures on the
//! square-root branch of the bellows–tank orifices 52 → 9, Jacobians 312 → 130; dqq all
//! valves 121× (ΔQ/Q max 0.4217), no valves 281× (0.1581), leak 2036× (unloading 0.0126),
//! same machine a few minutes later. The standing car stays at rtol 1e-5: at 1e-4 the step
//! count falls by 10–20 % only (the absolute tolerances of the velocities set it) and Newton
//! fails on the √Δp branch unless the regularisation is ≥ 100 Pa (all valves at 1e-4:
//! 10 Pa 4.5×, 3360 convergence failures; 100 Pa 87×). `--example dqq_solver_study` runs one
//! case with a chosen rtol, regularisation and tolerance and prints the wall-time split.
//! The standing car's coordinates now have an absolute tolerance of 1e-7 (1e-6 let the
//! pneumatic H2 twist depend on the output grid, test
//! `pneumatic_h2_twist_does_not_depend_on_the_output_grid`), its velocities 1e-6
//! (`velocity_atol_factor`; all at 1e-7: dqq all valves 77–94×, 12 386 steps). Runs on the
//! 2-core machine with nothing else running: dqq all valves 122–157× (5151 steps, ΔQ/Q max
//! 0.4218), no valves 549–587×, leak 1400–1500×, loading 352–362×, curve with valves
//! 139–141×, comfort 20 m/s 46.5–52.9×, comfort 10 m/s 27.5–36.5×.
//!
//! Running car (curve, comfort): each run also prints the wall-time split (residual,
//! Jacobian, LU factor and solve, events with their re-initialisation) and the unknowns with
//! the largest share of the local error. Before the wheelset-velocity tolerance and the
//! Jacobian kept across events (same machine, same load, back to back): comfort 10.7×
//! (80 685 steps, 1627 Jacobians, 126 200 FD residuals), curve 68×; after: comfort 20.3×
//! (47 706 steps, 845 Jacobians, 48 000 FD residuals), curve 130×; a_w, roll and air the same
//! to four digits.
//!
//! Each running-car run also prints how often each root function fired. On the comfort run
//! all 730 events (105 s at 20 m/s; 590 at 10 m/s) are the levelling-valve dead-band edges
//! (lever ±3 mm), front valves about twice as often as rear ones: the secondary suspension
//! stroke excited by the track irregularities crosses the dead band. Every event restarted
//! the integrator at order 1 and its consistent re-initialisation failed (730 of 730, then
//! ignored). The flow of a valve is zero at its dead-band edge (the switch is C0), so the
//! switches now keep the BDF history (`EventAction::ContinueSwitched`); the root search also
//! no longer evaluates the roots at every output time, and FASTSIM and the Hertz shape do
//! less work for the same bits. Measured back to back with `-- baseline comfort curve
//! loading` (`[restart]` = a restart at every valve switch as before; it has the other
//! changes) on the shared 2-core machine under a load average of 5–6, so the absolute factors
//! are low and vary by ±30 % between runs:
//!
//! - comfort 20 m/s: 14.7× → 33.6× (7.13 → 3.13 s; 47 600 → 29 112 steps, 7521 → 301 LU,
//!   846 → 80 Jacobians); a_w z centre/front/rear 0.0570/0.0966/0.0628 m/s² in both, as main;
//!   root evaluations 75 623 (main) → 54 719 → 36 397;
//! - comfort 10 m/s: 12.3× → 18.1× (592 Jacobians after 166 Newton failures remain); a_w z
//!   centre 0.0216 in both, rear 0.0374 → 0.0375;
//! - curve (4 events): 66× → 69×, roll 0.0140 rad and air 0.0181 kg in both;
//! - loading (81 events): 153× → 160×, air injected 0.3147 kg in both.
//!
//! Comfort speed. FASTSIM's strip loop runs on bounds-free lanes with the pressure shape
//! stored element-major (same bits), and each wheelset's contact memo keeps the creep forces
//! of every zone with their inputs (a finite-difference Jacobian column that moves another
//! body leaves the inputs bit for bit the same); then the √Δp laws regularised below 40 Pa
//! on the running car too (`TrackRunScenario::orifice_dp_small_pa`: the 165 Newton failures
//! at 10 m/s were the square-root branch of the bellows–tank orifices, convergence rate ≈ 1
//! on the bogie vertical and roll velocities with a fresh Jacobian, most in the first 2 s
//! while the irregularities fade in), and the bogie velocities at 1e-5
//! (`TrackRunScenario::bogie_rate_atol_factor`, they held 64 % of the error sums). The
//! contact geometry was already tabulated on the running-car path (bilinear lookup,
//! `ContactTable::lookup`); the online search runs only while the tables are built, before
//! the timed integration (test `contact_table` compares the two). Back to back on one core
//! (`taskset -c 1`) of the shared 2-core machine under a load average of about 3, main
//! (commit a5f9448) → this, two rounds:
//!
//! - comfort 20 m/s: 51.7× → 60.1× and 41.7× → 49.3× (29 112 → 25 439 steps, 80 → 26
//!   Jacobians, 17 → 0 Newton failures); a_w z centre/front/rear 0.05701/0.09659/0.06280 →
//!   0.05700/0.09658/0.06280 m/s²;
//! - comfort 10 m/s: 35.4× → 62.3× and 34.3× → 43.9× (592 → 108 Jacobians, 165 → 0 Newton
//!   failures); a_w z 0.02157/0.03362/0.03745 → 0.02157/0.03360/0.03744 m/s²;
//! - curve R 100 m with valves, h_eq 10: 124–130× → 177–204× (4450 → 3349 steps); roll max
//!   0.01401 rad both, air injected 0.01813 → 0.01812 kg.
//!
//! A third round at a load average of 1.4: comfort 20 m/s 43.9× → 64.9×, 10 m/s 33.5× →
//! 56.4×. With the FASTSIM changes alone (same steps, same bits) comfort 20 m/s went
//! 35–37× → 45–48× on the same loaded core.
//!
//! The comfort run samples its floor sensors at 200 Hz and the full result rows (every force
//! element, FASTSIM included, and the circuit log) every 0.05 s
//! (`TrackRunScenario::sensor_interval_s`); the integrator stops at the same times and the
//! a_w are the same bits. `baseline` also runs comfort with full rows at 200 Hz. Back to back
//! on one core of the idle 2-core machine, three rounds (full rows → sensors only): 20 m/s
//! 35.8 → 41.1×, 38.7 → 37.4×, 43.3 → 43.0×; 10 m/s 32.4 → 35.1×, 37.9 → 38.3×, 33.4 → 45.8×:
//! no difference beyond the ±20 % spread of repeated runs, so the recording is not where the
//! time goes. The same binary gave 56–76× at 20 m/s half an hour earlier and 37–43× in these
//! rounds, with nothing else running on the machine: the host's speed, not the code, sets
//! whether 50× is met, and only same-run ratios compare builds. This build against the one
//! before the FASTSIM, regularisation and tolerance changes, alternated on the same core,
//! two rounds each: comfort 20 m/s 28.6/26.6 → 37.6/40.7× (×1.42), 10 m/s 18.3/18.4 →
//! 34.6/38.7× (×2.0), curve 76.5/73.9 → 110.6/103.1× (×1.43); ΔQ/Q, leak and loading the
//! same within 5 % (dqq all valves 71.7/71.1 → 68.2/68.2×, no valves 266/268 → 255/285×,
//! leak 671/691 → 667/696×, loading 199/205 → 182/200×).

//! ΔQ/Q all valves, where the work goes and Newton iterations (`--example dqq_solver_study`
//! prints the split below per 5 s of simulated time, with the root firings). Profile of the
//! 60 s all-valves run on main (commit 262bacd; 5972 steps, 25 298 residuals of which 12 500
//! in 125 finite-difference Jacobians of 100 colours, 311 LU, 7309 root evaluations, 134
//! valve switches: front-left safety valve 20, rear-right safety valve 65, front differential
//! valve 36, rear 9, one per levelling-valve edge), callgrind Ir of the integration
//! (`DqqSetup::run`, 4.27 G; the set-up, mostly the contact-geometry tables, is another
//! 3.6 G): residuals of the Newton iteration 31 %, finite-difference Jacobians 27 %, LU
//! solves 18 %, LU factorisations 11 %, root search 6 %, recording of the 600 samples 1 %;
//! inside a residual (95 k Ir) the multibody and wheel/rail part dominates and the circuit
//! (`Circuit::residual`) takes 7 %, so the circuit's arithmetic is not where the valves cost.
//! The steps go to 10–30 s (3940 of the 5972, 4–5 ms each), while the front-left corner
//! performs the safety-valve relaxation cycle (lever −5 → −16 mm, period ≈ 1.4 s, wheel
//! load 22–25 kN): there the front bogie's longitudinal velocity holds 50–77 % of the error
//! sums. The car rolls at about 0.9 mm/s (bogie and wheelsets, wheelset spin 2e-3 rad/s: pure
//! rolling meets no creep force at rest) and the front bogie rings longitudinally against its
//! wheelsets at ±5e-5 m/s (period 20–40 ms), a lightly damped mode the integrator resolves;
//! without safety valves these 20 s take 944 steps instead of 3940. Loosening the
//! tolerances of that mode does not pay: bogie velocities at 1e-5 m/s give 17 % fewer steps
//! but 14 % more Jacobians; longitudinal and spin velocities at 1e-4 with their coordinates
//! at 1e-6 or 1e-5 fail Newton 30–52 times and need more Jacobians (the wheelset spin
//! velocities take over the error test). What the valves do cost directly is one model
//! Jacobian per switch: after a switch the kept matrix lacks the opened element's terms and
//! Newton's 4 corrections did not reach the tolerance, so the step was retried with a fresh
//! Jacobian. With 8 corrections (`DqqScenario::max_newton_iters`; same convergence test),
//! alternated on one core (`-- baseline dqq leak`, `[4 Newton]` = before), load average 2.2:
//!
//! - dqq all valves: 73.4× → 88.0× (0.82 → 0.68 s; 5972 → 5792 steps, 125 → 67 Jacobians,
//!   12 500 → 6700 FD residuals, 311 → 249 LU); ΔQ/Q max 0.42176 → 0.42172; integration
//!   callgrind Ir 4.27 G → 3.56 G (−17 %); the example binaries of the two builds alternated
//!   three times under a load average of 3.4: integration 1.02/1.04/1.16 s → 1.00/0.79/0.94 s;
//! - dqq no valves: 253× → 309× (31 → 26 Jacobians, 6299 → 6014 residuals); ΔQ/Q max 0.15809
//!   both;
//! - leak C = 1e-9: the same counters (2 Jacobians), unloading 0.01261 both.
//!
//! The target of 100× with all valves in the host's slow state is not reached by this: the
//! remaining cost is the 10–30 s ringing of the rolling car (steps) and the Jacobians' 100
//! colours, where a DSATUR colouring of the same pattern (n 128, nnz 2376, densest row 50)
//! needs 50.
//!
//! Running-car residual. Where the instructions of a comfort run go (callgrind, `--example
//! comfort_profile -- 20`: 20 m/s, 5 s warm-up + 20 s, 6080 steps, 13 049 residual evaluations
//! of which 700 for finite-difference columns, 7981 root evaluations; Ir of the integration
//! loop `run_with_sensors`, set-up excluded): residual 49 %, LU solves 23 %, root functions
//! 8 %, recording (sensor samples, result rows) 7 %, Jacobian assembly and LU factorisations
//! 4 %, the integrator's own work 9 %. Inside the residual (125.8 k Ir per call): wheel/rail
//! 48 % (FASTSIM 22 %, contact-table lookup and two-point blend 7 %, constraint rows 7 %,
//! normal loads, creepages and frames 12 %), forward kinematics 22 % (track sampling and
//! track-frame kinematics 5 %, Cardan rotations 8 %), RNEA 7 %, bushings 7 %, probes 2.5 %,
//! air-spring ports and bumpstops 3 %, GGL terms 3 %, circuit and assembly 4 %. The
//! finite-difference columns are 5 % of the residual calls, so a partial residual for them
//! would gain little; FASTSIM is already tight (about 420 ns per call on this host, `cargo run
//! --release -p pneumetro-wheelrail --example fastsim_timing`; skipping its slip scale in
//! adhesion, same bits, was slower because the strip loop stops vectorising). Changes, all the
//! same bits (the fingerprint of every floor sample printed by `comfort_profile`, 20 m/s over
//! 25 s and 10 m/s over 105 s, and every solver counter and result of dqq, leak, loading and
//! curve in this bench are identical to the previous build, commit 262bacd): one sine and
//! cosine per Cardan angle for the rotation, E(a) and Ė ȧ (`RotationSequence::kinematics`); the
//! track frame of each track-following body memoised on the abscissa's bits (Newton iterations
//! and roots at t_n share the time: about half the samples hit); root functions on the
//! kinematics of the bellows and lever bodies only (`forward_kinematics_of`,
//! `Tree::kinematic_support`: no wheelsets); floor-sensor samples on the sensor bodies only,
//! without the ports; joint subspaces written straight into the workspace. Callgrind Ir,
//! 262bacd → this: integration loop 3318.6 M → 2893.3 M (−12.8 %), residual 125.8 k →
//! 116.0 k per call (−7.8 %), kinematics 749.7 M → 338.3 M, root functions 260.9 M → 98.1 M.
//! Alternated on one core (`taskset -c 1`, `-- comfort`, three rounds, the host in its fast
//! state): comfort 20 m/s 68.1/67.5/83.2× → 71.8/83.5/87.2×, 10 m/s 67.5/73.3/80.8× →
//! 78.7/81.7/88.4× (×1.05–1.24, mean ×1.12), and two rounds a few minutes later with the host
//! in its slow state (load average 3): 20 m/s 35.1/37.1× → 44.2/44.0×, 10 m/s 29.1/37.3× →
//! 44.2/39.6× (×1.06–1.52); the wall-time split's "rest" (sensors, roots) 0.29–0.38 s →
//! 0.18–0.25 s (fast), 0.59–0.78 s → 0.35–0.43 s (slow). 50× at 20 m/s holds in the fast state
//! only. a_w z 20 m/s 0.05700/0.09659/0.06280, 10 m/s 0.02157/0.03360/0.03744 m/s² in both.
//! What remains is spread thin: FASTSIM and the LU solves (crates/dae) are the two largest
//! single items.
//!
//! BDF cost per step (`crates/dae`, the running car's and the vehicle runs' solver options).
//! Each run's stats now also print the accepted steps per order, the step-size increases (and
//! how many the growth cap η_max = 2 limited), decreases, steps cut by a stop time, outputs
//! interpolated and Newton retries with a fresh matrix. Comfort 20 m/s on main (commit
//! 262bacd): 25 644 steps, 92 % at order 5 (10 m/s: 34 %), 52 008 residuals = 2.03 Newton
//! iterations per step (the rate-factor floor 1 accepted a first correction only below 0.1),
//! 36 Jacobians, 145 LU for 52 008 solves, 33 161 root evaluations; the step grew 153 times,
//! always at the cap, and shrank 268 times; the 21 000 sensor stops (200 Hz) cut no step
//! (`solve_to` steps past them and interpolates, IDA_NORMAL; only the ΔQ/Q ramp corners are
//! stop times, 13 cuts). Callgrind on comfort 10 m/s (whole bench process 20.8 G
//! instructions): integrator 13.8 G, of which residuals 6.9 G, triangular solves 3.2 G (faer's
//! simplicial LU, its own choice for n = 128 with 2376 non-zeros and L + U ≈ 4650: 61 000
//! instructions per solve; forced supernodal, the solves took 0.29 → 0.40 s), matrix
//! refreshes 1.4 G (finite differences 0.8 G, numeric LU 0.6 G), root functions 1.1 G, the
//! integrator's own vector work 0.7 G. Changes: the simplicial factors copied once per
//! factorisation and solved by plain column sweeps (same bits: same counters and a_w; 44 000
//! instructions per solve); the running car with IDA's Newton test, no floor on the rate
//! factor (20 m/s: 52 008 → 41 055 residuals for 25 644 → 28 986 steps, order 5 on 51 % of
//! them); every vehicle run with `recombine_before_new_jacobian` (a Newton failure with a
//! matrix of an older c_j first retries with the stored parts re-combined: ΔQ/Q all valves
//! 12 798 + 12 500 FD → 11 908 + 9900 FD residuals, loading 35 138 + 23 040 → 35 096 +
//! 17 760). Callgrind, main (with the counters) → this: comfort 20 + 10 m/s integrator
//! 26.83 → 21.18 G instructions (−21 %), whole runs 28.62 → 22.98 G; ΔQ/Q all + no valves
//! 5.29 → 4.67 G (−12 %). Alternated on one core (`taskset -c 1`) of the 2-core machine in its
//! slow state, two rounds: comfort 20 m/s 37.0/36.6 → 49.3/48.2×, 10 m/s 34.3/36.9 →
//! 41.4/45.2×, dqq all valves 72.7/73.3 → 79.2/74.8×, no valves 277/271 → 235/292× (comfort
//! 20 m/s ×1.32, 10 m/s ×1.22, ΔQ/Q within the spread). Results main → this: comfort 20 m/s a_w z 0.05700/0.09659/0.06280 →
//! 0.05699/0.09656/0.06281 m/s², 10 m/s 0.02157/0.03360/0.03744 → 0.02157/0.03361/0.03743;
//! ΔQ/Q max all valves 0.4218 → 0.4217, no valves 0.1581 both; curve roll max 0.01401 rad and
//! air 0.01812 kg both; leak unloading 0.0126 both; loading air 0.3147 kg both.

//! The y' pass of the split finite-difference Jacobian coloured on the structure of dF/dy'
//! alone (`Dae::derivative_pattern`: q' on the kinematic rows, each branch's mass matrix on the
//! dynamic rows, the circuit's own y'; test `derivative_pattern` checks on five circuit families
//! that no residual row outside it moves with y'): 6 colours instead of 50, so 56 instead of
//! 100 residuals per model Jacobian. Same steps, Jacobians and results to the printed digits;
//! dqq all valves 6400 → 3584 FD residuals, no valves 1200 → 672, loading 17 760 → 10 212;
//! alternated on one core, two rounds: dqq all valves 207.5/192.7× → 226.6/208.3×, loading
//! 462.9/407.9× → 449.9/470.1×, comfort (36 Jacobians) unchanged within the spread.
//! All of this session's changes together (this build against commit 262bacd, alternated,
//! four rounds, the host between its two speed states): comfort 20 m/s 74.5/61.6/64.4/74.9× →
//! 101.9/109.2/105.3/91.2× (×1.22–1.77), 10 m/s 72.7/64.6/64.5/69.2× → 98.4/86.1/84.7/93.9×,
//! dqq all valves 110.1/113.1/137.3/118.7× → 196.3/197.8/181.2/183.8× (×1.32–1.78), the
//! default study with 2 jobs 37.7 → 23.3 s (the contact tables built once per process).

//! `cargo bench -p pneumetro-experiment --bench scenario_speed` runs everything (a few minutes);
//! name parts to run only those: `-- dqq leak loading curve comfort` (`comfort` also runs
//! 10 m/s, `comfort10` only that), and add `baseline` to run loading, curve and comfort first
//! with a restart at every valve switch, and dqq and leak first with 4 Newton iterations per
//! step.

use pneumetro_experiment::contract::NullSink;
use pneumetro_experiment::experiments::comfort::floor_sensors::{ComfortRunScenario, run_comfort};
use pneumetro_experiment::experiments::curve::curve_metrics::{CurveScenario, run_curve};
use pneumetro_experiment::experiments::dqq::standing_car::{DqqScenario, DqqSetup};
use pneumetro_experiment::experiments::leak::failure_cases::{LeakScenario, run_leak};
use pneumetro_experiment::experiments::loading::passenger_load::{LoadingScenario, run_loading};
use pneumetro_vehicle::VehicleSpec;
use pneumetro_vehicle::spec::CircuitEdits;
use std::path::Path;
use std::sync::Arc;

fn root(p: &str) -> String {
    format!("{}/../../{p}", env!("CARGO_MANIFEST_DIR"))
}

fn line(name: &str, simulated_s: f64, wall_s: f64, result: &str, stats: &impl std::fmt::Display) {
    println!(
        "{name:28} {:8.1} × real time ({simulated_s:.0} s in {wall_s:.2} s); {result}; {stats}",
        simulated_s / wall_s
    );
}

/// The wall-time split of a running-car run and the unknowns with the largest share of the
/// local error sums (those that set the step size).
fn profile(r: &pneumetro_experiment::experiments::running_car::TrackRunResult) {
    let p = &r.profile;
    let timed = p.residual_s + p.jacobian_s + p.lu_factor_s + p.lu_solve_s + p.events_s;
    println!(
        "    split: {p} | rest {:.2} s (of {:.2} s)",
        r.wall_time_s - timed,
        r.wall_time_s
    );
    let worst: Vec<String> = p
        .worst_error_components(12)
        .into_iter()
        .map(|(i, f)| {
            let name = r.unknown_names.get(i).map(String::as_str).unwrap_or("?");
            format!("{name} {:.1} %", 100.0 * f)
        })
        .collect();
    println!("    error test spent on: {}", worst.join(", "));
    let firings: Vec<String> = r
        .root_firings()
        .into_iter()
        .map(|(name, n)| format!("{name} {n}"))
        .collect();
    println!("    root firings: {}", firings.join(", "));
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let want = |p: &str| args.is_empty() || args.iter().any(|a| a == p);
    let spec = VehicleSpec::from_file(Path::new(&root("vehicles/metro_reference.toml")))
        .expect("reference vehicle");
    // `baseline`: the standing car (dqq, leak) also runs first with IDA's 4 Newton iterations
    // per step (the behaviour before `DqqScenario::max_newton_iters`)
    let baseline = args.iter().any(|a| a == "baseline");
    let newton_variants: &[(Option<usize>, &str)] = if baseline {
        &[(Some(4), " [4 Newton]"), (None, "")]
    } else {
        &[(None, "")]
    };
    if want("dqq") {
        for (label, circuit, reference) in [
            ("dqq all valves", CircuitEdits::default(), 0.422),
            ("dqq no valves", CircuitEdits::no_valves(), 0.158),
        ] {
            for &(iters, tag) in newton_variants {
                let mut sc = DqqScenario {
                    circuit: circuit.clone(),
                    ..Default::default()
                };
                sc.solver.max_newton_iters = iters.unwrap_or(sc.solver.max_newton_iters);
                let label = format!("{label}{tag}");
                match DqqSetup::new(&spec, &sc).and_then(|s| s.run(&mut NullSink)) {
                    Ok(r) => line(
                        &label,
                        r.t_end_s,
                        r.wall_time_s,
                        &format!("ΔQ/Q max {:.5} (main: {reference})", r.dqq_max),
                        &r.stats,
                    ),
                    Err(e) => println!("{label}: failed: {e}"),
                }
            }
        }
    }
    if want("leak") {
        for &(iters, tag) in newton_variants {
            let mut sc = LeakScenario::default();
            if let Some(n) = iters {
                sc.car.solver.max_newton_iters = n;
            }
            let label = format!("leak C = 1e-9{tag}");
            match run_leak(&spec, &sc) {
                Ok(p) => line(
                    &label,
                    p.run.t_end_s,
                    p.run.wall_time_s,
                    &format!("unloading {:.5}, regime {:?}", p.unloading, p.regime),
                    &p.run.stats,
                ),
                Err(e) => println!("{label}: failed: {e}"),
            }
        }
    }
    // `baseline`: each of loading, curve and comfort also runs first with a restart of the
    // integrator at every valve switch (the behaviour before `EventAction::ContinueSwitched`)
    let variants: &[(bool, &str)] = if baseline {
        &[(true, " [restart]"), (false, "")]
    } else {
        &[(false, "")]
    };
    if want("loading") {
        for &(restart, tag) in variants {
            let mut sc = LoadingScenario {
                heat_transfer_w_per_k: Some(10.0),
                ..Default::default()
            };
            sc.solver.restart_on_valve_switches = restart;
            match run_loading(&spec, &sc) {
                Ok(r) => line(
                    &format!("loading h_eq 10{tag}"),
                    r.times.last().copied().unwrap_or(0.0),
                    r.wall_time_s,
                    &format!("air injected {:.4} kg", r.air_injected_kg),
                    &r.stats,
                ),
                Err(e) => println!("loading: failed: {e}"),
            }
        }
    }
    if want("curve") {
        let track = Arc::new(
            pneumetro_track::Track::from_file(root("tracks/thesis_curve_r100.toml"))
                .expect("curve track"),
        );
        for &(restart, tag) in variants {
            let mut sc = CurveScenario::thesis(track.clone());
            sc.run.heat_transfer_w_per_k = Some(10.0);
            sc.run.restart_on_valve_switches = restart;
            match run_curve(&spec, &sc) {
                Ok((s, r)) => {
                    line(
                        &format!("curve R100 valves h_eq 10{tag}"),
                        sc.run.t_end_s,
                        r.wall_time_s,
                        &format!(
                            "roll max {:.5} rad, air injected {:.5} kg (main: 0.0140 rad, 0.0181 kg)",
                            s.roll_angle_max_rad, s.air_injected_kg
                        ),
                        &r.stats,
                    );
                    profile(&r);
                }
                Err(e) => println!("curve: failed: {e}"),
            }
        }
    }
    for (part, speed, reference) in [
        (
            "comfort",
            20.0,
            "main: centre 0.0570, front 0.0966, rear 0.0628",
        ),
        ("comfort10", 10.0, "main: centre 0.0216"),
    ] {
        if !(want(part) || (part == "comfort10" && args.iter().any(|a| a == "comfort"))) {
            continue;
        }
        let track = Arc::new(
            pneumetro_track::Track::from_file(root("tracks/thesis_comfort_ore_low.toml"))
                .expect("comfort track"),
        );
        // with `baseline`, also the full result rows at the sensors' 200 Hz (every force
        // element and the circuit log at each sensor time, as before `sensor_interval_s`)
        let comfort_variants: Vec<(bool, bool, &str)> = variants
            .iter()
            .map(|&(restart, tag)| (restart, false, tag))
            .chain((variants.len() > 1).then_some((false, true, " [full rows 200 Hz]")))
            .collect();
        for &(restart, full_rows, tag) in &comfort_variants {
            let mut sc = ComfortRunScenario::thesis(track.clone(), speed, 100.0);
            sc.run.restart_on_valve_switches = restart;
            if full_rows {
                sc.run.output_interval_s = 1.0 / 200.0;
                sc.run.sensor_interval_s = None;
            }
            match run_comfort(&spec, &sc) {
                Ok((series, r)) => {
                    let options = pneumetro_comfort::metrics::EvaluationOptions {
                        warm_up_s: sc.warm_up_s,
                        ..Default::default()
                    };
                    let g = spec.gravity_m_per_s2;
                    let aw: Vec<String> = series
                        .iter()
                        .map(|s| {
                            let z: Vec<f64> = s.xyz_m_per_s2[2].iter().map(|a| a - g).collect();
                            let a = pneumetro_comfort::metrics::evaluate_axis(
                                "floor",
                                &z,
                                sc.sample_rate_hz(),
                                pneumetro_comfort::Weighting::Wk,
                                &options,
                            )
                            .map(|m| m.a_w_m_s2)
                            .unwrap_or(f64::NAN);
                            format!("{} {a:.5}", s.name)
                        })
                        .collect();
                    line(
                        &format!("comfort {speed} m/s FASTSIM{tag}"),
                        sc.run.t_end_s,
                        r.wall_time_s,
                        &format!("a_w z (Wk) {} m/s² ({reference})", aw.join(", ")),
                        &r.stats,
                    );
                    profile(&r);
                }
                Err(e) => println!("comfort: failed: {e}"),
            }
        }
    }
}
