//! `turb wind --trajectory`: a constant trajectory equals `turb gust`, metres equal feet,
//! bad trajectories and options fail with one line and write nothing.

mod common;

use common::{assert_fails, parse_csv, turb, write_file as write};

/// `n` rows at `dt`, a constant flight state.
fn constant(n: usize, dt: f64, h: f64, v: f64, psi: f64) -> String {
    let mut s = String::from("time,height,airspeed,phi,theta,psi\n");
    for k in 0..n {
        s.push_str(&format!("{},{h},{v},0,0,{psi}\n", k as f64 * dt));
    }
    s
}

#[test]
fn a_constant_trajectory_gives_turb_gust() {
    let tmp = tempfile::tempdir().unwrap();
    // wind from the south blows north, heading north: body axes are turbulence axes
    let path = write(tmp.path(), "t.csv", &constant(400, 0.01, 20.0, 15.0, 0.0));
    for method in ["zoh", "exact"] {
        let (code, out, err) = turb(&[
            "wind",
            "--trajectory",
            &path,
            "--model",
            "von-karman",
            "--method",
            method,
            "--w20",
            "15",
            "--span",
            "26",
            "--mean-wind",
            "0",
            "--wind-direction",
            "180",
            "--seed",
            "4",
            // turb gust's stream (turb wind draws its own by default)
            "--common-noise",
            "gust",
        ]);
        assert_eq!(code, 0, "{err}");
        let (names, wind) = parse_csv(&out);
        let (code, out, err) = turb(&[
            "gust",
            "--model",
            "von-karman",
            "--method",
            method,
            "--altitude",
            "20",
            "--w20",
            "15",
            "--airspeed",
            "15",
            "--span",
            "26",
            "--dt",
            "0.01",
            "--duration",
            "3.99",
            "--seed",
            "4",
        ]);
        assert_eq!(code, 0, "{err}");
        let (_, gust) = parse_csv(&out);
        assert_eq!(wind[0].len(), gust[0].len());
        for c in 1..7 {
            for k in 0..gust[0].len() {
                // the rotation by psi_w = 2 pi is the identity to round-off
                assert!(
                    (wind[c][k] - gust[c][k]).abs() <= 1e-12 * (1.0 + gust[c][k].abs()),
                    "{} row {k}",
                    names[c]
                );
            }
        }
        assert!(wind[13].iter().all(|&l| (l - 143.58880314227486).abs() < 1e-9), "L_u at 20 ft");
    }
}

#[test]
fn metres_equal_feet_converted() {
    let tmp = tempfile::tempdir().unwrap();
    let mut ft = String::from("time,height,airspeed,phi,theta,psi\n");
    let mut m = ft.clone();
    for k in 0..300 {
        let (h, v) = (10.0 + 5.0 * k as f64, 5.0 + 0.1 * k as f64);
        ft.push_str(&format!("{},{h},{v},5,3,{}\n", k as f64 * 0.05, k as f64 * 0.2));
        m.push_str(&format!(
            "{},{},{},5,3,{}\n",
            k as f64 * 0.05,
            h * 0.3048,
            v * 0.3048,
            k as f64 * 0.2
        ));
    }
    let (pf, pm) = (write(tmp.path(), "ft.csv", &ft), write(tmp.path(), "m.csv", &m));
    let common =
        ["--model", "dryden", "--angles", "deg", "--shear", "log", "--wind-direction", "300"];
    let (code, out_ft, err) = turb(
        &[
            &[
                "wind",
                "--trajectory",
                &pf,
                "--w20",
                "20",
                "--span",
                "30",
                "--discrete-gust",
                "w:3:80:2",
            ][..],
            &common[..],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{err}");
    let (code, out_m, err) = turb(
        &[
            &[
                "wind",
                "--trajectory",
                &pm,
                "--units",
                "m",
                "--w20",
                "6.096",
                "--span",
                "9.144",
                "--discrete-gust",
                "w:0.9144:24.384:2",
            ][..],
            &common[..],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{err}");
    let ((names, a), (_, b)) = (parse_csv(&out_ft), parse_csv(&out_m));
    for c in 1..names.len() {
        let factor = if (4..7).contains(&c) { 1.0 } else { 0.3048 };
        for k in 0..a[0].len() {
            let (x, y) = (a[c][k] * factor, b[c][k]);
            assert!((x - y).abs() <= 1e-9 * (1.0 + x.abs()), "{} row {k}: {x} vs {y}", names[c]);
        }
    }
}

#[test]
fn bad_trajectories_and_options_fail_with_one_line_and_write_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let good = constant(10, 0.1, 50.0, 20.0, 0.0);
    let out = tmp.path().join("w.csv").to_string_lossy().to_string();
    let cases = [
        ("no_psi.csv", good.replace(",psi", ",yaw"), "no 'psi' column"),
        (
            "uneven.csv",
            good.replace("\n0.30000000000000004,", "\n0.35,"),
            "on the uniform step of the first two rows",
        ),
        (
            "short.csv",
            "time,height,airspeed,phi,theta,psi\n0,20,10,0,0,0\n".to_string(),
            "at least 2 rows",
        ),
        ("ground.csv", good.replace("\n0.5,50,", "\n0.5,-5,"), "height_ft"),
        ("nan.csv", good.replace("\n0.2,50,20,", "\n0.2,50,nan,"), "airspeed"),
    ];
    // `turb wind` on trajectory `path` with valid options, then `extra`
    let args = |path: &str, extra: &[&str]| -> Vec<String> {
        let base = ["wind", "--trajectory", path, "--model", "dryden", "--w20", "15"];
        let rest = ["--span", "26", "-o", &out];
        base.iter().chain(&rest).chain(extra).map(|s| s.to_string()).collect()
    };
    for (name, text, needle) in cases {
        assert_ne!(text, good, "{name}: the replacement did not apply");
        let path = write(tmp.path(), name, &text);
        let a = args(&path, &[]);
        assert_fails(&a.iter().map(String::as_str).collect::<Vec<_>>(), needle);
        assert!(!std::path::Path::new(&out).exists(), "{name}: nothing is written");
    }
    let path = write(tmp.path(), "good.csv", &good);
    for (extra, needle) in [
        (vec!["--discrete-gust", "x:3:80:5"], "gust axis 'x' is not one of u, v, w"),
        (vec!["--discrete-gust", "w:3:80"], "four fields"),
        (vec!["--discrete-gust", "w:3:-80:5"], "gusts[0].length_ft"),
        (vec!["--airspeed-floor", "0"], "--airspeed-floor must be finite and > 0, got 0"),
        (vec!["--method", "fft"], "--method must be a state-space method"),
        // the method given, not a NaN (the issue-27 reproducer)
        (vec!["--method", "sinusoids"], "got sinusoids"),
        (vec!["--shear", "power", "--shear-exponent", "-1"], "--shear-exponent must be finite"),
        (vec!["--shear-exponent", "nan"], "--shear-exponent must be finite and > 0, got NaN"),
    ] {
        let a = args(&path, &extra);
        assert_fails(&a.iter().map(String::as_str).collect::<Vec<_>>(), needle);
        assert!(!std::path::Path::new(&out).exists());
    }
}
