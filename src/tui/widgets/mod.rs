//! Drawing pieces the screens share: the compact editor and field lines, the chart, text cut
//! to fit.

pub mod editor;
pub mod plot;
pub mod text;
