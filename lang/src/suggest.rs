//! "Did you mean …?": the closest candidate to a misspelt name by edit distance
//! (optimal string alignment, computed by `strsim`, already in the tree through clap).
//! What is ours is the policy: how close is close enough, case, ties. Knows nothing of what
//! the names are.

/// The candidate closest to `name`, if one is close enough to be a likely typo:
/// an edit distance of at most a third of the name's length (at least 1), or the same name
/// in another case. Ties go to the earliest candidate, so the answer is deterministic.
pub fn closest<'a, I>(name: &str, candidates: I) -> Option<&'a str>
where
    I: IntoIterator<Item = &'a str>,
{
    let name_len = name.chars().count();
    let limit = (name_len / 3).max(1);
    let lower = name.to_lowercase();
    let mut best: Option<(usize, &'a str)> = None;
    for candidate in candidates {
        if candidate == name {
            continue;
        }
        // The distance is at least the difference in length: skip hopeless candidates cheaply.
        if candidate.chars().count().abs_diff(name_len) > limit {
            continue;
        }
        let distance = if candidate.to_lowercase() == lower {
            0
        } else {
            strsim::osa_distance(name, candidate)
        };
        if distance <= limit && best.is_none_or(|(d, _)| distance < d) {
            best = Some((distance, candidate));
        }
    }
    best.map(|(_, c)| c)
}

/// Edit distance counting insertions, deletions, substitutions and swaps of neighbours
/// (optimal string alignment, from `strsim`).
pub fn edit_distance(a: &str, b: &str) -> usize {
    strsim::osa_distance(a, b)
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
