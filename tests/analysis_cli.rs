//! The `ride-comfort analyze` command: exit codes, the table, the JSON schema, the PNG plots
//! (written, decodable, not blank) and refusals naming the bad parameter.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ride-comfort"))
        .args(args)
        .output()
        .expect("the ride-comfort binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn table() {
    let o = run(&[
        "analyze",
        "QuarterCar2DOF",
        "--set",
        "damping_coefficient=2500",
        "--road",
        "C",
        "--speed",
        "25",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let t = stdout(&o);
    for needle in [
        "QuarterCar2DOF",
        "road class C",
        "V = 25 m/s",
        "damping ratio",
        "a_rms (body.a)",
        "a_w (body.a, ISO 2631-1 Wk)",
        "tire.force r.m.s.",
        "1.421",
    ] {
        assert!(t.contains(needle), "table lacks '{needle}':\n{t}");
    }
    // The README shows this very table.
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    assert!(
        readme.contains(t.trim_end()),
        "README's analysis table is not the CLI's output:\n{t}"
    );
    let half = run(&["analyze", "HalfCarPitch2DOF"]);
    assert!(half.status.success());
    let t = stdout(&half);
    assert!(
        t.contains("Olley's criteria") && t.contains("olley.pitch_below_1_3_hz | no"),
        "{t}"
    );
    assert!(t.contains("a_rms (seat.a)") && t.contains("a_w (seat.a, ISO 2631-1 Wk)"));
    assert!(t.contains("body.pitch_acceleration r.m.s.") && t.contains("a_w (We)"));
    let roll = run(&["analyze", "Roll1DOF"]);
    assert!(stdout(&roll).contains("linearisation"), "{}", stdout(&roll));
}

fn json(args: &[&str]) -> serde_json::Value {
    let o = run(args);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("valid JSON")
}

/// The documented schema (README, "Ride analysis"): keys and types, for every model.
#[test]
fn json_schema() {
    for id in ride_comfort::analysis::model_ids() {
        let v = json(&["analyze", id, "--json", "--sweeps", "--response-at", "2.5"]);
        assert_eq!(v["schema"], "ride-comfort-analysis/1");
        assert_eq!(v["model"], id);
        for key in [
            "notes",
            "parameters",
            "calculated",
            "inputs",
            "coordinates",
            "modes",
            "poles",
            "rms",
            "road_holding_outputs",
        ] {
            assert!(v[key].is_array(), "{id}: {key}");
        }
        for key in ["coefficient", "exponent", "speed"] {
            assert!(v["road"][key].is_f64(), "{id}: road.{key}");
        }
        assert_eq!(v["road"]["band"].as_array().unwrap().len(), 2);
        let comfort = v["comfort_output"].as_str().unwrap();
        let rms = v["rms"].as_array().unwrap();
        let entry = rms
            .iter()
            .find(|r| r["name"] == comfort)
            .expect("comfort output in rms");
        assert!(entry["rms"].as_f64().unwrap() > 0.0);
        // ISO 2631-1 a_w beside a_rms: Wk for body and seat, Wd for the passenger (issue 10).
        let weighting = if comfort.starts_with("passenger") {
            "Wd"
        } else {
            "Wk"
        };
        assert_eq!(entry["weighting"], weighting, "{id}");
        let a_w = entry["weighted_rms"].as_f64().unwrap();
        assert!(a_w > 0.0 && a_w < entry["rms"].as_f64().unwrap(), "{id}");
        for r in rms {
            assert_eq!(
                r["weighting"].is_string(),
                r["weighted_rms"].is_f64(),
                "{id}"
            );
        }
        let slopes = v["road"]["track"].is_f64();
        assert_eq!(
            v["road"]["coherence"].as_str(),
            slopes.then_some("isotropic"),
            "{id}"
        );
        for m in v["modes"].as_array().unwrap() {
            assert!(m["frequency_hz"].as_f64().unwrap() > 0.0);
            assert_eq!(
                m["shape"].as_array().unwrap().len(),
                v["coordinates"].as_array().unwrap().len()
            );
        }
        for p in v["poles"].as_array().unwrap() {
            assert!(p["natural_frequency_hz"].is_f64());
            assert!(
                p["damping_ratio"].is_f64() != p["time_constant"].is_f64(),
                "{id}: pole {p}"
            );
        }
        assert!(v["integration"]["converged"].as_bool().unwrap());
        let speeds = v["speed_sweep"].as_array().unwrap();
        assert_eq!(speeds.len(), 20);
        assert!(speeds
            .iter()
            .all(|p| p["comfort_rms"].as_f64().unwrap() > 0.0
                && p["comfort_weighted_rms"].as_f64().unwrap() > 0.0));
        let damping = &v["damping_sweep"];
        assert!(
            !damping["parameters"].as_array().unwrap().is_empty(),
            "{id}"
        );
        assert_eq!(damping["points"].as_array().unwrap().len(), 41);
        let fr = &v["frequency_response"][0];
        assert_eq!(fr["frequency_hz"], 2.5);
        let inputs = v["inputs"].as_array().unwrap().len();
        for o in fr["outputs"].as_array().unwrap() {
            assert_eq!(o["per_input"].as_array().unwrap().len(), inputs);
            assert_eq!(o["to_profile"].as_array().unwrap().len(), 2);
        }
    }
}

/// `--unweighted` drops a_w, `--tracks independent` drops the coherence (roll: γ = 0, more
/// slope, a larger response; half cars: one track instead of the two tracks' centreline).
#[test]
fn weighting_and_coherence_switches() {
    let plain = json(&["analyze", "HalfCarPitch2DOF", "--json", "--unweighted"]);
    for r in plain["rms"].as_array().unwrap() {
        assert!(r["weighted_rms"].is_null() && r["weighting"].is_null());
    }
    let comfort = |v: &serde_json::Value| {
        let name = v["comfort_output"].as_str().unwrap().to_string();
        let entry = v["rms"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["name"] == name.as_str())
            .unwrap()
            .clone();
        entry["rms"].as_f64().unwrap()
    };
    let isotropic = json(&["analyze", "Roll3DOF", "--json"]);
    let independent = json(&["analyze", "Roll3DOF", "--json", "--tracks", "independent"]);
    assert_eq!(independent["road"]["coherence"], "independent");
    assert!(comfort(&independent) > comfort(&isotropic));
    // A half car on one track sees S, on the centreline of two S(1 + gamma)/2 <= S.
    let single = json(&[
        "analyze",
        "HalfCarPitch4DOF",
        "--json",
        "--tracks",
        "independent",
    ]);
    let centreline = json(&["analyze", "HalfCarPitch4DOF", "--json"]);
    assert_eq!(single["road"]["coherence"], "single track");
    assert_eq!(centreline["road"]["coherence"], "isotropic");
    assert!(comfort(&single) > comfort(&centreline));
}

/// Every PNG is written, decodes, has the size plotters drew and is not blank.
#[test]
fn plots() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("plots");
    for id in ["QuarterCar2DOF", "HalfCarPitch4DOF", "Roll3DOF"] {
        let o = run(&["analyze", id, "--plot", path.to_str().unwrap()]);
        assert!(o.status.success(), "{id}: {}", stderr(&o));
        assert!(stderr(&o).contains("sweeps: 61/61"), "progress on stderr");
        for name in ride_comfort::analysis::plot::FILES {
            let file = path.join(name);
            let image = image::open(&file)
                .unwrap_or_else(|e| panic!("{}: {e}", file.display()))
                .to_rgb8();
            assert_eq!(image.dimensions(), (1000, 700));
            let drawn = image.pixels().filter(|p| p.0 != [255, 255, 255]).count();
            // Axes, labels and curves: well above 1 % of the pixels are not background.
            assert!(drawn > 7000, "{id} {name}: {drawn} drawn pixels");
            std::fs::remove_file(&file).unwrap();
        }
        axes_as_drawn(id, &path.join(ride_comfort::analysis::plot::AXES_FILE));
    }
}

/// The sidecar's axes (written by the code that draws them): log-log frequency responses and
/// PSDs as in the chapter's Figs. 26.9, 26.15 and 26.10, each title with its unit; linear
/// r.m.s. against speed (Fig. 26.16b) and trade-off (Fig. 26.17).
fn axes_as_drawn(id: &str, sidecar: &std::path::Path) {
    let text = std::fs::read_to_string(sidecar).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let files: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    let mut expected = ride_comfort::analysis::plot::FILES.to_vec();
    expected.sort();
    assert_eq!(files, expected, "{id}");
    let panels = |file: &str| v[file].as_array().unwrap().clone();
    let axis = |p: &serde_json::Value, a: &str| {
        (
            p[a]["title"].as_str().unwrap().to_string(),
            p[a]["scale"].as_str().unwrap().to_string(),
        )
    };
    let response = panels("frequency_response.png");
    assert!(response.len() >= 3, "{id}: {} panels", response.len());
    for p in response.iter().chain(&panels("response_psd.png")) {
        assert_eq!(
            axis(p, "x"),
            ("frequency f [Hz]".into(), "log".into()),
            "{id}"
        );
        let (title, scale) = axis(p, "y");
        assert_eq!(scale, "log", "{id}: {title}");
        assert!(
            title.contains('[') && title.ends_with(']'),
            "{id}: no unit in '{title}'"
        );
    }
    let compliance = axis(&response[0], "y").0;
    let psd = axis(&panels("response_psd.png")[0], "y").0;
    if id == "QuarterCar2DOF" {
        assert_eq!(compliance, "|H| [m/m]");
        assert_eq!(psd, "S [(m/s2)^2/Hz]");
    }
    if id == "Roll3DOF" {
        assert_eq!(compliance, "|H| [rad/rad]");
    }
    let speed = &panels("rms_vs_speed.png")[0];
    assert_eq!(axis(speed, "x"), ("speed V [m/s]".into(), "linear".into()));
    assert_eq!(axis(speed, "y").1, "linear");
    let tradeoff = &panels("tradeoff.png")[0];
    assert!(axis(tradeoff, "x").0.contains("r.m.s. / sqrt(cV)"), "{id}");
    assert_eq!(
        (axis(tradeoff, "x").1, axis(tradeoff, "y").1),
        ("linear".into(), "linear".into())
    );
    let modes = panels("mode_shapes.png");
    assert_eq!(axis(&modes[0], "x").1, "category");
    assert_eq!(
        modes.len(),
        if id.starts_with("HalfCar") { 2 } else { 1 },
        "{id}"
    );
}

#[test]
fn refusals_name_the_parameter() {
    let cases: [(&[&str], &str); 6] = [
        (
            &[
                "analyze",
                "QuarterCar2DOF",
                "--set",
                "dampng_coefficient=2500",
            ],
            "dampng_coefficient",
        ),
        (
            &[
                "analyze",
                "QuarterCar2DOF",
                "--set",
                "damping_coefficient=-1",
            ],
            "damping_coefficient",
        ),
        (
            &["analyze", "QuarterCar2DOF", "--set", "sprung_mass=heavy"],
            "sprung_mass",
        ),
        (
            &["analyze", "QuarterCar2DOF", "--set", "body.a=1"],
            "body.a",
        ),
        (&["analyze", "NoSuchCar"], "NoSuchCar"),
        (&["analyze", "QuarterCar2DOF", "--road", "Z"], "Z"),
    ];
    for (args, name) in cases {
        let o = run(args);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert_eq!(o.status.code(), Some(2));
        assert!(stderr(&o).contains(name), "{args:?}: {}", stderr(&o));
        assert!(stdout(&o).is_empty());
    }
    // An undamped resonance in the band has no finite r.m.s.: refused, not a huge number.
    let o = run(&[
        "analyze",
        "QuarterCar2DOF",
        "--set",
        "damping_coefficient=0",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no damping"), "{}", stderr(&o));
    // A model that validates its physics refuses with the FMU's own message.
    let o = run(&["analyze", "QuarterCar2DOF", "--set", "sprung_mass=0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("sprung_mass"), "{}", stderr(&o));
}

/// The damping sweep's optimum marker (Eq. 26.29, Eq. 26.121 for roll) is the library's:
/// `damping_sweep.optimum.x` equals `sweep::optimum_scale` to a few ulp (serde_json writes
/// the shortest round-trip decimal, but its default parser may miss the nearest double by an
/// ulp), and for the quarter cars its figures equal the library's sweep point at
/// that scale on the CLI's road (read back from the JSON; no coherence or weighting hook on a
/// single wheel) to 1e-12. Models without an optimum say so in `optimum_basis`.
#[test]
fn damping_sweep_optimum_is_the_library_optimum() {
    use ride_comfort::analysis::response::wheelbase;
    use ride_comfort::analysis::sweep::{damping_sweep, optimum_basis, optimum_scale, NO_OPTIMUM};
    use ride_comfort::analysis::{Hooks, Model, RoadCase, RELATIVE_TOLERANCE};
    use ride_comfort::road::{RoadSpectrum, SpatialBand};
    for id in ride_comfort::analysis::model_ids() {
        let v = json(&["analyze", id, "--json", "--sweeps"]);
        let sweep = &v["damping_sweep"];
        let m = Model::new(id, &[]).unwrap();
        assert_eq!(sweep["optimum_basis"], optimum_basis(&m), "{id}");
        let Some(scale) = optimum_scale(&m) else {
            assert!(sweep["optimum"].is_null(), "{id}");
            assert_eq!(sweep["optimum_basis"], NO_OPTIMUM);
            continue;
        };
        let optimum = &sweep["optimum"];
        let x = optimum["x"].as_f64().unwrap();
        assert!(
            (x - scale).abs() <= 4.0 * f64::EPSILON * scale,
            "{id}: {x} vs {scale}"
        );
        let expected = if id.starts_with("Roll") {
            "Eq. 26.121 (roll)"
        } else {
            "Eq. 26.29 (quarter car)"
        };
        assert_eq!(sweep["optimum_basis"], expected, "{id}");
        if !id.starts_with("QuarterCar") {
            continue;
        }
        let road = &v["road"];
        let band = road["band"].as_array().unwrap();
        let case = RoadCase {
            spectrum: RoadSpectrum::single(
                road["coefficient"].as_f64().unwrap(),
                road["exponent"].as_f64().unwrap(),
            ),
            speed: road["speed"].as_f64().unwrap(),
            band: SpatialBand {
                low: band[0].as_f64().unwrap(),
                high: band[1].as_f64().unwrap(),
            },
            wheelbase: wheelbase(&m, 2.66),
            track: 1.5,
        };
        let library = damping_sweep(
            &m,
            &case,
            &[scale],
            &Hooks::default(),
            RELATIVE_TOLERANCE,
            &mut |_, _| {},
        )
        .unwrap()
        .remove(0);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
        assert!(
            close(
                optimum["comfort_rms"].as_f64().unwrap(),
                library.comfort_rms
            ),
            "{id}"
        );
        let holding = optimum["road_holding_rms"].as_array().unwrap();
        assert_eq!(holding.len(), library.road_holding_rms.len());
        for (got, want) in holding.iter().zip(&library.road_holding_rms) {
            assert!(close(got.as_f64().unwrap(), *want), "{id}");
        }
    }
}
