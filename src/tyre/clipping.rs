//! Where the Magic Formula answers at its property file's limits instead of at the asked
//! value: it holds the pressure to PRESMIN..PRESMAX, the load to FZMAX and the slips to
//! KPUMIN..KPUMAX and ALPMIN..ALPMAX (its fitted range), so a curve or peak there is the
//! file's edge, not the tyre's. Said in words for the `tyre_warnings` table, `report` and the
//! Tyres screen's header.

use super::analysis::{ALPHA_SWEEP_DEG, CIRCLE_KAPPA_SWEEP, KAPPA_SWEEP};
use super::axle::AxleTyres;
use crate::table::Cell;

/// What the Magic Formula of `axle` clips at the wheel load `fz_n` and over the analysis's
/// slip sweeps, or `None` when it answers at every asked value (or the axle has no file).
pub fn mf_clipping(axle: &AxleTyres, fz_n: f64) -> Option<String> {
    let c = &axle.mf.as_ref()?.coefficients;
    let number = |v: f64, digits: usize| Cell::number(v, "not finite").display(digits);
    let bar = |pa: f64| number(pa / 1e5, 3);
    let mut said = Vec::new();
    if !(c.presmin..=c.presmax).contains(&axle.pressure_pa) {
        let at = axle.pressure_pa.clamp(c.presmin, c.presmax);
        said.push(format!(
            "MF at {} bar, the file's limit ({}-{} bar)",
            bar(at),
            bar(c.presmin),
            bar(c.presmax)
        ));
    }
    if fz_n > c.fzmax {
        said.push(format!("MF at FZMAX {} N", number(c.fzmax, 4)));
    }
    let alpha = ALPHA_SWEEP_DEG.to_radians();
    if -alpha < c.alpmin || alpha > c.alpmax {
        said.push(format!(
            "MF α held to {}..{}°",
            number(c.alpmin.to_degrees(), 3),
            number(c.alpmax.to_degrees(), 3)
        ));
    }
    let kappa = KAPPA_SWEEP.max(CIRCLE_KAPPA_SWEEP);
    if -kappa < c.kpumin || kappa > c.kpumax {
        said.push(format!(
            "MF κ held to {}..{}",
            number(c.kpumin, 3),
            number(c.kpumax, 3)
        ));
    }
    (!said.is_empty()).then(|| said.join(" · "))
}
