//! The batch file schema (TOML).
//!
//! ```toml
//! name = "heat transfer in curve"     # optional, shown in the batch table
//!
//! [[group]]                           # any number of groups
//! name = "curve-heq"                  # optional (default "group N")
//! scenarios = ["curve"]               # registered scenario names
//! vehicles = ["../vehicles/metro_reference.toml", "../vehicles/metro_no_valves.toml"]
//! combine = "product"                 # "product" (default): every combination of the sweep
//!                                     # lists; "zip": the i-th values together
//! [group.set]                         # values shared by every run of the group
//! t_end_s = 60
//! [group.sweep]                       # lists of values to sweep
//! heat_transfer_w_per_k = [0, 1, 10, 1e4]
//! ```
//! Runs = scenarios × vehicles × sweep combinations. Paths are relative to the batch file.

use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

/// A batch file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BatchFile {
    /// Name shown in the batch table.
    pub name: Option<String>,
    /// Groups of runs.
    #[serde(rename = "group", default)]
    pub groups: Vec<GroupSpec>,
    /// Published values shown beside the computed metrics in the batch table.
    #[serde(rename = "reference", default)]
    pub references: Vec<ReferenceSpec>,
}

/// Published values (e.g. from the thesis) for the runs that match, shown beside the computed
/// metrics in the batch table:
///
/// ```toml
/// [[reference]]
/// source = "thesis Table 4.3"
/// scenario = "curve"                      # optional: runs of this scenario
/// vehicle = "metro_reference.toml"        # optional: runs of this vehicle file (name)
/// when = { heat_transfer_w_per_k = 0 }    # optional: runs with these parameter values
/// values = { air_injected_kg = 0.049 }    # metric name → published value
/// ```
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceSpec {
    /// Where the values are published.
    pub source: String,
    /// Scenario the values apply to.
    pub scenario: Option<String>,
    /// Vehicle file name the values apply to.
    pub vehicle: Option<String>,
    /// Parameter values a run must have.
    #[serde(default)]
    pub when: BTreeMap<String, Spanned<toml::Value>>,
    /// Metric → published value.
    pub values: BTreeMap<String, f64>,
}

/// How the sweep lists of a group combine.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Combine {
    /// Every combination (cartesian product); the last name in alphabetical order varies
    /// fastest.
    #[default]
    Product,
    /// The i-th value of every list together; all lists have the same length.
    Zip,
}

/// A group of runs: scenarios × vehicles × sweep.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroupSpec {
    /// Group name.
    pub name: Option<String>,
    /// Scenario names.
    pub scenarios: Vec<Spanned<String>>,
    /// Vehicle (or rig) files, relative to the batch file.
    #[serde(default)]
    pub vehicles: Vec<Spanned<String>>,
    /// How sweep lists combine.
    #[serde(default)]
    pub combine: Combine,
    /// Values shared by every run.
    #[serde(default)]
    pub set: BTreeMap<String, Spanned<toml::Value>>,
    /// Lists of values to sweep.
    #[serde(default)]
    pub sweep: BTreeMap<String, Spanned<Vec<Spanned<toml::Value>>>>,
}

/// A scenario file, given to `pneumetro run` instead of a scenario name.
///
/// ```toml
/// scenario = "synthetic"
/// vehicle = "../vehicles/metro_reference.toml"   # if the scenario takes one
/// [parameters]
/// t_end_s = 5
/// ```
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Scenario name.
    pub scenario: Spanned<String>,
    /// Vehicle file, relative to the scenario file.
    pub vehicle: Option<Spanned<String>>,
    /// Parameter values.
    #[serde(default)]
    pub parameters: BTreeMap<String, Spanned<toml::Value>>,
}
