//! The pitch-plane half car (NOTES.md, "Half-car ride conventions"; portfolio §2.2 Figure 2):
//! sprung heave z and pitch θ (nose up), front and rear unsprung masses z_uf, z_ur, point-contact
//! tyre springs, one spring and damper per axle (both wheels lumped).
//!
//! Generalised coordinates q = [z, θ, z_uf, z_ur]; the body points over the axles move
//! u_f = z + a·θ and u_r = z − b·θ. Suspension travel is z_u − u (positive in compression).

use nalgebra::{SMatrix, SVector};

use super::inputs::RideInputs;

/// Axle index into `[front, rear]` arrays.
pub const FRONT: usize = 0;
pub const REAR: usize = 1;

/// The six ride outputs, in the order of every array of outputs in this module. The first four
/// are the optimised metrics, in the order of the portfolio's Table 3 (and so its case numbers).
pub const OUTPUTS: usize = 6;
pub const REAR_PATCH: usize = 0;
pub const FRONT_PATCH: usize = 1;
pub const HEAVE: usize = 2;
pub const PITCH: usize = 3;
pub const FRONT_TRAVEL: usize = 4;
pub const REAR_TRAVEL: usize = 5;

pub type Mat4 = SMatrix<f64, 4, 4>;
pub type Mat8 = SMatrix<f64, 8, 8>;

/// One axle of the half car, both wheels together.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleModel {
    pub unsprung_mass_kg: f64,
    pub spring_n_per_m: f64,
    pub tyre_n_per_m: f64,
}

/// The half car's physical parameters; dampers are arguments, since the optimiser varies them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCar {
    pub sprung_mass_kg: f64,
    pub pitch_inertia_kgm2: f64,
    /// Sprung-mass CG to front and rear axle, from the axles' static sprung masses.
    pub a_m: f64,
    pub b_m: f64,
    pub axles: [AxleModel; 2],
}

impl HalfCar {
    /// The half car of `inputs`: the sprung CG sits where the axles' static sprung masses put it,
    /// a = l·m_s,r/m_s. An error names the first value that makes the model meaningless.
    pub fn of(inputs: &RideInputs) -> Result<HalfCar, String> {
        let (f, r) = (&inputs.front, &inputs.rear);
        let checks = [
            ("front sprung mass", f.sprung_mass_kg, f64::MIN_POSITIVE),
            ("rear sprung mass", r.sprung_mass_kg, f64::MIN_POSITIVE),
            ("wheelbase", inputs.wheelbase_m, f64::MIN_POSITIVE),
            (
                "pitch inertia",
                inputs.pitch_inertia_kgm2,
                f64::MIN_POSITIVE,
            ),
            ("front unsprung mass", f.unsprung_mass_kg, f64::MIN_POSITIVE),
            ("rear unsprung mass", r.unsprung_mass_kg, f64::MIN_POSITIVE),
            ("front wheel rate", f.wheel_rate_n_per_m, f64::MIN_POSITIVE),
            ("rear wheel rate", r.wheel_rate_n_per_m, f64::MIN_POSITIVE),
            (
                "front tyre stiffness",
                f.tyre_stiffness_n_per_m,
                f64::MIN_POSITIVE,
            ),
            (
                "rear tyre stiffness",
                r.tyre_stiffness_n_per_m,
                f64::MIN_POSITIVE,
            ),
        ];
        for (what, v, min) in checks {
            if !v.is_finite() || v < min {
                return Err(format!(
                    "{what} is {v}: the half car needs a positive value"
                ));
            }
        }
        let m = f.sprung_mass_kg + r.sprung_mass_kg;
        let l = inputs.wheelbase_m;
        let axle = |a: &super::inputs::AxleInputs| AxleModel {
            unsprung_mass_kg: a.unsprung_mass_kg,
            spring_n_per_m: a.wheel_rate_n_per_m,
            tyre_n_per_m: a.tyre_stiffness_n_per_m,
        };
        Ok(HalfCar {
            sprung_mass_kg: m,
            pitch_inertia_kgm2: inputs.pitch_inertia_kgm2,
            a_m: l * r.sprung_mass_kg / m,
            b_m: l * f.sprung_mass_kg / m,
            axles: [axle(f), axle(r)],
        })
    }

    pub fn wheelbase_m(&self) -> f64 {
        self.a_m + self.b_m
    }

    /// Quarter-car estimates bounding the modes, rad/s: the lowest body frequency
    /// sqrt(k_ride/m_s,axle) with k_ride = k·k_t/(k + k_t), and the highest wheel-hop frequency
    /// sqrt((k + k_t)/m_u). Axles without sprung mass are left out of the first.
    pub fn mode_bounds_rad_s(&self) -> (f64, f64) {
        let l = self.wheelbase_m();
        let sprung = [self.b_m / l, self.a_m / l].map(|share| share * self.sprung_mass_kg);
        let mut body_min = f64::INFINITY;
        let mut hop_max: f64 = 0.0;
        for (axle, m_s) in self.axles.iter().zip(sprung) {
            let (k, kt) = (axle.spring_n_per_m, axle.tyre_n_per_m);
            if m_s > 0.0 {
                body_min = body_min.min((k * kt / (k + kt) / m_s).sqrt());
            }
            hop_max = hop_max.max(((k + kt) / axle.unsprung_mass_kg).sqrt());
        }
        (body_min, hop_max)
    }

    /// d_f, d_r: u − z_u as a row acting on q (the damper and spring stretch per axle).
    fn stretch(&self) -> [SVector<f64, 4>; 2] {
        [
            SVector::from([1.0, self.a_m, -1.0, 0.0]),
            SVector::from([1.0, -self.b_m, 0.0, -1.0]),
        ]
    }

    /// Mass matrix M = diag(m, I, m_uf, m_ur).
    pub fn mass(&self) -> Mat4 {
        Mat4::from_diagonal(&SVector::from([
            self.sprung_mass_kg,
            self.pitch_inertia_kgm2,
            self.axles[FRONT].unsprung_mass_kg,
            self.axles[REAR].unsprung_mass_kg,
        ]))
    }

    /// Stiffness K = Σ k·d·dᵀ + diag(0, 0, k_tf, k_tr).
    pub fn stiffness(&self) -> Mat4 {
        let d = self.stretch();
        let mut k = d[FRONT] * d[FRONT].transpose() * self.axles[FRONT].spring_n_per_m
            + d[REAR] * d[REAR].transpose() * self.axles[REAR].spring_n_per_m;
        k[(2, 2)] += self.axles[FRONT].tyre_n_per_m;
        k[(3, 3)] += self.axles[REAR].tyre_n_per_m;
        k
    }

    /// Damping C = c_f·d_f·d_fᵀ + c_r·d_r·d_rᵀ (no tyre damping).
    pub fn damping(&self, dampers: [f64; 2]) -> Mat4 {
        let d = self.stretch();
        d[FRONT] * d[FRONT].transpose() * dampers[FRONT]
            + d[REAR] * d[REAR].transpose() * dampers[REAR]
    }

    /// Road input matrix: the generalised force is B_q·[w_f, w_r] (tyre springs).
    pub fn road_input(&self) -> SMatrix<f64, 4, 2> {
        let mut b = SMatrix::<f64, 4, 2>::zeros();
        b[(2, 0)] = self.axles[FRONT].tyre_n_per_m;
        b[(3, 1)] = self.axles[REAR].tyre_n_per_m;
        b
    }

    /// First-order form ẋ = A·x + B·w, x = [q, q̇], and the outputs y = C·x + D·w in the order
    /// of [`OUTPUTS`].
    pub fn state_space(&self, dampers: [f64; 2]) -> StateSpace {
        let m_inv = Mat4::from_diagonal(&self.mass().diagonal().map(|v| 1.0 / v));
        let mk = -(m_inv * self.stiffness());
        let mc = -(m_inv * self.damping(dampers));
        let mb = m_inv * self.road_input();
        let mut a = Mat8::zeros();
        a.fixed_view_mut::<4, 4>(0, 4).copy_from(&Mat4::identity());
        a.fixed_view_mut::<4, 4>(4, 0).copy_from(&mk);
        a.fixed_view_mut::<4, 4>(4, 4).copy_from(&mc);
        let mut b = SMatrix::<f64, 8, 2>::zeros();
        b.fixed_view_mut::<4, 2>(4, 0).copy_from(&mb);

        let mut c = SMatrix::<f64, OUTPUTS, 8>::zeros();
        let mut d = SMatrix::<f64, OUTPUTS, 2>::zeros();
        let kt = [
            self.axles[FRONT].tyre_n_per_m,
            self.axles[REAR].tyre_n_per_m,
        ];
        // Patch force variation k_t·(w − z_u).
        c[(REAR_PATCH, 3)] = -kt[REAR];
        d[(REAR_PATCH, REAR)] = kt[REAR];
        c[(FRONT_PATCH, 2)] = -kt[FRONT];
        d[(FRONT_PATCH, FRONT)] = kt[FRONT];
        // Body accelerations are rows of the second half of A and B.
        for (out, row) in [(HEAVE, 4), (PITCH, 5)] {
            c.row_mut(out).copy_from(&a.row(row));
            d.row_mut(out).copy_from(&b.row(row));
        }
        // Travel z_u − u = −dᵀ·q.
        let stretch = self.stretch();
        for (out, axle) in [(FRONT_TRAVEL, FRONT), (REAR_TRAVEL, REAR)] {
            for j in 0..4 {
                c[(out, j)] = -stretch[axle][j];
            }
        }
        StateSpace { a, b, c, d }
    }
}

/// ẋ = A·x + B·w, y = C·x + D·w with w = [w_f, w_r].
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub a: Mat8,
    pub b: SMatrix<f64, 8, 2>,
    pub c: SMatrix<f64, OUTPUTS, 8>,
    pub d: SMatrix<f64, OUTPUTS, 2>,
}
