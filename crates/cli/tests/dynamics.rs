//! `atb-audit rod`, `sweep`, `reconstruct`: JSON contracts and the issue-5
//! acceptance values on the corpus.

mod support;
use support::*;

use std::process::Command;

fn json(args: &[&str]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_atb-audit"))
        .args(args)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn rod_closing_speed_matches_the_appendix() {
    let v = json(&[
        "rod",
        "--k",
        "100lb/in",
        "--dv",
        "8mph",
        "--masses",
        "67.3lb,6.2lb,78.7lb",
        "--closing-speed",
        "--format",
        "json",
    ]);
    let m: f64 = (67.3 + 6.2 + 78.7) / 386.088;
    let dv = 8.0 * 17.6;
    let want = dv * (3.0f64 * 100.0 * m).sqrt();
    let got = v["peak_total_contact_force"].as_f64().unwrap();
    assert!((got - want).abs() < 1e-6 * want, "{got} vs {want}");
    assert!((v["c_max"].as_f64().unwrap() - dv * (m / 300.0).sqrt()).abs() < 1e-6);
    assert!(v["time_of_peak"].as_f64().unwrap() > 0.0);
    let j = &v["peak_joint_forces"][1];
    assert_eq!(j["joint"], 2);
    assert!(
        (j["value"].as_f64().unwrap() - v["appendix_bound_f23"].as_f64().unwrap()).abs()
            < 1e-6 * want
    );
}

#[test]
fn rod_units_are_parsed() {
    let a = json(&[
        "rod",
        "--k",
        "17.5127N/mm",
        "--dv",
        "12.8748kph",
        "--format",
        "json",
    ]);
    assert!((a["k_lb_in"].as_f64().unwrap() - 100.0).abs() < 1e-3);
    assert!((a["dv_mph"].as_f64().unwrap() - 8.0).abs() < 1e-3);
    let out = Command::new(env!("CARGO_BIN_EXE_atb-audit"))
        .args(["rod", "--k", "100 furlongs", "--dv", "8mph"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn sweep_contract_and_sled_backrest() {
    let Some(c) = corpus() else { return };
    let v = json(&[
        "sweep",
        c.join("sled/sledout.aou").to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(v["table"].as_array().unwrap().len(), 40);
    for k in ["k", "dv", "peak_shear"] {
        assert!(v["table"][0].get(k).is_some(), "table[].{k}");
    }
    for k in ["level", "lines"] {
        assert!(v["contours"][0].get(k).is_some(), "contours[].{k}");
    }
    for k in ["k", "dv", "factor"] {
        assert!(
            v["amplification"][0].get(k).is_some(),
            "amplification[].{k}"
        );
    }
    let case = &v["case"];
    assert_eq!(case["backrest_contacts"].as_array().unwrap().len(), 3);
    assert!(case["backrest_contacts"][2]
        .as_str()
        .unwrap()
        .contains("segment 3 UT"));
    assert!((case["weights_lb"][0].as_f64().unwrap() - 91.775).abs() < 1e-9);
    assert!((case["modeled_k_lb_in"].as_f64().unwrap() - 1760.0).abs() < 1.0);
    assert!((case["measured_k_lb_in"].as_f64().unwrap() - 150.0).abs() < 1e-9);
    // F1 alone in the first 2 in: 2400 lb at 2 in → 1200 lb/in secant at most.
    assert!(
        (case["f1_only_k_lb_in"].as_f64().unwrap() - 1200.0).abs() < 1.0,
        "{case}"
    );
    let amp_f1 = case["predicted_amplification_vs_f1_only"].as_f64().unwrap();
    assert!(
        (amp_f1 - (1760.0f64 / 1200.0).sqrt()).abs() < 0.01,
        "{amp_f1}"
    );
    let amp = case["predicted_amplification"].as_f64().unwrap();
    assert!(
        (amp - (1760.0f64 / 150.0).sqrt()).abs() < 0.01,
        "closing-speed rod: amplification = √(k ratio), got {amp}"
    );
}

#[test]
fn reconstruct_2657_feet_on_the_floor() {
    let Some(c) = corpus() else { return };
    let v = json(&[
        "reconstruct",
        c.join("2657/2657_4.aou").to_str().unwrap(),
        "--format",
        "json",
    ]);
    let cs = v["contacts"].as_array().unwrap();
    assert_eq!(cs.len(), 2);
    for (cc, (plane, seg, peak)) in cs.iter().zip([(2, 8, 101.15), (3, 11, 89.3)]) {
        assert_eq!(cc["plane"], plane);
        assert_eq!(cc["segment"], seg);
        assert_eq!(cc["peak_printed"], peak);
        for k in ["rms_error", "max_error", "rms_fraction", "rating"] {
            assert!(cc.get(k).is_some(), "{k}");
        }
        // Treating the 0.001 in deflection rounding explicitly, the printed
        // force follows from the inputs to within 2 % of its peak.
        assert!(
            cc["rms_fraction_beyond_rounding"].as_f64().unwrap() <= 0.02,
            "{cc}"
        );
        // At the printed deflection itself (rounding ignored): within 10 %.
        assert!(cc["rms_fraction"].as_f64().unwrap() <= 0.10, "{cc}");
        assert!(cc["rating"]["overall"].as_f64().unwrap() > 0.8, "{cc}");
    }
    // The loading branch of RF reproduces the print to print precision (±1 lb).
    assert!(
        cs[0]["max_error_loading"].as_f64().unwrap() <= 1.0,
        "{}",
        cs[0]
    );
}
