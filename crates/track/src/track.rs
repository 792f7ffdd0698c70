//! The track model: design geometry + irregularities + rig jacks, queried by abscissa and time.

use crate::geometry::{Alignment, TrackFrame};
use crate::irregularity::{Irregularity, RailOffset, RailPairOffsets};
use crate::{RailJack, TrackError};

/// One of the two rails.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Rail {
    /// The left rail (y = +gauge/2).
    Left,
    /// The right rail (y = −gauge/2).
    Right,
}

/// Default track gauge (m): standard gauge.
pub const STANDARD_GAUGE_M: f64 = 1.435;

/// A compiled track: immutable, cheap to query, shareable between threads.
#[derive(Clone, Debug)]
pub struct Track {
    name: String,
    gauge_m: f64,
    alignment: Alignment,
    irregularity: Option<Irregularity>,
    jacks: Vec<RailJack>,
}

impl Track {
    /// A track with the given alignment and gauge, no irregularities, no jacks.
    pub fn new(
        name: impl Into<String>,
        alignment: Alignment,
        gauge_m: f64,
    ) -> Result<Self, TrackError> {
        if !(gauge_m.is_finite() && (0.6..=2.0).contains(&gauge_m)) {
            return Err(TrackError::invalid(
                "gauge_m",
                gauge_m,
                "not a railway gauge",
                "0.6 … 2.0 m",
            ));
        }
        Ok(Self {
            name: name.into(),
            gauge_m,
            alignment,
            irregularity: None,
            jacks: Vec::new(),
        })
    }

    /// A perfect straight standard-gauge track of `length_m`.
    pub fn straight(length_m: f64) -> Self {
        Self::new("straight", Alignment::straight(length_m), STANDARD_GAUGE_M)
            .expect("standard gauge is valid")
    }

    /// Adds irregularities (replacing any previous ones).
    pub fn with_irregularity(mut self, irregularity: Irregularity) -> Self {
        self.irregularity = Some(irregularity);
        self
    }

    /// Adds a rig jack.
    pub fn with_jack(mut self, jack: RailJack) -> Result<Self, TrackError> {
        jack.validate(self.jacks.len(), self.length_m())?;
        self.jacks.push(jack);
        Ok(self)
    }

    /// Track name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Track length (m).
    pub fn length_m(&self) -> f64 {
        self.alignment.length_m()
    }

    /// Nominal gauge (m), measured 14 mm below the rail top.
    pub fn gauge_m(&self) -> f64 {
        self.gauge_m
    }

    /// The design alignment.
    pub fn alignment(&self) -> &Alignment {
        &self.alignment
    }

    /// The irregularities, if any.
    pub fn irregularity(&self) -> Option<&Irregularity> {
        self.irregularity.as_ref()
    }

    /// The rig jacks.
    pub fn jacks(&self) -> &[RailJack] {
        &self.jacks
    }

    /// Track frame at abscissa `s` (m).
    pub fn frame(&self, s: f64) -> TrackFrame {
        self.alignment.frame(s)
    }

    /// Displacement of one rail from its design position at (s, t): irregularity plus jacks.
    pub fn rail_offset(&self, rail: Rail, s: f64, t: f64) -> RailOffset {
        let mut o = match &self.irregularity {
            Some(irr) => {
                let p = irr.rails(s);
                match rail {
                    Rail::Left => p.left,
                    Rail::Right => p.right,
                }
            }
            None => RailOffset::default(),
        };
        for jack in self.jacks.iter().filter(|j| j.rail == rail) {
            o = o.plus(jack.offset(s, t));
        }
        o
    }

    /// Displacements of both rails at (s, t).
    pub fn rail_offsets(&self, s: f64, t: f64) -> RailPairOffsets {
        let mut p = match &self.irregularity {
            Some(irr) => irr.rails(s),
            None => RailPairOffsets::default(),
        };
        for jack in &self.jacks {
            let o = jack.offset(s, t);
            match jack.rail {
                Rail::Left => p.left = p.left.plus(o),
                Rail::Right => p.right = p.right.plus(o),
            }
        }
        p
    }

    /// Times at which a rig displacement changes slope (integrator restart points).
    pub fn breakpoints_s(&self) -> Vec<f64> {
        let mut t: Vec<f64> = self
            .jacks
            .iter()
            .flat_map(|j| j.time_s.iter().copied())
            .collect();
        t.sort_by(f64::total_cmp);
        t.dedup();
        t
    }
}
