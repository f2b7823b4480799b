//! Tests of the charts.

use super::legend::*;
use super::style::*;
use super::ticks::*;
use super::*;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters_backend::BackendCoord;

#[test]
fn long_titles_get_a_smaller_font_to_fit_their_chart() {
    let long = "Wheel velocity at the contact point, new flat 2 mm, 50 kN, 80 km/h (Fig. 16)";
    assert_eq!(caption_size("short", 500).unwrap(), 18);
    let size = caption_size(long, 520).unwrap();
    assert!(size < 18);
    let width = ("sans-serif", size).into_font().box_size(long).unwrap().0;
    assert!(width + 24 <= 520, "{width}");
}

fn panel(log_x: bool, series: Vec<Series>) -> Panel {
    Panel {
        title: "title".into(),
        x_label: "x [m]".into(),
        y_label: "y [N]".into(),
        log_x,
        series,
    }
}

fn ramp() -> (Vec<f64>, Vec<f64>) {
    let x: Vec<f64> = (1..=100).map(f64::from).collect();
    let y = x.iter().map(|v| v.ln()).collect();
    (x, y)
}

/// The value of attribute `name` in an SVG element's text.
fn attribute(element: &str, name: &str) -> Option<f64> {
    let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
    let rest = &element[start..];
    rest[..rest.find('"')?].parse().ok()
}

/// The opening tag of every `<text>` element followed by its content.
fn texts(svg: &str) -> Vec<(String, String)> {
    svg.split("<text")
        .skip(1)
        .map(|t| {
            let (tag, rest) = t.split_once('>').unwrap();
            let content = rest.split('<').next().unwrap().trim().to_string();
            (tag.to_string(), content)
        })
        .collect()
}

/// The x coordinates of each polyline drawn in `color`.
fn polylines(svg: &str, color: &str) -> Vec<Vec<i32>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|p| p.contains(&format!("stroke=\"{color}\"")))
        .map(|p| {
            let points = p.split("points=\"").nth(1).unwrap();
            let points = &points[..points.find('"').unwrap()];
            points
                .split_whitespace()
                .map(|xy| xy.split(',').next().unwrap().parse().unwrap())
                .collect()
        })
        .collect()
}

#[test]
fn renders_linear_and_log_panels() {
    let (x, y) = ramp();
    let panels = [
        panel(false, vec![Series::solid("ln x", x.clone(), y.clone())]),
        panel(true, vec![Series::dashed("ln x", x, y)]),
    ];
    let svg = render_svg(&panels, 600, 300).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("ln x") && svg.trim_end().ends_with("</svg>"));
}

#[test]
fn the_png_has_its_signature_and_the_requested_size() {
    let (x, y) = ramp();
    let figure = render(&[panel(true, vec![Series::solid("a", x, y)])], 640, 360).unwrap();
    let png = &figure.png;
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&png[12..16], b"IHDR");
    let word = |at: usize| u32::from_be_bytes(png[at..at + 4].try_into().unwrap());
    assert_eq!((word(16), word(20)), (640, 360));
    assert!(figure.svg.contains("width=\"640\"") && figure.svg.contains("height=\"360\""));
}

#[test]
fn the_legend_lies_right_of_the_chart_and_keeps_long_labels_whole() {
    let (x, y) = ramp();
    let long = "a rather long legend label that has to be wrapped onto several lines";
    let panels = [panel(
        false,
        vec![
            Series::solid("short", x.clone(), y.clone()),
            Series::dashed(long, x, y),
        ],
    )];
    let width = 800;
    let layout = legend_layout(&panels, width, 400).unwrap();
    let chart_right = layout.chart_width as f64;
    assert!(chart_right < f64::from(width) && chart_right >= f64::from(width / 2));
    let svg = render_svg(&panels, width, 400).unwrap();
    let mut legend_words = Vec::new();
    for (tag, content) in texts(&svg) {
        if content == "short" || long.contains(content.as_str()) && !content.is_empty() {
            let left = attribute(&tag, "x").unwrap();
            let right = left + f64::from(text_width(&content).unwrap());
            assert!(left > chart_right, "{content:?} at {left} over the chart");
            assert!(right < f64::from(width), "{content:?} cut at {right}");
            legend_words.push(content);
        }
    }
    // Every word of the long label is drawn, over more than one line.
    assert_eq!(legend_words.join(" "), format!("short {long}"));
    assert!(legend_words.len() > 2);
    // No curve reaches into the legend column.
    for line in polylines(&svg, "#000000")
        .iter()
        .chain(&polylines(&svg, "#0072B2"))
    {
        let outside = line.iter().all(|&x| f64::from(x) > chart_right);
        let inside = line.iter().all(|&x| f64::from(x) < chart_right);
        assert!(outside || inside, "a line crosses the legend's edge");
    }
}

#[test]
fn a_legend_taller_than_its_panel_takes_more_columns() {
    let (x, y) = ramp();
    let series: Vec<Series> = (0..14)
        .map(|k| Series::solid(format!("case {k}"), x.clone(), y.clone()))
        .collect();
    let panels = [panel(false, series)];
    let layout = legend_layout(&panels, 900, 200).unwrap();
    let columns: std::collections::BTreeSet<i32> =
        layout.entries[0].iter().map(|e| e.at.0).collect();
    assert!(columns.len() > 1, "{columns:?}");
    let svg = render_svg(&panels, 900, 200).unwrap();
    for (tag, content) in texts(&svg) {
        if content.starts_with("case ") {
            let left = attribute(&tag, "x").unwrap();
            let y = attribute(&tag, "y").unwrap();
            assert!(left > f64::from(layout.chart_width), "{content}");
            assert!(left + f64::from(text_width(&content).unwrap()) < 900.0);
            assert!(
                y + f64::from(LEGEND_LINE) < 200.0,
                "{content} below the panel"
            );
        }
    }
}

/// The pieces of the legend sample of the only series, in black.
fn legend_sample(series: Series) -> Vec<Vec<i32>> {
    let panels = [panel(false, vec![series])];
    let chart_right = legend_layout(&panels, 600, 300).unwrap().chart_width as i32;
    let svg = render_svg(&panels, 600, 300).unwrap();
    polylines(&svg, "#000000")
        .into_iter()
        .filter(|line| line.iter().all(|&x| x > chart_right))
        .collect()
}

#[test]
fn a_dashed_series_has_a_dashed_legend_sample() {
    let (x, y) = ramp();
    let dashed = legend_sample(Series::dashed("d", x.clone(), y.clone()));
    assert!(dashed.len() >= 3, "{dashed:?}");
    let solid = legend_sample(Series::solid("s", x, y));
    assert_eq!(solid.len(), 1, "{solid:?}");
}

#[test]
fn twelve_series_all_look_different() {
    for stroke in [Stroke::Solid, Stroke::Dashed, Stroke::Points] {
        let looks: Vec<_> = (0..12)
            .map(|i| {
                let l = Look::of(i, stroke, 100);
                (l.color, l.dashes, l.marker)
            })
            .collect();
        for (i, a) in looks.iter().enumerate() {
            assert!(!looks[i + 1..].contains(a), "{stroke:?} {i}");
        }
    }
    assert_ne!(Look::of(8, Stroke::Solid, 100).dashes, Some(&[][..]));
}

#[test]
fn short_series_get_markers() {
    assert_eq!(Look::of(0, Stroke::Solid, 1).marker, Some(Marker::Circle));
    assert_eq!(Look::of(0, Stroke::Solid, 3).marker, Some(Marker::Circle));
    assert_eq!(Look::of(0, Stroke::Solid, 4).marker, None);
    let one = [panel(
        false,
        vec![Series::solid("one speed", vec![80.0], vec![1.7])],
    )];
    let svg = render_svg(&one, 600, 300).unwrap();
    // One marker on the chart, one in the legend.
    assert_eq!(svg.matches("<circle").count(), 2, "{svg}");
}

#[test]
fn log_ticks_read_as_plain_numbers() {
    assert_eq!(format_log_tick(10.0), "10");
    assert_eq!(format_log_tick(100.0), "100");
    assert_eq!(format_log_tick(1000.0), "1000");
    assert_eq!(format_log_tick(20_000.0), "20000");
    assert_eq!(format_log_tick(1e6), "1e6");
    assert_eq!(format_log_tick(0.1), "0.1");
    assert_eq!(format_log_tick(0.05), "0.05");
    assert_eq!(format_log_tick(1.0), "1");
}

#[test]
fn linear_ticks_take_their_decimals_from_the_spacing() {
    assert_eq!(format_tick(0.0, 1.0), "0");
    assert_eq!(format_tick(8.0, 2.0), "8");
    assert_eq!(format_tick(-160.0, 20.0), "-160");
    assert_eq!(format_tick(0.5, 0.5), "0.5");
    assert_eq!(format_tick(1.0, 0.5), "1.0");
    assert_eq!(format_tick(0.75, 0.25), "0.75");
    assert_eq!(format_tick(0.002, 0.001), "0.002");
    assert_eq!(format_tick(-0.0, 0.1), "0.0");
    assert_eq!(format_tick(-1e-12, 0.1), "0.0");
    assert_eq!(format_tick(-1e-12, 1.0), "0");
}

#[test]
fn an_integer_axis_has_integer_ticks() {
    let step = tick_step(-0.4, 8.4);
    assert_eq!(step, 1.0);
    let labels: Vec<String> = RangedCoordf64::from(-0.4..8.4)
        .key_points(TICKS)
        .into_iter()
        .map(|v| format_tick(v, step))
        .collect();
    assert_eq!(labels, ["0", "1", "2", "3", "4", "5", "6", "7", "8"]);
}

#[test]
fn dashes_run_on_across_vertices() {
    let points: Vec<BackendCoord> = (0..=20).map(|i| (i, 0)).collect();
    let pieces = dash_pieces(&points, &[4, 2]);
    let starts: Vec<i32> = pieces.iter().map(|p| p[0].0).collect();
    assert_eq!(starts, [0, 6, 12, 18]);
    assert_eq!(pieces[0].last(), Some(&(4, 0)));
}

#[test]
fn a_short_log_axis_gets_labels_inside_its_decade() {
    assert_eq!(
        log_key_points(30.0, 200.0),
        vec![30.0, 50.0, 70.0, 100.0, 200.0]
    );
    assert_eq!(
        log_key_points(50.0, 10_000.0),
        vec![50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0, 10_000.0]
    );
    assert_eq!(
        log_key_points(1.0, 10_000.0),
        vec![1.0, 10.0, 100.0, 1000.0, 10_000.0]
    );
    assert!(log_key_points(0.0, 10.0).is_empty());
}
