//! The set of source texts of one run (user files and preludes), addressed by `FileId`.
//! Holds text only: reading files is the caller's job.

use crate::span::FileId;

/// One source text and the name it is shown under in diagnostics.
#[derive(Clone, Debug)]
pub struct SourceFile {
    /// The name shown in diagnostics (a file path, or e.g. `<std::welding>` for a prelude).
    pub name: String,
    /// The source text.
    pub text: String,
}

/// All texts of a run. `FileId(i)` is the i-th added file.
#[derive(Clone, Debug, Default)]
pub struct SourceDb {
    files: Vec<SourceFile>,
}

impl SourceDb {
    /// An empty set of texts.
    pub fn new() -> SourceDb {
        SourceDb::default()
    }

    /// Add a text under `name`, returning its id.
    pub fn add(&mut self, name: impl Into<String>, text: impl Into<String>) -> FileId {
        self.files.push(SourceFile {
            name: name.into(),
            text: text.into(),
        });
        FileId((self.files.len() - 1) as u32)
    }

    /// The file with id `id`.
    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id.0 as usize)
    }

    /// The name of file `id` (`<unknown>` for an id not in the set).
    pub fn name(&self, id: FileId) -> &str {
        self.get(id).map_or("<unknown>", |f| f.name.as_str())
    }

    /// The text of file `id` (empty for an id not in the set).
    pub fn text(&self, id: FileId) -> &str {
        self.get(id).map_or("", |f| f.text.as_str())
    }

    /// Every file with its id, in the order added.
    pub fn files(&self) -> impl Iterator<Item = (FileId, &SourceFile)> {
        self.files
            .iter()
            .enumerate()
            .map(|(i, f)| (FileId(i as u32), f))
    }

    /// 1-based (line, column) of a byte offset; column counts characters. Scans the text:
    /// for many offsets into one file use a [`LineIndex`].
    pub fn line_col(&self, id: FileId, offset: u32) -> (usize, usize) {
        LineIndex::new(self.text(id)).line_col(offset as usize)
    }
}

/// Lines and character counts of one text, computed once, so that each position costs a
/// binary search and a scan of at most `BLOCK` bytes, whatever the length of its line.
#[derive(Clone, Debug)]
pub struct LineIndex {
    /// Byte offset where each line starts (0, and every byte after a `\n`).
    starts: Vec<usize>,
    /// Characters before each `BLOCK`-byte boundary.
    chars_before_block: Vec<usize>,
    bytes: Vec<u8>,
}

const BLOCK: usize = 256;

impl LineIndex {
    /// Index the lines of `text`.
    pub fn new(text: &str) -> LineIndex {
        let bytes = text.as_bytes();
        let mut chars_before_block = Vec::with_capacity(bytes.len() / BLOCK + 1);
        let mut count = 0;
        for block in bytes.chunks(BLOCK) {
            chars_before_block.push(count);
            count += block.iter().filter(|&&b| !is_continuation(b)).count();
        }
        chars_before_block.push(count);
        LineIndex {
            starts: line_starts_of(text),
            chars_before_block,
            bytes: bytes.to_vec(),
        }
    }

    /// 0-based index of the line holding byte `offset` (clamped to the text).
    pub fn line_of(&self, offset: usize) -> usize {
        self.starts
            .partition_point(|&start| start <= offset.min(self.bytes.len()))
            .saturating_sub(1)
    }

    /// Byte range of line `line` (0-based), without its `\n`.
    pub fn line_range(&self, line: usize) -> std::ops::Range<usize> {
        let start = self.starts.get(line).copied().unwrap_or(self.bytes.len());
        let end = self
            .starts
            .get(line + 1)
            .map_or(self.bytes.len(), |&next| next.saturating_sub(1));
        start..end.max(start)
    }

    /// Characters in `text[..offset]`; an offset inside a character counts that character's
    /// start only.
    pub fn chars_before(&self, offset: usize) -> usize {
        let offset = offset.min(self.bytes.len());
        let block = offset / BLOCK;
        let base = self.chars_before_block.get(block).copied().unwrap_or(0);
        let rest = self.bytes.get(block * BLOCK..offset).unwrap_or(&[]);
        base + rest.iter().filter(|&&b| !is_continuation(b)).count()
    }

    /// 1-based (line, column) of a byte offset; the column counts characters.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let mut offset = offset.min(self.bytes.len());
        while offset > 0 && self.bytes.get(offset).is_some_and(|&b| is_continuation(b)) {
            offset -= 1;
        }
        let line = self.line_of(offset);
        let start = self.starts.get(line).copied().unwrap_or(0);
        let column = self.chars_before(offset) - self.chars_before(start) + 1;
        (line + 1, column)
    }
}

/// A UTF-8 continuation byte (not the start of a character).
fn is_continuation(b: u8) -> bool {
    b & 0xC0 == 0x80
}

/// Where each line of `text` starts.
pub(crate) fn line_starts_of(text: &str) -> Vec<usize> {
    std::iter::once(0)
        .chain(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i + 1),
        )
        .collect()
}
