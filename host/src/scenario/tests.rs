use super::*;

#[test]
fn every_builtin_round_trips_through_toml_bit_for_bit() {
    for b in builtin::all() {
        let s = Scenario::resolve(&b.name).unwrap();
        let text = s.to_toml();
        let back = Scenario::parse(&text, "roundtrip.toml").unwrap();
        assert_eq!(back.params, s.params, "{}", b.name);
        assert_eq!(back.spec, s.spec, "{}", b.name);
        assert_eq!(back.name, s.name);
        assert_eq!(
            format!("{:?}", back.params.speed_mps),
            format!("{:?}", s.params.speed_mps)
        );
    }
}

#[test]
fn a_file_overrides_keys_and_model_paths() {
    let text = "radius_m = 300\nspeed_kmh = 60.0\n[model]\nwagon.wedge.mu = 0.4\n\
                [model.track.support]\npad_vertical_stiffness_n_per_m = 2e8\n";
    let s = Scenario::parse(text, "case.toml").unwrap();
    assert_eq!(s.name, "case");
    assert_eq!(s.params.curve.radius_m, 300.0);
    assert_eq!(s.params.speed_mps, 60.0 / 3.6);
    assert_eq!(s.params.wagon.wedge.mu, 0.4);
    assert_eq!(s.params.track.support.pad_vertical_stiffness_n_per_m, 2e8);
    let back = Scenario::parse(&s.to_toml(), "x.toml").unwrap();
    assert_eq!(back.params, s.params);
}

fn err(text: &str) -> ScenarioError {
    Scenario::parse(text, "bad.toml").unwrap_err()
}

#[test]
fn unknown_keys_name_line_and_nearest_key() {
    let e = err("speed_kmh = 50\n\nraduis_m = 240\n");
    assert_eq!(e.line, Some(3));
    assert_eq!(e.key.as_deref(), Some("raduis_m"));
    assert!(e.message.contains("did you mean `radius_m`"), "{e}");
    let e = err("[model]\nwagon.wedge.muu = 0.4\n");
    assert_eq!(e.line, Some(2), "{e}");
    assert!(e.to_string().contains("bad.toml:2"), "{e}");
    assert!(e.message.contains("`mu`"), "{e}");
}

#[test]
fn out_of_range_values_are_refused_with_their_line() {
    for (text, key, line) in [
        ("radius_m = 0\n", "radius_m", 1),
        ("name = \"x\"\nradius_m = -1.0\n", "radius_m", 2),
        ("speed_kmh = 0\n", "speed_kmh", 1),
        ("mu_s = 0.2\nmu_k = 0.25\n", "mu_k", 2),
        ("step_s = 0.001\n", "step_s", 1),
        ("modes = 33\n", "modes", 1),
        ("radius_m = \"big\"\n", "radius_m", 1),
    ] {
        let e = err(text);
        assert_eq!(e.key.as_deref(), Some(key), "{text}: {e}");
        assert_eq!(e.line, Some(line), "{text}: {e}");
    }
}

#[test]
fn malformed_toml_says_where() {
    let e = err("radius_m = 240\nspeed_kmh = = 5\n");
    assert!(e.message.contains("malformed TOML"), "{e}");
    assert!(e.message.contains("line 2"), "{e}");
}

#[test]
fn unknown_builtin_names_the_nearest() {
    let e = Scenario::resolve("paper-240").unwrap_err().to_string();
    assert!(e.contains("unknown scenario"), "{e}");
    assert!(e.contains("paper-240m"), "{e}");
}

#[test]
fn a_profile_per_rail_follows_the_curve_and_names_its_key() {
    // Left-hand curve (the default): the high rail is the right one.
    let s = Scenario::parse("rail_profile_high = \"measured-high\"\n", "r.toml").unwrap();
    assert_eq!(
        s.spec.rail_profiles(),
        [
            ("rail_profile", "default"),
            ("rail_profile_high", "measured-high")
        ]
    );
    let s = Scenario::parse(
        "direction = \"right\"\nrail_profile = \"measured-low\"\nrail_profile_high = \"default\"\n",
        "r.toml",
    )
    .unwrap();
    assert_eq!(
        s.spec.rail_profiles(),
        [
            ("rail_profile_high", "default"),
            ("rail_profile", "measured-low")
        ]
    );
    let back = Scenario::parse(&s.to_toml(), "x.toml").unwrap();
    assert_eq!(back.spec, s.spec);
    // A profile that cannot be read is refused naming the key and its line.
    let s = Scenario::parse(
        "speed_kmh = 50.0\nrail_profile_low = \"/nonexistent/low.ban\"\n",
        "bad.toml",
    )
    .unwrap();
    let e = match s.build() {
        Err(e) => e,
        Ok(_) => panic!("built"),
    };
    assert_eq!(e.key.as_deref(), Some("rail_profile_low"), "{e}");
    assert_eq!(e.line, Some(2), "{e}");
    assert!(e.message.contains("/nonexistent/low.ban"), "{e}");
}
