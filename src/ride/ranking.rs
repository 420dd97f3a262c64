//! The cost ("cosh") function ranking of portfolio §2.4 (NOTES.md): every combination of the
//! per-metric optimal C_f with the optimal C_r (16 cases, Table 8), scored by
//! J = Σ wᵢ·RMSᵢ/RMSᵢ,min with the minima taken over the ranked cases; then the refinement of
//! cases 17-20 (Table 10) and a re-rank.
//!
//! Case numbers follow the portfolio: case = (C_f index) + 4·(C_r index) + 1 with both lists in
//! the order rear patch, front patch, heave, pitch. The refinement: the portfolio adds the C_f
//! half-way between the optima of the two most heavily weighted metrics (rear and front patch),
//! "the distance between Cf values … is very large, while … the Cr values are much more
//! progressive". trackside compares that gap on each axle as a fraction of the axle's Cc and adds
//! the midpoint on the axle where it is larger, one case per value of the other axle (17-20).

use super::keys;
use super::model::OUTPUTS;

/// J = Σ wᵢ·RMSᵢ/RMSᵢ,min (portfolio §2.4; NOTES.md).
pub fn cost(rms: [f64; 4], minima: [f64; 4], weights: [f64; 4]) -> f64 {
    (0..4).map(|i| weights[i] * rms[i] / minima[i]).sum()
}

/// Where a damper value of the ranking comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// The optimum of metric i.
    Optimum(usize),
    /// Half-way between the optima of metrics i and j.
    Between(usize, usize),
}

/// One damper combination of the ranking.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// The portfolio's case number, 1-based.
    pub number: usize,
    /// [C_f, C_r], N·s/m.
    pub dampers: [f64; 2],
    pub sources: [Source; 2],
    pub rms: [f64; OUTPUTS],
    pub cost: f64,
    /// 1 = lowest cost.
    pub rank: usize,
}

/// The added value of the refinement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Refinement {
    /// 0 front (a C_f), 1 rear (a C_r).
    pub axle: usize,
    pub value_ns_per_m: f64,
    pub between: (usize, usize),
}

/// The ranking matrix and list.
#[derive(Debug, Clone, PartialEq)]
pub struct Ranking {
    /// Matrix rows (C_f) and columns (C_r) with their sources, the refinement value placed right
    /// after the first of its pair.
    pub cf_values: Vec<(f64, Source)>,
    pub cr_values: Vec<(f64, Source)>,
    /// Every case, in case-number order.
    pub cases: Vec<Case>,
    /// RMSᵢ,min over the cases, and the weights used.
    pub minima: [f64; 4],
    pub weights: [f64; 4],
    pub refinement: Option<Refinement>,
}

impl Ranking {
    /// Ranks the combinations of `optimal[axle][metric]` dampers (the per-metric optima),
    /// evaluating each case with `eval`.
    pub fn of(
        optimal: [[f64; 4]; 2],
        weights: [f64; 4],
        critical: [f64; 2],
        mut eval: impl FnMut([f64; 2]) -> [f64; OUTPUTS],
    ) -> Ranking {
        let listed = |axle: usize| -> Vec<(f64, Source)> {
            (0..4)
                .map(|m| (optimal[axle][m], Source::Optimum(m)))
                .collect()
        };
        let (mut cf_values, mut cr_values) = (listed(0), listed(1));
        let mut cases = Vec::new();
        for (j, cr) in cr_values.iter().enumerate() {
            for (i, cf) in cf_values.iter().enumerate() {
                cases.push(case(i + 4 * j + 1, [*cf, *cr], &mut eval));
            }
        }
        let refinement = refine(optimal, weights, critical);
        if let Some(r) = refinement {
            let added = (r.value_ns_per_m, Source::Between(r.between.0, r.between.1));
            let (values, others) = if r.axle == 0 {
                (&mut cf_values, &cr_values)
            } else {
                (&mut cr_values, &cf_values)
            };
            for other in others.iter() {
                let pair = if r.axle == 0 {
                    [added, *other]
                } else {
                    [*other, added]
                };
                cases.push(case(cases.len() + 1, pair, &mut eval));
            }
            let at = values
                .iter()
                .position(|(_, s)| *s == Source::Optimum(r.between.0))
                .map_or(values.len(), |p| p + 1);
            values.insert(at, added);
        }
        let minima: [f64; 4] =
            std::array::from_fn(|i| cases.iter().map(|c| c.rms[i]).fold(f64::INFINITY, f64::min));
        for c in &mut cases {
            c.cost = cost(std::array::from_fn(|i| c.rms[i]), minima, weights);
        }
        let mut order: Vec<usize> = (0..cases.len()).collect();
        order.sort_by(|&a, &b| cases[a].cost.total_cmp(&cases[b].cost));
        for (rank, &k) in order.iter().enumerate() {
            cases[k].rank = rank + 1;
        }
        Ranking {
            cf_values,
            cr_values,
            cases,
            minima,
            weights,
            refinement,
        }
    }

    /// The lowest-cost case.
    pub fn best(&self) -> Option<&Case> {
        self.cases.iter().find(|c| c.rank == 1)
    }

    /// Cases in rank order.
    pub fn sorted(&self) -> Vec<&Case> {
        let mut sorted: Vec<&Case> = self.cases.iter().collect();
        sorted.sort_by_key(|c| c.rank);
        sorted
    }

    /// "best" for the three lowest costs, "worst" for the three highest (portfolio §2.4).
    pub fn mark(&self, case: &Case) -> &'static str {
        if case.rank <= 3 {
            keys::BEST_MARK
        } else if case.rank + 3 > self.cases.len() {
            keys::WORST_MARK
        } else {
            ""
        }
    }

    /// The case at matrix cell (C_f, C_r).
    pub fn at(&self, cf: f64, cr: f64) -> Option<&Case> {
        self.cases
            .iter()
            .find(|c| c.dampers[0] == cf && c.dampers[1] == cr)
    }
}

fn case(
    number: usize,
    [cf, cr]: [(f64, Source); 2],
    eval: &mut impl FnMut([f64; 2]) -> [f64; OUTPUTS],
) -> Case {
    Case {
        number,
        dampers: [cf.0, cr.0],
        sources: [cf.1, cr.1],
        rms: eval([cf.0, cr.0]),
        cost: f64::NAN,
        rank: 0,
    }
}

/// The midpoint between the two most heavily weighted metrics' optima, on the axle where they
/// are further apart relative to Cc; none when they coincide.
fn refine(optimal: [[f64; 4]; 2], weights: [f64; 4], critical: [f64; 2]) -> Option<Refinement> {
    let mut by_weight = [0, 1, 2, 3];
    by_weight.sort_by(|&a, &b| weights[b].total_cmp(&weights[a]));
    let (first, second) = (by_weight[0], by_weight[1]);
    let gap = |axle: usize| (optimal[axle][first] - optimal[axle][second]).abs() / critical[axle];
    let axle = if gap(0) >= gap(1) { 0 } else { 1 };
    (gap(axle) > 1e-6).then(|| Refinement {
        axle,
        value_ns_per_m: 0.5 * (optimal[axle][first] + optimal[axle][second]),
        between: (first.min(second), first.max(second)),
    })
}
