//! The lap tables' ids and column keys, spelt once: the tables are built with them, and the
//! screens and plots read cells by them.

/// Table ids (the CSV file stems and JSON names).
pub const TRACE_TABLE: &str = "lap_trace";
pub const SECTORS_TABLE: &str = "lap_sectors";
pub const CORNERS_TABLE: &str = "lap_corners";

/// Column keys of the trace.
pub const S_M: &str = "s_m";
pub const X_M: &str = "x_m";
pub const Y_M: &str = "y_m";
pub const CURVATURE_PER_M: &str = "curvature_per_m";
pub const V_MPS: &str = "v_mps";
pub const AX_MPS2: &str = "ax_mps2";
pub const AY_MPS2: &str = "ay_mps2";
pub const GEAR: &str = "gear";
pub const RPM: &str = "rpm";
pub const WHEEL_FORCE_N: &str = "wheel_force_n";
pub const WHEEL_POWER_W: &str = "wheel_power_w";
pub const DT_S: &str = "dt_s";
pub const T_S: &str = "t_s";
pub const LIMITED_BY: &str = "limited_by";
pub const LAP: &str = "lap";

/// Column keys of the sectors and corners.
pub const SECTOR: &str = "sector";
pub const START_M: &str = "start_m";
pub const END_M: &str = "end_m";
pub const TIME_S: &str = "time_s";
pub const CORNER: &str = "corner";
pub const DIRECTION: &str = "direction";
pub const APEX_M: &str = "apex_m";
pub const MIN_RADIUS_M: &str = "min_radius_m";
pub const MIN_SPEED_MPS: &str = "min_speed_mps";
