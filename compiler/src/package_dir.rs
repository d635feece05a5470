//! Writing a generated crate to disk: a name it can take, whether a directory may be
//! overwritten, and the atomic swap that leaves the old crate in place on failure.

use std::path::{Path, PathBuf};

use crate::MARKER;

/// What is at the place a crate is to be written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// Nothing, an empty directory, or a crate symdyn generated: free to write.
    Free,
    /// Something that is not a directory.
    NotADirectory,
    /// A directory holding something symdyn did not generate (no [`MARKER`] in its
    /// `Cargo.toml`).
    Foreign,
}

/// What is at `out`.
pub fn target(out: &Path) -> Target {
    if !out.exists() {
        return Target::Free;
    }
    if !out.is_dir() {
        return Target::NotADirectory;
    }
    let empty = std::fs::read_dir(out).map(|mut d| d.next().is_none()).unwrap_or(false);
    let generated =
        std::fs::read_to_string(out.join("Cargo.toml")).is_ok_and(|t| t.contains(MARKER));
    if empty || generated { Target::Free } else { Target::Foreign }
}

/// Writes the crate's `files` (paths relative to `out`, contents) into
/// `.NAME.symdyn-partial` beside `out`, and only when every file is
/// written swaps it into place: a failed or interrupted build leaves the earlier crate as it
/// was. Top-level entries of the old directory that the crate does not write (`target/`,
/// `Cargo.lock`, a user's notes) move into the new one; the rest is replaced whole.
/// `fail_after` stops after writing that many files (a test hook: nothing is lost).
pub fn write_crate(
    out: &Path,
    files: &[(String, String)],
    fail_after: Option<usize>,
) -> Result<(), String> {
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let base = out.file_name().map_or_else(|| "crate".into(), |n| n.to_string_lossy().into_owned());
    let partial = parent.join(format!(".{base}.symdyn-partial"));
    let old = parent.join(format!(".{base}.symdyn-old"));
    let io =
        |what: &str, p: &Path, e: std::io::Error| format!("{}: cannot {what}: {e}", p.display());
    for leftover in [&partial, &old] {
        if leftover.exists() {
            std::fs::remove_dir_all(leftover).map_err(|e| io("remove", leftover, e))?;
        }
    }
    std::fs::create_dir_all(&partial).map_err(|e| io("create", &partial, e))?;
    let staged = (|| {
        for (k, (path, contents)) in files.iter().enumerate() {
            if fail_after == Some(k) {
                return Err(format!("build stopped on purpose after {k} files"));
            }
            let file = partial.join(path);
            if let Some(dir) = file.parent() {
                std::fs::create_dir_all(dir).map_err(|e| io("create", dir, e))?;
            }
            std::fs::write(&file, contents).map_err(|e| io("write", &file, e))?;
        }
        Ok(())
    })();
    if let Err(e) = staged {
        let _ = std::fs::remove_dir_all(&partial);
        return Err(e);
    }
    if !out.exists() {
        return std::fs::rename(&partial, out).map_err(|e| io("move the new crate into", out, e));
    }
    // Keep what the crate does not write: move it into the new directory first.
    let written: std::collections::BTreeSet<_> = files
        .iter()
        .filter_map(|(p, _)| Path::new(p).components().next())
        .map(|c| c.as_os_str().to_owned())
        .collect();
    let mut kept = Vec::new();
    let entries = std::fs::read_dir(out).map_err(|e| io("read", out, e))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        if !written.contains(&name) {
            kept.push(name);
        }
    }
    let restore = |moved: &[std::ffi::OsString]| {
        for name in moved {
            let _ = std::fs::rename(partial.join(name), out.join(name));
        }
        let _ = std::fs::remove_dir_all(&partial);
    };
    for (k, name) in kept.iter().enumerate() {
        if let Err(e) = std::fs::rename(out.join(name), partial.join(name)) {
            restore(&kept[..k]);
            return Err(io("keep", &out.join(name), e));
        }
    }
    if let Err(e) = std::fs::rename(out, &old) {
        restore(&kept);
        return Err(io("move aside", out, e));
    }
    if let Err(e) = std::fs::rename(&partial, out) {
        let _ = std::fs::rename(&old, out);
        restore(&kept);
        return Err(io("move the new crate into", out, e));
    }
    std::fs::remove_dir_all(&old).map_err(|e| io("remove the old crate", &old, e))
}

/// Names the generated crate cannot take: Rust keywords and the crates it links with.
const RESERVED: &[&str] = &[
    "as",
    "async",
    "await",
    "break",
    "const",
    "continue",
    "crate",
    "dyn",
    "else",
    "enum",
    "extern",
    "false",
    "fn",
    "for",
    "gen",
    "if",
    "impl",
    "in",
    "let",
    "loop",
    "match",
    "mod",
    "move",
    "mut",
    "pub",
    "ref",
    "return",
    "self",
    "static",
    "struct",
    "super",
    "trait",
    "true",
    "type",
    "unsafe",
    "use",
    "where",
    "while",
    "abstract",
    "become",
    "box",
    "do",
    "final",
    "macro",
    "override",
    "priv",
    "try",
    "typeof",
    "unsized",
    "virtual",
    "yield",
    "std",
    "core",
    "alloc",
    "libm",
    "test",
    "proc_macro",
];

/// Whether `name` can name a generated crate: `[a-z][a-z0-9_]*`, not a Rust keyword and
/// not a crate it links with.
pub fn valid_package_name(name: &str) -> bool {
    crate::valid_name(name) && !RESERVED.contains(&name)
}

#[cfg(test)]
mod tests {
    use super::{Target, target, valid_package_name};

    #[test]
    fn names_and_targets() {
        assert!(valid_package_name("puma560") && valid_package_name("arm_7"));
        for bad in ["type", "std", "core", "Puma", "7dof", ""] {
            assert!(!valid_package_name(bad), "{bad}");
        }
        let dir = std::env::temp_dir().join(format!("symdyn-target-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(target(&dir), Target::Free);
        std::fs::create_dir_all(&dir).unwrap();
        assert_eq!(target(&dir), Target::Free, "empty");
        std::fs::write(dir.join("notes.txt"), "mine").unwrap();
        assert_eq!(target(&dir), Target::Foreign);
        std::fs::write(dir.join("Cargo.toml"), format!("[package]\n{}\n", crate::MARKER)).unwrap();
        assert_eq!(target(&dir), Target::Free, "generated");
        assert_eq!(target(&dir.join("notes.txt")), Target::NotADirectory);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
