//! The report's plots say what they mean: labels with parameter values as given, a legend
//! that never covers data, distinct colours, log axes labelled as powers of ten.
#![cfg(feature = "plots")]

use hensel_lab::study::plots::{Axis, Scale, Series, line_chart, scatter_chart, series_colour};
use hensel_lab::study::root_locus::{grid, root_locus};
use rug::Rational;
use std::path::PathBuf;

fn out(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hensel-plots-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The value of attribute `name` in one SVG element's text.
fn attr(element: &str, name: &str) -> Option<f64> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let end = element[start..].find('"')? + start;
    element[start..end].parse().ok()
}

/// Every `<circle>` of the SVG: (cx, cy, r).
fn circles(svg: &str) -> Vec<(f64, f64, f64)> {
    svg.split("<circle")
        .skip(1)
        .map(|e| {
            let e = &e[..e.find('>').unwrap()];
            (
                attr(e, "cx").unwrap(),
                attr(e, "cy").unwrap(),
                attr(e, "r").unwrap(),
            )
        })
        .collect()
}

/// Every `<text>` content of the SVG.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .map(|e| {
            let start = e.find('>').unwrap() + 1;
            let end = e.find("</text>").unwrap();
            e[start..end].trim().to_string()
        })
        .collect()
}

#[test]
fn root_locus_plot_labels_exact_values_and_keeps_its_legend_off_the_data() {
    // the root locus along f_plus at alpha_m0 = 1/1000: the label carries 1/1000 as given
    // (an f64 round trip would print 0.001 or 0.0009999999999999998)
    let f_grid = grid(&Rational::from((-1, 20)), &Rational::from((1, 20)), 2);
    let locus = root_locus(
        "f_plus",
        &f_grid,
        &[
            ("alpha_m0", Rational::from((1, 1000))),
            ("e_plus", Rational::new()),
        ],
    )
    .unwrap();
    assert_eq!(
        locus.label(),
        "f_plus varying (alpha_m0 = 1/1000, e_plus = 0)"
    );
    assert_eq!(locus.points[0].value, "-1/20");
    let mut series = vec![Series {
        name: locus.label(),
        points: locus
            .points
            .iter()
            .flat_map(|p| p.roots.iter().copied())
            .collect(),
    }];
    // a second series with points in every corner of the data range: wherever a legend
    // inside the plotting area went, it would cover one of them
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in &series[0].points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    series.push(Series {
        name: "corners".into(),
        points: vec![(x0, y0), (x0, y1), (x1, y0), (x1, y1)],
    });
    let path = out("locus.svg");
    let layout = scatter_chart(&path, "root locus", &series).unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    let t = texts(&svg);
    assert!(
        t.iter()
            .any(|s| s == "f_plus varying (alpha_m0 = 1/1000, e_plus = 0)"),
        "{t:?}"
    );
    // the legend box is drawn where the layout says
    let (l, top, r, bottom) = layout.legend;
    assert!(
        svg.contains(&format!(
            "<rect x=\"{l}\" y=\"{top}\" width=\"{}\" height=\"{}\"",
            r - l,
            bottom - top
        )),
        "no legend rectangle at {:?}",
        layout.legend
    );
    // every data point (one circle per root and corner) lies outside the legend box,
    // its radius included
    let points = circles(&svg);
    let n_data: usize = series.iter().map(|s| s.points.len()).sum();
    assert_eq!(points.len(), n_data);
    for (cx, cy, rad) in points {
        let inside_x = cx + rad >= l as f64 && cx - rad <= r as f64;
        let inside_y = cy + rad >= top as f64 && cy - rad <= bottom as f64;
        assert!(
            !(inside_x && inside_y),
            "point ({cx}, {cy}) under the legend {:?}",
            layout.legend
        );
        assert!(
            cy + rad < top as f64,
            "point ({cx}, {cy}) below the chart panel"
        );
    }
    // the two series differ in colour
    assert_ne!(series_colour(0, 2), series_colour(1, 2));
}

#[test]
fn log_axes_are_labelled_as_powers_of_ten() {
    // y = 10^-k for k = 3..12: on a log axis the ticks are the whole decades 1e-12 … 1e-3
    let series = vec![Series {
        name: "bound".into(),
        points: (3..=12).map(|k| (k as f64, -(k as f64))).collect(),
    }];
    let path = out("log.svg");
    line_chart(
        &path,
        "bounds",
        Axis {
            label: "order k",
            scale: Scale::Linear,
        },
        Axis {
            label: "relative radius",
            scale: Scale::Log10,
        },
        &series,
    )
    .unwrap();
    let svg = std::fs::read_to_string(&path).unwrap();
    let t = texts(&svg);
    for k in 3..=12 {
        let want = format!("1e-{k}");
        assert!(t.contains(&want), "no tick label {want} in {t:?}");
    }
    // no tick reads as a plain decimal of the quantity (0.001) or a fractional decade
    for s in &t {
        assert!(!s.starts_with("0.0"), "{s}");
        if let Some(e) = s.strip_prefix("1e") {
            assert!(e.parse::<i64>().is_ok(), "{s}");
        }
    }
}

#[test]
fn many_series_get_distinct_colours() {
    for n in [1usize, 5, 10, 11, 16, 40] {
        let c: Vec<_> = (0..n).map(|i| series_colour(i, n)).collect();
        for i in 0..n {
            for j in 0..i {
                assert_ne!(c[i], c[j], "series {i} and {j} of {n}");
            }
        }
    }
}
