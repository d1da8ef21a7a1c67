//! The CETI-ADE mapping of the thesis with its diagnostics: the UH-60 CETI control histories
//! (sigma = 3 ft/s, U0 = 15 ft/s) mapped to gusts through the pseudo-inverse of the UH-60's
//! gust matrix (the A columns of u..r), with the singular values, the condition number and
//! the residual of the fit.
//!
//! `cargo run -p turb --example ceti_ade`

use turb::ade::{AdeMapped, AdeOptions, BtVariant, Weighting};
use turb::ceti::{CetiKind, CetiOptions, NoiseConvention, Uh60Condition};
use turb::lti::NoiseOptions;
use turb::output::RecordOptions;
use turb::prelude::*;

fn main() -> Result<(), turb::Error> {
    let history = CetiOptions {
        condition: Uh60Condition { sigma: Some(3.0), u0: Some(15.0), length: 26.83 },
        alternative: false,
        record: RecordOptions::new(0.01, 600.0),
        noise: NoiseOptions { seed: 1, common_noise: None },
        convention: NoiseConvention::UnitIntensity,
    };
    let options = AdeOptions {
        ceti: CetiKind::Uh60,
        bt: BtVariant::Columns,
        weighting: Weighting::None,
        vehicle: None,
        history,
    };
    let ade = options.check()?;
    let AdeMapped::Vehicle { map, vehicle, .. } = &ade.mapping else { unreachable!("uh60") };
    println!("singular values {:?}", map.pinv.singular_values);
    println!(
        "rank {}, condition {:.3e}, residual {:.3}",
        map.pinv.rank, map.condition_number, map.residual
    );
    let gusts = map.map_signals(&ade.ceti.record(0)?, vehicle.gust_units())?;
    for name in ["u", "v", "w", "p", "q", "r"] {
        let rms = turb::analysis::rms(gusts.channel(name)?)?;
        println!("{name}_t RMS {rms:.4} {}", gusts.unit(name)?);
    }
    Ok(())
}
