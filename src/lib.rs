//! trackside: a terminal workbench for Formula Student vehicle dynamics.
//!
//! Physics (`setup`, `derived`, `solve`, `table`) never touches the terminal; `tui` reads
//! [`solve::Results`] and draws them; `report` and `export` render the same tables as text,
//! JSON and CSV.

pub mod accel;
pub mod assets;
pub mod baseline;
pub mod car;
pub mod cli;
pub mod compare;
pub mod derived;
pub mod events;
pub mod export;
pub mod file_io;
pub mod handling;
pub mod headline;
pub mod lap;
pub mod numeric;
pub mod plot;
pub mod report;
pub mod resources;
pub mod ride;
pub mod setup;
pub mod solve;
pub mod stop;
pub mod sweep;
pub mod table;
pub mod text;
pub mod track;
pub mod tui;
pub mod tyre;
