//! The identification workflow (docs/identification.md#workflow; issue steps 2–6): fit the
//! baseline, test its fit against a calibrated null, rank library mechanisms by how much of
//! the residual their signature explains, refit the plausible ones with the extended model,
//! accept by LR (bootstrap null, Holm) + BIC + held-out gain + a physical parameter away from
//! its null, forward selection up to three mechanisms, verdict.

use super::baseline::{activate, baseline_objective};
use super::null::{gof_null, linear_refit, lr_null, p_value, quantile};
use super::objective::{BlockData, Objective};
use super::signature::{Feature, GroupMisfit, features};
use super::thresholds::*;
use crate::dataset::Dataset;
use crate::model::Numerics;
use crate::reduce::{ReduceError, TestReduction, reduce_dataset};
use crate::stats::criteria::{bic, holm_adjust};
use crate::stats::{LmOptions, Problem, Transform, Uncertainty, levenberg_marquardt, uncertainty};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::collections::BTreeMap;

/// Options of a run.
#[derive(Clone, Debug)]
pub struct IdentifyOptions {
    pub numerics: Numerics,
    pub gof_replicates: usize,
    pub lr_replicates: usize,
    pub seed: u64,
    pub max_rounds: usize,
    pub baseline_iterations: usize,
    pub candidate_iterations: usize,
    /// Print each decision to stderr as it is taken.
    pub verbose: bool,
}

impl Default for IdentifyOptions {
    fn default() -> Self {
        Self {
            numerics: Numerics::model(),
            gof_replicates: GOF_REPLICATES,
            lr_replicates: LR_REPLICATES,
            seed: 20260,
            max_rounds: MAX_ROUNDS,
            baseline_iterations: 30,
            candidate_iterations: 8,
            verbose: false,
        }
    }
}

/// Why identification could not run.
#[derive(Debug, thiserror::Error)]
pub enum IdentifyError {
    #[error(transparent)]
    Reduce(#[from] ReduceError),
    #[error("the {0} model could not be evaluated at its starting point (simulation failed)")]
    Evaluation(String),
}

/// A fitted model (baseline or extended).
#[derive(Clone, Debug)]
pub struct ModelFit {
    pub names: Vec<String>,
    pub units: Vec<String>,
    pub theta: Vec<f64>,
    pub objective: f64,
    pub residuals: Vec<f64>,
    pub jacobian: DMatrix<f64>,
    pub uncertainty: Uncertainty,
    /// Library indices of the active mechanisms, in order of acceptance.
    pub active: Vec<usize>,
    pub bic: f64,
    pub converged: bool,
}

/// Goodness of fit against the bootstrap null.
#[derive(Clone, Debug, Serialize)]
pub struct Gof {
    pub objective: f64,
    pub n_residuals: usize,
    pub n_params: usize,
    pub p_value: f64,
    pub null_median: f64,
    pub null_q99: f64,
    pub replicates: usize,
    pub passes: bool,
}

/// A refitted candidate.
#[derive(Clone, Debug, Serialize)]
pub struct CandidateReport {
    pub mechanism: String,
    pub round: usize,
    /// Linearised objective decrease along the mechanism's signature (ranking).
    pub score: f64,
    pub refitted: bool,
    pub delta_j: f64,
    pub delta_bic: f64,
    pub lr_p_value: f64,
    pub lr_p_holm: f64,
    pub heldout_error_ratio: f64,
    pub parameters: BTreeMap<String, f64>,
    pub ci95: BTreeMap<String, [f64; 2]>,
    pub accepted: bool,
    /// Conditions that failed (empty when accepted).
    pub failed: Vec<String>,
}

/// An accepted mechanism.
#[derive(Clone, Debug, Serialize)]
pub struct Accepted {
    pub mechanism: String,
    pub parameters: BTreeMap<String, f64>,
    pub ci95: BTreeMap<String, [f64; 2]>,
    pub explanation: String,
}

/// Per-test objective before and after.
#[derive(Clone, Debug, Serialize)]
pub struct TestGain {
    pub test: String,
    pub baseline_j: f64,
    pub final_j: f64,
    pub n: usize,
}

/// Held-out gain of the final model over the baseline.
#[derive(Clone, Debug, Serialize)]
pub struct Gain {
    pub heldout_error_ratio: f64,
    pub folds: Vec<FoldGain>,
    pub per_test: Vec<TestGain>,
}

/// One held-out fold.
#[derive(Clone, Debug, Serialize)]
pub struct FoldGain {
    pub fold: String,
    pub baseline_j: f64,
    pub final_j: f64,
    pub n: usize,
}

/// A fitted model as written to the report.
#[derive(Clone, Debug, Serialize)]
pub struct FitSummary {
    pub parameters: BTreeMap<String, f64>,
    pub se: BTreeMap<String, f64>,
    pub units: BTreeMap<String, String>,
    pub fit: FitStats,
}

/// Statistics of a fit.
#[derive(Clone, Debug, Serialize)]
pub struct FitStats {
    pub objective: f64,
    pub n_residuals: usize,
    pub n_params: usize,
    pub bic: f64,
    pub converged: bool,
    pub gof: Gof,
    pub non_identifiable: BTreeMap<String, String>,
    pub high_correlations: Vec<(String, String, f64)>,
    pub condition: f64,
}

/// The result of a run (`diagnosis.json`).
#[derive(Clone, Debug, Serialize)]
pub struct Diagnosis {
    pub verdict: String,
    pub accepted: Vec<Accepted>,
    pub candidates: Vec<CandidateReport>,
    pub baseline: FitSummary,
    #[serde(rename = "final")]
    pub final_model: FitSummary,
    pub gain: Gain,
    /// For `ambiguous`: the tied names and the test that would separate them.
    pub ambiguous_between: Vec<String>,
    pub separating_test: Option<String>,
    /// For `unexplained` (or a remainder after acceptance): where the residual lives.
    pub remainder: Vec<GroupMisfit>,
    pub signature: Vec<Feature>,
    pub decision_path: Vec<String>,
    /// Wall time of each stage (reduction, fits, bootstrap nulls, held-out checks), s.
    pub stage_times: Vec<StageTime>,
    pub wall_time_s: f64,
    pub dataset: String,
}

/// Wall time of one stage of a run.
#[derive(Clone, Debug, Serialize)]
pub struct StageTime {
    pub stage: String,
    pub wall_s: f64,
}

/// Records stage wall times as a run proceeds.
struct StageClock {
    last: std::time::Instant,
    stages: Vec<StageTime>,
}

impl StageClock {
    fn new() -> Self {
        Self {
            last: std::time::Instant::now(),
            stages: Vec::new(),
        }
    }
    /// Closes the stage that started at the previous call.
    fn lap(&mut self, stage: impl Into<String>) {
        let now = std::time::Instant::now();
        self.stages.push(StageTime {
            stage: stage.into(),
            wall_s: (now - self.last).as_secs_f64(),
        });
        self.last = now;
    }
}

/// A refitted candidate of a round: its report, its fit and its held-out objectives.
type RoundEntry = (CandidateReport, ModelFit, Vec<(f64, usize)>);

fn note(path: &mut Vec<String>, opts: &IdentifyOptions, t0: &std::time::Instant, s: String) {
    if opts.verbose {
        eprintln!("[{:7.1} s] {s}", t0.elapsed().as_secs_f64());
    }
    path.push(s);
}

fn make_objective<'a>(
    ds: &'a Dataset,
    red: &[TestReduction],
    opts: &IdentifyOptions,
    active: &[usize],
) -> Objective<'a> {
    let mut o = baseline_objective(ds, red, opts.numerics);
    for &mi in active {
        activate(&mut o, mi);
    }
    o
}

fn transforms(obj: &Objective<'_>) -> Vec<Transform> {
    obj.defs
        .iter()
        .map(|d| Transform::for_bounds(d.lower, d.upper))
        .collect()
}

fn fit(
    obj: &Objective<'_>,
    start: &[f64],
    iterations: usize,
    active: &[usize],
) -> Option<ModelFit> {
    let tr = transforms(obj);
    let f = levenberg_marquardt(
        obj,
        &tr,
        start,
        &LmOptions {
            max_iterations: iterations,
            ..Default::default()
        },
    )?;
    let names: Vec<String> = obj.defs.iter().map(|d| d.name.clone()).collect();
    let u = uncertainty(&f.jacobian, &names);
    Some(ModelFit {
        units: obj.defs.iter().map(|d| d.unit.clone()).collect(),
        bic: bic(f.objective, names.len(), f.residuals.len()),
        names,
        theta: f.theta,
        objective: f.objective,
        residuals: f.residuals,
        jacobian: f.jacobian,
        uncertainty: u,
        active: active.to_vec(),
        converged: f.converged,
    })
}

fn goodness(obj: &Objective<'_>, f: &ModelFit, opts: &IdentifyOptions, round: usize) -> Gof {
    let null = gof_null(
        obj,
        &f.jacobian,
        opts.gof_replicates,
        opts.seed.wrapping_add(round as u64 * 7919),
    );
    let p = p_value(f.objective, &null);
    Gof {
        objective: f.objective,
        n_residuals: f.residuals.len(),
        n_params: f.theta.len(),
        p_value: p,
        null_median: quantile(&null, 0.5),
        null_q99: quantile(&null, 0.99),
        replicates: null.len(),
        passes: p >= GOF_ALPHA,
    }
}

/// Shape-parameter probes of the signature score: (parameter index, values).
fn shape_probes(name: &str, start: &[f64]) -> Vec<Vec<f64>> {
    match name {
        "rubber_friction" => [2e-4, 1e-3, 4e-3]
            .iter()
            .map(|&x2| vec![start[0], x2])
            .collect(),
        "rubber_viscoelastic" => [-0.3, 0.0, 0.3]
            .iter()
            .map(|&a| vec![start[0], a])
            .collect(),
        "emergency_spring_contact" => [0.75, 0.9, 1.0]
            .iter()
            .map(|&g| vec![start[0], start[1] * g / 0.9])
            .collect(),
        _ => vec![start.to_vec()],
    }
}

/// Signature score of a mechanism at the current fit: the objective decrease achievable
/// along its direction (from its null to its probe values) once the fitted parameters'
/// directions are projected out. Returns (score, best probe, linearised magnitude factor).
fn score(obj: &Objective<'_>, f: &ModelFit, mi: usize) -> (f64, Vec<f64>, f64) {
    let m = &obj.mechanisms[mi];
    let start: Vec<f64> = m.params.iter().map(|p| p.start).collect();
    let base_p = obj.rig_params(&f.theta);
    let r0 = DVector::from_column_slice(&f.residuals);
    // orthonormal basis of the fitted directions
    let q = f.jacobian.clone().qr().q();
    let mut best = (0.0, start.clone(), 0.0);
    for probe in shape_probes(m.name, &start) {
        let mut p = base_p.clone();
        m.apply(&probe, &mut p);
        let Some(r1) = obj.residuals_for_params(&p) else {
            continue;
        };
        let g = DVector::from_column_slice(&r1) - &r0;
        let g_perp = &g - &q * (q.transpose() * &g);
        let gg = g_perp.norm_squared();
        if gg <= 0.0 {
            continue;
        }
        let c = g_perp.dot(&r0);
        let delta = -c / gg; // multiple of the probe step that minimises |r0 + δ g⊥|
        let two_sided = m.params[0].null > m.params[0].lower;
        if delta <= 0.0 && !two_sided {
            continue;
        }
        let s = c * c / gg;
        if s > best.0 {
            best = (s, probe, delta);
        }
    }
    best
}

/// Held-out folds: among the sine tests each line configuration, each amplitude, and the
/// bands below and above 3 Hz; among the step and quasi-static tests each initial pressure
/// (only categories with at least two groups).
fn folds(obj: &Objective<'_>) -> Vec<(String, Vec<bool>)> {
    let m = &obj.ds.manifest;
    let n = m.tests.len();
    let mut cats: Vec<Vec<(String, Vec<bool>)>> =
        vec![Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    let mut push = |cat: usize, name: String, t: usize| {
        let list = &mut cats[cat];
        if let Some(e) = list.iter_mut().find(|e| e.0 == name) {
            e.1[t] = true;
        } else {
            let mut v = vec![false; n];
            v[t] = true;
            list.push((name, v));
        }
    };
    for b in &obj.blocks {
        let spec = &m.tests[b.test];
        if spec.kind == crate::dataset::TestKind::Step
            || spec.kind == crate::dataset::TestKind::QuasiStatic
        {
            push(
                3,
                format!(
                    "slow tests at {:.0} bar",
                    spec.initial_pressure_gauge_pa / 1e5
                ),
                b.test,
            );
        }
        if let BlockData::Sine { frequency_hz, .. } = &b.data {
            let spec = &m.tests[b.test];
            let cfg = spec
                .line
                .map(|k| m.lines[k].name.clone())
                .unwrap_or_else(|| "bellows".into());
            push(0, format!("configuration {cfg}"), b.test);
            push(
                1,
                format!("amplitude {:.1} mm", spec.amplitude_m.unwrap_or(0.0) * 1e3),
                b.test,
            );
            push(
                2,
                if *frequency_hz < 3.0 {
                    "band below 3 Hz".into()
                } else {
                    "band from 3 Hz".into()
                },
                b.test,
            );
        }
    }
    cats.into_iter()
        .filter(|c| c.len() >= 2)
        .flatten()
        .collect()
}

/// Held-out objective of a fitted model per fold: one Gauss–Newton step on the training rows
/// from θ̂, then the held-out blocks re-simulated at the training estimate.
fn heldout(obj: &Objective<'_>, f: &ModelFit, folds: &[(String, Vec<bool>)]) -> Vec<(f64, usize)> {
    let tr = transforms(obj);
    folds
        .iter()
        .map(|(_, held)| {
            let mut rows = Vec::new();
            for b in &obj.blocks {
                if !held[b.test] {
                    rows.extend(b.offset..b.offset + b.len);
                }
            }
            let j = DMatrix::from_fn(rows.len(), f.theta.len(), |i, k| f.jacobian[(rows[i], k)]);
            let r = DVector::from_iterator(rows.len(), rows.iter().map(|&i| f.residuals[i]));
            // Levenberg-damped Gauss–Newton step (μ = 1 % of each diagonal of JᵀJ), so that
            // directions the training rows barely determine do not jump.
            let jt = j.transpose();
            let mut a = &jt * &j;
            for k in 0..a.nrows() {
                a[(k, k)] *= 1.0 + HELDOUT_DAMPING;
                a[(k, k)] += 1e-300;
            }
            let g = &jt * (-&r);
            let delta = a
                .clone()
                .cholesky()
                .map(|c| c.solve(&g))
                .unwrap_or_else(|| linear_refit(&j, &(-r.clone())).1);
            let theta: Vec<f64> = f
                .theta
                .iter()
                .zip(delta.iter())
                .zip(&tr)
                .map(|((t, d), tr)| {
                    let v = t + d;
                    let lo = tr.to_param(-30.0);
                    let hi = tr.to_param(30.0);
                    v.clamp(lo, hi)
                })
                .collect();
            let p = obj.rig_params(&theta);
            let rr = obj
                .residuals_for_tests(&p, held, &f.residuals)
                .unwrap_or_else(|| f.residuals.clone());
            let mut jh = 0.0;
            let mut n = 0;
            for b in &obj.blocks {
                if held[b.test] {
                    jh += rr[b.offset..b.offset + b.len]
                        .iter()
                        .map(|v| v * v)
                        .sum::<f64>();
                    n += b.len;
                }
            }
            (jh, n)
        })
        .collect()
}

/// Held-out error ratio of a model against a reference, over the folds whose held-out
/// prediction the change moves beyond the noise (|ΔJ| > 3·√(2n)): the geometric mean of the
/// per-fold ratios J_heldout(model)/J_heldout(reference), so that no single fold of large
/// misfit dominates; 1 when no fold moves.
pub fn heldout_ratio(model: &[(f64, usize)], reference: &[(f64, usize)]) -> f64 {
    let mut s = 0.0;
    let mut k = 0usize;
    for (m, r) in model.iter().zip(reference) {
        if (m.0 - r.0).abs() > 3.0 * (2.0 * r.1 as f64).sqrt() && m.0 > 0.0 && r.0 > 0.0 {
            s += (m.0 / r.0).ln();
            k += 1;
        }
    }
    if k == 0 { 1.0 } else { (s / k as f64).exp() }
}

fn summary(obj: &Objective<'_>, f: &ModelFit, gof: Gof) -> FitSummary {
    let mut parameters = BTreeMap::new();
    let mut se = BTreeMap::new();
    let mut units = BTreeMap::new();
    let mut ni = BTreeMap::new();
    let mut hc = Vec::new();
    for (k, n) in f.names.iter().enumerate() {
        parameters.insert(n.clone(), f.theta[k]);
        se.insert(n.clone(), f.uncertainty.se[k]);
        units.insert(n.clone(), f.units[k].clone());
        if f.uncertainty.non_identifiable[k] {
            ni.insert(n.clone(), f.uncertainty.reasons[k].clone());
        }
        for j in k + 1..f.names.len() {
            let c = f.uncertainty.correlation[k][j];
            if c.abs() > 0.95 {
                hc.push((n.clone(), f.names[j].clone(), c));
            }
        }
    }
    let _ = obj;
    FitSummary {
        parameters,
        se,
        units,
        fit: FitStats {
            objective: f.objective,
            n_residuals: f.residuals.len(),
            n_params: f.theta.len(),
            bic: f.bic,
            converged: f.converged,
            gof,
            non_identifiable: ni,
            high_correlations: hc,
            condition: f.uncertainty.condition,
        },
    }
}

/// The test that would separate two tied mechanisms: the amplitude series when exactly one
/// of them depends on the amplitude (friction: loss ∝ 1/X), else both discriminating tests.
fn separating_test(lib: &[crate::mechanism::Mechanism], a: &str, b: &str) -> String {
    let amplitude_dependent = |n: &str| n == "rubber_friction" || n == "emergency_spring_contact";
    if amplitude_dependent(a) != amplitude_dependent(b) {
        let (dep, indep) = if amplitude_dependent(a) {
            (a, b)
        } else {
            (b, a)
        };
        return format!(
            "sine dwells at a second amplitude: {dep} changes the loss stiffness with the amplitude, {indep} does not"
        );
    }
    let test = |n: &str| {
        lib.iter()
            .find(|m| m.name == n)
            .map(|m| m.discriminating_test)
            .unwrap_or("")
    };
    format!("{a}: {}; {b}: {}", test(a), test(b))
}

/// Runs the whole workflow on a dataset.
pub fn identify(
    ds: &Dataset,
    opts: &IdentifyOptions,
) -> Result<(Diagnosis, Vec<TestReduction>, Vec<ModelFit>), IdentifyError> {
    let t0 = std::time::Instant::now();
    let mut clock = StageClock::new();
    let red = reduce_dataset(ds)?;
    clock.lap("reduction");
    let mut path = Vec::new();
    // Step 2: baseline.
    let base_obj = make_objective(ds, &red, opts, &[]);
    let start: Vec<f64> = base_obj.defs.iter().map(|d| d.start).collect();
    let base_fit = fit(&base_obj, &start, opts.baseline_iterations, &[])
        .ok_or_else(|| IdentifyError::Evaluation("baseline".into()))?;
    clock.lap("baseline fit");
    let base_gof = goodness(&base_obj, &base_fit, opts, 0);
    clock.lap("baseline goodness-of-fit null");
    note(
        &mut path,
        opts,
        &t0,
        format!(
            "baseline: J = {:.1} over {} residuals, {} parameters; bootstrap p = {:.4} (99 % null quantile {:.1})",
            base_fit.objective,
            base_fit.residuals.len(),
            base_fit.theta.len(),
            base_gof.p_value,
            base_gof.null_q99
        ),
    );
    let (signature, base_groups) = features(&base_obj, &base_fit.residuals);
    let fold_list = folds(&base_obj);
    let base_heldout = heldout(&base_obj, &base_fit, &fold_list);
    clock.lap("baseline signature and held-out folds");
    let mut current = base_fit.clone();
    let mut current_gof = base_gof.clone();
    let mut current_heldout = base_heldout.clone();
    let mut accepted: Vec<Accepted> = Vec::new();
    let mut candidates: Vec<CandidateReport> = Vec::new();
    let mut verdict = String::new();
    let mut ambiguous = Vec::new();
    let mut separating = None;
    let mut fits = vec![base_fit.clone()];
    if base_gof.passes {
        verdict = "no_significant_discrepancy".into();
        note(&mut path, opts, &t0, "goodness of fit passes: stop".into());
    } else {
        for round in 1..=opts.max_rounds {
            let cur_obj = make_objective(ds, &red, opts, &current.active);
            // Step 4: rank by signature score.
            let mut scored: Vec<(usize, f64, Vec<f64>, f64)> = (0..cur_obj.mechanisms.len())
                .filter(|mi| {
                    !current.active.contains(mi) && cur_obj.mechanisms[*mi].applicable(&ds.manifest)
                })
                .map(|mi| {
                    let (s, probe, d) = score(&cur_obj, &current, mi);
                    (mi, s, probe, d)
                })
                .collect();
            scored.sort_by(|a, b| b.1.partial_cmp(&a.1).unwrap());
            clock.lap(format!("round {round}: signature scores"));
            note(
                &mut path,
                opts,
                &t0,
                format!(
                    "round {round}: signature scores {}",
                    scored
                        .iter()
                        .map(|s| format!("{} {:.1}", cur_obj.mechanisms[s.0].name, s.1))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            );
            let top = scored.first().map(|s| s.1).unwrap_or(0.0);
            let plausible: Vec<_> = scored
                .iter()
                .filter(|s| s.1 >= SCORE_MIN && s.1 >= SCORE_RELATIVE_MIN * top)
                .take(MAX_REFITS_PER_ROUND)
                .cloned()
                .collect();
            for s in scored
                .iter()
                .filter(|s| s.1 < SCORE_MIN || !plausible.iter().any(|p| p.0 == s.0))
            {
                candidates.push(CandidateReport {
                    mechanism: cur_obj.mechanisms[s.0].name.into(),
                    round,
                    score: s.1,
                    refitted: false,
                    delta_j: 0.0,
                    delta_bic: f64::NAN,
                    lr_p_value: f64::NAN,
                    lr_p_holm: f64::NAN,
                    heldout_error_ratio: f64::NAN,
                    parameters: BTreeMap::new(),
                    ci95: BTreeMap::new(),
                    accepted: false,
                    failed: vec![if s.1 < SCORE_MIN {
                        format!("signature score {:.1} below {SCORE_MIN}", s.1)
                    } else {
                        format!("signature score below {SCORE_RELATIVE_MIN} of the round's best, or not among the best {MAX_REFITS_PER_ROUND}")
                    }],
                });
            }
            // Step 5: refit each plausible candidate.
            let mut round_reports: Vec<RoundEntry> = Vec::new();
            for (mi, sc, probe, delta) in &plausible {
                let mut active = current.active.clone();
                active.push(*mi);
                let ext_obj = make_objective(ds, &red, opts, &active);
                let m = &ext_obj.mechanisms[*mi];
                let mut th = current.theta.clone();
                for (k, ps) in m.params.iter().enumerate() {
                    let mut v = probe[k];
                    if k == 0 && ps.null.is_finite() {
                        v = ps.null + (probe[0] - ps.null) * delta.clamp(0.05, 20.0);
                    }
                    th.push(v.clamp(
                        ps.lower + 1e-3 * (ps.upper - ps.lower),
                        ps.upper - 1e-3 * (ps.upper - ps.lower),
                    ));
                }
                let refit = fit(&ext_obj, &th, opts.candidate_iterations, &active);
                clock.lap(format!("round {round}: {} refit", m.name));
                let Some(ef) = refit else {
                    note(
                        &mut path,
                        opts,
                        &t0,
                        format!("round {round}: {} could not be refitted", m.name),
                    );
                    continue;
                };
                if opts.verbose {
                    eprintln!(
                        "[{:7.1} s] round {round}: refitted {} (J = {:.1}, {} parameters, {})",
                        t0.elapsed().as_secs_f64(),
                        m.name,
                        ef.objective,
                        ef.theta.len(),
                        if ef.converged {
                            "converged"
                        } else {
                            "iteration limit reached"
                        }
                    );
                }
                let n_base = current.theta.len();
                let dj = current.objective - ef.objective;
                let dbic = current.bic - ef.bic;
                let bcol = (m.params[0].null <= m.params[0].lower).then_some(n_base);
                let lr = lr_null(
                    &ext_obj,
                    &ef.jacobian,
                    &(0..n_base).collect::<Vec<_>>(),
                    bcol,
                    opts.lr_replicates,
                    opts.seed.wrapping_add(*mi as u64 * 104729 + round as u64),
                );
                let p = p_value(dj, &lr);
                clock.lap(format!("round {round}: {} LR null", m.name));
                let ho = heldout(&ext_obj, &ef, &fold_list);
                clock.lap(format!("round {round}: {} held-out folds", m.name));
                let ratio = heldout_ratio(&ho, &current_heldout);
                let tr = transforms(&ext_obj);
                let mut params = BTreeMap::new();
                let mut ci = BTreeMap::new();
                let mut failed = Vec::new();
                for (k, ps) in m.params.iter().enumerate() {
                    let i = n_base + k;
                    let v = ef.theta[i];
                    let se = ef.uncertainty.se[i];
                    params.insert(ps.name.to_string(), v);
                    ci.insert(ps.name.to_string(), [v - 1.96 * se, v + 1.96 * se]);
                    if ps.null.is_finite() {
                        let away = if ps.null <= ps.lower {
                            v - 1.96 * se > ps.null
                        } else {
                            (v - ps.null).abs() > 1.96 * se
                        };
                        if !away {
                            failed.push(format!(
                                "{} = {v:.4e} ± {:.2e}: 95 % interval includes its null {}",
                                ps.name,
                                1.96 * se,
                                ps.null
                            ));
                        }
                        // a magnitude whose null is its lower bound is checked against its upper bound only
                        // (closeness to the null is what the interval test above is for)
                        let at_bound = if ps.null <= ps.lower {
                            v > ps.upper - AT_BOUND_FRACTION * (ps.upper - ps.lower)
                        } else {
                            tr[i].near_bound(v, AT_BOUND_FRACTION)
                        };
                        if at_bound && away {
                            failed.push(format!(
                                "{} = {v:.4e} at a bound of [{}, {}]",
                                ps.name, ps.lower, ps.upper
                            ));
                        }
                    }
                    if !se.is_finite() {
                        failed.push(format!("{} not identifiable", ps.name));
                    }
                }
                if m.params.iter().all(|ps| !ps.null.is_finite()) {
                    failed.push("no magnitude parameter".into());
                }
                if dbic <= DELTA_BIC_MIN {
                    failed.push(format!("ΔBIC {dbic:.1} ≤ {DELTA_BIC_MIN}"));
                }
                if ratio > HELDOUT_RATIO_MAX {
                    failed.push(format!(
                        "held-out error ratio {ratio:.3} > {HELDOUT_RATIO_MAX}"
                    ));
                }
                round_reports.push((
                    CandidateReport {
                        mechanism: m.name.into(),
                        round,
                        score: *sc,
                        refitted: true,
                        delta_j: dj,
                        delta_bic: dbic,
                        lr_p_value: p,
                        lr_p_holm: f64::NAN,
                        heldout_error_ratio: ratio,
                        parameters: params,
                        ci95: ci,
                        accepted: false,
                        failed,
                    },
                    ef,
                    ho,
                ));
            }
            let adj = holm_adjust(
                &round_reports
                    .iter()
                    .map(|r| r.0.lr_p_value)
                    .collect::<Vec<_>>(),
            );
            for (r, a) in round_reports.iter_mut().zip(&adj) {
                r.0.lr_p_holm = *a;
                if *a >= FAMILY_ALPHA {
                    r.0.failed
                        .push(format!("LR test Holm-adjusted p = {a:.4} ≥ {FAMILY_ALPHA}"));
                }
            }
            let mut passing: Vec<usize> = (0..round_reports.len())
                .filter(|&i| round_reports[i].0.failed.is_empty())
                .collect();
            passing.sort_by(|&a, &b| {
                round_reports[b]
                    .0
                    .delta_bic
                    .partial_cmp(&round_reports[a].0.delta_bic)
                    .unwrap()
            });
            for r in &round_reports {
                note(
                    &mut path,
                    opts,
                    &t0,
                    format!(
                        "round {round}: {} ΔJ = {:.1}, ΔBIC = {:.1}, LR p = {:.4} (Holm {:.4}), held-out ratio {:.3}{}",
                        r.0.mechanism,
                        r.0.delta_j,
                        r.0.delta_bic,
                        r.0.lr_p_value,
                        r.0.lr_p_holm,
                        r.0.heldout_error_ratio,
                        if r.0.failed.is_empty() {
                            ": passes".to_string()
                        } else {
                            format!(": fails ({})", r.0.failed.join("; "))
                        }
                    ),
                );
            }
            if passing.is_empty() {
                for r in round_reports {
                    candidates.push(r.0);
                }
                note(
                    &mut path,
                    opts,
                    &t0,
                    format!("round {round}: no candidate accepted"),
                );
                break;
            }
            let best = passing[0];
            if passing.len() >= 2 {
                let second = passing[1];
                // Non-nested comparison (Vuong 1989): J_a − J_b has a noise standard deviation
                // of about 2·|r_a − r_b| (the weighted residuals' difference), so a gap below
                // z times that is not evidence for either; below TIE_DELTA_BIC neither.
                let d: f64 = round_reports[best]
                    .1
                    .residuals
                    .iter()
                    .zip(&round_reports[second].1.residuals)
                    .map(|(x, y)| (x - y) * (x - y))
                    .sum::<f64>()
                    .sqrt();
                let gap = round_reports[best].0.delta_bic - round_reports[second].0.delta_bic;
                let tie_limit = TIE_DELTA_BIC.max(TIE_Z * 2.0 * d);
                if gap < tie_limit {
                    let a = round_reports[best].0.mechanism.clone();
                    let b = round_reports[second].0.mechanism.clone();
                    separating = Some(separating_test(&cur_obj.mechanisms, &a, &b));
                    note(
                        &mut path,
                        opts,
                        &t0,
                        format!(
                            "round {round}: {a} and {b} tie (ΔBIC differ by {gap:.1} < {tie_limit:.1} = max({TIE_DELTA_BIC}, {TIE_Z}·2·|r_a − r_b|)): ambiguous"
                        ),
                    );
                    ambiguous = vec![a, b];
                    verdict = "ambiguous".into();
                    for r in round_reports {
                        candidates.push(r.0);
                    }
                    break;
                }
            }
            let (mut rep, ef, ho) = round_reports.swap_remove(best);
            rep.accepted = true;
            let mi = *ef.active.last().expect("extended");
            accepted.push(Accepted {
                mechanism: rep.mechanism.clone(),
                parameters: rep.parameters.clone(),
                ci95: rep.ci95.clone(),
                explanation: cur_obj.mechanisms[mi].explanation.into(),
            });
            candidates.push(rep);
            for r in round_reports {
                candidates.push(r.0);
            }
            let ext_obj = make_objective(ds, &red, opts, &ef.active);
            current_gof = goodness(&ext_obj, &ef, opts, round);
            clock.lap(format!("round {round}: goodness-of-fit null"));
            note(
                &mut path,
                opts,
                &t0,
                format!(
                    "round {round}: accepted {}; goodness of fit now p = {:.4}",
                    accepted.last().unwrap().mechanism,
                    current_gof.p_value
                ),
            );
            current = ef;
            current_heldout = ho;
            fits.push(current.clone());
            if current_gof.passes {
                verdict = "explained".into();
                break;
            }
        }
        if verdict.is_empty() {
            verdict = "unexplained".into();
        }
    }
    let final_obj = make_objective(ds, &red, opts, &current.active);
    let (_, final_groups) = features(&final_obj, &current.residuals);
    let remainder = if verdict == "unexplained" || (verdict == "explained" && !current_gof.passes) {
        let mut g = final_groups.clone();
        g.sort_by(|a, b| b.mean_square.partial_cmp(&a.mean_square).unwrap());
        g.into_iter().take(6).collect()
    } else {
        Vec::new()
    };
    let _ = base_groups;
    let mut per_test = Vec::new();
    for b in &base_obj.blocks {
        let jb: f64 = base_fit.residuals[b.offset..b.offset + b.len]
            .iter()
            .map(|v| v * v)
            .sum();
        let jf: f64 = current.residuals[b.offset..b.offset + b.len]
            .iter()
            .map(|v| v * v)
            .sum();
        per_test.push(TestGain {
            test: ds.manifest.tests[b.test].id.clone(),
            baseline_j: jb,
            final_j: jf,
            n: b.len,
        });
    }
    let fold_gain: Vec<FoldGain> = fold_list
        .iter()
        .zip(base_heldout.iter().zip(&current_heldout))
        .map(|((name, _), (b, f))| FoldGain {
            fold: name.clone(),
            baseline_j: b.0,
            final_j: f.0,
            n: b.1,
        })
        .collect();
    let final_ratio = heldout_ratio(&current_heldout, &base_heldout);
    clock.lap("final summary");
    let diag = Diagnosis {
        verdict,
        accepted,
        candidates,
        baseline: summary(&base_obj, &base_fit, base_gof),
        final_model: summary(&final_obj, &current, current_gof),
        gain: Gain {
            heldout_error_ratio: final_ratio,
            folds: fold_gain,
            per_test,
        },
        ambiguous_between: ambiguous,
        separating_test: separating,
        remainder,
        signature,
        decision_path: path,
        stage_times: clock.stages,
        wall_time_s: t0.elapsed().as_secs_f64(),
        dataset: ds.manifest.name.clone(),
    };
    let _ = Problem::n_params(&final_obj);
    Ok((diag, red, fits))
}
