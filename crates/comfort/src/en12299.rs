//! EN 12299 mean comfort: standard (simplified) method N_MV and complete methods N_VA, N_VD,
//! from the 95th and 50th percentiles of 5 s r.m.s. blocks of weighted accelerations
//! (floor P: x, y with Wd, z with Wb; seat pan A; seat back D with Wc).

use serde::{Deserialize, Serialize};

use crate::error::ComfortError;
use crate::metrics::{AxisEvaluator, EvaluationOptions};
use crate::weighting::Weighting;

/// N_MV = 6·√((a_XP95^Wd)² + (a_YP95^Wd)² + (a_ZP95^Wb)²), accelerations in m/s².
pub fn mean_comfort_standard(a_xp95: f64, a_yp95: f64, a_zp95: f64) -> f64 {
    6.0 * (a_xp95 * a_xp95 + a_yp95 * a_yp95 + a_zp95 * a_zp95).sqrt()
}

/// Complete method, seated: N_VA = 4·a_ZP95^Wb + 2·√((a_YA95^Wd)² + (a_ZA95^Wb)²) + 4·a_XD95^Wc.
pub fn mean_comfort_seated(a_zp95: f64, a_ya95: f64, a_za95: f64, a_xd95: f64) -> f64 {
    4.0 * a_zp95 + 2.0 * (a_ya95 * a_ya95 + a_za95 * a_za95).sqrt() + 4.0 * a_xd95
}

/// Complete method, standing: N_VD = 3·√(16·(a_XP50^Wd)² + 4·(a_YP50^Wd)² + (a_ZP50^Wb)²)
/// + 5·a_YP95^Wd.
pub fn mean_comfort_standing(a_xp50: f64, a_yp50: f64, a_zp50: f64, a_yp95: f64) -> f64 {
    3.0 * (16.0 * a_xp50 * a_xp50 + 4.0 * a_yp50 * a_yp50 + a_zp50 * a_zp50).sqrt() + 5.0 * a_yp95
}

/// The EN 12299:2009 mean-comfort scale (as coded by the open implementation
/// `credwood/ride_comfort`, docs/standards.md#en12299-mean-comfort; the 1999 ENV used the
/// limits 1 / 2 / 4 / 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum MeanComfortClass {
    /// N < 1.5.
    VeryComfortable,
    /// 1.5 ≤ N < 2.5.
    Comfortable,
    /// 2.5 ≤ N < 3.5.
    Medium,
    /// 3.5 ≤ N < 4.5.
    Uncomfortable,
    /// N ≥ 4.5.
    VeryUncomfortable,
}

impl MeanComfortClass {
    /// The class of a mean-comfort index N.
    pub fn of(n: f64) -> Self {
        if n < 1.5 {
            MeanComfortClass::VeryComfortable
        } else if n < 2.5 {
            MeanComfortClass::Comfortable
        } else if n < 3.5 {
            MeanComfortClass::Medium
        } else if n < 4.5 {
            MeanComfortClass::Uncomfortable
        } else {
            MeanComfortClass::VeryUncomfortable
        }
    }

    /// Wording of the scale.
    pub fn label(self) -> &'static str {
        match self {
            MeanComfortClass::VeryComfortable => "very comfortable",
            MeanComfortClass::Comfortable => "comfortable",
            MeanComfortClass::Medium => "medium",
            MeanComfortClass::Uncomfortable => "uncomfortable",
            MeanComfortClass::VeryUncomfortable => "very uncomfortable",
        }
    }
}

/// Result of the EN 12299 standard method on one floor measuring point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeanComfort {
    /// N_MV, dimensionless.
    pub n_mv: f64,
    /// Its class.
    pub class: MeanComfortClass,
    /// 95th percentile of the 5 s r.m.s. of x with Wd, m/s².
    pub a_xp95_m_s2: f64,
    /// Same for y with Wd.
    pub a_yp95_m_s2: f64,
    /// Same for z with the vertical weighting.
    pub a_zp95_m_s2: f64,
    /// The vertical weighting used (Wb of ISO 8041 or the EN 12299 variant).
    pub vertical_weighting: Weighting,
    /// Number of complete blocks used (EN 12299 asks for a 5 min zone: 60 blocks of 5 s).
    pub blocks: usize,
}

/// The EN 12299 standard method N_MV of one floor point from its unweighted x, y, z
/// accelerations (m/s²). `vertical` is [`Weighting::Wb`] or [`Weighting::WbEn12299`].
///
/// Errors: bad samples or rate, axes of different lengths, or no complete block.
pub fn evaluate_mean_comfort(
    label: &str,
    x_m_s2: &[f64],
    y_m_s2: &[f64],
    z_m_s2: &[f64],
    sample_rate_hz: f64,
    vertical: Weighting,
    options: &EvaluationOptions,
) -> Result<MeanComfort, ComfortError> {
    if x_m_s2.len() != y_m_s2.len() || x_m_s2.len() != z_m_s2.len() {
        return Err(ComfortError::AxisLengths {
            point: label.to_string(),
            x: x_m_s2.len(),
            y: y_m_s2.len(),
            z: z_m_s2.len(),
        });
    }
    let p95 = |axis: &str, signal: &[f64], weighting| -> Result<(f64, usize), ComfortError> {
        let series = format!("{label}, axis {axis}");
        let mut evaluator = AxisEvaluator::new(series.clone(), weighting, sample_rate_hz, options)?;
        if signal.is_empty() {
            return Err(ComfortError::EmptySeries { series });
        }
        evaluator.reserve_for(signal.len());
        for &a in signal {
            evaluator.push(a)?;
        }
        let metrics = evaluator.finish()?;
        match metrics.block_rms_p95_m_s2 {
            Some(p) => Ok((p, metrics.blocks)),
            None => Err(ComfortError::TooShort {
                series,
                quantity: "EN 12299 mean comfort (one complete r.m.s. block)",
                needed_s: options.block_s,
                duration_s: metrics.duration_s,
            }),
        }
    };
    let (a_x, blocks) = p95("x", x_m_s2, Weighting::Wd)?;
    let (a_y, _) = p95("y", y_m_s2, Weighting::Wd)?;
    let (a_z, _) = p95("z", z_m_s2, vertical)?;
    let n_mv = mean_comfort_standard(a_x, a_y, a_z);
    Ok(MeanComfort {
        n_mv,
        class: MeanComfortClass::of(n_mv),
        a_xp95_m_s2: a_x,
        a_yp95_m_s2: a_y,
        a_zp95_m_s2: a_z,
        vertical_weighting: vertical,
        blocks,
    })
}
