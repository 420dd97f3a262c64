//! The linear bicycle model and its stability derivatives (portfolio §3.3.1; NOTES.md,
//! "Bicycle-model conventions"; RCVD ch. 5, which writes the same numbers with negative
//! stiffnesses).
//!
//! States β (CG sideslip, rad) and r (yaw rate, rad/s), steer δ at the front wheels:
//! m·V·(β' + r) = Y_β·β + Y_r·r + Y_δ·δ,  I_z·r' = N_β·β + N_r·r + N_δ·δ.

/// The linear bicycle: mass, yaw inertia, CG position and axle cornering stiffnesses (> 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bicycle {
    pub mass_kg: f64,
    pub yaw_inertia_kgm2: f64,
    /// CG to front axle, a, and to rear axle, b, m.
    pub a_m: f64,
    pub b_m: f64,
    /// Axle (both tyres) cornering stiffness, front C_f and rear C_r, N/rad.
    pub cf_n_per_rad: f64,
    pub cr_n_per_rad: f64,
}

/// The six derivatives at one speed. Units: N/rad, N·s/rad (per rad/s), N·m/rad, N·m·s/rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derivatives {
    pub v_mps: f64,
    pub y_beta_n_per_rad: f64,
    pub y_r_ns_per_rad: f64,
    pub y_delta_n_per_rad: f64,
    pub n_beta_nm_per_rad: f64,
    pub n_r_nms_per_rad: f64,
    pub n_delta_nm_per_rad: f64,
}

/// What a derivative is called and what sign it has (RCVD ch. 5 names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Describe {
    pub symbol: &'static str,
    /// Column key, with the unit in it.
    pub key: &'static str,
    pub name: &'static str,
    pub unit: &'static str,
    pub sign: &'static str,
}

/// Y_β, Y_r, Y_δ, N_β, N_r, N_δ in [`Derivatives::values`] order.
pub const DESCRIBE: [Describe; 6] = [
    Describe {
        symbol: "Y_β",
        key: "y_beta_n_per_rad",
        name: "damping in sideslip",
        unit: "N/rad",
        sign: "always negative",
    },
    Describe {
        symbol: "Y_r",
        key: "y_r_ns_per_rad",
        name: "lateral force/yaw coupling",
        unit: "N·s/rad",
        sign: "sign of N_β",
    },
    Describe {
        symbol: "Y_δ",
        key: "y_delta_n_per_rad",
        name: "control force",
        unit: "N/rad",
        sign: "positive",
    },
    Describe {
        symbol: "N_β",
        key: "n_beta_nm_per_rad",
        name: "static directional stability",
        unit: "N·m/rad",
        sign: "positive understeer, negative oversteer",
    },
    Describe {
        symbol: "N_r",
        key: "n_r_nms_per_rad",
        name: "yaw damping",
        unit: "N·m·s/rad",
        sign: "always negative",
    },
    Describe {
        symbol: "N_δ",
        key: "n_delta_nm_per_rad",
        name: "control moment",
        unit: "N·m/rad",
        sign: "positive",
    },
];

impl Bicycle {
    pub fn wheelbase_m(&self) -> f64 {
        self.a_m + self.b_m
    }

    /// b·C_r − a·C_f, N·m/rad, taken as exactly zero within rounding of its two terms (the
    /// neutral car is placed by a division that leaves ~1e-16 of them).
    pub fn n_beta_nm_per_rad(&self) -> f64 {
        let (rear, front) = (self.b_m * self.cr_n_per_rad, self.a_m * self.cf_n_per_rad);
        let n = rear - front;
        if n.abs() <= 1e-12 * (rear.abs() + front.abs()) {
            0.0
        } else {
            n
        }
    }

    /// The derivatives at speed `v_mps` (NOTES.md): Y_β = −(C_f + C_r), Y_r = (b·C_r − a·C_f)/V,
    /// Y_δ = C_f, N_β = b·C_r − a·C_f, N_r = −(a²·C_f + b²·C_r)/V, N_δ = a·C_f.
    pub fn derivatives(&self, v_mps: f64) -> Derivatives {
        let (a, b, cf, cr) = (self.a_m, self.b_m, self.cf_n_per_rad, self.cr_n_per_rad);
        let n_beta = self.n_beta_nm_per_rad();
        Derivatives {
            v_mps,
            y_beta_n_per_rad: -(cf + cr),
            y_r_ns_per_rad: n_beta / v_mps,
            y_delta_n_per_rad: cf,
            n_beta_nm_per_rad: n_beta,
            n_r_nms_per_rad: -(a * a * cf + b * b * cr) / v_mps,
            n_delta_nm_per_rad: a * cf,
        }
    }

    /// x' = A·x + B·δ for x = (β, r) at speed `v_mps`.
    pub fn state_space(&self, v_mps: f64) -> ([[f64; 2]; 2], [f64; 2]) {
        let d = self.derivatives(v_mps);
        let (mv, iz) = (self.mass_kg * v_mps, self.yaw_inertia_kgm2);
        (
            [
                [d.y_beta_n_per_rad / mv, d.y_r_ns_per_rad / mv - 1.0],
                [d.n_beta_nm_per_rad / iz, d.n_r_nms_per_rad / iz],
            ],
            [d.y_delta_n_per_rad / mv, d.n_delta_nm_per_rad / iz],
        )
    }

    /// Whether every parameter is finite and mass, inertia, wheelbase and both stiffnesses are
    /// positive: what the closed forms need.
    pub fn is_usable(&self) -> bool {
        let all = [
            self.mass_kg,
            self.yaw_inertia_kgm2,
            self.a_m,
            self.b_m,
            self.cf_n_per_rad,
            self.cr_n_per_rad,
        ];
        all.iter().all(|x| x.is_finite())
            && self.mass_kg > 0.0
            && self.yaw_inertia_kgm2 > 0.0
            && self.wheelbase_m() > 0.0
            && self.cf_n_per_rad > 0.0
            && self.cr_n_per_rad > 0.0
    }
}

impl Derivatives {
    /// The six values in [`DESCRIBE`] order.
    pub fn values(&self) -> [f64; 6] {
        [
            self.y_beta_n_per_rad,
            self.y_r_ns_per_rad,
            self.y_delta_n_per_rad,
            self.n_beta_nm_per_rad,
            self.n_r_nms_per_rad,
            self.n_delta_nm_per_rad,
        ]
    }
}
