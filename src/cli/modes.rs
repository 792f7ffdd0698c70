//! `pneumetro modes`: linearised modes of a vehicle about its static equilibrium.

use crate::cli::common::{CliError, Global};
use pneumetro_output::Value;
use pneumetro_output::markdown::{Table, sig};
use pneumetro_vehicle::VehicleError;
use pneumetro_vehicle::modes::{ModesReport, modes_of_file};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Eigenmodes of a vehicle linearised about its static equilibrium
#[derive(clap::Args)]
#[command(
    long_about = "Eigenmodes of a vehicle linearised about its static equilibrium, pneumatic states included.

Input: VEHICLE, a vehicle TOML file (e.g. vehicles/metro_reference.toml).
Output: for each mode its frequency (Hz), damping ratio (1), dominant body and coordinate
(carbody bounce, pitch, roll, bogie modes); the bellows pressures at equilibrium (Pa)."
)]
pub struct Args {
    /// Vehicle TOML file
    vehicle: PathBuf,
    /// Also write modes.json and modes.md into this directory
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Heat-transfer coefficient h_eq of every chamber, W/K (default: the circuit file's)
    #[arg(long, value_name = "H")]
    heat_transfer_w_per_k: Option<f64>,
}

fn json(r: &ModesReport) -> Value {
    let mut top = BTreeMap::new();
    top.insert("vehicle".to_string(), Value::from(r.vehicle.as_str()));
    top.insert(
        "notes".to_string(),
        Value::List(r.notes.iter().map(|n| Value::from(n.as_str())).collect()),
    );
    let eq: BTreeMap<String, Value> = r
        .parameters
        .iter()
        .map(|(n, v)| (n.clone(), Value::from(*v)))
        .collect();
    top.insert("equilibrium".to_string(), Value::Object(eq));
    let forces: BTreeMap<String, Value> = r
        .bellows_force_n
        .iter()
        .map(|(n, v)| (format!("{n}.force_n"), Value::from(*v)))
        .collect();
    top.insert("bellows".to_string(), Value::Object(forces));
    let modes = r
        .analysis
        .modes
        .iter()
        .map(|m| {
            let mut o = BTreeMap::new();
            o.insert(
                "natural_frequency_hz".to_string(),
                Value::from(m.natural_frequency_hz),
            );
            o.insert("frequency_hz".to_string(), Value::from(m.frequency_hz));
            o.insert("damping_ratio".to_string(), Value::from(m.damping_ratio));
            o.insert("eigenvalue_real_per_s".to_string(), Value::from(m.real));
            o.insert("eigenvalue_imag_rad_per_s".to_string(), Value::from(m.imag));
            o.insert("dominant".to_string(), Value::from(m.dominant.as_str()));
            o.insert("body".to_string(), Value::from(m.body.as_str()));
            let shares: BTreeMap<String, Value> = m
                .body_shares
                .iter()
                .map(|(b, f)| (b.clone(), Value::from(*f)))
                .collect();
            o.insert("kinetic_energy_share".to_string(), Value::Object(shares));
            Value::Object(o)
        })
        .collect();
    top.insert("modes".to_string(), Value::List(modes));
    top.insert(
        "zero_eigenvalues".to_string(),
        Value::from(r.analysis.zero_eigenvalues),
    );
    Value::Object(top)
}

fn markdown(r: &ModesReport) -> String {
    let mut s = format!("# Modes of `{}`\n\n", r.vehicle);
    for n in &r.notes {
        s.push_str(&format!("- {n}\n"));
    }
    s.push('\n');
    let mut t = Table::new(&[
        "mode",
        "f_n [Hz]",
        "f_d [Hz]",
        "ζ [1]",
        "dominant",
        "kinetic energy by body",
    ]);
    for (k, m) in r.analysis.modes.iter().enumerate() {
        let shares: Vec<String> = m
            .body_shares
            .iter()
            .take(3)
            .map(|(b, f)| format!("{b} {:.0} %", 100.0 * f))
            .collect();
        t.row(&[
            (k + 1).to_string(),
            sig(m.natural_frequency_hz, 4),
            sig(m.frequency_hz, 4),
            sig(m.damping_ratio, 3),
            m.dominant.clone(),
            shares.join(", "),
        ]);
    }
    s.push_str(&t.render());
    s
}

/// Runs the subcommand.
pub fn run(args: Args, g: &Global) -> Result<(), CliError> {
    let report = modes_of_file(&args.vehicle, args.heat_transfer_w_per_k).map_err(|e| match e {
        VehicleError::Invalid { ref item, .. } if item == "modes" => {
            CliError::Failed(e.to_string())
        }
        other => CliError::BadInput(other.to_string()),
    })?;
    if !g.quiet || args.out.is_none() {
        print!("{}", report.to_text());
    }
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError::Failed(format!("{}: {e}", dir.display())))?;
        json(&report).write_file(&dir.join("modes.json"))?;
        std::fs::write(dir.join("modes.md"), markdown(&report))
            .map_err(|e| CliError::Failed(format!("{}: {e}", dir.join("modes.md").display())))?;
    }
    Ok(())
}
