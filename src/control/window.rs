//! The adaptive prediction window (paper Eq. 30; `docs/method.md` §5).
//!
//! The extracted text reads P = Σ_{i∈D_w} max(d_i, R_danger)/R_warning + 1,
//! which would lengthen the window as obstacles move *away*. We use the
//! reading that matches the paper's intent (P grows with the number and the
//! closeness of the obstacles in the warning area):
//!
//! ```text
//! P = round( 1 + Σ_{i∈D_w} R_warning / max(d_i, R_danger) ),  clamped to [1, P_max]
//! ```
//!
//! with d_i the distance from the vehicle to obstacle i's surface and D_w the
//! obstacles with d_i < R_warning. Each obstacle adds between 1 (at the edge
//! of the warning area) and R_warning/R_danger = 2.5 (at the danger zone).
//! `round` is ceil by default (see `docs/method.md`).

use crate::config::control::WindowRounding;

/// Eq. 30 as read above. `surface_distances` are the distances to the
/// surfaces of the obstacles this vehicle knows of (any, far ones are
/// ignored).
pub fn adaptive_window(
    surface_distances: impl IntoIterator<Item = f64>,
    r_warning: f64,
    r_danger: f64,
    p_max: usize,
    rounding: WindowRounding,
) -> usize {
    let mut sum = 0.0;
    for d in surface_distances {
        if d.is_finite() && d < r_warning {
            sum += r_warning / d.max(r_danger);
        }
    }
    let p = 1.0 + sum;
    let p = match rounding {
        WindowRounding::Ceil => (p - 1e-9).ceil(),
        WindowRounding::Round => p.round(),
        WindowRounding::Floor => p.floor(),
    };
    (p.max(1.0) as usize).clamp(1, p_max.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use WindowRounding::*;

    #[test]
    fn hand_computed() {
        // nothing in the warning area
        assert_eq!(adaptive_window([60.0, 100.0], 50.0, 20.0, 6, Ceil), 1);
        assert_eq!(adaptive_window([], 50.0, 20.0, 6, Ceil), 1);
        // one at 40 m: 1 + 50/40 = 2.25 -> 3 (ceil), 2 (round/floor)
        assert_eq!(adaptive_window([40.0], 50.0, 20.0, 6, Ceil), 3);
        assert_eq!(adaptive_window([40.0], 50.0, 20.0, 6, Round), 2);
        assert_eq!(adaptive_window([40.0], 50.0, 20.0, 6, Floor), 2);
        // one at the danger edge or inside: 1 + 2.5 = 3.5
        assert_eq!(adaptive_window([20.0], 50.0, 20.0, 6, Ceil), 4);
        assert_eq!(adaptive_window([5.0], 50.0, 20.0, 6, Round), 4);
        // exactly 2 stays 2 under ceil
        assert_eq!(adaptive_window([50.0 - 1e-12], 50.0, 20.0, 6, Ceil), 2);
        // two close ones saturate at P_max
        assert_eq!(adaptive_window([20.0, 25.0], 50.0, 20.0, 6, Ceil), 6);
        assert_eq!(adaptive_window([20.0, 25.0], 50.0, 20.0, 4, Ceil), 4);
        // NaN distances are ignored
        assert_eq!(adaptive_window([f64::NAN], 50.0, 20.0, 6, Ceil), 1);
    }
}
