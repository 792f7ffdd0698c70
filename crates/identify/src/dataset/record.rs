//! One recorded test: the CSV of docs/measured-data.md#csv, read into channel vectors.

use super::DatasetError;
use std::path::Path;

/// The channels of one CSV record, SI units. A channel that was not recorded is `None`;
/// an empty cell inside a recorded channel is `NaN`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Record {
    /// Sample times, s, strictly increasing.
    pub time_s: Vec<f64>,
    /// Upper-plate displacement from nominal height, m, positive = extension.
    pub displacement_m: Vec<f64>,
    /// Load-cell force, N, positive = the bellows pushes on the actuator.
    pub force_n: Option<Vec<f64>>,
    /// Bellows gauge pressure, Pa.
    pub p_bellows_gauge_pa: Option<Vec<f64>>,
    /// Tank gauge pressure, Pa.
    pub p_tank_gauge_pa: Option<Vec<f64>>,
    /// Bellows thermocouple, K.
    pub temp_bellows_k: Option<Vec<f64>>,
    /// Tank thermocouple, K.
    pub temp_tank_k: Option<Vec<f64>>,
}

/// Column names of the format, in the order the writer uses.
pub const COLUMNS: [&str; 7] = [
    "time_s",
    "displacement_m",
    "force_n",
    "p_bellows_gauge_pa",
    "p_tank_gauge_pa",
    "temp_bellows_k",
    "temp_tank_k",
];

impl Record {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time_s.len()
    }
    /// Whether the record has no sample.
    pub fn is_empty(&self) -> bool {
        self.time_s.is_empty()
    }

    /// The channel named as in [`COLUMNS`].
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        match name {
            "time_s" => Some(&self.time_s),
            "displacement_m" => Some(&self.displacement_m),
            "force_n" => self.force_n.as_deref(),
            "p_bellows_gauge_pa" => self.p_bellows_gauge_pa.as_deref(),
            "p_tank_gauge_pa" => self.p_tank_gauge_pa.as_deref(),
            "temp_bellows_k" => self.temp_bellows_k.as_deref(),
            "temp_tank_k" => self.temp_tank_k.as_deref(),
            _ => None,
        }
    }

    /// Reads a CSV file. Checks the header, that every cell is a number (or empty), and that
    /// time is finite and strictly increasing; errors name the file, line and column.
    pub fn read_csv(path: &Path) -> Result<Self, DatasetError> {
        let text = std::fs::read_to_string(path).map_err(|source| DatasetError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse_csv(&text, path)
    }

    /// Parses CSV text; `path` is only used in messages.
    pub fn parse_csv(text: &str, path: &Path) -> Result<Self, DatasetError> {
        let mut lines = text.lines();
        let header = lines.next().ok_or_else(|| DatasetError::CsvHeader {
            path: path.to_path_buf(),
            message: "empty file".into(),
        })?;
        let names: Vec<&str> = header.split(',').map(|s| s.trim()).collect();
        let mut slot = Vec::with_capacity(names.len());
        let mut seen = [false; COLUMNS.len()];
        for n in &names {
            let k = COLUMNS.iter().position(|c| c == n);
            if let Some(k) = k {
                if seen[k] {
                    return Err(DatasetError::CsvHeader {
                        path: path.to_path_buf(),
                        message: format!("column `{n}` appears twice"),
                    });
                }
                seen[k] = true;
            }
            slot.push(k);
        }
        for required in [0usize, 1] {
            if !seen[required] {
                return Err(DatasetError::CsvHeader {
                    path: path.to_path_buf(),
                    message: format!(
                        "required column `{}` is missing (known columns: {})",
                        COLUMNS[required],
                        COLUMNS.join(", ")
                    ),
                });
            }
        }
        let mut cols: Vec<Vec<f64>> = vec![Vec::new(); COLUMNS.len()];
        let mut any_value = [false; COLUMNS.len()];
        for (i, row) in lines.enumerate() {
            let line = i + 2;
            if row.trim().is_empty() {
                continue;
            }
            let cells: Vec<&str> = row.split(',').collect();
            if cells.len() != names.len() {
                return Err(DatasetError::CsvRow {
                    path: path.to_path_buf(),
                    line,
                    message: format!(
                        "{} cells, the header has {} columns",
                        cells.len(),
                        names.len()
                    ),
                });
            }
            for (cell, k) in cells.iter().zip(&slot) {
                let Some(k) = *k else { continue };
                let c = cell.trim();
                let v = if c.is_empty() {
                    f64::NAN
                } else {
                    let v: f64 = c.parse().map_err(|_| DatasetError::CsvCell {
                        path: path.to_path_buf(),
                        line,
                        column: COLUMNS[k].into(),
                        message: format!("`{c}` is not a number"),
                    })?;
                    if !v.is_finite() {
                        return Err(DatasetError::CsvCell {
                            path: path.to_path_buf(),
                            line,
                            column: COLUMNS[k].into(),
                            message: format!("`{c}` is not finite"),
                        });
                    }
                    any_value[k] = true;
                    v
                };
                if k <= 1 && v.is_nan() {
                    return Err(DatasetError::CsvCell {
                        path: path.to_path_buf(),
                        line,
                        column: COLUMNS[k].into(),
                        message: "empty cell in a required column".into(),
                    });
                }
                cols[k].push(v);
            }
            let t = cols[0].len();
            if t >= 2 && cols[0][t - 1] <= cols[0][t - 2] {
                return Err(DatasetError::CsvRow {
                    path: path.to_path_buf(),
                    line,
                    message: format!(
                        "time_s = {} is not greater than the previous row's {} (time must increase strictly)",
                        cols[0][t - 1],
                        cols[0][t - 2]
                    ),
                });
            }
        }
        if cols[0].len() < 2 {
            return Err(DatasetError::Record {
                path: path.to_path_buf(),
                message: format!("{} data rows, at least 2 are needed", cols[0].len()),
            });
        }
        let mut take = |k: usize| {
            if seen[k] && any_value[k] {
                Some(std::mem::take(&mut cols[k]))
            } else {
                None
            }
        };
        Ok(Record {
            time_s: take(0).unwrap_or_default(),
            displacement_m: take(1).unwrap_or_default(),
            force_n: take(2),
            p_bellows_gauge_pa: take(3),
            p_tank_gauge_pa: take(4),
            temp_bellows_k: take(5),
            temp_tank_k: take(6),
        })
    }

    /// Writes the record as CSV (the generator's output); `decimals` per column.
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        use std::fmt::Write as _;
        let chans: Vec<(&str, &[f64], usize)> = [
            ("time_s", Some(&self.time_s[..]), 4usize),
            ("displacement_m", Some(&self.displacement_m[..]), 7),
            ("force_n", self.force_n.as_deref(), 1),
            ("p_bellows_gauge_pa", self.p_bellows_gauge_pa.as_deref(), 1),
            ("p_tank_gauge_pa", self.p_tank_gauge_pa.as_deref(), 1),
            ("temp_bellows_k", self.temp_bellows_k.as_deref(), 3),
            ("temp_tank_k", self.temp_tank_k.as_deref(), 3),
        ]
        .into_iter()
        .filter_map(|(n, c, d)| c.map(|c| (n, c, d)))
        .collect();
        let mut s = String::with_capacity(self.len() * 64);
        let header: Vec<&str> = chans.iter().map(|c| c.0).collect();
        s.push_str(&header.join(","));
        s.push('\n');
        for i in 0..self.len() {
            for (j, (_, c, d)) in chans.iter().enumerate() {
                if j > 0 {
                    s.push(',');
                }
                if c[i].is_finite() {
                    let _ = write!(s, "{:.*}", d, c[i]);
                }
            }
            s.push('\n');
        }
        std::fs::write(path, s)
    }
}
