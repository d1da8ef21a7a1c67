//! # turb-signals: one signal type
//!
//! [`Signals`] is what every crate of the toolkit speaks for time series: gust records,
//! CETI control histories, ADE gust equivalents, simulated responses. It holds a uniform
//! time grid `t_k = k dt` (s), channel names and units, and the samples **by channel**
//! (column-major: channel `j` is one contiguous slice), so a consumer asks for a channel by
//! name (`signals.channel("q")?`) and never does index arithmetic or a transpose:
//!
//! ```
//! use turb_signals::Signals;
//!
//! let s = Signals::new(0.01, &[("u", "ft/s"), ("q", "rad/s")], vec![vec![1.0, 2.0, 3.0], vec![0.1, 0.2, 0.3]])?;
//! assert_eq!(s.channel("q")?, &[0.1, 0.2, 0.3]);
//! assert_eq!(s.unit("u")?, "ft/s");
//! assert_eq!(s.time_s(), vec![0.0, 0.01, 0.02]);
//! let mut frame = [0.0; 2];
//! s.frame(1, &mut frame);                       // one sample of every channel
//! assert_eq!(frame, [2.0, 0.2]);
//! assert!(s.channel("r").unwrap_err().to_string().contains("u, q"));
//! # Ok::<(), turb_signals::SignalError>(())
//! ```
//!
//! As python-control's signals, a `Signals` carries its names; as dasp's frames, a sample
//! of every channel is a frame ([`Signals::frame`], [`Signals::from_frames`]).

#![warn(missing_docs)]

/// Why a set of signals cannot be built or a channel not found: each names the channel,
/// the index or the value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SignalError {
    /// No channel of that name.
    #[error("no channel '{name}' (channels: {available})")]
    UnknownChannel {
        /// The name asked for.
        name: String,
        /// The channels there are, comma separated.
        available: String,
    },
    /// The time step is not finite and > 0.
    #[error("dt_s must be finite and > 0, got {0}")]
    Step(f64),
    /// A channel's length differs from the first channel's.
    #[error("channel '{name}' has {len} samples, channel '{first}' has {expected}")]
    Length {
        /// The channel.
        name: String,
        /// Its length.
        len: usize,
        /// The first channel.
        first: String,
        /// The first channel's length.
        expected: usize,
    },
    /// The names, units and data do not have one entry per channel.
    #[error("{names} channel names for {data} channels of data")]
    Channels {
        /// Names given.
        names: usize,
        /// Channels of data given.
        data: usize,
    },
    /// A channel name appears twice.
    #[error("channel name '{0}' appears twice")]
    Duplicate(String),
    /// A channel's unit is not the one expected.
    #[error("channel '{name}' is in {unit}, expected {expected}")]
    Unit {
        /// The channel.
        name: String,
        /// Its unit.
        unit: String,
        /// The unit expected.
        expected: String,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, SignalError>;

/// Named multichannel time series on the uniform grid `t_k = k dt_s`, stored by channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    dt_s: f64,
    names: Vec<String>,
    units: Vec<String>,
    /// Channel `j` is `data[j * len .. (j + 1) * len]`.
    data: Vec<f64>,
    len: usize,
}

impl Signals {
    /// Signals from `(name, unit)` pairs and one vector of samples per channel, all of one
    /// length, at step `dt_s` (s, finite and > 0); names must be distinct.
    pub fn new(dt_s: f64, channels: &[(&str, &str)], data: Vec<Vec<f64>>) -> Result<Self> {
        let names = channels.iter().map(|(n, _)| n.to_string()).collect();
        let units = channels.iter().map(|(_, u)| u.to_string()).collect();
        Self::from_channels(dt_s, names, units, data)
    }

    /// [`Signals::new`] from owned names and units.
    pub fn from_channels(
        dt_s: f64,
        names: Vec<String>,
        units: Vec<String>,
        data: Vec<Vec<f64>>,
    ) -> Result<Self> {
        check(dt_s, &names, &units, data.len())?;
        let len = data.first().map_or(0, Vec::len);
        for (name, c) in names.iter().zip(&data) {
            if c.len() != len {
                return Err(SignalError::Length {
                    name: name.clone(),
                    len: c.len(),
                    first: names[0].clone(),
                    expected: len,
                });
            }
        }
        Ok(Signals { dt_s, names, units, data: data.concat(), len })
    }

    /// Signals from frames (one slice of every channel per sample, time-major, as a
    /// simulator steps): the transpose is done here, once.
    pub fn from_frames<F: AsRef<[f64]>>(
        dt_s: f64,
        names: Vec<String>,
        units: Vec<String>,
        frames: &[F],
    ) -> Result<Self> {
        let m = names.len();
        check(dt_s, &names, &units, m)?;
        let len = frames.len();
        let mut data = vec![0.0; m * len];
        for (k, f) in frames.iter().enumerate() {
            let f = f.as_ref();
            if f.len() != m {
                return Err(SignalError::Channels { names: m, data: f.len() });
            }
            for (j, v) in f.iter().enumerate() {
                data[j * len + k] = *v;
            }
        }
        Ok(Signals { dt_s, names, units, data, len })
    }

    /// Time step, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Samples per channel.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Number of channels.
    pub fn n_channels(&self) -> usize {
        self.names.len()
    }

    /// Channel names, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Channel units, in order.
    pub fn units(&self) -> &[String] {
        &self.units
    }

    /// Sample times `k dt_s`, s.
    pub fn time_s(&self) -> Vec<f64> {
        (0..self.len).map(|k| k as f64 * self.dt_s).collect()
    }

    /// The index of channel `name`.
    pub fn index(&self, name: &str) -> Result<usize> {
        self.names.iter().position(|n| n == name).ok_or_else(|| SignalError::UnknownChannel {
            name: name.to_string(),
            available: self.names.join(", "),
        })
    }

    /// The samples of channel `name`.
    pub fn channel(&self, name: &str) -> Result<&[f64]> {
        Ok(self.channel_at(self.index(name)?))
    }

    /// The samples of channel `j` (panics if `j >= n_channels()`).
    pub fn channel_at(&self, j: usize) -> &[f64] {
        &self.data[j * self.len..(j + 1) * self.len]
    }

    /// The unit of channel `name`.
    pub fn unit(&self, name: &str) -> Result<&str> {
        Ok(&self.units[self.index(name)?])
    }

    /// Refuses channel `name` unless it is in `expected` (a unit check before a model that
    /// takes fixed units is driven).
    pub fn require_unit(&self, name: &str, expected: &str) -> Result<&[f64]> {
        let unit = self.unit(name)?;
        if unit != expected {
            return Err(SignalError::Unit {
                name: name.to_string(),
                unit: unit.to_string(),
                expected: expected.to_string(),
            });
        }
        self.channel(name)
    }

    /// Every channel: `(name, unit, samples)`.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &str, &[f64])> {
        (0..self.n_channels()).map(|j| (&*self.names[j], &*self.units[j], self.channel_at(j)))
    }

    /// Sample `k` of every channel into `out` (`out.len() == n_channels()`).
    pub fn frame(&self, k: usize, out: &mut [f64]) {
        for (j, o) in out.iter_mut().enumerate() {
            *o = self.data[j * self.len + k];
        }
    }

    /// The channels `names`, in that order.
    pub fn select(&self, names: &[&str]) -> Result<Signals> {
        let idx: Vec<usize> = names.iter().map(|n| self.index(n)).collect::<Result<_>>()?;
        let data = idx.iter().map(|&j| self.channel_at(j).to_vec()).collect();
        Signals::from_channels(
            self.dt_s,
            idx.iter().map(|&j| self.names[j].clone()).collect(),
            idx.iter().map(|&j| self.units[j].clone()).collect(),
            data,
        )
    }
}

fn check(dt_s: f64, names: &[String], units: &[String], channels: usize) -> Result<()> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(SignalError::Step(dt_s));
    }
    if names.len() != channels || units.len() != channels {
        return Err(SignalError::Channels { names: names.len(), data: channels });
    }
    if let Some((_, n)) = names.iter().enumerate().find(|(i, n)| names[..*i].contains(n)) {
        return Err(SignalError::Duplicate(n.clone()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: &[&str]) -> Vec<String> {
        v.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn frames_and_channels_are_transposes_of_each_other() {
        let frames: Vec<[f64; 3]> =
            (0..5).map(|k| [k as f64, 10.0 * k as f64, -(k as f64)]).collect();
        let s =
            Signals::from_frames(0.5, names(&["a", "b", "c"]), names(&["m", "m", "s"]), &frames)
                .unwrap();
        assert_eq!(s.len(), 5);
        assert_eq!(s.channel("b").unwrap(), &[0.0, 10.0, 20.0, 30.0, 40.0]);
        let mut f = [0.0; 3];
        for (k, frame) in frames.iter().enumerate() {
            s.frame(k, &mut f);
            assert_eq!(&f, frame);
        }
        let again = Signals::from_channels(
            0.5,
            names(&["a", "b", "c"]),
            names(&["m", "m", "s"]),
            s.iter().map(|(_, _, c)| c.to_vec()).collect(),
        )
        .unwrap();
        assert_eq!(again, s);
        assert_eq!(s.select(&["c", "a"]).unwrap().channel_at(0), s.channel("c").unwrap());
        assert_eq!(s.time_s()[4], 2.0);
    }

    #[test]
    fn bad_shapes_names_and_units_are_errors_naming_them() {
        let e =
            Signals::new(0.1, &[("u", "ft/s"), ("v", "ft/s")], vec![vec![1.0; 3], vec![1.0; 2]])
                .unwrap_err();
        assert_eq!(e.to_string(), "channel 'v' has 2 samples, channel 'u' has 3");
        assert!(matches!(Signals::new(0.0, &[], vec![]), Err(SignalError::Step(_))));
        assert!(matches!(Signals::new(f64::NAN, &[], vec![]), Err(SignalError::Step(_))));
        let e = Signals::new(0.1, &[("u", "m"), ("u", "m")], vec![vec![1.0], vec![2.0]]);
        assert_eq!(e.unwrap_err(), SignalError::Duplicate("u".into()));
        let e = Signals::new(0.1, &[("u", "m")], vec![vec![1.0], vec![2.0]]);
        assert_eq!(e.unwrap_err(), SignalError::Channels { names: 1, data: 2 });
        let s = Signals::new(0.1, &[("u", "m/s")], vec![vec![1.0]]).unwrap();
        let e = s.require_unit("u", "ft/s").unwrap_err().to_string();
        assert_eq!(e, "channel 'u' is in m/s, expected ft/s");
        let frames = [[1.0, 2.0], [3.0, 4.0]];
        let e = Signals::from_frames(0.1, names(&["a"]), names(&["m"]), &frames).unwrap_err();
        assert_eq!(e, SignalError::Channels { names: 1, data: 2 });
    }
}
