//! Import errors, each with the line and column of the offending element when known.

use thiserror::Error;
use urdyn_model::ModelError;

/// Position in the URDF text (1-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Position {
    /// Line, from 1.
    pub line: u32,
    /// Column, from 1.
    pub column: u32,
}

impl std::fmt::Display for Position {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}, column {}", self.line, self.column)
    }
}

/// Why a URDF could not be imported.
#[derive(Debug, Error)]
pub enum UrdfError {
    /// The file could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The text is not well-formed XML.
    #[error("malformed XML at {position}: {message}")]
    Xml {
        /// Where.
        position: Position,
        /// What the XML parser said.
        message: String,
    },
    /// The XML is well formed but is not a valid URDF.
    #[error("{position}: {message}")]
    Invalid {
        /// Where.
        position: Position,
        /// What is wrong, naming the element.
        message: String,
    },
    /// The links and joints do not form a valid tree (or a value is unusable).
    #[error("{}{source}", .position.map(|p| format!("{p}: ")).unwrap_or_default())]
    Model {
        /// The element named by the error, where it could be located.
        position: Option<Position>,
        /// The model error.
        source: ModelError,
    },
    /// The input exceeds a stated limit (file size, node count).
    #[error("the URDF is too large: {what} (limit {limit})")]
    TooLarge {
        /// What was found.
        what: String,
        /// The limit.
        limit: String,
    },
    /// The file is not valid text in an encoding urdyn reads (UTF-8, UTF-16 with a byte-order
    /// mark, ISO-8859-1 when declared).
    #[error("cannot read {path}: {message}")]
    Encoding {
        /// The path.
        path: String,
        /// What is wrong, naming the encoding.
        message: String,
    },
}
