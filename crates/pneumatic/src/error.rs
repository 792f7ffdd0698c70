//! Errors of reading and compiling circuit and rig descriptions. Every error names the file, the
//! component and the field, and states the allowed range.

/// A description could not be read or compiled.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BuildError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {message}")]
    Io {
        /// File name.
        file: Box<str>,
        /// Operating-system message.
        message: Box<str>,
    },
    /// TOML syntax or schema error (unknown field, wrong type, unknown model name).
    #[error("{file}: {message}")]
    Parse {
        /// File name.
        file: Box<str>,
        /// Parser message (with line and column).
        message: Box<str>,
    },
    /// A value outside its allowed range.
    #[error(
        "{file}: component `{component}`: field `{field}` = {value} is out of range: {allowed}"
    )]
    OutOfRange {
        /// File name.
        file: Box<str>,
        /// Component name.
        component: Box<str>,
        /// Field name.
        field: Box<str>,
        /// The offending value.
        value: Box<str>,
        /// The allowed range, in words.
        allowed: Box<str>,
    },
    /// A required field is absent.
    #[error("{file}: component `{component}`: field `{field}` is required {context}")]
    Missing {
        /// File name.
        file: Box<str>,
        /// Component name.
        component: Box<str>,
        /// Field name.
        field: Box<str>,
        /// When it is required.
        context: Box<str>,
    },
    /// Two fields that exclude each other are both given.
    #[error(
        "{file}: component `{component}`: fields {fields} exclude each other; give exactly one"
    )]
    Conflict {
        /// File name.
        file: Box<str>,
        /// Component name.
        component: Box<str>,
        /// The conflicting fields.
        fields: Box<str>,
    },
    /// A port refers to a node that does not exist.
    #[error(
        "{file}: component `{component}`: field `{field}` names unknown node `{name}` (known nodes: {known})"
    )]
    UnknownNode {
        /// File name.
        file: Box<str>,
        /// Component name.
        component: Box<str>,
        /// Port field.
        field: Box<str>,
        /// The unknown name.
        name: Box<str>,
        /// The nodes that exist.
        known: Box<str>,
    },
    /// A port refers to a node of the wrong kind (e.g. a levelling valve's chamber port on a source).
    #[error("{file}: component `{component}`: field `{field}` names `{name}`, which is {problem}")]
    WrongNodeKind {
        /// File name.
        file: Box<str>,
        /// Component name.
        component: Box<str>,
        /// Port field.
        field: Box<str>,
        /// Node name.
        name: Box<str>,
        /// What the node is and what the port needs.
        problem: Box<str>,
    },
    /// Two components share a name.
    #[error(
        "{file}: component `{component}`: the name is used twice (component and node names must be unique)"
    )]
    DuplicateName {
        /// File name.
        file: Box<str>,
        /// The duplicated name.
        component: Box<str>,
    },
    /// A flow element connects a node to itself, or two boundary nodes.
    #[error("{file}: component `{component}`: {message}")]
    Topology {
        /// File name.
        file: Box<str>,
        /// Component name.
        component: Box<str>,
        /// What is wrong with the connection.
        message: Box<str>,
    },
    /// A characteristic table is malformed.
    #[error("{file}: component `{component}`: table `{field}`: {problem}")]
    BadTable {
        /// File name.
        file: Box<str>,
        /// Component name.
        component: Box<str>,
        /// Table field.
        field: Box<str>,
        /// What is wrong.
        problem: Box<str>,
    },
}

impl BuildError {
    /// The file the error is about.
    pub fn file(&self) -> &str {
        match self {
            BuildError::Io { file, .. }
            | BuildError::Parse { file, .. }
            | BuildError::OutOfRange { file, .. }
            | BuildError::Missing { file, .. }
            | BuildError::Conflict { file, .. }
            | BuildError::UnknownNode { file, .. }
            | BuildError::WrongNodeKind { file, .. }
            | BuildError::DuplicateName { file, .. }
            | BuildError::Topology { file, .. }
            | BuildError::BadTable { file, .. } => file,
        }
    }

    /// The component the error is about, when there is one.
    pub fn component(&self) -> Option<&str> {
        match self {
            BuildError::Io { .. } | BuildError::Parse { .. } => None,
            BuildError::OutOfRange { component, .. }
            | BuildError::Missing { component, .. }
            | BuildError::Conflict { component, .. }
            | BuildError::UnknownNode { component, .. }
            | BuildError::WrongNodeKind { component, .. }
            | BuildError::DuplicateName { component, .. }
            | BuildError::Topology { component, .. }
            | BuildError::BadTable { component, .. } => Some(component),
        }
    }

    /// The field the error is about, when there is one.
    pub fn field(&self) -> Option<&str> {
        match self {
            BuildError::OutOfRange { field, .. }
            | BuildError::Missing { field, .. }
            | BuildError::UnknownNode { field, .. }
            | BuildError::WrongNodeKind { field, .. }
            | BuildError::BadTable { field, .. } => Some(field),
            _ => None,
        }
    }
}

/// Parses a TOML description (circuit or rig); `file` names it in errors.
pub(crate) fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    file: &str,
) -> Result<T, BuildError> {
    toml::from_str(text).map_err(|e| BuildError::Parse {
        file: file.into(),
        message: e.to_string().into(),
    })
}

/// Reads and parses a TOML description file.
pub(crate) fn read_toml<T: serde::de::DeserializeOwned>(
    path: &std::path::Path,
) -> Result<T, BuildError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| BuildError::Io {
        file: file.as_str().into(),
        message: e.to_string().into(),
    })?;
    parse_toml(&text, &file)
}
