//! Human-readable numbers and tables for the terminal.

pub(crate) use symdyn_compiler::num;
pub(crate) use symdyn_experiments::csv;

/// The name clap gives a value on the command line (`digital-velocity`, `single-rate`).
pub(crate) fn name(v: impl clap::ValueEnum) -> String {
    v.to_possible_value().map_or_else(String::new, |p| p.get_name().to_owned())
}

/// A row of right-aligned cells.
pub(crate) fn row(cells: impl IntoIterator<Item = String>, width: usize) -> String {
    cells.into_iter().map(|c| format!("{c:>width$}")).collect::<Vec<_>>().join(" ")
}
