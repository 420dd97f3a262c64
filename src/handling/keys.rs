//! The handling tables' ids, column keys and row keys, spelt once: the tables are built with
//! them, and the screens and plots read cells by them. The derivatives' own keys are in
//! [`super::derivatives::DESCRIBE`].

/// Table ids (the CSV file stems and JSON names).
pub const DERIVATIVES_TABLE: &str = "handling_derivatives";
pub const RESPONSES_TABLE: &str = "handling_responses";
pub const STEP_STEER_TABLE: &str = "handling_step_steer";
pub const TANGENT_SPEED_TABLE: &str = "handling_tangent_speed";
pub const TRIM_TABLE: &str = "handling_trim";
pub const ROLL_STUDY_TABLE: &str = "handling_roll_study";

/// Column keys.
pub const CASE: &str = "case";
pub const BALANCE: &str = "balance";
pub const V_MPS: &str = "v_mps";
pub const CF_N_PER_RAD: &str = "cf_n_per_rad";
pub const CR_N_PER_RAD: &str = "cr_n_per_rad";
pub const A_M: &str = "a_m";
pub const K_S2_PER_M2: &str = "k_s2_per_m2";
pub const UNDERSTEER_GRADIENT_DEG_PER_G: &str = "understeer_gradient_deg_per_g";
pub const V_CHAR_MPS: &str = "v_char_mps";
pub const V_CRIT_MPS: &str = "v_crit_mps";
pub const NSP_FRACTION: &str = "nsp_fraction";
pub const STATIC_MARGIN: &str = "static_margin";
pub const FORM: &str = "form";
pub const WN_RAD_PER_S: &str = "wn_rad_per_s";
pub const ZETA: &str = "zeta";
pub const R_SS_RAD_PER_S: &str = "r_ss_rad_per_s";
pub const OVERSHOOT_FRACTION: &str = "overshoot_fraction";
pub const RISE_TIME_S: &str = "rise_time_s";
pub const SETTLING_TIME_S: &str = "settling_time_s";
pub const NONLINEAR_R_SS_RAD_PER_S: &str = "nonlinear_r_ss_rad_per_s";
pub const NONLINEAR_OVERSHOOT_FRACTION: &str = "nonlinear_overshoot_fraction";
pub const NONLINEAR_RISE_TIME_S: &str = "nonlinear_rise_time_s";
pub const NONLINEAR_SETTLING_TIME_S: &str = "nonlinear_settling_time_s";
pub const AY_LIMIT_MPS2: &str = "ay_limit_mps2";
pub const LIMITED_BY: &str = "limited_by";
pub const STABILITY_LOST_MPS2: &str = "stability_lost_mps2";
pub const CURVATURE_GAIN_PER_M_PER_RAD: &str = "curvature_gain_per_m_per_rad";
pub const YAW_RATE_GAIN_PER_S: &str = "yaw_rate_gain_per_s";
pub const LATERAL_ACCEL_GAIN_MPS2_PER_RAD: &str = "lateral_accel_gain_mps2_per_rad";
pub const SIDESLIP_GAIN_RAD_PER_RAD: &str = "sideslip_gain_rad_per_rad";
pub const T_S: &str = "t_s";
pub const R_CLOSED_FORM_RAD_PER_S: &str = "r_closed_form_rad_per_s";
pub const R_RK4_RAD_PER_S: &str = "r_rk4_rad_per_s";
pub const R_OVER_R_SS: &str = "r_over_r_ss";
pub const BETA_RK4_RAD: &str = "beta_rk4_rad";
pub const R_NONLINEAR_RAD_PER_S: &str = "r_nonlinear_rad_per_s";
pub const R_NONLINEAR_OVER_R_SS: &str = "r_nonlinear_over_r_ss";
pub const BETA_NONLINEAR_RAD: &str = "beta_nonlinear_rad";
pub const V_FORMULA_MPS: &str = "v_formula_mps";
pub const V_SIM_LINEAR_MPS: &str = "v_sim_linear_mps";
pub const V_SIM_NONLINEAR_MPS: &str = "v_sim_nonlinear_mps";
pub const LINEAR_DIFFERENCE_PCT: &str = "linear_difference_pct";
pub const NONLINEAR_DIFFERENCE_PCT: &str = "nonlinear_difference_pct";
pub const RADIUS_M: &str = "radius_m";
pub const RAMP_MPS2: &str = "ramp_mps2";
pub const AY_MPS2: &str = "ay_mps2";
pub const AY_G: &str = "ay_g";
pub const ALPHA_FRONT_RAD: &str = "alpha_front_rad";
pub const ALPHA_REAR_RAD: &str = "alpha_rear_rad";
pub const UNDERSTEER_ANGLE_RAD: &str = "understeer_angle_rad";
pub const STEER_RAD: &str = "steer_rad";
pub const SIDESLIP_RAD: &str = "sideslip_rad";
pub const CF_LOCAL_N_PER_RAD: &str = "cf_local_n_per_rad";
pub const CR_LOCAL_N_PER_RAD: &str = "cr_local_n_per_rad";
pub const Y_BETA_LOCAL_N_PER_RAD: &str = "y_beta_local_n_per_rad";
pub const N_BETA_LOCAL_NM_PER_RAD: &str = "n_beta_local_nm_per_rad";
pub const N_R_LOCAL_NMS_PER_RAD: &str = "n_r_local_nms_per_rad";
pub const UNDERSTEER_GRADIENT_LOCAL_DEG_PER_G: &str = "understeer_gradient_local_deg_per_g";
pub const STABLE: &str = "stable";
pub const POINT: &str = "point";
pub const FRONT_SHARE: &str = "front_share";
pub const LATERAL_LIMIT_MPS2: &str = "lateral_limit_mps2";
pub const LATERAL_LIMIT_G: &str = "lateral_limit_g";
pub const FRONT_LIMIT_MPS2: &str = "front_limit_mps2";
pub const FRONT_LIMIT_G: &str = "front_limit_g";
pub const REAR_LIMIT_MPS2: &str = "rear_limit_mps2";
pub const REAR_LIMIT_G: &str = "rear_limit_g";
pub const UNDERSTEER_GRADIENT_1G_DEG_PER_G: &str = "understeer_gradient_1g_deg_per_g";

/// The roll study's `point`: a share of the study, or the setup's own.
pub const STUDY_POINT: &str = "study";
pub const SETUP_POINT: &str = "setup";
