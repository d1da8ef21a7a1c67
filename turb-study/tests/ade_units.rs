//! The `fit_units` key of an ADE source: the row-norm fit gives the same gusts, and so the
//! same response, whether the vehicle's velocities are in ft/s or m/s; the unweighted fit
//! (the thesis's) does not.

use std::path::Path;
use turb_study::Plan;

fn source(name: &str, weighting: &str, units: &str) -> String {
    format!(
        "[sources.{name}]\nkind = \"ade\"\nceti = \"ceti\"\nvehicle = \"uh60\"\nbt = \"columns\"\n\
         weighting = \"{weighting}\"\nfit_units = \"{units}\"\n\n\
         [simulations.sim_{name}]\nvehicle = \"uh60\"\nsource = \"{name}\"\nbt = \"columns\"\n\n"
    )
}

#[test]
fn the_row_norm_fit_does_not_depend_on_the_units_and_the_unweighted_one_does() {
    let mut text = String::from(
        "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 30.0\nseed = 3\n\n\
         [sources.ceti]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\n\
         [vehicles.uh60]\npreset = \"uh60\"\n\n[analysis.welch]\nnperseg = 256\n\n",
    );
    for (name, w, u) in [
        ("plain_ft", "none", "ft"),
        ("plain_m", "none", "m"),
        ("weighted_ft", "row-norm", "ft"),
        ("weighted_m", "row-norm", "m"),
    ] {
        text += &source(name, w, u);
    }
    let s = turb_study::parse(&text, "s.toml").unwrap();
    let results = Plan::resolve(s, Path::new(".")).unwrap().execute(&mut |_| {}).unwrap();
    let max_diff = |a: &str, b: &str| {
        let (x, y) = (&results.series[a], &results.series[b]);
        let mut worst = 0.0f64;
        for axis in ["u", "v", "w", "p", "q", "r"] {
            let (p, q) = (x.channel(axis).unwrap(), y.channel(axis).unwrap());
            let scale = p.iter().fold(1e-300f64, |m, v| m.max(v.abs()));
            let d = p.iter().zip(q).fold(0.0f64, |m, (s, t)| m.max((s - t).abs()));
            worst = worst.max(d / scale);
        }
        worst
    };
    // the gusts and the responses: exact up to the round-off of the least-squares solve
    for pair in [("weighted_ft", "weighted_m"), ("sim_weighted_ft", "sim_weighted_m")] {
        let d = max_diff(pair.0, pair.1);
        assert!(d < 1e-9, "{pair:?}: differ by {d:e} of their largest value");
    }
    for pair in [("plain_ft", "plain_m"), ("sim_plain_ft", "sim_plain_m")] {
        let d = max_diff(pair.0, pair.1);
        assert!(d > 1e-3, "{pair:?}: the unweighted fit should move with the units ({d:e})");
    }
    // the residual too (it is relative, so the weighted one is the same number)
    let residual = |k: &str| match &results.summary.sources[k] {
        turb_study::summary::SourceRecord::Ade(a) => a.diagnostics.residual,
        _ => panic!(),
    };
    assert!((residual("weighted_ft") - residual("weighted_m")).abs() < 1e-12);
    assert!((residual("plain_ft") - residual("plain_m")).abs() > 1e-3);
}

/// The new keys of this change refuse bad values naming the key: the Hybrid scale (NaN,
/// zero, negative, both keys, a target that is not a theoretical source), a CETI noise or
/// ADE fit unit that does not exist.
#[test]
fn bad_hybrid_noise_and_fit_unit_keys_are_refused_naming_the_key() {
    let base = "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 10.0\nseed = 1\n\n\
        [sources.ceti]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\n\
        [sources.h]\nkind = \"hybrid\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n";
    let ade = "\n[vehicles.uh60]\npreset = \"uh60\"\n\n[sources.a]\nkind = \"ade\"\nceti = \"ceti\"\n\
        vehicle = \"uh60\"\nbt = \"columns\"\n";
    for (extra, needle) in [
        ("lateral_scale = nan\n", "sources.h.lateral_scale"),
        ("lateral_scale = 0.0\n", "sources.h.lateral_scale"),
        ("lateral_scale = -0.2\n", "sources.h.lateral_scale"),
        ("lateral_scale = 0.2\ncalibrate_to = \"ceti\"\n", "at most one of lateral_scale"),
        ("calibrate_to = \"ceti\"\n", "'ceti' is not a theoretical source"),
        ("calibrate_to = \"nothing\"\n", "'nothing' is not a theoretical source"),
    ] {
        let text = format!("{base}{extra}");
        let e = turb_study::parse(&text, "s.toml").unwrap_err().to_string();
        assert!(e.contains(needle), "{extra}: {e}");
    }
    let noise = base.replace(
        "u0_ft_s = 15.0\n\n[sources.h]",
        "u0_ft_s = 15.0\nnoise = \"pink\"\n\n[sources.h]",
    );
    let e = turb_study::parse(&noise, "s.toml").unwrap_err().to_string();
    assert!(e.contains("sources.ceti") && e.contains("pink"), "{e}");
    let units = format!("{base}{ade}fit_units = \"furlong\"\n");
    let e = turb_study::parse(&units, "s.toml").unwrap_err().to_string();
    assert!(e.contains("sources.a") && e.contains("furlong"), "{e}");
}
