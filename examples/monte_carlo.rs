//! A Monte Carlo ensemble with standard errors: 256 independent von Karman records of 60 s
//! (covariance-exact at 0.01 s), run in batches without storing them; the realized RMS of
//! each component against the generator's predicted RMS, judged by its standard error (z),
//! and beside it the specification's sigma, which the rational von Karman filters
//! approximate.
//!
//! `cargo run --release -p turb --example monte_carlo`

use turb::ensemble::EnsembleConfig;
use turb::prelude::*;

fn main() -> Result<(), turb::Error> {
    let table2 =
        TurbulenceSpec { altitude: Some(20.0), w20: Some(15.0), span: 107.3, ..Default::default() };
    let params = table2.params(Model::VonKarman)?;
    let gusts = GustConfig::new(Model::VonKarman, params, 15.0, 0.01)
        .method(Method::Exact)
        .seed(7)
        .check()?;
    let predicted = gusts.predicted_variance(6_001)?;
    let stats = EnsembleConfig::new(gusts, 6_001, 256).check()?.run()?;
    let spectra = Spectra::new(Model::VonKarman, params);
    println!("channel  rms +- se (256 records)     predicted  z      sigma (spec)");
    for ((c, component), var) in stats.channels.iter().zip(Component::ALL).zip(predicted) {
        let z = (c.rms.value - var.sqrt()) / c.rms.standard_error;
        let (rms, se, unit) = (c.rms.value, c.rms.standard_error, &c.unit);
        let sigma = spectra.variance(component).sqrt();
        println!(
            "{:7}  {rms:.5} +- {se:.5} {unit:6}  {:.5}    {z:+.2}  {sigma:.5}",
            c.name,
            var.sqrt()
        );
    }
    Ok(())
}
