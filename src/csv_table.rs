//! Small numeric CSV files (the measured damper table, the measured road profile): one row of
//! numbers a line, fields separated by commas; empty lines and lines starting with `#` are
//! skipped; the first other line may be a header (skipped when its first field is not a
//! number). Every field is a finite number, every row has as many fields as the first. Errors
//! start with the line number; the callers add the file's name and their own checks.

use std::ops::RangeInclusive;
use std::path::Path;

/// One row of numbers and the line (from 1) it was read from.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub line: usize,
    pub values: Vec<f64>,
}

/// The text of `path`; the message names `what` ("the damper table") and the file.
pub fn read_text(path: &Path, what: &str) -> Result<String, String> {
    std::fs::read_to_string(path).map_err(|e| format!("cannot read {what} {}: {e}", path.display()))
}

/// The rows of `text`, each with a number of fields in `fields` (`expected` says which, for
/// the message: "2 fields (velocity, force)").
pub fn rows(text: &str, fields: RangeInclusive<usize>, expected: &str) -> Result<Vec<Row>, String> {
    let mut rows: Vec<Row> = Vec::new();
    let mut first = true;
    for (line, text) in text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())) {
        if text.is_empty() || text.starts_with('#') {
            continue;
        }
        let split: Vec<&str> = text.split(',').map(str::trim).collect();
        if first && split[0].parse::<f64>().is_err() {
            first = false;
            continue;
        }
        first = false;
        let columns = rows.first().map(|r| r.values.len());
        let values = row(&split, &fields, expected, columns).map_err(|e| format!("{line}: {e}"))?;
        rows.push(Row { line, values });
    }
    Ok(rows)
}

/// The numbers of one line's fields.
fn row(
    split: &[&str],
    fields: &RangeInclusive<usize>,
    expected: &str,
    columns: Option<usize>,
) -> Result<Vec<f64>, String> {
    if !fields.contains(&split.len()) {
        return Err(format!("expected {expected}, found {}", split.len()));
    }
    if columns.is_some_and(|c| c != split.len()) {
        return Err("the number of fields changes from the lines before".to_string());
    }
    split
        .iter()
        .map(|field| match field.parse::<f64>() {
            Err(_) => Err(format!("'{field}' is not a number")),
            Ok(v) if !v.is_finite() => Err(format!("'{field}' is not finite")),
            Ok(v) => Ok(v),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skips_comments_blank_lines_and_a_header() {
        let rows = rows("# c\n\nx,y\n1, 2\n  \n3,4e-1\n", 2..=2, "2 fields").unwrap();
        let expected = [
            Row {
                line: 4,
                values: vec![1.0, 2.0],
            },
            Row {
                line: 6,
                values: vec![3.0, 0.4],
            },
        ];
        assert_eq!(rows, expected);
    }

    #[test]
    fn errors_start_with_the_line() {
        for (text, message) in [
            ("1,2\nx,y\n", "2: 'x' is not a number"),
            ("1,2\n3,NaN\n", "2: 'NaN' is not finite"),
            ("1,2\n3\n", "2: expected 2 or 3 fields, found 1"),
            ("1,2\n3,4,5\n", "2: the number of fields changes"),
        ] {
            let err = rows(text, 2..=3, "2 or 3 fields").unwrap_err();
            assert!(err.starts_with(message), "{text:?}: {err}");
        }
        let err = read_text(Path::new("/nonexistent/t.csv"), "the table").unwrap_err();
        assert!(
            err.starts_with("cannot read the table /nonexistent/t.csv: "),
            "{err}"
        );
    }
}
