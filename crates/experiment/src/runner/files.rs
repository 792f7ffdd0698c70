//! The files a run streams into: the MCAP log of every channel, the time history of the chosen
//! channels, and the histories behind the channel plots, drawn when the run ends.

use crate::contract::{Channel, ChannelPlot, Channels, Sink};
use crate::error::RunError;
use crate::run::{OutputDir, ResolvedRun};
use pneumetro_dae::SolverStats;
use pneumetro_output::csv::{Column, TimeHistoryCsv};
use pneumetro_output::log::{ChannelId, GroupedChannels, LogSchema, McapLog, SolverStatsRecord};
use pneumetro_output::plot::{Axes, Chart, ChartSeries};
use pneumetro_output::{OutputError, RunStatus};

/// The streamed files of one run, as a [`Sink`].
pub struct RunFiles<'a> {
    out: &'a OutputDir,
    log: McapLog,
    grouped: GroupedChannels,
    solver_channel: ChannelId,
    solver_record: Option<(f64, SolverStatsRecord)>,
    csv: Option<TimeHistoryCsv>,
    csv_columns: Vec<Channel>,
    picked: Vec<f64>,
    plots: Vec<ChannelPlot>,
    /// Channels drawn by the plots, and their histories.
    kept: Vec<(Channel, Vec<f64>)>,
    times: Vec<f64>,
}

impl<'a> RunFiles<'a> {
    /// Creates `log.mcap` (every channel, grouped by component under `topic`) and, when
    /// `time_history` is not empty, `time_history.csv` with those columns.
    pub fn create(
        run: &ResolvedRun,
        out: &'a OutputDir,
        topic: &str,
        title: &str,
        channels: &Channels,
        time_history: Vec<Channel>,
        plots: Vec<ChannelPlot>,
    ) -> Result<Self, RunError> {
        let mut schema = LogSchema::new();
        let grouped = GroupedChannels::declare(&mut schema, topic, title, channels.iter())?;
        let solver_channel = schema.add_solver_stats()?;
        let log = run.create_log(out, &schema)?;
        let csv = if time_history.is_empty() {
            None
        } else {
            let cols: Vec<Column> = time_history
                .iter()
                .map(|&c| Column::new(channels.name(c), channels.unit(c)))
                .collect();
            Some(TimeHistoryCsv::create(
                &out.file(OutputDir::TIME_HISTORY),
                &cols,
            )?)
        };
        let mut drawn: Vec<Channel> = plots
            .iter()
            .flat_map(|p| p.series.iter().map(|s| s.1))
            .collect();
        drawn.sort();
        drawn.dedup();
        Ok(Self {
            out,
            log,
            grouped,
            solver_channel,
            solver_record: None,
            csv,
            picked: Vec::with_capacity(time_history.len()),
            csv_columns: time_history,
            plots,
            kept: drawn.into_iter().map(|c| (c, Vec::new())).collect(),
            times: Vec::new(),
        })
    }

    fn write(&mut self, t: f64, row: &[f64]) -> Result<(), OutputError> {
        self.grouped.log(&mut self.log, t, row)?;
        if let Some(csv) = &mut self.csv {
            self.picked.clear();
            self.picked
                .extend(self.csv_columns.iter().map(|c| c.of(row)));
            csv.write(t, &self.picked)?;
        }
        if !self.kept.is_empty() {
            self.times.push(t);
            for (c, h) in &mut self.kept {
                h.push(c.of(row));
            }
        }
        Ok(())
    }

    /// Ends a complete run: the solver record, the files closed, the channel plots drawn.
    pub fn finish(mut self) -> Result<(), RunError> {
        if let Some((t, record)) = &self.solver_record {
            self.log.log_solver_stats(*t, self.solver_channel, record)?;
        }
        if let Some(csv) = self.csv.take() {
            csv.finish()?;
        }
        self.log.finish_with_status(&RunStatus::Ok)?;
        let t_end = self.times.last().copied().unwrap_or(0.0);
        for plot in &self.plots {
            let history = |c: Channel| {
                self.kept
                    .iter()
                    .find(|(k, _)| *k == c)
                    .map(|(_, h)| h.clone())
                    .unwrap_or_default()
            };
            let mut series: Vec<ChartSeries> = plot
                .series
                .iter()
                .map(|(name, c)| ChartSeries::line(name.as_str(), self.times.clone(), history(*c)))
                .collect();
            for (i, (label, y)) in plot.levels.iter().enumerate() {
                // a reference line is listed once in the legend
                let name = if plot.levels[..i].iter().any(|(l, _)| l == label) {
                    String::new()
                } else {
                    label.clone()
                };
                series.push(ChartSeries::line(name, vec![0.0, t_end], vec![*y, *y]));
            }
            Chart::new(
                plot.title.as_str(),
                "t [s]",
                plot.y_label.as_str(),
                series,
                Axes::default(),
            )
            .draw(&self.out.file(&plot.file))?;
        }
        Ok(())
    }

    /// Ends a failed run: the files closed with the failure's status (what was written is
    /// kept; errors closing them are secondary to the failure).
    pub fn fail(mut self, status: &RunStatus) {
        if let Some(csv) = self.csv.take() {
            let _ = csv.finish();
        }
        let _ = self.log.finish_with_status(status);
    }
}

impl Sink for RunFiles<'_> {
    fn sample(&mut self, t_s: f64, row: &[f64]) -> Result<(), String> {
        self.write(t_s, row).map_err(|e| e.to_string())
    }

    fn solver_stats(&mut self, t_s: f64, stats: &SolverStats) {
        self.solver_record = Some((
            t_s,
            SolverStatsRecord {
                step_size_s: stats.last_step,
                order: stats.last_order as u32,
                steps: stats.steps,
                residual_evaluations: stats.residual_evals + stats.jacobian_residual_evals,
                ..Default::default()
            },
        ));
    }

    fn directory(&self) -> Option<&std::path::Path> {
        Some(self.out.path())
    }
}
