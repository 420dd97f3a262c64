//! The integration tests, as one test binary: each module is one test file, all linked once
//! against the library and the dev-dependencies (a binary per file linked them once each).
//! Tests that read files do so from the package root (cargo's working directory for tests):
//! `tests/fixtures/`, `setups/`, `../shared/`. None sets an environment variable or the working
//! directory, so they can share the one process; a child process gets its settings with
//! `Command::env` (`pty` gives the workbench `NO_COLOR` and `TERM` so). proptest keeps a
//! module's saved failing cases in `tests/proptest-regressions/<module>.txt`, where it looks
//! for a module of a crate rooted at a `main.rs`.

mod common;

mod accel;
mod accel_physics;
mod attack_inputs;
mod baseline;
mod bounded_inputs;
mod cli;
mod compare;
mod csv_conventions;
mod derived_portfolio;
mod determinism;
mod events;
mod events_energy;
mod events_points;
mod files_guarded;
mod handling_car;
mod handling_closed_forms;
mod handling_nonlinear;
mod handling_setups;
mod handling_tangent;
mod handling_tyres;
mod lap;
mod lap_cli;
mod limits;
mod mf61_reference;
mod mf_versions;
mod plot;
mod properties;
mod pty;
mod resources;
mod ride_closed_forms;
mod ride_cross_check;
mod ride_enveloping;
mod ride_optimum;
mod ride_portfolio;
mod save;
mod screen_export;
mod screen_handling;
mod screen_lap;
mod screen_limits;
mod screen_ride;
mod screen_sweep;
mod screen_tyres;
mod setup_validation;
mod sweep;
mod tir_reader;
mod track;
mod tyre_closed_forms;
mod tyre_envelope;
mod tyre_eval;
mod tyre_fiala_brush;
mod tyre_properties;
mod tyre_relaxation;
mod tyre_ring;
mod tyre_setup;
mod tyre_structure;
mod tyre_warnings;
mod workbench;
mod workbench_input;
