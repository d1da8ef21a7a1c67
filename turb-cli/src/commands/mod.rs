//! One module per subcommand.

pub mod c2d;
pub mod ceti;
pub mod coherence;
pub mod field;
pub mod gust;
pub mod lsim;
pub mod progress;
pub mod psd;
pub mod run;
pub mod simulate;
pub mod spectrum;
pub mod vehicle;
pub mod welch_args;
pub mod wind;
