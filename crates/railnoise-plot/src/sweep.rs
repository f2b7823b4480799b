//! Peak forces of a sweep over speeds and loads (Fig. 13).

use anyhow::Result;
use railnoise::study::SweepPoint;

use crate::chart::{render, Figure, Panel, Series};

/// Peak ratio against speed, one curve per defect and load (Fig. 13); against load, one curve
/// per defect, when the sweep has one speed and several loads.
pub fn sweep_plot(points: &[SweepPoint]) -> Result<Figure> {
    let distinct = |value: fn(&SweepPoint) -> f64| {
        let mut values: Vec<u64> = points.iter().map(|p| value(p).to_bits()).collect();
        values.sort_unstable();
        values.dedup();
        values.len()
    };
    let against_load = distinct(|p| p.speed_kmh) == 1 && distinct(|p| p.load_kn) > 1;
    let mut series: Vec<Series> = Vec::new();
    let mut keys: Vec<(String, u64)> = Vec::new();
    for point in points {
        let (label, key, x) = if against_load {
            let label = format!("{}, {} km/h", point.defect, point.speed_kmh);
            (label, point.speed_kmh.to_bits(), point.load_kn)
        } else {
            let label = format!("{}, W = {} kN", point.defect, point.load_kn);
            (label, point.load_kn.to_bits(), point.speed_kmh)
        };
        let key = (point.defect.clone(), key);
        let index = match keys.iter().position(|k| *k == key) {
            Some(i) => i,
            None => {
                keys.push(key);
                series.push(Series::solid(label, vec![], vec![]));
                series.len() - 1
            }
        };
        series[index].x.push(x);
        series[index].y.push(point.summary.peak_ratio());
    }
    let panel = Panel {
        title: "Peak contact force over static load".into(),
        x_label: if against_load {
            "static wheel load [kN]".into()
        } else {
            "train speed [km/h]".into()
        },
        y_label: "peak force / static load".into(),
        log_x: false,
        series,
    };
    render(&[panel], 900, 520)
}
