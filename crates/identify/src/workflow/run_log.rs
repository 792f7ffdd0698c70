//! The record of a run as it proceeds: the decisions in the order they are taken (the
//! diagnosis's decision path) and the wall time of each stage.

use serde::Serialize;
use std::time::Instant;

/// Wall time of one stage of a run.
#[derive(Clone, Debug, Serialize)]
pub struct StageTime {
    /// What the stage did.
    pub stage: String,
    /// Wall time of the stage, s.
    pub wall_s: f64,
}

/// What a run recorded, in order.
pub struct RunRecord {
    pub decision_path: Vec<String>,
    pub stage_times: Vec<StageTime>,
    /// Wall time from the start of the run to the end of its record, s.
    pub wall_time_s: f64,
}

/// Decisions and stage wall times of a run; with `verbose`, each decision is also printed to
/// stderr as it is taken, after the run's elapsed time.
pub struct RunLog {
    start: Instant,
    last_lap: Instant,
    verbose: bool,
    decisions: Vec<String>,
    stages: Vec<StageTime>,
}

impl RunLog {
    /// Starts the record (and the first stage) now.
    pub fn new(verbose: bool) -> Self {
        let now = Instant::now();
        Self {
            start: now,
            last_lap: now,
            verbose,
            decisions: Vec::new(),
            stages: Vec::new(),
        }
    }

    /// Closes the stage that started at the previous lap (or at the start of the run).
    pub fn lap(&mut self, stage: impl Into<String>) {
        let now = Instant::now();
        self.stages.push(StageTime {
            stage: stage.into(),
            wall_s: (now - self.last_lap).as_secs_f64(),
        });
        self.last_lap = now;
    }

    /// Records a decision.
    pub fn note(&mut self, decision: String) {
        self.progress(&decision);
        self.decisions.push(decision);
    }

    /// Prints a line of progress when verbose, without recording it.
    pub fn progress(&self, line: &str) {
        if self.verbose {
            eprintln!("[{:7.1} s] {line}", self.start.elapsed().as_secs_f64());
        }
    }

    /// Ends the record.
    pub fn finish(self) -> RunRecord {
        RunRecord {
            decision_path: self.decisions,
            stage_times: self.stages,
            wall_time_s: self.start.elapsed().as_secs_f64(),
        }
    }
}
