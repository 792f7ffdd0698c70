//! Writes an outcome's artefacts (plots, tables, texts) into the run directory.

use crate::contract::{Artefact, TableCell};
use crate::run::OutputDir;
use pneumetro_output::OutputError;
use pneumetro_output::csv::{Cell, Column, CsvWriter};

/// Writes every artefact into `out`.
pub fn write_artefacts(out: &OutputDir, artefacts: &[Artefact]) -> Result<(), OutputError> {
    for a in artefacts {
        match a {
            Artefact::Plot(p) => p.chart.draw(&out.file(&p.file))?,
            Artefact::Table(t) => {
                let path = out.file(&t.file);
                let columns: Vec<Column> =
                    t.columns.iter().map(|(n, u)| Column::new(n, u)).collect();
                let mut csv = CsvWriter::create(&path, &columns)?;
                for row in &t.rows {
                    let cells: Vec<Cell<'_>> = row
                        .iter()
                        .map(|c| match c {
                            TableCell::Number(x) => Cell::Number(*x),
                            TableCell::Text(s) => Cell::Text(s),
                        })
                        .collect();
                    csv.write_cells(&cells)?;
                }
                csv.finish()?;
            }
            Artefact::Text { file, content } => {
                let path = out.file(file);
                std::fs::write(&path, content).map_err(|e| OutputError::io(&path, e))?;
            }
        }
    }
    Ok(())
}
