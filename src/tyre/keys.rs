//! The tyre tables' ids, column keys and row keys, spelt once: the tables are built with them,
//! and the plots read cells by them.

/// Table ids (the CSV file stems and JSON names).
pub const COMPARISON_TABLE: &str = "tyre_comparison";
pub const TRANSIENT_TABLE: &str = "tyre_transient";
pub const CLEAT_TABLE: &str = "tyre_cleat";
pub const RING_TABLE: &str = "tyre_ring";
pub const CURVES_TABLE: &str = "tyre_curves";
pub const WARNINGS_TABLE: &str = "tyre_warnings";
pub const DERIVATION_TABLE: &str = "tyre_derivation";
pub const PROPERTY_FILES_TABLE: &str = "tyre_property_files";

/// Column keys.
pub const AXLE: &str = "axle";
pub const LOAD_FACTOR: &str = "load_factor";
pub const FZ_N: &str = "fz_n";
pub const MODEL: &str = "model";
pub const INPUTS: &str = "inputs";
pub const OUTPUTS: &str = "outputs";
pub const COMBINED_SLIP: &str = "combined_slip";
pub const CAMBER: &str = "camber";
pub const PRESSURE: &str = "pressure";
pub const TRANSIENT: &str = "transient";
pub const PEAK_FX_N: &str = "peak_fx_n";
pub const KAPPA_AT_PEAK_FX: &str = "kappa_at_peak_fx";
pub const MU_X: &str = "mu_x";
pub const PEAK_FY_N: &str = "peak_fy_n";
pub const ALPHA_AT_PEAK_FY_DEG: &str = "alpha_at_peak_fy_deg";
pub const MU_Y: &str = "mu_y";
pub const CORNERING_STIFFNESS_N_PER_RAD: &str = "cornering_stiffness_n_per_rad";
pub const SLIP_STIFFNESS_N: &str = "slip_stiffness_n";
pub const PEAK_MZ_NM: &str = "peak_mz_nm";
pub const COST_NS_PER_CALL: &str = "cost_ns_per_call";
pub const SIGMA_KAPPA_M: &str = "sigma_kappa_m";
pub const SIGMA_ALPHA_M: &str = "sigma_alpha_m";
pub const ADVANTAGES: &str = "advantages";
pub const DISADVANTAGES: &str = "disadvantages";
pub const STEP: &str = "step";
pub const STEP_VALUE: &str = "step_value";
pub const SIGMA_M: &str = "sigma_m";
pub const DISTANCE_63_M: &str = "distance_63_m";
pub const S_M: &str = "s_m";
pub const T_S: &str = "t_s";
pub const STEADY_N: &str = "steady_n";
pub const RELAXED_N: &str = "relaxed_n";
pub const SPEED_MPS: &str = "speed_mps";
pub const CONTACT: &str = "contact";
pub const X_M: &str = "x_m";
pub const ROAD_Z_M: &str = "road_z_m";
pub const EFFECTIVE_Z_M: &str = "effective_z_m";
pub const EFFECTIVE_SLOPE_RAD: &str = "effective_slope_rad";
pub const EFFECTIVE_CURVATURE_PER_M: &str = "effective_curvature_per_m";
pub const FX_AXLE_N: &str = "fx_axle_n";
pub const FZ_AXLE_N: &str = "fz_axle_n";
pub const WINDUP_NM: &str = "windup_nm";
pub const FX_CONTACT_N: &str = "fx_contact_n";
pub const FZ_CONTACT_N: &str = "fz_contact_n";
pub const KAPPA_CONTACT: &str = "kappa_contact";
pub const SOURCE: &str = "source";
pub const SWEEP: &str = "sweep";
pub const KAPPA: &str = "kappa";
pub const ALPHA_DEG: &str = "alpha_deg";
pub const FX_N: &str = "fx_n";
pub const FY_N: &str = "fy_n";
pub const MZ_NM: &str = "mz_nm";
pub const MX_NM: &str = "mx_nm";
pub const MY_NM: &str = "my_nm";
pub const PARAMETER: &str = "parameter";
pub const FROM: &str = "from";
pub const FORMAT: &str = "format";
pub const COEFFICIENTS_READ: &str = "coefficients_read";
pub const DEFAULTED: &str = "defaulted";
pub const MF_CLIPPING: &str = "mf_clipping";

/// The curves' sweeps (`sweep`): the slip angle, the slip ratio, the slip ratio at fixed slip
/// angles.
pub const ALPHA_SWEEP: &str = "alpha";
pub const KAPPA_SWEEP: &str = "kappa";
pub const FRICTION_CIRCLE_SWEEP: &str = "friction_circle";

/// The step responses' inputs (`step`).
pub const SLIP_ANGLE_STEP: &str = "slip angle";
pub const SLIP_RATIO_STEP: &str = "slip ratio";

/// The cleat runs' contacts (`contact`).
pub const POINT_CONTACT: &str = "point";
pub const ENVELOPED_CONTACT: &str = "enveloped";
