//! Reader for MF-Tyre / TYDEX tyre property files (`.tir`): MF 5.2 (`FITTYP` 6 or 21),
//! MF 6.1 (61), MF 6.2 (62) and PAC2002 (`PROPERTY_FILE_FORMAT = 'PAC2002'`, no `FITTYP`).
//!
//! # Syntax
//!
//! * `[SECTION]` headers; `KEY = value` lines. Keys are case-insensitive and stored upper-case.
//! * `$` or `!` starts a comment, on a line of its own or after a value, except inside a
//!   quoted text (`'a $ b'` is a text).
//! * Values are numbers (`-9.81`, `1e-5`, `.5`, `9.9376e-006`) or texts in single quotes
//!   (`'meter'`). Anything else (an empty value, `MASS = kg`, `1 2`) is an error.
//! * LF or CRLF line ends, blank lines, a leading byte-order mark. A file that is not UTF-8 is
//!   read as Latin-1 (old tools write `°` or `µ` in comments).
//! * Tables such as `[SHAPE]` or `[DEFLECTION_LOAD_CURVE]`: a `{radial width}` line names the
//!   columns and the rows of numbers below it are kept as they are ([`PropertyFile::table`]).
//!
//! Lookups ignore sections, so a key may appear only once in the whole file. The one exception
//! is `[UNITS]`: its keys (`LENGTH`, `FORCE`, `ANGLE`, `MASS`, `TIME`) live apart, because
//! `MASS` is both a unit (`[UNITS]`) and the tyre mass (`[INERTIA]`) in every MF 6.x file. Read
//! them with [`PropertyFile::unit`]; [`PropertyFile::keys`], [`PropertyFile::number`] and
//! [`PropertyFile::text`] never see them.
//!
//! Every problem in a file is collected and reported together, one per line, as
//! `file:line: KEY: problem`, so that the file can be fixed in one go.
//!
//! # Units
//!
//! [`PropertyFile::number`] always returns SI (m, N, kg, s, rad; Pa for pressure). A missing
//! `[UNITS]` block or quantity counts as SI. Accepted declarations (case-insensitive):
//!
//! | quantity | SI | converted |
//! |---|---|---|
//! | `LENGTH` | `meter`, `metre`, `m` (and plurals) | `millimeter`/`millimetre`/`mm` (×10⁻³), `centimeter`/`centimetre`/`cm` (×10⁻²) |
//! | `FORCE` | `newton`, `N` | `kilonewton`, `knewton`, `kN` (×10³) |
//! | `MASS` | `kilogram`, `kg` | `gram`, `g` (×10⁻³) |
//! | `TIME` | `second`, `sec`, `s` | `millisecond`, `ms` (×10⁻³) |
//! | `ANGLE` | `radian`, `radians`, `rad` | none: degrees are refused, see below |
//!
//! Any other declaration (`'inch'`, `'pound_force'`, `'degree'`) is an error naming the line
//! and listing these values.
//!
//! When a unit is not SI, these keys are converted by their dimensions
//! (L length, F force, M mass, T time):
//!
//! * L: `UNLOADED_RADIUS`, `WIDTH`, `RIM_RADIUS`, `RIM_WIDTH`, `BOTTOM_OFFST`,
//!   `ROAD_INCREMENT`, `ELLIPS_MAX_STEP`
//! * F: `FNOMIN`, `FZMIN`, `FZMAX`
//! * F/L (stiffness): `VERTICAL_STIFFNESS`, `LONGITUDINAL_STIFFNESS`, `LATERAL_STIFFNESS`,
//!   `BOTTOM_STIFF`; F·L (per rad): `YAW_STIFFNESS`; F·T/L (damping): `VERTICAL_DAMPING`
//! * F/L² (pressure): `INFLPRES`, `NOMPRES`, `PRESMIN`, `PRESMAX`
//! * M: `MASS`, `BELT_MASS`, `MBELT`; M·L² (inertia): `IXX`, `IYY`, `BELT_IXX`, `BELT_IYY`
//! * L/T (speed): `LONGVL`, `VXLOW`; L/T²: `GRAVITY`
//! * 1/T (frequency): `FREQ_LONG`, `FREQ_LAT`, `FREQ_YAW`, `FREQ_WINDUP`
//! * T: `HMAX_LOCAL`, `TIME_SWITCH_INTEG`, and `DAMP_RESIDUAL`, `DAMP_VLOW` (damping
//!   "proportional to stiffness", c = d·k, so d is in seconds)
//!
//! The Magic Formula coefficients need no conversion for length, force, mass or time, in MF 5.2,
//! PAC2002 and MF 6.x alike. Pacejka's formulas make every term dimensionless before a
//! coefficient touches it: loads appear as Fz/Fz0 or dfz = (Fz − Fz0)/Fz0, pressures as
//! dpi = (p − p0)/p0, speeds as Vx/LONGVL, and forces and moments are rebuilt by multiplying
//! by Fz, Fz0 or R0 (for example Mx = R0·Fz·(QSX1 − QSX2·γ + QSX3·Fy/Fz0 …),
//! My = R0·Fz·(QSY1 + QSY2·Fx/Fz0 + QSY3·|Vx/LONGVL| + …) (R0·Fz0·(…)·(Fz/Fz0)^QSY7 in some
//! MF 6.1 sources), the trail
//! Dt = Fz·(R0/Fz0)·(QDZ1 …), s = R0·(SSZ1 …), relaxation lengths σκ = Fz·(PTX1 …)·R0/Fz0,
//! turn slip through R0·φ). So every key in `[SCALING_COEFFICIENTS]`,
//! `[LONGITUDINAL_COEFFICIENTS]`, `[OVERTURNING_COEFFICIENTS]`, `[LATERAL_COEFFICIENTS]`,
//! `[ROLLING_COEFFICIENTS]`, `[ALIGNING_COEFFICIENTS]` and `[TURNSLIP_COEFFICIENTS]` is left as
//! written, and so are the normalised keys of the other sections (`ASPECT_RATIO`, `BREFF`,
//! `DREFF`, `FREFF`, `Q_RE0`, `Q_V1`, `Q_V2`, `Q_FZ*`, `Q_FC*`, `Q_CAM*`, `Q_FYS*`, `PFZ1`,
//! `PCFX*`, `PCFY*`, `PCMZ1`, `Q_RA*`, `Q_RB*`, `DAMP_LONG`/`LAT`/`YAW`/`WINDUP`, the `ELLIPS_*`
//! scale factors and counts, `ENV_C1`, `ENV_C2`, `KPUMIN`, `KPUMAX`, model switches such as
//! `FITTYP`), and the `[SHAPE]` table (radius and width relative to the tyre's own).
//!
//! Angles are another matter: slip and camber angles enter MF 5.2 and PAC2002 directly, so
//! many coefficients carry angle units (`PHY1` in rad, `PKY1` per rad, `PDY3` per rad² in
//! MF 5.2 but dimensionless in MF 6.1, where γ enters as sin γ). Converting only the range
//! limits `ALPMIN`…`CAMMAX` would silently mix degrees and radians, and converting every
//! coefficient would need a per-version table of angle exponents, so `ANGLE` must be radians.
//!
//! Keys whose dimensions this reader does not know (`QTZ1`, `MC_CONTOUR_A`, `MC_CONTOUR_B`,
//! `Q_BVX`, `Q_BVT`, or any key not listed above) and tables other than `[SHAPE]` (e.g.
//! `[DEFLECTION_LOAD_CURVE]`, penetration against load) cannot be converted: a non-SI file that
//! holds one with a value other than 0 is refused with the key and line. Text values are never
//! converted. SI files are read as written, whatever their keys.

use std::collections::HashMap;
use std::fmt::{self, Write as _};
use std::path::Path;

/// A value as written after `=`: a number, or a text given in single quotes (without them).
#[derive(Debug, Clone, PartialEq)]
pub enum TirValue {
    Number(f64),
    Text(String),
}

/// The Magic Formula version a property file is written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Format {
    /// MF 5.2, `FITTYP` 6 or 21.
    Mf52,
    /// MF 6.1, `FITTYP` 61.
    Mf61,
    /// MF 6.2, `FITTYP` 62.
    Mf62,
    /// PAC2002 (the MF 5.2 equations), `PROPERTY_FILE_FORMAT = 'PAC2002'` without `FITTYP`.
    Pac2002,
}

impl Format {
    /// Name for people: "MF 5.2", "MF 6.1", "MF 6.2" or "PAC2002".
    pub fn label(&self) -> &'static str {
        match self {
            Format::Mf52 => "MF 5.2",
            Format::Mf61 => "MF 6.1",
            Format::Mf62 => "MF 6.2",
            Format::Pac2002 => "PAC2002",
        }
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

/// One thing wrong with a property file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// 1-based line, `None` for a problem of the whole file (e.g. no `FITTYP`).
    pub line: Option<usize>,
    /// The key concerned, upper-case, if any.
    pub key: Option<String>,
    /// What is wrong, in plain words.
    pub message: String,
}

impl Problem {
    /// `file:line: KEY: message`, leaving out the parts that are `None`.
    pub fn render(&self, file: &str) -> String {
        let mut out = String::from(file);
        if let Some(line) = self.line {
            let _ = write!(out, ":{line}");
        }
        out.push_str(": ");
        if let Some(key) = &self.key {
            out.push_str(key);
            out.push_str(": ");
        }
        out.push_str(&self.message);
        out
    }
}

/// Why a property file could not be read. Displays as one line per problem,
/// `file:line: KEY: problem` (without `:line` or `KEY: ` when there is none).
#[derive(Debug, thiserror::Error)]
pub enum TirError {
    /// The file could not be read at all.
    #[error("{file}: cannot read the file: {source}")]
    Io {
        file: String,
        #[source]
        source: std::io::Error,
    },
    /// The file was read but has problems; all of them, in line order, one per line.
    #[error("{}", render_all(.file, .problems))]
    Invalid {
        file: String,
        problems: Vec<Problem>,
    },
}

impl TirError {
    /// The file name used in the messages.
    pub fn file(&self) -> &str {
        match self {
            TirError::Io { file, .. } | TirError::Invalid { file, .. } => file,
        }
    }

    /// The problems found in the file (none for an I/O error).
    pub fn problems(&self) -> &[Problem] {
        match self {
            TirError::Io { .. } => &[],
            TirError::Invalid { problems, .. } => problems,
        }
    }
}

fn render_all(file: &str, problems: &[Problem]) -> String {
    let lines: Vec<String> = problems.iter().map(|p| p.render(file)).collect();
    lines.join("\n")
}

/// A table section such as `[SHAPE]`: a `{radial width}` header and rows of numbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Section name, upper-case (`SHAPE`).
    pub section: String,
    /// Column names from the `{…}` line, as written.
    pub columns: Vec<String>,
    /// The rows, as written (never unit-converted).
    pub rows: Vec<Vec<f64>>,
    /// Line of the `{…}` header.
    pub line: usize,
}

/// One `KEY = value` line.
#[derive(Debug, Clone, PartialEq)]
struct Entry {
    section: String,
    key: String,
    value: TirValue,
    line: usize,
}

/// A parsed and validated tyre property file. Numbers are in SI units (see the module notes).
#[derive(Debug, Clone)]
pub struct PropertyFile {
    origin: String,
    format: Format,
    /// Entries outside `[UNITS]`, in file order.
    entries: Vec<Entry>,
    /// Upper-case key → index into `entries`.
    index: HashMap<String, usize>,
    /// `[UNITS]` entries, as written.
    units: Vec<Entry>,
    tables: Vec<Table>,
}

impl PropertyFile {
    /// Reads and parses the file at `path`; messages name it as `path` is displayed.
    pub fn read(path: &Path) -> Result<PropertyFile, TirError> {
        let origin = path.display().to_string();
        let bytes = crate::file_io::read_input(path).map_err(|source| TirError::Io {
            file: origin.clone(),
            source,
        })?;
        let text = match String::from_utf8(bytes) {
            Ok(text) => text,
            // Not UTF-8: every byte is a Latin-1 character, so nothing is lost or refused.
            Err(err) => err.into_bytes().into_iter().map(char::from).collect(),
        };
        PropertyFile::parse(&text, &origin)
    }

    /// Parses `text`; `origin` is the file name used in messages.
    pub fn parse(text: &str, origin: &str) -> Result<PropertyFile, TirError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut parser = Parser::new(origin);
        for (index, line) in text.lines().enumerate() {
            parser.line(index + 1, line);
        }
        parser.finish()
    }

    /// The number given for `key` (any case, no section), in SI units; `None` if the key is
    /// absent or holds a text.
    pub fn number(&self, key: &str) -> Option<f64> {
        match self.value(key)? {
            TirValue::Number(value) => Some(*value),
            TirValue::Text(_) => None,
        }
    }

    /// The text given for `key` (any case, no section), without its quotes; `None` if the key
    /// is absent or holds a number.
    pub fn text(&self, key: &str) -> Option<&str> {
        match self.value(key)? {
            TirValue::Text(text) => Some(text),
            TirValue::Number(_) => None,
        }
    }

    /// The value of `key` (any case, no section).
    pub fn value(&self, key: &str) -> Option<&TirValue> {
        self.entry(key).map(|entry| &entry.value)
    }

    /// The 1-based line where `key` is given (outside `[UNITS]`, like all lookups).
    pub fn line_of(&self, key: &str) -> Option<usize> {
        self.entry(key).map(|entry| entry.line)
    }

    /// The section `key` is given in, upper-case (`"VERTICAL"` for `FNOMIN`).
    pub fn section_of(&self, key: &str) -> Option<&str> {
        self.entry(key).map(|entry| entry.section.as_str())
    }

    /// The unit declared in `[UNITS]` for `quantity` (`"LENGTH"`, `"FORCE"`, `"ANGLE"`,
    /// `"MASS"`, `"TIME"`; any case), as written. Numbers are already converted to SI.
    pub fn unit(&self, quantity: &str) -> Option<&str> {
        let quantity = quantity.trim().to_ascii_uppercase();
        self.units
            .iter()
            .find(|entry| entry.key == quantity)
            .and_then(|entry| match &entry.value {
                TirValue::Text(text) => Some(text.as_str()),
                TirValue::Number(_) => None,
            })
    }

    /// The Magic Formula version of the file.
    pub fn format(&self) -> Format {
        self.format
    }

    /// The file name used in messages.
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// All keys outside `[UNITS]`, upper-case, in file order.
    pub fn keys(&self) -> impl Iterator<Item = &str> {
        self.entries.iter().map(|entry| entry.key.as_str())
    }

    /// The first table of `section` (any case), e.g. `"SHAPE"`.
    pub fn table(&self, section: &str) -> Option<&Table> {
        let section = section.trim().to_ascii_uppercase();
        self.tables.iter().find(|table| table.section == section)
    }

    /// All tables, in file order.
    pub fn tables(&self) -> &[Table] {
        &self.tables
    }

    fn entry(&self, key: &str) -> Option<&Entry> {
        let index = *self.index.get(&key.trim().to_ascii_uppercase())?;
        self.entries.get(index)
    }
}

/// What the MF versions this reader knows are called, for messages.
const SUPPORTED: &str =
    "supported: 6, 21 (MF 5.2), 61 (MF 6.1), 62 (MF 6.2), or PROPERTY_FILE_FORMAT 'PAC2002'";

/// Collects entries, tables and problems line by line.
struct Parser {
    origin: String,
    section: String,
    entries: Vec<Entry>,
    units: Vec<Entry>,
    tables: Vec<Table>,
    /// Index into `tables` of the table that rows currently go to.
    table: Option<usize>,
    /// First line and section of every key seen, valid or not; `[UNITS]` apart.
    seen: HashMap<String, (usize, String)>,
    seen_units: HashMap<String, (usize, String)>,
    problems: Vec<Problem>,
}

impl Parser {
    fn new(origin: &str) -> Parser {
        Parser {
            origin: origin.to_string(),
            section: String::new(),
            entries: Vec::new(),
            units: Vec::new(),
            tables: Vec::new(),
            table: None,
            seen: HashMap::new(),
            seen_units: HashMap::new(),
            problems: Vec::new(),
        }
    }

    fn problem(&mut self, line: Option<usize>, key: Option<&str>, message: String) {
        self.problems.push(Problem {
            line,
            key: key.map(str::to_string),
            message,
        });
    }

    fn line(&mut self, number: usize, raw: &str) {
        let content = strip_comment(raw).trim();
        if content.is_empty() {
            return;
        }
        if let Some(rest) = content.strip_prefix('[') {
            self.header(number, rest);
        } else if content.starts_with('{') {
            self.table_header(number, content);
        } else if let Some((key, value)) = content.split_once('=') {
            self.assignment(number, key.trim(), value.trim());
        } else {
            self.row(number, content);
        }
    }

    fn header(&mut self, number: usize, rest: &str) {
        self.table = None;
        match rest.strip_suffix(']').map(str::trim) {
            Some(name) if !name.is_empty() && !name.contains(['[', ']']) => {
                self.section = name.to_ascii_uppercase();
            }
            _ => {
                // Keys that follow still count, but under no section rather than the last one.
                self.section = String::new();
                let message = format!(
                    "`[{}` is not a section header; write it as [NAME]",
                    shorten(rest)
                );
                self.problem(Some(number), None, message);
            }
        }
    }

    fn table_header(&mut self, number: usize, content: &str) {
        let Some(inner) = content.strip_prefix('{').and_then(|c| c.strip_suffix('}')) else {
            self.table = None;
            let message = format!(
                "`{}` is not a table header; write the column names as {{name name}}",
                shorten(content)
            );
            self.problem(Some(number), None, message);
            return;
        };
        self.tables.push(Table {
            section: self.section.clone(),
            columns: inner.split_whitespace().map(str::to_string).collect(),
            rows: Vec::new(),
            line: number,
        });
        self.table = Some(self.tables.len() - 1);
    }

    fn row(&mut self, number: usize, content: &str) {
        let numbers: Result<Vec<f64>, String> =
            content.split_whitespace().map(parse_number).collect();
        let table = self.table.and_then(|index| self.tables.get_mut(index));
        match (table, numbers) {
            (Some(table), Ok(row)) => {
                let columns = table.columns.len();
                if columns == 0 || row.len() == columns {
                    table.rows.push(row);
                } else {
                    let message = format!(
                        "table row: expected {columns} numbers (columns {{{}}} on line {}), found {}",
                        table.columns.join(" "),
                        table.line,
                        row.len()
                    );
                    self.problem(Some(number), None, message);
                }
            }
            (Some(_), Err(why)) => self.problem(Some(number), None, format!("table row: {why}")),
            (None, Ok(_)) => {
                let message = "a row of numbers outside a table; a table starts with a line of \
                               column names such as {radial width}"
                    .to_string();
                self.problem(Some(number), None, message);
            }
            (None, Err(_)) => {
                let message = format!(
                    "cannot understand `{}`; expected [SECTION], KEY = value, a comment \
                     starting with $ or !, or a table row",
                    shorten(content)
                );
                self.problem(Some(number), None, message);
            }
        }
    }

    fn assignment(&mut self, number: usize, key: &str, value: &str) {
        self.table = None;
        if !is_key(key) {
            let message = if key.is_empty() {
                "`=` without a key name before it".to_string()
            } else {
                format!(
                    "`{}` is not a key name (letters, digits and _ only)",
                    shorten(key)
                )
            };
            self.problem(Some(number), None, message);
            return;
        }
        let key = key.to_ascii_uppercase();
        let in_units = self.section == "UNITS";
        let seen = if in_units {
            &mut self.seen_units
        } else {
            &mut self.seen
        };
        if let Some((first, section)) = seen.get(&key).cloned() {
            let message = if section == self.section {
                format!("given twice: first on line {first}, again here")
            } else {
                format!(
                    "given twice: first on line {first} in {}, again here in {}; lookups \
                     ignore sections, so a key may appear only once",
                    bracketed(&section),
                    bracketed(&self.section)
                )
            };
            self.problem(Some(number), Some(&key), message);
            return;
        }
        seen.insert(key.clone(), (number, self.section.clone()));
        match parse_value(value) {
            Ok(value) => {
                let entry = Entry {
                    section: self.section.clone(),
                    key,
                    value,
                    line: number,
                };
                if in_units {
                    self.units.push(entry);
                } else {
                    self.entries.push(entry);
                }
            }
            Err(why) => self.problem(Some(number), Some(&key), why),
        }
    }

    fn finish(mut self) -> Result<PropertyFile, TirError> {
        let index = self
            .entries
            .iter()
            .enumerate()
            .map(|(i, entry)| (entry.key.clone(), i))
            .collect();
        let mut file = PropertyFile {
            origin: std::mem::take(&mut self.origin),
            format: Format::Mf61, // replaced below once detected
            entries: std::mem::take(&mut self.entries),
            index,
            units: std::mem::take(&mut self.units),
            tables: std::mem::take(&mut self.tables),
        };
        let format = detect_format(&file, &self.seen, &mut self.problems);
        if let Some(scales) = read_units(&file.units, &mut self.problems) {
            convert(&mut file, scales, &mut self.problems);
        }
        match format {
            Some(format) if self.problems.is_empty() => {
                file.format = format;
                return Ok(file);
            }
            // detect_format says why it found no format; this is only a safety net.
            None if self.problems.is_empty() => {
                let message = "the Magic Formula version is unknown".to_string();
                self.problem(None, None, message);
            }
            _ => {}
        }
        self.problems
            .sort_by_key(|problem| problem.line.unwrap_or(usize::MAX));
        Err(TirError::Invalid {
            file: file.origin,
            problems: self.problems,
        })
    }
}

/// The format from `FITTYP`, or from `PROPERTY_FILE_FORMAT` when there is no `FITTYP`.
/// Says nothing when the key was given but broken (that problem is already reported).
fn detect_format(
    file: &PropertyFile,
    seen: &HashMap<String, (usize, String)>,
    problems: &mut Vec<Problem>,
) -> Option<Format> {
    let mut report = |line: Option<usize>, key: &str, message: String| {
        problems.push(Problem {
            line,
            key: Some(key.to_string()),
            message,
        });
    };
    let line = file.line_of("FITTYP");
    match file.value("FITTYP") {
        Some(TirValue::Number(fittyp)) => {
            let fittyp = *fittyp;
            if fittyp == 6.0 || fittyp == 21.0 {
                Some(Format::Mf52)
            } else if fittyp == 61.0 {
                Some(Format::Mf61)
            } else if fittyp == 62.0 {
                Some(Format::Mf62)
            } else {
                report(
                    line,
                    "FITTYP",
                    format!("FITTYP {fittyp} is not supported; {SUPPORTED}"),
                );
                None
            }
        }
        Some(TirValue::Text(text)) => {
            let message = format!("must be a number, not the text '{text}'; {SUPPORTED}");
            report(line, "FITTYP", message);
            None
        }
        None if seen.contains_key("FITTYP") => None,
        None => match file.value("PROPERTY_FILE_FORMAT") {
            Some(TirValue::Text(text)) if text.trim().eq_ignore_ascii_case("PAC2002") => {
                Some(Format::Pac2002)
            }
            Some(other) => {
                let shown = match other {
                    TirValue::Text(text) => format!("'{text}'"),
                    TirValue::Number(number) => number.to_string(),
                };
                let message = format!(
                    "{shown} and no FITTYP: the Magic Formula version is unknown; FITTYP {SUPPORTED}"
                );
                report(
                    file.line_of("PROPERTY_FILE_FORMAT"),
                    "PROPERTY_FILE_FORMAT",
                    message,
                );
                None
            }
            None if seen.contains_key("PROPERTY_FILE_FORMAT") => None,
            None => {
                let message =
                    format!("missing, so the Magic Formula version is unknown; {SUPPORTED}");
                report(None, "FITTYP", message);
                None
            }
        },
    }
}

/// Factors from the file's units to SI, as powers of ten.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Scales {
    length: i32,
    force: i32,
    mass: i32,
    time: i32,
}

impl Scales {
    const SI: Scales = Scales {
        length: 0,
        force: 0,
        mass: 0,
        time: 0,
    };

    /// `value`, of dimensions `dim` in the file's units, in SI units.
    fn to_si(self, value: f64, dim: Dim) -> f64 {
        let power = self.length * dim.length
            + self.force * dim.force
            + self.mass * dim.mass
            + self.time * dim.time;
        shift_decimal(value, power)
    }
}

/// `value · 10^power`, computed by moving the decimal point of `value`'s shortest decimal form
/// (Rust prints the shortest digits that read back to the same f64). So 0.26 mm becomes exactly
/// the f64 nearest to 0.00026, as if the file had been written in metres; a multiplication by
/// 1e-3 would round twice and give 0.00026000000000000003.
fn shift_decimal(value: f64, power: i32) -> f64 {
    let text = format!("{value:e}");
    let shifted = text.split_once('e').and_then(|(mantissa, exponent)| {
        let exponent: i32 = exponent.parse().ok()?;
        format!("{mantissa}e{}", exponent.checked_add(power)?)
            .parse()
            .ok()
    });
    shifted.unwrap_or(value * 10f64.powi(power))
}

/// Exponents of length, force, mass and time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Dim {
    length: i32,
    force: i32,
    mass: i32,
    time: i32,
}

const fn dim(length: i32, force: i32, mass: i32, time: i32) -> Dim {
    Dim {
        length,
        force,
        mass,
        time,
    }
}

/// Accepted spellings of each unit (space-separated, compared ignoring case) and its factor to
/// SI as a power of ten (`mm` is 10⁻³ m), which keeps conversions exact (see [`shift_decimal`]).
type Units = &'static [(&'static str, i32)];
const LENGTH_UNITS: Units = &[
    ("meter meters metre metres m", 0),
    ("millimeter millimeters millimetre millimetres mm", -3),
    ("centimeter centimeters centimetre centimetres cm", -2),
];
const FORCE_UNITS: Units = &[
    ("newton newtons N", 0),
    ("kilonewton kilonewtons knewton kN", 3),
];
const MASS_UNITS: Units = &[("kilogram kilograms kg", 0), ("gram grams g", -3)];
const TIME_UNITS: Units = &[
    ("second seconds sec s", 0),
    ("millisecond milliseconds ms", -3),
];
const ANGLE_UNITS: Units = &[("radian radians rad", 0)];

/// The power of ten of the unit spelled `name`, if `units` has it.
fn power_of(units: Units, name: &str) -> Option<i32> {
    let name = name.trim();
    units
        .iter()
        .find(|(spellings, _)| {
            spellings
                .split_whitespace()
                .any(|s| s.eq_ignore_ascii_case(name))
        })
        .map(|(_, power)| *power)
}

/// The factors declared by `[UNITS]`, or `None` if a declaration is wrong (reported).
fn read_units(units: &[Entry], problems: &mut Vec<Problem>) -> Option<Scales> {
    let mut scales = Scales::SI;
    let mut ok = true;
    for entry in units {
        let (table, slot) = match entry.key.as_str() {
            "LENGTH" => (LENGTH_UNITS, Some(&mut scales.length)),
            "FORCE" => (FORCE_UNITS, Some(&mut scales.force)),
            "MASS" => (MASS_UNITS, Some(&mut scales.mass)),
            "TIME" => (TIME_UNITS, Some(&mut scales.time)),
            "ANGLE" => (ANGLE_UNITS, None),
            _ => {
                let message =
                    "is not a [UNITS] quantity; expected LENGTH, FORCE, ANGLE, MASS or TIME"
                        .to_string();
                problems.push(problem_at(entry, message));
                ok = false;
                continue;
            }
        };
        let TirValue::Text(name) = &entry.value else {
            problems.push(problem_at(
                entry,
                "must be a unit in quotes, such as 'meter'".to_string(),
            ));
            ok = false;
            continue;
        };
        match power_of(table, name) {
            Some(power) => {
                if let Some(slot) = slot {
                    *slot = power;
                }
            }
            None => {
                problems.push(problem_at(entry, unit_refusal(&entry.key, name, table)));
                ok = false;
            }
        }
    }
    ok.then_some(scales)
}

fn unit_refusal(quantity: &str, name: &str, units: Units) -> String {
    let accepted: Vec<String> = units
        .iter()
        .flat_map(|(spellings, _)| spellings.split_whitespace())
        .map(|spelling| format!("'{spelling}'"))
        .collect();
    let accepted = accepted.join(", ");
    if quantity == "ANGLE" {
        format!(
            "'{name}' is not supported: Magic Formula coefficients carry angle units (PHY1 in rad, \
             PKY1 per rad, …) that cannot be converted safely, so angles must be in radians; \
             accepted: {accepted}"
        )
    } else {
        format!(
            "'{name}' is not a supported unit; accepted (non-SI ones are converted to SI): {accepted}"
        )
    }
}

fn problem_at(entry: &Entry, message: String) -> Problem {
    Problem {
        line: Some(entry.line),
        key: Some(entry.key.clone()),
        message,
    }
}

/// How a number depends on the `[UNITS]` block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Dimensional(Dim),
    Dimensionless,
    Unknown,
}

const L: Dim = dim(1, 0, 0, 0);
const F: Dim = dim(0, 1, 0, 0);
const M: Dim = dim(0, 0, 1, 0);
const T: Dim = dim(0, 0, 0, 1);
const STIFFNESS: Dim = dim(-1, 1, 0, 0);
const PRESSURE: Dim = dim(-2, 1, 0, 0);
const INERTIA: Dim = dim(2, 0, 1, 0);
const SPEED: Dim = dim(1, 0, 0, -1);
const FREQUENCY: Dim = dim(0, 0, 0, -1);

/// The keys that are converted, by dimensions (see the module notes).
const DIMENSIONAL: &[(Dim, &str)] = &[
    (
        L,
        "UNLOADED_RADIUS WIDTH RIM_RADIUS RIM_WIDTH BOTTOM_OFFST ROAD_INCREMENT ELLIPS_MAX_STEP",
    ),
    (F, "FNOMIN FZMIN FZMAX"),
    (
        STIFFNESS,
        "VERTICAL_STIFFNESS LONGITUDINAL_STIFFNESS LATERAL_STIFFNESS BOTTOM_STIFF",
    ),
    (dim(1, 1, 0, 0), "YAW_STIFFNESS"),
    (dim(-1, 1, 0, 1), "VERTICAL_DAMPING"),
    (PRESSURE, "INFLPRES NOMPRES PRESMIN PRESMAX"),
    (M, "MASS BELT_MASS MBELT"),
    (INERTIA, "IXX IYY BELT_IXX BELT_IYY"),
    (SPEED, "LONGVL VXLOW"),
    (dim(1, 0, 0, -2), "GRAVITY"),
    (FREQUENCY, "FREQ_LONG FREQ_LAT FREQ_YAW FREQ_WINDUP"),
    (T, "HMAX_LOCAL TIME_SWITCH_INTEG DAMP_RESIDUAL DAMP_VLOW"),
];

/// Sections of Magic Formula coefficients: all dimensionless, except the keys in
/// [`DIMENSIONAL`] (`MBELT`) and [`UNKNOWN`] (`QTZ1`) that PAC2002 files put there.
const COEFFICIENT_SECTIONS: &[&str] = &[
    "SCALING_COEFFICIENTS",
    "LONGITUDINAL_COEFFICIENTS",
    "OVERTURNING_COEFFICIENTS",
    "LATERAL_COEFFICIENTS",
    "ROLLING_COEFFICIENTS",
    "ALIGNING_COEFFICIENTS",
    "TURNSLIP_COEFFICIENTS",
];

/// Keys in coefficient sections whose dimensions are not known (PAC2002 gyroscopic constant).
const UNKNOWN: &str = "QTZ1";

/// Dimensionless keys outside the coefficient sections (angles are radians, never converted).
const DIMENSIONLESS: &str = "FILE_VERSION FITTYP USE_MODE USER_SUB_ID N_TIRE_STATES ROAD_DIRECTION \
    ASPECT_RATIO BREFF DREFF FREFF Q_RE0 Q_V1 Q_V2 Q_FZ1 Q_FZ2 Q_FZ3 Q_FCX Q_FCY Q_FCY2 \
    Q_CAM Q_CAM1 Q_CAM2 Q_CAM3 Q_FYS1 Q_FYS2 Q_FYS3 PFZ1 \
    PCFX1 PCFX2 PCFX3 PCFY1 PCFY2 PCFY3 PCMZ1 DAMP_LONG DAMP_LAT DAMP_YAW DAMP_WINDUP \
    Q_RA1 Q_RA2 Q_RB1 Q_RB2 ELLIPS_SHIFT ELLIPS_LENGTH ELLIPS_HEIGHT ELLIPS_ORDER \
    ELLIPS_NWIDTH ELLIPS_NLENGTH ENV_C1 ENV_C2 KPUMIN KPUMAX ALPMIN ALPMAX CAMMIN CAMMAX";

/// Whether `key` is one of the space-separated `names`.
fn listed(names: &str, key: &str) -> bool {
    names.split_whitespace().any(|name| name == key)
}

fn kind_of(section: &str, key: &str) -> Kind {
    if let Some((dim, _)) = DIMENSIONAL.iter().find(|(_, names)| listed(names, key)) {
        Kind::Dimensional(*dim)
    } else if listed(UNKNOWN, key) {
        Kind::Unknown
    } else if COEFFICIENT_SECTIONS.contains(&section) || listed(DIMENSIONLESS, key) {
        Kind::Dimensionless
    } else {
        Kind::Unknown
    }
}

/// Converts the numbers of `file` to SI, reporting what cannot be converted.
fn convert(file: &mut PropertyFile, scales: Scales, problems: &mut Vec<Problem>) {
    if scales == Scales::SI {
        return;
    }
    let declared = describe_units(&file.units);
    for entry in &mut file.entries {
        let TirValue::Number(value) = &mut entry.value else {
            continue;
        };
        match kind_of(&entry.section, &entry.key) {
            Kind::Dimensionless => {}
            Kind::Dimensional(dim) => {
                let converted = scales.to_si(*value, dim);
                if converted.is_finite() {
                    *value = converted;
                } else {
                    let message = format!("{value} is too large to convert to SI units");
                    problems.push(problem_at(entry, message));
                }
            }
            Kind::Unknown if *value == 0.0 => {}
            Kind::Unknown => {
                let message = format!(
                    "its physical dimensions are not known to this reader, so it cannot be \
                     converted from the non-SI units declared in [UNITS] ({declared}); give the \
                     file in SI units (meter, newton, kg, second)"
                );
                problems.push(problem_at(entry, message));
            }
        }
    }
    for table in file.tables.iter().filter(|table| table.section != "SHAPE") {
        let message = format!(
            "the table {} cannot be converted from the non-SI units declared in [UNITS] \
             ({declared}); give the file in SI units (meter, newton, kg, second)",
            bracketed(&table.section)
        );
        problems.push(Problem {
            line: Some(table.line),
            key: None,
            message,
        });
    }
}

/// "LENGTH 'mm', FORCE 'kN'": the declarations that are not SI.
fn describe_units(units: &[Entry]) -> String {
    let all = [
        LENGTH_UNITS,
        FORCE_UNITS,
        MASS_UNITS,
        TIME_UNITS,
        ANGLE_UNITS,
    ];
    let is_si = |name: &str| all.iter().any(|units| power_of(units, name) == Some(0));
    let parts: Vec<String> = units
        .iter()
        .filter_map(|entry| match &entry.value {
            TirValue::Text(name) if !is_si(name) => Some(format!("{} '{name}'", entry.key)),
            _ => None,
        })
        .collect();
    parts.join(", ")
}

/// The line without its comment: from the first `$` or `!` that is not inside quotes.
fn strip_comment(line: &str) -> &str {
    let mut quoted = false;
    for (at, c) in line.char_indices() {
        match c {
            '\'' => quoted = !quoted,
            '$' | '!' if !quoted => return &line[..at],
            _ => {}
        }
    }
    line
}

/// A key name: letters, digits and `_`.
fn is_key(key: &str) -> bool {
    !key.is_empty() && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The value after `=` (comment already removed, trimmed).
fn parse_value(value: &str) -> Result<TirValue, String> {
    if value.is_empty() {
        return Err("has no value".to_string());
    }
    if let Some(rest) = value.strip_prefix('\'') {
        return match rest.split_once('\'') {
            Some((text, "")) => Ok(TirValue::Text(text.to_string())),
            Some((_, after)) => Err(format!(
                "unexpected `{}` after the closing quote",
                shorten(after.trim())
            )),
            None => Err(format!(
                "the text `{}` has no closing quote (')",
                shorten(value)
            )),
        };
    }
    parse_number(value).map(TirValue::Number)
}

/// A finite number in the usual notations (`-9.81`, `1e-5`, `.5`, `9.9376e-006`).
fn parse_number(text: &str) -> Result<f64, String> {
    // Rust also reads "inf", "NaN" and "infinity", which are no tyre data.
    let looks_numeric = text
        .chars()
        .all(|c| c.is_ascii_digit() || matches!(c, '.' | '+' | '-' | 'e' | 'E'));
    match text.parse::<f64>() {
        Ok(number) if looks_numeric && number.is_finite() => Ok(number),
        Ok(_) if looks_numeric => Err(format!(
            "`{}` is too large to be a number here",
            shorten(text)
        )),
        _ => Err(format!(
            "`{}` is not a number (texts must be in single quotes, e.g. 'meter')",
            shorten(text)
        )),
    }
}

/// `[NAME]`, or "no section" for keys before the first header.
fn bracketed(section: &str) -> String {
    if section.is_empty() {
        "no section".to_string()
    } else {
        format!("[{section}]")
    }
}

/// At most 40 characters of `text`, for messages.
fn shorten(text: &str) -> String {
    const MAX: usize = 40;
    if text.chars().count() <= MAX {
        text.to_string()
    } else {
        let head: String = text.chars().take(MAX).collect();
        format!("{head}…")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_end_at_dollar_or_bang_outside_quotes() {
        assert_eq!(strip_comment("A = 1 $ note"), "A = 1 ");
        assert_eq!(strip_comment("A = 1 ! note"), "A = 1 ");
        assert_eq!(strip_comment("A = 'x $ y' $ note"), "A = 'x $ y' ");
        assert_eq!(strip_comment("$-----units"), "");
        assert_eq!(strip_comment("A = 'unclosed $"), "A = 'unclosed $");
    }

    #[test]
    fn numbers_in_the_usual_notations() {
        for (text, value) in [
            ("-9.81", -9.81),
            ("1e-5", 1e-5),
            (".5", 0.5),
            ("9.9376e-006", 9.9376e-6),
            ("+3", 3.0),
            ("5.", 5.0),
        ] {
            assert_eq!(parse_number(text), Ok(value), "{text}");
        }
        for text in [
            "inf", "NaN", "infinity", "1e999", "kg", "1 2", "1,5", "e5", ".",
        ] {
            assert!(parse_number(text).is_err(), "{text}");
        }
    }

    #[test]
    fn values_are_numbers_or_quoted_texts() {
        assert_eq!(parse_value("'meter'"), Ok(TirValue::Text("meter".into())));
        assert_eq!(parse_value("''"), Ok(TirValue::Text(String::new())));
        assert_eq!(
            parse_value("391219.8116"),
            Ok(TirValue::Number(391219.8116))
        );
        assert_eq!(parse_value(""), Err("has no value".into()));
        assert!(
            parse_value("'open")
                .unwrap_err()
                .contains("no closing quote")
        );
        assert!(
            parse_value("'a' b")
                .unwrap_err()
                .contains("after the closing quote")
        );
    }

    #[test]
    fn conversions_follow_the_dimensions_exactly() {
        let scales = Scales {
            length: -3,
            force: 3,
            mass: -3,
            time: -3,
        };
        assert_eq!(scales.to_si(262.0, L), 0.262);
        assert_eq!(scales.to_si(0.26, L), 0.00026);
        assert_eq!(scales.to_si(0.1, STIFFNESS), 1e5);
        assert_eq!(scales.to_si(8.3e-5, PRESSURE), 83_000.0);
        assert_eq!(scales.to_si(4e8, INERTIA), 0.4);
        assert_eq!(scales.to_si(11.1, SPEED), 11.1);
        assert_eq!(scales.to_si(0.04, FREQUENCY), 40.0);
        assert_eq!(Scales::SI.to_si(0.3943, L), 0.3943);
        assert_eq!(scales.to_si(-2.5e-4, F), -0.25);
        assert!(
            scales.to_si(1e306, F).is_infinite(),
            "overflow is caught by the caller"
        );
    }

    #[test]
    fn keys_are_classified_by_section_and_name() {
        assert_eq!(
            kind_of("DIMENSION", "UNLOADED_RADIUS"),
            Kind::Dimensional(L)
        );
        assert_eq!(
            kind_of("ALIGNING_COEFFICIENTS", "MBELT"),
            Kind::Dimensional(M)
        );
        assert_eq!(kind_of("ALIGNING_COEFFICIENTS", "QTZ1"), Kind::Unknown);
        assert_eq!(
            kind_of("OVERTURNING_COEFFICIENTS", "QSX4"),
            Kind::Dimensionless
        );
        assert_eq!(kind_of("VERTICAL", "Q_RE0"), Kind::Dimensionless);
        assert_eq!(kind_of("VERTICAL", "MC_CONTOUR_A"), Kind::Unknown);
        // Keys that are converted are never also listed as dimensionless or unknown.
        for key in DIMENSIONAL
            .iter()
            .flat_map(|(_, names)| names.split_whitespace())
        {
            assert!(
                !listed(DIMENSIONLESS, key) && !listed(UNKNOWN, key),
                "{key}"
            );
        }
        assert!(listed(DIMENSIONLESS, "CAMMAX") && listed(DIMENSIONLESS, "FILE_VERSION"));
    }

    #[test]
    fn long_text_is_shortened_on_a_character_boundary() {
        let long = "é".repeat(50);
        assert_eq!(shorten(&long).chars().count(), 41);
        assert_eq!(shorten("short"), "short");
    }
}
