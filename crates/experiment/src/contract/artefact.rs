//! The files of a run beyond its log and time history: plots, tables and reports, described as
//! data by the experiment and written by the runner.

use super::Channel;
use pneumetro_output::plot::Chart;

/// A file an experiment's outcome adds to its run directory.
#[derive(Clone, Debug, PartialEq)]
pub enum Artefact {
    /// An SVG chart.
    Plot(Plot),
    /// A CSV table.
    Table(Table),
    /// A text file written as it is (a markdown report, a JSON document).
    Text {
        /// File name in the run directory.
        file: String,
        /// Content.
        content: String,
    },
}

/// An SVG chart and its file name.
#[derive(Clone, Debug, PartialEq)]
pub struct Plot {
    /// File name in the run directory (`*.svg`).
    pub file: String,
    /// The chart.
    pub chart: Chart,
}

/// A CSV table: a header of named columns with units, then rows of numbers or texts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// File name in the run directory (`*.csv`).
    pub file: String,
    /// (name, SI unit) of each column; the header reads `name [unit]`.
    pub columns: Vec<(String, String)>,
    /// The rows, one cell per column.
    pub rows: Vec<Vec<TableCell>>,
}

/// One cell of a [`Table`].
#[derive(Clone, Debug, PartialEq)]
pub enum TableCell {
    /// A number.
    Number(f64),
    /// A text.
    Text(String),
}

impl From<f64> for TableCell {
    fn from(x: f64) -> Self {
        TableCell::Number(x)
    }
}

impl From<&str> for TableCell {
    fn from(s: &str) -> Self {
        TableCell::Text(s.to_string())
    }
}

impl From<String> for TableCell {
    fn from(s: String) -> Self {
        TableCell::Text(s)
    }
}

/// A chart of channels against time, drawn by the runner from the samples of the run.
#[derive(Clone, Debug, PartialEq)]
pub struct ChannelPlot {
    /// File name in the run directory (`*.svg`).
    pub file: String,
    /// Title above the chart.
    pub title: String,
    /// Ordinate label with unit.
    pub y_label: String,
    /// (legend entry, channel) of each series.
    pub series: Vec<(String, Channel)>,
    /// Horizontal reference lines over the whole run: (legend entry, value).
    pub levels: Vec<(String, f64)>,
}

impl ChannelPlot {
    /// A chart of `series` against time.
    pub fn new(
        file: impl Into<String>,
        title: impl Into<String>,
        y_label: impl Into<String>,
        series: Vec<(String, Channel)>,
    ) -> Self {
        Self {
            file: file.into(),
            title: title.into(),
            y_label: y_label.into(),
            series,
            levels: Vec::new(),
        }
    }

    /// The same chart with a horizontal line at `value`.
    pub fn with_level(mut self, label: impl Into<String>, value: f64) -> Self {
        self.levels.push((label.into(), value));
        self
    }
}
