//! Human-readable features of the baseline residual (step 4 of docs/identification.md#workflow):
//! where it lives and what shape it has. They explain the ranking in the report; the
//! ranking itself is the score statistic of each mechanism (how much of the residual its own
//! signature — its Jacobian direction at the null — can remove).

use super::objective::{BlockData, Objective};
use crate::dataset::TestKind;
use serde::Serialize;

/// One feature with its plain-language reading.
#[derive(Clone, Debug, Serialize)]
pub struct Feature {
    pub name: String,
    pub value: f64,
    pub reading: String,
}

/// Mean of squared normalised residuals of a group, with the number of residuals.
#[derive(Clone, Debug, Serialize)]
pub struct GroupMisfit {
    pub group: String,
    pub mean_square: f64,
    pub n: usize,
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// The features of a fit's residual and its misfit by group of tests.
pub struct ResidualFeatures {
    pub features: Vec<Feature>,
    /// One entry a group (sine configuration and band, time-domain kind and configuration),
    /// in the order of the group names.
    pub groups: Vec<GroupMisfit>,
}

/// Sum of squared normalised residuals of a group and their number.
#[derive(Default)]
struct GroupSum {
    sum_squares: f64,
    n: usize,
}

/// The loss deficit of one sine dwell's stiffness.
struct LossDeficit {
    frequency_hz: f64,
    amplitude_m: f64,
    /// −Im of the stiffness residual (model − data), in standard errors: positive = the
    /// model dissipates too little.
    sigma: f64,
}

/// Computes the features of a fit's residual `r`.
pub fn features(obj: &Objective<'_>, r: &[f64]) -> ResidualFeatures {
    let m = &obj.ds.manifest;
    let mut out = Vec::new();
    let mut groups: std::collections::BTreeMap<String, GroupSum> = Default::default();
    let mut add_group = |g: String, v: &[f64]| {
        let e = groups.entry(g).or_default();
        e.sum_squares += v.iter().map(|x| x * x).sum::<f64>();
        e.n += v.len();
    };
    let mut loss_excess: Vec<LossDeficit> = Vec::new();
    let mut tank_hf_long = Vec::new();
    let mut tank_hf_other = Vec::new();
    let mut bellows_lf = Vec::new();
    for b in &obj.blocks {
        let spec = &m.tests[b.test];
        let rb = &r[b.offset..b.offset + b.len];
        let config = spec
            .line
            .map(|k| m.lines[k].name.clone())
            .unwrap_or_else(|| "bellows".into());
        match &b.data {
            BlockData::Sine {
                frequency_hz,
                channels,
                ..
            } => {
                let band = if *frequency_hz < 1.0 {
                    "<1 Hz"
                } else if *frequency_hz < 5.0 {
                    "1–5 Hz"
                } else {
                    "≥5 Hz"
                };
                add_group(format!("sine {config}, {band}"), rb);
                let long = spec
                    .line
                    .map(|k| m.lines[k].length_m > 5.0)
                    .unwrap_or(false);
                for (ci, c) in channels.iter().enumerate() {
                    let pair = [rb[2 * ci], rb[2 * ci + 1]];
                    match c.name {
                        // model − data in Im K: negative = model lacks loss
                        "stiffness" => loss_excess.push(LossDeficit {
                            frequency_hz: *frequency_hz,
                            amplitude_m: spec.amplitude_m.unwrap_or(0.0),
                            sigma: -pair[1],
                        }),
                        "tank_gain" if *frequency_hz >= 10.0 => {
                            let v = pair[0] * pair[0] + pair[1] * pair[1];
                            if long {
                                tank_hf_long.push(v)
                            } else {
                                tank_hf_other.push(v)
                            }
                        }
                        "bellows_gain" if *frequency_hz < 1.0 => {
                            bellows_lf.push(pair[0] * pair[0] + pair[1] * pair[1])
                        }
                        _ => {}
                    }
                }
            }
            BlockData::Series { .. } => {
                add_group(format!("{} {config}", spec.kind.name()), rb);
            }
        }
    }
    if !loss_excess.is_empty() {
        let all: Vec<f64> = loss_excess.iter().map(|x| x.sigma).collect();
        out.push(Feature {
            name: "force_loss_deficit_sigma".into(),
            value: mean(&all),
            reading: "mean of (measured − model) imaginary part of the dynamic stiffness, in standard errors: positive = the model dissipates too little in the force channel".into(),
        });
        let mut amps: Vec<f64> = loss_excess.iter().map(|x| x.amplitude_m).collect();
        amps.sort_by(|a, b| a.partial_cmp(b).unwrap());
        amps.dedup_by(|a, b| (*a - *b).abs() < 1e-5);
        if amps.len() >= 2 {
            let lo: Vec<f64> = loss_excess
                .iter()
                .filter(|x| (x.amplitude_m - amps[0]).abs() < 1e-5)
                .map(|x| x.sigma)
                .collect();
            let hi: Vec<f64> = loss_excess
                .iter()
                .filter(|x| (x.amplitude_m - amps[amps.len() - 1]).abs() < 1e-5)
                .map(|x| x.sigma)
                .collect();
            out.push(Feature {
                name: "loss_deficit_small_over_large_amplitude".into(),
                value: mean(&lo) / mean(&hi),
                reading: format!(
                    "loss deficit at {:.1} mm over that at {:.1} mm, in standard errors (friction: grows at small amplitude; viscoelastic or delay: no amplitude dependence beyond the noise scaling)",
                    amps[0] * 1e3,
                    amps[amps.len() - 1] * 1e3
                ),
            });
        }
        // slope of loss deficit with frequency
        let fm = mean(
            &loss_excess
                .iter()
                .map(|x| x.frequency_hz)
                .collect::<Vec<_>>(),
        );
        let dm = mean(&all);
        let sxy: f64 = loss_excess
            .iter()
            .map(|x| (x.frequency_hz - fm) * (x.sigma - dm))
            .sum();
        let sxx: f64 = loss_excess
            .iter()
            .map(|x| (x.frequency_hz - fm).powi(2))
            .sum();
        out.push(Feature {
            name: "loss_deficit_slope_sigma_per_hz".into(),
            value: sxy / sxx.max(1e-12),
            reading: "trend of the loss deficit with frequency (a force-channel delay grows linearly with f; rubber dissipation is flat)".into(),
        });
    }
    if !tank_hf_long.is_empty() {
        out.push(Feature {
            name: "tank_gain_misfit_long_line_above_10hz".into(),
            value: mean(&tank_hf_long),
            reading: "mean squared normalised residual of the tank pressure above 10 Hz on lines longer than 5 m (pipe waves: large here, small on short lines)".into(),
        });
    }
    if !tank_hf_other.is_empty() {
        out.push(Feature {
            name: "tank_gain_misfit_short_line_above_10hz".into(),
            value: mean(&tank_hf_other),
            reading: "the same on the shorter lines".into(),
        });
    }
    if !bellows_lf.is_empty() {
        out.push(Feature {
            name: "bellows_gain_misfit_below_1hz".into(),
            value: mean(&bellows_lf),
            reading: "mean squared normalised residual of the bellows pressure below 1 Hz (heat transfer, leak)".into(),
        });
    }
    // step residual shape: early vs late sign
    let mut early = Vec::new();
    let mut late = Vec::new();
    for b in &obj.blocks {
        let spec = &m.tests[b.test];
        if spec.kind != TestKind::Step {
            continue;
        }
        if let BlockData::Series { windows, channels } = &b.data {
            let rec = &obj.ds.records[b.test];
            for (ci, c) in channels.iter().enumerate() {
                if c.name != "p_bellows" {
                    continue;
                }
                let rr = &r[b.offset + ci * windows.len()..b.offset + (ci + 1) * windows.len()];
                // after each displacement change, windows 2–20 s vs 20–200 s
                let z = &rec.displacement_m;
                let mut last_move_t = f64::NEG_INFINITY;
                for (w, &(a, e)) in windows.iter().enumerate() {
                    if (z[e - 1] - z[a]).abs() > 1e-4 {
                        last_move_t = rec.time_s[e - 1];
                        continue;
                    }
                    let dt = rec.time_s[a] - last_move_t;
                    let step_sign = 1.0;
                    if (2.0..20.0).contains(&dt) {
                        early.push(step_sign * rr[w]);
                    } else if (20.0..200.0).contains(&dt) {
                        late.push(step_sign * rr[w]);
                    }
                }
            }
        }
    }
    if !early.is_empty() && !late.is_empty() {
        let e2 = mean(&early.iter().map(|x| x * x).collect::<Vec<_>>());
        let l2 = mean(&late.iter().map(|x| x * x).collect::<Vec<_>>());
        out.push(Feature {
            name: "step_relaxation_misfit_early_over_late".into(),
            value: e2 / l2.max(1e-12),
            reading: "mean squared residual of the bellows pressure 2–20 s after a step over that 20–200 s after (both large: a single time constant cannot follow the relaxation)".into(),
        });
        out.push(Feature {
            name: "step_relaxation_misfit_late".into(),
            value: l2,
            reading:
                "mean squared residual 20–200 s after the steps (slow second time constant, leak)"
                    .into(),
        });
    }
    let groups = groups
        .into_iter()
        .map(|(g, GroupSum { sum_squares, n })| GroupMisfit {
            group: g,
            mean_square: sum_squares / n.max(1) as f64,
            n,
        })
        .collect();
    ResidualFeatures {
        features: out,
        groups,
    }
}
