//! `extends`: a variant file merged over its base (tables recursively, named arrays by name).

use pneumetro_vehicle::VehicleSpec;

#[test]
fn variant_overrides_appends_and_removes_by_name() {
    let dir = std::env::temp_dir().join(format!("pneumetro-extends-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    std::fs::write(
        dir.join("base.toml"),
        r#"
name = "base"
[[body]]
name = "a"
mass_kg = 10.0
inertia_kg_m2 = [1.0, 1.0, 1.0]
joint = { type = "track" }
[[body]]
name = "b"
mass_kg = 5.0
inertia_kg_m2 = [1.0, 1.0, 1.0]
joint = { type = "cardan", parent = "a" }
[[sensor]]
name = "s"
point = "a"
"#,
    )
    .unwrap();
    std::fs::write(
        dir.join("sub/variant.toml"),
        r#"
extends = "../base.toml"
name = "variant"
[[body]]
name = "a"
mass_kg = 20.0
[[body]]
name = "c"
mass_kg = 1.0
inertia_kg_m2 = [1.0, 1.0, 1.0]
joint = { type = "fixed", parent = "a" }
[[sensor]]
name = "s"
remove = true
"#,
    )
    .unwrap();
    let spec = VehicleSpec::from_file(&dir.join("sub/variant.toml")).unwrap();
    assert_eq!(spec.name, "variant");
    let names: Vec<&str> = spec.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["a", "b", "c"]);
    assert_eq!(spec.bodies[0].mass_kg, 20.0);
    assert_eq!(spec.bodies[0].inertia_kg_m2, Some([1.0, 1.0, 1.0]));
    assert!(spec.sensors.is_empty());
    // removing an entry the base does not have is an error naming the file and the entry
    std::fs::write(
        dir.join("bad.toml"),
        "extends = \"base.toml\"\n[[sensor]]\nname = \"t\"\nremove = true\n",
    )
    .unwrap();
    let e = VehicleSpec::from_file(&dir.join("bad.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("bad.toml") && e.contains("`t`"), "{e}");
    // a cycle of extends is refused
    std::fs::write(
        dir.join("loop.toml"),
        "extends = \"loop.toml\"\nname = \"x\"\n",
    )
    .unwrap();
    let e = VehicleSpec::from_file(&dir.join("loop.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("extends"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_list_of_bases_merges_in_order_and_a_cycle_names_the_chain() {
    let dir = std::env::temp_dir().join(format!("pneumetro-extends-list-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("parts")).unwrap();
    let body = |name: &str, mass: f64| {
        format!(
            "[[body]]\nname = \"{name}\"\nmass_kg = {mass}\ninertia_kg_m2 = [1.0, 1.0, 1.0]\njoint = {{ type = \"track\" }}\n"
        )
    };
    std::fs::write(
        dir.join("base.toml"),
        format!("name = \"base\"\n{}", body("a", 10.0)),
    )
    .unwrap();
    // the second base overrides the first; the file overrides both
    std::fs::write(
        dir.join("parts/heavier.toml"),
        body("a", 30.0) + &body("b", 2.0),
    )
    .unwrap();
    std::fs::write(
        dir.join("variant.toml"),
        format!(
            "extends = [\"base.toml\", \"parts/heavier.toml\"]\nname = \"variant\"\n{}",
            body("b", 3.0)
        ),
    )
    .unwrap();
    let spec = VehicleSpec::from_file(&dir.join("variant.toml")).unwrap();
    let masses: Vec<(&str, f64)> = spec
        .bodies
        .iter()
        .map(|b| (b.name.as_str(), b.mass_kg))
        .collect();
    assert_eq!(masses, [("a", 30.0), ("b", 3.0)]);
    assert_eq!(spec.name, "variant");
    // a → b → a is a cycle: the error names the field and both files
    std::fs::write(dir.join("cycle_a.toml"), "extends = \"cycle_b.toml\"\n").unwrap();
    std::fs::write(dir.join("cycle_b.toml"), "extends = \"cycle_a.toml\"\n").unwrap();
    let e = VehicleSpec::from_file(&dir.join("cycle_a.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("extends") && e.contains("cycle") && e.contains("cycle_b.toml"),
        "{e}"
    );
    // an empty list and a non-string entry are refused
    std::fs::write(dir.join("empty.toml"), "extends = []\n").unwrap();
    let e = VehicleSpec::from_file(&dir.join("empty.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("extends"), "{e}");
    std::fs::write(dir.join("number.toml"), "extends = [1]\n").unwrap();
    let e = VehicleSpec::from_file(&dir.join("number.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("extends") && e.contains("file path"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}
