//! The baseline model's parameters (docs/identification.md#workflow, step 2: V_b0, dV_b/dz, A_e0, dA_e/dz, h_eq of
//! bellows and tank, the loss coefficient of each line, the moving mass; the force offset is
//! profiled per test) with starting values from the reductions (thesis §3.2.2: deflate line
//! for A_e, isothermal relations Eq. 3.4 for the volumes).

use super::objective::{Affects, Objective, ParamDef, build_blocks, setup_of};
use crate::dataset::{Assembly, Dataset, TestKind};
use crate::mechanism::{Mechanism, library};
use crate::model::{Numerics, RigParameters};
use crate::reduce::TestReduction;

fn def(name: &str, unit: &str, lower: f64, upper: f64, start: f64, affects: Affects) -> ParamDef {
    ParamDef {
        name: name.into(),
        unit: unit.into(),
        lower,
        upper,
        start: start.clamp(
            lower + 1e-3 * (upper - lower),
            upper - 1e-3 * (upper - lower),
        ),
        null: f64::NAN,
        affects,
        mechanism: None,
    }
}

/// A quasi-static branch of a bellows + tank test: its relative pressure slope and the line
/// to the tank.
struct TankBranchSlope {
    /// −(dp/dz)/p_abs, 1/m.
    ratio_per_m: f64,
    /// Manifest index of the line (none: the bellows alone).
    line: Option<usize>,
}

/// Starting values from the reductions.
pub fn initial_guess(ds: &Dataset, red: &[TestReduction]) -> RigParameters {
    let m = &ds.manifest;
    let mut p = RigParameters::baseline(m.lines.len());
    p.moving_mass_kg = m.bellows.base_mass_kg.unwrap_or(0.0);
    let defl: Vec<f64> = red
        .iter()
        .filter_map(|r| match r {
            TestReduction::Deflate(d) => Some(d.effective_area_m2),
            _ => None,
        })
        .collect();
    let d = m.bellows.upper_plate_diameter_m;
    p.ae0_m2 = if defl.is_empty() {
        0.7 * 0.25 * std::f64::consts::PI * d * d
    } else {
        defl.iter().sum::<f64>() / defl.len() as f64
    };
    // Isothermal quasi-static slopes: d(p_abs)/dz ≈ −p·(dV/dz)/V_total (Eq. 3.1).
    let pa = m.ambient.pressure_pa;
    let mut r_b = Vec::new();
    let mut r_bt = Vec::new();
    for ((t, _), r) in ds.tests().zip(red) {
        if let TestReduction::QuasiStatic(q) = r {
            let p_abs = t.initial_pressure_gauge_pa + pa;
            for b in &q.branches {
                let ratio = -b.pressure_slope_pa_per_m / p_abs;
                match t.assembly {
                    Assembly::Bellows => r_b.push(ratio),
                    Assembly::BellowsTank => r_bt.push(TankBranchSlope {
                        ratio_per_m: ratio,
                        line: t.line,
                    }),
                }
            }
        }
    }
    if let (false, false, Some(tank)) = (r_b.is_empty(), r_bt.is_empty(), m.tank.as_ref()) {
        let rb = r_b.iter().sum::<f64>() / r_b.len() as f64;
        let rbt = r_bt.iter().map(|x| x.ratio_per_m).sum::<f64>() / r_bt.len() as f64;
        let line_v = r_bt[0]
            .line
            .map(|k| {
                0.25 * std::f64::consts::PI * m.lines[k].diameter_m.powi(2) * m.lines[k].length_m
            })
            .unwrap_or(0.0);
        let vt = tank.volume_m3 + line_v;
        if rb > rbt && rbt > 0.0 {
            let v0 = vt * rbt / (rb - rbt);
            p.v_b0_m3 = v0.clamp(0.002, 0.2);
            p.dvb_dz_m2 = (rb * v0).clamp(0.01, 1.0);
        }
    }
    // dA_e/dz from the quasi-static force–pressure ratio against height.
    let mut num = 0.0;
    let mut den = 0.0;
    for ((t, rec), r) in ds.tests().zip(red) {
        if let (TestReduction::QuasiStatic(_), Some(f), Some(pb)) =
            (r, rec.force_n.as_ref(), rec.p_bellows_gauge_pa.as_ref())
        {
            let _ = t;
            let n = rec.len();
            let zm = rec.displacement_m.iter().sum::<f64>() / n as f64;
            let am: f64 = (0..n).map(|i| f[i] / pb[i].max(1e4)).sum::<f64>() / n as f64;
            for i in 0..n {
                let a = f[i] / pb[i].max(1e4);
                num += (rec.displacement_m[i] - zm) * (a - am);
                den += (rec.displacement_m[i] - zm).powi(2);
            }
        }
    }
    if den > 0.0 {
        p.dae_dz_m = (num / den).clamp(-1.5, 1.5);
    }
    p
}

/// The objective of the baseline model (mechanisms inactive) for a dataset.
pub fn baseline_objective<'a>(
    ds: &'a Dataset,
    red: &[TestReduction],
    numerics: Numerics,
) -> Objective<'a> {
    let m = &ds.manifest;
    let g = initial_guess(ds, red);
    let has_tank = m
        .tests
        .iter()
        .any(|t| t.assembly == Assembly::BellowsTank && t.kind != TestKind::Deflate);
    let mut defs = vec![
        def("v_b0_m3", "m³", 0.002, 0.2, g.v_b0_m3, Affects::All),
        def("dvb_dz_m2", "m²", 0.01, 1.0, g.dvb_dz_m2, Affects::All),
        def("ae0_m2", "m²", 0.01, 1.0, g.ae0_m2, Affects::All),
        def("dae_dz_m", "m", -3.0, 3.0, g.dae_dz_m, Affects::All),
        def(
            "h_bellows_w_per_k",
            "W/K",
            0.05,
            300.0,
            g.h_bellows_w_per_k,
            Affects::All,
        ),
    ];
    if has_tank {
        defs.push(def(
            "h_tank_w_per_k",
            "W/K",
            0.05,
            300.0,
            g.h_tank_w_per_k,
            Affects::Tank,
        ));
    }
    for (k, l) in m.lines.iter().enumerate() {
        if m.tests
            .iter()
            .any(|t| t.line == Some(k) && t.kind != TestKind::Deflate)
        {
            defs.push(def(
                &format!("line_loss_{}", l.name),
                "-",
                0.2,
                2000.0,
                g.line_loss[k],
                Affects::Line(k),
            ));
        }
    }
    if m.tests.iter().any(|t| t.kind == TestKind::Sine) {
        let m0 = m.bellows.base_mass_kg.unwrap_or(0.0);
        defs.push(def(
            "moving_mass_kg",
            "kg",
            0.0,
            (3.0 * m0).max(500.0),
            m0.max(1.0),
            Affects::NonDeflate,
        ));
    }
    let blocks = build_blocks(ds, red);
    let n_residuals = blocks.iter().map(|b| b.len).sum();
    let setups = ds.tests().map(|(t, _)| setup_of(ds, t)).collect();
    Objective {
        ds,
        blocks,
        setups,
        defs,
        mechanisms: library(m),
        active: Vec::new(),
        fixed: g,
        numerics,
        n_residuals,
        excluded: vec![false; m.tests.len()],
        gas_cache: Default::default(),
    }
}

/// Adds mechanism `mi` (index in the library) to an objective, starting its parameters at
/// their start values; returns the index of its first parameter.
pub fn activate(obj: &mut Objective<'_>, mi: usize) -> usize {
    let m: &Mechanism = &obj.mechanisms[mi];
    let off = obj.defs.len();
    for ps in &m.params {
        obj.defs.push(ParamDef {
            name: ps.name.into(),
            unit: ps.unit.into(),
            lower: ps.lower,
            upper: ps.upper,
            start: ps.start,
            null: ps.null,
            affects: Affects::Mechanism(mi),
            mechanism: Some(mi),
        });
    }
    obj.active.push((mi, off));
    off
}
