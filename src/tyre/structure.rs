//! The structural parameters of the MF-Swift-style tyre (the rigid ring and enveloping): the rigid
//! ring's belt, sidewalls and residual stiffness, the contact length and the enveloping cams,
//! from a property file's `[INERTIA]`, `[STRUCTURAL]` and `[CONTACT_PATCH]` keys (MF-Swift 6.1
//! names), with a documented estimate for every key the file leaves out.
//!
//! What the file gives is used as it stands:
//! * sidewall stiffnesses from the rim-fixed, free-tyre frequencies: c_bx = c_bz =
//!   BELT_MASS·(2π·FREQ_LONG)², c_bθ = BELT_IYY·(2π·FREQ_WINDUP)²; damping 2·ζ·√(c·m) with
//!   DAMP_LONG, DAMP_WINDUP; the residual vertical damping DAMP_RESIDUAL·c_rz;
//! * half the contact length a = R0·(Q_RA2·ρ/R0 + Q_RA1·√(ρ/R0)), ρ = Fz/c_z the deflection;
//! * the cams: a_e = ELLIPS_LENGTH·R0, b_e = ELLIPS_HEIGHT·R0, c_e = ELLIPS_ORDER, their distance
//!   l_s = ELLIPS_SHIFT·a, valid up to ELLIPS_MAX_STEP.
//!
//! The residual stiffness closes the series chain so that the ring reproduces the overall static
//! stiffnesses: vertically 1/c_rz = 1/c_z − 1/c_bz; longitudinally the sidewall translation, the
//! wind-up at the loaded radius r_l, the residual spring and the tread of the contact patch
//! (a/Kxκ, what the contact-patch lag of length a holds at standstill) add up to 1/c_x:
//! 1/c_rx = 1/c_x − 1/c_bx − r_l·Re/c_bθ − a/Kxκ (Fx acts at the loaded radius r_l; the
//! belt's rotation moves the contact point by the effective rolling radius Re). The residual spring is massless and in series
//! with the contact-patch lag, so the ring carries it as extra lag length Kxκ/c_rx.
//!
//! Estimates when the file is silent (FS teams' fitted files usually are), each calibrated on
//! the MF 6.1 sample car file of MF-Tyre/MF-Swift (7 kg belt, 80 Hz, 70 Hz, 315 kN/m):
//! * VERTICAL_STIFFNESS: FNOMIN deflects the tyre by 4 % of R0 (sample 5.4 %, team slick 2.7 %);
//! * LONGITUDINAL_STIFFNESS (MF 5.2, PAC2002): Kxκ/σκ with the file's PTX relaxation length, so
//!   that the ring relaxes over the same σκ as the slip relaxation; an MF 6.x file without it has
//!   no transient tyre at all (its slip relaxation needs it);
//! * BELT_MASS: 10 kg/m² over the tread, 2π·R0·WIDTH (6.3 kg for the sample's 7 kg);
//! * BELT_IYY: BELT_MASS at the mean of the rim and free radii (0.66 kg·m² for the sample's 0.6);
//! * FREQ_LONG: the sidewall holds 18 % of the vertical compliance, as in the sample;
//! * FREQ_WINDUP: the wind-up holds 89 % of the longitudinal compliance the tread and the
//!   sidewall translation leave, as in the sample;
//! * Q_RA1, Q_RA2: a = 0.55·√(2·R0·ρ), 55 % of the half chord of the undeformed circle. That is
//!   the sample's contact length within 2 %, and for the team's slick the length of a patch
//!   carrying FNOMIN at the inflation pressure over 80 % of the section width;
//! * DAMP_LONG, DAMP_WINDUP 0.04, DAMP_RESIDUAL 0.002 s, ELLIPS_SHIFT 0.8, ELLIPS_LENGTH 1,
//!   ELLIPS_HEIGHT 1, ELLIPS_ORDER 1.8: the sample's values, typical of MF-Swift files;
//!   ELLIPS_MAX_STEP the sample's 25 mm scaled with R0;
//! * WIDTH 0.65·R0 and RIM_RADIUS 0.65·R0 when the file has neither (the sample's ratios).

use std::f64::consts::PI;

use super::Operating;
use super::envelope::Cams;
use super::mf::{MagicFormula, MfError};
use super::relaxation::{carcass_stiffnesses, increments, relaxation_lengths};
use super::ring::Ring;
use super::tir::PropertyFile;

/// What a structural key must satisfy.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Rule {
    Positive,
    NotNegative,
}

/// The MF-Swift keys trackside reads, in file order, with their rule and the largest value a
/// tyre has (unit after it): belt 500 kg and 100 kg·m², frequencies 1 kHz, damping ratios 2,
/// the residual damping time 0.05 s (25 × the sample's), Q_RA* 10, cam sizes and shift 5 (× R0
/// or a), the order 10, a step of 1 m. A larger value would make a ring no step resolves.
const KEYS: &[(&str, Rule, f64, &str)] = &[
    ("BELT_MASS", Rule::Positive, 500.0, "kg"),
    ("BELT_IYY", Rule::Positive, 100.0, "kg·m²"),
    ("FREQ_LONG", Rule::Positive, 1000.0, "Hz"),
    ("FREQ_WINDUP", Rule::Positive, 1000.0, "Hz"),
    ("DAMP_LONG", Rule::NotNegative, 2.0, ""),
    ("DAMP_WINDUP", Rule::NotNegative, 2.0, ""),
    ("DAMP_RESIDUAL", Rule::NotNegative, 0.05, "s"),
    ("Q_RA1", Rule::NotNegative, 10.0, ""),
    ("Q_RA2", Rule::NotNegative, 10.0, ""),
    ("ELLIPS_SHIFT", Rule::Positive, 5.0, ""),
    ("ELLIPS_LENGTH", Rule::Positive, 5.0, ""),
    ("ELLIPS_HEIGHT", Rule::Positive, 5.0, ""),
    ("ELLIPS_ORDER", Rule::Positive, 10.0, ""),
    ("ELLIPS_MAX_STEP", Rule::Positive, 1.0, "m"),
];

/// The structural keys a property file gives, checked at load.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Given {
    values: Vec<(&'static str, f64)>,
}

impl Given {
    /// Reads the keys of [`KEYS`] the file gives; a value outside its range (below its rule or
    /// above its largest value) is an error naming the file, line and key.
    pub fn from_file(file: &PropertyFile) -> Result<Given, MfError> {
        let mut values = Vec::new();
        for &(key, rule, max, unit) in KEYS {
            let Some(value) = file.number(key) else {
                continue;
            };
            let line = file.line_of(key).unwrap_or(0);
            let origin = file.origin().to_string();
            match rule {
                Rule::Positive if value.is_nan() || value <= 0.0 => {
                    return Err(MfError::NotPositive {
                        file: origin,
                        line,
                        key,
                        value,
                    });
                }
                Rule::NotNegative if value.is_nan() || value < 0.0 => {
                    return Err(MfError::Negative {
                        file: origin,
                        line,
                        key,
                        value,
                    });
                }
                _ if value > max => {
                    return Err(MfError::OutOfRange {
                        file: origin,
                        line,
                        key,
                        value,
                        must: format!("at most {max} {unit}").trim_end().to_string(),
                    });
                }
                _ => values.push((key, value)),
            }
        }
        Ok(Given { values })
    }

    /// How many of the structural keys the file gives.
    pub fn count(&self) -> usize {
        self.values.len()
    }

    fn get(&self, key: &str) -> Option<f64> {
        self.values.iter().find(|(k, _)| *k == key).map(|(_, v)| *v)
    }
}

/// Where a parameter's value comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    File,
    /// Estimated, and how.
    Estimated(&'static str),
}

/// One parameter the transient tyre uses, as the screen and `tyre_ring.csv` list it.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub key: &'static str,
    pub value: f64,
    pub unit: &'static str,
    pub source: Source,
}

/// Everything stages 2 and 3 need at one load.
#[derive(Debug, Clone, PartialEq)]
pub struct Structure {
    pub ring: Ring,
    pub cams: Cams,
    /// Half the contact length a, m.
    pub half_contact_length_m: f64,
    /// Kxκ at this load, N.
    pub slip_stiffness_n: f64,
    /// The overall static stiffnesses c_x, c_z (N/m) and the residual longitudinal one c_rx.
    pub overall_x_n_per_m: f64,
    pub overall_z_n_per_m: f64,
    pub residual_x_n_per_m: f64,
    /// The file's keys and the estimates, with their sources.
    pub parameters: Vec<Parameter>,
}

/// A number the ring derives from its parameters, as the screen and `tyre_ring.csv` list it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DerivedNumber {
    pub name: &'static str,
    pub value: f64,
    /// `Hz`, `m`, `N/m` or `N`.
    pub unit: &'static str,
    /// For the ring's static stiffnesses in series: the overall one they must equal.
    pub overall: Option<f64>,
}

impl Structure {
    /// The free frequencies (FREQ_LONG, FREQ_WINDUP), the vertical frequency in contact, the
    /// contact length and lag, the residual stiffnesses, Kxκ, and the overall static
    /// stiffnesses each followed by the ring's in series.
    pub fn derived(&self) -> Vec<DerivedNumber> {
        let ring = &self.ring;
        let [long, _, windup] = ring.free_frequencies_hz();
        let (ring_z, ring_x) = ring.static_stiffnesses(self.slip_stiffness_n);
        let number = |name, value, unit| DerivedNumber {
            name,
            value,
            unit,
            overall: None,
        };
        let series = |name, value, overall| DerivedNumber {
            name,
            value,
            unit: "N/m",
            overall: Some(overall),
        };
        vec![
            number("FREQ_LONG free", long, "Hz"),
            number("FREQ_WINDUP free", windup, "Hz"),
            number(
                "vertical contact",
                ring.vertical_contact_frequency_hz(),
                "Hz",
            ),
            number("a half contact", self.half_contact_length_m, "m"),
            number("σ_c contact lag", ring.contact_lag_m, "m"),
            number("Kxκ slip stiff.", self.slip_stiffness_n, "N"),
            number("c_rx residual", self.residual_x_n_per_m, "N/m"),
            number("c_rz residual", ring.residual_z_n_per_m, "N/m"),
            number("c_x overall", self.overall_x_n_per_m, "N/m"),
            series("c_x ring series", ring_x, self.overall_x_n_per_m),
            number("c_z overall", self.overall_z_n_per_m, "N/m"),
            series("c_z ring series", ring_z, self.overall_z_n_per_m),
        ]
    }
}

/// Collects parameters as they are taken from the file or estimated.
struct Taken<'a> {
    given: &'a Given,
    parameters: Vec<Parameter>,
}

impl Taken<'_> {
    /// Lists a parameter and gives its value.
    fn record(&mut self, key: &'static str, value: f64, unit: &'static str, source: Source) -> f64 {
        self.parameters.push(Parameter {
            key,
            value,
            unit,
            source,
        });
        value
    }

    /// `given`, else `estimate()` with `how`.
    fn given_or(
        &mut self,
        key: &'static str,
        unit: &'static str,
        given: Option<f64>,
        how: &'static str,
        estimate: impl FnOnce() -> f64,
    ) -> f64 {
        match given {
            Some(v) => self.record(key, v, unit, Source::File),
            None => self.record(key, estimate(), unit, Source::Estimated(how)),
        }
    }

    /// The file's value of structural `key`, else `estimate()` with `how`.
    fn key(
        &mut self,
        key: &'static str,
        unit: &'static str,
        how: &'static str,
        estimate: impl FnOnce() -> f64,
    ) -> f64 {
        let given = self.given.get(key);
        self.given_or(key, unit, given, how, estimate)
    }

    /// A coefficient the Magic Formula reads (0 when the file leaves it out).
    fn coefficient(
        &mut self,
        key: &'static str,
        unit: &'static str,
        value: f64,
        how: &'static str,
        estimate: impl FnOnce() -> f64,
    ) -> f64 {
        self.given_or(key, unit, (value > 0.0).then_some(value), how, estimate)
    }

    /// Half the contact length a at the deflection ρ, m, from Q_RA1, Q_RA2 or estimated.
    fn half_contact_length(&mut self, r0: f64, deflection: f64) -> Result<f64, String> {
        let (ra1, ra2) = (self.given.get("Q_RA1"), self.given.get("Q_RA2"));
        let from_file = r0
            * (ra2.unwrap_or(0.0) * deflection / r0
                + ra1.unwrap_or(0.0) * (deflection / r0).sqrt());
        if from_file > 0.0 {
            for (key, value) in [("Q_RA1", ra1), ("Q_RA2", ra2)] {
                self.given_or(key, "-", value, "0 (the file gives the other)", || 0.0);
            }
            return Ok(from_file);
        }
        let a = CONTACT_CHORD_SHARE * (2.0 * r0 * deflection).sqrt();
        let how = if ra1.is_some() || ra2.is_some() {
            "the file's Q_RA1, Q_RA2 give no length; a = 0.55·√(2·R0·ρ)"
        } else {
            "half contact length a = 0.55·√(2·R0·ρ)"
        };
        self.record("Q_RA1, Q_RA2", a, "m (a)", Source::Estimated(how));
        if a.is_nan() || a <= 0.0 {
            return Err(format!(
                "no contact length at a deflection of {deflection} m"
            ));
        }
        Ok(a)
    }

    /// The enveloping cams of a tyre of free radius `r0` and half contact length `a`.
    fn cams(&mut self, r0: f64, a: f64) -> Cams {
        let shift = self.key("ELLIPS_SHIFT", "-", "typical value", || 0.8);
        let length = self.key("ELLIPS_LENGTH", "-", "typical value", || 1.0);
        let height = self.key("ELLIPS_HEIGHT", "-", "typical value", || 1.0);
        let order = self.key("ELLIPS_ORDER", "-", "typical value", || 1.8);
        let max_step = self.key("ELLIPS_MAX_STEP", "m", "25 mm scaled with R0", || {
            SAMPLE_MAX_STEP_M * r0 / SAMPLE_RADIUS_M
        });
        Cams {
            length_m: length * r0,
            height_m: height * r0,
            order,
            shift_m: shift * a,
            max_step_m: max_step,
        }
    }
}

/// The enveloping cams of a tyre carrying `load_n` at `vertical_stiffness_n_per_m`: from the
/// property file's keys when there is one, else (or for keys it lacks) the estimates, with a
/// free radius `radius_m` (the file's own when there is one). The ride's enveloped road uses it.
pub fn enveloping_cams(
    mf: Option<&MagicFormula>,
    radius_m: f64,
    load_n: f64,
    vertical_stiffness_n_per_m: f64,
) -> Result<Cams, String> {
    let none = Given::default();
    let mut taken = Taken {
        given: mf.map_or(&none, |mf| &mf.structure),
        parameters: Vec::new(),
    };
    let r0 = mf.map_or(radius_m, |mf| mf.coefficients.unloaded_radius);
    let a = taken.half_contact_length(r0, load_n.max(1.0) / vertical_stiffness_n_per_m)?;
    Ok(taken.cams(r0, a))
}

/// Share of the vertical compliance the sidewall holds, and of the longitudinal compliance
/// left after the tread and the sidewall translation the wind-up holds (the sample's).
const SIDEWALL_VERTICAL_SHARE: f64 = 0.18;
const WINDUP_SHARE: f64 = 0.89;
/// Mass of tread and belt per area of tread, kg/m².
const BELT_AREAL_MASS: f64 = 10.0;
/// Contact half length over the half chord of the undeformed circle.
const CONTACT_CHORD_SHARE: f64 = 0.55;
/// The sample car tyre's ELLIPS_MAX_STEP and free radius, m.
const SAMPLE_MAX_STEP_M: f64 = 0.025;
const SAMPLE_RADIUS_M: f64 = 0.3943;

/// The structure of `mf` at the free-rolling point `op` (its load, pressure and speed), or why
/// the file's values do not make a ring.
pub fn structure(mf: &MagicFormula, op: &Operating) -> Result<Structure, String> {
    let c = &mf.coefficients;
    let mut taken = Taken {
        given: &mf.structure,
        parameters: Vec::new(),
    };
    let r0 = c.unloaded_radius;
    let fz = op.fz_n.max(1.0);
    let (_, dpi) = increments(mf, op);
    let cz_nominal = taken.coefficient(
        "VERTICAL_STIFFNESS",
        "N/m",
        c.vertical_stiffness,
        "FNOMIN deflects 4 % of R0",
        || c.fnomin / (0.04 * r0),
    );
    let cz = cz_nominal * (1.0 + c.pfz1 * dpi);
    // The effective rolling radius is the MF's, with the estimated stiffness when the file
    // has none (the MF alone would then take no compression at all).
    let with_stiffness = (c.vertical_stiffness <= 0.0).then(|| {
        let mut estimated = mf.clone();
        estimated.coefficients.vertical_stiffness = cz_nominal;
        estimated
    });
    let radius_mf = with_stiffness.as_ref().unwrap_or(mf);
    let at_rest = Operating {
        kappa: 0.0,
        alpha_rad: 0.0,
        ..*op
    };
    let kxk = mf.evaluate(&at_rest).kxk_n;
    if kxk.is_nan() || kxk <= 0.0 {
        return Err(format!("no positive slip stiffness at {fz:.0} N"));
    }
    let (key, unit) = ("LONGITUDINAL_STIFFNESS", "N/m");
    let cx = match carcass_stiffnesses(mf, op)[0] {
        Some(cx) => taken.record(key, cx, unit, Source::File),
        None => {
            let sigma_kappa = relaxation_lengths(mf, op)?.sigma_kappa_m;
            let how = "Kxκ over the PTX relaxation length";
            taken.record(key, kxk / sigma_kappa, unit, Source::Estimated(how))
        }
    };
    let deflection = fz / cz;
    let a = taken.half_contact_length(r0, deflection)?;
    let width = taken.coefficient("WIDTH", "m", c.width, "0.65·R0", || 0.65 * r0);
    let rim = taken.coefficient("RIM_RADIUS", "m", c.rim_radius, "0.65·R0", || 0.65 * r0);
    let mass = taken.key("BELT_MASS", "kg", "10 kg/m² of tread", || {
        BELT_AREAL_MASS * 2.0 * PI * r0 * width
    });
    let inertia = taken.key("BELT_IYY", "kg·m²", "belt mass at (R0 + rim)/2", || {
        mass * (0.5 * (r0 + rim)).powi(2)
    });
    let freq_long = taken.key(
        "FREQ_LONG",
        "Hz",
        "sidewall holds 18 % of vertical compliance",
        || (cz / SIDEWALL_VERTICAL_SHARE / mass).sqrt() / (2.0 * PI),
    );
    let c_side = mass * (2.0 * PI * freq_long).powi(2);
    let loaded_radius = r0 - deflection;
    let (re, _) = radius_mf.rolling_radius(&at_rest);
    // Fx acts at the loaded radius; the belt's rotation moves the contact point by Re.
    let windup_lever_m2 = loaded_radius * re;
    let tread = a / kxk;
    let left = 1.0 / cx - 1.0 / c_side - tread;
    let freq_windup = taken.key(
        "FREQ_WINDUP",
        "Hz",
        "wind-up holds 89 % of what is left",
        || {
            let c_windup = windup_lever_m2 / (WINDUP_SHARE * left.max(0.0));
            (c_windup / inertia).sqrt() / (2.0 * PI)
        },
    );
    let c_windup = inertia * (2.0 * PI * freq_windup).powi(2);
    let damp_long = taken.key("DAMP_LONG", "-", "typical value", || 0.04);
    let damp_windup = taken.key("DAMP_WINDUP", "-", "typical value", || 0.04);
    let damp_residual = taken.key("DAMP_RESIDUAL", "s", "typical value", || 0.002);
    let cams = taken.cams(r0, a);

    let residual_z_compliance = 1.0 / cz - 1.0 / c_side;
    if residual_z_compliance <= 0.0 {
        return Err(format!(
            "the sidewall (BELT_MASS, FREQ_LONG: {:.0} kN/m) is softer than the whole tyre \
             (VERTICAL_STIFFNESS {:.0} kN/m): no residual stiffness is left",
            c_side / 1e3,
            cz / 1e3
        ));
    }
    let residual_x_compliance = left - windup_lever_m2 / c_windup;
    if residual_x_compliance <= 0.0 {
        return Err(format!(
            "sidewall, wind-up (FREQ_LONG, FREQ_WINDUP) and tread (a/Kxκ) together are softer \
             than LONGITUDINAL_STIFFNESS {:.0} kN/m: no residual stiffness is left",
            cx / 1e3
        ));
    }
    let c_rz = 1.0 / residual_z_compliance;
    let c_rx = 1.0 / residual_x_compliance;
    let radius_at = |load: f64| {
        radius_mf
            .rolling_radius(&Operating {
                fz_n: load,
                ..at_rest
            })
            .0
    };
    let rolling_radius_per_n = (radius_at(1.01 * fz) - radius_at(0.99 * fz)) / (0.02 * fz);
    let ring = Ring {
        belt_mass_kg: mass,
        belt_inertia_kgm2: inertia,
        sidewall_x_n_per_m: c_side,
        sidewall_z_n_per_m: c_side,
        sidewall_windup_nm_per_rad: c_windup,
        damping_x_ns_per_m: 2.0 * damp_long * (c_side * mass).sqrt(),
        damping_z_ns_per_m: 2.0 * damp_long * (c_side * mass).sqrt(),
        damping_windup_nms_per_rad: 2.0 * damp_windup * (c_windup * inertia).sqrt(),
        residual_z_n_per_m: c_rz,
        residual_damping_z_ns_per_m: damp_residual * c_rz,
        contact_lag_m: a + kxk / c_rx,
        slip_stiffness_n: kxk,
        static_load_n: fz,
        loaded_radius_m: loaded_radius,
        rolling_radius_m: re,
        rolling_radius_per_n,
    };
    Ok(Structure {
        ring,
        cams,
        half_contact_length_m: a,
        slip_stiffness_n: kxk,
        overall_x_n_per_m: cx,
        overall_z_n_per_m: cz,
        residual_x_n_per_m: c_rx,
        parameters: taken.parameters,
    })
}
