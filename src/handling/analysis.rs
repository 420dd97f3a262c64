//! The handling analysis of a setup: the trio of cars, each with its derivatives, stability
//! figures, responses, step steers, tangent speeds and nonlinear trim; as tables and the JSON
//! `handling` object.

use rayon::prelude::*;
use serde_json::{Value as Json, json};

use super::axle::{AxleCurve, cornering_stiffness};
use super::derivatives::{Bicycle, DESCRIBE, Derivatives};
use super::inputs::HandlingInputs;
use super::keys as k;
use super::loaded::SteadyAxles;
use super::nonlinear::{Axles, Car, Nonlinear, NonlinearStep};
use super::responses::{ResponsePoint, responses};
use super::stability::Stability;
use super::step_steer::{Metrics, StepSteer};
use super::tables;
use super::tangent::{self, TangentSpeed};
use super::trio::{CaseKind, moved};
use crate::car::loads::LoadModel;
use crate::table::{NOT_IN_TABLE, Rows, Table, json as table_json};

/// Both axles' lateral curves at one speed: the quasi-steady car's steady turns there.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedCurves {
    pub v_mps: f64,
    /// Front, rear.
    pub axles: [AxleCurve; 2],
}

impl SpeedCurves {
    /// The bicycle `bike` on these curves.
    pub fn car<'a>(&'a self, bike: &'a Bicycle) -> Car<'a> {
        Car {
            bike,
            axles: Axles {
                front: &self.axles[0],
                rear: &self.axles[1],
            },
        }
    }
}

/// The step steer of one car at one speed, linear and on the tyre curves.
#[derive(Debug, Clone, PartialEq)]
pub struct StepCase {
    pub linear: StepSteer,
    /// `None` until simulated, or without tyre curves.
    pub nonlinear: Option<NonlinearStep>,
}

/// One of the three cars.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub kind: CaseKind,
    pub bicycle: Bicycle,
    pub stability: Stability,
    /// At each analysis speed ([`Handling::speeds_mps`]).
    pub derivatives: Vec<Derivatives>,
    /// Steady-state gains at 0..45 m/s.
    pub responses: Vec<ResponsePoint>,
    /// At each analysis speed.
    pub step_steer: Vec<StepCase>,
    pub tangent: TangentSpeed,
    /// `None` until simulated, or without tyre curves.
    pub nonlinear: Option<Nonlinear>,
}

impl Case {
    /// The step steer at analysis speed `v_mps`.
    pub fn step_at(&self, v_mps: f64) -> Option<&StepCase> {
        self.step_steer.iter().find(|s| s.linear.v_mps == v_mps)
    }
}

/// The handling analysis of a setup.
#[derive(Debug, Clone, PartialEq)]
pub struct Handling {
    /// Axle cornering stiffness (front, rear), N/rad.
    pub cornering_stiffness_n_per_rad: Option<[f64; 2]>,
    /// Whether the stiffnesses are the setup's given ones (else the tyres' slopes).
    pub stiffness_given: bool,
    /// The analysis speeds (the setup's positive ones), m/s, and the step steer, rad.
    pub speeds_mps: Vec<f64>,
    pub step_steer_rad: f64,
    /// Both axles' lateral curves at each analysis speed where the tyres give them; empty
    /// before simulation.
    pub curves: Vec<SpeedCurves>,
    /// The setup's car, the neutral car and the opposite car, in [`CaseKind::ALL`] order;
    /// empty when the bicycle cannot be built.
    pub trio: Vec<Case>,
    /// Why `trio` is empty.
    pub unavailable: Option<String>,
    /// Whether the simulations and the nonlinear analysis have run ([`Handling::of`], and
    /// [`Handling::without_tangent`] but for the tangent-speed simulations).
    pub simulated: bool,
    /// `handling_derivatives`, `handling_responses`, `handling_step_steer`,
    /// `handling_tangent_speed`, `handling_trim`.
    pub tables: Vec<Table>,
}

impl Handling {
    /// Everything: the closed forms, the simulations and the nonlinear analysis.
    pub fn of(inputs: &HandlingInputs) -> Handling {
        let handling = Handling::without_tangent(inputs);
        handling.with_tangent(&handling.tangent_speeds(inputs))
    }

    /// Everything but the tangent-speed simulations (about half the cost: each is an 80 s
    /// ramp): their cases carry the formula's speed only, until [`Handling::with_tangent`].
    pub fn without_tangent(inputs: &HandlingInputs) -> Handling {
        let mut handling = Handling::linear_only(inputs);
        handling.simulate(inputs);
        handling.tables = tables::all(&handling);
        handling
    }

    /// The tangent speeds of each car of the trio (in its order), simulated with the linear
    /// tyres and on the tyre curves at the formula's tangent speed.
    pub fn tangent_speeds(&self, inputs: &HandlingInputs) -> Vec<TangentSpeed> {
        let axles = SteadyAxles::new(inputs, LoadModel::new(&inputs.loads));
        self.trio
            .par_iter()
            .map(|case| {
                let bike = case.bicycle;
                let curves = axles.as_ref().and_then(|axles| {
                    let v = tangent::formula(&bike)?;
                    Some(SpeedCurves {
                        v_mps: v,
                        axles: axles.curves_at(v)?,
                    })
                });
                tangent::tangent_speed(&bike, curves.as_ref().map(|c| c.car(&bike)).as_ref())
            })
            .collect()
    }

    /// This analysis with the trio's tangent speeds `speeds` (from [`Handling::tangent_speeds`])
    /// and its tables again.
    pub fn with_tangent(&self, speeds: &[TangentSpeed]) -> Handling {
        let mut whole = self.clone();
        for (case, speed) in whole.trio.iter_mut().zip(speeds) {
            case.tangent = *speed;
        }
        whole.tables = tables::all(&whole);
        whole
    }

    /// The closed forms alone (derivatives, stability, responses, closed-form step steer and
    /// the tangent-speed formula): what a screen can show before the simulations finish.
    pub fn linear(inputs: &HandlingInputs) -> Handling {
        let mut handling = Handling::linear_only(inputs);
        handling.tables = tables::all(&handling);
        handling
    }

    fn linear_only(inputs: &HandlingInputs) -> Handling {
        let speeds = inputs.speeds();
        let loads = inputs.wheel_loads_n();
        let stiffness = inputs.given_stiffness_n_per_rad.unwrap_or_else(|| {
            [0, 1].map(|i| cornering_stiffness(&inputs.tyres[i], loads[i], inputs.pressure_pa))
        });
        let a = inputs.cg_to_front_m();
        let bike = Bicycle {
            mass_kg: inputs.mass_kg,
            yaw_inertia_kgm2: inputs.yaw_inertia_kgm2,
            a_m: a,
            b_m: inputs.wheelbase_m - a,
            cf_n_per_rad: stiffness[0],
            cr_n_per_rad: stiffness[1],
        };
        let usable = bike.is_usable();
        let trio: Vec<Case> = if usable {
            CaseKind::ALL
                .iter()
                .filter_map(|&kind| linear_case(kind, &moved(&bike, kind), &speeds, inputs))
                .collect()
        } else {
            Vec::new()
        };
        let finite = stiffness.iter().all(|c| c.is_finite());
        Handling {
            cornering_stiffness_n_per_rad: finite.then_some(stiffness),
            stiffness_given: inputs.given_stiffness_n_per_rad.is_some(),
            speeds_mps: speeds,
            step_steer_rad: inputs.step_steer_rad,
            curves: Vec::new(),
            unavailable: (!usable).then(|| {
                "no bicycle model: mass, yaw inertia, wheelbase and both axle cornering \
                 stiffnesses must be positive"
                    .to_string()
            }),
            trio,
            simulated: false,
            tables: Vec::new(),
        }
    }

    /// Runs the RK4 step steers, builds the tyre curves of the quasi-steady car at each
    /// analysis speed and runs the nonlinear analysis.
    fn simulate(&mut self, inputs: &HandlingInputs) {
        let axles = SteadyAxles::new(inputs, LoadModel::new(&inputs.loads));
        self.curves = axles.as_ref().map_or_else(Vec::new, |axles| {
            self.speeds_mps
                .iter()
                .filter_map(|&v| {
                    Some(SpeedCurves {
                        v_mps: v,
                        axles: axles.curves_at(v)?,
                    })
                })
                .collect()
        });
        let delta = self.step_steer_rad;
        let curves = &self.curves;
        // The cases are independent: simulated side by side on the solve's rayon threads.
        self.trio.par_iter_mut().for_each(|case| {
            let bike = case.bicycle;
            case.nonlinear = (!curves.is_empty()).then(|| Nonlinear {
                trims: curves
                    .iter()
                    .filter_map(|c| c.car(&bike).trim_curve(c.v_mps))
                    .collect(),
            });
            for step in &mut case.step_steer {
                step.linear.simulate(&bike);
                let (v, grid, samples) =
                    (step.linear.v_mps, step.linear.grid, step.linear.t_s.len());
                let trim = case.nonlinear.as_ref().and_then(|n| n.at(v));
                step.nonlinear = curves
                    .iter()
                    .find(|c| c.v_mps == v)
                    .map(|c| c.car(&bike).step_steer(v, delta, grid, samples, trim));
            }
        });
        self.simulated = true;
    }

    /// The setup's own car.
    pub fn setup_case(&self) -> Option<&Case> {
        self.trio.iter().find(|c| c.kind == CaseKind::Setup)
    }

    /// The `handling` object of `report --json` (the tangent speeds read from their table).
    pub fn json(&self) -> Json {
        let tangent = Rows::of(&self.tables, k::TANGENT_SPEED_TABLE, NOT_IN_TABLE);
        let setup = self.setup_case();
        let stability = setup.map(|c| c.stability);
        json!({
            "cornering_stiffness_n_per_rad": self.cornering_stiffness_n_per_rad
                .map(|[f, r]| json!({"front": f, "rear": r})),
            "cornering_stiffness_source": if self.stiffness_given { "given" } else { "tyre" },
            "speeds_mps": self.speeds_mps,
            "step_steer_rad": self.step_steer_rad,
            "derivatives": setup.map(|c| c.derivatives.iter().map(derivatives_json).collect::<Vec<_>>()),
            "balance": stability.map(|s| s.balance.name()),
            "k_s2_per_m2": stability.map(|s| s.k_s2_per_m2),
            "understeer_gradient_deg_per_g": stability.map(|s| s.understeer_gradient_deg_per_g),
            "v_char_mps": stability.and_then(|s| s.v_char_mps),
            "v_crit_mps": stability.and_then(|s| s.v_crit_mps),
            "nsp_fraction": stability.map(|s| s.nsp_fraction),
            "static_margin": stability.map(|s| s.static_margin),
            "tangent_speed": tangent.all().iter().map(|row| {
                Json::Object(table_json::renamed(tangent, row, &[
                    ("case", k::CASE),
                    ("formula_mps", k::V_FORMULA_MPS),
                    ("simulated_linear_mps", k::V_SIM_LINEAR_MPS),
                    ("simulated_nonlinear_mps", k::V_SIM_NONLINEAR_MPS),
                    ("radius_m", k::RADIUS_M),
                    ("ramp_mps2", k::RAMP_MPS2),
                ]))
            }).collect::<Vec<_>>(),
            "step_steer": self.trio.iter().flat_map(|c| c.step_steer.iter().map(move |s| {
                let closed = &s.linear.closed_form;
                json!({
                    "case": c.kind.name(),
                    "v_mps": s.linear.v_mps,
                    "form": closed.form.name(),
                    "wn_rad_per_s": closed.wn_rad_per_s,
                    "zeta": closed.zeta,
                    "r_ss_rad_per_s": closed.r_ss_rad_per_s,
                    "overshoot_fraction": s.linear.metrics.overshoot_fraction,
                    "rise_time_s": s.linear.metrics.rise_time_s,
                    "settling_time_s": s.linear.metrics.settling_time_s,
                    "nonlinear": s.nonlinear.as_ref().map(|n| {
                        let mut j = metrics_json(&n.metrics);
                        j["r_ss_rad_per_s"] = json!(n.r_ss_rad_per_s);
                        j["spun"] = json!(n.spun);
                        j
                    }),
                })
            })).collect::<Vec<_>>(),
            "cases": self.trio.iter().map(case_json).collect::<Vec<_>>(),
            "simulated": self.simulated,
            "unavailable": self.unavailable,
        })
    }
}

/// A case with its speed-independent figures and derivatives (no response series).
fn linear_case(
    kind: CaseKind,
    bike: &Bicycle,
    speeds: &[f64],
    inputs: &HandlingInputs,
) -> Option<Case> {
    let stability = Stability::of(bike)?;
    Some(Case {
        kind,
        bicycle: *bike,
        stability,
        derivatives: speeds.iter().map(|&v| bike.derivatives(v)).collect(),
        responses: responses(bike, stability.k_s2_per_m2),
        step_steer: speeds
            .iter()
            .filter_map(|&v| StepSteer::closed(bike, v, inputs.step_steer_rad))
            .map(|linear| StepCase {
                linear,
                nonlinear: None,
            })
            .collect(),
        tangent: TangentSpeed {
            formula_mps: tangent::formula(bike),
            radius_m: None,
            ramp_mps2: None,
            simulated_linear_mps: None,
            simulated_nonlinear_mps: None,
        },
        nonlinear: None,
    })
}

fn derivatives_json(d: &Derivatives) -> Json {
    let mut j = json!({ "v_mps": d.v_mps });
    for (describe, value) in DESCRIBE.iter().zip(d.values()) {
        j[describe.key] = json!(value);
    }
    j
}

fn metrics_json(m: &Metrics) -> Json {
    json!({
        "overshoot_fraction": m.overshoot_fraction,
        "rise_time_s": m.rise_time_s,
        "settling_time_s": m.settling_time_s,
    })
}

fn case_json(c: &Case) -> Json {
    let s = &c.stability;
    let b = &c.bicycle;
    json!({
        "case": c.kind.name(),
        "a_m": b.a_m,
        "b_m": b.b_m,
        "balance": s.balance.name(),
        "k_s2_per_m2": s.k_s2_per_m2,
        "understeer_gradient_deg_per_g": s.understeer_gradient_deg_per_g,
        "v_char_mps": s.v_char_mps,
        "v_crit_mps": s.v_crit_mps,
        "nsp_fraction": s.nsp_fraction,
        "static_margin": s.static_margin,
        "derivatives": c.derivatives.iter().map(derivatives_json).collect::<Vec<_>>(),
        "nonlinear": c.nonlinear.as_ref().map(|n| {
            let lowest = n.lowest_speed();
            json!({
                "lateral_limit_mps2": lowest.map(|t| t.limit_mps2),
                "limited_by": lowest.map(|t| t.limit_axle.name()),
                "stability": n.trims.iter().map(|t| json!({
                    "v_mps": t.v_mps,
                    "lateral_limit_mps2": t.limit_mps2,
                    "limited_by": t.limit_axle.name(),
                    "stability_lost_mps2": t.stability_lost_mps2,
                    "loss": t.loss.map(|l| l.name()),
                })).collect::<Vec<_>>(),
            })
        }),
    })
}
