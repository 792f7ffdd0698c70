//! Shared test helpers: scratch directories and test scenarios.
#![allow(dead_code)]

use pneumetro_experiment::params::known;
use pneumetro_experiment::{
    FnScenario, ParamDefault, ParameterSpec, Registry, RunError, VehicleUse,
};
use pneumetro_output::Summary;
use std::path::{Path, PathBuf};

static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// A fresh directory unique to this call (tests run in parallel threads).
pub fn scratch(name: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir()
        .join("pneumetro-experiment-tests")
        .join(format!("{}-{n}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes `text` to `dir/name` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    if let Some(parent) = p.parent() {
        std::fs::create_dir_all(parent).unwrap();
    }
    std::fs::write(&p, text).unwrap();
    p
}

/// A registry with the synthetic scenario and three small test scenarios:
/// `square` (metric = x², fails for x = 13, panics for x = 666), `ride` (needs a vehicle,
/// takes a speed), and a planned `curve`.
pub fn registry() -> Registry {
    let mut r = Registry::new();
    r.register(pneumetro_experiment::experiments::synthetic::Synthetic);
    r.register(FnScenario {
        name: "square",
        description: "metric = x squared",
        vehicle: VehicleUse::None,
        parameters: vec![
            ParameterSpec::number("x", "1", "input", -1000.0, 1000.0),
            ParameterSpec::number("offset", "1", "added", -10.0, 10.0)
                .with_default(ParamDefault::Number(0.0)),
        ],
        run: Box::new(|run, out| {
            let x = run.number("x")?;
            if x == 13.0 {
                return Err(RunError::solver(
                    "Newton did not converge",
                    1.25,
                    1e-12,
                    vec!["bellows_fl.p_pa".into()],
                ));
            }
            if x == 666.0 {
                panic!("scenario bug for x = {x}");
            }
            std::fs::write(out.file("note.txt"), format!("x = {x}\n"))
                .map_err(|e| RunError::failed(e.to_string()))?;
            let mut s = Summary::new();
            s.set("x_squared", x * x + run.number("offset")?);
            s.set("label", format!("x{x}"));
            Ok(s)
        }),
    });
    r.register(FnScenario {
        name: "ride",
        description: "needs a vehicle",
        vehicle: VehicleUse::Required,
        parameters: vec![known::SPEED_M_PER_S.with_default(ParamDefault::Number(20.0))],
        run: Box::new(|run, _out| {
            let mut s = Summary::new();
            s.set("speed_m_per_s", run.number("speed_m_per_s")?);
            s.set("vehicle_sha256", run.vehicle_file()?.sha256.clone());
            Ok(s)
        }),
    });
    r.plan("curve", "the curve scenario needs the vehicle model");
    r
}
