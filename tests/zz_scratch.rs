mod common;
use trackside::car::{Car, CarInputs, search::largest_acceleration};
use trackside::setup;
#[test]
fn scratch() {
    let s = setup::load(&common::setup_path("fs-ev.toml"), &[])
        .unwrap()
        .setup;
    let car = Car::new(&CarInputs::of(&s));
    let (sin, cos) = 50f64.to_radians().sin_cos();
    let l = largest_acceleration(&car, 5.0, cos, sin).unwrap();
    for f in [0.99, 0.999, 0.99999, 1.0, 1.00001, 1.001] {
        let a = l.magnitude_mps2 * f;
        let t = car.trim(5.0, a * cos, a * sin);
        println!("{f}: {:?} limit {:?}", t, t.limit());
    }
}
