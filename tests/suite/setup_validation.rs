//! Every broken setup in tests/fixtures/bad is refused with the messages written at its top
//! (`# expect: :line:col: key: message`, or without a place for table-level problems).

use crate::common;

use trackside::setup::{self, SetupError};

fn expectations(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|l| l.strip_prefix("# expect: "))
        .map(str::to_string)
        .collect()
}

#[test]
fn every_bad_fixture_is_refused_with_its_messages() {
    let dir = common::root().join("tests/fixtures/bad");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(
        files.len() >= 15,
        "at least 15 broken setups, found {}",
        files.len()
    );
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let expected = expectations(&text);
        assert!(
            !expected.is_empty(),
            "{} states no expectation",
            path.display()
        );
        let report = match setup::load(&path, &[]) {
            Ok(_) => panic!("{} was accepted", path.display()),
            Err(e @ SetupError::Invalid(_)) => e.to_string(),
            Err(e) => panic!("{}: unexpected error {e}", path.display()),
        };
        let name = path.display().to_string();
        for e in expected {
            let wanted = if e.starts_with(':') {
                format!("{name}{e}")
            } else {
                e.clone()
            };
            assert!(
                report.contains(&wanted),
                "{name}: expected\n  {wanted}\nin\n{report}"
            );
        }
    }
}

#[test]
fn the_shipped_setups_are_valid() {
    for name in ["fs-ev.toml", "fs-combustion.toml", "audi-r8-ride.toml"] {
        setup::load(&common::setup_path(name), &[]).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
    setup::builtin(&[]).expect("built-in default");
}

#[test]
fn one_fs_setup_is_awd_and_the_other_rwd() {
    use trackside::setup::choice::Layout;
    let ev = setup::load(&common::setup_path("fs-ev.toml"), &[])
        .unwrap()
        .setup;
    let ice = setup::load(&common::setup_path("fs-combustion.toml"), &[])
        .unwrap()
        .setup;
    assert_eq!(ev.powertrain.layout, Layout::Awd);
    assert_eq!(ice.powertrain.layout, Layout::Rwd);
    assert!(ice.powertrain.gear_ratios.len() > 1);
}

#[test]
fn overrides_are_validated_like_the_file() {
    let set = |s: &str| s.parse::<setup::Override>().unwrap();
    let ok = setup::builtin(&[set("vehicle.cg_height_m=0.30")]).unwrap();
    assert_eq!(ok.setup.vehicle.cg_height_m, 0.30);

    let err = setup::builtin(&[set("vehicle.cg_height_m=3")])
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("--set vehicle.cg_height_m: 3 is out of range; allowed 0.05..=1.5 m"),
        "{err}"
    );
    let err = setup::builtin(&[set("vehicle.cg_hieght_m=0.3")])
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("did you mean `vehicle.cg_height_m`?"), "{err}");
    // A rule between keys broken by an override points at the override.
    let err = setup::builtin(&[set("ride.weight_heave=0.5")])
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("sum to 135.0 %"), "{err}");
}

#[test]
fn every_field_reads_and_writes_the_key_it_names() {
    // The field table and the serde shape are written separately; this holds them together:
    // a value set through each field must appear at that dotted key in the serialised setup.
    let mut s = setup::builtin(&[]).unwrap().setup;
    for f in setup::fields() {
        let probe = match f.value(&s) {
            setup::Value::Real(_) | setup::Value::Absent
                if matches!(
                    f.kind,
                    setup::Kind::Real { .. } | setup::Kind::OptionalReal { .. }
                ) =>
            {
                setup::Value::Real(match f.kind {
                    setup::Kind::Real { min, max, .. }
                    | setup::Kind::OptionalReal { min, max, .. } => 0.5 * (min + max),
                    _ => unreachable!(),
                })
            }
            setup::Value::List(_) => setup::Value::List(vec![1.25, 1.5]),
            _ => match f.kind {
                setup::Kind::Choice { words, .. } => {
                    setup::Value::Text(words[words.len() - 1].into())
                }
                _ => setup::Value::Text("probe.txt".into()),
            },
        };
        f.apply(&mut s, probe.clone());
        let tree = toml::Value::try_from(&s).unwrap();
        let found = f
            .key
            .split('.')
            .try_fold(&tree, |t, k| t.get(k))
            .unwrap_or_else(|| panic!("{} not serialised", f.key));
        let as_value = match found {
            toml::Value::Float(x) => setup::Value::Real(*x),
            toml::Value::Integer(i) => setup::Value::Real(*i as f64),
            toml::Value::String(t) => setup::Value::Text(t.clone()),
            toml::Value::Array(a) => {
                setup::Value::List(a.iter().map(|v| v.as_float().unwrap()).collect())
            }
            other => panic!("{}: unexpected {other:?}", f.key),
        };
        assert_eq!(as_value, probe, "{}", f.key);
    }
}

/// The built-in setup's text with `line` (exactly as written there) replaced.
fn edited(line: &str, with: &str) -> String {
    let text = setup::DEFAULT_SETUP_TOML;
    assert!(
        text.contains(line),
        "the built-in setup has no line {line:?}"
    );
    text.replacen(line, with, 1)
}

/// The problems of a setup text, one per line.
fn problems_of(text: &str, overrides: &[setup::Override]) -> Vec<String> {
    match setup::parse("car.toml", text, &setup::base_dir_of(None), overrides) {
        Ok(_) => panic!("accepted"),
        Err(problems) => problems.to_string().lines().map(str::to_string).collect(),
    }
}

/// The 1-based line of the built-in setup that starts with `start`.
fn line_of(start: &str) -> usize {
    setup::DEFAULT_SETUP_TOML
        .lines()
        .position(|l| l.starts_with(start))
        .expect("line")
        + 1
}

#[test]
fn syntax_errors_name_the_key_and_its_range() {
    let mass = line_of("mass_kg = ");
    let err = problems_of(&edited("mass_kg = 285", "mass_kg = 1e999"), &[]);
    assert_eq!(
        err,
        [format!(
            "car.toml:{mass}:11: vehicle.mass_kg: floating-point number overflowed; allowed: \
             a number, 50..=5000 kg"
        )]
    );
    let wheelbase = line_of("wheelbase_m = ");
    let err = problems_of(&edited("wheelbase_m = 1.53", "wheelbase_m = 1,53"), &[]);
    assert_eq!(err.len(), 1, "{err:?}");
    assert!(
        err[0].starts_with(&format!(
            "car.toml:{wheelbase}:16: vehicle.wheelbase_m: \"1,53\" is not a number; use a \
             decimal point: 1.53; allowed: a number, 0.5..=5 m"
        )),
        "{err:?}"
    );
    // A table given twice names the table and both lines.
    let aero = line_of("[aero]");
    let text = format!("{}\n[aero]\n", setup::DEFAULT_SETUP_TOML);
    let last = text.lines().count();
    let err = problems_of(&text, &[]);
    assert_eq!(
        err,
        [format!(
            "car.toml:{last}:2: aero: table given twice: first at line {aero}, again at line {last}"
        )]
    );
}

#[test]
fn invalid_utf8_is_placed_at_its_line_and_byte() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("latin1.toml");
    let name = line_of("name = ");
    let mut bytes = Vec::new();
    for (i, line) in setup::DEFAULT_SETUP_TOML.lines().enumerate() {
        if i + 1 == name {
            bytes.extend_from_slice(b"name = \"caf\xe9\"");
        } else {
            bytes.extend_from_slice(line.as_bytes());
        }
        bytes.push(b'\n');
    }
    std::fs::write(&path, bytes).unwrap();
    let err = setup::load(&path, &[]).err().unwrap().to_string();
    assert_eq!(
        err,
        format!(
            "{}: cannot read: is not UTF-8 text: line {name}, byte 12 is 0xe9",
            path.display()
        )
    );
}

#[test]
fn many_unknown_keys_list_the_known_keys_once_and_every_line_is_short() {
    let keys: String = (0..20_000)
        .map(|i| format!("zz_unknown_{i} = 1\n"))
        .collect();
    let err = problems_of(&edited("[vehicle]\n", &format!("[vehicle]\n{keys}")), &[]);
    assert_eq!(err.len(), 20_000);
    let listed = err.iter().filter(|l| l.contains("known keys: ")).count();
    assert_eq!(listed, 1, "the known keys are listed once");
    let first = line_of("[vehicle]") + 1;
    assert!(
        err[1].ends_with(&format!(
            "vehicle.zz_unknown_1: unknown key in [vehicle]; known keys listed at line {first}"
        )),
        "{}",
        err[1]
    );
    assert!(
        err.iter().skip(1).all(|l| l.len() < 300),
        "every other line is short"
    );
}

#[test]
fn a_rule_broken_by_set_is_blamed_on_the_set() {
    let set = |s: &str| s.parse::<setup::Override>().unwrap();
    let err = setup::builtin(&[set("vehicle.front_weight_fraction=0.9")])
        .err()
        .unwrap()
        .to_string();
    assert_eq!(
        err,
        "--set vehicle.front_weight_fraction: breaks the rule on \
         suspension.rear.unsprung_mass_kg: 30 kg unsprung leaves too little sprung mass on the \
         rear axle (static axle mass 28.5 kg); unsprung must stay below 80 % of it"
    );
}

#[test]
fn a_refused_value_breaks_no_rule_that_reads_it() {
    let line = line_of("front_weight_fraction = ");
    let err = problems_of(
        &edited("front_weight_fraction = 0.47", "front_weight_fraction = 47"),
        &[],
    );
    assert_eq!(
        err,
        [format!(
            "car.toml:{line}:25: vehicle.front_weight_fraction: 47 is out of range; allowed \
             0.05..=0.95"
        )]
    );
}

#[test]
fn problems_come_in_line_order() {
    let text = edited("mass_kg = 285", "mass_kg = 0")
        .replacen("grip_scale = 1.0", "grip = 1.0", 1)
        .replacen("[vehicle]\n", "[vehicle]\ncolour = \"red\"\n", 1);
    let err = problems_of(&text, &[]);
    assert!(err.len() >= 4, "{err:?}");
    let lines: Vec<usize> = err
        .iter()
        .map(|l| l.split(':').nth(1).unwrap().parse().unwrap())
        .collect();
    assert!(lines.is_sorted(), "{err:#?}");
}

#[test]
fn numbers_in_messages_are_short() {
    let set = |s: &str| s.parse::<setup::Override>().unwrap();
    let err = setup::builtin(&[set("vehicle.mass_kg=1e308")])
        .err()
        .unwrap()
        .to_string();
    assert_eq!(
        err,
        "--set vehicle.mass_kg: 1e308 is out of range; allowed 50..=5000 kg"
    );
    let err = setup::builtin(&[set("suspension.front.wheel_rate_n_per_m=3e-300")])
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("3e-300 is out of range; allowed 100..=2e6 N/m"),
        "{err}"
    );
}

#[test]
fn control_characters_in_problems_are_escaped() {
    let err = problems_of(&edited("layout = \"awd\"", "layout = \"\\u001b[2J\""), &[]);
    assert!(
        err[0]
            .ends_with("powertrain.layout: \"\\u{1b}[2J\" is not one of \"rwd\", \"awd\", \"fwd\""),
        "{err:?}"
    );
}
