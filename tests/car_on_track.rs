//! The reference metro car standing on the rails (constraint contact): the wheel loads sum to
//! the weight; on the twist rig of thesis §4.2.1 (right rail under the front bogie raised by up
//! to 50 mm) the loads of the unloaded wheels fall monotonically with the twist.

use pneumetro_dae::Dae;
use pneumetro_multibody::track::Progression;
use pneumetro_multibody::{NewtonOptions, force_element_outputs, newton_solve};
use pneumetro_track::Track;
use pneumetro_vehicle::contact::WheelRailContact;
use pneumetro_vehicle::equilibrium::{EquilibriumOptions, solve_equilibrium};
use pneumetro_vehicle::secondary::LinearAirSprings;
use pneumetro_vehicle::{BuildOptions, Vehicle, VehicleDae, VehicleSpec};
use pneumetro_wheelrail::contact::{ContactSettings, WheelsetContactModel};
use pneumetro_wheelrail::{WheelsetGeometry, WheelsetGeometrySpec};
use std::path::Path;
use std::sync::Arc;

fn spec() -> VehicleSpec {
    VehicleSpec::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/metro_linear.toml"
    )))
    .unwrap()
}

/// The car at rest on `track` at abscissa 15 m, with S1002 wheels (r0 = 0.42 m, as in the
/// vehicle file) on 60E1 rails at 1:40.
fn car_on(track: Arc<Track>) -> VehicleDae<LinearAirSprings> {
    let geometry =
        Arc::new(WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(0.42)).unwrap());
    let model = Arc::new(WheelsetContactModel::new(geometry, ContactSettings::default()).unwrap());
    let vehicle = Vehicle::build(
        &spec(),
        &BuildOptions {
            track: track.clone(),
            progression: Progression::stationary(15.0),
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

/// Static state of the car on the rails at time `t`: Newton on every coordinate and multiplier
/// except the wheelsets' tangential coordinates — longitudinal and lateral position, yaw and
/// spin — which stay where they are: a standing wheelset is held by friction, which the creep
/// laws (forces of slip velocities) do not give at rest; without it a wheelset on the rig's
/// inclined rail pair slides to the low rail. The air-spring preloads stay at their level-track
/// values. Starts from `y` (updated).
struct Statics {
    unknown_q: Vec<usize>,
    contact: WheelsetContactModel,
}

impl Statics {
    fn new(dae: &VehicleDae<LinearAirSprings>) -> Self {
        let tree = dae.vehicle().model.tree();
        let unknown_q = (0..dae.vehicle().model.nv())
            .filter(|&k| {
                let n = tree.coordinate_name(k);
                !(n.starts_with("wheelset")
                    && (n.ends_with(".x")
                        || n.ends_with(".y")
                        || n.ends_with(".rz")
                        || n.ends_with(".ry")))
            })
            .collect();
        let geometry =
            Arc::new(WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(0.42)).unwrap());
        Self {
            unknown_q,
            contact: WheelsetContactModel::new(geometry, ContactSettings::default()).unwrap(),
        }
    }

    /// Puts every wheelset on its (displaced) rails, centred in the rail-pair frame: y, z and
    /// roll of the rigid contact (a standing wheelset moves with the rails it stands on).
    fn seat_wheelsets(
        &self,
        dae: &VehicleDae<LinearAirSprings>,
        track: &Track,
        t: f64,
        y: &mut [f64],
    ) {
        let model = &dae.vehicle().model;
        let layout = *dae.layout();
        for w in &dae.vehicle().wheelsets {
            let b = model.tree().body(w.body);
            let offset = match model.tree().body(w.track_frame).joint {
                pneumetro_multibody::Joint::Track { offset_m } => offset_m,
                _ => unreachable!(),
            };
            let r = track.rail_offsets(15.0 + offset, t);
            let q = &mut y[layout.q + b.v_offset..layout.q + b.v_offset + 6];
            let p = self.contact.seat(0.0, &r);
            q[1] = p.y_m;
            q[2] = p.z_m - 0.42;
            q[3] = p.roll_rad;
        }
    }

    /// Solves and returns the vertical wheel loads (logged outputs `<wheelset>.wheel_rail.<side>.q_n`).
    fn solve(
        &self,
        dae: &VehicleDae<LinearAirSprings>,
        t: f64,
        y: &mut [f64],
    ) -> Vec<(String, f64)> {
        let model = &dae.vehicle().model;
        let layout = *dae.layout();
        let nc = model.nc();
        let weight = model.total_mass_kg() * model.gravity().norm();
        let nq = self.unknown_q.len();
        let mut x: Vec<f64> = self
            .unknown_q
            .iter()
            .map(|&k| y[layout.q + k])
            .chain((0..nc).map(|j| y[layout.lambda + j]))
            .collect();
        let x_scale: Vec<f64> = (0..nq)
            .map(|_| 1.0)
            .chain((0..nc).map(|_| weight))
            .collect();
        let f_scale: Vec<f64> = (0..nq)
            .map(|_| weight)
            .chain((0..nc).map(|_| 1.0))
            .collect();
        let mut ws = dae.workspace();
        let yp = vec![0.0; dae.dim()];
        let mut r = vec![0.0; dae.dim()];
        let mut yy = y.to_vec();
        newton_solve(
            |x, out| {
                for (i, &k) in self.unknown_q.iter().enumerate() {
                    yy[layout.q + k] = x[i];
                }
                yy[layout.lambda..layout.lambda + nc].copy_from_slice(&x[nq..]);
                dae.residual(t, &yy, &yp, &mut ws, &mut r)
                    .map_err(|e| e.to_string())?;
                for (i, &k) in self.unknown_q.iter().enumerate() {
                    out[i] = r[layout.v + k];
                }
                out[nq..].copy_from_slice(&r[layout.mu..layout.mu + nc]);
                Ok(())
            },
            &mut x,
            &x_scale,
            &f_scale,
            &NewtonOptions {
                tol: 1e-9,
                ..NewtonOptions::default()
            },
        )
        .unwrap();
        for (i, &k) in self.unknown_q.iter().enumerate() {
            y[layout.q + k] = x[i];
        }
        y[layout.lambda..layout.lambda + nc].copy_from_slice(&x[nq..]);
        dae.residual(t, y, &yp, &mut ws, &mut r).unwrap();
        let lambda = y[layout.lambda..layout.lambda + nc].to_vec();
        force_element_outputs(model, &mut ws.data, t, &ws.inputs, &lambda);
        model
            .output_names()
            .into_iter()
            .zip(&ws.data.outputs)
            .filter(|(n, _)| n.ends_with(".q_n"))
            .map(|(n, &q)| {
                (
                    n.replace(".wheel_rail", "")
                        .trim_end_matches(".q_n")
                        .to_string(),
                    q,
                )
            })
            .collect()
    }
}

/// Initial state: the equilibrium of the same car with its wheelsets fixed to the track (the
/// vehicle crate's solver), the wheelsets put on the rails, the multipliers guessed.
fn initial_state(dae: &VehicleDae<LinearAirSprings>) -> (Vec<f64>, f64) {
    let fixed = Vehicle::build(
        &spec(),
        &BuildOptions {
            fix_wheelsets: true,
            progression: Progression::stationary(15.0),
            ..Default::default()
        },
    )
    .unwrap();
    let fixed_dae = VehicleDae::new(
        fixed,
        LinearAirSprings::from_vehicle(&spec_vehicle()).unwrap(),
    );
    let eq = solve_equilibrium(&fixed_dae, &EquilibriumOptions::default()).unwrap();
    let fm = &fixed_dae.vehicle().model;
    let m = &dae.vehicle().model;
    let (fl, l) = (*fixed_dae.layout(), *dae.layout());
    let mut y = vec![0.0; dae.dim()];
    for k in 0..fm.nv() {
        let name = fm.tree().coordinate_name(k);
        let j = (0..m.nv())
            .find(|&j| m.tree().coordinate_name(j) == name)
            .unwrap();
        y[l.q + j] = eq.y[fl.q + k];
    }
    let rows = m.constraint_row_names();
    for (j, name) in fm.constraint_row_names().iter().enumerate() {
        let i = rows.iter().position(|n| n == name).unwrap();
        y[l.lambda + i] = eq.y[fl.lambda + j];
    }
    let weight = m.total_mass_kg() * m.gravity().norm();
    let geometry = WheelsetGeometry::build(&WheelsetGeometrySpec::s1002_60e1(0.42)).unwrap();
    let z = geometry.rigid_contact(0.0).z_m - 0.42;
    for k in 0..m.nv() {
        if m.tree().coordinate_name(k).starts_with("wheelset")
            && m.tree().coordinate_name(k).ends_with(".z")
        {
            y[l.q + k] = z;
        }
    }
    for (i, name) in rows.iter().enumerate() {
        if name.ends_with(".q_n") {
            y[l.lambda + i] = weight / 8.0;
        }
    }
    // air-spring preloads of the level equilibrium
    let so = dae.secondary_offset();
    let fso = fixed_dae.secondary_offset();
    let n_sec = dae.dim() - so;
    y[so..so + n_sec].copy_from_slice(&eq.y[fso..fso + n_sec]);
    (y, weight)
}

fn spec_vehicle() -> Vehicle {
    Vehicle::build(
        &spec(),
        &BuildOptions {
            fix_wheelsets: true,
            ..Default::default()
        },
    )
    .unwrap()
}

#[test]
fn standing_car_wheel_loads_sum_to_the_weight() {
    let dae = car_on(Arc::new(Track::straight(30.0)));
    let (mut y, weight) = initial_state(&dae);
    let statics = Statics::new(&dae);
    let q = statics.solve(&dae, 0.0, &mut y);
    let total: f64 = q.iter().map(|(_, v)| v).sum();
    for (n, v) in &q {
        println!("{n:28} Q = {:8.1} N", v);
    }
    println!("Σ Q = {total:.2} N, weight = {weight:.2} N");
    // every wheel carries the weight through the constraint multipliers exactly
    assert!((total / weight - 1.0).abs() < 1e-6);
    // a symmetric car on level rails: left and right equal, each ≈ weight/8 (bogies at ±5 m
    // from a centred body)
    for (n, v) in &q {
        assert!((v / (weight / 8.0) - 1.0).abs() < 0.02, "{n}: {v}");
    }
}

#[test]
fn twist_rig_unloads_wheels_monotonically() {
    // thesis §4.2.1 / Fig. 4.8: right rail under the front bogie raised by up to 50 mm (the
    // stretch of tracks/thesis_twist_rig.toml, car centre at s = 15 m). For a quasi-static
    // solve the rig moves in 10 mm steps with smooth ramps, so that the rail is at rest at
    // every whole second (a moving rail at v = 0 would load the creep forces).
    let track = Arc::new(
        Track::from_toml_str(
            r#"
            name = "twist rig, quasi-static steps"
            length_m = 30.0
            [[rail_jacks]]
            rail = "right"
            start_m = 18.0
            end_m = 22.0
            time_s = [5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0]
            displacement_m = [0.0, 0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05]
            shape = "smooth"
            "#,
        )
        .unwrap(),
    );
    let track_for_seating = track.clone();
    let dae = car_on(track);
    let (mut y, weight) = initial_state(&dae);
    let statics = Statics::new(&dae);
    let level = statics.solve(&dae, 5.0, &mut y);
    let mut history = vec![level.clone()];
    for t in [5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0] {
        statics.seat_wheelsets(&dae, &track_for_seating, t, &mut y);
        let q = statics.solve(&dae, t, &mut y);
        let total: f64 = q.iter().map(|(_, v)| v).sum();
        assert!(
            (total / weight - 1.0).abs() < 1e-6,
            "t = {t}: Σ Q = {total}"
        );
        history.push(q);
    }
    for (k, (name, q0)) in level.iter().enumerate() {
        let series: Vec<f64> = history.iter().map(|h| h[k].1).collect();
        println!(
            "{name:28} Q from {q0:8.1} N to {:8.1} N (ΔQ/Q = {:+.3}) over 0 … 50 mm",
            series.last().unwrap(),
            series.last().unwrap() / q0 - 1.0
        );
        if series.last().unwrap() < q0 {
            assert!(
                series.windows(2).all(|w| w[1] < w[0]),
                "{name}: not monotone {series:?}"
            );
        }
    }
    // the raised front-right wheels gain load, their left partners lose it
    let q = |n: &str, h: &[(String, f64)]| h.iter().find(|(m, _)| m == n).unwrap().1;
    let last = history.last().unwrap();
    assert!(q("wheelset_front_1.left", last) < q("wheelset_front_1.left", &level));
    assert!(q("wheelset_front_1.right", last) > q("wheelset_front_1.right", &level));
}
