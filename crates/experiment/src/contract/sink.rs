//! Where the samples of a run go.

use super::Channels;
use std::path::Path;

/// Receiver of the samples of a run. The runner's sink writes the log and the time history;
/// a [`Recording`] keeps them in memory.
pub trait Sink {
    /// One sample at time `t_s` (s): the values of every channel, in channel order. An error
    /// (an output that cannot be written) stops the run.
    fn sample(&mut self, t_s: f64, row: &[f64]) -> Result<(), String>;

    /// The integrator's counters at the end of the run, for the log's solver channel.
    fn solver_stats(&mut self, _t_s: f64, _stats: &pneumetro_dae::SolverStats) {}

    /// A line of progress for a person (a long sweep's points).
    fn progress(&mut self, _line: &str) {}

    /// The directory the run writes into, for experiments made of other runs (`compare`);
    /// `None` in memory.
    fn directory(&self) -> Option<&Path> {
        None
    }
}

impl<F: FnMut(f64, &[f64]) -> Result<(), String>> Sink for F {
    fn sample(&mut self, t_s: f64, row: &[f64]) -> Result<(), String> {
        self(t_s, row)
    }
}

/// A sink that drops every sample.
#[derive(Clone, Copy, Debug, Default)]
pub struct NullSink;

impl Sink for NullSink {
    fn sample(&mut self, _: f64, _: &[f64]) -> Result<(), String> {
        Ok(())
    }
}

/// Every sample of a run, in memory.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recording {
    channels: Channels,
    times: Vec<f64>,
    values: Vec<f64>,
}

impl Recording {
    /// An empty recording of `channels`.
    pub fn new(channels: Channels) -> Self {
        Self {
            channels,
            times: Vec::new(),
            values: Vec::new(),
        }
    }

    /// The channels.
    pub fn channels(&self) -> &Channels {
        &self.channels
    }

    /// Sample times, s.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether no sample was taken.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Sample `k`: every channel's value.
    pub fn row(&self, k: usize) -> &[f64] {
        let n = self.channels.len();
        &self.values[k * n..(k + 1) * n]
    }

    /// The history of channel `name`.
    pub fn channel(&self, name: &str) -> Option<Vec<f64>> {
        let c = self.channels.find(name)?;
        Some((0..self.len()).map(|k| self.row(k)[c.index()]).collect())
    }
}

impl Sink for Recording {
    fn sample(&mut self, t_s: f64, row: &[f64]) -> Result<(), String> {
        if row.len() != self.channels.len() {
            return Err(format!(
                "a sample of {} values for {} channels",
                row.len(),
                self.channels.len()
            ));
        }
        self.times.push(t_s);
        self.values.extend_from_slice(row);
        Ok(())
    }
}
