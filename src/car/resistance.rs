//! The road load on level ground: drag D = ½·ρ·C_D·A·v² and rolling resistance
//! R = c_rr·(W + downforce), c_rr = base + (1/p)·(0.01 + 0.0095·(v/100)²) with p in bar and v
//! in km/h (NOTES.md §1.2.2, as the acceleration run).

use super::CarInputs;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resistance {
    weight_n: f64,
    downforce_n_per_v2: f64,
    drag_n_per_v2: f64,
    rolling_base: f64,
    pressure_bar: f64,
}

impl Resistance {
    pub fn of(inputs: &CarInputs) -> Resistance {
        Resistance {
            weight_n: inputs.weight_n(),
            downforce_n_per_v2: inputs.downforce_n_per_v2,
            drag_n_per_v2: inputs.drag_n_per_v2,
            rolling_base: inputs.rolling_base,
            pressure_bar: inputs.pressure_bar,
        }
    }

    /// D + R at `v_mps`, N.
    pub fn at(&self, v_mps: f64) -> f64 {
        let v2 = v_mps * v_mps;
        let kmh = v_mps * 3.6;
        let c_rr = self.rolling_base + (0.01 + 0.0095 * (kmh / 100.0).powi(2)) / self.pressure_bar;
        self.drag_n_per_v2 * v2 + c_rr * (self.weight_n + self.downforce_n_per_v2 * v2)
    }
}
