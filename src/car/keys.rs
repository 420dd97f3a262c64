//! The limits tables' ids, column keys and row keys, spelt once: the tables are built with
//! them, and the screens, plots and comparisons read cells by them.

/// Table ids (the CSV file stems and JSON names).
pub const SPEED_TABLE: &str = "limits_speed";
pub const GGV_TABLE: &str = "limits_ggv";
pub const SKIDPAD_TABLE: &str = "limits_skidpad";
pub const CAR_TABLE: &str = "limits_car";

/// Column keys of the per-speed, g-g-V and skidpad tables.
pub const SPEED_MPS: &str = "speed_mps";
pub const LATERAL_MAX_G: &str = "lateral_max_g";
pub const LATERAL_LIMITED_BY: &str = "lateral_limited_by";
pub const DRIVE_MAX_G: &str = "drive_max_g";
pub const DRIVE_LIMITED_BY: &str = "drive_limited_by";
pub const BRAKE_MAX_G: &str = "brake_max_g";
pub const BRAKE_LIMITED_BY: &str = "brake_limited_by";
pub const DIRECTION_DEG: &str = "direction_deg";
pub const AX_G: &str = "ax_g";
pub const AY_G: &str = "ay_g";
pub const LIMITED_BY: &str = "limited_by";
pub const LAP: &str = "lap";
pub const TIME_S: &str = "time_s";
pub const LATERAL_G: &str = "lateral_g";
pub const RADIUS_M: &str = "radius_m";

/// The skidpad table's rows (`lap`).
pub const LEFT: &str = "left";
pub const RIGHT: &str = "right";
pub const MEAN: &str = "mean";

/// The car table's rows (`key`).
pub const TOP_SPEED_MPS: &str = "top_speed_mps";
pub const FRONT_ROLL_STIFFNESS_NM_PER_RAD: &str = "front_roll_stiffness_nm_per_rad";
pub const REAR_ROLL_STIFFNESS_NM_PER_RAD: &str = "rear_roll_stiffness_nm_per_rad";
pub const FRONT_ROLL_STIFFNESS_SHARE: &str = "front_roll_stiffness_share";
pub const FRONT_LATERAL_TRANSFER_N_PER_G: &str = "front_lateral_transfer_n_per_g";
pub const REAR_LATERAL_TRANSFER_N_PER_G: &str = "rear_lateral_transfer_n_per_g";
