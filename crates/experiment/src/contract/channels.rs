//! Named channels with their SI units, and the handles experiments and scripts use.

/// Handle of one channel: its position in every row of its [`Channels`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Channel(usize);

impl Channel {
    /// Position of the channel in a row.
    pub fn index(self) -> usize {
        self.0
    }

    /// The channel's value in `row`.
    pub fn of(self, row: &[f64]) -> f64 {
        row[self.0]
    }
}

/// The channels of an experiment's sample rows: names carry their unit suffix
/// (`front_left.z_m`), units are SI (`m`, `N`, `1` for ratios).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Channels {
    names: Vec<String>,
    units: Vec<String>,
}

impl Channels {
    /// No channel.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a channel; its values come at this position of every row.
    pub fn push(&mut self, name: impl Into<String>, unit: impl Into<String>) -> Channel {
        self.names.push(name.into());
        self.units.push(unit.into());
        Channel(self.names.len() - 1)
    }

    /// Number of channels (the length of every row).
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether there is no channel.
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The channel named `name`.
    pub fn find(&self, name: &str) -> Option<Channel> {
        self.names.iter().position(|n| n == name).map(Channel)
    }

    /// The channels whose name satisfies `pred`, in row order.
    pub fn filter(&self, pred: impl Fn(&str) -> bool) -> Vec<Channel> {
        (0..self.len())
            .filter(|&i| pred(&self.names[i]))
            .map(Channel)
            .collect()
    }

    /// The channels whose name ends with `suffix`, in row order.
    pub fn ending_with(&self, suffix: &str) -> Vec<Channel> {
        self.filter(|n| n.ends_with(suffix))
    }

    /// Every channel, in row order.
    pub fn all(&self) -> Vec<Channel> {
        (0..self.len()).map(Channel).collect()
    }

    /// Name of `channel`.
    pub fn name(&self, channel: Channel) -> &str {
        &self.names[channel.0]
    }

    /// SI unit of `channel`.
    pub fn unit(&self, channel: Channel) -> &str {
        &self.units[channel.0]
    }

    /// (name, unit) of every channel, in row order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &str)> {
        self.names
            .iter()
            .zip(&self.units)
            .map(|(n, u)| (n.as_str(), u.as_str()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn handles_find_their_values() {
        let mut c = Channels::new();
        let z = c.push("front_left.z_m", "m");
        let q = c.push("wheelset_front_1.left.q_n", "N");
        let row = [0.01, 4.2e4];
        assert_eq!(z.of(&row), 0.01);
        assert_eq!(c.find("wheelset_front_1.left.q_n"), Some(q));
        assert_eq!(c.ending_with(".q_n"), vec![q]);
        assert_eq!(c.unit(q), "N");
        assert!(c.find("nothing").is_none());
    }
}
