//! One-sided PSDs of track irregularities, S(Ω) in m²/(rad/m), Ω = 2π/λ in rad/m
//! (docs/standards.md#ore-b176 and #fra).

use crate::TrackError;

/// Irregularity component.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Component {
    /// Vertical profile (longitudinal level), mean of the two rails.
    Vertical,
    /// Alignment (lateral), mean of the two rails.
    Lateral,
    /// Cross level: height difference between the rails over the base 2b = 1.5 m.
    CrossLevel,
    /// Gauge deviation (positive widens the track).
    Gauge,
}

impl Component {
    /// All components in synthesis order.
    pub const ALL: [Component; 4] = [
        Component::Vertical,
        Component::Lateral,
        Component::CrossLevel,
        Component::Gauge,
    ];

    /// Index in [`Component::ALL`].
    pub fn index(self) -> usize {
        match self {
            Component::Vertical => 0,
            Component::Lateral => 1,
            Component::CrossLevel => 2,
            Component::Gauge => 3,
        }
    }

    /// Name used in track files.
    pub fn name(self) -> &'static str {
        match self {
            Component::Vertical => "vertical",
            Component::Lateral => "lateral",
            Component::CrossLevel => "cross_level",
            Component::Gauge => "gauge",
        }
    }
}

/// A published irregularity spectrum.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spectrum {
    /// ORE/ERRI B176 ("German") spectrum, low irregularity level.
    OreB176Low,
    /// ORE/ERRI B176 spectrum, high irregularity level.
    OreB176High,
    /// US FRA track class 1 (worst) … 6 (best).
    Fra(u8),
}

/// ORE B176 constants (docs/standards.md#ore-b176): Ω_c, Ω_r, Ω_s (rad/m), b (m).
const ORE_OMEGA_C: f64 = 0.8246;
const ORE_OMEGA_R: f64 = 0.0206;
const ORE_OMEGA_S: f64 = 0.4380;
/// Half distance of the contact points used by the ORE cross-level spectrum (m).
pub(crate) const ORE_HALF_BASE_M: f64 = 0.75;

/// FRA constants (docs/standards.md#fra): k, Ω_c (rad/m), A_v and A_a (cm²·rad/m), Ω_s (rad/m).
const FRA_K: f64 = 0.25;
const FRA_OMEGA_C: f64 = 0.8245;
const FRA_A_V: [f64; 6] = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];
const FRA_A_A: [f64; 6] = [3.3634, 1.2107, 0.4128, 0.3027, 0.0762, 0.0339];
const FRA_OMEGA_S: [f64; 6] = [0.6046, 0.9308, 0.8520, 1.1312, 0.8209, 0.4380];
/// cm² → m².
const CM2_TO_M2: f64 = 1e-4;

impl Spectrum {
    /// Parses a track-file name: `ore_b176_low`, `ore_b176_high`, `fra_1` … `fra_6`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "ore_b176_low" => Some(Spectrum::OreB176Low),
            "ore_b176_high" => Some(Spectrum::OreB176High),
            _ => {
                let class: u8 = name.strip_prefix("fra_")?.parse().ok()?;
                (1..=6).contains(&class).then_some(Spectrum::Fra(class))
            }
        }
    }

    /// Whether the spectrum defines `component` (the FRA gauge spectrum has no coefficients
    /// confirmed by a second source and is not provided, docs/standards.md#fra).
    pub fn has(&self, component: Component) -> bool {
        !matches!((self, component), (Spectrum::Fra(_), Component::Gauge))
    }

    /// One-sided PSD S(Ω) (m²/(rad/m)) of `component` at Ω (rad/m). The cross level is the
    /// height difference between the rails, so for ORE S_h = (2b)² S_θ with the published
    /// cross-level angle spectrum S_θ.
    pub fn psd(&self, component: Component, omega: f64) -> Result<f64, TrackError> {
        let w2 = omega * omega;
        match *self {
            Spectrum::OreB176Low | Spectrum::OreB176High => {
                let (a_v, a_a, a_g) = self.ore_levels();
                let c2 = ORE_OMEGA_C * ORE_OMEGA_C;
                let base = (w2 + ORE_OMEGA_R * ORE_OMEGA_R) * (w2 + c2);
                let s = ORE_OMEGA_S * ORE_OMEGA_S;
                Ok(match component {
                    Component::Vertical => a_v * c2 / base,
                    Component::Lateral => a_a * c2 / base,
                    Component::CrossLevel => {
                        let b = ORE_HALF_BASE_M;
                        4.0 * b * b * self.cross_level_angle_psd(omega)
                    }
                    Component::Gauge => a_g * c2 * w2 / (base * (w2 + s)),
                })
            }
            Spectrum::Fra(class) => {
                let i = (class as usize).clamp(1, 6) - 1;
                let c2 = FRA_OMEGA_C * FRA_OMEGA_C;
                let s2 = FRA_OMEGA_S[i] * FRA_OMEGA_S[i];
                match component {
                    Component::Vertical => {
                        Ok(CM2_TO_M2 * FRA_K * FRA_A_V[i] * c2 / (w2 * (w2 + c2)))
                    }
                    Component::Lateral => {
                        Ok(CM2_TO_M2 * FRA_K * FRA_A_A[i] * c2 / (w2 * (w2 + c2)))
                    }
                    Component::CrossLevel => {
                        Ok(CM2_TO_M2 * 4.0 * FRA_K * FRA_A_V[i] * c2 / ((w2 + c2) * (w2 + s2)))
                    }
                    Component::Gauge => Err(TrackError::invalid(
                        "irregularities.components",
                        "gauge",
                        "the FRA gauge spectrum has no verified coefficients",
                        "vertical, lateral, cross_level for FRA classes",
                    )),
                }
            }
        }
    }

    /// ORE B176 cross-level angle spectrum S_θ (rad²/(rad/m)) (docs/standards.md#ore-b176); zero
    /// for other spectra.
    pub fn cross_level_angle_psd(&self, omega: f64) -> f64 {
        match self {
            Spectrum::OreB176Low | Spectrum::OreB176High => {
                let (a_v, _, _) = self.ore_levels();
                let w2 = omega * omega;
                let c2 = ORE_OMEGA_C * ORE_OMEGA_C;
                let b = ORE_HALF_BASE_M;
                (a_v / (b * b)) * c2 * w2
                    / ((w2 + ORE_OMEGA_R * ORE_OMEGA_R)
                        * (w2 + c2)
                        * (w2 + ORE_OMEGA_S * ORE_OMEGA_S))
            }
            Spectrum::Fra(_) => 0.0,
        }
    }

    /// (A_v, A_a, A_g) of the ORE levels (m²·rad/m).
    fn ore_levels(&self) -> (f64, f64, f64) {
        match self {
            Spectrum::OreB176High => (1.080e-6, 6.125e-7, 1.032e-7),
            _ => (4.032e-7, 2.119e-7, 5.32e-8),
        }
    }
}
