//! The helicopter builder against a published hover model.
//!
//! Published derivatives: the Westland Lynx "about hover" linear model of Skogestad and
//! Postlethwaite, *Multivariable Feedback Control*, 2nd ed., Wiley 2005, chapter 13
//! (helicopter case study; a DERA model, distributed with the book's MATLAB files and as
//! `WestlandLynx.m` of the Octave control package), states theta phi p q r v_x v_y v_z in
//! rad, rad/s and ft/s. Lynx parameters: Padfield, *Helicopter Flight Dynamics*, 2nd ed.,
//! Blackwell 2007, Table 4B.1 (rotor, mass and inertia data; the values below are the
//! standard ones quoted from that table, converted to ft and slug; they could not be checked
//! against the book here).
//!
//! What is compared and why the tolerances: heave damping Z_w comes from momentum and blade-
//! element theory alone and must agree closely (10 %); the rotor damping in roll and pitch
//! (L_p, M_q) depends on the hub stiffness and the quasi-static flap lag, which a model with
//! flap dynamics (the published one) lowers a little (25 %); the speed derivatives X_u, Y_v,
//! M_u, L_v come from quasi-static disc tilt per unit velocity and ignore the fuselage (factor
//! 2 band, signs exact). Differences are recorded in the test output and the issue note.

use turb_vehicles::hover::{Airframe, Gearing, Helicopter};
use turb_vehicles::rotor::{Inflow, RHO_SEA_LEVEL_SLUG_FT3, RotorParams, RotorTerms, Spin};

const FT_PER_M: f64 = 3.280_839_895;
const SLUG_FT2_PER_KG_M2: f64 = 0.737_562_149;
const LB_PER_KG: f64 = 2.204_622_622; // weight, lb, of 1 kg under standard gravity

fn lynx(inflow: Inflow, terms: RotorTerms) -> Helicopter {
    let m = |x: f64| x * FT_PER_M;
    let i = |x: f64| x * SLUG_FT2_PER_KG_M2;
    let shaft: f64 = 0.0698; // forward shaft tilt, rad
    let main = RotorParams {
        radius_ft: m(6.4),
        omega_rad_s: 35.63,
        blades: 4,
        chord_ft: m(0.391),
        solidity: 4.0 * 0.391 / (std::f64::consts::PI * 6.4),
        lift_slope_per_rad: 6.0,
        twist_rad: -0.14,
        lock_number: 7.12,
        flap_frequency_ratio: 1.193f64.sqrt(),
        cd0: 0.009,
        hub_ft: [0.0, 0.0, -m(1.274)],
        axis: [shaft.sin(), 0.0, -shaft.cos()],
        spin: Spin::Cw,
        pitch_flap_coupling: 0.0,
        inflow,
        terms,
    };
    let tail = RotorParams {
        radius_ft: m(1.106),
        omega_rad_s: 193.0,
        blades: 4,
        chord_ft: 0.208 * std::f64::consts::PI * m(1.106) / 4.0,
        solidity: 0.208,
        lift_slope_per_rad: 6.0,
        twist_rad: 0.0,
        lock_number: 4.0,
        flap_frequency_ratio: 1.0,
        cd0: 0.009,
        hub_ft: [-m(7.66), 0.0, -m(1.146)],
        axis: [0.0, -1.0, 0.0],
        spin: Spin::Cw,
        pitch_flap_coupling: 0.0,
        inflow: Inflow::Uniform,
        terms,
    };
    Helicopter {
        name: "lynx".into(),
        airframe: Airframe {
            weight_lb: 4313.7 * LB_PER_KG,
            ixx: i(2767.1),
            iyy: i(13904.5),
            izz: i(12208.8),
            ixz: i(2034.8),
        },
        main,
        tail,
        gearing: Gearing { lat: 0.02, lon: 0.02, ped: 0.05, col: 0.02 },
        rho_slug_ft3: RHO_SEA_LEVEL_SLUG_FT3,
        provenance: "test: Lynx of Padfield (2007) Table 4B.1".into(),
        actuation: Default::default(),
    }
}

#[test]
fn lynx_hover_derivatives_against_skogestad_postlethwaite() {
    compare(&lynx(Inflow::Uniform, RotorTerms::classic()), "classic terms");
}

#[test]
fn lynx_with_the_exact_quasi_static_terms() {
    // flap-stiffness coupling and the coning-speed term, uniform inflow: the same
    // tolerances, set before the run (L_p -7 %, M_q -5 % at the time of writing)
    compare(&lynx(Inflow::Uniform, RotorTerms::default()), "exact terms, uniform inflow");
}

#[test]
fn lynx_pitt_peters_lift_deficiency_raises_rate_damping_within_its_bound() {
    // With quasi-steady Pitt-Peters harmonics (V_m = 2 lambda_h) every cyclic term sees
    // gamma* = gamma / (1 + sigma a / (8 V_m)); the flap-lag part of L_p and M_q scales with
    // 1/gamma*, the differential-thrust part does not, so the damping ratio to the
    // uniform-inflow model lies in (1, gamma/gamma*]. Against the published Lynx this
    // overshoots L_p and M_q (+37 %, +38 %: outside the 25 % band, recorded in the note);
    // the speed and heave derivatives keep their tolerances.
    let pp = lynx(Inflow::PittPeters, RotorTerms::default());
    let uni = lynx(Inflow::Uniform, RotorTerms::default()).linearize().unwrap();
    let v = pp.linearize().unwrap();
    let m = &pp.main;
    let lambda_h = v.trim()["inflow_ratio"];
    let bound = 1.0 + m.solidity * m.lift_slope_per_rad / (8.0 * 2.0 * lambda_h);
    for (name, i) in [("L_p", 3), ("M_q", 4)] {
        let ratio = v.a()[(i, i)] / uni.a()[(i, i)];
        assert!(ratio > 1.0 && ratio <= bound, "{name}: ratio {ratio} outside (1, {bound}]");
    }
    let (u, vv, w, q) = (0, 1, 2, 4);
    for (name, ours, published, tol) in [
        ("Z_w", v.a()[(w, w)], -0.290_513_5, 0.10),
        ("X_u", v.a()[(u, u)], -0.021_215_8, 1.0),
        ("Y_v", v.a()[(vv, vv)], -0.037_879_7, 1.0),
        ("M_u", v.a()[(q, u)], 0.016_651_9, 1.0),
        ("L_v", v.a()[(3, vv)], -0.094_918_7, 1.0),
    ] {
        let rel = ours / published - 1.0;
        assert!(rel.abs() <= tol, "{name}: {ours} vs {published}");
    }
}

fn compare(h: &Helicopter, label: &str) {
    let v = h.linearize().unwrap();
    let a = v.a();
    let (u, vv, w, p, q, r) = (0, 1, 2, 3, 4, 5);
    // (name, ours, published, relative tolerance)
    let cases = [
        ("Z_w", a[(w, w)], -0.290_513_5, 0.10),
        ("L_p", a[(p, p)], -11.570_50, 0.25),
        ("M_q", a[(q, q)], -1.998_182, 0.25),
        ("X_u", a[(u, u)], -0.021_215_8, 1.0),
        ("Y_v", a[(vv, vv)], -0.037_879_7, 1.0),
        ("M_u", a[(q, u)], 0.016_651_9, 1.0),
        ("L_v", a[(p, vv)], -0.094_918_7, 1.0),
    ];
    let mut report = format!("Lynx, {label}\n");
    for (name, ours, published, tol) in cases {
        let rel = ours / published - 1.0;
        report.push_str(&format!(
            "{name}: ours {ours:.5}, published {published:.5}, {:+.0} %\n",
            100.0 * rel
        ));
        assert_eq!(ours.signum(), published.signum(), "{name}: sign\n{report}");
        assert!(rel.abs() <= tol, "{name}: {ours} vs {published} (tolerance {tol})\n{report}");
    }
    // Yaw damping: tail-rotor thrust per unit side velocity at the tail arm; the published
    // model adds the fin and fuselage, so only the sign and the order of magnitude are held.
    let nr = a[(r, r)];
    report.push_str(&format!("N_r: ours {nr:.4}, published -0.7350\n"));
    assert!(nr < 0.0 && nr > -0.735 * 3.0 && nr < -0.735 / 3.0, "{report}");
    eprintln!("{report}");
}

/// The default UH-60 preset against NASA TM 85890's hover roll damping, L_p = -3.35 1/s
/// (Hilbert 1984, as the project's earlier comparison quoted it), at 35 %: with uniform
/// main-rotor inflow at every level's body reduction. The Pitt-Peters variant's quasi-steady
/// lift deficiency (gamma* = gamma / (1 + sigma a / (8 V_m))) raises it beyond the band, as
/// it does for the Lynx above.
#[test]
fn uh60_roll_damping_against_tm_85890() {
    use turb_vehicles::Fidelity;
    use turb_vehicles::presets::{uh60_params, uh60_pitt_peters_params};
    const LP_TM85890: f64 = -3.35;
    let lp = |v: &turb_vehicles::LinearVehicle| {
        let b = v.reduce_to_body().unwrap();
        b.derivative("p", "p").unwrap()
    };
    for &level in Fidelity::VARIANTS {
        let v = uh60_params().linearize_at(level).unwrap();
        let rel = lp(&v) / LP_TM85890 - 1.0;
        assert!(rel.abs() <= 0.35, "{level}: L_p {} ({:+.0} %)", lp(&v), 100.0 * rel);
        // the heave damping of the momentum-theory check stays
        assert!((v.reduce_to_body().unwrap().derivative("w", "w").unwrap() + 0.29).abs() < 0.01);
    }
    let pp = lp(&uh60_pitt_peters_params().linearize().unwrap());
    assert!(pp / LP_TM85890 - 1.0 > 0.35, "Pitt-Peters L_p {pp}");
    eprintln!(
        "UH-60 L_p: uniform {:.3}, Pitt-Peters {pp:.3}, TM 85890 {LP_TM85890}",
        lp(&uh60_params().linearize().unwrap())
    );
}
