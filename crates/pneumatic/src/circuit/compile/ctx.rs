//! The validation context: the file name and the helpers that check a field and build the error
//! naming the file, the component and the field.

use crate::error::BuildError;
use crate::table::{MonotoneCubic, TableShapeError};

/// Validation context: the file name and helpers that build errors naming it.
#[derive(Clone, Copy)]
pub(crate) struct Ctx<'a> {
    pub(crate) file: &'a str,
}

/// A pressure given as absolute or gauge, with the names of the two fields.
pub(crate) struct PressureFields<'a> {
    /// Absolute pressure [Pa].
    pub(crate) absolute: Option<f64>,
    /// Gauge pressure [Pa].
    pub(crate) gauge: Option<f64>,
    pub(crate) abs_field: &'a str,
    pub(crate) gauge_field: &'a str,
}

impl Ctx<'_> {
    pub(crate) fn range(
        &self,
        component: &str,
        field: &str,
        value: f64,
        allowed: &str,
    ) -> BuildError {
        BuildError::OutOfRange {
            file: self.file.into(),
            component: component.into(),
            field: field.into(),
            value: format!("{value}").into(),
            allowed: allowed.into(),
        }
    }
    pub(crate) fn missing(&self, component: &str, field: &str, context: &str) -> BuildError {
        BuildError::Missing {
            file: self.file.into(),
            component: component.into(),
            field: field.into(),
            context: context.into(),
        }
    }
    pub(crate) fn conflict(&self, component: &str, fields: &str) -> BuildError {
        BuildError::Conflict {
            file: self.file.into(),
            component: component.into(),
            fields: fields.into(),
        }
    }
    pub(crate) fn table(
        &self,
        component: &str,
        field: &str,
        problem: impl Into<Box<str>>,
    ) -> BuildError {
        BuildError::BadTable {
            file: self.file.into(),
            component: component.into(),
            field: field.into(),
            problem: problem.into(),
        }
    }
    pub(crate) fn topology(&self, component: &str, message: impl Into<Box<str>>) -> BuildError {
        BuildError::Topology {
            file: self.file.into(),
            component: component.into(),
            message: message.into(),
        }
    }

    /// `value` must be finite and satisfy `ok`.
    pub(crate) fn check(
        &self,
        c: &str,
        field: &str,
        value: f64,
        ok: bool,
        allowed: &str,
    ) -> Result<f64, BuildError> {
        if value.is_finite() && ok {
            Ok(value)
        } else {
            Err(self.range(c, field, value, allowed))
        }
    }
    pub(crate) fn positive(&self, c: &str, field: &str, v: f64) -> Result<f64, BuildError> {
        self.check(c, field, v, v > 0.0, "> 0")
    }
    pub(crate) fn non_negative(&self, c: &str, field: &str, v: f64) -> Result<f64, BuildError> {
        self.check(c, field, v, v >= 0.0, ">= 0")
    }
    pub(crate) fn required(
        &self,
        c: &str,
        field: &str,
        v: Option<f64>,
        context: &str,
    ) -> Result<f64, BuildError> {
        v.ok_or_else(|| self.missing(c, field, context))
    }
    /// A field that must be given (`context` says when) and be > 0.
    pub(crate) fn required_positive(
        &self,
        c: &str,
        field: &str,
        v: Option<f64>,
        context: &str,
    ) -> Result<f64, BuildError> {
        self.positive(c, field, self.required(c, field, v, context)?)
    }

    /// An absolute pressure [Pa] given either as absolute (> 0) or as gauge (> −p_a), the two
    /// excluding each other; `None` when neither is given. `ambient_pa` is p_a.
    pub(crate) fn pressure(
        &self,
        c: &str,
        f: PressureFields,
        ambient_pa: f64,
    ) -> Result<Option<f64>, BuildError> {
        let PressureFields {
            absolute,
            gauge,
            abs_field,
            gauge_field,
        } = f;
        Ok(match (absolute, gauge) {
            (Some(_), Some(_)) => {
                return Err(self.conflict(c, &format!("`{abs_field}` and `{gauge_field}`")));
            }
            (Some(p), None) => Some(self.positive(c, abs_field, p)?),
            (None, Some(g)) => Some(
                self.check(
                    c,
                    gauge_field,
                    g,
                    g + ambient_pa > 0.0,
                    "> −p_a (absolute pressure > 0)",
                )? + ambient_pa,
            ),
            (None, None) => None,
        })
    }

    pub(crate) fn table_shape(
        &self,
        c: &str,
        field: &str,
        x: &[f64],
        y: &[f64],
    ) -> Result<MonotoneCubic, BuildError> {
        MonotoneCubic::new(x, y).map_err(|e| {
            self.table(
                c,
                field,
                match e {
                    TableShapeError::TooShort => "needs at least two points".to_string(),
                    TableShapeError::LengthMismatch => {
                        "the two columns have different lengths".to_string()
                    }
                    TableShapeError::NotIncreasing(i) => {
                        format!("abscissae must be strictly increasing (entry {i} is not)")
                    }
                    TableShapeError::NotFinite(i) => format!("entry {i} is not finite"),
                },
            )
        })
    }
}
