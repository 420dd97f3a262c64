//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod tui;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The project's root folder.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A setup in `setups/`.
pub fn setup_path(name: &str) -> PathBuf {
    root().join("setups").join(name)
}

/// Copies a file into a fresh temporary folder and returns both.
pub fn copy_to_temp(source: &Path) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temporary folder");
    let target = dir.path().join(source.file_name().expect("file name"));
    std::fs::copy(source, &target).expect("copy");
    (dir, target)
}

/// A file in the shared reference folder `../shared`, or `None` (with the reason printed) when
/// it is absent. With `TRACKSIDE_REQUIRE_SHARED=1` (as in CI) a missing file fails the test.
pub fn shared(relative: &str) -> Option<PathBuf> {
    let path = root().join("../shared").join(relative);
    if path.exists() {
        return Some(path);
    }
    let reason = format!("skipped: {} is absent", path.display());
    if std::env::var("TRACKSIDE_REQUIRE_SHARED").as_deref() == Ok("1") {
        panic!("{reason}, and TRACKSIDE_REQUIRE_SHARED=1 requires it");
    }
    eprintln!("{reason}");
    None
}

/// Runs the real `trackside` binary in the project root.
pub fn trackside(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trackside"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("run trackside")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A number from a property file's text, read here apart from trackside's reader: the first
/// `NAME = value $comment` line of `name`.
pub fn tir_number(text: &str, name: &str) -> f64 {
    text.lines()
        .find_map(|l| {
            let (k, v) = l.split_once('=')?;
            (k.trim() == name).then(|| v.split('$').next().unwrap().trim().parse().unwrap())
        })
        .unwrap_or_else(|| panic!("{name} in the file"))
}

/// Free rolling straight ahead at a load and speed, the model's own pressure.
pub fn rolling(fz_n: f64, vx_mps: f64) -> trackside::tyre::Operating {
    trackside::tyre::Operating {
        fz_n,
        kappa: 0.0,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps,
        pressure_pa: None,
    }
}

/// 300 kg pushed by a constant F = T·i/r = 100·5/0.25 = 2000 N through rear-wheel drive on
/// `tyre`: no resistances, no rotating inertia, no limiter.
pub fn constant_force_car(
    tyre: trackside::tyre::Tyre,
    front_weight_fraction: f64,
) -> trackside::accel::AccelInputs {
    use trackside::accel::AccelInputs;
    use trackside::setup::choice::SlipMode;
    AccelInputs {
        mass_kg: 300.0,
        cg_height_m: 0.3,
        wheelbase_m: 1.5,
        front_weight_fraction,
        downforce_n_per_v2: 0.0,
        drag_n_per_v2: 0.0,
        aero_front_fraction: 0.5,
        centre_of_pressure_height_m: 0.3,
        slope_rad: 0.0,
        rolling_base: 0.0,
        pressure_bar: 1e12,
        tyres: [tyre.clone(), tyre],
        wheel_radius_m: [0.25, 0.25],
        front_drive_fraction: 0.0,
        grip_scale: 1.0,
        slip_mode: SlipMode::Target,
        target_slip_ratio: 0.1,
        wheels_equivalent_mass_kg: [0.0, 0.0],
        driveline_inertia_kgm2: 0.0,
        torque_rpm: vec![0.0, 1e9],
        torque_nm: vec![100.0, 100.0],
        overall_ratios: vec![5.0],
        efficiency: 1.0,
        shift_time_s: 0.0,
        rev_limit_rpm: 1e12,
        power_cap_w: None,
        launch_rpm: 0.0,
    }
}

/// The wheel loads of a car without load transfer or aerodynamics (its CG and roll centres at
/// the ground, no downforce, no drag): the portfolio's bicycle, whose wheels keep their static
/// loads in every turn and at every speed.
pub fn static_loads(
    mass_kg: f64,
    wheelbase_m: f64,
    front_weight_fraction: f64,
) -> trackside::car::loads::LoadInputs {
    trackside::car::loads::LoadInputs {
        mass_kg,
        cg_height_m: 0.0,
        wheelbase_m,
        front_weight_fraction,
        track_m: [1.2, 1.2],
        roll_centre_height_m: [0.0, 0.0],
        roll_stiffness_nm_per_rad: [1.0, 1.0],
        downforce_n_per_v2: 0.0,
        drag_n_per_v2: 0.0,
        aero_front_fraction: 0.5,
        centre_of_pressure_height_m: 0.0,
    }
}
