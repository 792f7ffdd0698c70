//! Valves in time: a levelling valve with a ±3 mm dead band (Fig. 2.22a, §4.1.3) and a safety
//! valve, driven by a lever history, switched by located events (docs/numerics.md#discontinuities)
//! or by the smooth characteristic; air accounting closes.

mod common;

use std::sync::Arc;

use pneumetro_pneumatic::Circuit;
use pneumetro_pneumatic::rig::*;

const LEVELLED: &str = r#"
[initial]
gauge_pressure_pa = 3.0e5
[options]
switching = "SWITCHING"
[[chamber]]
name = "bellows"
kind = "bellows"
volume_m3 = 14.9e-3
volume_gradient_m2 = 0.135
effective_area_m2 = 0.134
effective_area_gradient_m = -0.352
heat_transfer = { model = "newton", h_w_per_k = 10.0 }
[[chamber]]
name = "tank"
kind = "tank"
volume_m3 = 27e-3
[[orifice]]
name = "orifice"
from = "bellows"
to = "tank"
model = "incompressible"
diameter_m = 0.009
loss_coefficient = 1.5
[[source]]
name = "supply"
gauge_pressure_pa = 8.0e5
[[levelling_valve]]
name = "lv"
chamber = "tank"
source = "supply"
lever = "lever"
conductance_table = { lever_m = [-0.02, -0.006, -0.003, 0.003, 0.006, 0.02], conductance_m3_per_s_pa = [4e-8, 2e-8, 0.0, 0.0, 2e-8, 4e-8] }
[[safety_valve]]
name = "sv"
chamber = "bellows"
lever = "lever"
engage_lever_m = -0.014
opening_travel_m = 0.001
conductance_m3_per_s_pa = 5e-8
"#;

fn run(switching: &str) -> (History, Arc<Circuit>) {
    let c = Arc::new(
        Circuit::from_toml_str(&LEVELLED.replace("SWITCHING", switching), "levelled.toml").unwrap(),
    );
    // Lever: +10 mm (admission), back to 0, −16 mm (exhaust and safety valve), back to 0.
    let lever = Motion::Ramps {
        points: vec![(0.01, 2.0), (0.0, 1.0), (-0.016, 2.0), (0.0, 1.0)],
        speed_m_per_s: 0.01,
    };
    let system =
        RigSystem::new(Plant::circuit(c.clone()), Motion::Hold, vec![]).with_lever_motion(lever);
    let h = system_history(system, 12.0, 0.1, &SolveSettings::default(), true).unwrap();
    (h, c)
}

#[test]
fn levelling_and_safety_valves_with_events() {
    let (h, _) = run("events");
    let stored = h.channel("air.stored_kg").unwrap();
    let supplied = h.channel("air.supplied_kg").unwrap();
    let exhausted = h.channel("air.exhausted_kg").unwrap();
    let sv = h.channel("sv.exhausted_kg").unwrap();
    let at = |t: f64| h.time_s.iter().position(|s| (s - t).abs() < 1e-9).unwrap();
    // Lever above the dead band from 0.3 s to 2.7 s: admission only.
    assert!(
        supplied[at(0.3)] < 1e-9 && supplied[at(3.0)] > 1e-3,
        "supplied {:?}",
        &supplied[..40]
    );
    assert!(exhausted[at(3.0)] == 0.0);
    // Nothing moves in the dead band (3.8–5.2 s, lever within ±3 mm on the way down).
    assert!((supplied[at(5.2)] - supplied[at(3.8)]).abs() < 1e-12 && exhausted[at(5.2)] == 0.0);
    // Exhaust below −3 mm; safety valve below −14 mm only.
    assert!(exhausted[at(12.0)] > exhausted[at(4.0)] + 1e-3);
    assert!(
        sv[at(4.5)] == 0.0 && sv[at(7.5)] > 1e-5,
        "safety valve {:?}",
        &sv[40..80]
    );
    // Accounting closes.
    for k in 0..stored.len() {
        let balance = stored[k] - stored[0] - supplied[k] + exhausted[k];
        assert!(
            balance.abs() < 1e-12 * stored[0],
            "t = {}: balance {balance:e}",
            h.time_s[k]
        );
    }
    // Four dead-band crossings for the levelling valve, two for the safety valve.
    assert!(h.stats.events >= 6, "{} events", h.stats.events);
    // Each valve opens at the zero of its characteristic (Fig. 2.22): every switch keeps the
    // integrator's history, none re-initialises (and none fails to).
    let s = &h.stats;
    println!("{s}");
    assert_eq!(s.continuous_switches, s.events, "{s}");
    assert_eq!((s.restarts, s.event_ic_failures), (0, 0), "{s}");
    // Per zone, the lever history 0 → +10 → 0 → −16 → 0 mm crosses each edge twice: the
    // supply edge +3 mm, the exhaust edge −3 mm and the safety valve's −14 mm.
    let names = run_root_names();
    assert_eq!(names.len(), s.root_firings.len());
    for (name, &n) in names.iter().zip(&s.root_firings) {
        assert_eq!(n, 2, "{name}: {n} firings");
    }
}

fn run_root_names() -> Vec<String> {
    use pneumetro_dae::Dae;
    let c = Arc::new(
        Circuit::from_toml_str(&LEVELLED.replace("SWITCHING", "events"), "levelled.toml").unwrap(),
    );
    let names = RigSystem::new(Plant::circuit(c), Motion::Hold, vec![]).root_names();
    assert!(names.iter().any(|n| n.starts_with("sv")), "{names:?}");
    names
}

/// The smooth characteristic (no events) gives the same air consumption.
#[test]
fn events_and_smooth_switching_agree() {
    let (he, _) = run("events");
    let (hs, _) = run("smooth");
    assert_eq!(hs.stats.events, 0);
    for ch in ["air.supplied_kg", "air.exhausted_kg", "bellows.pressure_pa"] {
        let (a, b) = (
            *he.channel(ch).unwrap().last().unwrap(),
            *hs.channel(ch).unwrap().last().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 1e-4, "{ch}: events {a}, smooth {b}");
    }
}
