//! The test protocol of a synthetic bench (thesis chapter 3, Tables 3.2–3.5) and the manifest
//! it produces.

use super::Truth;
use crate::dataset::TestKind;

/// A line of the synthetic bench.
#[derive(Clone, Debug)]
pub struct LinePlan {
    pub name: String,
    pub length_m: f64,
    pub diameter_m: f64,
    pub elbows: u32,
    pub couplings: u32,
    pub orifices: u32,
    pub roughness_m: f64,
    /// Typical total loss coefficient (thesis Table 3.6: 58, 87, 16); the truth is drawn ±20 %.
    pub nominal_loss: f64,
}

/// One planned test.
#[derive(Clone, Debug)]
pub struct TestPlan {
    pub id: String,
    pub kind: TestKind,
    /// Line index (bellows–tank) or `None` (bellows alone).
    pub line: Option<usize>,
    pub pressure_gauge_pa: f64,
    /// Sine: (frequency, amplitude).
    pub sine: Option<(f64, f64)>,
    /// Sine: time the record starts (steady periods only), s.
    pub record_start_s: f64,
    /// Duration of the whole test, s.
    pub duration_s: f64,
    pub sample_rate_hz: f64,
    /// Step: sign and size of the first step, m.
    pub step_m: f64,
    /// Step and quasi-static: hold duration, s.
    pub hold_s: f64,
    /// Deflate: vent opening time, s, and conductance, kg/(s·Pa).
    pub vent: Option<(f64, f64)>,
}

/// A whole protocol.
#[derive(Clone, Debug)]
pub struct Protocol {
    pub name: String,
    pub ambient_pa: f64,
    pub ambient_k: f64,
    pub tank_m3: f64,
    pub base_mass_kg: f64,
    pub thermocouple_s: f64,
    pub stroke_m: f64,
    pub gap_m: f64,
    pub lines: Vec<LinePlan>,
    pub tests: Vec<TestPlan>,
}

fn lines() -> Vec<LinePlan> {
    vec![
        LinePlan {
            name: "long".into(),
            length_m: 10.25,
            diameter_m: 0.0155,
            elbows: 8,
            couplings: 2,
            orifices: 0,
            roughness_m: 1.5e-4,
            nominal_loss: 60.0,
        },
        LinePlan {
            name: "long_orifice".into(),
            length_m: 10.25,
            diameter_m: 0.0155,
            elbows: 8,
            couplings: 3,
            orifices: 1,
            roughness_m: 1.5e-4,
            nominal_loss: 90.0,
        },
        LinePlan {
            name: "short".into(),
            length_m: 1.35,
            diameter_m: 0.0137,
            elbows: 1,
            couplings: 1,
            orifices: 0,
            roughness_m: 1e-5,
            nominal_loss: 18.0,
        },
    ]
}

/// Options of a protocol.
#[derive(Clone, Debug)]
pub struct ProtocolOptions {
    pub name: String,
    pub frequencies_hz: Vec<f64>,
    /// (line index or None, amplitude m) sine series.
    pub sine_series: Vec<(Option<usize>, f64)>,
    pub quasi_static: bool,
    pub steps: bool,
    pub deflate: bool,
    /// Scale of the slow-test durations (1 = the bench's).
    pub slow_scale: f64,
    /// Sine records: minimum periods and seconds skipped, minimum periods and seconds kept.
    pub skip: (f64, f64),
    pub keep: (f64, f64),
}

impl ProtocolOptions {
    /// The bench protocol of the issue (like `examples/data/bench_example`): 12 frequencies
    /// 0.5–20 Hz; long at 1 and 2.5 mm, short at 1 and 2.5 mm, long with orifice and
    /// bellows alone at 2.5 mm; quasi-static, steps and deflate at 3 and 5 bar.
    pub fn bench() -> Self {
        Self {
            name: "bench".into(),
            frequencies_hz: vec![
                0.5, 0.7, 0.98, 1.37, 1.91, 2.68, 3.74, 5.23, 7.32, 10.2, 14.3, 20.0,
            ],
            sine_series: vec![
                (Some(0), 0.001),
                (Some(0), 0.0025),
                (Some(2), 0.001),
                (Some(2), 0.0025),
                (Some(1), 0.0025),
                (None, 0.0025),
            ],
            quasi_static: true,
            steps: true,
            deflate: true,
            slow_scale: 1.0,
            skip: (12.0, 4.0),
            keep: (8.0, 2.0),
        }
    }
    /// The protocol of the CI tests: the same test kinds and configurations with 7
    /// frequencies, shorter slow tests and records, so a dataset identifies in well under a
    /// minute.
    pub fn ci() -> Self {
        Self {
            name: "ci".into(),
            frequencies_hz: vec![0.5, 1.0, 2.0, 3.74, 7.32, 14.3, 20.0],
            sine_series: vec![
                (Some(0), 0.001),
                (Some(0), 0.0025),
                (Some(2), 0.001),
                (Some(2), 0.0025),
                (None, 0.0025),
            ],
            quasi_static: true,
            steps: true,
            deflate: true,
            slow_scale: 0.35,
            skip: (8.0, 2.0),
            keep: (6.0, 1.0),
        }
    }
}

impl ProtocolOptions {
    /// A sine-only protocol for the confusable-pair check: dwells at the given frequencies
    /// with the bellows alone and on the short line at the given amplitudes, plus the deflate tests
    /// (effective area), without the quasi-static loops and steps that show friction
    /// directly. With one amplitude a force-channel delay and rubber friction both add a
    /// loss stiffness there; a second amplitude separates them (friction loss ∝ 1/X).
    pub fn sine_band(amplitudes_m: &[f64], frequencies_hz: &[f64]) -> Self {
        let mut sine_series = Vec::new();
        for &a in amplitudes_m {
            sine_series.push((None, a));
            sine_series.push((Some(2), a));
        }
        Self {
            name: "sine_band".into(),
            frequencies_hz: frequencies_hz.to_vec(),
            sine_series,
            quasi_static: false,
            steps: false,
            deflate: true,
            slow_scale: 0.35,
            skip: (8.0, 2.0),
            keep: (6.0, 1.0),
        }
    }
}

impl Protocol {
    /// Builds a protocol.
    pub fn new(o: &ProtocolOptions) -> Self {
        let lines = lines();
        let mut tests = Vec::new();
        let slow = o.slow_scale;
        let tank_m3 = 0.0239;
        if o.quasi_static {
            for (line, tag) in [(None, "b"), (Some(2), "bts")] {
                for p in [3.0e5, 5.0e5] {
                    tests.push(TestPlan {
                        id: format!("qs_{tag}_{}bar", p / 1e5),
                        kind: TestKind::QuasiStatic,
                        line,
                        pressure_gauge_pa: p,
                        sine: None,
                        record_start_s: 0.0,
                        duration_s: 930.0 * slow,
                        sample_rate_hz: 10.0,
                        step_m: 0.018,
                        hold_s: 100.0 * slow,
                        vent: None,
                    });
                }
            }
        }
        if o.deflate {
            for (line, tag, p) in [
                (None, "b", 3.0e5),
                (None, "b", 5.0e5),
                (Some(2), "bts", 5.0e5),
            ] {
                let v = 0.015 + if line.is_some() { tank_m3 } else { 0.0 };
                tests.push(TestPlan {
                    id: format!("defl_{tag}_{}bar", p / 1e5),
                    kind: TestKind::Deflate,
                    line,
                    pressure_gauge_pa: p,
                    sine: None,
                    record_start_s: 0.0,
                    duration_s: 180.0 * slow.max(0.5),
                    sample_rate_hz: 25.0,
                    step_m: 0.0,
                    hold_s: 0.0,
                    vent: Some((5.0, v / (287.1 * 294.0 * 15.0))),
                });
            }
        }
        if o.steps {
            for (line, tag) in [(None, "b"), (Some(2), "bts")] {
                for (p, s) in [(3.0e5, 0.018), (5.0e5, -0.018)] {
                    tests.push(TestPlan {
                        id: format!("step_{tag}_{}bar", p / 1e5),
                        kind: TestKind::Step,
                        line,
                        pressure_gauge_pa: p,
                        sine: None,
                        record_start_s: 0.0,
                        duration_s: 10.0 + 2.0 * (1.5 + 300.0 * slow),
                        sample_rate_hz: 20.0,
                        step_m: s,
                        hold_s: 300.0 * slow,
                        vent: None,
                    });
                }
            }
        }
        for &(line, a) in &o.sine_series {
            let cfg = line
                .map(|k| lines[k].name.clone())
                .unwrap_or_else(|| "bellows".into());
            for &f in &o.frequencies_hz {
                let skip = (o.skip.0 / f).max(o.skip.1);
                let skip = (skip * f).ceil() / f;
                let keep = ((o.keep.0 / f).max(o.keep.1) * f).ceil() / f;
                let a_tag = format!("{:.1}", a * 1e3).replace('.', "p");
                let f_tag = format!("{:05.2}", f).replace('.', "p");
                tests.push(TestPlan {
                    id: format!("sine_{cfg}_a{a_tag}_f{f_tag}"),
                    kind: TestKind::Sine,
                    line,
                    pressure_gauge_pa: 3.0e5,
                    sine: Some((f, a)),
                    record_start_s: skip,
                    duration_s: skip + keep,
                    sample_rate_hz: 500.0,
                    step_m: 0.0,
                    hold_s: 0.0,
                    vent: None,
                });
            }
        }
        Self {
            name: o.name.clone(),
            ambient_pa: 101_300.0,
            ambient_k: 294.4,
            tank_m3,
            base_mass_kg: 100.0,
            thermocouple_s: 1.0,
            stroke_m: 0.04,
            gap_m: 0.02,
            lines,
            tests,
        }
    }

    /// The manifest text of a generated dataset.
    pub fn manifest_toml(&self, seed: u64, truth: &Truth) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let _ = writeln!(s, "name = \"synthetic_{}_{}\"", self.name, seed);
        let _ = writeln!(
            s,
            "description = \"Synthetic bench data (pneumetro synth, protocol {}, seed {seed}). Every test starts at rest at z = 0 at ambient temperature; sine records hold only steady periods, time counted from the excitation start (linear ramp over two periods).\"",
            self.name
        );
        let _ = writeln!(
            s,
            "\n[ambient]\npressure_pa = {}\ntemperature_k = {}",
            self.ambient_pa, self.ambient_k
        );
        let _ = writeln!(
            s,
            "\n[bellows]\nupper_plate_diameter_m = 0.5\nstroke_m = {}\nemergency_spring_gap_m = {}\nbase_mass_kg = {}",
            self.stroke_m, self.gap_m, self.base_mass_kg
        );
        let _ = writeln!(s, "\n[tank]\nvolume_m3 = {}", self.tank_m3);
        for l in &self.lines {
            let _ = writeln!(
                s,
                "\n[[line]]\nname = \"{}\"\nlength_m = {}\ndiameter_m = {}\nelbows = {}\ncouplings = {}\norifices = {}\nwall_roughness_m = {}",
                l.name, l.length_m, l.diameter_m, l.elbows, l.couplings, l.orifices, l.roughness_m
            );
        }
        let _ = writeln!(
            s,
            "\n[sensors]\nsample_rate_hz = 500.0\nforce_noise_n = 20.0\npressure_noise_pa = 200.0\nthermocouple_time_constant_s = {}",
            self.thermocouple_s
        );
        for (i, t) in self.tests.iter().enumerate() {
            let _ = writeln!(
                s,
                "\n[[test]]\nid = \"{}\"\nfile = \"{}.csv\"\nkind = \"{}\"",
                t.id,
                t.id,
                t.kind.name()
            );
            match t.line {
                Some(k) => {
                    let _ = writeln!(
                        s,
                        "assembly = \"bellows_tank\"\nline = \"{}\"",
                        self.lines[k].name
                    );
                }
                None => {
                    let _ = writeln!(s, "assembly = \"bellows\"");
                }
            }
            let p0 = (truth.initial_pressures_pa[i] / 100.0).round() * 100.0;
            let _ = writeln!(s, "initial_pressure_gauge_pa = {p0:.1}");
            if let Some((f, a)) = t.sine {
                let _ = writeln!(s, "amplitude_m = {a}\nfrequency_hz = {f}");
            }
        }
        s
    }
}

impl TestPlan {
    /// Sample times (from 0) and the imposed displacement.
    pub fn displacement(&self, protocol: &Protocol) -> (Vec<f64>, Vec<f64>) {
        let n = (self.duration_s * self.sample_rate_hz).round() as usize + 1;
        let t: Vec<f64> = (0..n).map(|i| i as f64 / self.sample_rate_hz).collect();
        let stroke = 0.45 * protocol.stroke_m; // 18 mm of a 40 mm stroke
        let ramp = |tt: f64, t0: f64, dur: f64, from: f64, to: f64| {
            if tt <= t0 {
                from
            } else if tt >= t0 + dur {
                to
            } else {
                from + (to - from) * (tt - t0) / dur
            }
        };
        let z = match self.kind {
            TestKind::Sine => {
                let (f, a) = self.sine.expect("sine plan");
                let w = 2.0 * std::f64::consts::PI * f;
                let tr = 2.0 / f;
                t.iter()
                    .map(|&tt| (tt / tr).min(1.0) * a * (w * tt).sin())
                    .collect()
            }
            TestKind::Step => {
                let h = self.hold_s;
                t.iter()
                    .map(|&tt| {
                        if tt < 10.0 + 1.5 + h {
                            ramp(tt, 10.0, 1.5, 0.0, self.step_m)
                        } else {
                            ramp(tt, 10.0 + 1.5 + h, 1.5, self.step_m, 0.0)
                        }
                    })
                    .collect()
            }
            TestKind::QuasiStatic => {
                // 0 → −18 mm, hold, → +18 mm, hold, → 0, hold (thesis Fig. 3.5)
                let d = self.duration_s;
                let h = self.hold_s;
                let r = (d - 3.0 * h - 20.0 * self.duration_s / 930.0) / 4.0; // ramp time per 18 mm
                let t1 = 5.0;
                let pts = [
                    (0.0, 0.0),
                    (t1, 0.0),
                    (t1 + r, -stroke),
                    (t1 + r + h, -stroke),
                    (t1 + 3.0 * r + h, stroke),
                    (t1 + 3.0 * r + 2.0 * h, stroke),
                    (t1 + 4.0 * r + 2.0 * h, 0.0),
                    (d + 1.0, 0.0),
                ];
                t.iter()
                    .map(|&tt| {
                        let k = pts
                            .iter()
                            .position(|p| p.0 > tt)
                            .unwrap_or(pts.len() - 1)
                            .max(1);
                        let (a, b) = (pts[k - 1], pts[k]);
                        a.1 + (b.1 - a.1) * ((tt - a.0) / (b.0 - a.0)).clamp(0.0, 1.0)
                    })
                    .collect()
            }
            TestKind::Deflate => vec![0.0; n],
        };
        (t, z)
    }
}
