//! `--shard I/N`: one deterministic share of a batch, for cluster job arrays.

use std::fmt;
use std::str::FromStr;

/// Share `index` of `count` (1 ≤ index ≤ count). Run `i` of the batch (expansion order, from 0)
/// belongs to share `i mod count + 1`, so shares differ in size by at most one run and mix the
/// groups of the batch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Share number, from 1.
    pub index: usize,
    /// Number of shares.
    pub count: usize,
}

impl Shard {
    /// The whole batch (`1/1`).
    pub const ALL: Shard = Shard { index: 1, count: 1 };

    /// Whether run `run_index` belongs to this share.
    pub fn contains(&self, run_index: usize) -> bool {
        run_index % self.count == self.index - 1
    }

    /// Whether this is the whole batch.
    pub fn is_all(&self) -> bool {
        self.count == 1
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || {
            format!(
                "`{s}` is not a shard; write I/N with 1 ≤ I ≤ N (e.g. 3/8, or ${{SLURM_ARRAY_TASK_ID}}/8)"
            )
        };
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if index == 0 || count == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shares_partition_the_runs() {
        let n = 4;
        let shards: Vec<Shard> = (1..=n).map(|i| Shard { index: i, count: n }).collect();
        for run in 0..23 {
            assert_eq!(shards.iter().filter(|s| s.contains(run)).count(), 1);
        }
        let sizes: Vec<usize> = shards
            .iter()
            .map(|s| (0..23).filter(|r| s.contains(*r)).count())
            .collect();
        assert_eq!(sizes, vec![6, 6, 6, 5]);
    }

    #[test]
    fn parsing() {
        assert_eq!("2/4".parse::<Shard>(), Ok(Shard { index: 2, count: 4 }));
        assert!("0/4".parse::<Shard>().is_err());
        assert!("5/4".parse::<Shard>().is_err());
        assert!("2-4".parse::<Shard>().is_err());
    }
}
