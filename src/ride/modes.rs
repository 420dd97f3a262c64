//! Natural frequencies and modal damping ratios of the coupled half car (nalgebra eigen-solves).
//!
//! Damped modes are the eigenvalues λ of the first-order matrix A: a complex pair gives
//! ω_n = |λ| and ζ = −Re λ/|λ|; an overdamped mode's two real roots λ₁, λ₂ give ω_n = sqrt(λ₁λ₂)
//! and ζ = −(λ₁ + λ₂)/(2ω_n). Names come from the undamped modes (K·φ = ω²·M·φ): the two with the
//! most body energy are heave and pitch, the others the wheel hops, matched by frequency order.
//! A nominal ζ = c/Cc is not the modal damping of the coupled model (NOTES.md).

use nalgebra::{Complex, SymmetricEigen};

use super::model::{FRONT, HalfCar, Mat4, REAR};

/// One mode of the half car.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// "body heave", "body pitch", "front wheel hop", "rear wheel hop".
    pub name: &'static str,
    /// The axle whose body point or wheel moves most in the mode (0 front, 1 rear).
    pub axle: usize,
    pub undamped_f_hz: f64,
    /// ω_n/2π of the damped mode.
    pub f_hz: f64,
    pub zeta: f64,
    /// c/Cc of `axle` (portfolio §2.3), the figure the modal ζ is shown beside.
    pub nominal_zeta: f64,
}

/// The four modes with dampers [C_f, C_r]; `critical` gives the nominal ζ.
pub fn modes(car: &HalfCar, dampers: [f64; 2], critical: [f64; 2]) -> Result<Vec<Mode>, String> {
    let undamped = undamped_modes(car)?;
    let a = car.state_space(dampers).a;
    if a.iter().any(|v| !v.is_finite()) {
        return Err("the half car's matrices are not finite".into());
    }
    let roots = a
        .try_schur(f64::EPSILON, 10_000)
        .ok_or("the eigenvalue solve did not converge")?
        .complex_eigenvalues();
    let mut damped = pair_roots(roots.as_slice());
    if damped.len() != undamped.len() {
        return Err(format!(
            "found {} modes instead of {}",
            damped.len(),
            undamped.len()
        ));
    }
    damped.sort_by(|x, y| x.0.total_cmp(&y.0));
    Ok(undamped
        .into_iter()
        .zip(damped)
        .map(|((name, axle, omega), (omega_n, zeta))| Mode {
            name,
            axle,
            undamped_f_hz: omega / (2.0 * std::f64::consts::PI),
            f_hz: omega_n / (2.0 * std::f64::consts::PI),
            zeta,
            nominal_zeta: dampers[axle] / critical[axle],
        })
        .collect())
}

/// (ω_n, ζ) of each mode from the eigenvalues of A.
fn pair_roots(roots: &[Complex<f64>]) -> Vec<(f64, f64)> {
    let mut modes: Vec<(f64, f64)> = roots
        .iter()
        .filter(|r| r.im > 0.0)
        .map(|r| (r.norm(), -r.re / r.norm()))
        .collect();
    let mut real: Vec<f64> = roots.iter().filter(|r| r.im == 0.0).map(|r| r.re).collect();
    real.sort_by(f64::total_cmp);
    for pair in real.chunks_exact(2) {
        let omega_n = (pair[0] * pair[1]).abs().sqrt();
        modes.push((omega_n, -(pair[0] + pair[1]) / (2.0 * omega_n)));
    }
    modes
}

/// (name, dominant axle, ω) of the undamped modes, ascending in ω.
fn undamped_modes(car: &HalfCar) -> Result<Vec<(&'static str, usize, f64)>, String> {
    let mass = car.mass().diagonal();
    let scale = mass.map(|m| 1.0 / m.sqrt());
    let k = car.stiffness();
    let symmetric = Mat4::from_fn(|i, j| scale[i] * k[(i, j)] * scale[j]);
    let eigen = SymmetricEigen::try_new(symmetric, f64::EPSILON, 10_000)
        .ok_or("the undamped eigen-solve did not converge")?;
    // Energy shares per coordinate are the squared mass-normalised components.
    let mut found: Vec<(f64, [f64; 4], [f64; 4])> = (0..4)
        .map(|c| {
            let v = eigen.eigenvectors.column(c);
            let shape = [0, 1, 2, 3].map(|i| v[i] * scale[i]);
            (
                eigen.eigenvalues[c].max(0.0).sqrt(),
                [0, 1, 2, 3].map(|i| v[i] * v[i]),
                shape,
            )
        })
        .collect();
    found.sort_by(|x, y| (y.1[0] + y.1[1]).total_cmp(&(x.1[0] + x.1[1])));
    let (body, wheels) = found.split_at(2);
    let heave_first = body[0].1[0] >= body[1].1[0];
    let front_first = wheels[0].1[2] >= wheels[1].1[2];
    let body_axle = |shape: &[f64; 4]| {
        let front = (shape[0] + car.a_m * shape[1]).abs();
        let rear = (shape[0] - car.b_m * shape[1]).abs();
        if front >= rear { FRONT } else { REAR }
    };
    let mut named = vec![
        (
            if heave_first {
                "body heave"
            } else {
                "body pitch"
            },
            body_axle(&body[0].2),
            body[0].0,
        ),
        (
            if heave_first {
                "body pitch"
            } else {
                "body heave"
            },
            body_axle(&body[1].2),
            body[1].0,
        ),
        (
            if front_first {
                "front wheel hop"
            } else {
                "rear wheel hop"
            },
            if front_first { FRONT } else { REAR },
            wheels[0].0,
        ),
        (
            if front_first {
                "rear wheel hop"
            } else {
                "front wheel hop"
            },
            if front_first { REAR } else { FRONT },
            wheels[1].0,
        ),
    ];
    named.sort_by(|x, y| x.2.total_cmp(&y.2));
    Ok(named)
}
