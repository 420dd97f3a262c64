//! The steady half of the Tyres analysis: every model of each axle at 0.5, 1 and 1.5 × the
//! static wheel load, its curves, peaks and stiffnesses. A stage of the solve on its own, keyed
//! on the axle tyres, so a transient edit (ride speed) does not redraw the curves and a simple
//! MF edit does not re-run the transient tyre.

use std::sync::Arc;

use super::analysis::{
    ALPHA_SWEEP_DEG, CIRCLE_ALPHAS_DEG, CIRCLE_KAPPA_SWEEP, Curve, CurvePoint, KAPPA_SWEEP,
    LOAD_FACTORS, Summary,
};
use super::axle::{Axle, AxleSet, AxleTyres, CURVE_SPEED_MPS};
use super::matched::{ALPHA_RANGE_RAD, pure_slip};
use super::peak::peak;
use super::{Operating, Tyre, keys, tables};
use crate::table::Table;

const SWEEP_POINTS: usize = 61;

/// Every steady model of one axle at one load.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyCase {
    pub axle: Axle,
    pub load_factor: f64,
    pub fz_n: f64,
    pub summaries: Vec<Summary>,
    pub fy_alpha: Vec<Curve>,
    pub fx_kappa: Vec<Curve>,
    pub mz_alpha: Vec<Curve>,
    pub circle: Vec<Curve>,
    pub points: Vec<CurvePoint>,
}

/// The steady comparison of both axles at every load, with the tables that read only it.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyTyres {
    /// Front at each load, then rear.
    pub cases: Vec<SteadyCase>,
    pub curves: Arc<Table>,
    pub derivation: Arc<Table>,
    pub property_files: Arc<Table>,
}

impl SteadyTyres {
    pub fn of(axles: &AxleSet) -> SteadyTyres {
        // The rear axle on a second thread: a tyre edit often re-runs this stage alone.
        let axle_cases = |axle: &AxleTyres| LOAD_FACTORS.map(|f| steady_case(axle, f));
        let (front, rear) = std::thread::scope(|scope| {
            let rear = scope.spawn(|| axle_cases(&axles.axles[1]));
            (axle_cases(&axles.axles[0]), rear.join())
        });
        // A panic inside the analysis is a bug; surface it rather than hide it.
        let rear = rear.unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        let cases: Vec<SteadyCase> = front.into_iter().chain(rear).collect();
        SteadyTyres {
            curves: Arc::new(tables::curves(&cases)),
            derivation: Arc::new(tables::derivation(&axles.axles)),
            property_files: Arc::new(tables::property_files(&axles.axles)),
            cases,
        }
    }
}

/// Evenly spaced points from −`half` to `half`.
fn sweep(half: f64, points: usize) -> impl Iterator<Item = f64> {
    (0..points).map(move |i| -half + 2.0 * half * i as f64 / (points - 1) as f64)
}

/// The free-rolling point of `axle` at `fz_n`, at the curves' speed.
fn at_rest(axle: &AxleTyres, fz_n: f64) -> Operating {
    Operating {
        fz_n,
        kappa: 0.0,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
        vx_mps: CURVE_SPEED_MPS,
        pressure_pa: Some(axle.pressure_pa),
    }
}

fn steady_case(axle: &AxleTyres, load_factor: f64) -> SteadyCase {
    let fz_n = axle.static_load_n * load_factor;
    let rest = at_rest(axle, fz_n);
    let at = |kappa: f64, alpha_rad: f64| Operating {
        kappa,
        alpha_rad,
        ..rest
    };
    let models = axle.models();
    let mut points = Vec::new();
    for t in &models {
        let mut add = |sweep: &'static str, kappa: f64, alpha_deg: f64| {
            let forces = t.forces(&at(kappa, alpha_deg.to_radians()));
            points.push(CurvePoint {
                model: t.name(),
                sweep,
                kappa,
                alpha_deg,
                forces,
            });
        };
        sweep(ALPHA_SWEEP_DEG, SWEEP_POINTS).for_each(|a| add(keys::ALPHA_SWEEP, 0.0, a));
        sweep(KAPPA_SWEEP, SWEEP_POINTS).for_each(|k| add(keys::KAPPA_SWEEP, k, 0.0));
        for alpha in CIRCLE_ALPHAS_DEG {
            sweep(CIRCLE_KAPPA_SWEEP, 51).for_each(|k| add(keys::FRICTION_CIRCLE_SWEEP, k, alpha));
        }
    }
    // One curve per model (and circle slip angle) from the points of `sweep`.
    let curves = |sweep: &str, xy: &dyn Fn(&CurvePoint) -> Option<(f64, f64)>| -> Vec<Curve> {
        let mut curves: Vec<Curve> = Vec::new();
        for p in points.iter().filter(|p| p.sweep == sweep) {
            let Some(point) = xy(p) else { continue };
            // A friction-circle curve holds one slip angle; the others one model.
            let alpha_deg = if sweep == keys::FRICTION_CIRCLE_SWEEP {
                p.alpha_deg
            } else {
                0.0
            };
            match curves.last_mut() {
                Some(c) if c.model == p.model && c.alpha_deg == alpha_deg => c.points.push(point),
                _ => curves.push(Curve {
                    model: p.model,
                    alpha_deg,
                    points: vec![point],
                }),
            }
        }
        curves
    };
    let fy_alpha = curves(keys::ALPHA_SWEEP, &|p| Some((p.alpha_deg, p.forces.fy_n)));
    let fx_kappa = curves(keys::KAPPA_SWEEP, &|p| Some((p.kappa, p.forces.fx_n)));
    let mz_alpha = curves(keys::ALPHA_SWEEP, &|p| {
        p.forces.mz_nm.map(|mz| (p.alpha_deg, mz))
    });
    let circle = curves(keys::FRICTION_CIRCLE_SWEEP, &|p| {
        Some((p.forces.fy_n, p.forces.fx_n))
    });
    SteadyCase {
        axle: axle.axle,
        load_factor,
        fz_n,
        summaries: models.iter().map(|t| summary(t, &rest)).collect(),
        fy_alpha,
        fx_kappa,
        mz_alpha,
        circle,
        points,
    }
}

/// Peaks and stiffnesses of one model about the free-rolling point `at_rest`.
fn summary(tyre: &Tyre, at_rest: &Operating) -> Summary {
    let at = |alpha_rad: f64| {
        tyre.forces(&Operating {
            kappa: 0.0,
            alpha_rad,
            ..*at_rest
        })
    };
    let pure = pure_slip(tyre, at_rest);
    let peak_mz_nm = at(0.01)
        .mz_nm
        .map(|_| peak(|a| at(a).mz_nm.unwrap_or(0.0).abs(), 0.0, ALPHA_RANGE_RAD).1);
    Summary {
        model: tyre.name(),
        peak_fx_n: pure.peak_fx_n,
        kappa_at_peak_fx: pure.kappa_at_peak_fx,
        peak_fy_n: pure.peak_fy_n,
        alpha_at_peak_fy_rad: pure.alpha_at_peak_fy_rad,
        cornering_stiffness_n_per_rad: pure.cornering_stiffness_n_per_rad,
        slip_stiffness_n: pure.slip_stiffness_n,
        peak_mz_nm,
        relaxation: None,
    }
}
