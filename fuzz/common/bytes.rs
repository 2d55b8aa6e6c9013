//! The fuzz input read as a stream of small choices (shared by the pipeline targets).

/// The input bytes and a read position; past the end every byte reads as 0.
pub struct Bytes<'a>(pub &'a [u8], pub usize);

impl Bytes<'_> {
    /// The next byte.
    pub fn next(&mut self) -> u8 {
        let b = self.0.get(self.1).copied().unwrap_or(0);
        self.1 += 1;
        b
    }
    /// An integer in `lo..=hi`.
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() as i64) % (hi - lo + 1)
    }
}
