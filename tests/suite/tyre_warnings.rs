//! The `tyre_warnings` table says where the Magic Formula answers at its property file's
//! limits, and what it says is true: the tyre's forces there equal those at the limit.

use trackside::setup::{self, Override};
use trackside::solve::solve;
use trackside::table::{Cell, Table};
use trackside::tyre::Operating;
use trackside::tyre::axle::{Axle, AxleTyres};

fn overrides(pairs: &[&str]) -> Vec<Override> {
    pairs.iter().map(|p| p.parse().unwrap()).collect()
}

/// The `mf_clipping` cells of `tyre_warnings`, row by row, as text.
fn clipping(set: &[&str]) -> Vec<String> {
    let file = setup::load(std::path::Path::new("setups/fs-ev.toml"), &overrides(set)).unwrap();
    let results = solve(&file.setup);
    let tables = results.tables();
    let table: &Table = tables.iter().find(|t| t.id == "tyre_warnings").unwrap();
    table
        .rows
        .iter()
        .map(|row| table.cell(row, "mf_clipping").display(4))
        .collect()
}

fn at(fz_n: f64, pressure_pa: f64) -> Operating {
    Operating {
        fz_n,
        kappa: 0.05,
        alpha_rad: 0.05,
        gamma_rad: 0.0,
        vx_mps: 15.0,
        pressure_pa: Some(pressure_pa),
    }
}

#[test]
fn a_setup_inside_the_file_s_ranges_has_no_warning() {
    // fs-ev: 0.8 bar in PRESMIN..PRESMAX 0.55..1.1 bar, 1.5 × the static rear load 1111 N
    // below FZMAX 2500 N, the sweeps' ±15° and ±0.5 inside ALPMAX 0.4 rad and KPUMAX 1.
    assert_eq!(clipping(&[]), vec!["none"; 6]);
}

#[test]
fn a_pressure_below_presmin_is_said_and_the_forces_are_those_at_presmin() {
    let said = clipping(&["tyres.pressure_bar=0.4"]);
    let expected = "MF at 0.550 bar, the file's limit (0.550-1.10 bar)";
    assert_eq!(said, vec![expected; 6]);
    let file = setup::load(
        std::path::Path::new("setups/fs-ev.toml"),
        &overrides(&["tyres.pressure_bar=0.4"]),
    )
    .unwrap();
    let mf = AxleTyres::new(&file.setup, Axle::Front).mf.unwrap();
    let (asked, limit) = (mf.forces(&at(700.0, 0.4e5)), mf.forces(&at(700.0, 0.55e5)));
    assert_eq!((asked.fx_n, asked.fy_n), (limit.fx_n, limit.fy_n));
    let inside = mf.forces(&at(700.0, 0.6e5));
    assert_ne!(inside.fy_n, limit.fy_n, "the pressure does move the forces");
}

#[test]
fn a_load_above_fzmax_is_said_only_at_the_loads_above_it() {
    // At 1000 kg some of the six wheel loads (0.5, 1 and 1.5 × static, each axle) pass
    // FZMAX 2500 N and some do not: the warning follows each row's own load.
    let said = clipping(&["vehicle.mass_kg=1000"]);
    let file = setup::load(
        std::path::Path::new("setups/fs-ev.toml"),
        &overrides(&["vehicle.mass_kg=1000"]),
    )
    .unwrap();
    let results = solve(&file.setup);
    let tables = results.tables();
    let table = tables.iter().find(|t| t.id == "tyre_warnings").unwrap();
    for (row, said) in table.rows.iter().zip(&said) {
        let Cell::Number(fz) = table.cell(row, "fz_n") else {
            panic!("a load in every row")
        };
        let clipped = said.contains("MF at FZMAX 2500 N");
        assert_eq!(clipped, fz > 2500.0, "Fz {fz} N: {said}");
    }
    assert!(said.iter().any(|s| s.contains("FZMAX")));
    let mf = AxleTyres::new(&file.setup, Axle::Rear).mf.unwrap();
    let (above, limit) = (mf.forces(&at(3000.0, 0.8e5)), mf.forces(&at(2500.0, 0.8e5)));
    assert_eq!((above.fx_n, above.fy_n), (limit.fx_n, limit.fy_n));
}
