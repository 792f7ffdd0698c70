//! The reference metro car at 20 m/s over 100 m of ORE B176 low-level track (all four
//! irregularity components, `tracks/ore_b176_low_100m.toml`; the run of 156 m starts on the
//! fade-in and covers the full-amplitude stretch 50 … 150 m), with S1002/60E1 constraint
//! contact and linear air springs: simulated seconds per wall second (one core; best and median
//! of 5 identical runs), and the share of the residual spent in the wheel/rail contact
//! (4 constraints + 4 creep-force elements; best of 5 batches of 2000 evaluations each).
//! Run with `cargo bench -p pneumetro-wheelrail --bench car`.

use pneumetro_dae::{Bdf, Dae, SolverOptions, Tolerance};
use pneumetro_multibody::constraints::{ConstraintContext, ConstraintRows, MAX_ROW_TERMS, RowTerm};
use pneumetro_multibody::crba;
use pneumetro_multibody::forces::{ForceContext, WrenchSink};
use pneumetro_multibody::spatial::Force;
use pneumetro_multibody::track::Progression;
use pneumetro_track::Track;
use pneumetro_vehicle::contact::WheelRailContact;
use pneumetro_vehicle::equilibrium::{EquilibriumOptions, solve_equilibrium};
use pneumetro_vehicle::secondary::LinearAirSprings;
use pneumetro_vehicle::{BuildOptions, Vehicle, VehicleDae, VehicleSpec};
use pneumetro_wheelrail::contact::{ContactSettings, WheelsetContactModel};
use pneumetro_wheelrail::{
    CreepLaw, Fastsim, TractionBound, WheelsetGeometry, WheelsetGeometrySpec,
};
use std::hint::black_box;
use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

const SPEED: f64 = 20.0;
const R0: f64 = 0.42;
/// Repetitions of each timed run.
const REPEATS: usize = 5;

fn car(
    law: CreepLaw,
    geometry: Arc<WheelsetGeometry>,
    track: Arc<Track>,
    speed: f64,
) -> VehicleDae<LinearAirSprings> {
    let spec = VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/metro_linear.toml"
    )))
    .unwrap();
    let settings = ContactSettings {
        creep_law: law,
        ..ContactSettings::default()
    };
    let model = Arc::new(WheelsetContactModel::new(geometry, settings).unwrap());
    let vehicle = Vehicle::build(
        &spec,
        &BuildOptions {
            track: track.clone(),
            // from rest on the perfect start of the track (front wheelset at 0 m, where the
            // irregularities fade in) over the full-amplitude stretch 50 … 150 m
            progression: Progression::uniform(-6.0, speed),
            contact: Some(Arc::new(WheelRailContact {
                model,
                rails: track,
            })),
            ..Default::default()
        },
    )
    .unwrap();
    let sec = LinearAirSprings::from_vehicle(&vehicle).unwrap();
    VehicleDae::new(vehicle, sec)
}

/// Consistent initial state of `dae`: the static equilibrium of the same car standing (`rest`),
/// wheelsets spinning at V/r.
fn initial_state(
    dae: &VehicleDae<LinearAirSprings>,
    rest: &VehicleDae<LinearAirSprings>,
    r: f64,
) -> (Vec<f64>, Vec<f64>) {
    let eq = solve_equilibrium(rest, &EquilibriumOptions::default()).unwrap();
    let model = &dae.vehicle().model;
    let l = *dae.layout();
    let (mut y, mut yp) = (eq.y.clone(), eq.yp.clone());
    for k in 0..model.nv() {
        let n = model.tree().coordinate_name(k);
        if n.starts_with("wheelset") && n.ends_with(".ry") {
            y[l.v + k] = SPEED / r;
            yp[l.q + k] = SPEED / r;
        }
    }
    // v' from the force rows: r_v is linear in v' through the mass matrix
    let mut ws = dae.workspace();
    let mut res = vec![0.0; dae.dim()];
    dae.residual(0.0, &y, &yp, &mut ws, &mut res).unwrap();
    crba(model, &mut ws.data);
    let nv = model.nv();
    let rv = nalgebra::DVector::from_column_slice(&res[l.v..l.v + nv]);
    let dv = ws.data.mass_matrix.clone().lu().solve(&rv).unwrap();
    for k in 0..nv {
        yp[l.v + k] -= dv[k];
    }
    (y, yp)
}

/// Mean time of the contact part of one residual: the wheel/rail constraints and force
/// elements evaluated alternately on the kinematics of `y` and of a slightly moved state, so
/// that, as in a residual, each state's table lookups are computed by the first user and
/// shared with the second.
fn contact_time(
    dae: &VehicleDae<LinearAirSprings>,
    ws: &mut <VehicleDae<LinearAirSprings> as Dae>::Workspace,
    y: &[f64],
    yp: &[f64],
    n: usize,
) -> f64 {
    let model = &dae.vehicle().model;
    let l = *dae.layout();
    let mut res = vec![0.0; dae.dim()];
    let mut y_moved = y.to_vec();
    for q in &mut y_moved[l.q..l.q + model.nv()] {
        *q += 1e-7;
    }
    dae.residual(0.0, &y_moved, yp, ws, &mut res).unwrap();
    let kin_moved = ws.data.kin.clone();
    dae.residual(0.0, y, yp, ws, &mut res).unwrap();
    let kin_at_y = ws.data.kin.clone();
    let nc = model.nc();
    let lambda = y[l.lambda..l.lambda + nc].to_vec();
    let mut f_ext = vec![Force::ZERO; model.tree().len()];
    let mut value = vec![0.0; nc];
    let mut dt = vec![0.0; nc];
    let mut terms = vec![RowTerm::default(); nc * MAX_ROW_TERMS];
    let mut nterms = vec![0; nc];
    let modes: Vec<i8> = Vec::new();
    let t0 = Instant::now();
    for i in 0..n {
        let kin = if i % 2 == 0 { &kin_at_y } else { &kin_moved };
        let fctx = ForceContext {
            t: 0.0,
            model,
            kin,
            inputs: &ws.inputs,
            multipliers: &lambda,
            modes: &modes,
        };
        let mut sink = WrenchSink::new(kin, &mut f_ext);
        for f in model
            .forces()
            .iter()
            .filter(|f| f.name().ends_with(".wheel_rail"))
        {
            black_box(f.apply(&fctx, &mut sink)).ok();
        }
        let cctx = ConstraintContext { t: 0.0, model, kin };
        for (k, c) in model.constraints().iter().enumerate() {
            if !c.name().ends_with(".contact") {
                continue;
            }
            let r0 = model.constraint_row_offset(k);
            let mut rows = ConstraintRows::new(
                kin,
                &mut value[r0..r0 + 2],
                &mut dt[r0..r0 + 2],
                &mut terms[r0 * MAX_ROW_TERMS..(r0 + 2) * MAX_ROW_TERMS],
                &mut nterms[r0..r0 + 2],
            );
            black_box(c.eval(&cctx, &mut rows)).ok();
        }
    }
    t0.elapsed().as_secs_f64() / n as f64
}

fn main() {
    let track = Arc::new(
        Track::from_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tracks/ore_b176_low_100m.toml"
        ))
        .unwrap(),
    );
    let gspec = WheelsetGeometrySpec::s1002_60e1(R0);
    let geometry = Arc::new(WheelsetGeometry::build(&gspec).unwrap());
    let r = geometry.rigid_contact(0.0).left.rolling_radius_m;
    let fastsim = || CreepLaw::Fastsim(Fastsim::new(10, 10, TractionBound::Elliptic).unwrap());
    // (name, law, rtol, atol)
    let runs = [
        ("Polach", CreepLaw::Polach, 1e-3, 1e-5),
        ("FASTSIM 10 x 10", fastsim(), 1e-3, 1e-5),
        ("Kalker linear", CreepLaw::KalkerLinear, 1e-3, 1e-5),
        ("Polach", CreepLaw::Polach, 1e-4, 1e-6),
        ("FASTSIM 10 x 10", fastsim(), 1e-4, 1e-6),
    ];
    let t_end = 156.0 / SPEED;
    for (name, law, rtol, atol) in runs {
        let rest = car(law.clone(), geometry.clone(), track.clone(), 0.0);
        let dae = car(law, geometry.clone(), track.clone(), SPEED);
        let (y0, yp0) = initial_state(&dae, &rest, r);
        // The same deterministic run REPEATS times: the best wall time measures the code on a
        // shared machine, the median shows the spread.
        let mut walls = Vec::with_capacity(REPEATS);
        let mut last = None;
        for _ in 0..REPEATS {
            let mut solver = Bdf::new(
                &dae,
                SolverOptions::with_tolerances(rtol, Tolerance::Scalar(atol)),
            )
            .unwrap();
            solver.init(0.0, &y0, &yp0).unwrap();
            let wall = Instant::now();
            let outcome = solver.solve_to(t_end);
            let elapsed = wall.elapsed().as_secs_f64();
            if let Err(e) = outcome {
                println!(
                    "{name:16}: failed at t = {:.3} s after {elapsed:.2} s wall: {e}",
                    solver.t()
                );
                break;
            }
            walls.push(elapsed);
            last = Some(solver);
        }
        let Some(solver) = last.filter(|_| walls.len() == REPEATS) else {
            continue;
        };
        walls.sort_by(f64::total_cmp);
        let (best, median) = (walls[0], walls[REPEATS / 2]);
        println!(
            "{name:16} rtol {rtol:.0e} atol {atol:.0e}: {t_end:.1} s simulated in {best:.3} s wall (best of {REPEATS}; median {median:.3} s) → {:.1} × real time (median {:.1} ×); {}",
            t_end / best,
            t_end / median,
            solver.stats()
        );
        // share of the contact in one residual, at the final state
        let y = solver.y().to_vec();
        let yp = solver.yp().to_vec();
        let mut ws = dae.workspace();
        let mut res = vec![0.0; dae.dim()];
        // alternating between two nearby states, as Newton iterates do: every residual computes
        // its contact lookups once (none is left over from the previous call)
        let l = *dae.layout();
        let mut y_moved = y.clone();
        for q in &mut y_moved[l.q..l.q + dae.vehicle().model.nv()] {
            *q += 1e-7;
        }
        let n = 2000;
        let (mut t_res, mut t_contact) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..REPEATS {
            let t0 = Instant::now();
            for i in 0..n {
                let state = if i % 2 == 0 { &y } else { &y_moved };
                dae.residual(t_end, state, &yp, &mut ws, &mut res).unwrap();
            }
            t_res = t_res.min(t0.elapsed().as_secs_f64() / n as f64);
            t_contact = t_contact.min(contact_time(&dae, &mut ws, &y, &yp, n));
        }
        println!(
            "{:16}  residual {:.1} µs, of which wheel/rail contact {:.1} µs ({:.0} %)",
            "",
            1e6 * t_res,
            1e6 * t_contact,
            100.0 * t_contact / t_res
        );
    }
}
