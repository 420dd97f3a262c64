//! The car setup: its TOML file format, the field table, validation, load and save.

pub mod choice;
mod document;
pub mod fields;
pub mod files;
mod lines;
mod load;
pub mod model;
pub mod problem;
mod rebase;
pub mod rules;
mod save;
mod syntax;
mod text_form;
mod write;

pub use fields::{Field, Kind, Value, field, fields};
pub use load::{
    DEFAULT_SETUP_TOML, Override, SetupFile, base_dir_of, builtin, load, load_or_builtin, parse,
};
pub use model::Setup;
pub use problem::{Location, Problem, Problems, SetupError};
pub use rebase::rebase_paths;
pub use save::SaveError;
pub use text_form::TextForm;
