//! The car setup: its TOML file format, the field table, validation, load and save.

pub mod choice;
mod document;
pub mod fields;
pub mod files;
mod lines;
mod load;
pub mod model;
pub mod problem;
pub mod rules;
mod save;
mod syntax;
mod write;

pub use fields::{Field, Kind, Value, field, fields};
pub use load::{
    DEFAULT_SETUP_TOML, Override, SetupFile, base_dir_of, builtin, load, load_or_builtin, parse,
};
pub use model::Setup;
pub use problem::{Location, Problem, Problems, SetupError};
pub use save::{SaveError, atomic_write, temp_path};
