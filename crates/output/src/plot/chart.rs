//! A chart that owns its data, to be drawn later (an experiment's outcome lists its charts; the
//! runner draws them into its output directory).

use super::{Axes, Figure, LegendPosition, Series, SeriesStyle, draw};
use crate::OutputError;
use std::path::Path;

/// A named series that owns its points.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ChartSeries {
    /// Legend entry (empty: not in the legend).
    pub name: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates (same length as `x`).
    pub y: Vec<f64>,
    /// Line, markers or both.
    pub style: SeriesStyle,
}

impl ChartSeries {
    /// A line series.
    pub fn line(name: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Self {
            name: name.into(),
            x,
            y,
            style: SeriesStyle::Line,
        }
    }

    /// A marker series.
    pub fn points(name: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Self {
            name: name.into(),
            x,
            y,
            style: SeriesStyle::Points,
        }
    }
}

/// Everything a chart shows, owned.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    /// Title above the chart.
    pub title: String,
    /// Abscissa label with unit, e.g. `t [s]`.
    pub x_label: String,
    /// Ordinate label with unit.
    pub y_label: String,
    /// The series.
    pub series: Vec<ChartSeries>,
    /// Axis scales.
    pub axes: Axes,
    /// Size in pixels.
    pub size_px: (u32, u32),
    /// Fixed abscissa range (default: the data).
    pub x_range: Option<(f64, f64)>,
    /// Fixed ordinate range (default: the data with a 5 % margin).
    pub y_range: Option<(f64, f64)>,
    /// Legend placement.
    pub legend: LegendPosition,
}

impl Chart {
    /// A chart with the default size, ranges and legend place.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        series: Vec<ChartSeries>,
        axes: Axes,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            axes,
            size_px: (900, 540),
            x_range: None,
            y_range: None,
            legend: LegendPosition::UpperRight,
        }
    }

    /// Draws the chart into the SVG file `path`.
    pub fn draw(&self, path: &Path) -> Result<(), OutputError> {
        let series: Vec<Series<'_>> = self
            .series
            .iter()
            .map(|s| Series {
                name: &s.name,
                x: &s.x,
                y: &s.y,
                style: s.style,
            })
            .collect();
        draw(
            path,
            &Figure {
                title: &self.title,
                x_label: &self.x_label,
                y_label: &self.y_label,
                series: &series,
                axes: self.axes,
                size_px: self.size_px,
                x_range: self.x_range,
                y_range: self.y_range,
                legend: self.legend,
            },
        )
    }
}
