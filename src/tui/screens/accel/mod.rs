//! The Acceleration screen: the splits, v(t), a(t) and x(t) with the shifts, the 75 and 100 m
//! marks and what limited the drive along the run, the CG-height study, the sensitivity table
//! and a compact editor for the inputs that matter here.

mod screen;

pub use screen::AccelScreen;
use screen::{AGAINST, EDITOR};

use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Widget, Wrap};

use crate::accel::{Accel, AccelStudies, Limit, Splits};
use crate::accel::{TIME_KEYS, keys};
use crate::compare::NONE;
use crate::setup::choice::{self, Choice};
use crate::solve::Part;
use crate::table::{Cell, KEY, QUANTITY, Table, UNIT, VALUE, format_significant};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::widgets::against::{Digits, table_delta, table_delta_along};
use crate::tui::widgets::editor::{analysis_layout, message, solving, unsolved};
use crate::tui::widgets::plot::{Plot, Series};
use crate::tui::widgets::text::fit;

/// The Acceleration screen drawn for one frame: the app's setup and results, shown as its view
/// says.
struct Page<'a> {
    app: &'a App,
    theme: &'a Theme,
    view: &'a AccelScreen,
}

const KMH: f64 = 3.6;

/// Wide enough for v(t) above a(t) and x(t) side by side.
fn is_wide(area: Rect) -> bool {
    area.width >= 110 && area.height >= 34
}

/// What each limit draws in the band under a chart, and its colour index.
fn limit_glyph(limit: Limit) -> (char, usize) {
    match limit {
        Limit::Tyre => ('T', 0),
        Limit::Engine => ('E', 1),
        Limit::PowerCap => ('P', 2),
        Limit::Shift => ('S', 3),
    }
}

impl Widget for Page<'_> {
    fn render(self, area: Rect, buf: &mut Buffer) {
        let (app, theme) = (self.app, self.theme);
        let [header, rest] = analysis_layout(app, theme, (EDITOR, AGAINST), area, buf);
        let Some(results) = &app.results else {
            message(theme, unsolved(app, "acceleration run")).render(rest, buf);
            return;
        };
        let (accel, studies) = (&results.accel, &results.accel_studies);
        self.header(&accel.splits).render(header, buf);
        let wide = is_wide(area);
        let [charts, table] = Layout::horizontal([
            Constraint::Fill(1),
            Constraint::Length(if wide { 52 } else { 38 }),
        ])
        .areas(rest);
        let traces = Traces::of(accel);
        if wide {
            let [top, bottom] = Layout::vertical([Constraint::Fill(1); 2]).areas(charts);
            let [a, x] = Layout::horizontal([Constraint::Fill(1); 2]).areas(bottom);
            self.chart(accel, &traces, 0).render(top, buf);
            self.chart(accel, &traces, 1).render(a, buf);
            self.chart(accel, &traces, 2).render(x, buf);
        } else {
            self.chart(accel, &traces, self.view.chart)
                .render(charts, buf);
        }
        match (self.view.table, studies.as_deref()) {
            (0, _) => self.splits(accel, table.width),
            (_, None) => solving(self.theme, Part::AccelStudies),
            (1, Some(studies)) => self.cg_study(studies, table, wide),
            (_, Some(studies)) => self.sensitivity(studies, table.width),
        }
        .render(table, buf);
    }
}

/// The run's curves against time, for the charts.
struct Traces {
    v_kmh: Vec<(f64, f64)>,
    a_mps2: Vec<(f64, f64)>,
    x_m: Vec<(f64, f64)>,
}

impl Traces {
    fn of(accel: &Accel) -> Traces {
        let s = &accel.run.samples;
        let mut v_kmh: Vec<(f64, f64)> = s.iter().map(|p| (p.t_s, p.v_mps * KMH)).collect();
        let mut x_m: Vec<(f64, f64)> = s.iter().map(|p| (p.t_s, p.x_m)).collect();
        // a is constant over a step: draw it as steps.
        let a_mps2 = accel
            .run
            .samples
            .iter()
            .enumerate()
            .flat_map(|(k, p)| {
                let end = s.get(k + 1).map_or(accel.run.end_t_s, |n| n.t_s);
                [(p.t_s, p.a_mps2), (end, p.a_mps2)]
            })
            .collect();
        if let Some(last) = s.last() {
            let h = accel.run.end_t_s - last.t_s;
            v_kmh.push((accel.run.end_t_s, (last.v_mps + last.a_mps2 * h) * KMH));
            x_m.push((
                accel.run.end_t_s,
                last.x_m + last.v_mps * h + 0.5 * last.a_mps2 * h * h,
            ));
        }
        Traces { v_kmh, a_mps2, x_m }
    }
}

impl Page<'_> {
    fn header(&self, s: &Splits) -> Line<'static> {
        let t = |v: Option<f64>| v.map_or("not reached".into(), |v| format!("{v:.3} s"));
        let mut text = format!(
            " FS event {} · 0-75 m {} · 0-100 m {} · 0-100 km/h {}",
            t(s.t_75m_event_s),
            t(s.t_75m_s),
            t(s.t_100m_s),
            t(s.t_0_100kmh_s)
        );
        if s.wheelie {
            text += " · FRONT LIFTS";
        }
        Line::styled(text, self.theme.title())
    }

    fn chart<'a>(&'a self, accel: &Accel, traces: &'a Traces, chart: usize) -> Plot<'a> {
        let (title, points) = match chart {
            0 => ("v(t), km/h", &traces.v_kmh),
            1 => ("a(t), m/s²", &traces.a_mps2),
            _ => ("x(t), m", &traces.x_m),
        };
        let mut marks: Vec<(f64, String)> = accel
            .run
            .shifts
            .iter()
            .map(|sh| (sh.t_s, sh.to_gear.to_string()))
            .collect();
        for (t, label) in [
            (accel.splits.t_75m_s, "75m"),
            (accel.splits.t_100m_s, "100m"),
        ] {
            if let Some(t) = t {
                marks.push((t, label.into()));
            }
        }
        let band = accel
            .run
            .samples
            .iter()
            .map(|s| {
                let (glyph, colour) = limit_glyph(s.limit);
                (s.t_s, glyph, self.theme.series(colour))
            })
            .collect();
        Plot {
            title: title.into(),
            x_label: "t, s",
            series: vec![Series {
                name: "",
                points,
                style: self.theme.series(0),
                glyph: '*',
            }],
            marks,
            band,
            theme: self.theme,
        }
    }

    fn block(&self, which: usize) -> Block<'static> {
        Block::bordered()
            .border_set(self.theme.border())
            .title(format!(
                " {} (d: {}) ",
                AccelScreen::TABLES[which],
                AccelScreen::TABLES[(which + 1) % AccelScreen::TABLES.len()]
            ))
    }

    /// The splits the header does not show, each with its difference from the baseline's
    /// when there is one.
    fn splits(&self, accel: &Accel, width: u16) -> Paragraph<'static> {
        let width = width.saturating_sub(2) as usize;
        // The header shows the times already: the panel lists the rest of the splits.
        let shown_in_header = |t: &Table, row: &[Cell]| match t.cell(row, KEY) {
            Cell::Text(k) => TIME_KEYS.contains(&k.as_str()),
            _ => false,
        };
        let mut lines: Vec<Line> = match accel.splits_table() {
            None => Vec::new(),
            Some(t) => t
                .rows
                .iter()
                .filter(|row| !shown_in_header(t, row))
                .map(|row| {
                    let value = t.cell(row, VALUE).display(4);
                    let unit = match t.cell(row, UNIT).display(4) {
                        u if u == "-" => String::new(),
                        u => u,
                    };
                    let delta =
                        table_delta(self.app, t, row, (&[KEY], VALUE), Digits::Significant(4))
                            .map(|d| format!(" Δ{d}"))
                            .unwrap_or_default();
                    let room =
                        width.saturating_sub(value.len() + unit.len() + delta.chars().count() + 2);
                    let quantity = t.cell(row, QUANTITY).display(4);
                    let label = fit(&quantity, room, self.theme.ellipsis());
                    Line::raw(match (unit.is_empty(), delta.is_empty()) {
                        (true, false) => format!("{label:<room$} {value}{delta} "),
                        _ => format!("{label:<room$} {value} {unit}{delta}"),
                    })
                })
                .collect(),
        };
        lines.push(Line::styled(
            "Chart: a number marks a shift into that gear; under the curve, what limits the \
             drive: T tyre, E engine, P power cap, S shift",
            self.theme.dim(),
        ));
        Paragraph::new(lines)
            .wrap(Wrap { trim: true })
            .block(self.block(0))
    }

    /// The verdict (its reason only when wide) and the event times against CG height,
    /// every other height when the panel is short; the setup's own height is marked. With a
    /// baseline, the setup's layout's time has its difference from the baseline's same layout
    /// at the same height beside it (read between the baseline's heights, which follow its
    /// CG), and the other layouts follow where they fit.
    fn cg_study(&self, studies: &AccelStudies, area: Rect, wide: bool) -> Paragraph<'static> {
        let cg = &studies.cg;
        let name = |l: choice::Layout| l.word().to_uppercase();
        let verdict = &cg.verdict;
        let mut text = verdict.advice.clone();
        if wide {
            text = verdict.text();
        } else if !verdict.other_layouts.is_empty() {
            text = format!("{text} {}", verdict.other_layouts);
        }
        let width = area.width.saturating_sub(2).max(1) as usize;
        let verdict_rows = text.chars().count().div_ceil(width) + 1;
        let against = self.app.baseline().is_some();
        // The layouts whose columns fit beside the CG height (and the Δ of the first).
        let delta_width = if against { 8 } else { 0 };
        let fit_layouts = if against {
            (width.saturating_sub(8 + delta_width) / 11).max(1)
        } else {
            cg.layouts.len()
        };
        let layouts = &cg.layouts[..cg.layouts.len().min(fit_layouts)];
        let mut head = format!("{:>8}", "CG mm");
        for (i, l) in layouts.iter().enumerate() {
            head += &format!("{:>11}", format!("{} event", name(*l)));
            if i == 0 && against {
                head += &format!("{:>delta_width$}", "Δ s");
            }
        }
        let mut lines = vec![Line::raw(text), Line::styled(head, self.theme.section())];
        let own: Vec<_> = cg.series(cg.layouts[0]).collect();
        let room = (area.height.saturating_sub(2) as usize).saturating_sub(verdict_rows + 1);
        let step = own.len().div_ceil(room.max(1)).max(1);
        let middle = own
            .iter()
            .position(|p| (p.cg_height_m - cg.cg_height_m).abs() < 1e-9)
            .unwrap_or(0);
        let table = studies.tables.iter().find(|t| t.id == keys::CG_STUDY_TABLE);
        let delta = |height: f64| {
            let layout = Cell::from(cg.layouts[0].word());
            let row = table.and_then(|t| {
                let row = t.rows.iter().find(|r| {
                    t.cell(r, keys::LAYOUT) == layout
                        && t.cell(r, keys::CG_HEIGHT_M) == Cell::Number(height)
                })?;
                Some((t, row))
            });
            row.and_then(|(t, row)| {
                table_delta_along(
                    self.app,
                    t,
                    row,
                    (&[keys::LAYOUT], keys::CG_HEIGHT_M, keys::T_75M_EVENT_S),
                    Digits::Decimals(3),
                )
            })
            .unwrap_or_else(|| NONE.into())
        };
        for (k, p) in own.iter().enumerate() {
            if k.abs_diff(middle) % step != 0 {
                continue;
            }
            let mark = match (k == middle, self.theme.ascii) {
                (false, _) => " ",
                (true, false) => "▸",
                (true, true) => ">",
            };
            let mut row = format!("{mark}{:>7.0}", p.cg_height_m * 1e3);
            for (i, l) in layouts.iter().enumerate() {
                let t = cg
                    .series(*l)
                    .nth(k)
                    .and_then(|q| q.splits.t_75m_event_s)
                    .map_or("n/a".to_string(), |t| format!("{t:.3} s"));
                row += &format!("{t:>11}");
                if i == 0 && against {
                    row += &format!("{:>delta_width$}", delta(p.cg_height_m));
                }
            }
            lines.push(Line::raw(row));
        }
        // Not trimmed: the table's columns keep their leading spaces.
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(self.block(1))
    }

    fn sensitivity(&self, studies: &AccelStudies, width: u16) -> Paragraph<'static> {
        let label_width = (width.saturating_sub(2) as usize).saturating_sub(28);
        let ms = |v: Option<f64>| v.map_or("n/a".to_string(), |v| format!("{:+.1}", v * 1e3));
        let mut lines = vec![Line::styled(
            format!(
                "{:<label_width$}{:>10}{:>9}{:>9}",
                "Δt in ms for", "a step", "100 m", "event"
            ),
            self.theme.section(),
        )];
        for s in &studies.sensitivity {
            let unit = if s.unit == "-" { "" } else { s.unit };
            let step = format!("+{}{unit}", format_significant(s.step, 2));
            lines.push(Line::raw(format!(
                "{:<label_width$}{step:>10}{:>9}{:>9}",
                fit(s.label, label_width, self.theme.ellipsis()),
                ms(s.dt_100m_s),
                ms(s.dt_75m_event_s)
            )));
        }
        Paragraph::new(lines).block(self.block(2))
    }
}
