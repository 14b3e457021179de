//! "Did you mean …?": the closest candidate to a misspelt name by edit distance
//! (Damerau–Levenshtein, optimal string alignment). Knows nothing of what the names are.

/// The candidate closest to `name`, if one is close enough to be a likely typo:
/// an edit distance of at most a third of the name's length (at least 1), or the same name
/// in another case. Ties go to the earliest candidate, so the answer is deterministic.
pub fn closest<'a, I>(name: &str, candidates: I) -> Option<&'a str>
where
    I: IntoIterator<Item = &'a str>,
{
    let limit = (name.chars().count() / 3).max(1);
    let lower = name.to_lowercase();
    let mut best: Option<(usize, &'a str)> = None;
    for candidate in candidates {
        if candidate == name {
            continue;
        }
        let distance = if candidate.to_lowercase() == lower {
            0
        } else {
            edit_distance(name, candidate)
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
    let b: Vec<char> = b.chars().collect();
    let width = b.len() + 1;
    // Three rows: two back (for swaps), previous, current.
    let mut two_back = vec![0usize; width];
    let mut prev: Vec<usize> = (0..width).collect();
    let mut cur = vec![0usize; width];
    for (i, &ca) in a.iter().enumerate() {
        cur[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cost = usize::from(ca != cb);
            let mut best = (prev[j] + cost).min(prev[j + 1] + 1).min(cur[j] + 1);
            if i > 0 && j > 0 && a.get(i - 1) == Some(&cb) && b.get(j - 1) == Some(&ca) {
                best = best.min(two_back[j - 1] + 1);
            }
            cur[j + 1] = best;
        }
        std::mem::swap(&mut two_back, &mut prev);
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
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
