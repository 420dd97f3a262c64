//! The handling tables: what the screen, `report` and `export` show. Column keys carry their
//! units; a value that does not exist is a missing cell with its reason.

use super::analysis::{Case, Handling};
use super::derivatives::DESCRIBE;
use super::keys as k;
use crate::derived::G;
use crate::table::{Cell, Column, Table};

/// Why a cell is empty.
pub const NOT_SIMULATED: &str = "not simulated";
pub const NO_STEADY_STATE: &str = "no stable steady state at or above V_crit";
pub const NOT_UNDERSTEER: &str = "not understeer";
pub const NOT_OVERSTEER: &str = "not oversteer";
pub const UNSTABLE: &str = "unstable";
pub const NOT_REACHED: &str = "not reached";
pub const NOT_SETTLED: &str = "not settled in the run";
pub const CG_OUTSIDE: &str = "CG not between the axles";
pub const NO_CROSSING: &str = "sideslip did not cross zero in the simulated ramp";
pub const NO_TYRE_CURVE: &str = "no tyre curve";
pub const SPUN: &str = "car spun";
pub const BEYOND_STABLE_TRIM: &str = "steer beyond the stable trim";
pub const STABLE_TO_LIMIT: &str = "stable up to the limit";
pub const NO_STIFFNESS_LEFT: &str = "axle at its peak";
pub const NOT_FINITE: &str = "not finite";

/// Every handling table, in report and export order.
pub fn all(h: &Handling) -> Vec<Table> {
    vec![
        derivatives(h),
        responses(h),
        step_steer(h),
        tangent_speed(h),
        trim(h),
    ]
}

fn number(v: f64) -> Cell {
    Cell::number(v, NOT_FINITE)
}

fn opt(v: Option<f64>, why: &str) -> Cell {
    Cell::optional(v, why)
}

/// A simulated value: its reason when absent, or "not simulated" before the simulations ran.
fn simulated(h: &Handling, v: Option<f64>, why: &str) -> Cell {
    opt(v, if h.simulated { why } else { NOT_SIMULATED })
}

fn table(id: &str, title: &str, columns: Vec<Column>, rows: Vec<Vec<Cell>>) -> Table {
    Table {
        id: id.into(),
        title: title.into(),
        columns,
        rows,
    }
}

/// Per case and analysis speed: the derivatives, the case's stability figures and the step
/// steer's figures (linear and nonlinear), and the nonlinear limit.
fn derivatives(h: &Handling) -> Table {
    let mut columns = vec![
        Column::new(k::CASE, "case", ""),
        Column::new(k::BALANCE, "balance", ""),
        Column::new(k::V_MPS, "V", "m/s"),
    ];
    columns.extend(DESCRIBE.iter().map(|d| {
        Column::new(
            d.key,
            &format!("{} {}, {}", d.symbol, d.name, d.sign),
            d.unit,
        )
    }));
    columns.extend([
        Column::new(k::CF_N_PER_RAD, "C_f front axle", "N/rad"),
        Column::new(k::CR_N_PER_RAD, "C_r rear axle", "N/rad"),
        Column::new(k::A_M, "a, CG to front axle", "m"),
        Column::new(k::K_S2_PER_M2, "K stability factor", "s²/m²"),
        Column::new(
            k::UNDERSTEER_GRADIENT_DEG_PER_G,
            "understeer gradient",
            "deg/g",
        ),
        Column::new(k::V_CHAR_MPS, "V_char", "m/s"),
        Column::new(k::V_CRIT_MPS, "V_crit", "m/s"),
        Column::new(k::NSP_FRACTION, "NSP aft of front axle / l", "-"),
        Column::new(k::STATIC_MARGIN, "static margin", "-"),
        Column::new(k::FORM, "step response", ""),
        Column::new(k::WN_RAD_PER_S, "ω_n", "rad/s"),
        Column::new(k::ZETA, "ζ", "-"),
        Column::new(k::R_SS_RAD_PER_S, "r_ss", "rad/s"),
        Column::new(k::OVERSHOOT_FRACTION, "overshoot", "-"),
        Column::new(k::RISE_TIME_S, "rise 10-90 %", "s"),
        Column::new(k::SETTLING_TIME_S, "settling 2 %", "s"),
        Column::new(k::NONLINEAR_R_SS_RAD_PER_S, "r_ss, tyre curves", "rad/s"),
        Column::new(
            k::NONLINEAR_OVERSHOOT_FRACTION,
            "overshoot, tyre curves",
            "-",
        ),
        Column::new(k::NONLINEAR_RISE_TIME_S, "rise, tyre curves", "s"),
        Column::new(k::NONLINEAR_SETTLING_TIME_S, "settling, tyre curves", "s"),
        Column::new(k::AY_LIMIT_MPS2, "lateral limit", "m/s²"),
        Column::new(k::LIMITED_BY, "limiting axle", ""),
        Column::new(k::STABILITY_LOST_MPS2, "trim unstable from", "m/s²"),
    ]);
    let mut rows = Vec::new();
    for case in &h.trio {
        let s = &case.stability;
        for d in &case.derivatives {
            let mut row = vec![
                Cell::from(case.kind.name()),
                Cell::from(s.balance.name()),
                number(d.v_mps),
            ];
            row.extend(d.values().into_iter().map(number));
            row.extend([
                number(case.bicycle.cf_n_per_rad),
                number(case.bicycle.cr_n_per_rad),
                number(case.bicycle.a_m),
                number(s.k_s2_per_m2),
                number(s.understeer_gradient_deg_per_g),
                opt(s.v_char_mps, NOT_UNDERSTEER),
                opt(s.v_crit_mps, NOT_OVERSTEER),
                number(s.nsp_fraction),
                number(s.static_margin),
            ]);
            row.extend(step_figures(h, case, d.v_mps));
            row.extend(limit_figures(h, case, d.v_mps));
            rows.push(row);
        }
    }
    table(
        k::DERIVATIVES_TABLE,
        "Handling: derivatives and stability",
        columns,
        rows,
    )
}

fn step_figures(h: &Handling, case: &Case, v_mps: f64) -> Vec<Cell> {
    let Some(step) = case.step_at(v_mps) else {
        return vec![
            Cell::Missing {
                missing: UNSTABLE.into()
            };
            11
        ];
    };
    let (closed, m) = (&step.linear.closed_form, &step.linear.metrics);
    let stable = closed.r_ss_rad_per_s.is_some();
    let figure = |v: Option<f64>, why: &str| opt(v, if stable { why } else { UNSTABLE });
    let nonlinear = step.nonlinear.as_ref();
    let nl_why = |why: &str| -> String {
        match nonlinear {
            None if !h.simulated => NOT_SIMULATED.into(),
            None => NO_TYRE_CURVE.into(),
            Some(n) if n.r_ss_rad_per_s.is_none() => BEYOND_STABLE_TRIM.into(),
            Some(n) if n.spun => SPUN.into(),
            Some(_) => why.into(),
        }
    };
    let nl = |f: fn(&super::step_steer::Metrics) -> Option<f64>, why: &str| {
        opt(nonlinear.and_then(|n| f(&n.metrics)), &nl_why(why))
    };
    vec![
        Cell::from(closed.form.name()),
        figure(closed.wn_rad_per_s, UNSTABLE),
        figure(closed.zeta, UNSTABLE),
        figure(closed.r_ss_rad_per_s, UNSTABLE),
        figure(m.overshoot_fraction, UNSTABLE),
        figure(m.rise_time_s, NOT_REACHED),
        figure(m.settling_time_s, NOT_SETTLED),
        opt(
            nonlinear.and_then(|n| n.r_ss_rad_per_s),
            &nl_why(BEYOND_STABLE_TRIM),
        ),
        nl(|m| m.overshoot_fraction, BEYOND_STABLE_TRIM),
        nl(|m| m.rise_time_s, NOT_REACHED),
        nl(|m| m.settling_time_s, NOT_SETTLED),
    ]
}

fn limit_figures(h: &Handling, case: &Case, v_mps: f64) -> Vec<Cell> {
    let why = if h.simulated {
        NO_TYRE_CURVE
    } else {
        NOT_SIMULATED
    };
    let Some(n) = &case.nonlinear else {
        return vec![
            Cell::Missing {
                missing: why.into()
            };
            3
        ];
    };
    let Some(t) = n.at(v_mps) else {
        return vec![
            Cell::Missing {
                missing: NO_TYRE_CURVE.into()
            };
            3
        ];
    };
    vec![
        number(t.limit_mps2),
        Cell::from(t.limit_axle.name()),
        opt(t.stability_lost_mps2, STABLE_TO_LIMIT),
    ]
}

/// Steady-state gains against speed.
fn responses(h: &Handling) -> Table {
    let columns = vec![
        Column::new(k::CASE, "case", ""),
        Column::new(k::V_MPS, "V", "m/s"),
        Column::new(k::CURVATURE_GAIN_PER_M_PER_RAD, "(1/R)/δ", "1/(m·rad)"),
        Column::new(k::YAW_RATE_GAIN_PER_S, "r/δ", "1/s"),
        Column::new(k::LATERAL_ACCEL_GAIN_MPS2_PER_RAD, "a_y/δ", "m/s²/rad"),
        Column::new(k::SIDESLIP_GAIN_RAD_PER_RAD, "β/δ", "rad/rad"),
    ];
    let rows = h
        .trio
        .iter()
        .flat_map(|case| {
            case.responses.iter().map(|p| {
                vec![
                    Cell::from(case.kind.name()),
                    number(p.v_mps),
                    opt(p.curvature_per_m_per_rad, NO_STEADY_STATE),
                    opt(p.yaw_rate_per_s, NO_STEADY_STATE),
                    opt(p.lateral_accel_mps2_per_rad, NO_STEADY_STATE),
                    opt(p.sideslip_rad_per_rad, NO_STEADY_STATE),
                ]
            })
        })
        .collect();
    table(
        k::RESPONSES_TABLE,
        "Handling: steady-state gains",
        columns,
        rows,
    )
}

/// Yaw rate against time after the step steer: closed form, RK4, and on the tyre curves.
fn step_steer(h: &Handling) -> Table {
    let columns = vec![
        Column::new(k::CASE, "case", ""),
        Column::new(k::V_MPS, "V", "m/s"),
        Column::new(k::T_S, "t", "s"),
        Column::new(k::R_CLOSED_FORM_RAD_PER_S, "r closed form", "rad/s"),
        Column::new(k::R_RK4_RAD_PER_S, "r RK4", "rad/s"),
        Column::new(k::R_OVER_R_SS, "r/r_ss", "-"),
        Column::new(k::BETA_RK4_RAD, "β RK4", "rad"),
        Column::new(k::R_NONLINEAR_RAD_PER_S, "r tyre curves", "rad/s"),
        Column::new(k::R_NONLINEAR_OVER_R_SS, "r tyre curves / linear r_ss", "-"),
        Column::new(k::BETA_NONLINEAR_RAD, "β tyre curves", "rad"),
    ];
    let mut rows = Vec::new();
    for case in &h.trio {
        for step in &case.step_steer {
            let s = &step.linear;
            let r_ss = s.closed_form.r_ss_rad_per_s;
            let rk4 = s.rk4.as_ref();
            let nl = step.nonlinear.as_ref();
            let nl_why = if nl.is_some_and(|n| n.spun) {
                SPUN
            } else {
                NO_TYRE_CURVE
            };
            for (k, (&t, &r)) in s.t_s.iter().zip(&s.r_closed_form_rad_per_s).enumerate() {
                let r_nl = nl.and_then(|n| n.trace.r_rad_per_s.get(k).copied());
                rows.push(vec![
                    Cell::from(case.kind.name()),
                    number(s.v_mps),
                    number(t),
                    number(r),
                    simulated(
                        h,
                        rk4.and_then(|x| x.r_rad_per_s.get(k).copied()),
                        NOT_FINITE,
                    ),
                    opt(r_ss.map(|r_ss| r / r_ss), UNSTABLE),
                    simulated(h, rk4.and_then(|x| x.beta_rad.get(k).copied()), NOT_FINITE),
                    simulated(h, r_nl, nl_why),
                    simulated(h, r_nl.zip(r_ss).map(|(r, r_ss)| r / r_ss), UNSTABLE),
                    simulated(h, nl.and_then(|n| n.trace.beta_rad.get(k).copied()), nl_why),
                ]);
            }
        }
    }
    table(
        k::STEP_STEER_TABLE,
        "Handling: step-steer yaw rate",
        columns,
        rows,
    )
}

/// Tangent speed per case: formula and the two simulations, with the differences (Table 1).
fn tangent_speed(h: &Handling) -> Table {
    let columns = vec![
        Column::new(k::CASE, "case", ""),
        Column::new(k::A_M, "a, CG to front axle", "m"),
        Column::new(k::V_FORMULA_MPS, "formula", "m/s"),
        Column::new(k::V_SIM_LINEAR_MPS, "simulated, linear", "m/s"),
        Column::new(k::V_SIM_NONLINEAR_MPS, "simulated, tyre curves", "m/s"),
        Column::new(k::LINEAR_DIFFERENCE_PCT, "linear vs formula", "%"),
        Column::new(k::NONLINEAR_DIFFERENCE_PCT, "tyre curves vs formula", "%"),
        Column::new(k::RADIUS_M, "radius", "m"),
        Column::new(k::RAMP_MPS2, "speed ramp", "m/s²"),
    ];
    let rows = h
        .trio
        .iter()
        .map(|case| {
            let t = &case.tangent;
            let pct = |v: Option<f64>| {
                v.zip(t.formula_mps)
                    .map(|(v, formula)| 100.0 * (v - formula) / formula)
            };
            let sim_why = if t.formula_mps.is_some() {
                NO_CROSSING
            } else {
                CG_OUTSIDE
            };
            vec![
                Cell::from(case.kind.name()),
                number(case.bicycle.a_m),
                opt(t.formula_mps, CG_OUTSIDE),
                simulated(h, t.simulated_linear_mps, sim_why),
                simulated(h, t.simulated_nonlinear_mps, sim_why),
                simulated(h, pct(t.simulated_linear_mps), sim_why),
                simulated(h, pct(t.simulated_nonlinear_mps), sim_why),
                simulated(h, t.radius_m, CG_OUTSIDE),
                simulated(h, t.ramp_mps2, CG_OUTSIDE),
            ]
        })
        .collect();
    table(
        k::TANGENT_SPEED_TABLE,
        "Handling: tangent speed",
        columns,
        rows,
    )
}

/// The nonlinear trim against lateral acceleration, per case and speed.
fn trim(h: &Handling) -> Table {
    let columns = vec![
        Column::new(k::CASE, "case", ""),
        Column::new(k::V_MPS, "V", "m/s"),
        Column::new(k::AY_MPS2, "a_y", "m/s²"),
        Column::new(k::AY_G, "a_y", "g"),
        Column::new(k::ALPHA_FRONT_RAD, "α_f", "rad"),
        Column::new(k::ALPHA_REAR_RAD, "α_r", "rad"),
        Column::new(k::UNDERSTEER_ANGLE_RAD, "α_f − α_r", "rad"),
        Column::new(k::STEER_RAD, "δ", "rad"),
        Column::new(k::SIDESLIP_RAD, "β", "rad"),
        Column::new(k::CF_LOCAL_N_PER_RAD, "local C_f", "N/rad"),
        Column::new(k::CR_LOCAL_N_PER_RAD, "local C_r", "N/rad"),
        Column::new(k::Y_BETA_LOCAL_N_PER_RAD, "local Y_β", "N/rad"),
        Column::new(k::N_BETA_LOCAL_NM_PER_RAD, "local N_β", "N·m/rad"),
        Column::new(k::N_R_LOCAL_NMS_PER_RAD, "local N_r", "N·m·s/rad"),
        Column::new(
            k::UNDERSTEER_GRADIENT_LOCAL_DEG_PER_G,
            "local understeer gradient",
            "deg/g",
        ),
        Column::new(k::STABLE, "stable", ""),
    ];
    let mut rows = Vec::new();
    for case in &h.trio {
        let Some(n) = &case.nonlinear else { continue };
        for curve in &n.trims {
            for p in &curve.points {
                let d = &p.derivatives;
                rows.push(vec![
                    Cell::from(case.kind.name()),
                    number(curve.v_mps),
                    number(p.ay_mps2),
                    number(p.ay_mps2 / G),
                    number(p.alpha_front_rad),
                    number(p.alpha_rear_rad),
                    number(p.alpha_front_rad - p.alpha_rear_rad),
                    number(p.steer_rad),
                    number(p.sideslip_rad),
                    number(p.cf_local_n_per_rad),
                    number(p.cr_local_n_per_rad),
                    number(d.y_beta_n_per_rad),
                    number(d.n_beta_nm_per_rad),
                    number(d.n_r_nms_per_rad),
                    opt(p.understeer_gradient_deg_per_g, NO_STIFFNESS_LEFT),
                    Cell::from(if p.stable { "yes" } else { "no" }),
                ]);
            }
        }
    }
    table(
        k::TRIM_TABLE,
        "Handling: trim on the tyre curves",
        columns,
        rows,
    )
}
