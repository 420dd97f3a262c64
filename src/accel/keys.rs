//! The acceleration tables' ids, column keys and row keys, spelt once: the tables are built
//! with them, and the screens and plots read cells by them.

/// Table ids (the CSV file stems and JSON names).
pub const SPLITS_TABLE: &str = "accel_splits";
pub const TRACE_TABLE: &str = "accel_trace";
pub const CG_STUDY_TABLE: &str = "accel_cg_study";
pub const SENSITIVITY_TABLE: &str = "accel_sensitivity";
pub const SLIP_STUDY_TABLE: &str = "accel_slip_study";

/// Column keys of the trace, the CG study (whose times are rows of the splits table too) and
/// the sensitivity table.
pub const T_S: &str = "t_s";
pub const X_M: &str = "x_m";
pub const V_MPS: &str = "v_mps";
pub const A_MPS2: &str = "a_mps2";
pub const GEAR: &str = "gear";
pub const RPM: &str = "rpm";
pub const DRIVE_FORCE_N: &str = "drive_force_n";
pub const FZ_FRONT_N: &str = "fz_front_n";
pub const FZ_REAR_N: &str = "fz_rear_n";
pub const SLIP_RATIO: &str = "slip_ratio";
pub const LIMIT: &str = "limit";
pub const SLIP_RATIO_FRONT: &str = "slip_ratio_front";
pub const SLIP_RATIO_REAR: &str = "slip_ratio_rear";
pub const LAYOUT: &str = "layout";
pub const CG_HEIGHT_M: &str = "cg_height_m";
pub const T_75M_EVENT_S: &str = "t_75m_event_s";
pub const T_75M_S: &str = "t_75m_s";
pub const T_100M_S: &str = "t_100m_s";
pub const LAUNCH_FZ_REAR_N: &str = "launch_fz_rear_n";
pub const LAUNCH_DRIVE_FORCE_N: &str = "launch_drive_force_n";
pub const WHEELIE: &str = "wheelie";
pub const PARAMETER: &str = "parameter";
pub const STEP: &str = "step";
pub const DT_100M_MS_PER_STEP: &str = "dt_100m_ms_per_step";
pub const DT_75M_EVENT_MS_PER_STEP: &str = "dt_75m_event_ms_per_step";
pub const DT_100M_S_PER_UNIT: &str = "dt_100m_s_per_unit";
pub const DERIVED_FROM: &str = "derived_from";

/// The other rows of the splits table (`key`).
pub const T_0_100KMH_S: &str = "t_0_100kmh_s";
pub const V_75M_KMH: &str = "v_75m_kmh";
pub const V_100M_KMH: &str = "v_100m_kmh";
pub const LIMITED_BY_TYRE_FRACTION: &str = "limited_by_tyre_fraction";

/// Rows of the slip study (`key`).
pub const SETUP_TARGET_SLIP: &str = "setup_target_slip";
pub const SETUP_TARGET_SLIP_T_75M_EVENT_S: &str = "setup_target_slip_t_75m_event_s";
pub const BEST_TARGET_SLIP: &str = "best_target_slip";
pub const BEST_TARGET_SLIP_T_75M_EVENT_S: &str = "best_target_slip_t_75m_event_s";
pub const BEST_TARGET_SLIP_T_100M_S: &str = "best_target_slip_t_100m_s";
pub const SETUP_TARGET_SLIP_LOSS_MS: &str = "setup_target_slip_loss_ms";
pub const PEAK_SLIP_T_75M_EVENT_S: &str = "peak_slip_t_75m_event_s";
