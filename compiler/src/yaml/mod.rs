//! A YAML document as a tree whose every node knows its line and column.
//!
//! `yaml-rust2`'s event parser gives a position for every event; [`parse`] folds the events
//! into [`Node`]s so that the model decoder can report where each bad value stands.

mod decode;
mod node;

pub(crate) use decode::{Cursor, Fields};
pub(crate) use node::{NodeKind, parse};
