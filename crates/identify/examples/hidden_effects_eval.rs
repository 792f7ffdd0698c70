//! The evaluation-sized sample of the hidden-effect checks (issue "How it is checked"), too
//! long for CI: generated datasets with one hidden library mechanism or none, identified with
//! the workflow as shipped, and the pass rates printed next to the rates required.
//!
//! Required rates (fixed before these seeds were run; the CI tests in
//! `tests/hidden_effects.rs` run one seed of each case):
//! - null (no hidden effect), seeds 5001–5020: `no_significant_discrepancy` in ≥ 19/20;
//! - each library mechanism, 5 seeds from its base seed (6001, 6101, …, 6701): the right
//!   name accepted in ≥ 4/5, its true magnitude parameter inside the reported 95 % interval
//!   with a held-out gain (ratio < 1) in ≥ 3/5.
//!
//! - the confusable pair (friction against viscoelasticity), seed 8001: with one sine
//!   amplitude and no slow tests `ambiguous` naming both; with the second amplitude in the
//!   data, `rubber_friction` accepted. Not met so far: at the generator's friction size the
//!   time-domain friction loop at a single amplitude already separates the two.
//!
//! `cargo run --release -p pneumetro-identify --example hidden_effects_eval [CASE …]`
//! (CASE: `none`, a mechanism name or `confusable_pair`; default all), `VERBOSE=1` prints each decision,
//! `SEEDS=N` runs only the first N seeds of each case (a quick look; the required rates are
//! judged on the full sample only).

use pneumetro_identify::synth::{Protocol, ProtocolOptions, Truth, generate_dataset};
use pneumetro_identify::workflow::{Diagnosis, IdentifyOptions, identify};

const MECHANISMS: [(&str, u64); 8] = [
    ("wall_thermal_inertia", 6001),
    ("pipe_wave", 6101),
    ("rubber_friction", 6201),
    ("rubber_viscoelastic", 6301),
    ("leakage", 6401),
    ("sensor_delay", 6501),
    ("eff_area_nonlinearity", 6601),
    ("emergency_spring_contact", 6701),
];

fn run(effect: &str, seed: u64, verbose: bool) -> (Diagnosis, Truth) {
    run_with(effect, seed, &ProtocolOptions::ci(), verbose)
}

fn run_with(
    effect: &str,
    seed: u64,
    protocol: &ProtocolOptions,
    verbose: bool,
) -> (Diagnosis, Truth) {
    let (ds, truth) = generate_dataset(effect, seed, &Protocol::new(protocol))
        .unwrap_or_else(|e| panic!("{effect} seed {seed}: {e}"));
    let opts = IdentifyOptions {
        candidate_iterations: 10,
        verbose,
        ..Default::default()
    };
    let d = identify(&ds, &opts)
        .unwrap_or_else(|e| panic!("{effect} seed {seed}: {e}"))
        .diagnosis;
    println!(
        "{effect} seed {seed}: verdict {}, accepted {:?}, held-out ratio {:.3}, {:.1} s",
        d.verdict,
        d.accepted
            .iter()
            .map(|a| a.mechanism.as_str())
            .collect::<Vec<_>>(),
        d.gain.heldout_error_ratio,
        d.wall_time_s
    );
    if verbose {
        let mut worst: Vec<_> = d.gain.per_test.iter().collect();
        worst.sort_by(|a, b| {
            (b.final_j / b.n as f64)
                .partial_cmp(&(a.final_j / a.n as f64))
                .unwrap()
        });
        for t in worst.iter().take(12) {
            println!(
                "  test {}: J {:.1} over {} (baseline {:.1})",
                t.test, t.final_j, t.n, t.baseline_j
            );
        }
        for a in &d.accepted {
            println!(
                "  accepted {} {:?} ci {:?}",
                a.mechanism, a.parameters, a.ci95
            );
        }
        println!("  truth {:?}", truth.effect_parameters);
    }
    (d, truth)
}

/// (named and accepted, true magnitude parameter inside the 95 % interval with a held-out gain)
fn recovered(d: &Diagnosis, truth: &Truth) -> (bool, bool) {
    let Some(a) = d.accepted.iter().find(|a| a.mechanism == truth.effect) else {
        return (false, false);
    };
    let (name, value) = &truth.effect_parameters[0];
    let inside = a
        .ci95
        .get(name)
        .is_some_and(|ci| ci[0] <= *value && *value <= ci[1]);
    (true, inside && d.gain.heldout_error_ratio < 1.0)
}

fn main() {
    let cases: Vec<String> = std::env::args().skip(1).collect();
    let wanted = |c: &str| cases.is_empty() || cases.iter().any(|x| x == c);
    let verbose = std::env::var("VERBOSE").is_ok_and(|v| v == "1");
    let limit: Option<u64> = std::env::var("SEEDS").ok().and_then(|v| v.parse().ok());
    let full = limit.is_none();
    let (null_n, mech_n) = (limit.unwrap_or(20).min(20), limit.unwrap_or(5).min(5));
    let verdict = |met: bool| match (full, met) {
        (false, _) => "partial sample, not judged",
        (true, true) => "met",
        (true, false) => "NOT met",
    };
    let t0 = std::time::Instant::now();
    let mut lines = Vec::new();
    let mut all_met = true;
    if wanted("none") {
        let ok = (5001..5001 + null_n)
            .filter(|&s| run("none", s, verbose).0.verdict == "no_significant_discrepancy")
            .count();
        let met = ok >= 19;
        all_met &= met;
        lines.push(format!(
            "| none (null) | no_significant_discrepancy {ok}/{null_n}, false alarms {}/{null_n} ({:.0} %) | required ≥ 19/20 | {} |",
            null_n as usize - ok,
            100.0 * (null_n as usize - ok) as f64 / null_n.max(1) as f64,
            verdict(met)
        ));
    }
    for (effect, base) in MECHANISMS {
        if !wanted(effect) {
            continue;
        }
        let base = std::env::var("BASE_SEED")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(base);
        let (mut named, mut inside, mut alone, mut in_ci, mut gain) = (0, 0, 0, 0, 0);
        let mut ratios = Vec::new();
        for s in base..base + mech_n {
            let (d, t) = run(effect, s, verbose);
            let (n, c) = recovered(&d, &t);
            named += n as usize;
            inside += c as usize;
            alone += (d.verdict == "explained"
                && d.accepted.len() == 1
                && d.accepted[0].mechanism == t.effect) as usize;
            if let Some(a) = d.accepted.iter().find(|a| a.mechanism == t.effect) {
                let (name, value) = &t.effect_parameters[0];
                in_ci += a
                    .ci95
                    .get(name)
                    .is_some_and(|ci| ci[0] <= *value && *value <= ci[1])
                    as usize;
            }
            gain += (d.gain.heldout_error_ratio < 1.0) as usize;
            ratios.push(d.gain.heldout_error_ratio);
        }
        ratios.sort_by(|a, b| a.partial_cmp(b).unwrap());
        let median = ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN);
        let met = named >= 4 && inside >= 3;
        all_met &= met;
        lines.push(format!(
            "| {effect} | accepted {named}/{mech_n}, alone {alone}/{mech_n}, truth in 95 % CI {in_ci}/{mech_n}, held-out gain {gain}/{mech_n} (median ratio {median:.3}); CI and gain together {inside}/{mech_n} | required accepted ≥ 4/5, CI and gain ≥ 3/5 | {} |",
            verdict(met)
        ));
    }
    if wanted("confusable_pair") {
        let mut one = ProtocolOptions::ci();
        one.name = "ci_one_amplitude".into();
        one.sine_series = vec![(Some(0), 0.0025), (Some(2), 0.0025), (None, 0.0025)];
        one.quasi_static = false;
        one.steps = false;
        let (d1, _) = run_with("rubber_friction", 8001, &one, verbose);
        let tied = d1.verdict == "ambiguous"
            && ["rubber_friction", "rubber_viscoelastic"]
                .iter()
                .all(|m| d1.ambiguous_between.iter().any(|a| a == m));
        let mut two = one.clone();
        two.name = "ci_two_amplitudes".into();
        two.sine_series = vec![
            (Some(0), 0.001),
            (Some(0), 0.0025),
            (Some(2), 0.001),
            (Some(2), 0.0025),
            (None, 0.0025),
        ];
        let (d2, _) = run_with("rubber_friction", 8001, &two, verbose);
        let resolved = d2.verdict != "ambiguous"
            && d2.accepted.iter().any(|a| a.mechanism == "rubber_friction");
        let met = tied && resolved;
        all_met &= met;
        lines.push(format!(
            "| confusable pair (seed 8001) | one amplitude → {} {:?}, two amplitudes → {} | required ambiguous between friction and viscoelasticity, then rubber_friction accepted | {} |",
            d1.verdict,
            d1.ambiguous_between,
            d2.verdict,
            if met { "met" } else { "NOT met" }
        ));
    }
    println!("---");
    println!("| case | measured | required | judgement |");
    println!("|---|---|---|---|");
    for l in &lines {
        println!("{l}");
    }
    println!(
        "all required rates {}; {:.0} s on {} threads",
        verdict(all_met),
        t0.elapsed().as_secs_f64(),
        rayon::current_num_threads()
    );
}
