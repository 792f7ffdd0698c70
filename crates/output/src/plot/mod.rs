//! SVG line charts of several series against time or frequency.
//!
//! ```no_run
//! use pneumetro_output::plot::{self, Axes, Series};
//! let f = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0];
//! let k = [2.5e5, 2.4e5, 2.9e5, 5.1e5, 7.9e5, 8.2e5];
//! plot::lines(
//!     std::path::Path::new("kdyn.svg"),
//!     "Dynamic stiffness, 10 mm",
//!     "frequency [Hz]",
//!     "K_dyn [N/m]",
//!     &[Series::line("fanno-differential", &f, &k)],
//!     Axes { x_log: true, y_log: false },
//! )?;
//! # Ok::<(), pneumetro_output::OutputError>(())
//! ```
//!
//! Text is laid out with DejaVu Sans, shipped in `assets/` (with its licence) and registered
//! on first use, so plots come out the same on a machine without any installed font. The SVG
//! names the `sans-serif` family; viewers draw it with their own sans-serif font.

mod chart;
mod font;
mod lines;

pub use chart::{Chart, ChartSeries};
pub use lines::{Axes, Figure, LegendPosition, Series, SeriesStyle, draw, lines};
