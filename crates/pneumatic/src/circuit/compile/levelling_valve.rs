//! Levelling valves (§2.6, Fig. 2.22a): a supply element (source → chamber) and an exhaust
//! element (chamber → exhaust), ISO 6358 restrictions whose conductance is tabulated against the
//! lever, zero in the dead band; with events, the dead-band edges are switching thresholds.

use super::iso::{iso_from, lever_iso};
use super::{Compiler, Ctx, Draft, DraftLaw};
use crate::circuit::model::*;
use crate::circuit::spec::*;
use crate::error::BuildError;
use crate::table::MonotoneCubic;

impl Compiler<'_> {
    /// Adds the supply and exhaust elements of levelling valve `s`.
    pub(super) fn levelling_valve(&mut self, s: &LevellingValveSpec) -> Result<(), BuildError> {
        let (ctx, graph) = (&self.ctx, &self.graph);
        let c = s.name.as_str();
        let ch = graph.chamber_node(c, "chamber", &s.chamber)?;
        let src = graph.node(c, "source", &s.source)?;
        let exh = graph.node(c, "exhaust", s.exhaust.as_deref().unwrap_or(ATMOSPHERE))?;
        graph.pair(c, src, ch)?;
        graph.pair(c, ch, exh)?;
        let orifice = iso_from(ctx, c, lever_iso!(s), false)?;
        let table = match (&s.conductance_table, s.dead_band_m) {
            (Some(_), Some(_)) => {
                return Err(ctx.conflict(c, "`conductance_table` and `dead_band_m`"));
            }
            (Some(t), None) => {
                if s.conductance_m3_per_s_pa.is_some() {
                    return Err(
                        ctx.conflict(c, "`conductance_table` and `conductance_m3_per_s_pa`")
                    );
                }
                t.clone()
            }
            (None, Some(db)) => {
                let db = ctx.non_negative(c, "dead_band_m", db)?;
                let full =
                    ctx.required(c, "full_opening_m", s.full_opening_m, "with `dead_band_m`")?;
                let full = ctx.check(c, "full_opening_m", full, full > db, "> dead_band_m")?;
                let cmax = ctx.required_positive(
                    c,
                    "conductance_m3_per_s_pa",
                    s.conductance_m3_per_s_pa,
                    "with `dead_band_m` (full-opening conductance)",
                )?;
                let mut lever = vec![-full, -db, db, full];
                let mut cond = vec![cmax, 0.0, 0.0, cmax];
                if db == 0.0 {
                    lever = vec![-full, 0.0, full];
                    cond = vec![cmax, 0.0, cmax];
                }
                LeverTableSpec {
                    lever_m: lever,
                    conductance_m3_per_s_pa: cond,
                }
            }
            (None, None) => {
                return Err(ctx.missing(
                    c,
                    "conductance_table",
                    "(or `dead_band_m`, `full_opening_m`, `conductance_m3_per_s_pa`)",
                ));
            }
        };
        let (_, exhaust_edge, supply_edge) = levelling_table(ctx, c, &table)?;
        // One-sided characteristics: the supply branch sees the lever ≥ 0 half of the table,
        // the exhaust branch the lever ≤ 0 half (both 0 at lever 0 and held beyond).
        let half = |positive: bool| -> Result<MonotoneCubic, BuildError> {
            let mut pts: Vec<(f64, f64)> = table
                .lever_m
                .iter()
                .zip(&table.conductance_m3_per_s_pa)
                .filter(|(x, _)| if positive { **x > 0.0 } else { **x < 0.0 })
                .map(|(x, y)| (*x, *y))
                .collect();
            pts.push((0.0, 0.0));
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (x, y): (Vec<f64>, Vec<f64>) = pts.into_iter().unzip();
            if x.len() < 2 {
                return Err(ctx.table(
                    c,
                    "conductance_table",
                    format!(
                        "needs a point with lever {} 0",
                        if positive { ">" } else { "<" }
                    ),
                ));
            }
            ctx.table_shape(c, "conductance_table", &x, &y)
        };
        let (supply_tab, exhaust_tab) = (half(true)?, half(false)?);
        let lever = self.lever(&s.lever);
        let events = self.settings.events;
        let entry = s.entry_temperature.unwrap_or_default();
        // Supply (source → chamber, opens above the supply edge), then exhaust (chamber →
        // exhaust, opens below the exhaust edge).
        let branches = [
            ("supply", src, ch, supply_tab, supply_edge, 1.0),
            ("exhaust", ch, exh, exhaust_tab, exhaust_edge, -1.0),
        ];
        for (branch, a, b, table, edge_m, sign) in branches {
            self.drafts.push(Draft {
                name: format!("{c}.{branch}"),
                component: c.into(),
                a,
                b,
                law: DraftLaw::Ready(Law::Iso {
                    orifice,
                    opening: Opening::Lever {
                        input: lever,
                        table,
                    },
                }),
                entry,
                zone: (events && edge_m.is_finite()).then_some(RootKind::Lever {
                    input: lever,
                    threshold_m: edge_m,
                    sign,
                }),
            });
        }
        Ok(())
    }
}

/// Lever table of a levelling valve: conductance ≥ 0, zero at lever 0, non-increasing for
/// lever ≤ 0 and non-decreasing for lever ≥ 0. Returns the table and the dead-band edges
/// (largest zero plateau around 0) as (exhaust edge ≤ 0, supply edge ≥ 0).
fn levelling_table(
    ctx: &Ctx,
    c: &str,
    t: &LeverTableSpec,
) -> Result<(MonotoneCubic, f64, f64), BuildError> {
    let f = "conductance_table";
    let tab = ctx.table_shape(c, f, &t.lever_m, &t.conductance_m3_per_s_pa)?;
    let (x, y) = (&t.lever_m, &t.conductance_m3_per_s_pa);
    for (i, v) in y.iter().enumerate() {
        if *v < 0.0 {
            return Err(ctx.table(c, f, format!("conductance {i} = {v} must be >= 0")));
        }
    }
    if tab.value(0.0) != 0.0 {
        return Err(ctx.table(
            c,
            f,
            "the conductance must be 0 at lever 0 (valve closed at nominal height)",
        ));
    }
    for i in 1..x.len() {
        let (x0, x1) = (x[i - 1], x[i]);
        if x1 <= 0.0 && y[i] > y[i - 1] {
            return Err(ctx.table(
                c,
                f,
                format!("not monotone in the lever: for lever <= 0 the conductance must not increase with the lever (entries {} and {i})", i - 1),
            ));
        }
        if x0 >= 0.0 && y[i] < y[i - 1] {
            return Err(ctx.table(
                c,
                f,
                format!("not monotone in the lever: for lever >= 0 the conductance must not decrease with the lever (entries {} and {i})", i - 1),
            ));
        }
    }
    // Dead-band edges: the zero plateau containing 0.
    let mut supply = f64::INFINITY;
    let mut exhaust = f64::NEG_INFINITY;
    for i in 0..x.len() {
        if x[i] >= 0.0 && y[i] > 0.0 {
            supply = if i > 0 { x[i - 1].max(0.0) } else { 0.0 };
            break;
        }
    }
    for i in (0..x.len()).rev() {
        if x[i] <= 0.0 && y[i] > 0.0 {
            exhaust = if i + 1 < x.len() {
                x[i + 1].min(0.0)
            } else {
                0.0
            };
            break;
        }
    }
    Ok((tab, exhaust, supply))
}
