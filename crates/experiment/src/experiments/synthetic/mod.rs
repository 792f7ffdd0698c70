//! `synthetic`: a chain of equal masses joined by springs and dampers, the first one tied to
//! the ground, released from an initial displacement of the first mass and integrated with the
//! classical fixed-step Runge–Kutta scheme (RK4).
//!
//! It involves no vehicle physics: it exists to exercise the whole pipeline (parameters, MCAP
//! log, CSV, plots, summary, status, batch, perf) with a result that can be checked. With one
//! mass the motion has a closed form (damped oscillator, x'' + 2ζω₀x' + ω₀²x = 0), and the
//! summary reports the largest difference to it.

use crate::error::{InputError, RunError};
use crate::params::{ParamDefault, ParameterSpec, RawValue, known};
use crate::registry::{Benchmark, ScenarioRunner, VehicleUse};
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_output::csv::{Column, TimeHistoryCsv};
use pneumetro_output::log::{ChannelSpec, LogSchema, SolverStatsRecord};
use pneumetro_output::markdown::sig;
use pneumetro_output::plot::{self, Axes, Series};
use pneumetro_output::{RunStatus, SolverTotals, Summary};

/// The synthetic scenario.
pub struct Synthetic;

const MASSES: ParameterSpec =
    ParameterSpec::integer("masses", "number of masses in the chain", 1, 10_000)
        .with_default(ParamDefault::Number(1.0));
const MASS_KG: ParameterSpec = ParameterSpec::positive("mass_kg", "kg", "mass of each body", 1e7)
    .with_default(ParamDefault::Number(1000.0));
const STIFFNESS: ParameterSpec =
    ParameterSpec::positive("stiffness_n_per_m", "N/m", "stiffness of each spring", 1e10)
        .with_default(ParamDefault::Number(1e5));
const DAMPING_RATIO: ParameterSpec = ParameterSpec::number(
    "damping_ratio",
    "1",
    "damping ratio ζ of each spring–damper pair, c = 2ζ√(k m)",
    0.0,
    10.0,
)
.with_default(ParamDefault::Number(0.05));
const X0: ParameterSpec = ParameterSpec::number(
    "initial_displacement_m",
    "m",
    "initial displacement of the first mass",
    -1.0,
    1.0,
)
.with_default(ParamDefault::Number(0.01));
const STEP: ParameterSpec = ParameterSpec::positive("step_s", "s", "RK4 step", 1.0)
    .with_default(ParamDefault::Number(1e-4));
const FAIL_AT: ParameterSpec = ParameterSpec::number(
    "fail_at_s",
    "s",
    "stop with a simulated solver failure at this time (tests the failure path)",
    0.0,
    1e6,
)
.with_default(ParamDefault::Optional);

impl ScenarioRunner for Synthetic {
    fn name(&self) -> &'static str {
        "synthetic"
    }

    fn description(&self) -> &'static str {
        "pipeline check without vehicle physics: a chain of masses, springs and dampers released from rest (RK4)"
    }

    fn vehicle(&self) -> VehicleUse {
        VehicleUse::None
    }

    fn parameters(&self) -> Vec<ParameterSpec> {
        vec![
            MASSES,
            MASS_KG,
            STIFFNESS,
            DAMPING_RATIO,
            X0,
            STEP,
            known::T_END_S.with_default(ParamDefault::Number(10.0)),
            known::LOG_INTERVAL_S.with_default(ParamDefault::Number(0.01)),
            FAIL_AT,
        ]
    }

    fn run(&self, run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
        simulate(run, out)
    }
}

/// The benchmark `pneumetro perf` runs: 100 masses, 20 s, 200 000 steps.
pub fn benchmark() -> Benchmark {
    Benchmark {
        name: "synthetic chain (100 masses, 20 s)".into(),
        scenario: "synthetic".into(),
        vehicle: None,
        parameters: vec![
            ("masses".into(), RawValue::Integer(100)),
            ("t_end_s".into(), RawValue::Integer(20)),
            ("log_interval_s".into(), RawValue::Float(0.05)),
        ],
    }
}

/// Closed-form displacement of one damped oscillator released from `x0` at rest.
pub fn damped_oscillator_m(t: f64, x0: f64, omega0: f64, zeta: f64) -> f64 {
    if zeta < 1.0 {
        let wd = omega0 * (1.0 - zeta * zeta).sqrt();
        (-zeta * omega0 * t).exp()
            * (x0 * (wd * t).cos() + zeta * omega0 * x0 / wd * (wd * t).sin())
    } else if zeta == 1.0 {
        x0 * (1.0 + omega0 * t) * (-omega0 * t).exp()
    } else {
        let r = (zeta * zeta - 1.0).sqrt();
        let s1 = -omega0 * (zeta - r);
        let s2 = -omega0 * (zeta + r);
        let a = -s2 * x0 / (s1 - s2);
        let b = s1 * x0 / (s1 - s2);
        a * (s1 * t).exp() + b * (s2 * t).exp()
    }
}

struct Chain {
    n: usize,
    inv_m: f64,
    k: f64,
    c: f64,
}

impl Chain {
    /// dy/dt for y = [x(n), v(n)].
    fn derivative(&self, y: &[f64], dy: &mut [f64]) {
        let n = self.n;
        let (x, v) = y.split_at(n);
        let (dx, dv) = dy.split_at_mut(n);
        dx.copy_from_slice(v);
        for i in 0..n {
            let (xl, vl) = if i == 0 {
                (0.0, 0.0)
            } else {
                (x[i - 1], v[i - 1])
            };
            let mut f = -self.k * (x[i] - xl) - self.c * (v[i] - vl);
            if i + 1 < n {
                f += self.k * (x[i + 1] - x[i]) + self.c * (v[i + 1] - v[i]);
            }
            dv[i] = f * self.inv_m;
        }
    }

    fn energy_j(&self, y: &[f64]) -> f64 {
        let (x, v) = y.split_at(self.n);
        let m = 1.0 / self.inv_m;
        let kinetic: f64 = v.iter().map(|v| 0.5 * m * v * v).sum();
        let potential: f64 = (0..self.n)
            .map(|i| {
                let d = x[i] - if i == 0 { 0.0 } else { x[i - 1] };
                0.5 * self.k * d * d
            })
            .sum();
        kinetic + potential
    }
}

fn simulate(run: &ResolvedRun, out: &OutputDir) -> Result<Summary, RunError> {
    let n = run.number("masses")? as usize;
    let m = run.number("mass_kg")?;
    let k = run.number("stiffness_n_per_m")?;
    let zeta = run.number("damping_ratio")?;
    let x0 = run.number("initial_displacement_m")?;
    let t_end = run.number("t_end_s")?;
    let log_dt = run.number("log_interval_s")?;
    let fail_at = run.optional_number("fail_at_s");
    let c = 2.0 * zeta * (k * m).sqrt();
    let steps = (t_end / run.number("step_s")?).round().max(1.0) as u64;
    let h = t_end / steps as f64;
    // RK4 is stable for |λ h| below about 2.8; the chain's eigenvalues are bounded by
    // 2√(k/m) (springs) + 4c/m (dampers).
    let rho = 2.0 * (k / m).sqrt() + 4.0 * c / m;
    if rho * h > 2.5 {
        return Err(InputError::Value {
            file: None,
            field: "step_s".into(),
            message: format!(
                "step_s = {h} s is too large for RK4 on this chain (eigenvalue bound {} 1/s); allowed: step_s ≤ {} s",
                sig(rho, 4),
                sig(2.5 / rho, 4)
            ),
        }
        .into());
    }
    let chain = Chain {
        n,
        inv_m: 1.0 / m,
        k,
        c,
    };
    let mut schema = LogSchema::new();
    let first = schema.add_channel(
        ChannelSpec::new(
            "/chain/first_mass",
            "first mass of the chain (next to the ground)",
        )
        .field("x_m", "m", "displacement")
        .field("v_m_per_s", "m/s", "velocity"),
    )?;
    let last = schema.add_channel(
        ChannelSpec::new("/chain/last_mass", "last mass of the chain (free end)")
            .field("x_m", "m", "displacement")
            .field("v_m_per_s", "m/s", "velocity"),
    )?;
    let energy = schema.add_channel(
        ChannelSpec::new("/chain/energy", "mechanical energy of the chain").field(
            "energy_j",
            "J",
            "kinetic + spring energy",
        ),
    )?;
    let solver = schema.add_solver_stats()?;
    let mut log = run.create_log(out, &schema)?;
    let mut csv = TimeHistoryCsv::create(
        &out.file(OutputDir::TIME_HISTORY),
        &[
            Column::new("x_first", "m"),
            Column::new("x_last", "m"),
            Column::new("energy", "J"),
        ],
    )?;

    let mut y = vec![0.0; 2 * n];
    y[0] = x0;
    let (mut k1, mut k2, mut k3, mut k4, mut tmp) = (
        vec![0.0; 2 * n],
        vec![0.0; 2 * n],
        vec![0.0; 2 * n],
        vec![0.0; 2 * n],
        vec![0.0; 2 * n],
    );
    let steps_per_log = ((log_dt / h).round() as u64).max(1);
    let e0 = chain.energy_j(&y);
    let omega0 = (k / m).sqrt();
    let mut max_first = x0.abs();
    let mut max_error: f64 = 0.0;
    let mut history = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut t = 0.0;
    for step in 0..=steps {
        t = step as f64 * h;
        if step % steps_per_log == 0 || step == steps {
            let e = chain.energy_j(&y);
            log.log(t, first, &[y[0], y[n]])?;
            log.log(t, last, &[y[n - 1], y[2 * n - 1]])?;
            log.log(t, energy, &[e])?;
            log.log_solver_stats(
                t,
                solver,
                &SolverStatsRecord {
                    step_size_s: h,
                    order: 4,
                    steps: step,
                    residual_evaluations: 4 * step,
                    ..Default::default()
                },
            )?;
            csv.write(t, &[y[0], y[n - 1], e])?;
            history.0.push(t);
            history.1.push(y[0]);
            history.2.push(y[n - 1]);
            history.3.push(e);
        }
        if let Some(tf) = fail_at
            && t >= tf
        {
            let mut partial = Summary::new();
            partial.set("max_abs_displacement_first_m", max_first);
            partial.set_solver(SolverTotals {
                simulated_time_s: t,
                steps: step,
                residual_evaluations: 4 * step,
                ..Default::default()
            });
            let err = RunError::solver(
                "simulated solver failure requested by fail_at_s",
                t,
                h,
                vec!["x1_m".into()],
            );
            csv.finish()?;
            log.finish_with_status(&err.status())?;
            return Err(err.with_partial_summary(partial));
        }
        if step == steps {
            break;
        }
        chain.derivative(&y, &mut k1);
        axpy(&mut tmp, &y, 0.5 * h, &k1);
        chain.derivative(&tmp, &mut k2);
        axpy(&mut tmp, &y, 0.5 * h, &k2);
        chain.derivative(&tmp, &mut k3);
        axpy(&mut tmp, &y, h, &k3);
        chain.derivative(&tmp, &mut k4);
        for i in 0..2 * n {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        max_first = max_first.max(y[0].abs());
        if n == 1 {
            let exact = damped_oscillator_m((step + 1) as f64 * h, x0, omega0, zeta);
            max_error = max_error.max((y[0] - exact).abs());
        }
    }
    csv.finish()?;
    log.finish_with_status(&RunStatus::Ok)?;
    plot::lines(
        &out.file("displacement.svg"),
        &format!("Chain of {n} masses: displacement"),
        "t [s]",
        "x [m]",
        &[
            Series::line("first mass", &history.0, &history.1),
            Series::line("last mass", &history.0, &history.2),
        ],
        Axes::default(),
    )?;
    plot::lines(
        &out.file("energy.svg"),
        "Mechanical energy",
        "t [s]",
        "E [J]",
        &[Series::line("kinetic + spring", &history.0, &history.3)],
        Axes::default(),
    )?;
    let e_end = chain.energy_j(&y);
    let mut s = Summary::new();
    s.set("max_abs_displacement_first_m", max_first)
        .set("final_displacement_first_m", y[0])
        .set("final_displacement_last_m", y[n - 1])
        .set("initial_energy_j", e0)
        .set("final_energy_j", e_end)
        .set("energy_ratio", if e0 > 0.0 { e_end / e0 } else { 1.0 })
        .set("samples_logged", history.0.len());
    if n == 1 {
        s.set("max_error_vs_closed_form_m", max_error);
    }
    s.set_solver(SolverTotals {
        simulated_time_s: t,
        steps,
        residual_evaluations: 4 * steps,
        ..Default::default()
    });
    Ok(s)
}

/// out = y + a·x
fn axpy(out: &mut [f64], y: &[f64], a: f64, x: &[f64]) {
    for ((o, y), x) in out.iter_mut().zip(y).zip(x) {
        *o = y + a * x;
    }
}
