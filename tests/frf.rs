//! `pneumetro frf`: the files it writes and its bad-input exit code.

use std::path::PathBuf;
use std::process::{Command, Output};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join("pneumetro-cli-tests")
        .join(format!("{}-frf-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn pneumetro(dir: &std::path::Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pneumetro"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn car() -> String {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("vehicles/metro_reference.toml")
        .display()
        .to_string()
}

/// The reference car at 20 m/s on a coarse grid: frf.csv with one row per frequency and
/// finite magnitudes, report.md with the prediction table, an SVG.
#[test]
fn frf_writes_csv_report_and_plot() {
    let dir = scratch("files");
    let car = car();
    let args = [
        "frf",
        car.as_str(),
        "--speed-m-per-s",
        "20",
        "--points",
        "200",
        "--out",
        "o",
        "--quiet",
    ];
    let o = pneumetro(&dir, &args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("o/frf.csv")).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.contains("floor_centre.vertical.abs"), "{header}");
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 200);
    for r in &rows {
        for cell in r.split(',') {
            assert!(cell.trim().parse::<f64>().is_ok_and(f64::is_finite), "{r}");
        }
    }
    let md = std::fs::read_to_string(dir.join("o/report.md")).unwrap();
    assert!(md.contains("a_w z floor_centre"), "{md}");
    assert!(md.contains("equivalent at σ_q"), "{md}");
    assert!(dir.join("o/frf_20.svg").exists());
}

#[test]
fn frf_refuses_a_bad_speed_and_a_missing_file() {
    let dir = scratch("bad");
    let car = car();
    let o = pneumetro(&dir, &["frf", car.as_str(), "--speed-m-per-s", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("speed"));
    let o = pneumetro(&dir, &["frf", "missing.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing.toml"));
}
