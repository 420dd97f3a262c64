//! Every broken setup in tests/fixtures/bad is refused with the messages written at its top
//! (`# expect: :line:col: key: message`, or without a place for table-level problems).

mod common;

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
