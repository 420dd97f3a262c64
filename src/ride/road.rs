//! Road inputs: ISO 8608 random roads, measured profiles (`x_m,z_m` CSV) and a single bump.
//!
//! ISO 8608:2016 displacement PSD G_d(n) = G_d(n₀)·(n/n₀)^−2, n₀ = 0.1 cycles/m, with the class
//! geometric means of NOTES.md. A synthesised ISO road is the sum of sinusoids of NOTES.md,
//! h(x) = Σ √(2·G_d(nᵢ)·Δn)·cos(2π·nᵢ·x + φᵢ), with nᵢ = i/L so the road repeats every L and
//! phases from a fixed seed; the sum is taken with a radix-2 FFT.
//!
//! A measured profile is refused at parse time, naming its line, when it is not a road a car
//! drives over: more than [`MAX_PROFILE_ROWS`] samples, samples closer than
//! [`MIN_PROFILE_SPACING_M`], longer than [`MAX_PROFILE_LENGTH_M`] from its first sample to its
//! last, or a height beyond ±[`MAX_PROFILE_HEIGHT_M`]. These keep the time-domain run over it
//! (one step per sample spacing at most) and its enveloping to a size that fits in memory.

use std::f64::consts::PI;
use std::path::Path;

use nalgebra::Complex;

use crate::setup::choice::{Choice, RoadClass};

/// Reference spatial frequency of ISO 8608, cycles/m.
pub const N0_CYCLES_PER_M: f64 = 0.1;

/// G_d(n₀) of an ISO 8608 class, m³: the geometric mean of the class, 16·4^k ×10⁻⁶ m³
/// for A (k = 0) to H (k = 7).
pub fn iso8608_gd_n0_m3(class: RoadClass) -> f64 {
    16.0e-6 * 4f64.powi(class.index() as i32)
}

/// G_d(n) = G_d(n₀)·(n/n₀)^−2, m³ (one-sided, per cycle/m).
pub fn iso8608_gd(gd_n0_m3: f64, n_cycles_per_m: f64) -> f64 {
    gd_n0_m3 * (N0_CYCLES_PER_M / n_cycles_per_m).powi(2)
}

/// The road the ride analysis runs on.
#[derive(Debug, Clone, PartialEq)]
pub enum RoadInput {
    /// A random road of an ISO 8608 class over the setup's band (frequency domain).
    Iso8608 { class: RoadClass, gd_n0_m3: f64 },
    /// A measured profile; `profile` holds the samples or why they could not be read.
    Profile {
        file: String,
        profile: Result<Profile, String>,
    },
    /// One (1 − cos) bump or cleat of `height_m` over `length_m`.
    Bump { height_m: f64, length_m: f64 },
}

impl RoadInput {
    /// One line for tables and the screen.
    pub fn describe(&self) -> String {
        self.describe_met(None)
    }

    /// [`RoadInput::describe`] with how the tyres meet the road in brackets after its name and
    /// before its details (`contact`, see [`super::contact::Contact::phrase`]), so that the name
    /// and the contact stay together when the line is cut at its first comma.
    pub fn describe_met(&self, contact: Option<&str>) -> String {
        let (name, details) = match self {
            RoadInput::Iso8608 { class, gd_n0_m3 } => (
                format!("ISO 8608 class {}", class.word()),
                Some(format!("G_d(n0) = {:.0}e-6 m³", gd_n0_m3 * 1e6)),
            ),
            RoadInput::Profile { file, profile } => match profile {
                Ok(p) => (
                    format!("profile {file}"),
                    Some(format!(
                        "{} samples over {:.1} m",
                        p.x_m.len(),
                        p.length_m()
                    )),
                ),
                Err(_) => (format!("profile {file} (unreadable)"), None),
            },
            RoadInput::Bump { height_m, length_m } => (
                format!("1-cos bump {:.0} mm high", height_m * 1e3),
                Some(format!("{length_m:.2} m long")),
            ),
        };
        let name = match contact {
            Some(contact) => format!("{name} ({contact})"),
            None => name,
        };
        match details {
            Some(details) => format!("{name}, {details}"),
            None => name,
        }
    }
}

/// A road profile: heights z at increasing distances x.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    pub x_m: Vec<f64>,
    pub z_m: Vec<f64>,
}

impl Profile {
    pub fn length_m(&self) -> f64 {
        self.x_m.last().copied().unwrap_or(0.0) - self.x_m.first().copied().unwrap_or(0.0)
    }

    /// Height at `x`, linear between samples and level beyond the ends.
    pub fn height_at(&self, x: f64) -> f64 {
        crate::numeric::interpolate(&self.x_m, &self.z_m, x)
    }

    /// The smallest sample spacing, m.
    pub fn min_spacing_m(&self) -> f64 {
        self.x_m
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    }
}

/// Most samples a profile may hold: 20 km at 0.1 m, or 200 m of laser profile at 1 mm.
pub const MAX_PROFILE_ROWS: usize = 200_000;
/// Closest two samples may be, m: finer than a tyre's contact patch resolves many times over.
pub const MIN_PROFILE_SPACING_M: f64 = 1e-3;
/// Longest a profile may be from its first sample to its last, m: a long endurance lap.
pub const MAX_PROFILE_LENGTH_M: f64 = 20_000.0;
/// Highest |z| of a sample, m: a road, not a cliff (a kerb or cleat is tens of mm).
pub const MAX_PROFILE_HEIGHT_M: f64 = 1.0;

/// The folder, relative to the project root, the shipped road profiles live in.
pub const ROADS_DIR: &str = "assets/roads";

/// Every shipped road profile: file name and text.
pub const ROADS: &[(&str, &str)] = &[
    (
        "b-class-sample.csv",
        include_str!("../../assets/roads/b-class-sample.csv"),
    ),
    (
        "cleat-step.csv",
        include_str!("../../assets/roads/cleat-step.csv"),
    ),
];

/// Reads a profile the setup names, relative to the setup's folder. As for tyre files
/// (`setup::files::read`), a path into `assets/roads/` at a file trackside ships falls back
/// to the built-in copy when the file is not there.
pub fn read_profile(path: &str, base_dir: &Path) -> Result<Profile, String> {
    let full = base_dir.join(path);
    if crate::file_io::is_taken(&full) {
        let text = crate::file_io::read_text(&full)
            .map_err(|e| format!("{}: cannot be read: {e}", full.display()))?;
        return parse_profile(&text, &full.display().to_string());
    }
    let normalised = path.replace('\\', "/");
    let shipped = normalised.rsplit_once('/').and_then(|(dir, name)| {
        dir.ends_with(ROADS_DIR)
            .then(|| ROADS.iter().find(|(n, _)| *n == name))
            .flatten()
    });
    match shipped {
        Some((_, text)) => parse_profile(text, &format!("(built-in) {path}")),
        None => Err(format!(
            "road profile \"{path}\" not found (looked in {})",
            full.display()
        )),
    }
}

/// Parses `x_m,z_m` CSV (a header row naming both columns; `#` starts a comment line).
/// Errors name `file` and the line.
pub fn parse_profile(text: &str, file: &str) -> Result<Profile, String> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = reader
        .headers()
        .map_err(|e| format!("{file}: {e}"))?
        .clone();
    let column = |name: &str| {
        headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("{file}: no `{name}` column (the header must name x_m and z_m)"))
    };
    let (ix, iz) = (column("x_m")?, column("z_m")?);
    let mut profile = Profile {
        x_m: Vec::new(),
        z_m: Vec::new(),
    };
    for record in reader.records() {
        let record = record.map_err(|e| format!("{file}: {e}"))?;
        let line = record.position().map_or(0, |p| p.line());
        let value = |i: usize, name: &str| -> Result<f64, String> {
            let text = record.get(i).unwrap_or("");
            match text.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!(
                    "{file} line {line}: {name} `{text}` is not a number"
                )),
            }
        };
        let (x, z) = (value(ix, "x_m")?, value(iz, "z_m")?);
        check_sample(&profile, x, z).map_err(|why| format!("{file} line {line}: {why}"))?;
        profile.x_m.push(x);
        profile.z_m.push(z);
    }
    if profile.x_m.len() < 2 {
        return Err(format!("{file}: needs at least two samples"));
    }
    Ok(profile)
}

/// Why the sample (`x`, `z`) cannot follow the samples of `profile`, if it cannot: x must
/// increase by at least [`MIN_PROFILE_SPACING_M`], and the profile stay within
/// [`MAX_PROFILE_ROWS`], [`MAX_PROFILE_LENGTH_M`] and [`MAX_PROFILE_HEIGHT_M`].
fn check_sample(profile: &Profile, x: f64, z: f64) -> Result<(), String> {
    if profile.x_m.len() >= MAX_PROFILE_ROWS {
        return Err(format!(
            "more than {MAX_PROFILE_ROWS} samples; a profile may have at most that many"
        ));
    }
    if z.abs() > MAX_PROFILE_HEIGHT_M {
        return Err(format!(
            "z_m {z} is out of range; a road height must be within ±{MAX_PROFILE_HEIGHT_M} m"
        ));
    }
    let (Some(&first), Some(&last)) = (profile.x_m.first(), profile.x_m.last()) else {
        return Ok(());
    };
    if x <= last {
        return Err(format!("x_m {x} does not increase (previous {last})"));
    }
    if x - last < MIN_PROFILE_SPACING_M {
        return Err(format!(
            "x_m {x} is {:.3e} m after the previous sample {last}; samples must be at least \
             {MIN_PROFILE_SPACING_M} m apart",
            x - last
        ));
    }
    if x - first > MAX_PROFILE_LENGTH_M {
        return Err(format!(
            "x_m {x} makes the profile {:.3e} m long from its first sample {first}; a profile \
             may be at most {MAX_PROFILE_LENGTH_M} m long",
            x - first
        ));
    }
    Ok(())
}

/// Height of the (1 − cos) bump at distance `x` from its start.
pub fn bump_height_at(height_m: f64, length_m: f64, x: f64) -> f64 {
    if (0.0..=length_m).contains(&x) {
        0.5 * height_m * (1.0 - (2.0 * PI * x / length_m).cos())
    } else {
        0.0
    }
}

/// A synthesised ISO 8608 road that repeats every `length_m`: `heights[k]` at x = k·dx.
#[derive(Debug, Clone, PartialEq)]
pub struct SynthRoad {
    pub dx_m: f64,
    pub length_m: f64,
    pub heights_m: Vec<f64>,
}

impl SynthRoad {
    /// At least `length_m` long (the next power of two of samples) with spacing at most `dx_m`,
    /// components nᵢ = i/L inside `band`, phases from `seed`.
    pub fn iso8608(gd_n0_m3: f64, band: [f64; 2], length_m: f64, dx_m: f64, seed: u64) -> Self {
        let samples = ((length_m / dx_m).ceil() as usize)
            .next_power_of_two()
            .max(2);
        let dn = 1.0 / length_m;
        let mut spectrum = vec![Complex::new(0.0, 0.0); samples];
        let mut phases = SplitMix64(seed);
        for (i, bin) in spectrum.iter_mut().enumerate().take(samples / 2).skip(1) {
            let n = i as f64 / length_m;
            let phase = 2.0 * PI * phases.next_unit();
            if n >= band[0] && n <= band[1] {
                let amplitude = (2.0 * iso8608_gd(gd_n0_m3, n) * dn).sqrt();
                *bin = Complex::from_polar(amplitude, phase);
            }
        }
        fft_inverse(&mut spectrum);
        SynthRoad {
            dx_m: length_m / samples as f64,
            length_m,
            heights_m: spectrum.iter().map(|c| c.re).collect(),
        }
    }

    /// Height at `x` (periodic, linear between samples).
    pub fn height_at(&self, x: f64) -> f64 {
        let n = self.heights_m.len();
        let s = (x / self.dx_m).rem_euclid(n as f64);
        let k = (s.floor() as usize).min(n - 1);
        let t = s - k as f64;
        self.heights_m[k] * (1.0 - t) + self.heights_m[(k + 1) % n] * t
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014): a small deterministic generator for the phases.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn next_unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// In-place x_k = Σ_i X_i·e^(+2πi·ik/N) (unnormalised inverse DFT), N a power of two;
/// iterative radix-2 Cooley-Tukey.
fn fft_inverse(data: &mut [Complex<f64>]) {
    let n = data.len();
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            data.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let step = Complex::from_polar(1.0, 2.0 * PI / len as f64);
        for start in (0..n).step_by(len) {
            let mut w = Complex::new(1.0, 0.0);
            for k in 0..len / 2 {
                let u = data[start + k];
                let v = data[start + k + len / 2] * w;
                data[start + k] = u + v;
                data[start + k + len / 2] = u - v;
                w *= step;
            }
        }
        len <<= 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iso_classes_are_the_geometric_means() {
        assert_eq!(iso8608_gd_n0_m3(RoadClass::A), 16e-6);
        assert!((iso8608_gd_n0_m3(RoadClass::C) - 256e-6).abs() < 1e-18);
        assert!((iso8608_gd_n0_m3(RoadClass::H) - 262_144e-6).abs() < 1e-15);
    }

    #[test]
    fn the_fft_sums_the_cosines() {
        // Direct sum of two components against the FFT.
        let n = 64;
        let mut data = vec![Complex::new(0.0, 0.0); n];
        data[3] = Complex::from_polar(0.5, 0.3);
        data[10] = Complex::from_polar(0.2, -1.1);
        let mut fft = data.clone();
        fft_inverse(&mut fft);
        for (k, value) in fft.iter().enumerate() {
            let x = k as f64 / n as f64;
            let direct =
                0.5 * (2.0 * PI * 3.0 * x + 0.3).cos() + 0.2 * (2.0 * PI * 10.0 * x - 1.1).cos();
            assert!((value.re - direct).abs() < 1e-12);
        }
    }

    #[test]
    fn a_synthesised_road_has_the_band_variance() {
        // Over one period the variance of the sum is Σ Aᵢ²/2 = Σ G_d(nᵢ)·Δn (Parseval), and that
        // sum is within its end corrections of ∫ G_d dn = G0·n0²·(1/n1 − 1/n2).
        let road = SynthRoad::iso8608(256e-6, [0.05, 5.0], 400.0, 0.05, 7);
        let var = road.heights_m.iter().map(|h| h * h).sum::<f64>() / road.heights_m.len() as f64;
        let sum: f64 = (20..=2000)
            .map(|i| iso8608_gd(256e-6, i as f64 / 400.0) / 400.0)
            .sum();
        assert!((var / sum - 1.0).abs() < 1e-9, "{var} vs {sum}");
        let integral = 256e-6 * 0.01 * (1.0 / 0.05 - 1.0 / 5.0);
        assert!((var / integral - 1.0).abs() < 0.03, "{var} vs {integral}");
    }

    #[test]
    fn profile_errors_name_file_and_line() {
        let err = parse_profile("x_m,z_m\n0,0\n1,oops\n", "road.csv").unwrap_err();
        assert!(err.contains("road.csv line 3"), "{err}");
        let err = parse_profile("x_m,z_m\n0,0\n0,1\n", "road.csv").unwrap_err();
        assert!(err.contains("line 3") && err.contains("increase"), "{err}");
        let err = parse_profile("x,z\n0,0\n", "road.csv").unwrap_err();
        assert!(err.contains("x_m"), "{err}");
    }

    #[test]
    fn profiles_interpolate_and_hold_their_ends() {
        let p = parse_profile("# comment\nx_m,z_m\n0,0\n2,0.02\n", "p.csv").unwrap();
        assert_eq!(p.height_at(1.0), 0.01);
        assert_eq!(p.height_at(-5.0), 0.0);
        assert_eq!(p.height_at(9.0), 0.02);
    }

    #[test]
    fn shipped_profiles_parse() {
        for (name, text) in ROADS {
            assert!(parse_profile(text, name).is_ok(), "{name}");
        }
    }
}
