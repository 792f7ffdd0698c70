//! Progress of a batch on stderr: one bar with ETA on a terminal, one line per finished run.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Mutex;

/// How progress is shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProgressMode {
    /// Nothing (`--quiet`).
    Quiet,
    /// One plain line per finished run (stderr is not a terminal: logs, CI, SLURM).
    Lines,
    /// A progress bar with ETA, and the lines printed above it.
    Bar,
}

impl ProgressMode {
    /// `Bar` on a terminal, `Lines` otherwise; `Quiet` if asked.
    pub fn detect(quiet: bool) -> Self {
        if quiet {
            ProgressMode::Quiet
        } else if std::io::stderr().is_terminal() {
            ProgressMode::Bar
        } else {
            ProgressMode::Lines
        }
    }
}

/// The progress display of one batch.
pub struct Progress {
    mode: ProgressMode,
    bar: Option<ProgressBar>,
    total: usize,
    done: Mutex<usize>,
}

impl Progress {
    /// A display for `total` runs.
    pub fn new(mode: ProgressMode, total: usize) -> Self {
        let bar = (mode == ProgressMode::Bar).then(|| {
            let b = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
            if let Ok(style) = ProgressStyle::with_template(
                "[{elapsed_precise}] {wide_bar:.cyan/blue} {pos}/{len} runs, eta {eta}",
            ) {
                b.set_style(style.progress_chars("=> "));
            }
            // Redraw twice a second so elapsed time and ETA move while runs are in progress.
            b.enable_steady_tick(std::time::Duration::from_millis(500));
            b
        });
        Progress {
            mode,
            bar,
            total,
            done: Mutex::new(0),
        }
    }

    /// Reports a finished (or skipped) run with `text`; the counter goes up by one.
    pub fn finished(&self, text: &str) {
        let mut done = match self.done.lock() {
            Ok(d) => d,
            Err(p) => p.into_inner(),
        };
        *done += 1;
        let width = self.total.to_string().len();
        let line = format!("[{:>width$}/{}] {text}", *done, self.total);
        match self.mode {
            ProgressMode::Quiet => {}
            ProgressMode::Lines => eprintln!("{line}"),
            ProgressMode::Bar => {
                if let Some(b) = &self.bar {
                    b.println(&line);
                    b.inc(1);
                }
            }
        }
    }

    /// A message outside the per-run lines (not shown when quiet).
    pub fn note(&self, text: &str) {
        match (&self.bar, self.mode) {
            (_, ProgressMode::Quiet) => {}
            (Some(b), _) => b.println(text),
            (None, _) => eprintln!("{text}"),
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
