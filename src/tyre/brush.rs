//! Brush tyre model (portfolio §4.3; Pacejka, H. B., *Tire and Vehicle Dynamics*, ch. 3).
//!
//! Rigid carcass, elastic tread elements (bristles) on a contact line of half length `a`,
//! parabolic pressure distribution p(x) = (3·Fz / (4a))·(1 − x²/a²), constant friction
//! coefficient. Rolling resistance is neglected, so Mx and My are not modelled.
//!
//! Slips are Pacejka's theoretical slips (§3.2.3): σx = κ/(1 + κ), σy = tan α/(1 + κ).
//! Normalised by the friction limit, φx = C_Fκ·σx/(3·μx·Fz), φy = C_Fα·σy/(3·μy·Fz) and
//! φ = sqrt(φx² + φy²); φ < 1 means part of the contact line still adheres, φ ≥ 1 full sliding.
//!
//! * Force magnitude: F = 1 − (1 − φ)³ for φ < 1, F = 1 otherwise;
//!   Fx = μx·Fz·F·φx/φ, Fy = −μy·Fz·F·φy/φ (ISO-W: α > 0 gives Fy < 0).
//!   With C_Fκ = C_Fα and μx = μy this is Pacejka's isotropic brush model exactly; otherwise
//!   it is the usual elliptic generalisation, which keeps (Fx/(μx·Fz))² + (Fy/(μy·Fz))² = F² ≤ 1.
//! * Pure side slip aligning moment (adhesion from the leading edge over a length 2a·(1 − φ),
//!   sliding behind it): Mz = μy·Fz·a·φy·(1 − φ)³ for φ < 1, 0 in full sliding. Its slope at
//!   zero is C_Fα·a/3, i.e. a pneumatic trail of a/3.
//! * Combined slip: Mz = −t(φ)·Fy with the pure-slip trail evaluated at the combined φ,
//!   t(φ) = a·(1 − φ)³/(3 − 3φ + φ²) (this is Mz/(−Fy) of the pure formulas, with the common
//!   factor φ cancelled). This **neglects** the moment of Fx about the lateral deflection of the
//!   tread, which Pacejka's full combined-slip moment contains; the result equals the pure side
//!   slip moment when κ = 0.
//!
//! Locked or backward-spinning wheel (κ ≤ −1, so 1 + κ ≤ 0): the theoretical slips are
//! unbounded; the model returns full sliding in the direction of (φx, φy) scaled by (1 + κ),
//! i.e. of (C_Fκ·κ/μx, C_Fα·tan α/μy), which opposes the sliding velocity. No NaN or inf.

use super::{Forces, Operating};

/// Parameters of the brush tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Brush {
    /// a, half length of the contact line, m.
    pub half_length_m: f64,
    /// C_Fκ = 2·c_px·a², longitudinal slip stiffness, N (per unit slip); c_px is the
    /// longitudinal tread stiffness per unit length, N/m².
    pub slip_stiffness_n: f64,
    /// C_Fα = 2·c_py·a², cornering stiffness, N/rad, positive; c_py is the lateral tread
    /// stiffness per unit length, N/m².
    pub cornering_stiffness_n_per_rad: f64,
    /// μx, friction coefficient in the longitudinal direction, −.
    pub mu_x: f64,
    /// μy, friction coefficient in the lateral direction, −.
    pub mu_y: f64,
}

impl Brush {
    /// Number of parameters the model takes.
    pub const INPUTS: usize = 5;

    /// The output without load or slip: zero, with the outputs this model has.
    const NO_FORCE: Forces = Forces {
        fx_n: 0.0,
        fy_n: 0.0,
        mz_nm: Some(0.0),
        mx_nm: None,
        my_nm: None,
    };

    /// Forces and moments at one operating point, ISO-W axes (see the module documentation for
    /// the equations). Camber, speed and pressure are not used. Fz ≤ 0, μ ≤ 0 or zero slip give
    /// all zeros; `mx_nm` and `my_nm` are always `None`.
    pub fn forces(&self, op: &Operating) -> Forces {
        let fz = op.fz_n;
        let (mu_x, mu_y) = (self.mu_x, self.mu_y);
        let usable = |v: f64| v > 0.0; // false for NaN too
        if !(usable(fz) && usable(mu_x) && usable(mu_y)) {
            return Self::NO_FORCE;
        }

        // (φx, φy)·3Fz·(1 + κ), computed without Fz or 1 + κ in a denominator so that the
        // direction stays finite when the wheel locks or the load is tiny.
        let nx = self.slip_stiffness_n * op.kappa / mu_x;
        let ny = self.cornering_stiffness_n_per_rad * op.alpha_rad.tan() / mu_y;
        let n = (nx * nx + ny * ny).sqrt();
        if n.is_nan() || n == 0.0 {
            return Self::NO_FORCE;
        }
        let (ux, uy) = (nx / n, ny / n);

        // 3Fz·(1 + κ): φ = n / scale when positive; full sliding otherwise.
        let scale = 3.0 * fz * (1.0 + op.kappa);
        let phi = if scale > 0.0 && n < scale {
            n / scale
        } else {
            1.0
        };
        let rest = 1.0 - phi;
        let f = 1.0 - rest * rest * rest;

        let fx_n = mu_x * fz * f * ux;
        let fy_n = -mu_y * fz * f * uy;
        Forces {
            fx_n,
            fy_n,
            mz_nm: Some(-self.trail_m(phi) * fy_n),
            mx_nm: None,
            my_nm: None,
        }
    }

    /// Pneumatic trail −Mz/Fy in the limit of zero slip: a/3, m.
    ///
    /// For small φ, F ≈ 3φ so Fy ≈ −C_Fα·σy, and Mz ≈ μy·Fz·a·φy = C_Fα·σy·a/3.
    pub fn pneumatic_trail_at_zero_m(&self) -> f64 {
        self.half_length_m / 3.0
    }

    /// Pure-slip pneumatic trail t(φ) = a·(1 − φ)³/(3 − 3φ + φ²) for 0 ≤ φ < 1, 0 beyond, m.
    /// It is Mz/(−Fy) of the pure side slip formulas, μy·Fz·a·φy·(1 − φ)³ over
    /// μy·Fz·φy·(3 − 3φ + φ²), so it has no 0/0 at φ = 0.
    fn trail_m(&self, phi: f64) -> f64 {
        if phi >= 1.0 {
            return 0.0;
        }
        let rest = 1.0 - phi;
        self.half_length_m * rest * rest * rest / (3.0 - 3.0 * phi + phi * phi)
    }
}
