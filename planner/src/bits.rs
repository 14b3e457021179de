//! Fixed-size bitsets and square bit matrices (with a 64×64 block transpose) for the hot loops.
//! Knows nothing of facts or operators: indices are plain `usize`.

/// A set of small integers `0..len` stored as 64-bit words.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Default)]
pub struct BitSet {
    words: Vec<u64>,
}

impl BitSet {
    pub fn new(len: usize) -> BitSet {
        BitSet {
            words: vec![0; len.div_ceil(64)],
        }
    }

    pub fn n_words(&self) -> usize {
        self.words.len()
    }

    pub fn words(&self) -> &[u64] {
        &self.words
    }

    pub fn words_mut(&mut self) -> &mut [u64] {
        &mut self.words
    }

    pub fn contains(&self, i: usize) -> bool {
        self.words
            .get(i / 64)
            .is_some_and(|w| w & (1u64 << (i % 64)) != 0)
    }

    pub fn insert(&mut self, i: usize) {
        if let Some(w) = self.words.get_mut(i / 64) {
            *w |= 1u64 << (i % 64);
        }
    }

    pub fn remove(&mut self, i: usize) {
        if let Some(w) = self.words.get_mut(i / 64) {
            *w &= !(1u64 << (i % 64));
        }
    }

    #[cfg(test)]
    pub fn count(&self) -> usize {
        self.words.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The members in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.words.iter().enumerate().flat_map(|(wi, &w)| {
            let mut w = w;
            std::iter::from_fn(move || {
                if w == 0 {
                    None
                } else {
                    let b = w.trailing_zeros() as usize;
                    w &= w - 1;
                    Some(wi * 64 + b)
                }
            })
        })
    }
}

/// An `n × n` matrix of bits, one `BitSet`-like row of words per index.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BitMatrix {
    row_words: usize,
    words: Vec<u64>,
}

/// `n` zero words, or `None` when the allocator refuses them (never an abort).
pub fn try_zeroed(n: usize) -> Option<Vec<u64>> {
    let mut v: Vec<u64> = Vec::new();
    v.try_reserve_exact(n).ok()?;
    v.resize(n, 0);
    Some(v)
}

impl BitMatrix {
    #[cfg(test)]
    pub fn new(n: usize) -> BitMatrix {
        BitMatrix::try_new(n).unwrap_or(BitMatrix {
            row_words: 0,
            words: Vec::new(),
        })
    }

    /// The empty `n × n` matrix, or `None` when its memory cannot be had.
    pub fn try_new(n: usize) -> Option<BitMatrix> {
        let row_words = n.div_ceil(64);
        let len = row_words.checked_mul(row_words)?.checked_mul(64)?;
        Some(BitMatrix {
            row_words,
            words: try_zeroed(len)?,
        })
    }

    pub fn bytes(&self) -> usize {
        self.words.len() * 8
    }

    pub fn row(&self, i: usize) -> &[u64] {
        let s = i * self.row_words;
        self.words.get(s..s + self.row_words).unwrap_or(&[])
    }

    pub fn row_mut(&mut self, i: usize) -> &mut [u64] {
        let s = i * self.row_words;
        let rw = self.row_words;
        self.words.get_mut(s..s + rw).unwrap_or(&mut [])
    }

    pub fn get(&self, i: usize, j: usize) -> bool {
        self.words
            .get(i * self.row_words + j / 64)
            .is_some_and(|w| w & (1u64 << (j % 64)) != 0)
    }

    pub fn set(&mut self, i: usize, j: usize) {
        if let Some(w) = self.words.get_mut(i * self.row_words + j / 64) {
            *w |= 1u64 << (j % 64);
        }
    }

    /// `base | fresh | freshᵀ` where `base` is symmetric: `fresh` loses its bits already in
    /// `base` first (in place), so only new bits go through the 64×64 block transposes.
    /// `None` when the result's memory cannot be had.
    pub fn symmetric_union(base: &BitMatrix, fresh: &mut BitMatrix) -> Option<BitMatrix> {
        let rw = base.row_words;
        let mut nonzero: Vec<bool> = Vec::new();
        nonzero.try_reserve_exact(rw * rw).ok()?;
        nonzero.resize(rw * rw, false);
        let mut words: Vec<u64> = Vec::new();
        words.try_reserve_exact(base.words.len()).ok()?;
        for (i, (f, s)) in fresh.words.iter_mut().zip(&base.words).enumerate() {
            *f &= !s;
            if *f != 0 {
                nonzero[(i / rw / 64) * rw + i % rw] = true;
            }
            words.push(s | *f);
        }
        let mut out = BitMatrix {
            row_words: rw,
            words,
        };
        let fresh = &fresh.words;
        // Tiles of 8 word-columns so that each source cache line serves 8 blocks.
        let mut block = [0u64; 64];
        for bj0 in (0..rw).step_by(8) {
            for bi in 0..rw {
                for bj in bj0..(bj0 + 8).min(rw) {
                    if !nonzero[bi * rw + bj] {
                        continue;
                    }
                    for (r, slot) in block.iter_mut().enumerate() {
                        *slot = fresh.get((bi * 64 + r) * rw + bj).copied().unwrap_or(0);
                    }
                    transpose64(&mut block);
                    for (c, &w) in block.iter().enumerate() {
                        if let Some(dst) = out.words.get_mut((bj * 64 + c) * rw + bi) {
                            *dst |= w;
                        }
                    }
                }
            }
        }
        Some(out)
    }
}

/// Transposes a 64×64 bit block in place: bit `c` of row `r` moves to bit `r` of row `c`.
fn transpose64(a: &mut [u64; 64]) {
    let mut j = 32usize;
    let mut m: u64 = 0x0000_0000_FFFF_FFFF;
    while j != 0 {
        let mut k = 0usize;
        while k < 64 {
            let t = ((a[k] >> j) ^ a[k + j]) & m;
            a[k] ^= t << j;
            a[k + j] ^= t;
            k = (k + j + 1) & !j;
        }
        j >>= 1;
        m ^= m << j;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn transpose_moves_every_bit() {
        let mut m = BitMatrix::new(130);
        let pairs = [(0, 1), (3, 129), (64, 2), (100, 100), (129, 0)];
        for &(i, j) in &pairs {
            m.set(i, j);
        }
        let Some(s) = BitMatrix::symmetric_union(&BitMatrix::new(130), &mut m) else {
            panic!("130 × 130 bits are there to have");
        };
        for &(i, j) in &pairs {
            assert!(s.get(i, j) && s.get(j, i), "({i},{j})");
        }
        let total: usize = (0..130)
            .map(|i| (0..130).filter(|&j| s.get(i, j)).count())
            .sum();
        assert_eq!(total, 9);
    }

    #[test]
    fn bitset_iterates_in_order() {
        let mut b = BitSet::new(200);
        for i in [199, 0, 64, 63] {
            b.insert(i);
        }
        assert_eq!(b.iter().collect::<Vec<_>>(), vec![0, 63, 64, 199]);
        assert_eq!(b.count(), 4);
        b.remove(64);
        assert!(!b.contains(64) && b.contains(63));
    }
}
