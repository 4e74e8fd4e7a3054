//! A reader that turns arbitrary bytes into call-sequence decisions, shared
//! by the fuzz targets (`fuzz/`) and the property tests: the same bytes give
//! the same calls in both. Reading past the end yields zeros, so every byte
//! string is a valid program.

/// Decisions drawn from a byte string.
pub struct Bytes<'a> {
    data: &'a [u8],
    at: usize,
}

impl<'a> Bytes<'a> {
    /// Read `data` from its start.
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data, at: 0 }
    }

    /// Whether every byte has been read.
    pub fn is_empty(&self) -> bool {
        self.at >= self.data.len()
    }

    /// The next byte (0 past the end).
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    /// A little-endian u32.
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }

    /// A little-endian u64.
    pub fn u64(&mut self) -> u64 {
        u64::from(self.u32()) | (u64::from(self.u32()) << 32)
    }

    /// A boolean.
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }

    /// A value in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        usize::from(self.u8()) % n.max(1)
    }

    /// A double that is often special: NaN, ±inf, ±0, huge, subnormal, a
    /// value in `[lo, hi]`, or any bit pattern.
    pub fn f64_in(&mut self, lo: f64, hi: f64) -> f64 {
        match self.u8() % 16 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => 0.0,
            4 => -0.0,
            5 => 1e308,
            6 => -1e308,
            7 => 5e-324,
            8 => f64::from_bits(self.u64()),
            _ => lo + (hi - lo) * f64::from(self.u32()) / f64::from(u32::MAX),
        }
    }

    /// A finite double in `[lo, hi]`.
    pub fn finite_in(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * f64::from(self.u32()) / f64::from(u32::MAX)
    }

    /// A short string: a few picked words or raw bytes (lossy UTF-8).
    pub fn text(&mut self, words: &[&str]) -> String {
        match self.u8() % 4 {
            0 => {
                let n = self.below(24);
                let raw: Vec<u8> = (0..n).map(|_| self.u8()).collect();
                String::from_utf8_lossy(&raw).into_owned()
            }
            _ if !words.is_empty() => words[self.below(words.len())].to_string(),
            _ => String::new(),
        }
    }
}
