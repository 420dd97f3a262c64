//! Text for people: user input made safe to print, and numbers made short for messages.

mod number;
mod printable;

pub use number::short_number;
pub use printable::printable;
