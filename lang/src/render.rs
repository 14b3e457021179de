//! Rendering diagnostics for people (ariadne, byte-indexed spans, optional colour) and for
//! tools (JSON with 1-based lines and character columns). It does no IO: callers print.

use std::fmt;

use ariadne::{CharSet, Color, Config, IndexType, Label, Report, ReportKind, Source};
use serde_json::{Value, json};

use crate::diagnostic::{Diagnostic, Severity};
use crate::source::SourceDb;
use crate::span::{FileId, Span};

/// All diagnostics as ariadne reports, one after another, in the order given.
pub fn render_text(db: &SourceDb, diags: &[Diagnostic], color: bool) -> String {
    let mut out = Vec::new();
    let mut cache = DbCache::new(db);
    for diag in diags {
        // Writing into a Vec cannot fail; a failure would only lose this one report.
        if report(db, diag, color).write(&mut cache, &mut out).is_err() {
            out.extend_from_slice(
                format!(
                    "{}[{}]: {}\n",
                    severity_word(diag.severity),
                    diag.code,
                    diag.message
                )
                .as_bytes(),
            );
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// All diagnostics as a JSON array of
/// `{file, line, column, end_line, end_column, severity, code, message, hint}`.
pub fn render_json(db: &SourceDb, diags: &[Diagnostic]) -> Value {
    let mut lines = LineIndex::new(db);
    Value::Array(
        diags
            .iter()
            .map(|d| {
                let span = d.primary.span;
                let (line, column) = lines.line_col(span.file, span.start);
                let (end_line, end_column) = lines.line_col(span.file, span.end);
                json!({
                    "file": db.name(span.file),
                    "line": line,
                    "column": column,
                    "end_line": end_line,
                    "end_column": end_column,
                    "severity": severity_word(d.severity),
                    "code": d.code,
                    "message": d.message,
                    "hint": d.hint,
                })
            })
            .collect(),
    )
}

/// `SourceDb::line_col` with each file's line starts computed once, so many diagnostics
/// in a big file cost a binary search each instead of a scan.
struct LineIndex<'db> {
    db: &'db SourceDb,
    starts: Vec<Option<Vec<usize>>>,
}

impl<'db> LineIndex<'db> {
    fn new(db: &'db SourceDb) -> LineIndex<'db> {
        LineIndex {
            db,
            starts: Vec::new(),
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    fn line_col(&mut self, file: FileId, offset: u32) -> (usize, usize) {
        let text = self.db.text(file);
        let idx = file.0 as usize;
        if self.starts.len() <= idx {
            self.starts.resize_with(idx + 1, || None);
        }
        let Some(slot) = self.starts.get_mut(idx) else {
            return self.db.line_col(file, offset);
        };
        let starts = slot.get_or_insert_with(|| crate::compile::line_starts_of(text));
        let mut at = (offset as usize).min(text.len());
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        let line = starts.partition_point(|&start| start <= at);
        let line_start = line
            .checked_sub(1)
            .and_then(|i| starts.get(i))
            .copied()
            .unwrap_or(0);
        let column = text.get(line_start..at).map_or(0, |s| s.chars().count()) + 1;
        (line.max(1), column)
    }
}

fn severity_word(severity: Severity) -> &'static str {
    match severity {
        Severity::Error => "error",
        Severity::Warning => "warning",
    }
}

/// A span clamped into its file's text and onto character boundaries, as ariadne wants it.
fn clamp(db: &SourceDb, span: Span) -> (FileId, std::ops::Range<usize>) {
    let text = db.text(span.file);
    let fix = |mut at: usize| {
        at = at.min(text.len());
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        at
    };
    let start = fix(span.start as usize);
    let end = fix(span.end as usize).max(start);
    (span.file, start..end)
}

fn report<'a>(
    db: &SourceDb,
    diag: &Diagnostic,
    color: bool,
) -> Report<'a, (FileId, std::ops::Range<usize>)> {
    let (kind, main_color) = match diag.severity {
        Severity::Error => (ReportKind::Error, Color::Red),
        Severity::Warning => (ReportKind::Warning, Color::Yellow),
    };
    let config = Config::new()
        .with_index_type(IndexType::Byte)
        .with_color(color)
        .with_char_set(CharSet::Unicode);
    let primary = clamp(db, diag.primary.span);
    let mut builder = Report::build(kind, primary.clone())
        .with_config(config)
        .with_code(diag.code)
        .with_message(&diag.message);
    // Labels in source order: ariadne starts a new snippet whenever a label's line comes
    // before the previous label's, which would split one file into several snippets.
    let mut labels: Vec<(std::ops::Range<usize>, FileId, Color, &str)> = vec![(
        primary.1.clone(),
        primary.0,
        main_color,
        diag.primary.message.as_str(),
    )];
    for secondary in &diag.secondary {
        let (file, range) = clamp(db, secondary.span);
        labels.push((range, file, Color::Blue, secondary.message.as_str()));
    }
    let mut order: Vec<usize> = (0..labels.len()).collect();
    order.sort_by_key(|&i| labels.get(i).map(|(r, f, _, _)| (*f, r.start, r.end)));
    for (rank, &i) in order.iter().enumerate() {
        let Some((range, file, color, message)) = labels.get(i) else {
            continue;
        };
        let mut label = Label::new((*file, range.clone()))
            .with_color(*color)
            .with_order(rank as i32);
        if !message.is_empty() {
            label = label.with_message(message);
        }
        builder = builder.with_label(label);
    }
    if let Some(hint) = &diag.hint {
        builder = builder.with_help(hint);
    }
    builder.finish()
}

/// An ariadne cache over the `SourceDb`, building each `Source` once.
struct DbCache<'db> {
    db: &'db SourceDb,
    sources: Vec<Option<Source<&'db str>>>,
}

impl<'db> DbCache<'db> {
    fn new(db: &'db SourceDb) -> DbCache<'db> {
        DbCache {
            db,
            sources: Vec::new(),
        }
    }
}

struct Missing(FileId);

impl fmt::Debug for Missing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "no source file {}", self.0.0)
    }
}

impl<'db> ariadne::Cache<FileId> for DbCache<'db> {
    type Storage = &'db str;

    fn fetch(&mut self, id: &FileId) -> Result<&Source<&'db str>, impl fmt::Debug> {
        let idx = id.0 as usize;
        let Some(file) = self.db.get(*id) else {
            return Err(Missing(*id));
        };
        if self.sources.len() <= idx {
            self.sources.resize_with(idx + 1, || None);
        }
        match self.sources.get_mut(idx) {
            Some(slot) => Ok(slot.get_or_insert_with(|| Source::from(file.text.as_str()))),
            None => Err(Missing(*id)),
        }
    }

    fn display<'a>(&self, id: &'a FileId) -> Option<impl fmt::Display + 'a> {
        Some(self.db.name(*id).to_string())
    }
}
