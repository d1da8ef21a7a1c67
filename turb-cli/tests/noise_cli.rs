//! The noise streams of the commands (`docs/noise-streams.md`): `turb gust`, `turb ceti` and
//! `turb wind` given one seed are incoherent (they drew 0.998 coherent noise before);
//! `--common-noise` draws another command's or a scenario source's stream; `turb ade --ceti
//! iris-plus` equals a scenario's `iris-ade` source; the memory estimate counts a vehicle at
//! the fidelity it runs at.

mod common;

use common::{band_coherence, parse_csv, turb, write_file};

const TABLE2: [&str; 8] = ["--altitude", "20", "--w20", "15", "--airspeed", "15", "--span", "26"];

fn columns(args: &[&str]) -> (Vec<String>, Vec<Vec<f64>>) {
    let (code, out, err) = turb(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    parse_csv(&out)
}

fn column<'a>(t: &'a (Vec<String>, Vec<Vec<f64>>), name: &str) -> &'a [f64] {
    &t.1[t.0.iter().position(|n| n == name).unwrap()]
}

#[test]
fn the_commands_draw_independent_noise_for_one_seed() {
    let dir = tempfile::tempdir().unwrap();
    let seed = ["--seed", "7", "--dt", "0.01", "--duration", "600"];
    let mut g = vec!["gust", "--model", "dryden"];
    g.extend(TABLE2);
    g.extend(seed);
    let gust = columns(&g);
    let mut c = vec!["ceti", "--sigma", "3", "--u0", "15"];
    c.extend(seed);
    let ceti = columns(&c);
    // A constant flight: the wind environment is the stationary generator of its stream.
    let mut traj = String::from("time,height,airspeed,phi,theta,psi\n");
    for k in 0..60_001 {
        traj.push_str(&format!("{},20,15,0,0,0\n", k as f64 * 0.01));
    }
    let path = write_file(dir.path(), "t.csv", &traj);
    let w = ["wind", "--trajectory", &path, "--model", "dryden", "--w20", "15", "--span", "26"];
    let mut w = w.to_vec();
    w.extend(["--mean-wind", "0", "--wind-direction", "180", "--seed", "7"]);
    let wind = columns(&w);
    let pairs = [
        (column(&gust, "u"), column(&ceti, "lat"), "gust u / ceti lat"),
        (column(&gust, "v"), column(&ceti, "lon"), "gust v / ceti lon"),
        (column(&gust, "w"), column(&ceti, "ped"), "gust w / ceti ped"),
        (column(&gust, "u"), column(&wind, "u"), "gust u / wind u"),
        (column(&gust, "w"), column(&wind, "w"), "gust w / wind w"),
        (column(&ceti, "lat"), column(&wind, "u"), "ceti lat / wind u"),
    ];
    for (x, y, what) in pairs {
        let (mean, bound) = band_coherence(x, y);
        assert!(mean < bound, "{what}: {mean:.4} >= {bound:.4}");
    }
    // --common-noise: turb wind drawing turb gust's stream is turb gust's record (a constant
    // flight state, heading north in a wind from the south: body axes are turbulence axes,
    // the rotation by psi_w = 2 pi the identity to round-off).
    w.extend(["--common-noise", "gust"]);
    let paired = columns(&w);
    for k in ["u", "v", "w", "p", "q", "r"] {
        for (a, b) in column(&paired, k).iter().zip(column(&gust, k)) {
            assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{k}: {a} against {b}");
        }
    }
}

#[test]
fn the_iris_ade_of_the_command_line_is_the_scenarios() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = "[scenario]\nname = \"i\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 30.0\nseed = 3\n\n\
        [sources.iris_ceti]\nkind = \"ceti\"\nmodel = \"iris-plus\"\n\n\
        [sources.iris]\nkind = \"iris-ade\"\nceti = \"iris_ceti\"\nvehicle = \"iris\"\n\n\
        [vehicles.iris]\npreset = \"iris-plus-longitudinal\"\nstabilize = \"none\"\n\n\
        [analysis.welch]\nnperseg = 256\n";
    let file = write_file(dir.path(), "i.toml", scenario);
    let out = dir.path().join("out");
    let (code, _, err) = turb(&["run", &file, "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let from_scenario = std::fs::read_to_string(out.join("iris.csv")).unwrap();
    let args = ["ade", "--ceti", "iris-plus", "--seed", "3", "--dt", "0.01", "--duration", "30"];
    let mut args = args.to_vec();
    args.extend(["--sigma", "3", "--u0", "15", "--common-noise", "sources.iris_ceti"]);
    let (code, from_cli, err) = turb(&args);
    assert_eq!(code, 0, "{err}");
    assert_eq!(from_cli, from_scenario, "one Iris ADE: the same record, byte for byte");
    // and the record starts in the lag's stationary mean, not at rest
    let (_, cols) = parse_csv(&from_cli);
    assert!(cols[1][0].abs() > 1e-6, "u_t(0) = {}", cols[1][0]);
}

#[test]
fn the_memory_estimate_counts_a_vehicle_at_its_fidelity() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = |fidelity: &str| {
        format!(
            "[scenario]\nname = \"m\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 600.0\nseed = 1\n\n\
             [sources.ceti]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\n\
             [vehicles.uh60]\npreset = \"uh60\"\nfidelity = \"{fidelity}\"\n\n\
             [simulations.sim]\nvehicle = \"uh60\"\nsource = \"ceti\"\n\n[analysis.welch]\nnperseg = 1024\n"
        )
    };
    let needs = |fidelity: &str| -> f64 {
        let file = write_file(dir.path(), &format!("{fidelity}.toml"), &scenario(fidelity));
        let (code, _, err) = turb(&["--max-memory", "1kB", "run", &file, "-o", "unused"]);
        assert_eq!(code, 2, "{err}");
        let mb: f64 =
            err.split("needs about ").nth(1).unwrap().split(" MB").next().unwrap().parse().unwrap();
        mb * 1e6
    };
    let (quasi, full) = (needs("quasi-static"), needs("full"));
    // 31 states against 9: 22 more state histories of 60001 samples, 8 bytes each
    assert!(full - quasi > 0.9 * 22.0 * 8.0 * 60_001.0, "{quasi} {full}");
    let cap = format!("{}", ((quasi + full) / 2.0) as u64);
    let file = write_file(dir.path(), "full.toml", &scenario("full"));
    let out = dir.path().join("out");
    let (code, _, err) = turb(&["--max-memory", &cap, "run", &file, "-o", out.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("needs about") && err.contains("set by --max-memory"), "{err}");
    assert!(!out.exists(), "refused before any work");
    let file = write_file(dir.path(), "quasi.toml", &scenario("quasi-static"));
    let (code, _, err) = turb(&["--max-memory", &cap, "run", &file, "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
}
