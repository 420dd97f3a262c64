//! The Tyres screen against a baseline: the figures of the load shown (the axle and the
//! load factor selected) of the reference model, the first of the comparison (the Magic
//! Formula from the property file, else the simple MF), beside the baseline's at its own
//! load of the same axle and factor; and the difference of each model's peaks from the
//! baseline's same model, for the comparison table.

use crate::compare::Figure;
use crate::headline::{Better, Headline, figure as headline};
use crate::tui::app::App;
use crate::tui::widgets::against::{Digits, Shown, also, shown};
use crate::tyre::analysis::{LoadCase, Summary};

/// A figure of one model at one load.
type Read = fn(&LoadCase, &Summary) -> f64;

/// The figures compared, in priority order: the wheel load, the lateral friction, the peaks
/// and the cornering stiffness. Only the friction has a better side: a peak force follows the
/// load, which the setup moves (less mass, a smaller peak and more friction).
fn figures() -> [(Headline, Shown, Read); 5] {
    use Digits::Significant;
    [
        (
            headline("tyre_comparison.fz_n", "wheel load", "N", Better::Neither),
            shown("tyre_comparison.fz_n", "Fz", Significant(4)),
            |case, _| case.fz_n,
        ),
        (
            headline("tyre_comparison.mu_y", "μy", "-", Better::Higher),
            shown("tyre_comparison.mu_y", "μy", Significant(3)),
            |case, s| case.friction(s)[1],
        ),
        (
            headline(
                "tyre_comparison.peak_fy_n",
                "peak |Fy|",
                "N",
                Better::Neither,
            ),
            shown("tyre_comparison.peak_fy_n", "|Fy|max", Significant(4)),
            |_, s| s.peak_fy_n,
        ),
        (
            headline("tyre_comparison.peak_fx_n", "peak Fx", "N", Better::Neither),
            also("tyre_comparison.peak_fx_n", "Fx max", Significant(4)),
            |_, s| s.peak_fx_n,
        ),
        (
            headline(
                "tyre_comparison.cornering_stiffness_n_per_rad",
                "cornering stiffness",
                "N/rad",
                Better::Neither,
            ),
            also(
                "tyre_comparison.cornering_stiffness_n_per_rad",
                "Cα",
                Significant(4),
            ),
            |_, s| s.cornering_stiffness_n_per_rad,
        ),
    ]
}

/// The baseline's case of the same axle and load factor as `case`, once solved.
pub(super) fn base_case<'a>(app: &'a App, case: &LoadCase) -> Option<&'a LoadCase> {
    let results = app.baseline()?.results.as_ref()?;
    results.tyres.case(case.axle, case.load_factor)
}

/// The baseline's summary of `model` at the load of `case`.
pub(super) fn base_summary<'a>(app: &'a App, case: &LoadCase, model: &str) -> Option<&'a Summary> {
    base_case(app, case)?
        .summaries
        .iter()
        .find(|s| s.model == model)
}

/// The reference model's figures at `case` beside the baseline's (`None` on its side until
/// it is solved, or when it has no such model).
pub(super) fn figures_at(app: &App, case: &LoadCase) -> Vec<(Shown, Figure)> {
    let Some(own) = case.summaries.first() else {
        return Vec::new();
    };
    let base = base_case(app, case).zip(base_summary(app, case, own.model));
    figures()
        .into_iter()
        .map(|(headline, shown, read)| {
            let figure = Figure {
                headline,
                base: base.map(|(c, s)| read(c, s)).filter(|v| v.is_finite()),
                other: Some(read(case, own)).filter(|v| v.is_finite()),
                comparable: true,
            };
            (shown, figure)
        })
        .collect()
}
