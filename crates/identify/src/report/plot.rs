//! The report's charts, drawn by the project's plotting module (`pneumetro_output::plot`):
//! measured data as markers, the baseline and the extended model as lines.

use pneumetro_output::plot::{self, Axes, Figure, SeriesStyle};
use std::path::Path;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Line,
    Markers,
}

/// One series.
#[derive(Clone, Debug)]
pub struct Series {
    pub name: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub style: Style,
}

/// A chart.
#[derive(Clone, Debug, Default)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub log_x: bool,
    pub series: Vec<Series>,
}

impl Plot {
    /// Draws the chart into the SVG file `dir/name` (720 × 380 px).
    pub fn draw(&self, dir: &Path, name: &str) -> std::io::Result<()> {
        let series: Vec<plot::Series<'_>> = self
            .series
            .iter()
            .map(|s| plot::Series {
                name: &s.name,
                x: &s.x,
                y: &s.y,
                style: match s.style {
                    Style::Line => SeriesStyle::Line,
                    Style::Markers => SeriesStyle::Points,
                },
            })
            .collect();
        let mut figure = Figure::new(
            &self.title,
            &self.x_label,
            &self.y_label,
            &series,
            Axes {
                x_log: self.log_x,
                y_log: false,
            },
        );
        figure.size_px = (720, 380);
        plot::draw(&dir.join(name), &figure).map_err(std::io::Error::other)
    }
}
