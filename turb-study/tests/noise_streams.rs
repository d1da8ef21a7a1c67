//! Independent noise for every source (`docs/noise-streams.md`), measured: within one
//! scenario two theoretical sources of one model and seed, a CETI and a Hybrid source are
//! incoherent, channel by channel, below the bound for independent records; `common_noise`
//! makes a source's noise bit-identical to the one it names, and the paired comparison's
//! standard error smaller than the unpaired one.

use std::path::Path;
use turb_analysis::{Spectrum, WelchParams};
use turb_study::{Plan, Results, Signals};

const BASE: &str = "[scenario]\nname = \"n\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 600.0\nseed = 7\n\n\
    [sources.a]\nkind = \"theoretical\"\nmodel = \"von-karman\"\nmethod = \"zoh\"\naltitude_ft = 20.0\nw20_ft_s = 15.0\nairspeed_ft_s = 15.0\nspan_ft = 26.0\n\n\
    [sources.b]\nkind = \"theoretical\"\nmodel = \"von-karman\"\nmethod = \"zoh\"\naltitude_ft = 20.0\nw20_ft_s = 15.0\nairspeed_ft_s = 15.0\nspan_ft = 26.0\nEXTRA_B\n\n\
    [sources.ceti]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\nEXTRA_C\n\n\
    [sources.hybrid]\nkind = \"hybrid\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\n\
    [analysis.welch]\nnperseg = 1024\n";

fn run(extra_b: &str, extra_c: &str) -> Results {
    let text = BASE.replace("EXTRA_B", extra_b).replace("EXTRA_C", extra_c);
    let s = turb_study::parse(&text, "n.toml").unwrap();
    Plan::resolve(s, Path::new(".")).unwrap().execute(&mut |_| {}).unwrap()
}

/// Welch with the scenario's segments (nperseg 1024, half overlap, Hann) at 100 Hz.
fn coherence(x: &Signals, cx: &str, y: &Signals, cy: &str) -> Spectrum {
    let (a, b) = (x.channel(cx).unwrap(), y.channel(cy).unwrap());
    WelchParams::new(100.0).nperseg(1024).check(a.len()).unwrap().coherence(a, b).unwrap()
}

/// The mean coherence over 0.1-20 Hz and the number of bins averaged.
fn band_mean(c: &Spectrum) -> (f64, usize) {
    let v: Vec<f64> = c
        .frequency_hz
        .iter()
        .zip(&c.values)
        .filter(|(f, _)| (0.1..=20.0).contains(*f))
        .map(|(_, v)| *v)
        .collect();
    (v.iter().sum::<f64>() / v.len() as f64, v.len())
}

/// The bound for two independent records: the Welch magnitude-squared coherence of
/// independent Gaussian records is Beta(1, K_eff - 1) in each bin, mean `1 / K_eff` and
/// standard deviation about `1 / K_eff`, with `K_eff` the effective number of averaged
/// segments (Hann windows at half overlap: `K / (1 + 2 rho^2)`, rho = 0.167 the overlap
/// correlation, Welch 1967). Over `M` bins, of which about half are independent (adjacent
/// Hann bins correlate), the band mean's standard deviation is `(1 / K_eff) / sqrt(M / 2)`;
/// the bound is the mean plus five of them.
fn bound(c: &Spectrum, bins: usize) -> f64 {
    let k_eff = c.n_segments as f64 / (1.0 + 2.0 * 0.167f64.powi(2));
    (1.0 / k_eff) * (1.0 + 5.0 / (bins as f64 / 2.0).sqrt())
}

#[test]
fn sources_of_one_scenario_and_seed_are_incoherent_channel_by_channel() {
    let r = run("", "");
    let s = &r.series;
    // The channels that shared one noise stream before (channel c of each source).
    let pairs = [
        ("a", "u", "b", "u"),
        ("a", "v", "b", "v"),
        ("a", "w", "b", "w"),
        ("a", "u", "ceti", "lat"),
        ("a", "v", "ceti", "lon"),
        ("a", "w", "ceti", "ped"),
        ("ceti", "lat", "hybrid", "u"),
        ("ceti", "lon", "hybrid", "v"),
        ("ceti", "ped", "hybrid", "w"),
        ("a", "u", "hybrid", "u"),
        ("a", "w", "hybrid", "w"),
    ];
    for (x, cx, y, cy) in pairs {
        let c = coherence(&s[x], cx, &s[y], cy);
        let (mean, bins) = band_mean(&c);
        let limit = bound(&c, bins);
        assert!(c.n_segments == 116 && bins > 150, "{} segments, {bins} bins", c.n_segments);
        assert!(mean < limit, "{x}.{cx} vs {y}.{cy}: mean coherence {mean:.4} >= {limit:.4}");
        // and not degenerate: the estimate of independent records sits near 1 / K_eff
        assert!(mean > 0.3 / c.n_segments as f64, "{x}.{cx} vs {y}.{cy}: {mean}");
    }
}

#[test]
fn common_noise_is_the_named_sources_noise_bit_for_bit() {
    let r = run("common_noise = \"a\"", "common_noise = \"a\"");
    assert_eq!(r.series["a"], r.series["b"], "same model, method and noise: the same record");
    // The CETI drawing a's streams is coherent with it where the filters overlap.
    let c = coherence(&r.series["a"], "u", &r.series["ceti"], "lat");
    let (mean, bins) = band_mean(&c);
    assert!(mean > 10.0 * bound(&c, bins), "paired: {mean}");
    let own = run("", "");
    assert_ne!(own.series["a"], own.series["b"]);
    assert_eq!(own.series["a"], r.series["a"], "a's own record is unchanged by who pairs with it");
}

#[test]
fn a_paired_difference_has_the_smaller_standard_error() {
    let dryden = |extra: &str| {
        BASE.replace("EXTRA_B", "").replace("EXTRA_C", "").replace(
            "[analysis.welch]",
            &format!(
                "[sources.d]\nkind = \"theoretical\"\nmodel = \"dryden\"\nmethod = \"zoh\"\naltitude_ft = 20.0\nw20_ft_s = 15.0\nairspeed_ft_s = 15.0\nspan_ft = 26.0\n{extra}\n\n\
                 [[analysis.compare]]\nreference = \"a\"\ntest = \"d\"\n\n[analysis.welch]"
            ),
        )
    };
    let se = |text: String| {
        let s = turb_study::parse(&text, "n.toml").unwrap();
        let r = Plan::resolve(s, Path::new(".")).unwrap().execute(&mut |_| {}).unwrap();
        let c = &r.summary.compare["d_vs_a"];
        ["u", "v", "w"].map(|k| c[k].standard_errors.unwrap().rel_diff)
    };
    let (unpaired, paired) = (se(dryden("")), se(dryden("common_noise = \"a\"")));
    for (k, (u, p)) in ["u", "v", "w"].iter().zip(unpaired.iter().zip(&paired)) {
        assert!(p < &(0.5 * u), "{k}: paired {p} against unpaired {u}");
    }
}

#[test]
fn a_source_seed_and_common_noise_are_checked() {
    let text = |b: &str| BASE.replace("EXTRA_B", b).replace("EXTRA_C", "");
    let refused = |b: &str, needle: &str| {
        let e = turb_study::parse(&text(b), "n.toml").unwrap_err().to_string();
        assert!(e.contains("sources.b.common_noise") && e.contains(needle), "{b}: {e}");
    };
    refused("common_noise = \"zz\"", "no source named 'zz'");
    refused("common_noise = \"b\"", "own noise");
    refused("common_noise = \"a\"\nseed = 3", "not both");
    // A source's own seed gives it other numbers, and studies honour it (below).
    let r = run("seed = 99", "");
    let again = run("seed = 99", "");
    assert_eq!(r.series["b"], again.series["b"]);
    assert_ne!(r.series["b"], run("", "").series["b"]);
}
