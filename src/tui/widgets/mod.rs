//! Drawing pieces the screens share: the compact editor and field lines, the line against
//! the baseline, the chart, text cut to fit.

pub mod against;
pub mod editor;
pub mod plot;
pub mod text;
