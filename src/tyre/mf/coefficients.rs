//! The Magic Formula coefficients a property file can hold, each with the default the standard
//! gives when a file leaves it out (scaling factors 1, shape and shift coefficients 0, which
//! switches the effect off), or none when a tyre cannot be described without it.

use super::super::tir::PropertyFile;

/// What happens when a property file leaves a coefficient out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Default {
    /// The file must give it.
    Required,
    /// The value the standard (and MFeval, TNO) takes.
    Value(f64),
}

use self::Default::{Required, Value};

/// No limit: a range bound the file does not give does not clip.
const OPEN: f64 = f64::INFINITY;

macro_rules! coefficients {
    ($($key:ident $field:ident = $default:expr;)+) => {
        /// Every coefficient of MF 5.2 / 6.1 / 6.2 that trackside evaluates, named as in the
        /// property file (lower case). Units are SI; the reader converts the file's `[UNITS]`.
        #[derive(Debug, Clone, PartialEq)]
        #[allow(missing_docs)]
        pub struct Coefficients { $(pub $field: f64,)+ }

        /// Every coefficient's property-file key and default, in file order.
        pub const TABLE: &[(&str, Default)] = &[$((stringify!($key), $default),)+];

        impl Coefficients {
            /// Reads every coefficient from `file`. Returns the coefficients and the keys that
            /// took their default, or the keys that are required but missing.
            pub fn from_file(file: &PropertyFile) -> Result<(Self, Vec<&'static str>), Vec<&'static str>> {
                let mut defaulted = Vec::new();
                let mut missing = Vec::new();
                let mut take = |key: &'static str, default: Default| match (file.number(key), default) {
                    (Some(value), _) => value,
                    (None, Value(value)) => {
                        defaulted.push(key);
                        value
                    }
                    (None, Required) => {
                        missing.push(key);
                        f64::NAN
                    }
                };
                let coefficients = Coefficients { $($field: take(stringify!($key), $default),)+ };
                if missing.is_empty() { Ok((coefficients, defaulted)) } else { Err(missing) }
            }

            /// These coefficients with the one of property-file key `key` set to `value`
            /// (unchanged when no coefficient has that key).
            pub fn with(&self, key: &str, value: f64) -> Self {
                let mut c = self.clone();
                $(if key == stringify!($key) { c.$field = value; })+
                c
            }
        }
    };
}

#[rustfmt::skip]
coefficients! {
    LONGVL longvl = Value(16.7);
    VXLOW vxlow = Value(1.0);
    UNLOADED_RADIUS unloaded_radius = Required;
    WIDTH width = Value(0.0);
    RIM_RADIUS rim_radius = Value(0.0);
    INFLPRES inflpres = Value(0.0);
    NOMPRES nompres = Value(0.0);
    FNOMIN fnomin = Required;
    VERTICAL_STIFFNESS vertical_stiffness = Value(0.0);
    VERTICAL_DAMPING vertical_damping = Value(0.0);
    LONGITUDINAL_STIFFNESS longitudinal_stiffness = Value(0.0);
    LATERAL_STIFFNESS lateral_stiffness = Value(0.0);
    PCFX1 pcfx1 = Value(0.0);
    PCFX2 pcfx2 = Value(0.0);
    PCFX3 pcfx3 = Value(0.0);
    PCFY1 pcfy1 = Value(0.0);
    PCFY2 pcfy2 = Value(0.0);
    PCFY3 pcfy3 = Value(0.0);
    BREFF breff = Value(0.0);
    DREFF dreff = Value(0.0);
    FREFF freff = Value(0.0);
    Q_RE0 q_re0 = Value(1.0);
    Q_V1 q_v1 = Value(0.0);
    PFZ1 pfz1 = Value(0.0);
    PRESMIN presmin = Value(0.0);
    PRESMAX presmax = Value(OPEN);
    FZMIN fzmin = Value(0.0);
    FZMAX fzmax = Value(OPEN);
    KPUMIN kpumin = Value(-1.5);
    KPUMAX kpumax = Value(1.5);
    ALPMIN alpmin = Value(-std::f64::consts::FRAC_PI_2);
    ALPMAX alpmax = Value(std::f64::consts::FRAC_PI_2);
    CAMMIN cammin = Value(-std::f64::consts::FRAC_PI_2);
    CAMMAX cammax = Value(std::f64::consts::FRAC_PI_2);
    LFZO lfzo = Value(1.0);
    LCX lcx = Value(1.0);
    LMUX lmux = Value(1.0);
    LEX lex = Value(1.0);
    LKX lkx = Value(1.0);
    LHX lhx = Value(1.0);
    LVX lvx = Value(1.0);
    LCY lcy = Value(1.0);
    LMUY lmuy = Value(1.0);
    LEY ley = Value(1.0);
    LKY lky = Value(1.0);
    LHY lhy = Value(1.0);
    LVY lvy = Value(1.0);
    LTR ltr = Value(1.0);
    LRES lres = Value(1.0);
    LXAL lxal = Value(1.0);
    LYKA lyka = Value(1.0);
    LVYKA lvyka = Value(1.0);
    LS ls = Value(1.0);
    LKYC lkyc = Value(1.0);
    LKZC lkzc = Value(1.0);
    LVMX lvmx = Value(1.0);
    LMX lmx = Value(1.0);
    LMY lmy = Value(1.0);
    LSGKP lsgkp = Value(1.0);
    LSGAL lsgal = Value(1.0);
    PCX1 pcx1 = Required;
    PDX1 pdx1 = Required;
    PDX2 pdx2 = Value(0.0);
    PDX3 pdx3 = Value(0.0);
    PEX1 pex1 = Value(0.0);
    PEX2 pex2 = Value(0.0);
    PEX3 pex3 = Value(0.0);
    PEX4 pex4 = Value(0.0);
    PKX1 pkx1 = Required;
    PKX2 pkx2 = Value(0.0);
    PKX3 pkx3 = Value(0.0);
    PHX1 phx1 = Value(0.0);
    PHX2 phx2 = Value(0.0);
    PVX1 pvx1 = Value(0.0);
    PVX2 pvx2 = Value(0.0);
    PPX1 ppx1 = Value(0.0);
    PPX2 ppx2 = Value(0.0);
    PPX3 ppx3 = Value(0.0);
    PPX4 ppx4 = Value(0.0);
    RBX1 rbx1 = Value(0.0);
    RBX2 rbx2 = Value(0.0);
    RBX3 rbx3 = Value(0.0);
    RCX1 rcx1 = Value(0.0);
    REX1 rex1 = Value(0.0);
    REX2 rex2 = Value(0.0);
    RHX1 rhx1 = Value(0.0);
    PTX1 ptx1 = Value(0.0);
    PTX2 ptx2 = Value(0.0);
    PTX3 ptx3 = Value(0.0);
    QSX1 qsx1 = Value(0.0);
    QSX2 qsx2 = Value(0.0);
    QSX3 qsx3 = Value(0.0);
    QSX4 qsx4 = Value(0.0);
    QSX5 qsx5 = Value(0.0);
    QSX6 qsx6 = Value(0.0);
    QSX7 qsx7 = Value(0.0);
    QSX8 qsx8 = Value(0.0);
    QSX9 qsx9 = Value(0.0);
    QSX10 qsx10 = Value(0.0);
    QSX11 qsx11 = Value(0.0);
    QSX12 qsx12 = Value(0.0);
    QSX13 qsx13 = Value(0.0);
    QSX14 qsx14 = Value(0.0);
    PPMX1 ppmx1 = Value(0.0);
    PCY1 pcy1 = Required;
    PDY1 pdy1 = Required;
    PDY2 pdy2 = Value(0.0);
    PDY3 pdy3 = Value(0.0);
    PEY1 pey1 = Value(0.0);
    PEY2 pey2 = Value(0.0);
    PEY3 pey3 = Value(0.0);
    PEY4 pey4 = Value(0.0);
    PEY5 pey5 = Value(0.0);
    PKY1 pky1 = Required;
    PKY2 pky2 = Required;
    PKY3 pky3 = Value(0.0);
    PKY4 pky4 = Value(2.0);
    PKY5 pky5 = Value(0.0);
    PKY6 pky6 = Value(0.0);
    PKY7 pky7 = Value(0.0);
    PHY1 phy1 = Value(0.0);
    PHY2 phy2 = Value(0.0);
    PHY3 phy3 = Value(0.0);
    PVY1 pvy1 = Value(0.0);
    PVY2 pvy2 = Value(0.0);
    PVY3 pvy3 = Value(0.0);
    PVY4 pvy4 = Value(0.0);
    PPY1 ppy1 = Value(0.0);
    PPY2 ppy2 = Value(0.0);
    PPY3 ppy3 = Value(0.0);
    PPY4 ppy4 = Value(0.0);
    PPY5 ppy5 = Value(0.0);
    RBY1 rby1 = Value(0.0);
    RBY2 rby2 = Value(0.0);
    RBY3 rby3 = Value(0.0);
    RBY4 rby4 = Value(0.0);
    RCY1 rcy1 = Value(0.0);
    REY1 rey1 = Value(0.0);
    REY2 rey2 = Value(0.0);
    RHY1 rhy1 = Value(0.0);
    RHY2 rhy2 = Value(0.0);
    RVY1 rvy1 = Value(0.0);
    RVY2 rvy2 = Value(0.0);
    RVY3 rvy3 = Value(0.0);
    RVY4 rvy4 = Value(0.0);
    RVY5 rvy5 = Value(0.0);
    RVY6 rvy6 = Value(0.0);
    PTY1 pty1 = Value(0.0);
    PTY2 pty2 = Value(0.0);
    QSY1 qsy1 = Value(0.0);
    QSY2 qsy2 = Value(0.0);
    QSY3 qsy3 = Value(0.0);
    QSY4 qsy4 = Value(0.0);
    QSY5 qsy5 = Value(0.0);
    QSY6 qsy6 = Value(0.0);
    QSY7 qsy7 = Value(0.0);
    QSY8 qsy8 = Value(0.0);
    QBZ1 qbz1 = Value(0.0);
    QBZ2 qbz2 = Value(0.0);
    QBZ3 qbz3 = Value(0.0);
    QBZ4 qbz4 = Value(0.0);
    QBZ5 qbz5 = Value(0.0);
    QBZ9 qbz9 = Value(0.0);
    QBZ10 qbz10 = Value(0.0);
    QCZ1 qcz1 = Value(0.0);
    QDZ1 qdz1 = Value(0.0);
    QDZ2 qdz2 = Value(0.0);
    QDZ3 qdz3 = Value(0.0);
    QDZ4 qdz4 = Value(0.0);
    QDZ6 qdz6 = Value(0.0);
    QDZ7 qdz7 = Value(0.0);
    QDZ8 qdz8 = Value(0.0);
    QDZ9 qdz9 = Value(0.0);
    QDZ10 qdz10 = Value(0.0);
    QDZ11 qdz11 = Value(0.0);
    QEZ1 qez1 = Value(0.0);
    QEZ2 qez2 = Value(0.0);
    QEZ3 qez3 = Value(0.0);
    QEZ4 qez4 = Value(0.0);
    QEZ5 qez5 = Value(0.0);
    QHZ1 qhz1 = Value(0.0);
    QHZ2 qhz2 = Value(0.0);
    QHZ3 qhz3 = Value(0.0);
    QHZ4 qhz4 = Value(0.0);
    PPZ1 ppz1 = Value(0.0);
    PPZ2 ppz2 = Value(0.0);
    SSZ1 ssz1 = Value(0.0);
    SSZ2 ssz2 = Value(0.0);
    SSZ3 ssz3 = Value(0.0);
    SSZ4 ssz4 = Value(0.0);
}
