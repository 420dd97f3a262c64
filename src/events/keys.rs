//! The events tables' ids, column keys and row keys, spelt once: the tables are built with
//! them, and the screens read cells by them.

/// Table ids (the CSV file stems and JSON names).
pub const EVENTS_TABLE: &str = "events";
pub const TOTAL_TABLE: &str = "events_total";
pub const ENERGY_TABLE: &str = "events_energy";
pub const SENSITIVITY_TABLE: &str = "events_sensitivity";

/// Column keys of the events table.
pub const EVENT: &str = "event";
pub const TIME_S: &str = "time_s";
pub const T_MIN_S: &str = "t_min_s";
pub const T_MAX_S: &str = "t_max_s";
pub const POINTS: &str = "points";
pub const MAX_POINTS: &str = "max_points";
pub const POINTS_LOST: &str = "points_lost";

/// Column keys of the energy table.
pub const PART: &str = "part";
pub const DISTANCE_M: &str = "distance_m";
pub const WHEEL_PROPULSIVE_KWH: &str = "wheel_propulsive_kwh";
pub const WHEEL_BRAKING_KWH: &str = "wheel_braking_kwh";
pub const DRAWN_KWH: &str = "drawn_kwh";
pub const REGENERATED_KWH: &str = "regenerated_kwh";
pub const NET_KWH: &str = "net_kwh";
pub const FUEL_L: &str = "fuel_l";
pub const CO2_KG: &str = "co2_kg";
pub const LAPS: &str = "laps";

/// Column keys of the sensitivity table (beside the key/value table's quantity, value and
/// unit, and `event`).
pub const PARAMETER: &str = "parameter";
pub const STEP: &str = "step";
pub const DT_S_PER_STEP: &str = "dt_s_per_step";
pub const DPOINTS_PER_STEP: &str = "dpoints_per_step";
pub const DENERGY_KWH_PER_STEP: &str = "denergy_kwh_per_step";

/// The events (rows of the events and sensitivity tables; the endurance is also the energy
/// table's row of the whole run).
pub const ACCELERATION: &str = "acceleration";
pub const SKIDPAD: &str = "skidpad";
pub const AUTOCROSS: &str = "autocross";
pub const ENDURANCE: &str = "endurance";
pub const EFFICIENCY: &str = "efficiency";
/// The energy table's other rows (`part`).
pub const FLYING_LAP: &str = "flying lap";
pub const FIRST_LAP: &str = "lap from standstill";
/// The sensitivity table's row of the points total.
pub const TOTAL: &str = "total";
/// The total table's row of the points total.
pub const POINTS_TOTAL: &str = "points_total";
