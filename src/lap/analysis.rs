//! The lap analysis of a setup: the laps of its event tracks (`events.autocross_track`,
//! `events.endurance_track`) and of the selected track (`--track`, else the autocross
//! track), at `events.lap_resolution_m`, and the endurance over its laps.

use std::sync::Arc;

use super::envelope::GgvTable;
use super::{FirstLap, Lap};
use crate::car::Car;
use crate::setup::Setup;
use crate::table::Table;
use crate::track::TrackShape;

/// A track a setup names, read, or why it could not be (the message names the key).
pub type TrackRef = Result<Arc<TrackShape>, String>;

/// The lap settings of `[events]`.
#[derive(Debug, Clone, PartialEq)]
pub struct LapSettings {
    /// Largest spacing of the lap's points, m.
    pub resolution_m: f64,
    /// The endurance distance, m: the laps are the whole number nearest to it.
    pub endurance_distance_m: f64,
    /// Laps of the endurance, when the setup gives them (they then replace the distance).
    pub endurance_laps: Option<u32>,
}

/// What the lap analysis reads besides the car.
#[derive(Debug, Clone, PartialEq)]
pub struct LapInputs {
    pub settings: LapSettings,
    pub autocross: TrackRef,
    pub endurance: TrackRef,
    /// `--track`'s track, in place of the autocross track for the selected lap.
    pub selected: Option<Arc<TrackShape>>,
}

impl LapInputs {
    pub fn of(setup: &Setup) -> LapInputs {
        let e = &setup.events;
        let attached = |track: &Option<TrackRef>, key: &str| {
            track
                .clone()
                .unwrap_or_else(|| Err(format!("events.{key}: the track file was not read")))
        };
        LapInputs {
            settings: LapSettings {
                resolution_m: e.lap_resolution_m,
                endurance_distance_m: e.endurance_distance_m,
                endurance_laps: e.endurance_laps.map(|n| n.round() as u32),
            },
            autocross: attached(&e.tracks.autocross, "autocross_track"),
            endurance: attached(&e.tracks.endurance, "endurance_track"),
            selected: e.tracks.selected.clone(),
        }
    }
}

/// The endurance: laps of the endurance track in two runs, one per driver with the driver
/// change between (FSAE Rules 2024 D.12.1.3), each run from standstill; the stop for the
/// change is not timed.
#[derive(Debug, Clone, PartialEq)]
pub struct Endurance {
    pub lap: Arc<Lap>,
    pub laps: u32,
    pub runs: u32,
    /// Laps × the lap length, m.
    pub distance_m: f64,
    /// Each run's first lap from standstill, the rest flying, s.
    pub time_s: f64,
}

/// The FS endurance runs (D.12.1.3): two drivers.
pub const ENDURANCE_RUNS: u32 = 2;

impl Endurance {
    /// `laps` laps of the closed `lap` in [`ENDURANCE_RUNS`] runs (fewer when there are fewer
    /// laps), the laps shared as evenly as they go.
    pub fn of(lap: Arc<Lap>, laps: u32) -> Result<Endurance, String> {
        let first = lap.first_lap.as_ref().map(|f: &FirstLap| f.time_s).ok_or_else(|| {
            format!(
                "{} is an open track; the endurance needs a closed one (it ends where it starts)",
                lap.track
            )
        })?;
        let laps = laps.max(1);
        let runs = ENDURANCE_RUNS.min(laps);
        let time_s = (0..runs)
            .map(|r| {
                let in_run = laps / runs + u32::from(r < laps % runs);
                first + f64::from(in_run - 1) * lap.time_s
            })
            .sum();
        Ok(Endurance {
            distance_m: f64::from(laps) * lap.length_m,
            laps,
            runs,
            time_s,
            lap,
        })
    }

    /// The laps the settings ask for on a lap of `length_m`: `endurance_laps`, else the whole
    /// number of laps nearest to the distance (at least one).
    pub fn laps_for(settings: &LapSettings, length_m: f64) -> u32 {
        settings
            .endurance_laps
            .unwrap_or_else(|| ((settings.endurance_distance_m / length_m).round() as u32).max(1))
    }
}

/// The lap analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Laps {
    pub autocross: Result<Arc<Lap>, String>,
    pub endurance: Result<Endurance, String>,
    /// The lap `report` and `export` show: `--track`'s, else the autocross track's.
    pub selected: Result<Arc<Lap>, String>,
    /// `lap_trace`, `lap_sectors`, `lap_corners` (of the selected lap).
    pub tables: Vec<Table>,
}

impl Laps {
    /// The laps of `car` with its envelope `table` on the tracks of `inputs`.
    pub fn of(car: &Car, table: &Result<GgvTable, String>, inputs: &LapInputs) -> Laps {
        let run = |track: &TrackRef| -> Result<Arc<Lap>, String> {
            let shape = track.as_ref().map_err(Clone::clone)?;
            let table = table
                .as_ref()
                .map_err(|e| format!("no g-g-V envelope: {e}"))?;
            let track = shape.track(inputs.settings.resolution_m);
            Lap::run(car, table, &track)
                .map(Arc::new)
                .map_err(|e| format!("{}: {e}", shape.source))
        };
        // The laps are independent of each other: run side by side, the selected lap's
        // tables made while the endurance (the longer of the two) still runs.
        let ((autocross, selected, tables), endurance) = rayon::join(
            || {
                let (autocross, selected) = rayon::join(
                    || run(&inputs.autocross),
                    || {
                        inputs
                            .selected
                            .as_ref()
                            .map(|shape| run(&Ok(Arc::clone(shape))))
                    },
                );
                let selected = selected.unwrap_or_else(|| autocross.clone());
                let tables = Laps::build_tables(&selected);
                (autocross, selected, tables)
            },
            || {
                run(&inputs.endurance).and_then(|lap| {
                    let laps = Endurance::laps_for(&inputs.settings, lap.length_m);
                    Endurance::of(lap, laps).map_err(|e| format!("events.endurance_track: {e}"))
                })
            },
        );
        Laps {
            autocross,
            endurance,
            selected,
            tables,
        }
    }

    /// The laps while the solve's second wave has not run them yet: every lap says so, and
    /// there are no tables yet.
    pub fn solving() -> Laps {
        Laps {
            autocross: Err(LAPS_SOLVING.into()),
            endurance: Err(LAPS_SOLVING.into()),
            selected: Err(LAPS_SOLVING.into()),
            tables: Vec::new(),
        }
    }
}

/// Why a lap is missing in the first wave's results: the second wave solves the laps.
pub const LAPS_SOLVING: &str = "the laps are still being solved";
