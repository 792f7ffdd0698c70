//! Reading and validating a measured-data set: a folder with `dataset.toml` and one CSV per
//! test (docs/measured-data.md).

mod error;
mod manifest;
mod record;

pub use error::DatasetError;
pub use manifest::{
    Ambient, Assembly, BellowsInfo, LineInfo, Manifest, SensorInfo, TankInfo, TestKind, TestSpec,
};
pub use record::{COLUMNS, Record};

use std::path::{Path, PathBuf};

/// A manifest with every record it references, read and checked.
#[derive(Clone, Debug)]
pub struct Dataset {
    /// Folder the dataset was read from.
    pub dir: PathBuf,
    pub manifest: Manifest,
    /// One record per test, in manifest order.
    pub records: Vec<Record>,
}

impl Dataset {
    /// Reads `dir/dataset.toml` and every CSV it lists (in parallel) and checks each record
    /// against its test kind.
    pub fn load(dir: &Path) -> Result<Self, DatasetError> {
        use rayon::prelude::*;
        let mpath = dir.join("dataset.toml");
        let manifest = Manifest::read(&mpath)?;
        let records: Result<Vec<Record>, DatasetError> = manifest
            .tests
            .par_iter()
            .map(|t| {
                let path = manifest.csv_path(dir, t);
                if !path.is_file() {
                    return Err(DatasetError::ManifestField {
                        path: mpath.clone(),
                        field: format!("test (id = \"{}\").file", t.id),
                        message: format!("references `{}`, which does not exist", path.display()),
                    });
                }
                let r = Record::read_csv(&path)?;
                check_record(&manifest, t, &r, &path)?;
                Ok(r)
            })
            .collect();
        Ok(Self {
            dir: dir.to_path_buf(),
            manifest,
            records: records?,
        })
    }

    /// Builds a dataset from parts already in memory (the generator, tests), with the same
    /// record checks as [`Dataset::load`].
    pub fn from_parts(
        dir: &Path,
        manifest: Manifest,
        records: Vec<Record>,
    ) -> Result<Self, DatasetError> {
        for (t, r) in manifest.tests.iter().zip(&records) {
            check_record(&manifest, t, r, &manifest.csv_path(dir, t))?;
        }
        Ok(Self {
            dir: dir.to_path_buf(),
            manifest,
            records,
        })
    }

    /// Iterates over (test, record) pairs.
    pub fn tests(&self) -> impl Iterator<Item = (&TestSpec, &Record)> {
        self.manifest.tests.iter().zip(&self.records)
    }
}

/// Checks that a record has what its test kind needs.
fn check_record(m: &Manifest, t: &TestSpec, r: &Record, path: &Path) -> Result<(), DatasetError> {
    let err = |message: String| DatasetError::Record {
        path: path.to_path_buf(),
        message,
    };
    let need = |name: &str, present: bool| {
        if present {
            Ok(())
        } else {
            Err(err(format!(
                "test \"{}\" ({}) needs the column `{name}`",
                t.id,
                t.kind.name()
            )))
        }
    };
    match t.kind {
        TestKind::Sine => {
            need(
                "force_n or p_bellows_gauge_pa",
                r.force_n.is_some() || r.p_bellows_gauge_pa.is_some(),
            )?;
            let f = t.frequency_hz.unwrap_or(1.0);
            let dur = r.time_s[r.len() - 1] - r.time_s[0];
            let periods = dur * f;
            if periods < 3.0 {
                return Err(err(format!(
                    "sine test \"{}\" at {f} Hz holds {periods:.2} periods; at least 3 are needed",
                    t.id
                )));
            }
            let spp = r.len() as f64 / periods;
            if spp < 8.0 {
                return Err(err(format!(
                    "sine test \"{}\" at {f} Hz has {spp:.1} samples per period; at least 8 are needed",
                    t.id
                )));
            }
            let _ = m;
        }
        TestKind::Step => {
            need(
                "force_n or p_bellows_gauge_pa",
                r.force_n.is_some() || r.p_bellows_gauge_pa.is_some(),
            )?;
            if r.len() < 20 {
                return Err(err(format!(
                    "step test \"{}\" has {} samples, at least 20 are needed",
                    t.id,
                    r.len()
                )));
            }
        }
        TestKind::QuasiStatic | TestKind::Deflate => {
            need("force_n", r.force_n.is_some())?;
            need("p_bellows_gauge_pa", r.p_bellows_gauge_pa.is_some())?;
            if r.len() < 20 {
                return Err(err(format!(
                    "test \"{}\" has {} samples, at least 20 are needed",
                    t.id,
                    r.len()
                )));
            }
        }
    }
    Ok(())
}
