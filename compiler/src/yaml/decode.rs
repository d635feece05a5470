//! Typed reads from the spanned tree, each failing with the file, position and YAML path.

use std::path::Path;

use super::node::{Node, NodeKind};
use crate::angle;
use crate::error::ModelError;

/// A node together with its YAML path and file: everything an error message needs.
#[derive(Clone)]
pub(crate) struct Cursor<'a> {
    pub node: &'a Node,
    path: String,
    file: &'a Path,
}

/// The entries of a mapping whose keys have been checked against a list of allowed names.
pub(crate) struct Fields<'a> {
    map: Cursor<'a>,
    entries: Vec<(&'a str, &'a Node)>,
}

impl<'a> Cursor<'a> {
    pub fn root(node: &'a Node, file: &'a Path) -> Cursor<'a> {
        Cursor { node, path: String::new(), file }
    }

    /// The `i`-th item of this list node, with its path.
    pub fn item(&self, node: &'a Node, i: usize) -> Cursor<'a> {
        Cursor { node, path: index(&self.path, i), file: self.file }
    }

    /// A cursor on another node of the same document with a path of its own.
    pub fn with(&self, node: &'a Node, path: String) -> Cursor<'a> {
        Cursor { node, path, file: self.file }
    }

    pub fn path(&self) -> &str {
        &self.path
    }

    /// An error about this node.
    pub fn error(&self, expected: impl Into<String>, found: impl Into<String>) -> ModelError {
        ModelError::new(self.file, self.path.as_str(), expected, found).at(self.node.span)
    }

    /// A description of what the node holds, for "found …".
    pub fn describe(&self) -> String {
        describe(self.node)
    }

    pub fn is_null(&self) -> bool {
        matches!(&self.node.kind, NodeKind::Scalar { text, quoted: false } if is_null(text))
    }

    /// The node as a mapping with only `allowed` keys.
    pub fn fields(&self, allowed: &[&str]) -> Result<Fields<'a>, ModelError> {
        let NodeKind::Map(entries) = &self.node.kind else {
            return Err(self.error("a mapping", self.describe()));
        };
        let mut out = Vec::with_capacity(entries.len());
        for (key, value) in entries {
            let name = match &key.kind {
                NodeKind::Scalar { text, .. } => text.as_str(),
                _ => {
                    let at = self.with(key, self.path.clone());
                    return Err(at.error("a plain key", at.describe()));
                }
            };
            if !allowed.contains(&name) {
                let at = self.with(key, self.path.clone());
                return Err(at.error(
                    format!("one of the keys {}", list(allowed)),
                    format!("unknown key `{name}`"),
                ));
            }
            out.push((name, value));
        }
        Ok(Fields { map: self.clone(), entries: out })
    }

    /// The node as a list.
    pub fn items(&self) -> Result<&'a [Node], ModelError> {
        match &self.node.kind {
            NodeKind::Seq(items) => Ok(items),
            _ => Err(self.error("a list", self.describe())),
        }
    }

    /// The node as a list of exactly `n` items.
    pub fn items_exact(&self, n: usize) -> Result<&'a [Node], ModelError> {
        let items = self.items()?;
        if items.len() != n {
            return Err(self.error(format!("a list of {n} items"), self.describe()));
        }
        Ok(items)
    }

    /// The node as text: any scalar but null.
    pub fn text(&self) -> Result<&'a str, ModelError> {
        match &self.node.kind {
            NodeKind::Scalar { text, quoted } if *quoted || !is_null(text) => Ok(text),
            _ => Err(self.error("a string", self.describe())),
        }
    }

    /// The node as a finite number. Quoted strings are not numbers.
    pub fn number(&self) -> Result<f64, ModelError> {
        match &self.node.kind {
            NodeKind::Scalar { text, quoted: false } => match parse_number(text) {
                Some(v) if v.is_finite() => Ok(v),
                Some(_) => Err(self.error("a finite number", format!("`{text}`"))),
                None => Err(self.error("a number", self.describe())),
            },
            _ => Err(self.error("a number", self.describe())),
        }
    }

    /// A finite number that is at least zero.
    pub fn non_negative(&self) -> Result<f64, ModelError> {
        let v = self.number()?;
        if v < 0.0 {
            return Err(self.error("a number >= 0", format!("{v}")));
        }
        Ok(v)
    }

    /// A finite number greater than zero.
    pub fn positive(&self) -> Result<f64, ModelError> {
        let v = self.number()?;
        if v <= 0.0 {
            return Err(self.error("a number > 0", format!("{v}")));
        }
        Ok(v)
    }

    /// An angle: a number of radians, or a string `"90 deg"` / `"-pi/2"` / `"3*pi/4"`.
    pub fn angle(&self) -> Result<f64, ModelError> {
        match &self.node.kind {
            NodeKind::Scalar { text, quoted } => {
                if !*quoted && let Some(v) = parse_number(text) {
                    return if v.is_finite() {
                        Ok(v)
                    } else {
                        Err(self.error("a finite angle", format!("`{text}`")))
                    };
                }
                angle::parse(text).ok_or_else(|| {
                    self.error(
                        "an angle: radians, or a string such as \"90 deg\" or \"-pi/2\"",
                        self.describe(),
                    )
                })
            }
            _ => Err(self.error("an angle", self.describe())),
        }
    }

    /// A non-negative integer.
    pub fn count(&self) -> Result<u64, ModelError> {
        match &self.node.kind {
            NodeKind::Scalar { text, quoted: false } => text
                .trim()
                .parse::<u64>()
                .map_err(|_| self.error("a whole number >= 0", self.describe())),
            _ => Err(self.error("a whole number >= 0", self.describe())),
        }
    }
}

impl<'a> Fields<'a> {
    /// The value of `key`, if present and not null.
    pub fn get(&self, key: &str) -> Option<Cursor<'a>> {
        let (_, node) = self.entries.iter().find(|(k, _)| *k == key)?;
        let c = self.map.with(node, join(&self.map.path, key));
        (!c.is_null()).then_some(c)
    }

    /// The value of `key`, or an error at the mapping saying it is missing.
    pub fn require(&self, key: &str) -> Result<Cursor<'a>, ModelError> {
        self.get(key).ok_or_else(|| {
            let present = self.entries.iter().any(|(k, _)| *k == key);
            let found = if present { "null".to_string() } else { "no such key".to_string() };
            ModelError::new(self.map.file, join(&self.map.path, key), "a value (required)", found)
                .at(self.map.node.span)
        })
    }

    /// True when the mapping has `key` (even if null).
    pub fn has(&self, key: &str) -> bool {
        self.entries.iter().any(|(k, _)| *k == key)
    }
}

/// `base` + `.key` (or just `key` at the top).
pub(crate) fn join(base: &str, key: &str) -> String {
    if base.is_empty() { key.to_string() } else { format!("{base}.{key}") }
}

/// `base[i]`.
pub(crate) fn index(base: &str, i: usize) -> String {
    format!("{base}[{i}]")
}

fn list(keys: &[&str]) -> String {
    keys.iter().map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ")
}

fn is_null(text: &str) -> bool {
    matches!(text, "" | "~" | "null" | "Null" | "NULL")
}

/// A YAML number: decimal or scientific (also `1e-3` without a dot), or the YAML 1.2
/// spellings of infinity and NaN (returned as such, so the caller can reject them by name).
fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim();
    match t {
        ".inf" | ".Inf" | ".INF" | "+.inf" | "+.Inf" | "+.INF" => return Some(f64::INFINITY),
        "-.inf" | "-.Inf" | "-.INF" => return Some(f64::NEG_INFINITY),
        ".nan" | ".NaN" | ".NAN" => return Some(f64::NAN),
        _ => {}
    }
    // Rust accepts "inf", "nan", "infinity": report those as non-finite too.
    t.parse::<f64>().ok()
}

fn describe(node: &Node) -> String {
    match &node.kind {
        NodeKind::Scalar { text, quoted } => {
            if !quoted && is_null(text) {
                "null".to_string()
            } else if *quoted {
                format!("the string {text:?}")
            } else {
                format!("`{text}`")
            }
        }
        NodeKind::Seq(items) => match items.len() {
            1 => "a list of 1 item".to_string(),
            n => format!("a list of {n} items"),
        },
        NodeKind::Map(_) => "a mapping".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_parse_as_yaml_writes_them() {
        for (text, value) in [("1e-3", 1e-3), ("200e-6", 200e-6), ("-1.5", -1.5), ("+2", 2.0)] {
            assert_eq!(parse_number(text), Some(value), "{text}");
        }
        assert!(parse_number(".nan").is_some_and(f64::is_nan));
        assert_eq!(parse_number("-.inf"), Some(f64::NEG_INFINITY));
        assert_eq!(parse_number("abc"), None);
    }
}
