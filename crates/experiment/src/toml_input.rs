//! Reading TOML input with errors that give file, line, column and the field's path.

use crate::error::InputError;
use serde::de::DeserializeOwned;
use std::path::Path;

/// Line and column (from 1) of byte `offset` in `text`.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let column = before
        .rsplit_once('\n')
        .map_or(before, |(_, l)| l)
        .chars()
        .count()
        + 1;
    (line, column)
}

fn toml_error(text: &str, file: &Path, e: &toml::de::Error, field: Option<String>) -> InputError {
    let (line, column) = e.span().map_or((1, 1), |s| line_col(text, s.start));
    InputError::Toml {
        file: file.to_path_buf(),
        line,
        column,
        field: field.filter(|f| !f.is_empty() && f != "."),
        message: e.message().trim().to_string(),
    }
}

/// Deserialises `text` (the content of `file`) into `T`, naming the field on error.
pub fn parse<T: DeserializeOwned>(text: &str, file: &Path) -> Result<T, InputError> {
    let de = toml::Deserializer::parse(text).map_err(|e| toml_error(text, file, &e, None))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        // `Spanned<T>` fields appear in the path as a private key: leave it out.
        let path = e
            .path()
            .to_string()
            .replace(".$__serde_spanned_private_value", "");
        toml_error(text, file, e.inner(), Some(path))
    })
}

/// Reads and deserialises `file`; `field` names what referred to it.
pub fn read<T: DeserializeOwned>(file: &Path, field: &str) -> Result<T, InputError> {
    let text = std::fs::read_to_string(file).map_err(|e| InputError::MissingFile {
        path: file.to_path_buf(),
        referenced_from: None,
        field: field.to_string(),
        reason: e.to_string(),
    })?;
    parse(&text, file)
}

/// ` (line L, column C)` of a span, for value errors.
pub fn at(text: &str, span: std::ops::Range<usize>) -> String {
    let (l, c) = line_col(text, span.start);
    format!("line {l}, column {c}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_count_from_one() {
        let t = "a = 1\nbb = 2\n";
        assert_eq!(line_col(t, 0), (1, 1));
        assert_eq!(line_col(t, 6), (2, 1));
        assert_eq!(line_col(t, 11), (2, 6));
    }
}
