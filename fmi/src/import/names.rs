//! "Did you mean …?" for variable names: the candidates within a small edit distance, best first.

/// A user's text for a message: whole and quoted up to 200 characters, else its first 200 and its
/// length, so that no message grows with what it quotes.
pub fn echo(text: &str) -> String {
    let n = text.chars().count();
    if n <= 200 {
        format!("\"{text}\"")
    } else {
        let head: String = text.chars().take(200).collect();
        format!("\"{head}…\" ({n} characters)")
    }
}

/// Names longer than this get no suggestions: the edit distance is quadratic in the length, and no
/// variable name is that long.
pub const LONGEST_NAME: usize = 200;

/// Up to five names close to `name` (Levenshtein distance ≤ max(2, len/3)), or containing it.
pub fn close_matches<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Vec<String> {
    if name.len() > LONGEST_NAME {
        return Vec::new();
    }
    let limit = (name.chars().count() / 3).max(2);
    let mut scored: Vec<(usize, String)> = candidates
        .filter_map(|c| {
            let d = distance(name, c);
            let contains = c.contains(name)
                || (name.len() > 3 && c.ends_with(name.rsplit('.').next().unwrap_or(name)));
            (d <= limit || contains).then(|| (d, c.to_string()))
        })
        .collect();
    scored.sort();
    scored.into_iter().take(5).map(|(_, c)| c).collect()
}

fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    #[test]
    fn suggests_typos_and_suffixes() {
        let names = ["vehicle.mass", "vehicle.speed", "steering.ratio"];
        assert_eq!(
            super::close_matches("vehicle.mas", names.into_iter()),
            vec!["vehicle.mass"]
        );
        assert_eq!(
            super::close_matches("speed", names.into_iter()),
            vec!["vehicle.speed"]
        );
        assert!(super::close_matches("zzzzzzzz", names.into_iter()).is_empty());
    }
}
