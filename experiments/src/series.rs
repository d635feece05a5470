//! [`Series`]: what a servo experiment returns, samples in columns and a few figures of merit.

/// One figure of merit of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Merit {
    /// Its key (`final_speed`, `minus_3dB`, …): the `--json` summary's.
    pub name: String,
    /// Its value (NaN where the run has none, e.g. no rise time when stiction held).
    pub value: f64,
    /// Its unit, for the table.
    pub unit: &'static str,
}

/// A named run: columns of samples over `x`, and its figures of merit.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// What was run, in a sentence (the figure's caption).
    pub title: String,
    /// The abscissa's name with its unit: `t_s` or `f_Hz`.
    pub x: &'static str,
    /// The other columns' names, each ending in its unit (`q_rad`, `current_A`).
    pub columns: Vec<String>,
    /// The samples: `x` then one value per column.
    pub rows: Vec<Vec<f64>>,
    /// The figures of merit, in the order the table prints them.
    pub summary: Vec<Merit>,
}

impl Series {
    /// The figure of merit called `name`.
    pub fn merit(&self, name: &str) -> Option<f64> {
        self.summary.iter().find(|m| m.name == name).map(|m| m.value)
    }

    /// The column called `name` (the abscissa included) as a vector.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = if name == self.x { 0 } else { 1 + self.columns.iter().position(|c| c == name)? };
        Some(self.rows.iter().map(|r| r[k]).collect())
    }

    /// The samples as CSV, a header row of the column names first.
    pub fn csv(&self) -> String {
        csv(&format!("{},{}", self.x, self.columns.join(",")), &self.rows)
    }
}

/// Rows of numbers as CSV under the header row `head`.
pub fn csv<R: AsRef<[f64]>>(head: &str, rows: &[R]) -> String {
    let mut text = format!("{head}\n");
    for r in rows {
        text += &r.as_ref().iter().map(f64::to_string).collect::<Vec<_>>().join(",");
        text.push('\n');
    }
    text
}

/// Shorthand for a summary entry.
pub(crate) fn merit(name: &str, value: f64, unit: &'static str) -> Merit {
    Merit { name: name.to_string(), value, unit }
}

/// Column names from string literals.
pub(crate) fn columns(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}
