//! Rendering diagnostics for people (ariadne, byte-indexed spans, optional colour) and for
//! tools (JSON with 1-based lines and character columns). It does no IO: callers print.
//!
//! Both cost time and output linear in the input, whatever the input: text shows at most
//! [`MAX_SHOWN`] diagnostics in full and counts the rest, draws at most [`MAX_LABELS`] labels
//! per diagnostic, and clips a source line longer than [`LONG_LINE`] bytes to a window around
//! its labels; positions come from a [`LineIndex`] built once per file.

use std::borrow::Cow;
use std::fmt;
use std::ops::Range;

use ariadne::{CharSet, Color, Config, IndexType, Label, Report, ReportKind, Source};
use serde_json::{Value, json};

use crate::diagnostic::{Diagnostic, Severity};
use crate::source::{LineIndex, SourceDb};
use crate::span::{FileId, Span};

/// Diagnostics `render_text` shows in full; a count stands for the rest (JSON lists all).
pub const MAX_SHOWN: usize = 50;
/// Labels drawn per diagnostic (the primary and the first secondaries); a note counts the rest.
pub const MAX_LABELS: usize = 8;
/// A source line longer than this many bytes is shown as a window around its labels.
pub const LONG_LINE: usize = 240;
/// Bytes of context shown on each side of a label in a clipped line.
const CONTEXT: usize = 60;
/// A label spanning more lines than this is drawn on its first line only.
const MAX_SPAN_LINES: usize = 12;

/// All diagnostics as ariadne reports, one after another, in the order given: the first
/// [`MAX_SHOWN`] in full, then one line counting the others.
pub fn render_text(db: &SourceDb, diags: &[Diagnostic], color: bool) -> String {
    let mut out = Vec::new();
    let mut cache = DbCache::new(db);
    for diag in diags.iter().take(MAX_SHOWN) {
        let rendered = render_one(&mut cache, diag, color);
        out.extend_from_slice(&rendered);
    }
    let mut text = String::from_utf8_lossy(&out).into_owned();
    if let Some(rest) = diags.get(MAX_SHOWN..).filter(|r| !r.is_empty()) {
        let errors = rest.iter().filter(|d| d.is_error()).count();
        let warnings = rest.len() - errors;
        let mut parts = Vec::new();
        if errors > 0 {
            parts.push(counted(errors, "error"));
        }
        if warnings > 0 {
            parts.push(counted(warnings, "warning"));
        }
        text.push_str(&format!(
            "note: {} more not shown (only the first {MAX_SHOWN} diagnostics are printed in full; `--json` lists every one)\n",
            parts.join(" and ")
        ));
    }
    text
}

fn counted(n: usize, word: &str) -> String {
    format!("{n} {word}{}", if n == 1 { "" } else { "s" })
}

/// All diagnostics as a JSON array of
/// `{file, line, column, end_line, end_column, severity, code, message, hint}`.
pub fn render_json(db: &SourceDb, diags: &[Diagnostic]) -> Value {
    let mut lines = Indexes::default();
    Value::Array(
        diags
            .iter()
            .map(|d| {
                let span = d.primary.span;
                let index = lines.get(db, span.file);
                let (line, column) = index.line_col(span.start as usize);
                let (end_line, end_column) = index.line_col(span.end as usize);
                json!({
                    "file": db.name(span.file),
                    "line": line,
                    "column": column,
                    "end_line": end_line,
                    "end_column": end_column,
                    "severity": d.severity.word(),
                    "code": d.code,
                    "message": d.message,
                    "hint": d.hint,
                })
            })
            .collect(),
    )
}

/// A `LineIndex` per file, built when first needed.
#[derive(Default)]
struct Indexes {
    files: Vec<Option<LineIndex>>,
}

impl Indexes {
    fn get(&mut self, db: &SourceDb, file: FileId) -> &LineIndex {
        let idx = file.0 as usize;
        if self.files.len() <= idx {
            self.files.resize_with(idx + 1, || None);
        }
        let slot = &mut self.files[idx];
        slot.get_or_insert_with(|| LineIndex::new(db.text(file)))
    }
}

/// Where a label is drawn: a real file, or the `k`-th clipped line of the current report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Src {
    File(FileId),
    Clip(usize),
}

/// A clipped line: its text (with `…` where cut) and what is needed to undo the clipping in
/// the snippet header.
struct Clip {
    source: Source<Cow<'static, str>>,
    file: FileId,
    line: usize,
    /// Byte range of the file the window shows.
    window_start: usize,
    window_end: usize,
    /// Bytes of the `…` marker put before the window (0 or 3).
    marker: usize,
}

/// A label ready for ariadne: where, colour, message.
struct Drawn<'m> {
    file: FileId,
    range: Range<usize>,
    color: Color,
    message: &'m str,
}

/// One diagnostic as text: via the real files when every labelled line is short, else via
/// clipped windows of the labelled lines (whose headers are then corrected to the file's
/// line and column).
fn render_one(cache: &mut DbCache<'_>, diag: &Diagnostic, color: bool) -> Vec<u8> {
    let db = cache.db;
    let (kind, main_color) = match diag.severity {
        Severity::Error => (ReportKind::Error, Color::Red),
        Severity::Warning => (ReportKind::Warning, Color::Yellow),
    };
    let mut labels = vec![Drawn {
        file: diag.primary.span.file,
        range: clamp(db, diag.primary.span),
        color: main_color,
        message: diag.primary.message.as_str(),
    }];
    for secondary in diag.secondary.iter().take(MAX_LABELS.saturating_sub(1)) {
        labels.push(Drawn {
            file: secondary.span.file,
            range: clamp(db, secondary.span),
            color: Color::Blue,
            message: secondary.message.as_str(),
        });
    }
    let hidden = diag
        .secondary
        .len()
        .saturating_sub(MAX_LABELS.saturating_sub(1));
    // Long spans are drawn on their first line; long lines make the whole report clipped.
    let mut clipped = false;
    for label in &mut labels {
        let index = cache.index(label.file);
        let first = index.line_of(label.range.start);
        let last = index.line_of(label.range.end.saturating_sub(1).max(label.range.start));
        if last > first + MAX_SPAN_LINES {
            let line_end = index.line_range(first).end;
            label.range.end = line_end.max(label.range.start);
        }
        for line in [first, last.min(first + MAX_SPAN_LINES)] {
            if index.line_range(line).len() > LONG_LINE {
                clipped = true;
            }
        }
    }
    let config = Config::new()
        .with_index_type(IndexType::Byte)
        .with_color(color)
        .with_char_set(CharSet::Unicode);
    cache.clips.clear();
    let mut placed: Vec<(Src, Range<usize>, &Drawn<'_>)> = Vec::new();
    for (i, label) in labels.iter().enumerate() {
        let (src, range) = if clipped {
            cache.clip(label.file, label.range.clone(), i == 0)
        } else {
            (Src::File(label.file), label.range.clone())
        };
        placed.push((src, range, label));
    }
    let Some((primary_src, primary_range, _)) = placed.first() else {
        return Vec::new();
    };
    let mut builder = Report::build(kind, (*primary_src, primary_range.clone()))
        .with_config(config)
        .with_code(diag.code)
        .with_message(&diag.message);
    // Labels in source order: ariadne starts a new snippet whenever a label's line comes
    // before the previous label's, which would split one file into several snippets.
    let mut order: Vec<usize> = (0..placed.len()).collect();
    order.sort_by_key(|&i| {
        placed
            .get(i)
            .map(|(_, _, l)| (l.file, l.range.start, l.range.end))
    });
    for (rank, &i) in order.iter().enumerate() {
        let Some((src, range, drawn)) = placed.get(i) else {
            continue;
        };
        let mut label = Label::new((*src, range.clone()))
            .with_color(drawn.color)
            .with_order(rank as i32);
        if !drawn.message.is_empty() {
            label = label.with_message(drawn.message);
        }
        builder = builder.with_label(label);
    }
    if hidden > 0 {
        builder = builder.with_note(format!(
            "{} more place{} not drawn",
            hidden,
            if hidden == 1 { " is" } else { "s are" }
        ));
    }
    if let Some(hint) = &diag.hint {
        builder = builder.with_help(hint);
    }
    let mut out = Vec::new();
    // Writing into a Vec cannot fail; a failure would only lose this one report.
    if builder.finish().write(&mut *cache, &mut out).is_err() {
        return format!(
            "{}[{}]: {}\n",
            diag.severity.word(),
            diag.code,
            diag.message
        )
        .into_bytes();
    }
    if clipped {
        out = cache.fix_headers(out);
    }
    out
}

/// A span clamped into its file's text and onto character boundaries, as ariadne wants it.
fn clamp(db: &SourceDb, span: Span) -> Range<usize> {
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
    start..end
}

/// An ariadne cache over the `SourceDb` (each file's `Source` and `LineIndex` built once), plus
/// the clipped lines of the report being drawn.
struct DbCache<'db> {
    db: &'db SourceDb,
    sources: Vec<Option<Source<Cow<'db, str>>>>,
    indexes: Indexes,
    clips: Vec<Clip>,
}

/// Display names of clipped lines: a marker that cannot occur in a file name, replaced in
/// the output by the real `file:line:column`.
const MARK: char = '\u{1}';

impl<'db> DbCache<'db> {
    fn new(db: &'db SourceDb) -> DbCache<'db> {
        DbCache {
            db,
            sources: Vec::new(),
            indexes: Indexes::default(),
            clips: Vec::new(),
        }
    }

    fn index(&mut self, file: FileId) -> &LineIndex {
        self.indexes.get(self.db, file)
    }

    /// The clipped line holding `range` (made on first use within this report), and `range`
    /// within it. A label reaching past the window is cut at the window's end. Only the
    /// primary label's window has context before it: ariadne locates every other snippet by
    /// its first label's *character* offset read as a byte offset, which is right only when
    /// the label starts its snippet.
    fn clip(&mut self, file: FileId, range: Range<usize>, primary: bool) -> (Src, Range<usize>) {
        let text = self.db.text(file);
        let index = self.indexes.get(self.db, file);
        let line = index.line_of(range.start);
        let bounds = index.line_range(line);
        let found = self.clips.iter().position(|c| {
            primary
                && c.file == file
                && c.line == line
                && (c.window_start..c.window_end.max(c.window_start + 1)).contains(&range.start)
        });
        let k = match found {
            Some(k) => k,
            None => {
                let boundary = |mut at: usize| {
                    at = at.clamp(bounds.start, bounds.end);
                    while !text.is_char_boundary(at) {
                        at -= 1;
                    }
                    at
                };
                let before = if primary { CONTEXT } else { 0 };
                let start = boundary(range.start.saturating_sub(before));
                let end = boundary(range.start.saturating_add(LONG_LINE - CONTEXT));
                let marker = if primary && start > bounds.start {
                    "…"
                } else {
                    ""
                };
                let tail = if end < bounds.end { "…" } else { "" };
                let window = text.get(start..end).unwrap_or("");
                let shown = format!("{marker}{window}{tail}");
                self.clips.push(Clip {
                    source: Source::from(Cow::Owned(shown)).with_display_line_offset(line),
                    file,
                    line,
                    window_start: start,
                    window_end: end,
                    marker: marker.len(),
                });
                self.clips.len() - 1
            }
        };
        let Some(clip) = self.clips.get(k) else {
            return (Src::File(file), range);
        };
        let len = clip.source.text().len();
        let local = |at: usize| {
            let mut at = (at.saturating_sub(clip.window_start) + clip.marker).min(len);
            while !clip.source.text().is_char_boundary(at) {
                at -= 1;
            }
            at
        };
        let start = local(range.start.max(clip.window_start));
        let end = local(range.end).max(start);
        (Src::Clip(k), start..end)
    }

    /// Replaces each clipped snippet's header `MARK k MARK:LINE:COL` by `FILE:LINE:COL` with
    /// the column counted in the file, not in the window.
    fn fix_headers(&mut self, out: Vec<u8>) -> Vec<u8> {
        let text = String::from_utf8_lossy(&out).into_owned();
        let mut fixed = String::with_capacity(text.len());
        let mut rest = text.as_str();
        while let Some(at) = rest.find(MARK) {
            fixed.push_str(rest.get(..at).unwrap_or(""));
            let after = rest.get(at + MARK.len_utf8()..).unwrap_or("");
            let Some(close) = after.find(MARK) else {
                rest = after;
                continue;
            };
            let k: usize = after.get(..close).and_then(|s| s.parse().ok()).unwrap_or(0);
            let tail = after.get(close + MARK.len_utf8()..).unwrap_or("");
            // `:LINE:COL` follows the name.
            let digits = |s: &str| s.find(|c: char| !c.is_ascii_digit()).unwrap_or(s.len());
            let line_part = tail.strip_prefix(':').unwrap_or(tail);
            let line_len = digits(line_part);
            let col_part = line_part
                .get(line_len..)
                .and_then(|s| s.strip_prefix(':'))
                .unwrap_or("");
            let col_len = digits(col_part);
            let window_col: usize = col_part
                .get(..col_len)
                .and_then(|s| s.parse().ok())
                .unwrap_or(1);
            match self.clips.get(k) {
                Some(clip) => {
                    let index = self.indexes.get(self.db, clip.file);
                    let line_start = index.line_range(clip.line).start;
                    let marker_chars = usize::from(clip.marker > 0);
                    let column = index.chars_before(clip.window_start)
                        - index.chars_before(line_start)
                        + window_col.saturating_sub(marker_chars);
                    fixed.push_str(&format!(
                        "{}:{}:{}",
                        self.db.name(clip.file),
                        clip.line + 1,
                        column.max(1)
                    ));
                    rest = col_part.get(col_len..).unwrap_or("");
                }
                None => rest = tail,
            }
        }
        fixed.push_str(rest);
        fixed.into_bytes()
    }
}

struct Missing(Src);

impl fmt::Debug for Missing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "no source {:?}", self.0)
    }
}

impl<'db> ariadne::Cache<Src> for DbCache<'db> {
    type Storage = Cow<'db, str>;

    fn fetch(&mut self, id: &Src) -> Result<&Source<Cow<'db, str>>, impl fmt::Debug> {
        match *id {
            Src::File(file) => {
                let idx = file.0 as usize;
                let Some(text) = self.db.get(file).map(|f| f.text.as_str()) else {
                    return Err(Missing(*id));
                };
                if self.sources.len() <= idx {
                    self.sources.resize_with(idx + 1, || None);
                }
                match self.sources.get_mut(idx) {
                    Some(slot) => Ok(slot.get_or_insert_with(|| Source::from(Cow::Borrowed(text)))),
                    None => Err(Missing(*id)),
                }
            }
            Src::Clip(k) => match self.clips.get(k) {
                // The clip's `Cow` is always owned, so it outlives nothing borrowed.
                Some(clip) => Ok(clip_source(&clip.source)),
                None => Err(Missing(*id)),
            },
        }
    }

    fn display<'a>(&self, id: &'a Src) -> Option<impl fmt::Display + 'a> {
        Some(match *id {
            Src::File(file) => self.db.name(file).to_string(),
            Src::Clip(k) => format!("{MARK}{k}{MARK}"),
        })
    }
}

/// A clip's source seen with the cache's storage lifetime (its text is owned).
fn clip_source<'a, 'db>(source: &'a Source<Cow<'static, str>>) -> &'a Source<Cow<'db, str>> {
    source
}
