//! Writes `diagnosis.json`, `report.md` and the SVG plots of a run (docs/identification.md#workflow, step 6): measured
//! vs baseline vs extended dynamic stiffness and loss angle against frequency per
//! configuration, step relaxations, quasi-static loops; the named cause in plain words and the
//! held-out gain.

pub mod plot;

use crate::dataset::{Dataset, TestKind};
use crate::reduce::TestReduction;
use crate::workflow::objective::{Block, BlockData, build_blocks};
use crate::workflow::{Diagnosis, ModelFit};
use plot::{Plot, Series, Style};
use std::fmt::Write as _;
use std::path::Path;

/// Model value of a sine channel from a fit's residuals: data + r·σ.
fn sine_model(b: &Block, f: &ModelFit, ci: usize) -> Option<nalgebra::Complex<f64>> {
    if let BlockData::Sine { channels, .. } = &b.data {
        let c = channels.get(ci)?;
        Some(nalgebra::Complex::new(
            c.value.re + f.residuals[b.offset + 2 * ci] * c.sigma,
            c.value.im + f.residuals[b.offset + 2 * ci + 1] * c.sigma,
        ))
    } else {
        None
    }
}

fn series_model(b: &Block, f: &ModelFit, name: &str) -> Option<(Vec<f64>, Vec<f64>)> {
    if let BlockData::Series { windows, channels } = &b.data {
        let (ci, c) = channels.iter().enumerate().find(|(_, c)| c.name == name)?;
        let off = b.offset + ci * windows.len();
        let model = (0..windows.len())
            .map(|w| c.means[w] + f.residuals[off + w] * c.sigma[w])
            .collect();
        Some((c.means.clone(), model))
    } else {
        None
    }
}

fn write(dir: &Path, name: &str, text: &str) -> std::io::Result<()> {
    std::fs::write(dir.join(name), text)
}

/// Writes the report files into `out`.
pub fn write_report(
    out: &Path,
    ds: &Dataset,
    red: &[TestReduction],
    d: &Diagnosis,
    baseline: &ModelFit,
    final_fit: &ModelFit,
) -> std::io::Result<()> {
    std::fs::create_dir_all(out)?;
    write(
        out,
        "diagnosis.json",
        &serde_json::to_string_pretty(d).expect("diagnosis serialises"),
    )?;
    let blocks = build_blocks(ds, red);
    let m = &ds.manifest;
    let extended = !final_fit.active.is_empty();
    let mut plots: Vec<(String, String)> = Vec::new();
    // Sine: group by configuration and amplitude.
    let mut groups: Vec<(String, f64)> = Vec::new();
    for b in &blocks {
        let t = &m.tests[b.test];
        if t.kind == TestKind::Sine {
            let cfg = t
                .line
                .map(|k| m.lines[k].name.clone())
                .unwrap_or_else(|| "bellows".into());
            let a = t.amplitude_m.unwrap_or(0.0);
            if !groups.iter().any(|g| g.0 == cfg && (g.1 - a).abs() < 1e-6) {
                groups.push((cfg, a));
            }
        }
    }
    for (cfg, a) in &groups {
        let sel: Vec<&Block> = blocks
            .iter()
            .filter(|b| {
                let t = &m.tests[b.test];
                t.kind == TestKind::Sine
                    && t.line
                        .map(|k| m.lines[k].name.clone())
                        .unwrap_or_else(|| "bellows".into())
                        == *cfg
                    && (t.amplitude_m.unwrap_or(0.0) - a).abs() < 1e-6
            })
            .collect();
        for (ci, chan, unit, tag) in [
            (0usize, "dynamic stiffness K* = −F₁/X₁", "N/m", "kdyn"),
            (1, "bellows pressure gain −P_b1/X₁", "Pa/m", "bellows_gain"),
        ] {
            let mut f = Vec::new();
            let (mut mag, mut ph) = (Vec::new(), Vec::new());
            // ±2σ of the measured mean (σ per component, circular): |K|·(1 ± 2σ/|K|) and the
            // phase ± 2σ/|K| rad
            let (mut mag_lo, mut mag_hi, mut ph_lo, mut ph_hi) =
                (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            let (mut bm, mut bp, mut fm, mut fp) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            for b in &sel {
                if let BlockData::Sine {
                    frequency_hz,
                    channels,
                    ..
                } = &b.data
                {
                    let Some(c) = channels
                        .iter()
                        .position(|c| c.name == if ci == 0 { "stiffness" } else { "bellows_gain" })
                    else {
                        continue;
                    };
                    let v = channels[c].value;
                    f.push(*frequency_hz);
                    mag.push(v.norm());
                    ph.push(v.arg().to_degrees());
                    let two_sigma = 2.0 * channels[c].sigma;
                    mag_lo.push(v.norm() - two_sigma);
                    mag_hi.push(v.norm() + two_sigma);
                    let dph = (two_sigma / v.norm().max(1e-300)).min(std::f64::consts::PI);
                    ph_lo.push((v.arg() - dph).to_degrees());
                    ph_hi.push((v.arg() + dph).to_degrees());
                    let bv = sine_model(b, baseline, c).unwrap_or_default();
                    let fv = sine_model(b, final_fit, c).unwrap_or_default();
                    bm.push(bv.norm());
                    bp.push(bv.arg().to_degrees());
                    fm.push(fv.norm());
                    fp.push(fv.arg().to_degrees());
                }
            }
            if f.is_empty() {
                continue;
            }
            for (what, y, lo, hi, yb, yf, yl) in [
                (
                    "magnitude",
                    &mag,
                    &mag_lo,
                    &mag_hi,
                    &bm,
                    &fm,
                    unit.to_string(),
                ),
                (
                    "phase",
                    &ph,
                    &ph_lo,
                    &ph_hi,
                    &bp,
                    &fp,
                    "degrees".to_string(),
                ),
            ] {
                let mut series = vec![
                    Series {
                        name: "measured".into(),
                        x: f.clone(),
                        y: y.clone(),
                        style: Style::Markers,
                    },
                    Series {
                        name: "measured − 2σ".into(),
                        x: f.clone(),
                        y: lo.clone(),
                        style: Style::Line,
                    },
                    Series {
                        name: "measured + 2σ".into(),
                        x: f.clone(),
                        y: hi.clone(),
                        style: Style::Line,
                    },
                    Series {
                        name: "baseline".into(),
                        x: f.clone(),
                        y: yb.clone(),
                        style: Style::Line,
                    },
                ];
                if extended {
                    series.push(Series {
                        name: "extended".into(),
                        x: f.clone(),
                        y: yf.clone(),
                        style: Style::Line,
                    });
                }
                let p = Plot {
                    title: format!("{chan} ({what}), {cfg}, {:.1} mm", a * 1e3),
                    x_label: "frequency, Hz".into(),
                    y_label: yl,
                    log_x: true,
                    series,
                };
                let name = format!("{tag}_{what}_{cfg}_a{:.1}mm.svg", a * 1e3).replace(' ', "_");
                p.draw(out, &name)?;
                plots.push((format!("{chan}, {what}: {cfg}, {:.1} mm", a * 1e3), name));
            }
        }
    }
    // Steps and quasi-static tests.
    for b in &blocks {
        let t = &m.tests[b.test];
        let rec = &ds.records[b.test];
        let BlockData::Series { windows, .. } = &b.data else {
            continue;
        };
        let tw: Vec<f64> = windows
            .iter()
            .map(|&(a, e)| 0.5 * (rec.time_s[a] + rec.time_s[e - 1]))
            .collect();
        let zw: Vec<f64> = windows
            .iter()
            .map(|&(a, e)| rec.displacement_m[a..e].iter().sum::<f64>() / (e - a) as f64 * 1e3)
            .collect();
        let (kind, chan, x, xl, yl) = match t.kind {
            TestKind::Step => (
                "step relaxation",
                "p_bellows",
                tw.clone(),
                "time, s",
                "bellows gauge pressure, Pa",
            ),
            TestKind::QuasiStatic => (
                "quasi-static loop",
                "force",
                zw.clone(),
                "displacement z, mm",
                "force (offset and drift profiled), N",
            ),
            _ => continue,
        };
        let (Some((meas, bmod)), Some((_, fmod))) = (
            series_model(b, baseline, chan),
            series_model(b, final_fit, chan),
        ) else {
            continue;
        };
        let style = if t.kind == TestKind::Step {
            Style::Line
        } else {
            Style::Markers
        };
        let mut series = vec![
            Series {
                name: "measured".into(),
                x: x.clone(),
                y: meas,
                style,
            },
            Series {
                name: "baseline".into(),
                x: x.clone(),
                y: bmod,
                style: Style::Line,
            },
        ];
        if extended {
            series.push(Series {
                name: "extended".into(),
                x: x.clone(),
                y: fmod,
                style: Style::Line,
            });
        }
        let p = Plot {
            title: format!("{kind}: {}", t.id),
            x_label: xl.into(),
            y_label: yl.into(),
            log_x: false,
            series,
        };
        let name = format!("{}.svg", t.id);
        p.draw(out, &name)?;
        plots.push((format!("{kind}: {}", t.id), name));
    }
    // report.md
    let mut s = String::new();
    let _ = writeln!(s, "# Identification of `{}`\n", m.name);
    let _ = writeln!(s, "Verdict: **{}**.\n", d.verdict);
    match d.verdict.as_str() {
        "no_significant_discrepancy" => {
            let _ = writeln!(
                s,
                "The baseline model (thesis chapter 2: Newton heat transfer, lumped pipe) fits every test within the noise: its objective J = {:.1} is below the 99 % quantile {:.1} of the bootstrap null (p = {:.3}).\n",
                d.baseline.fit.gof.objective,
                d.baseline.fit.gof.null_q99,
                d.baseline.fit.gof.p_value
            );
        }
        _ => {
            let _ = writeln!(
                s,
                "The baseline model does not fit: J = {:.1} against a bootstrap null whose 99 % quantile is {:.1} (p = {:.4}).\n",
                d.baseline.fit.gof.objective,
                d.baseline.fit.gof.null_q99,
                d.baseline.fit.gof.p_value
            );
        }
    }
    if !d.accepted.is_empty() {
        let _ = writeln!(s, "## What the baseline model missed\n");
        for a in &d.accepted {
            let _ = writeln!(s, "- **`{}`** — {}", a.mechanism, a.explanation);
            for (k, v) in &a.parameters {
                let ci = a.ci95[k];
                let _ = writeln!(
                    s,
                    "  - {k} = {v:.4e} (95 % interval {:.4e} … {:.4e})",
                    ci[0], ci[1]
                );
            }
        }
        let _ = writeln!(s);
    }
    if d.verdict == "ambiguous" {
        let _ = writeln!(
            s,
            "Two mechanisms explain the residual equally well: **{}**. The test that would separate them: {}.\n",
            d.ambiguous_between.join("** or **"),
            d.separating_test.clone().unwrap_or_default()
        );
    }
    if !d.remainder.is_empty() {
        let _ = writeln!(
            s,
            "## Where the unexplained residual lives\n\n| group | mean squared normalised residual | residuals |\n|---|---|---|"
        );
        for g in &d.remainder {
            let _ = writeln!(s, "| {} | {:.2} | {} |", g.group, g.mean_square, g.n);
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(
        s,
        "## Gain on held-out data\n\nHeld-out error ratio J_heldout(final)/J_heldout(baseline) = **{:.3}** (each fold refitted without its tests, then predicted; geometric mean over the folds the extension moves beyond the noise).\n\n| held-out fold | baseline J | final J | residuals |\n|---|---|---|---|",
        d.gain.heldout_error_ratio
    );
    for f in &d.gain.folds {
        let _ = writeln!(
            s,
            "| {} | {:.1} | {:.1} | {} |",
            f.fold, f.baseline_j, f.final_j, f.n
        );
    }
    let _ = writeln!(
        s,
        "\n## Candidates\n\n| round | mechanism | score | ΔJ | ΔBIC | LR p | Holm p | held-out ratio | accepted | why not |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for c in &d.candidates {
        let _ = writeln!(
            s,
            "| {} | `{}` | {:.1} | {:.1} | {:.1} | {:.4} | {:.4} | {:.3} | {} | {} |",
            c.round,
            c.mechanism,
            c.score,
            c.delta_j,
            c.delta_bic,
            c.lr_p_value,
            c.lr_p_holm,
            c.heldout_error_ratio,
            if c.accepted { "yes" } else { "no" },
            c.failed.join("; ")
        );
    }
    for (title, fs) in [
        ("Baseline parameters", &d.baseline),
        ("Final model parameters", &d.final_model),
    ] {
        let _ = writeln!(
            s,
            "\n## {title}\n\nJ = {:.1} over {} residuals, {} parameters, BIC {:.1}, goodness-of-fit p = {:.4}; scaled-Jacobian condition {:.3e}.\n\n| parameter | estimate | standard error | unit | identifiability |\n|---|---|---|---|---|",
            fs.fit.objective,
            fs.fit.n_residuals,
            fs.fit.n_params,
            fs.fit.bic,
            fs.fit.gof.p_value,
            fs.fit.condition
        );
        for (k, v) in &fs.parameters {
            let _ = writeln!(
                s,
                "| {k} | {v:.5e} | {:.3e} | {} | {} |",
                fs.se[k],
                fs.units[k],
                fs.fit.non_identifiable.get(k).cloned().unwrap_or_default()
            );
        }
    }
    let _ = writeln!(s, "\n## Residual signature of the baseline\n");
    for f in &d.signature {
        let _ = writeln!(s, "- `{}` = {:.3}: {}", f.name, f.value, f.reading);
    }
    let _ = writeln!(s, "\n## Decision path\n");
    for p in &d.decision_path {
        let _ = writeln!(s, "1. {p}");
    }
    let _ = writeln!(s, "\n## Plots\n");
    for (t, f) in &plots {
        let _ = writeln!(s, "### {t}\n\n![{t}]({f})\n");
    }
    let _ = writeln!(
        s,
        "Wall time of the identification: {:.1} s ({} threads).\n",
        d.wall_time_s,
        rayon::current_num_threads()
    );
    let _ = writeln!(s, "| stage | wall time, s |\n|---|---|");
    for st in &d.stage_times {
        let _ = writeln!(s, "| {} | {:.1} |", st.stage, st.wall_s);
    }
    write(out, "report.md", &s)
}
