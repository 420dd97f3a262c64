//! The ride tables' ids and column keys, spelt once: the tables are built with them, and the
//! screens and plots read cells by them.

/// Table ids (the CSV file stems and JSON names).
pub const METRICS_TABLE: &str = "ride_metrics";
pub const OPTIMA_TABLE: &str = "ride_optima";
pub const RANKING_TABLE: &str = "ride_ranking";
pub const CASES_TABLE: &str = "ride_cases";
pub const TRAVEL_TABLE: &str = "ride_travel";
pub const MODES_TABLE: &str = "ride_modes";
pub const WINNER_TABLE: &str = "ride_winner";
pub const DAMPERS_TABLE: &str = "ride_dampers";
pub const COST_TABLE: &str = "ride_cost";

/// Column keys.
pub const METRIC_KEY: &str = "metric_key";
pub const METRIC: &str = "metric";
pub const RMS_SETUP: &str = "rms_setup";
pub const RMS_THEORY: &str = "rms_theory";
pub const RMS_BEST: &str = "rms_best";
pub const RMS_MIN: &str = "rms_min";
pub const ITERATIONS: &str = "iterations";
pub const EVALUATIONS: &str = "evaluations";
pub const CF_NS_PER_M: &str = "cf_ns_per_m";
pub const CR_NS_PER_M: &str = "cr_ns_per_m";
pub const ZETA_FRONT: &str = "zeta_front";
pub const ZETA_REAR: &str = "zeta_rear";
pub const ON_EDGE: &str = "on_edge";
pub const CF_FROM: &str = "cf_from";
pub const MARKS: &str = "marks";
pub const RANK: &str = "rank";
pub const CASE: &str = "case";
pub const COST: &str = "cost";
pub const MARK: &str = "mark";
pub const CR_FROM: &str = "cr_from";
pub const REAR_PATCH_N: &str = "rear_patch_n";
pub const FRONT_PATCH_N: &str = "front_patch_n";
pub const HEAVE_MPS2: &str = "heave_mps2";
pub const PITCH_RADPS2: &str = "pitch_radps2";
pub const FRONT_TRAVEL_M: &str = "front_travel_m";
pub const REAR_TRAVEL_M: &str = "rear_travel_m";
pub const AXLE: &str = "axle";
pub const RMS_M: &str = "rms_m";
pub const THREE_SIGMA_M: &str = "three_sigma_m";
pub const LARGEST_M: &str = "largest_m";
pub const CLEARANCE_M: &str = "clearance_m";
pub const MARGIN_M: &str = "margin_m";
pub const PASS: &str = "pass";
pub const RUN: &str = "run";
pub const MODE: &str = "mode";
pub const UNDAMPED_F_HZ: &str = "undamped_f_hz";
pub const F_HZ: &str = "f_hz";
pub const ZETA: &str = "zeta";
pub const NOMINAL_ZETA: &str = "nominal_zeta";
pub const F_BEST_HZ: &str = "f_best_hz";
pub const ZETA_BEST: &str = "zeta_best";
pub const RMS: &str = "rms";
pub const NORMALISED: &str = "normalised";
pub const WEIGHT: &str = "weight";
pub const WEIGHTED: &str = "weighted";
pub const CRITICAL_NS_PER_M: &str = "critical_ns_per_m";
pub const SETUP_NS_PER_M: &str = "setup_ns_per_m";
pub const THEORY_NS_PER_M: &str = "theory_ns_per_m";
pub const BEST_NS_PER_M: &str = "best_ns_per_m";
pub const DIFFERENCE_NS_PER_M: &str = "difference_ns_per_m";
pub const DAMPERS: &str = "dampers";
pub const WEIGHTED_RMS: &str = "weighted_rms";

/// The ranking's marks (`mark`): the three lowest costs and the three highest.
pub const BEST_MARK: &str = "best";
pub const WORST_MARK: &str = "worst";
