//! Irregularities sampled on a uniform grid (values and slopes from the exact sum of cosines)
//! and read back by cubic Hermite interpolation: cheap, allocation-free and C¹ in `s`.

use super::{Component, RailOffset, RailPairOffsets, Spectrum, SplitMix64, SumOfCosines};
use crate::TrackError;
use std::f64::consts::TAU;

/// Which components are synthesised.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ComponentSet {
    /// Vertical profile.
    pub vertical: bool,
    /// Alignment.
    pub lateral: bool,
    /// Cross level.
    pub cross_level: bool,
    /// Gauge.
    pub gauge: bool,
}

impl ComponentSet {
    /// Whether `c` is in the set.
    pub fn contains(&self, c: Component) -> bool {
        match c {
            Component::Vertical => self.vertical,
            Component::Lateral => self.lateral,
            Component::CrossLevel => self.cross_level,
            Component::Gauge => self.gauge,
        }
    }
}

/// Parameters of the synthesis.
#[derive(Clone, Debug, PartialEq)]
pub struct IrregularityParams {
    /// Spectrum.
    pub spectrum: Spectrum,
    /// Components to synthesise (the others are zero).
    pub components: ComponentSet,
    /// Shortest wavelength of the band (m).
    pub wavelength_min_m: f64,
    /// Longest wavelength of the band (m).
    pub wavelength_max_m: f64,
    /// Number of harmonics per component; `None` chooses ΔΩ ≤ 2π/length (at least 1000).
    pub harmonics: Option<usize>,
    /// Random seed: the same seed gives the same track.
    pub seed: u64,
    /// Grid step of the stored samples (m); `None` takes λ_min/20.
    pub sample_step_m: Option<f64>,
    /// Length over which the irregularities fade in at the start and out at the end (m).
    pub fade_m: f64,
    /// Factor on every amplitude (1 = the published level).
    pub amplitude_scale: f64,
    /// Random frequency jitter inside each bin.
    pub jitter: bool,
}

impl IrregularityParams {
    /// Default parameters for `spectrum` on the λ band [λ_min, λ_max] with all the components
    /// the spectrum defines.
    pub fn new(
        spectrum: Spectrum,
        wavelength_min_m: f64,
        wavelength_max_m: f64,
        seed: u64,
    ) -> Self {
        Self {
            spectrum,
            components: ComponentSet {
                vertical: true,
                lateral: true,
                cross_level: true,
                gauge: spectrum.has(Component::Gauge),
            },
            wavelength_min_m,
            wavelength_max_m,
            harmonics: None,
            seed,
            sample_step_m: None,
            fade_m: 0.0,
            amplitude_scale: 1.0,
            jitter: true,
        }
    }

    /// The sum of cosines of one component (independent random stream per component, so that
    /// switching one component on or off leaves the others unchanged).
    pub fn synthesis(&self, c: Component, length_m: f64) -> Result<SumOfCosines, TrackError> {
        self.validate(length_m)?;
        // validate once that the spectrum has the component
        self.spectrum.psd(c, TAU / self.wavelength_max_m)?;
        let spectrum = self.spectrum;
        self.synthesis_of(c, length_m, &|w| spectrum.psd(c, w).unwrap_or(0.0))
    }

    /// The sum of cosines of one component for a user-given one-sided PSD `psd(Ω)`
    /// (m²/(rad/m), Ω in rad/m) in place of [`IrregularityParams::spectrum`]; band, harmonic
    /// count, random stream and amplitude factor as [`IrregularityParams::synthesis`].
    pub fn synthesis_of(
        &self,
        c: Component,
        length_m: f64,
        psd: &dyn Fn(f64) -> f64,
    ) -> Result<SumOfCosines, TrackError> {
        self.validate(length_m)?;
        let omega_min = TAU / self.wavelength_max_m;
        let omega_max = TAU / self.wavelength_min_m;
        let n = self.harmonic_count(length_m);
        let stream = (c.index() as u64 + 1).wrapping_mul(0xD1B5_4A32_D192_ED03);
        let mut rng = SplitMix64::new(self.seed ^ stream);
        let scale2 = self.amplitude_scale * self.amplitude_scale;
        Ok(SumOfCosines::new(
            |w| scale2 * psd(w).max(0.0),
            omega_min,
            omega_max,
            n,
            &mut rng,
            self.jitter,
        ))
    }

    fn harmonic_count(&self, length_m: f64) -> usize {
        self.harmonics.unwrap_or_else(|| {
            let band = TAU / self.wavelength_min_m - TAU / self.wavelength_max_m;
            ((band * length_m / TAU).ceil() as usize).clamp(1000, 50_000)
        })
    }

    fn step(&self) -> f64 {
        self.sample_step_m.unwrap_or(self.wavelength_min_m / 20.0)
    }

    /// Checks every field; errors name the field and the allowed range.
    pub fn validate(&self, length_m: f64) -> Result<(), TrackError> {
        let f = |field: &str, v: f64, reason: &str, allowed: String| {
            Err(TrackError::invalid(
                format!("irregularities.{field}"),
                v,
                reason,
                allowed,
            ))
        };
        if !(self.wavelength_min_m.is_finite() && self.wavelength_min_m >= 0.1) {
            return f(
                "wavelength_min_m",
                self.wavelength_min_m,
                "shortest wavelength out of range",
                "≥ 0.1 m".into(),
            );
        }
        if !(self.wavelength_max_m.is_finite() && self.wavelength_max_m > self.wavelength_min_m) {
            return f(
                "wavelength_max_m",
                self.wavelength_max_m,
                "longest wavelength must exceed the shortest",
                format!("> wavelength_min_m = {} m", self.wavelength_min_m),
            );
        }
        if let Some(n) = self.harmonics
            && !(1..=200_000).contains(&n)
        {
            return f(
                "harmonics",
                n as f64,
                "harmonic count out of range",
                "1 … 200000".into(),
            );
        }
        let step = self.step();
        if !(step.is_finite() && step > 0.0 && step <= 0.25 * self.wavelength_min_m) {
            return f(
                "sample_step_m",
                step,
                "the grid must resolve the shortest wavelength",
                format!(
                    "0 < step ≤ wavelength_min_m/4 = {} m",
                    0.25 * self.wavelength_min_m
                ),
            );
        }
        if !(self.fade_m.is_finite() && self.fade_m >= 0.0 && 2.0 * self.fade_m <= length_m) {
            return f(
                "fade_m",
                self.fade_m,
                "fade-in and fade-out must fit in the track",
                format!("0 … length_m/2 = {} m", 0.5 * length_m),
            );
        }
        if !(self.amplitude_scale.is_finite() && self.amplitude_scale >= 0.0) {
            return f(
                "amplitude_scale",
                self.amplitude_scale,
                "amplitude factor out of range",
                "≥ 0".into(),
            );
        }
        for c in Component::ALL {
            if self.components.contains(c) && !self.spectrum.has(c) {
                return Err(TrackError::invalid(
                    "irregularities.components",
                    c.name(),
                    "the spectrum does not define this component",
                    "vertical, lateral, cross_level (FRA); all four (ORE B176)",
                ));
            }
        }
        Ok(())
    }
}

/// One sampled component: values and slopes at the grid nodes.
#[derive(Clone, Debug)]
struct Channel {
    value: Vec<f64>,
    slope: Vec<f64>,
}

/// Irregularities of a track, sampled over [0, length] (zero outside).
#[derive(Clone, Debug)]
pub struct Irregularity {
    params: IrregularityParams,
    length_m: f64,
    step_m: f64,
    channels: [Option<Channel>; 4],
}

impl Irregularity {
    /// Synthesises every requested component over [0, `length_m`].
    pub fn generate(params: &IrregularityParams, length_m: f64) -> Result<Self, TrackError> {
        Self::generate_with(params, length_m, None)
    }

    /// As [`Irregularity::generate`] with a user-given one-sided PSD `psd(component, Ω)`
    /// (m²/(rad/m), Ω in rad/m) in place of the published spectrum of `params` (which then
    /// only names the components).
    pub fn generate_with_psd(
        params: &IrregularityParams,
        length_m: f64,
        psd: &dyn Fn(Component, f64) -> f64,
    ) -> Result<Self, TrackError> {
        Self::generate_with(params, length_m, Some(psd))
    }

    fn generate_with(
        params: &IrregularityParams,
        length_m: f64,
        psd: Option<&dyn Fn(Component, f64) -> f64>,
    ) -> Result<Self, TrackError> {
        params.validate(length_m)?;
        let n_cells = (length_m / params.step()).ceil().max(1.0) as usize;
        let step_m = length_m / n_cells as f64;
        let mut channels: [Option<Channel>; 4] = [None, None, None, None];
        for c in Component::ALL {
            if !params.components.contains(c) {
                continue;
            }
            let sum = match psd {
                Some(f) => params.synthesis_of(c, length_m, &|w| f(c, w))?,
                None => params.synthesis(c, length_m)?,
            };
            let mut value = vec![0.0; n_cells + 1];
            let mut slope = vec![0.0; n_cells + 1];
            sum.accumulate_grid(0.0, step_m, &mut value, &mut slope);
            // fade in and out with a C¹ smoothstep window
            if params.fade_m > 0.0 {
                for j in 0..=n_cells {
                    let s = j as f64 * step_m;
                    let (w, dw) = fade_window(s, length_m, params.fade_m);
                    slope[j] = slope[j] * w + value[j] * dw;
                    value[j] *= w;
                }
            }
            channels[c.index()] = Some(Channel { value, slope });
        }
        Ok(Self {
            params: params.clone(),
            length_m,
            step_m,
            channels,
        })
    }

    /// The synthesis parameters.
    pub fn params(&self) -> &IrregularityParams {
        &self.params
    }

    /// Grid step of the samples (m).
    pub fn step_m(&self) -> f64 {
        self.step_m
    }

    /// Stored node values of a component (None if not synthesised); node j is at s = j·step.
    pub fn samples(&self, c: Component) -> Option<&[f64]> {
        self.channels[c.index()]
            .as_ref()
            .map(|ch| ch.value.as_slice())
    }

    /// Value (m), first and second derivative in s of one component at `s`.
    pub fn component(&self, c: Component, s: f64) -> (f64, f64, f64) {
        let Some(ch) = &self.channels[c.index()] else {
            return (0.0, 0.0, 0.0);
        };
        if !(0.0..=self.length_m).contains(&s) {
            return (0.0, 0.0, 0.0);
        }
        let h = self.step_m;
        let j = ((s / h) as usize).min(ch.value.len() - 2);
        let t = s / h - j as f64;
        hermite(
            ch.value[j],
            ch.slope[j],
            ch.value[j + 1],
            ch.slope[j + 1],
            h,
            t,
        )
    }

    /// Offsets of both rails at `s` (docs/standards.md#irregularity-synthesis item 3).
    pub fn rails(&self, s: f64) -> RailPairOffsets {
        let v = self.component(Component::Vertical, s);
        let a = self.component(Component::Lateral, s);
        let h = self.component(Component::CrossLevel, s);
        let g = self.component(Component::Gauge, s);
        let rail = |sign: f64| RailOffset {
            lateral_m: a.0 + sign * 0.5 * g.0,
            vertical_m: v.0 + sign * 0.5 * h.0,
            lateral_ds: a.1 + sign * 0.5 * g.1,
            vertical_ds: v.1 + sign * 0.5 * h.1,
            lateral_ds2: a.2 + sign * 0.5 * g.2,
            vertical_ds2: v.2 + sign * 0.5 * h.2,
            vertical_dt: 0.0,
        };
        RailPairOffsets {
            left: rail(1.0),
            right: rail(-1.0),
        }
    }
}

/// Cubic Hermite interpolation on a cell of width h at t ∈ [0, 1]: value and two derivatives.
fn hermite(v0: f64, m0: f64, v1: f64, m1: f64, h: f64, t: f64) -> (f64, f64, f64) {
    let t2 = t * t;
    let t3 = t2 * t;
    let value = (2.0 * t3 - 3.0 * t2 + 1.0) * v0
        + (t3 - 2.0 * t2 + t) * h * m0
        + (-2.0 * t3 + 3.0 * t2) * v1
        + (t3 - t2) * h * m1;
    let d1 = (6.0 * t2 - 6.0 * t) / h * v0
        + (3.0 * t2 - 4.0 * t + 1.0) * m0
        + (-6.0 * t2 + 6.0 * t) / h * v1
        + (3.0 * t2 - 2.0 * t) * m1;
    let d2 = (12.0 * t - 6.0) / (h * h) * v0
        + (6.0 * t - 4.0) / h * m0
        + (-12.0 * t + 6.0) / (h * h) * v1
        + (6.0 * t - 2.0) / h * m1;
    (value, d1, d2)
}

/// Window rising from 0 to 1 over [0, fade] and falling over [L − fade, L] (smoothstep), with
/// its derivative.
fn fade_window(s: f64, length: f64, fade: f64) -> (f64, f64) {
    let ramp = |x: f64| -> (f64, f64) {
        if x <= 0.0 {
            (0.0, 0.0)
        } else if x >= 1.0 {
            (1.0, 0.0)
        } else {
            (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x))
        }
    };
    let (a, da) = ramp(s / fade);
    let (b, db) = ramp((length - s) / fade);
    (a * b, da / fade * b - a * db / fade)
}
