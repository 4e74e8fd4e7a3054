//! Feedback compensation (paper Eqs. 10–12; `docs/method.md` §2): the model's
//! one-step prediction error corrects every predicted output of the next
//! window,
//!
//! ```text
//! e(k) = y(k) − y_m(k|k−1),   ė(k) = (e(k) − e(k−1)) / T,   s = k1 e + k2 ė
//! y_p(k+j|k) = y_m(k+j|k) + k1 ė + k2 |s|^α sgn(s) + k3 sw(s)
//! ```
//!
//! with the switching function sw(s) = tanh(a s)/b (the paper does not define
//! it). The error derivative is low-pass filtered with weight k4
//! (ė ← k4 ė_raw + (1 − k4) ė_prev) and every component of the correction is
//! clamped to ±`feedback_max`, so it cannot destabilise the loop. Applied to
//! the position y = (x, y, z).

use crate::config::ControlConfig;

/// State of the compensator of one vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct Feedback {
    k: [f64; 4],
    alpha: f64,
    a: f64,
    b: f64,
    max: f64,
    dt: f64,
    enabled: bool,
    e: [f64; 3],
    e_dot: [f64; 3],
    have_error: bool,
    correction: [f64; 3],
}

impl Feedback {
    /// A compensator with the gains of `cfg` and control period `dt`.
    pub fn new(cfg: &ControlConfig, dt: f64) -> Self {
        Feedback {
            k: cfg.k,
            alpha: cfg.alpha,
            a: cfg.switch_ab[0],
            b: cfg.switch_ab[1],
            max: cfg.feedback_max,
            dt,
            enabled: cfg.feedback,
            e: [0.0; 3],
            e_dot: [0.0; 3],
            have_error: false,
            correction: [0.0; 3],
        }
    }

    /// Feed the measured position `y` and the model's one-step prediction of
    /// it made last period (`None` on the first period). Returns the new
    /// correction.
    pub fn update(&mut self, y: [f64; 3], predicted: Option<[f64; 3]>) -> [f64; 3] {
        let Some(ym) = predicted else {
            return self.correction;
        };
        if !self.enabled {
            return self.correction;
        }
        let [k1, k2, k3, k4] = self.k;
        for d in 0..3 {
            let e = y[d] - ym[d];
            let raw = if self.have_error {
                (e - self.e[d]) / self.dt
            } else {
                0.0
            };
            let e_dot = k4 * raw + (1.0 - k4) * self.e_dot[d];
            let s = k1 * e + k2 * e_dot;
            let c = k1 * e_dot
                + k2 * s.abs().powf(self.alpha) * s.signum()
                + k3 * (self.a * s).tanh() / self.b;
            self.correction[d] = if c.is_finite() {
                c.clamp(-self.max, self.max)
            } else {
                0.0
            };
            self.e[d] = e;
            self.e_dot[d] = if e_dot.is_finite() { e_dot } else { 0.0 };
        }
        self.have_error = true;
        self.correction
    }

    /// The current correction added to every predicted position.
    pub fn correction(&self) -> [f64; 3] {
        self.correction
    }

    /// The last one-step prediction error e(k).
    pub fn error(&self) -> [f64; 3] {
        self.e
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_correction() {
        let cfg = ControlConfig::default();
        let mut f = Feedback::new(&cfg, 0.5);
        assert_eq!(f.update([0.0; 3], None), [0.0; 3]);
        // first error 0.1 in x: ė = 0, s = 0.08
        let c = f.update([0.1, 0.0, 0.0], Some([0.0; 3]));
        let s: f64 = 0.8 * 0.1;
        let expect = s.powf(0.7) + 0.8 * (5.0 * s).tanh() / 10.0;
        assert!((c[0] - expect).abs() < 1e-12, "{c:?} vs {expect}");
        assert_eq!(c[1], 0.0);
        // second error 0.2: raw ė = 0.2, filtered 0.5·0.2 = 0.1, s = 0.16 + 0.1
        let c = f.update([0.2, 0.0, 0.0], Some([0.0; 3]));
        let ed = 0.1;
        let s: f64 = 0.8 * 0.2 + ed;
        let expect = (0.8 * ed + s.powf(0.7) + 0.8 * (5.0 * s).tanh() / 10.0).min(1.0);
        assert!((c[0] - expect).abs() < 1e-12, "{c:?} vs {expect}");
    }

    #[test]
    fn bounded() {
        let cfg = ControlConfig::default();
        let mut f = Feedback::new(&cfg, 0.5);
        f.update([0.0; 3], Some([0.0; 3]));
        let c = f.update([100.0, -100.0, f64::NAN], Some([0.0; 3]));
        assert_eq!(c[0], cfg.feedback_max);
        assert_eq!(c[1], -cfg.feedback_max);
        assert_eq!(c[2], 0.0);
    }
}
