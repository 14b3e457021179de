//! "Did you mean …?": the closest candidate to a misspelt name by edit distance
//! (Damerau–Levenshtein, optimal string alignment). Knows nothing of what the names are.

/// The candidate closest to `name`, if one is close enough to be a likely typo:
/// an edit distance of at most a third of the name's length (at least 1), or the same name
/// in another case. Ties go to the earliest candidate, so the answer is deterministic.
pub fn closest<'a, I>(name: &str, candidates: I) -> Option<&'a str>
where
    I: IntoIterator<Item = &'a str>,
{
    let name_chars: Vec<char> = name.chars().collect();
    let limit = (name_chars.len() / 3).max(1);
    let lower = name.to_lowercase();
    let mut scratch = Scratch::default();
    let mut best: Option<(usize, &'a str)> = None;
    for candidate in candidates {
        if candidate == name {
            continue;
        }
        scratch.b.clear();
        scratch.b.extend(candidate.chars());
        // The distance is at least the difference in length: skip hopeless candidates cheaply.
        if scratch.b.len().abs_diff(name_chars.len()) > limit {
            continue;
        }
        let distance = if candidate.to_lowercase() == lower {
            0
        } else {
            scratch.distance(&name_chars)
        };
        if distance <= limit && best.is_none_or(|(d, _)| distance < d) {
            best = Some((distance, candidate));
        }
    }
    best.map(|(_, c)| c)
}

/// Edit distance counting insertions, deletions, substitutions and swaps of neighbours.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let mut scratch = Scratch::default();
    scratch.b.extend(b.chars());
    scratch.distance(&a)
}

/// Buffers reused across candidates: `b` holds the candidate's characters.
#[derive(Default)]
struct Scratch {
    b: Vec<char>,
    two_back: Vec<usize>,
    prev: Vec<usize>,
    cur: Vec<usize>,
}

impl Scratch {
    /// The distance between `a` and `self.b` (optimal string alignment).
    fn distance(&mut self, a: &[char]) -> usize {
        let b = &self.b;
        let width = b.len() + 1;
        self.two_back.clear();
        self.two_back.resize(width, 0);
        self.prev.clear();
        self.prev.extend(0..width);
        self.cur.clear();
        self.cur.resize(width, 0);
        for (i, &ca) in a.iter().enumerate() {
            self.cur[0] = i + 1;
            for (j, &cb) in b.iter().enumerate() {
                let cost = usize::from(ca != cb);
                let mut best = (self.prev[j] + cost)
                    .min(self.prev[j + 1] + 1)
                    .min(self.cur[j] + 1);
                if i > 0 && j > 0 && a.get(i - 1) == Some(&cb) && b.get(j - 1) == Some(&ca) {
                    best = best.min(self.two_back[j - 1] + 1);
                }
                self.cur[j + 1] = best;
            }
            std::mem::swap(&mut self.two_back, &mut self.prev);
            std::mem::swap(&mut self.prev, &mut self.cur);
        }
        self.prev[b.len()]
    }
}

/// The hint text for a suggestion, or a fallback when there is none.
pub fn did_you_mean(found: Option<&str>) -> Option<String> {
    found.map(|name| format!("did you mean `{name}`?"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances() {
        assert_eq!(edit_distance("corner90", "corner90"), 0);
        assert_eq!(edit_distance("coner90", "corner90"), 1);
        assert_eq!(edit_distance("ab", "ba"), 1);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
    }

    #[test]
    fn closest_picks_a_likely_typo_only() {
        let names = ["corner90", "tee", "butt"];
        assert_eq!(closest("coner90", names), Some("corner90"));
        assert_eq!(closest("Tee", names), Some("tee"));
        assert_eq!(closest("weld", names), None);
        assert_eq!(closest("bot", names), None);
    }
}
