//! Tracks (`src/track/`): the segments geometry against its closed form, the centre line's
//! curvature against the radii of the shape it was drawn from, the shipped tracks against the
//! FS course dimensions their README states, and bad files refused at their line and column.

use crate::common;

use std::f64::consts::{PI, TAU};
use std::fmt::Write;

use trackside::track::read::{parse, resolve};
use trackside::track::shipped;

fn relative(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

/// A stadium: straights of `straight_m` joined by half circles of `radius_m`, turning left.
fn stadium_segments(straight_m: f64, radius_m: f64) -> String {
    let half = PI * radius_m;
    format!(
        "kind,length_m,radius_m\nstraight,{straight_m},\nleft,{half},{radius_m}\n\
         straight,{straight_m},\nleft,{half},{radius_m}\n"
    )
}

#[test]
fn segments_follow_their_closed_form() {
    let (l, r) = (60.0, 15.0);
    let shape = parse(&stadium_segments(l, r), "stadium", "stadium.csv").unwrap();
    assert!(shape.closed);
    assert!(relative(shape.length_m, 2.0 * l + TAU * r) < 1e-12);
    let track = shape.track(0.5);
    assert!(track.step_m <= 0.5);
    // The far end of the first straight, the top of the first half circle, the far straight.
    for p in &track.points {
        let s = p.s_m;
        let (x, y, k) = if s <= l {
            (s, 0.0, 0.0)
        } else if s <= l + PI * r {
            let a = (s - l) / r;
            (l + r * a.sin(), r - r * a.cos(), 1.0 / r)
        } else if s <= 2.0 * l + PI * r {
            (l - (s - l - PI * r), 2.0 * r, 0.0)
        } else {
            let a = (s - 2.0 * l - PI * r) / r;
            (-r * a.sin(), r + r * a.cos(), 1.0 / r)
        };
        assert!(
            (p.x_m - x).abs() < 1e-9 && (p.y_m - y).abs() < 1e-9,
            "{p:?}"
        );
        // Away from the joints the curvature is the segment's.
        let joint = [0.0, l, l + PI * r, 2.0 * l + PI * r]
            .iter()
            .any(|j| (s - j).abs() < 1e-6);
        if !joint {
            assert_eq!(p.curvature_per_m, k, "{p:?}");
        }
    }
    // Open when the end misses the start by more than a metre.
    let open = parse(
        "kind,length_m,radius_m\nstraight,50,\nright,20,10\n",
        "open",
        "open.csv",
    )
    .unwrap();
    assert!(!open.closed);
    let track = open.track(1.0);
    assert_eq!(track.points.len(), track.steps() + 1);
    assert_eq!(track.points.last().unwrap().s_m, 70.0);
    assert_eq!(track.points.last().unwrap().curvature_per_m, -0.1);
}

/// The stadium's centre line as points every `spacing_m`, rounded to `digits` decimals (what
/// digitising leaves), its curvature from the geometry.
fn stadium_points(straight_m: f64, radius_m: f64, spacing_m: f64, digits: usize) -> String {
    let length = 2.0 * straight_m + TAU * radius_m;
    let n = (length / spacing_m).round() as usize;
    let mut text = String::from("# a stadium\nx_m,y_m\n");
    for k in 0..=n {
        let s = length * k as f64 / n as f64;
        let (x, y) = stadium_at(straight_m, radius_m, s);
        writeln!(text, "{x:.digits$},{y:.digits$}").unwrap();
    }
    text
}

fn stadium_at(l: f64, r: f64, s: f64) -> (f64, f64) {
    if s <= l {
        (s, 0.0)
    } else if s <= l + PI * r {
        let a = (s - l) / r;
        (l + r * a.sin(), r - r * a.cos())
    } else if s <= 2.0 * l + PI * r {
        (l - (s - l - PI * r), 2.0 * r)
    } else {
        let a = (s - 2.0 * l - PI * r) / r;
        (-r * a.sin(), r + r * a.cos())
    }
}

/// The smoothed curvature of a digitised centre line (points to 1 cm) recovers the radius of
/// each arc: in the middle of the half circles (more than four smoothing lengths from their
/// ends) the mean curvature within 0.1 % of 1/R and each point's within 0.002 1/m (the
/// rounding's noise), on the straights below 1/2000 m⁻¹; the length within 0.05 %.
#[test]
fn the_centre_line_curvature_recovers_the_radii_of_the_shape() {
    for (radius, spacing) in [(9.0, 0.5), (15.0, 1.0), (22.0, 1.0)] {
        let l = 50.0;
        let text = stadium_points(l, radius, spacing, 2);
        let shape = parse(&text, "stadium", "stadium.csv").unwrap();
        assert!(shape.closed, "the last point repeats the first");
        let exact = 2.0 * l + TAU * radius;
        assert!(
            relative(shape.length_m, exact) < 5e-4,
            "{} against {exact}",
            shape.length_m
        );
        let track = shape.track(0.25);
        let margin = 4.0 * 1.5;
        let scale = shape.length_m / exact;
        let (mut worst, mut arc_sum, mut arc_points) = (0.0f64, 0.0, 0);
        for p in &track.points {
            let s = p.s_m / scale;
            let in_arc = (s > l + margin && s < l + PI * radius - margin)
                || (s > 2.0 * l + PI * radius + margin && s < exact - margin);
            let on_straight = (s > margin && s < l - margin)
                || (s > l + PI * radius + margin && s < 2.0 * l + PI * radius - margin);
            if in_arc {
                worst = worst.max((p.curvature_per_m - 1.0 / radius).abs());
                arc_sum += p.curvature_per_m;
                arc_points += 1;
            } else if on_straight {
                assert!(p.curvature_per_m.abs() < 5e-4, "R {radius}: {p:?}");
            }
        }
        let mean = arc_sum / f64::from(arc_points);
        assert!(worst < 2e-3, "R {radius}: curvature off by {worst} 1/m");
        assert!(
            relative(mean, 1.0 / radius) < 1e-3,
            "R {radius}: mean radius {}",
            1.0 / mean
        );
    }
}

#[test]
fn an_open_centre_line_and_its_sectors() {
    let text = "x_m,y_m,sector\n0,0,1\n5,0,1\n10,0,2\n15,0,2\n20,0,3\n25,0,3\n";
    let shape = parse(text, "line", "line.csv").unwrap();
    assert!(!shape.closed);
    assert_eq!(shape.length_m, 25.0);
    assert_eq!(shape.sector_ends_m, vec![10.0, 20.0, 25.0]);
    let track = shape.track(1.0);
    assert!(track.points.iter().all(|p| p.curvature_per_m.abs() < 1e-12));
    // Without a sector column: three equal sectors.
    let plain = parse("x_m,y_m\n0,0\n6,0\n12,0\n", "p", "p.csv").unwrap();
    assert_eq!(plain.track(1.0).sector_ends_m, vec![4.0, 8.0, 12.0]);
}

/// Each bad file gets `file:line: column: problem`.
#[test]
fn bad_track_files_are_refused_at_their_line() {
    let cases: &[(&str, &str)] = &[
        (
            "x_m,y_m\n0,0\n1,0\n2,nan\n",
            "bad.csv:4: y_m: `nan` is not a finite number",
        ),
        (
            "x_m,y_m\n0,0\n1,0\n2,inf\n",
            "bad.csv:4: y_m: `inf` is not a finite number",
        ),
        (
            "x_m,y_m\n0,0\n1,zero\n",
            "bad.csv:3: y_m: `zero` is not a number",
        ),
        ("x_m,y_m\n0,0\n1,\n", "bad.csv:3: y_m: is empty"),
        (
            "x_m,y_m\n0,0\n1,0\n40,0\n",
            "bad.csv:4: x_m: jumps 39.000 m",
        ),
        (
            "x_m,y_m\n0,0\n1,0\n1,0\n",
            "bad.csv:4: x_m: repeats the previous point",
        ),
        (
            "x_m,y_m\n0,0\n5,0\n1,0.1\n",
            "bad.csv:4: x_m: turns the line back",
        ),
        (
            "x_m,y_m\n0,0\n8,0\n",
            "bad.csv: has 2 points; a centre line needs at least 3",
        ),
        ("x_m,y_m\n0,0\n2,0\n4,0\n", "bad.csv: is 4.000 m long"),
        (
            "x_m,y_m\n0,0\n1e6,0\n",
            "bad.csv:3: x_m: 1000000 is out of range",
        ),
        ("x,y\n0,0\n", "bad.csv:1: header: names neither"),
        (
            "kind,length_m,radius_m\nstraight,50,\nbend,10,5\n",
            "bad.csv:3: kind: `bend` is not a segment kind; allowed: straight, left, right",
        ),
        (
            "kind,length_m,radius_m\nstraight,50,\nleft,10,0\n",
            "bad.csv:3: radius_m: 0 must be greater than 0",
        ),
        (
            "kind,length_m,radius_m\nstraight,50,\nright,10,-4\n",
            "bad.csv:3: radius_m: -4 must be greater than 0",
        ),
        (
            "kind,length_m,radius_m\nstraight,50,\nright,10,0.5\n",
            "bad.csv:3: radius_m: 0.5 is out of range",
        ),
        (
            "kind,length_m,radius_m\nstraight,NaN,\n",
            "bad.csv:2: length_m: `NaN` is not a finite number",
        ),
        (
            "kind,length_m,radius_m\nstraight,-5,\n",
            "bad.csv:2: length_m: -5 is out of range",
        ),
        (
            "kind,length_m,radius_m\nleft,20,\n",
            "bad.csv:2: radius_m: is empty",
        ),
        ("kind,length_m,radius_m\n", "bad.csv: has no segments"),
        (
            "kind,length_m\nstraight,50\n",
            "bad.csv:1: header: no `radius_m` column",
        ),
        (
            "kind,length_m,radius_m,sector\nstraight,50,,1\nstraight,50,,3\n",
            "bad.csv:3: sector: 3 after sector 1",
        ),
        (
            "kind,length_m,radius_m,sector\nstraight,50,,one\n",
            "bad.csv:2: sector: `one` is not a whole number",
        ),
        (
            "kind,length_m,radius_m\nstraight,15000,\nstraight,15000,\n",
            "bad.csv:3: length_m: makes the track 30000 m long",
        ),
    ];
    for (text, expected) in cases {
        let err = parse(text, "bad", "bad.csv").unwrap_err();
        assert!(err.starts_with(expected), "{text:?}: {err}");
    }
}

#[test]
fn a_missing_track_names_the_path_and_the_shipped_tracks() {
    let err = resolve("nowhere.csv", &common::root(), 9.0).unwrap_err();
    assert!(
        err.contains("nowhere.csv") && err.contains("fs-autocross"),
        "{err}"
    );
}

/// The shipped tracks: by name and by a path into `assets/tracks/` that is not on disk; the
/// skidpad is the circle of the radius asked for; the open and closed ones are what their
/// events need.
#[test]
fn the_shipped_tracks_are_found_by_name_and_by_path() {
    for name in shipped::NAMES {
        let shape = shipped::named(name, 9.125).unwrap().unwrap();
        assert_eq!(shape.name, name);
        let by_path = shipped::named(&format!("../../elsewhere/assets/tracks/{name}.csv"), 9.125)
            .unwrap()
            .unwrap();
        assert_eq!(by_path.length_m, shape.length_m);
    }
    assert!(shipped::named("elsewhere/fs-autocross.csv", 9.0).is_none());
    let skidpad = shipped::named("fs-skidpad", 10.0).unwrap().unwrap();
    assert!(skidpad.closed && relative(skidpad.length_m, TAU * 10.0) < 1e-12);
    let named = |n: &str| shipped::named(n, 9.125).unwrap().unwrap();
    assert!(!named("fs-acceleration").closed && named("fs-acceleration").length_m == 75.0);
    assert!(!named("fs-autocross").closed);
    assert!(named("fs-endurance").closed);
}

/// The shipped autocross and endurance courses keep the dimensions their README gives: lengths
/// of 0.8 to 1.5 km, straights at most 60 m, arcs at least the 4.5 m outside radius of a
/// hairpin (9 m outside diameter) less half the 3.5 m track; the endurance lap closes in
/// position and heading.
#[test]
fn the_shipped_courses_keep_the_fs_dimensions() {
    for name in ["fs-autocross", "fs-endurance"] {
        let (_, text) = trackside::assets::TRACKS
            .iter()
            .find(|(f, _)| *f == format!("{name}.csv"))
            .unwrap();
        let (mut length, mut heading, mut longest) = (0.0, 0.0, 0.0f64);
        let (mut x, mut y) = (0.0f64, 0.0f64);
        for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
            let cells: Vec<&str> = line.split(',').collect();
            let l: f64 = cells[1].parse().unwrap();
            length += l;
            match cells[0] {
                "straight" => {
                    longest = longest.max(l);
                    x += l * f64::cos(heading);
                    y += l * f64::sin(heading);
                }
                turn => {
                    let r: f64 = cells[2].parse().unwrap();
                    assert!(r + 1.75 >= 4.5 + 1.75, "{name}: radius {r}");
                    let k = if turn == "left" { 1.0 / r } else { -1.0 / r };
                    let end = heading + k * l;
                    x += (end.sin() - heading.sin()) / k;
                    y -= (end.cos() - heading.cos()) / k;
                    heading = end;
                }
            }
        }
        assert!((800.0..=1500.0).contains(&length), "{name}: {length} m");
        assert!(longest <= 60.0, "{name}: a straight of {longest} m");
        if name == "fs-endurance" {
            assert!(x.hypot(y) < 1e-3, "{name} ends {x}, {y} from its start");
            assert!(
                (heading - TAU).abs() < 1e-6,
                "{name} ends heading {heading}"
            );
        }
    }
}

/// Lines are counted as in the file, comment lines and blank lines included.
#[test]
fn errors_count_comment_lines() {
    let text = "# a track\n# drawn by hand\nx_m,y_m\n0,0\n\n# half way\n1,0\n2,bad\n";
    let err = parse(text, "t", "t.csv").unwrap_err();
    assert!(
        err.starts_with("t.csv:8: y_m: `bad` is not a number"),
        "{err}"
    );
}

#[test]
fn a_comment_just_before_a_bad_row_does_not_move_its_line() {
    let err = parse("x_m,y_m\n0,0\n1,0\n# a comment\n2,oops\n", "t", "t.csv").unwrap_err();
    assert!(
        err.starts_with("t.csv:5: y_m: `oops` is not a number"),
        "{err}"
    );
}
