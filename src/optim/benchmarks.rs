//! Benchmark functions for the optimizers: the three of the paper's Table 7
//! (Sphere, Schwefel 2.22, Rosenbrock, 30-D, ranges of Table 6) and three
//! multimodal ones (Rastrigin, Ackley, Griewank), each also **shifted**.
//!
//! The unshifted functions have their optimum at the origin (Rosenbrock at
//! (1, …, 1), and 30-D Rosenbrock is exactly 29 at the origin), where
//! operators that pull toward zero — multiplying a coordinate by N(1, 1) — look
//! better than they search. The shifted form `f(x − o)` (Rosenbrock:
//! `f(x − o + 1)`) moves the optimum to a fixed point `o` inside the box:
//! coordinate k of `o` is `l + (0.1 + 0.8 U_k)(u − l)` with `U_k` the k-th
//! uniform draw of [`Xoshiro256PlusPlus`](rand_xoshiro::Xoshiro256PlusPlus)
//! seeded with `SHIFT_SEED + index` (index 0–5 in the order of
//! [`Function::ALL`]), so the optimum lies in the inner 80 % of every range.
//! Every function has minimum 0.
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698 — Table 6 (ranges), Table 7.
//! * Yao, Liu, Lin (1999), "Evolutionary programming made faster", IEEE TEVC 3(2)
//!   — f1 Sphere, f2 Schwefel 2.22, f5 Rosenbrock, f9 Rastrigin, f10 Ackley, f11 Griewank.
//! * Suganthan et al. (2005), CEC 2005 benchmark — the shifted forms.

use std::fmt;
use std::str::FromStr;

/// Seed of the shift points (see the module docs).
pub const SHIFT_SEED: u64 = 20_241_698;

/// One of the six benchmark functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Function {
    /// Σ x².
    Sphere,
    /// Σ |x| + Π |x|.
    Schwefel222,
    /// Σ 100 (x_{k+1} − x_k²)² + (x_k − 1)².
    Rosenbrock,
    /// 10 d + Σ x² − 10 cos(2π x).
    Rastrigin,
    /// −20 exp(−0.2 √(Σx²/d)) − exp(Σ cos(2πx)/d) + 20 + e.
    Ackley,
    /// 1 + Σ x²/4000 − Π cos(x_k/√k).
    Griewank,
}

impl Function {
    /// All six, in table order.
    pub const ALL: [Function; 6] = [
        Function::Sphere,
        Function::Schwefel222,
        Function::Rosenbrock,
        Function::Rastrigin,
        Function::Ackley,
        Function::Griewank,
    ];

    /// Short name (`sphere`, `schwefel222`, `rosenbrock`, `rastrigin`, `ackley`, `griewank`).
    pub fn name(self) -> &'static str {
        match self {
            Function::Sphere => "sphere",
            Function::Schwefel222 => "schwefel222",
            Function::Rosenbrock => "rosenbrock",
            Function::Rastrigin => "rastrigin",
            Function::Ackley => "ackley",
            Function::Griewank => "griewank",
        }
    }

    /// The symmetric search range [−r, r] (Table 6 for the first three).
    pub fn range(self) -> f64 {
        match self {
            Function::Sphere | Function::Rastrigin => 5.12,
            Function::Schwefel222 => 10.0,
            Function::Rosenbrock => 30.0,
            Function::Ackley => 32.768,
            Function::Griewank => 600.0,
        }
    }

    /// The value at `x` (optimum 0 at the origin; Rosenbrock at 1).
    pub fn eval(self, x: &[f64]) -> f64 {
        match self {
            Function::Sphere => x.iter().map(|v| v * v).sum(),
            Function::Schwefel222 => {
                let s: f64 = x.iter().map(|v| v.abs()).sum();
                let p: f64 = x.iter().map(|v| v.abs()).product();
                s + p
            }
            Function::Rosenbrock => x
                .windows(2)
                .map(|w| {
                    let a = w[1] - w[0] * w[0];
                    let b = w[0] - 1.0;
                    100.0 * a * a + b * b
                })
                .sum(),
            Function::Rastrigin => {
                let tau = 2.0 * std::f64::consts::PI;
                10.0 * x.len() as f64
                    + x.iter()
                        .map(|v| v * v - 10.0 * (tau * v).cos())
                        .sum::<f64>()
            }
            Function::Ackley => {
                let n = x.len() as f64;
                let tau = 2.0 * std::f64::consts::PI;
                let s2: f64 = x.iter().map(|v| v * v).sum::<f64>() / n;
                let sc: f64 = x.iter().map(|v| (tau * v).cos()).sum::<f64>() / n;
                (-20.0 * (-0.2 * s2.sqrt()).exp() - sc.exp() + 20.0 + std::f64::consts::E).max(0.0)
            }
            Function::Griewank => {
                let s: f64 = x.iter().map(|v| v * v).sum::<f64>() / 4000.0;
                let p: f64 = x
                    .iter()
                    .enumerate()
                    .map(|(k, v)| (v / ((k + 1) as f64).sqrt()).cos())
                    .product();
                (1.0 + s - p).max(0.0)
            }
        }
    }

    fn index(self) -> u64 {
        Function::ALL.iter().position(|f| *f == self).unwrap_or(0) as u64
    }

    /// The shift point `o` of the shifted form in dimension `dim`.
    pub fn shift(self, dim: usize) -> Vec<f64> {
        use rand::RngExt;
        let mut rng = crate::rng::rng_from_seed(SHIFT_SEED + self.index());
        let r = self.range();
        (0..dim)
            .map(|_| -r + (0.1 + 0.8 * rng.random::<f64>()) * 2.0 * r)
            .collect()
    }
}

/// A benchmark problem: a function, shifted or not, in a dimension.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// The function.
    pub function: Function,
    /// Whether the optimum is moved to [`Function::shift`].
    pub shifted: bool,
    offset: Vec<f64>,
    buf: Vec<f64>,
}

impl Problem {
    /// The problem in dimension `dim`.
    pub fn new(function: Function, shifted: bool, dim: usize) -> Self {
        let offset = if shifted {
            let mut o = function.shift(dim);
            if function == Function::Rosenbrock {
                // f(x − o + 1): optimum at x = o.
                for v in &mut o {
                    *v -= 1.0;
                }
            }
            o
        } else {
            vec![0.0; dim]
        };
        Problem {
            function,
            shifted,
            offset,
            buf: vec![0.0; dim],
        }
    }

    /// Every problem of the benchmark table: the six functions, then their shifted forms.
    pub fn all(dim: usize) -> Vec<Problem> {
        let mut v: Vec<Problem> = Function::ALL
            .iter()
            .map(|f| Problem::new(*f, false, dim))
            .collect();
        v.extend(Function::ALL.iter().map(|f| Problem::new(*f, true, dim)));
        v
    }

    /// Name: the function's, with `_shifted` appended for the shifted form.
    pub fn name(&self) -> String {
        if self.shifted {
            format!("{}_shifted", self.function.name())
        } else {
            self.function.name().to_string()
        }
    }

    /// The box `[−r, r]^d`.
    ///
    /// # Errors
    /// [`crate::Error::InvalidInput`] when the dimension is zero.
    pub fn bounds(&self) -> crate::Result<super::Bounds> {
        let r = self.function.range();
        super::Bounds::cube(self.offset.len(), -r, r)
    }

    /// Where the minimum 0 is attained.
    pub fn optimum(&self) -> Vec<f64> {
        let base = if self.function == Function::Rosenbrock {
            1.0
        } else {
            0.0
        };
        self.offset.iter().map(|o| o + base).collect()
    }

    /// The value at `x` (no allocation).
    pub fn eval(&mut self, x: &[f64]) -> f64 {
        if !self.shifted {
            return self.function.eval(x);
        }
        for ((b, v), o) in self.buf.iter_mut().zip(x).zip(&self.offset) {
            *b = v - o;
        }
        self.function.eval(&self.buf)
    }
}

impl super::Objective for Problem {
    fn eval(&mut self, x: &[f64]) -> f64 {
        Problem::eval(self, x)
    }
}

impl fmt::Display for Function {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Function {
    type Err = crate::Error;

    fn from_str(s: &str) -> crate::Result<Self> {
        Function::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| crate::Error::input("function", format!("unknown `{s}`")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn optima_are_zero_and_inside_the_box() {
        for mut p in Problem::all(30) {
            let o = p.optimum();
            assert!(p.bounds().unwrap().contains(&o), "{}", p.name());
            assert!(
                p.eval(&o).abs() < 1e-12,
                "{} at optimum: {}",
                p.name(),
                p.eval(&o)
            );
        }
    }

    #[test]
    fn rosenbrock_is_29_at_the_origin() {
        assert_eq!(Function::Rosenbrock.eval(&[0.0; 30]), 29.0);
        assert_eq!(Function::Sphere.eval(&[1.0, 2.0]), 5.0);
        assert_eq!(Function::Schwefel222.eval(&[1.0, -2.0]), 5.0);
    }

    #[test]
    fn shift_is_fixed() {
        assert_eq!(Function::Sphere.shift(3), Function::Sphere.shift(3));
        assert_ne!(Function::Sphere.shift(3), Function::Ackley.shift(3));
    }
}
