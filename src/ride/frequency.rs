//! Exact frequency-domain RMS on a random road (NOTES.md): σ² = ∫ |H_y(2π·V·n)|²·G_d(n) dn with
//! the front and rear inputs combined coherently, H = H_front + H_rear·e^(−iωl/V).
//!
//! The response is solved without matrices: each axle's unsprung mass is eliminated in closed
//! form, leaving a 2×2 system for the body points over the axles (u_f, u_r). Everything that does
//! not depend on the dampers (ω, the delay phasor, k_t − ω²·m_u, the body's mass terms and the
//! quadrature weight G_d(n)·dn) is computed once per node, so one (C_f, C_r) evaluation of all six
//! RMS values is a single pass over the nodes.
//!
//! The integral uses 4-point Gauss-Legendre panels in ln n: narrow panels over the band where the
//! modes can lie (half the lowest body frequency to twice the highest wheel-hop frequency, from
//! the quarter-car estimates of each axle), wide panels outside. A test holds the grid against
//! one twenty times finer.

use std::f64::consts::PI;

use nalgebra::Complex;

use super::model::{
    FRONT, FRONT_PATCH, FRONT_TRAVEL, HEAVE, HalfCar, OUTPUTS, PITCH, REAR, REAR_PATCH, REAR_TRAVEL,
};
use super::road::iso8608_gd;

type C64 = Complex<f64>;

/// Panel widths in ln n: inside the band of the modes and outside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridSpec {
    pub mode_panel: f64,
    pub outer_panel: f64,
}

impl GridSpec {
    /// The grid every analysis uses: about 270 nodes on the setups' bands, within 2·10⁻⁴ of a grid
    /// 20× finer for ζ 0.05..1.5 (a test holds 10⁻³). The outer panels are narrow enough for the
    /// delay phasor e^(−i2πnl), which turns once every 1/l cycles/m.
    pub const DEFAULT: GridSpec = GridSpec {
        mode_panel: 0.08,
        outer_panel: 0.15,
    };

    /// `factor` times finer in both regions.
    pub fn finer(self, factor: f64) -> GridSpec {
        GridSpec {
            mode_panel: self.mode_panel / factor,
            outer_panel: self.outer_panel / factor,
        }
    }
}

/// Damper-independent values at one quadrature node.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Node {
    omega: f64,
    omega2: f64,
    /// e^(−iωl/V): the rear wheel's input relative to the front's.
    delay: C64,
    /// k_t − ω²·m_u per axle.
    tyre_less_inertia: [f64; 2],
}

impl Node {
    fn at(car: &HalfCar, omega: f64, delay_s: f64) -> Node {
        let omega2 = omega * omega;
        Node {
            omega,
            omega2,
            delay: C64::from_polar(1.0, -omega * delay_s),
            tyre_less_inertia: [FRONT, REAR]
                .map(|j| car.axles[j].tyre_n_per_m - omega2 * car.axles[j].unsprung_mass_kg),
        }
    }
}

/// The quadrature's nodes one column per value, so that the integrand's passes over
/// [`CHUNK`] nodes run on the processor's vector lanes.
#[derive(Debug, Clone, Default, PartialEq)]
struct Nodes {
    omega: Vec<f64>,
    omega2: Vec<f64>,
    delay_re: Vec<f64>,
    delay_im: Vec<f64>,
    tyre_less_inertia: [Vec<f64>; 2],
    /// G_d(n)·(quadrature weight in n), m³·(cycles/m)… = m².
    weight: Vec<f64>,
}

impl Nodes {
    fn push(&mut self, node: Node, weight: f64) {
        self.omega.push(node.omega);
        self.omega2.push(node.omega2);
        self.delay_re.push(node.delay.re);
        self.delay_im.push(node.delay.im);
        for (column, value) in self
            .tyre_less_inertia
            .iter_mut()
            .zip(node.tyre_less_inertia)
        {
            column.push(value);
        }
        self.weight.push(weight);
    }

    fn len(&self) -> usize {
        self.weight.len()
    }

    #[inline(always)]
    fn get(&self, i: usize) -> Node {
        Node {
            omega: self.omega[i],
            omega2: self.omega2[i],
            delay: C64::new(self.delay_re[i], self.delay_im[i]),
            tyre_less_inertia: [
                self.tyre_less_inertia[FRONT][i],
                self.tyre_less_inertia[REAR][i],
            ],
        }
    }
}

/// Nodes per pass of the integrand: the contributions of a pass are worked out side by side,
/// then added in node order, so the sums are the same as one node at a time.
const CHUNK: usize = 16;

/// m_ff, m_fr, m_rr: the body's mass terms in (u_f, u_r).
fn body_terms(car: &HalfCar) -> [f64; 3] {
    let l = car.wheelbase_m();
    let (m, i, a, b) = (car.sprung_mass_kg, car.pitch_inertia_kgm2, car.a_m, car.b_m);
    [
        (m * b * b + i) / (l * l),
        (m * a * b - i) / (l * l),
        (m * a * a + i) / (l * l),
    ]
}

/// The six transfer functions from the road height under the front wheel (the rear's delayed by
/// l/V) at `f_hz`: N/m, N/m, (m/s²)/m, (rad/s²)/m, m/m, m/m.
pub fn transfer(car: &HalfCar, speed_mps: f64, dampers: [f64; 2], f_hz: f64) -> [C64; OUTPUTS] {
    let solver = FrequencyDomain {
        car: *car,
        body: body_terms(car),
        nodes: Nodes::default(),
    };
    let node = Node::at(car, 2.0 * PI * f_hz, car.wheelbase_m() / speed_mps);
    solver.response_at(&node, dampers)
}

/// A half car on an ISO 8608 road at one speed, ready to evaluate any dampers.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyDomain {
    car: HalfCar,
    /// Body mass terms in (u_f, u_r): m_ff, m_fr, m_rr (see [`FrequencyDomain::response`]).
    body: [f64; 3],
    nodes: Nodes,
}

/// Gauss-Legendre 4-point nodes and weights on [−1, 1] (Abramowitz & Stegun Table 25.4).
const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

impl FrequencyDomain {
    /// `gd_n0_m3` is the road's G_d(n₀); `band` the spatial band, cycles/m.
    pub fn new(
        car: &HalfCar,
        gd_n0_m3: f64,
        speed_mps: f64,
        band: [f64; 2],
        grid: GridSpec,
    ) -> Self {
        let l = car.wheelbase_m();
        let body = body_terms(car);
        let mut nodes = Nodes::default();
        for (lo, hi, width) in segments(car, speed_mps, band, grid) {
            let panels = ((hi - lo) / width).ceil().max(1.0) as usize;
            let h = (hi - lo) / panels as f64;
            for p in 0..panels {
                let mid = lo + (p as f64 + 0.5) * h;
                for (x, w) in GL4 {
                    let n = (mid + 0.5 * h * x).exp();
                    let weight = iso8608_gd(gd_n0_m3, n) * n * 0.5 * h * w;
                    nodes.push(
                        Node::at(car, 2.0 * PI * speed_mps * n, l / speed_mps),
                        weight,
                    );
                }
            }
        }
        FrequencyDomain {
            car: *car,
            body,
            nodes,
        }
    }

    /// Number of quadrature nodes.
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// RMS of the six outputs (order of [`super::model::OUTPUTS`]) with dampers [C_f, C_r].
    pub fn rms(&self, dampers: [f64; 2]) -> [f64; OUTPUTS] {
        self.variances(dampers).map(f64::sqrt)
    }

    /// ∫ |H|²·G_d dn of the six outputs.
    fn variances(&self, dampers: [f64; 2]) -> [f64; OUTPUTS] {
        let mut var = [0.0; OUTPUTS];
        let mut start = 0;
        while start < self.nodes.len() {
            let len = CHUNK.min(self.nodes.len() - start);
            let mut part = [[0.0; CHUNK]; OUTPUTS];
            for i in 0..len {
                let h = self.response_at(&self.nodes.get(start + i), dampers);
                let weight = self.nodes.weight[start + i];
                for (p, h) in part.iter_mut().zip(h) {
                    p[i] = h.norm_sqr() * weight;
                }
            }
            for (v, p) in var.iter_mut().zip(&part) {
                for p in &p[..len] {
                    *v += p;
                }
            }
            start += len;
        }
        var
    }

    /// Per axle j: s = k + iωc, D = s + k_t − ω²m_u, z_u = (s·u + k_t·w)/D, and the force on the
    /// body F = T·w − E·u with T = s·k_t/D, E = s·(k_t − ω²m_u)/D. The body in (u_f, u_r), with
    /// z = (b·u_f + a·u_r)/l and θ = (u_f − u_r)/l, has the mass terms
    /// m_ff = (m·b² + I)/l², m_fr = (m·a·b − I)/l², m_rr = (m·a² + I)/l², so
    /// [E_f − ω²m_ff, −ω²m_fr; −ω²m_fr, E_r − ω²m_rr]·u = [T_f·w_f; T_r·w_r].
    #[inline(always)]
    fn response_at(&self, node: &Node, dampers: [f64; 2]) -> [C64; OUTPUTS] {
        let w = [C64::new(1.0, 0.0), node.delay];
        let mut inv_d = [C64::new(0.0, 0.0); 2];
        let mut t = [C64::new(0.0, 0.0); 2];
        let mut e = [C64::new(0.0, 0.0); 2];
        for j in [FRONT, REAR] {
            let axle = &self.car.axles[j];
            let s = C64::new(axle.spring_n_per_m, node.omega * dampers[j]);
            inv_d[j] = (s + node.tyre_less_inertia[j]).inv();
            let s_over_d = s * inv_d[j];
            t[j] = s_over_d * axle.tyre_n_per_m;
            e[j] = s_over_d * node.tyre_less_inertia[j];
        }
        let p = e[FRONT] - node.omega2 * self.body[0];
        let q = e[REAR] - node.omega2 * self.body[2];
        let r = -node.omega2 * self.body[1];
        let inv_det = (p * q - r * r).inv();
        let force = [t[FRONT] * w[FRONT], t[REAR] * w[REAR]];
        let u = [
            (q * force[FRONT] - force[REAR] * r) * inv_det,
            (p * force[REAR] - force[FRONT] * r) * inv_det,
        ];
        let l = self.car.wheelbase_m();
        let travel = [FRONT, REAR].map(|j| {
            (w[j] * self.car.axles[j].tyre_n_per_m - u[j] * node.tyre_less_inertia[j]) * inv_d[j]
        });
        let patch =
            [FRONT, REAR].map(|j| (w[j] - u[j] - travel[j]) * self.car.axles[j].tyre_n_per_m);
        let mut out = [C64::new(0.0, 0.0); OUTPUTS];
        out[REAR_PATCH] = patch[REAR];
        out[FRONT_PATCH] = patch[FRONT];
        out[HEAVE] = (u[FRONT] * self.car.b_m + u[REAR] * self.car.a_m) * (-node.omega2 / l);
        out[PITCH] = (u[FRONT] - u[REAR]) * (-node.omega2 / l);
        out[FRONT_TRAVEL] = travel[FRONT];
        out[REAR_TRAVEL] = travel[REAR];
        out
    }
}

/// (ln n from, ln n to, panel width) covering `band`, narrow where the modes can lie.
fn segments(car: &HalfCar, speed_mps: f64, band: [f64; 2], grid: GridSpec) -> Vec<(f64, f64, f64)> {
    let (body_min, hop_max) = car.mode_bounds_rad_s();
    let to_ln_n = |omega: f64| (omega / (2.0 * PI * speed_mps)).ln();
    let (lo, hi) = (band[0].ln(), band[1].ln());
    let zone_lo = to_ln_n(0.5 * body_min).clamp(lo, hi);
    let zone_hi = to_ln_n(2.0 * hop_max).clamp(lo, hi);
    [
        (lo, zone_lo, grid.outer_panel),
        (zone_lo, zone_hi, grid.mode_panel),
        (zone_hi, hi, grid.outer_panel),
    ]
    .into_iter()
    .filter(|(a, b, _)| b > a)
    .collect()
}
