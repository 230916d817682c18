//! What is wrong with a vehicle file, and where: the file, the field, the
//! line and the column.

use std::fmt;
use std::path::{Path, PathBuf};

/// A fault of a vehicle file (or of a file it names).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleError {
    /// The file the fault is in.
    pub file: PathBuf,
    /// The field, as a dotted path (`frame.mass`), when known.
    pub field: Option<String>,
    /// Line and column (1-based), when known.
    pub position: Option<(usize, usize)>,
    /// What is wrong.
    pub message: String,
}

impl VehicleError {
    /// A fault of `file` at byte `offset` of `text` (its line and column
    /// computed from the text).
    pub fn at(file: &Path, text: &str, offset: usize, field: Option<&str>, message: impl Into<String>) -> Self {
        VehicleError {
            file: file.to_path_buf(),
            field: field.map(str::to_owned),
            position: Some(line_column(text, offset)),
            message: message.into(),
        }
    }

    /// A fault of `file` as a whole (or of a field without a position).
    pub fn of(file: &Path, field: Option<&str>, message: impl Into<String>) -> Self {
        VehicleError {
            file: file.to_path_buf(),
            field: field.map(str::to_owned),
            position: None,
            message: message.into(),
        }
    }
}

/// Line and column (1-based, the column in characters) of byte `offset`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..text.floor_char_boundary_compat(offset)];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// `str::floor_char_boundary` for the toolchains this crate supports.
trait FloorCharBoundary {
    fn floor_char_boundary_compat(&self, i: usize) -> usize;
}

impl FloorCharBoundary for str {
    fn floor_char_boundary_compat(&self, mut i: usize) -> usize {
        while i > 0 && !self.is_char_boundary(i) {
            i -= 1;
        }
        i
    }
}

impl fmt::Display for VehicleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some((line, column)) = self.position {
            write!(f, ":{line}:{column}")?;
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "{field}: ")?;
        }
        write!(f, "{}", self.message)
    }
}

impl std::error::Error for VehicleError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_are_one_based_lines_and_columns() {
        let t = "a = 1\nbé = 2\n";
        assert_eq!(line_column(t, 0), (1, 1));
        assert_eq!(line_column(t, 6), (2, 1));
        // after the two-byte é: column 3
        assert_eq!(line_column(t, 9), (2, 3));
        let e = VehicleError::at(Path::new("v.toml"), t, 6, Some("frame.mass"), "negative");
        assert_eq!(e.to_string(), "v.toml:2:1: frame.mass: negative");
    }
}
